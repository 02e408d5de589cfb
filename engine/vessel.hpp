// One vessel in the horizontal plane: the model (read-only, shared by threads), its state,
// the forces on it and the integrators: fixed-step RK4 (the reference) and the adaptive
// Bogacki–Shampine 3(2) pair (docs/physics.md §1-2).
//
// Equations (Yasukawa & Yoshimura 2015 eq. (4), written in the velocity relative to the
// water, which is exact for a uniform current, Fossen 2021 Property 10.1; a current that
// changes in time adds its acceleration, the Froude-Krylov and added-mass force of the
// accelerating water):
//     M nu_r_dot = F_hull + F_propeller + F_rudder + F_wind + F_waves + tau_ext
//     nu_dot     = nu_r_dot + r (v_c,y ; -v_c,x ; 0)_b + R(psi)^T a_c
//     eta_dot    = R(psi) nu
// Frames: n = earth NED (x north, y east), psi clockwise from north; b = body, x forward,
// y starboard, origin at MIDSHIP on the centreline (the MMG convention; x_G is the CG
// forward of it). State layout [x_n, y_n, psi, u, v, r]: [m, m, rad, m/s, m/s, rad/s],
// velocities over ground in b. SI throughout.
#pragma once
#include <array>
#include <cstddef>
#include <Eigen/Core>
#include <Eigen/LU>

#include "engine/hull.hpp"
#include "engine/propulsion.hpp"
#include "engine/rudder.hpp"
#include "engine/waves.hpp"
#include "engine/wind.hpp"

namespace offrisk::engine {

using State = Eigen::Matrix<double, 6, 1>;
enum StateIndex : int { kX = 0, kY, kPsi, kU, kV, kR };

/// Extra inertia data of an Abkowitz-type vessel, prime system of Fossen/MSS mariner.m:
/// mass ½ρL³, first moment ½ρL⁴, inertia ½ρL⁵ [-].
struct AbkowitzInertia {
  double m = 0, Iz = 0, xG = 0;                              ///< m', I'_z, x'_G
  double Xudot = 0, Yvdot = 0, Yrdot = 0, Nvdot = 0, Nrdot = 0;  ///< added-mass derivatives
  double nominal_rps = 0;  ///< n0, propeller rate the series includes [rev/s], > 0
};

/// The read-only model of one vessel in one loading condition. Build it with
/// finalize_vessel() after filling the fields; then share it between threads.
struct Vessel {
  // particulars
  double length = 0.0;        ///< L_pp [m], > 0
  double beam = 0.0;          ///< B [m], > 0
  double draught = 0.0;       ///< d, mean draught (at midship) [m], > 0
  double trim = 0.0;          ///< d_aft - d_fwd, by the stern positive [m], |trim| < 2 d. The
                              ///< hull coefficients are those of this trim already; the engine
                              ///< uses it only for the local draught of the cross-flow strips
  double displacement = 0.0;  ///< ∇ [m^3], > 0 (MMG; Abkowitz takes m' instead)
  double x_g = 0.0;           ///< CG forward of midship [m]
  double yaw_gyradius = 0.0;  ///< k_zz about the CG [m], > 0
  double service_speed = 0.0; ///< the approach/trial speed of the data set [m/s], > 0
  double rho = 1025.0;        ///< water density [kg/m^3]

  HullFamily family = HullFamily::kMmg;
  MmgHull mmg;                ///< used when family == kMmg
  double mx_prime = 0.0, my_prime = 0.0, jz_prime = 0.0;  ///< MMG added masses m'_x, m'_y (½ρL²d), J'_z (½ρL⁴d)
  AbkowitzHull abkowitz;      ///< used when family == kAbkowitz
  AbkowitzInertia abkowitz_inertia;
  CrossFlowHull crossflow;
  LowSpeedBlend blend;

  Propeller propeller;
  Engine engine;
  Rudder rudder;
  WindLoads wind;
  WaveDrift drift;

