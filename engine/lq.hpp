// Linear-quadratic (LQ) design for the autopilot that plays the mooring master (docs/physics.md §4):
// the continuous algebraic Riccati equation (CARE), Bryson's weights, and the linear
// low-speed model of the tanker about its reference track and speed.
//
// Problem. For x_dot = A x + B u and the cost J = ∫ (xᵀ Q x + uᵀ R u) dt, the optimal
// feedback is u = -K x with K = R⁻¹ Bᵀ P, where P is the stabilising solution of
//      Aᵀ P + P A - P G P + Q = 0,   G = B R⁻¹ Bᵀ,
// i.e. the symmetric P for which A - G P has every eigenvalue in the open left half plane
// (Anderson & Moore 1990, Optimal Control: Linear Quadratic Methods, Prentice Hall). It
// exists when (A, B) is stabilisable and (A, Q^½) has no unobservable mode on the
// imaginary axis; it is then unique.
//
// Method (solve_care), four stages, Eigen only:
//  1. Symplectic balancing of the Hamiltonian H = [A, -G; -Q, -Aᵀ] by a diagonal
//     T = diag(D, D⁻¹), D a power-of-two diagonal, so that H keeps its structure and the
//     scaling is exact in floating point (Benner 2001, "Symplectic balancing of Hamiltonian
//     matrices", SIAM J Sci Comput 22(5):1885-1904; Osborne 1960 style sweeps). The tanker's
//     inverse masses (1e-9 to 1e-13) meet Bryson weights of 1e-16 to 1e4; balancing cuts
//     the residual before refinement by about ten there (measured: 3e-16 against 4e-15).
//  2. Matrix sign function of H by the Newton iteration Z <- (Z/c + c Z⁻¹)/2 with the
//     determinant scaling c = |det Z|^(1/2n) (Roberts 1971, Cambridge report
//     CUED/B-Control/TR13, reprinted Int J Control 32(4):677-687, 1980; Byers 1987, Linear
//     Algebra Appl 85:267-279). Eigen's RealSchur does not reorder eigenvalues, which the
//     Schur method of Laub (1979, IEEE Trans Autom Control 24(6):913-921) needs; the sign
//     function gives the same stable invariant subspace without reordering.
//  3. P from the stable subspace: (sign(H) + I) [I; P] = 0, solved as the overdetermined
//     system [W12; W22 + I] P = -[W11 + I; W21] by column-pivoted QR (Roberts 1971).
//  4. Newton-Kleinman refinement (Kleinman 1968, IEEE Trans Autom Control 13(1):114-115):
//     (A - G P)ᵀ ΔP + ΔP (A - G P) = -Res(P), each Lyapunov equation solved by the
//     Bartels-Stewart method on the complex Schur form (Bartels & Stewart 1972, Comm ACM
//     15(9):820-826), until the residual stops decreasing. Newton from a stabilising start
//     stays stabilising and converges quadratically.
// The result is accepted only if it is finite, A - G P is strictly stable, and the
// relative residual (care_residual) is below kCareAcceptResidual.
//
// Linear model (linearise). Track frame t: x along the planned track, y to starboard of it
// (so that a track heading north gives t = n). Error state e, layout TrackErrorIndex:
//      e = [x_e, y_e, psi_e, u - u_ref, v, r]   [m, m, rad, m/s, m/s, rad/s]
// with x_e the along-track position minus the reference point (moving at u_ref), y_e the
// cross-track offset, psi_e = psi - psi_track. Small heading error, reference straight:
//      x_e_dot = u cos psi_e - v sin psi_e - u_ref ≈ u - u_ref
//      y_e_dot = u sin psi_e + v cos psi_e      ≈ v + u_ref psi_e
//      psi_e_dot = r
//      M nu_dot = F(nu) + tau  ->  δnu_dot ≈ -M⁻¹ D δnu + M⁻¹ τ,   D = -∂F/∂nu at (u_ref, 0, 0)
// where F is the hull + propeller + rudder load of compute_loads in still water, rudder
// amidships, propeller at the self-propulsion rate of u_ref (or stopped), and τ = [X, Y, N]
// the generalised force the autopilot demands on top of that trim (body frame, midship).
// D is the linearised Coriolis-plus-damping matrix (the N(u0) of Fossen 2021's linear
// manoeuvring model; here the hull's Coriolis terms sit inside F), by central
// finite differences. So A = [A_0, I₃; 0, -M⁻¹ D], B = [0; M⁻¹], where A_0 (3 x 3) has the
// single entry u_ref at (y_e, psi_e). With the propeller stopped, the trim force
// F(u_ref, 0, 0) (the resistance) is not zero; the model leaves it out, as a known
// disturbance for whoever turns τ into engine, rudder and tug orders.
//
// Frames b and n as in vessel.hpp (midship origin). SI throughout.
#pragma once
#include <optional>

