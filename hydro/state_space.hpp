// A state-space realisation of the radiation convolution, fitted to sampled retardation
// functions, so that μ(t) = ∫ K(t - τ) ẋ(τ) dτ costs a fixed number of states per step
// instead of a sum over the kernel's history.
//
// Method: each active entry K_ij is fitted on its own (the SISO approach of Taghipour,
// Perez & Moan 2008, "Hybrid frequency–time domain models for dynamic response analysis
// of marine structures", Ocean Engineering 35, 685–705, §3), in two steps:
//   1. poles by the eigensystem realisation algorithm (Kung 1978, "A new identification
//      and model reduction algorithm via singular value decomposition", 12th Asilomar
//      Conf.; Juang & Pappa 1985, J. Guidance 8(5)): the Hankel matrix H0(a, b) = h_{a+b}
//      of the samples h_m = K_ij(m Δ) is decomposed, H0 ≈ U_r S_r V_rᵀ, and the shifted
//      Hankel matrix gives A_d = S_r^-½ U_rᵀ H1 V_r S_r^-½, whose eigenvalues λ_d map to
//      continuous poles λ = ln(λ_d) / Δ. A pole with Re λ >= 0 is mirrored to -|Re λ|
//      (stability enforced; it is reported as `mirrored`).
//   2. residues by linear least squares on all samples of the fit window, with the real
//      basis e^{σt} (real poles) and e^{σt} cos ωt, e^{σt} sin ωt (complex pairs σ ± iω).
// The order r (even, min_order…max_order) grows until the relative L2 error
// ε = ‖K̂ − K‖₂ / ‖K‖₂ over the fit window is <= relative_error; when it never is, the
// best order is kept and its ε is reported, not hidden.
//
// Realisation (modal, block diagonal, real): for a real pole, ż = σ z + ẋ_j and
// μ_i += c z; for a complex pair, ṗ = σp − ωq + ẋ_j, q̇ = ωp + σq and μ_i += α p + β q, so
// that the impulse response is exactly the fitted c e^{σt} or α e^{σt}cos ωt + β e^{σt}sin ωt.
#pragma once
#include <Eigen/Core>

#include <vector>

#include "hydro/retardation.hpp"

namespace offrisk::hydro {

struct StateSpaceOptions {
  double relative_error = 0.02;  ///< target ε per entry [-], > 0 (2 %: the issue's kernel tolerance)
  int min_order = 2;             ///< smallest ERA order tried [-], >= 1
  int max_order = 32;            ///< largest ERA order tried [-], >= min_order; 32 fits every bundled entry to 2 %
  int hankel_samples = 200;      ///< samples used to build the Hankel matrices (kernel decimated to fit) [-], >= 8
  /// An entry whose peak |K_ij| is below this fraction of sqrt(peak|K_ii| peak|K_jj|) of the
  /// same kind of modes (translation/rotation, largest over all bodies) is left out [-]:
  /// at 0.1 % it adds less force than the 2 % fit error of the diagonal, and such entries
  /// are mostly panel-code noise (the sway–surge terms of an axisymmetric body).
  double negligible = 1e-3;
};

/// One mode of the realisation: a real pole (1 state) or a complex pair (2 states).
struct RadiationPole {
  int input = 0;    ///< j: the velocity that drives it (0-based DOF)
  int output = 0;   ///< i: the force it adds to (0-based DOF)
  bool pair = false;  ///< complex pair (2 states p, q) or real pole (1 state z)
  double sigma = 0.0;  ///< σ decay rate [1/s], < 0
  double omega = 0.0;  ///< ω oscillation frequency [rad/s], > 0 for a pair
  double alpha = 0.0;  ///< c (real pole) or α (pair) [units of K]
  double beta = 0.0;   ///< β (pair only) [units of K]
};

struct StateSpaceRadiation {
  int dofs = 0;
  int states = 0;                     ///< total state count (1 per real pole, 2 per pair)
  std::vector<RadiationPole> poles;   ///< sorted by input DOF
  Eigen::MatrixXi order;              ///< states fitted to K_ij (0: not fitted), dofs × dofs
  Eigen::MatrixXd error;              ///< ε of K_ij's fit [-] (0 where not fitted)
  int mirrored = 0;                   ///< unstable ERA poles mirrored into the left half plane
};

/// Fit every active entry of the kernel. Throws std::invalid_argument on bad options.
StateSpaceRadiation fit_state_space(const RetardationKernel& kernel, const StateSpaceOptions& options = {});

/// K̂(t) of the realisation at t >= 0 [s], dofs × dofs.
Eigen::MatrixXd impulse_response(const StateSpaceRadiation& ss, double t);

}  // namespace offrisk::hydro
