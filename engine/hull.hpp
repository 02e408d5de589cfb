// Hull hydrodynamic forces for all drift angles and speeds, in the body frame b at midship.
//
// Two high-speed families, fitted for small drift at ahead speed, are blended into one
// low-speed model valid for every drift angle and at rest (docs/physics.md §1):
//
//  * MMG standard method, Yasukawa & Yoshimura (2015), J Mar Sci Technol 20:37-52, eq. (8)-(10):
//      X_H = ½ρ L d U² (-R'_0 + X'_vv v'² + X'_vr v'r' + X'_rr r'² + X'_vvvv v'^4)
//      Y_H = ½ρ L d U² (Y'_v v' + Y'_r r' + Y'_vvv v'³ + Y'_vvr v'²r' + Y'_vrr v'r'² + Y'_rrr r'³)
//      N_H = ½ρ L² d U² (N'_v v' + ... same terms ...)
//    with v' = v/U, r' = rL/U. The MMG rigid-body and added-mass terms of eq. (4) are
//    returned here as forces too, so that the equation of motion is always M nu_dot = F.
//  * Abkowitz-type Taylor series of the Mariner ship, Chislett & Strøm-Tejsen (1965), in
//    the form of Fossen (2021) / MSS `mariner.m`: prime system ½ρL²U² (force), ½ρL³U²
//    (moment), u' = (u - U0)/U. Coriolis terms are absorbed in the coefficients, and so is
//    the rudder (delta terms) and the propeller at its nominal rate.
//  * Low speed / any drift: strip-theory cross-flow drag
//      Y = -½ρ C_D ∫ T(x) |v + x r| (v + x r) dx,   N = -½ρ C_D ∫ T(x) x |v + x r| (v + x r) dx
//    over x in [-L/2, L/2], with the local draught of a trimmed hull T(x) = d - trim x / L
//    (x forward of midship, trim by the stern positive; T = d on even keel; C_D is kept at
//    its mean-draught value) (the cross-flow principle: Faltinsen 2005, Hydrodynamics of
//    High-Speed Marine Vehicles, on manoeuvring; Hooft 1994, "The cross-flow drag on a
//    manoeuvring ship", Ocean Eng 21(3); Fossen 2021 §6.7,
//    MSS `crossFlowDrag.m`, which sums 20 strips). The integral is taken exactly here
//    (cross_flow_moments: the integrand is a quadratic in x on each side of the root of
//    v + x r), not by strips; C_D from Hoerner's 2-D curve vs B/2T as
//    digitised by Leite, Aranha, Umeda & de Conti 1998, Appl Ocean Res 20), a surge
//    resistance X = -½ρ L d R'_0 |u| u, and the Munk moment -(m_y - m_x) u v of ideal
//    flow (Newman 1977, Marine Hydrodynamics §4.13), which the MMG N'_v already contains.
//
// Blend (assumption, documented in LowSpeedBlend): F = w F_high + (1 - w) F_low with
// w = w_U(U) w_beta(|beta|) w_r(|r'|), each a C1 smooth step, so the force is continuous
// in (u, v, r) and F_high is never evaluated where it is singular (U -> 0).
// Velocities are relative to the water, at midship, in b; SI units throughout.
#pragma once
#include <Eigen/Core>