#include <Eigen/Core>

#include "engine/vessel.hpp"

namespace offrisk::engine {

// ---- the Riccati equation -----------------------------------------------------------

/// Relative residual above which solve_care rejects its result (a solution this inaccurate
/// means the problem is too close to having no stabilising solution). Measured residuals
/// of accepted solutions are 1e-16 to 1e-13 (tests/engine_lq_test.cpp).
constexpr double kCareAcceptResidual = 1e-8;

/// The stabilising solution P (n x n, symmetric, positive semidefinite when Q is) of
/// Aᵀ P + P A - P B R⁻¹ Bᵀ P + Q = 0, by the method in the file comment.
/// Sizes: A n x n, B n x m, Q n x n symmetric positive semidefinite, R m x m symmetric
/// positive definite (size mismatches are bugs and assert).
/// Returns nullopt when there is no stabilising solution or it cannot be computed
/// accurately: (A, B) not stabilisable, an eigenvalue of the Hamiltonian on or near the
/// imaginary axis (e.g. an undamped mode the cost does not see), R not positive definite,
/// non-finite input, or a residual above kCareAcceptResidual. Allocates; not for a time step.
std::optional<Eigen::MatrixXd> solve_care(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                                          const Eigen::MatrixXd& Q, const Eigen::MatrixXd& R);

/// The LQ gain K = R⁻¹ Bᵀ P (m x n) of the control law u = -K x.
/// Precondition: R symmetric positive definite (asserted in debug builds).
Eigen::MatrixXd lq_gain(const Eigen::MatrixXd& B, const Eigen::MatrixXd& R,
                        const Eigen::MatrixXd& P);

/// Relative residual of P in the CARE,
///     ‖Aᵀ P + P A - P G P + Q‖_F / (‖Q‖_F + 2 ‖Aᵀ P‖_F + ‖P G P‖_F),   G = B R⁻¹ Bᵀ,
/// the residual measured against the size of the terms that have to cancel (scale
/// invariant: unchanged when Q and R are multiplied by the same factor). 0 when every term
/// is 0. A backward-stable solver gives a few times the machine epsilon.
double care_residual(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& Q,
                     const Eigen::MatrixXd& R, const Eigen::MatrixXd& P);

/// Bryson's rule (Bryson & Ho 1975, Applied Optimal Control, Hemisphere; Franklin, Powell &
/// Emami-Naeini, Feedback Control of Dynamic Systems, "Bryson's rule"): the diagonal
/// weight of each variable is 1 / (its maximum acceptable value)², so that every variable
/// at its acceptable maximum costs the same. Units of each entry: 1 / [unit of the
/// variable]². Precondition: every entry > 0 (asserted); +infinity gives weight 0 (the
/// variable is not penalised).
Eigen::VectorXd bryson_weights(const Eigen::VectorXd& max_acceptable);

// ---- the tanker's linear model --------------------------------------------------------

/// Layout of the autopilot's error state e (see the file comment), in the track frame.
enum TrackErrorIndex : int {
  kAlongTrack = 0,  ///< x_e, along-track position minus the reference point [m]
  kCrossTrack,      ///< y_e, offset to starboard of the track [m]
  kHeadingError,    ///< psi_e = psi - psi_track, clockwise positive [rad]
  kSurgeError,      ///< u - u_ref [m/s]
  kSwayVelocity,    ///< v [m/s]
  kYawRate          ///< r [rad/s]
};

/// Lowest reference speed linearise() uses [m/s]: below it the hull's quadratic surge and
/// cross-flow terms have a vanishing derivative and the finite differences would straddle
/// u = 0, where |u| u has a kink. 0.05 m/s ≈ 0.1 kn, 20 x the velocity step.
constexpr double kMinReferenceSpeed = 0.05;

/// Central-difference step of the linear velocities [m/s] in linearise(); the yaw-rate step
/// is this / L_pp [rad/s] (the same speed at the ends of the hull). 1 mm/s keeps the
/// round-off error, eps |F| / h ~ 1e-13 |F| per m/s, far below the derivative. The loads
/// are smooth in u, but the wake fraction's |β_P| and its port/starboard C2 (propulsion.hpp)
/// put a kink in them at v = r = 0: there the central difference converges, as O(h), to
/// the mean of the one-sided slopes, the natural linearisation of a kink; at 1 mm/s the v
/// and r columns of D are within 1e-4 (relative) of that limit for the KVLCC2 at 1-3 kn.
constexpr double kLineariseVelocityStep = 1e-3;

/// Propeller rate held fixed while the model is linearised.
enum class ReferencePropeller {
  kSelfPropulsion,  ///< self_propulsion_rps(v, u_ref): the vessel runs straight at u_ref
  kStopped          ///< n = 0: the vessel coasts (locked propeller drag)
};

/// x_dot = A x + B τ in the error state e (TrackErrorIndex) and τ = [X, Y, N] [N, N, N m].
struct LinearModel {
  Eigen::Matrix<double, 6, 6> A = Eigen::Matrix<double, 6, 6>::Zero();  ///< [1/s, ...]
  Eigen::Matrix<double, 6, 3> B = Eigen::Matrix<double, 6, 3>::Zero();  ///< lower block M⁻¹
  Eigen::Matrix3d damping = Eigen::Matrix3d::Zero();  ///< D = -∂F/∂nu, rows X Y N, cols u v r
  double ref_speed = 0.0;  ///< u_ref used, after the floor kMinReferenceSpeed [m/s]
  double rps = 0.0;        ///< propeller rate held fixed [rev/s]
};

/// The tanker's linear low-speed model about straight motion at ref_speed [m/s] in still
/// water, rudder amidships (file comment). ref_speed below kMinReferenceSpeed (including
/// astern) is raised to it. Precondition: v finalised (finalize_vessel). Pure; allocates
/// nothing; 7 load evaluations plus the self-propulsion search.
LinearModel linearise(const Vessel& v, double ref_speed,
                      ReferencePropeller propeller = ReferencePropeller::kSelfPropulsion) noexcept;

/// An LQ design for the law τ = -K e.
struct LqDesign {
  /// gain, rows X Y N, columns TrackErrorIndex [N/m, N/m, N/rad, N s/m, N s/m, N s/rad; N m/m ...]
  Eigen::Matrix<double, 3, 6> K = Eigen::Matrix<double, 3, 6>::Zero();
  Eigen::Matrix<double, 6, 6> P = Eigen::Matrix<double, 6, 6>::Zero();  ///< Riccati solution [-]
  double residual = 0.0;  ///< care_residual of P [-]
};

/// LQ design with Bryson weights: Q = diag(bryson_weights(max_state_error)) (layout
/// TrackErrorIndex, units of e; +infinity leaves a state unweighted), R =
/// diag(bryson_weights(max_force)) ([N, N, N m]). Returns nullopt when solve_care does.
std::optional<LqDesign> design_lq(const LinearModel& model,
                                  const Eigen::Matrix<double, 6, 1>& max_state_error,
                                  const Eigen::Vector3d& max_force);

}  // namespace offrisk::engine