  // derived by finalize_vessel(); do not set by hand
  HullScale scale;                ///< mass, added masses and scaling dimensions
  Eigen::Matrix3d mass_matrix = Eigen::Matrix3d::Zero();      ///< M incl. added mass [kg, kg m, kg m^2]
  Eigen::Matrix3d mass_inverse = Eigen::Matrix3d::Zero();     ///< M^-1
};

/// Computes the derived fields (mass, added masses, M and M^-1). Call once after the
/// parameters are set (scenarios/ does this when it loads a file).
void finalize_vessel(Vessel& v);

/// The environment of one instant, SI, in n.
struct Environment {
  Eigen::Vector2d current_n{0.0, 0.0};       ///< current velocity GOING TO, north/east [m/s]
  Eigen::Vector2d current_rate_n{0.0, 0.0};  ///< its time derivative [m/s^2]
  double wind_speed = 0.0;  ///< mean wind at 10 m [m/s], >= 0
  double wind_from = 0.0;   ///< direction the wind comes FROM, clockwise from north [rad]
  double hs = 0.0;          ///< significant wave height [m], >= 0
  double tp = 0.0;          ///< peak period [s] (JONSWAP), > 0 when hs > 0
  double waves_from = 0.0;  ///< direction the waves come FROM [rad]
  double rho_air = 1.225;   ///< [kg/m^3]
  /// The factor on the mean wave drift of the moment: 1, or the wave groups' g(t, p) of
  /// slow_drift.hpp when a run has them (engine/approach.hpp ApproachCase::wave_groups) [-]
  double drift_factor = 1.0;
};

/// Actuator values at one instant.
struct Actuation {
  double rudder = 0.0;  ///< δ [rad], positive turns to starboard
  double rps = 0.0;     ///< n [rev/s], negative astern
};

/// The forces on the vessel by source, in b at midship, [N, N, N m].
struct Loads {
  Eigen::Vector3d hull = Eigen::Vector3d::Zero();  ///< hull incl. current (and Abkowitz rudder)
  Eigen::Vector3d propeller = Eigen::Vector3d::Zero();
  Eigen::Vector3d rudder = Eigen::Vector3d::Zero();
  Eigen::Vector3d wind = Eigen::Vector3d::Zero();
  Eigen::Vector3d waves = Eigen::Vector3d::Zero();
  double thrust = 0.0;  ///< propeller thrust T [N]
  Eigen::Vector3d total() const { return hull + propeller + rudder + wind + waves; }
};

/// Forces on the vessel in state x with actuation a in environment env. Pure, noexcept,
/// no allocation; safe to call concurrently on a shared Vessel.
Loads compute_loads(const Vessel& v, const State& x, const Actuation& a,
                    const Environment& env) noexcept;

/// The flow relative to the water of state x in env, with c, s = cos, sin of x[kPsi]: the
/// one compute_loads forms, bit for bit (the autopilot needs it for itself too).
RelativeFlow water_flow(const State& x, const Environment& env, double c, double s) noexcept;

/// compute_loads for a caller that already holds c, s = cos, sin of x[kPsi] and
/// flow = water_flow(x, env, c, s): the same loads bit for bit, without the trigonometry
/// and the flow again. Precondition: c, s and flow are those of x and env.
Loads compute_loads(const Vessel& v, const State& x, const Actuation& a, const Environment& env,
                    double c, double s, const RelativeFlow& flow) noexcept;

/// Time derivative of the state with an extra load tau_ext_b [N, N, N m] in b (tugs,
/// hawser). Pure, noexcept, no allocation.
State derivative(const Vessel& v, const State& x, const Actuation& a, const Environment& env,
                 const Eigen::Vector3d& tau_ext_b) noexcept;

/// Everything that evolves in time for one vessel.
struct VesselState {
  State x = State::Zero();
  EngineState engine;
  double rudder = 0.0;  ///< δ [rad]
  double time = 0.0;    ///< [s]
};

/// Orders given to the vessel's actuators.
struct Orders {
  double rudder = 0.0;  ///< ordered rudder angle [rad] (clamped to the limit)
  double rps = 0.0;     ///< ordered shaft speed [rev/s]
};

/// An extra load that depends on the state, evaluated at every stage of a step: the
/// hawser, whose tension follows the chock's distance. Held over a step instead, a stiff
/// line is coupled explicitly, and its peaks grow with the step: on calm.toml's hold in
/// the adaptive integrator's steps of up to 2 s the peak tension was 898 kN held and
/// 734 kN evaluated at every stage (RK4 dt 0.1 s: 723 kN; 2026-12-24). load_b(context, x)
/// [N, N, N m] in b; none when load_b is null. context_size: the bytes of *context that,
/// with load_b, decide the load (what the context points to must not change while they
/// are the same); 0 or more than AdaptiveCarry keeps: the load is never carried over.
struct StateLoad {
  Eigen::Vector3d (*load_b)(const void* context, const State& x) = nullptr;
  const void* context = nullptr;
  std::size_t context_size = 0;
  explicit operator bool() const noexcept { return load_b != nullptr; }
};

/// Advances s by dt [s]: actuators move at their rate limits (linear in time within the
/// step), then one RK4 step of the rigid-body state under tau_ext_b plus the state load.
/// Returns false, leaving s at the last finite state, when the new state is not finite
/// (the run is then `diverged`).
bool step(const Vessel& v, VesselState& s, const Orders& o, const Environment& env,
          const Eigen::Vector3d& tau_ext_b, double dt, const StateLoad& load = {}) noexcept;

/// The local error tolerance of step_adaptive(), per state component: a substep is kept
/// when |e_i| <= atol_i for every i (absolute: the positions are coordinates in n, whose
/// relative error means nothing). Defaults (assumption, chosen so that the adaptive run's
/// error stays well inside the reference's own dt 0.5 s vs 0.1 s difference): 1 mm, 1 mm,
/// 1e-6 rad, 1e-5 m/s, 1e-5 m/s, 1e-7 rad/s per substep.
struct AdaptiveTolerance {
  State atol = (State() << 1e-3, 1e-3, 1e-6, 1e-5, 1e-5, 1e-7).finished();
  double min_substep = 0.01;  ///< [s]: a substep this short is kept whatever its error
};

/// What step_adaptive() did, added to (the run's figures).
struct AdaptiveCount {
  long substeps = 0, rejected = 0, evaluations = 0;
};

/// The last stage step_adaptive() evaluated, f(x, a, env, tau) = k, with what it was
/// evaluated at. The next call starts from it (first same as last across calls) when its
/// first stage would be evaluated at the same bits: the same state, actuation, environment
/// and extra load, which is the case between two orders when nothing held over a step
/// changes (no gusts or wave groups, no hawser). The reuse gives the same bits as
/// evaluating again, so it changes no result; it saves one evaluation in four.
struct AdaptiveCarry {
  static constexpr std::size_t kMaxContext = 64;  ///< [bytes] of a state load's context kept
  bool valid = false;
  State x = State::Zero(), k = State::Zero();
  Actuation a;
  Environment env;
  Eigen::Vector3d tau_b = Eigen::Vector3d::Zero();
  Eigen::Vector3d (*load_b)(const void*, const State&) = nullptr;  ///< the state load it included, or none
  std::array<unsigned char, kMaxContext> load_context{};           ///< ... and its context's bytes
};

/// Advances s by h [s] (the caller's step, e.g. several reference dt) with the
/// Bogacki–Shampine 3(2) pair (embedded_rk.hpp) in substeps under tol: the actuators move
/// at their rate limits substep by substep (linear in time within each, as step() does),
/// the environment is held over h and the extra load goes linearly from tau0_b at its
/// start to tau1_b at its end (a tug building up its pull over a step of several seconds). substep [s] is the substep to try first
/// and returns the controller's next one (h_new = h clamp(0.9 (1/err)^(1/3), 0.2, 4), err
/// the largest |e_i| / atol_i). Returns false, leaving s at the last finite state, when the
/// state does not stay finite even at tol.min_substep. carry (nullable): the first stage
/// is taken from it when it matches, and it is left holding the last stage evaluated
/// (with a state load, only when its context's bytes are the same). load: as step().
bool step_adaptive(const Vessel& v, VesselState& s, const Orders& o, const Environment& env,
                   const Eigen::Vector3d& tau0_b, const Eigen::Vector3d& tau1_b, double h,
                   const AdaptiveTolerance& tol, double& substep, AdaptiveCount& count,
                   AdaptiveCarry* carry = nullptr, const StateLoad& load = {}) noexcept;

/// Shaft speed [rev/s] at which the vessel runs straight at speed [m/s] in still water
/// (self-propulsion point), found by bisection on [0, 3 x full ahead].
double self_propulsion_rps(const Vessel& v, double speed) noexcept;

}  // namespace offrisk::engine