namespace offrisk::engine {

/// MMG hull coefficients, non-dimensional (Yasukawa & Yoshimura 2015, Table 2 for KVLCC2).
struct MmgHull {
  double R0 = 0.0;  ///< R'_0, resistance in straight running [-], > 0
  double Xvv = 0.0, Xvr = 0.0, Xrr = 0.0, Xvvvv = 0.0;                   ///< X'_.. [-]
  double Yv = 0.0, Yr = 0.0, Yvvv = 0.0, Yvvr = 0.0, Yvrr = 0.0, Yrrr = 0.0;  ///< Y'_.. [-]
  double Nv = 0.0, Nr = 0.0, Nvvv = 0.0, Nvvr = 0.0, Nvrr = 0.0, Nrrr = 0.0;  ///< N'_.. [-]
};

/// Abkowitz-type coefficients in the prime system of Fossen/MSS mariner.m [-]. The rudder
/// angle enters with the model's own sign (positive delta turns to port); the caller
/// passes our delta (positive turns to starboard) and the sign flip is done inside.
struct AbkowitzHull {
  double U0 = 0.0;  ///< nominal speed the series is written about [m/s], > 0
  double Xu = 0, Xuu = 0, Xuuu = 0, Xvv = 0, Xrr = 0, Xdd = 0, Xudd = 0, Xrv = 0, Xvd = 0, Xuvd = 0;
  double Yv = 0, Yr = 0, Yvvv = 0, Yvvr = 0, Yvu = 0, Yru = 0, Yd = 0, Yddd = 0, Yud = 0,
         Yuud = 0, Yvdd = 0, Yvvd = 0, Y0 = 0, Y0u = 0, Y0uu = 0;
  double Nv = 0, Nr = 0, Nvvv = 0, Nvvr = 0, Nvu = 0, Nru = 0, Nd = 0, Nddd = 0, Nud = 0,
         Nuud = 0, Nvdd = 0, Nvvd = 0, N0 = 0, N0u = 0, N0uu = 0;
};

/// Low-speed, all-angle hull model.
struct CrossFlowHull {
  double cd_lateral = 0.0;     ///< C_D, 2-D cross-flow drag coefficient [-], > 0 (Hoerner vs B/2T)
  double R0 = 0.0;             ///< R'_0 for X = -½ρ L d R'_0 |u| u [-], >= 0
  double astern_factor = 1.0;  ///< resistance going astern / ahead [-], >= 1 (assumption)
};

/// Weights of the blend between the high-speed family and the low-speed model
/// (assumption; chosen so that trials and approaches at moderate drift run on the
/// published model and large drift, rotation at rest and astern run on cross-flow).
struct LowSpeedBlend {
  double speed_lo = 0.0, speed_hi = 0.0;  ///< U below lo: low-speed model only; above hi: w_U = 1 [m/s]
  double beta_lo = 0.0, beta_hi = 0.0;    ///< |drift| below lo: w_beta = 1; above hi: 0 [rad]
  double rprime_lo = 0.0, rprime_hi = 0.0;  ///< |r'| = |r| L / U below lo: w_r = 1; above hi: 0 [-]
};

/// Which high-speed family a vessel uses (chosen once per vessel, no dispatch in the step
/// beyond one predictable branch).
enum class HullFamily { kMmg, kAbkowitz };

/// Dimensions the hull forces are scaled with.
struct HullScale {
  double rho = 0.0;     ///< water density [kg/m^3]
  double length = 0.0;  ///< L_pp [m]
  double draught = 0.0; ///< d, mean draught [m]
  double trim = 0.0;    ///< d_aft - d_fwd, by the stern positive [m]; |trim| < 2 d
  double mass = 0.0;    ///< m [kg]
  double x_g = 0.0;     ///< x_G, CG forward of midship [m]
  double m_x = 0.0, m_y = 0.0;  ///< surge and sway added mass [kg]
};

/// The flow seen by the hull at midship, computed once per force evaluation and shared by
/// the hull, propeller and rudder models: velocity relative to the water in b, its
/// magnitude, and the drift angle β = atan2(-v, |u|) in [-pi/2, pi/2] (the MMG sign; equal
/// to the paper's atan(-v/u) going ahead, and mirrored going astern).
struct RelativeFlow {
  double u = 0.0, v = 0.0, r = 0.0;  ///< [m/s, m/s, rad/s]
  double U = 0.0;                    ///< sqrt(u² + v²) [m/s]
  double beta = 0.0;                 ///< [rad]
};

/// Builds the RelativeFlow of a velocity relative to the water.
RelativeFlow relative_flow(double u, double v, double r) noexcept;

/// MMG hull force plus the MMG eq. (4) inertia coupling terms moved to the right-hand
/// side: X += (m + m_y) v r + x_G m r², Y -= (m + m_x) u r, N -= x_G m u r.
/// Precondition: U = hypot(u, v) >= kMinSpeed.
Eigen::Vector3d mmg_hull_force(const MmgHull& c, const HullScale& s, double u, double v,
                               double r) noexcept;

/// Abkowitz force [X, Y, N] including the rudder at angle delta [rad] (positive turns to
/// starboard). Precondition: U = hypot(u, v) >= kMinSpeed.
Eigen::Vector3d abkowitz_hull_force(const AbkowitzHull& c, const HullScale& s, double u,
                                    double v, double r, double delta) noexcept;

/// Exact moments of g(x) = |v + x r| (v + x r) over the hull, x in [-h, h]:
/// m_n = ∫ x^n g(x) dx for n = 0, 1, 2 [m^{3+n}/s²]. The cross-flow drag is
/// Y = -½ρ d C_D (m0 - a m1), N = -½ρ d C_D (m1 - a m2) with a = trim / (d L).
struct SquareMoments {
  double m0 = 0.0, m1 = 0.0, m2 = 0.0;
};

/// The moments of g in closed form: g = ±(v + x r)², a polynomial, on each side of the root
/// x0 = -v/r when it lies inside the hull; one piece otherwise (and at r = 0, where no
/// division by r is made, so that r -> 0 has no cancellation). half_length h = L/2 > 0.
SquareMoments cross_flow_moments(double v, double r, double half_length) noexcept;

/// Cross-flow force plus the same inertia coupling as mmg_hull_force, valid at all angles
/// and at rest; zero when u = v = r = 0.
Eigen::Vector3d crossflow_hull_force(const CrossFlowHull& c, const HullScale& s, double u,
                                     double v, double r) noexcept;

/// Blend weight w in [0, 1] of the high-speed family; 0 at rest, going astern, or at large
/// drift or yaw rate.
double high_speed_weight(const LowSpeedBlend& b, double length, const RelativeFlow& f) noexcept;

/// Hoerner's 2-D cross-flow drag coefficient vs B/2T (Leite et al. 1998 digitisation),
/// for building CrossFlowHull defaults. Held constant outside 0.01 <= B/2T <= 4.
double hoerner_cross_flow_cd(double beam_over_twice_draught) noexcept;

}  // namespace offrisk::engine
