// Static capability of the tanker at rest (docs/physics.md §4 "Static capability"): can the
// engine, the rudder in the propeller's slipstream and the tugs balance the environmental
// force AND yaw moment with every actuator within a utilisation limit? The question of a
// DP capability plot (DNV-ST-0111, "Assessment of station keeping capability of dynamic
// positioning vessels", 2021: the thrust demanded of each actuator over its capacity, the
// environment balanced in surge, sway and yaw), asked of a tanker that has no thrusters.
//
// The ship is at rest over ground at heading psi (u = v = r = 0); every load is the
// vessel model's own (engine/vessel.hpp compute_loads): hull with the current, wind, mean
// wave drift, propeller and rudder. With shaft speed n and rudder angle δ the ship's own
// load is F_ship(n, δ) = compute_loads(x, {δ, n}, env).total(); the environment is
// F_env = F_ship(0, 0) (hull, wind, waves, the idle propeller's drag and the rudder at 0°
// in the current). Tug i gives f_i = F_i (cos θ_i, sin θ_i) at its tow point (x_i, y_i):
//   balance     F_ship(n, δ) + Σ_i (f_ix, f_iy, x_i f_iy − y_i f_ix) = 0        (X, Y, N at midship)
//   utilisation u = max( e(n), |δ|/δ_max, max_i F_i / A_i(θ_i) ),   least u over (n, δ, f_i)
// Utilisation of each actuator (assumptions, DNV-ST-0111's "thrust / capacity" for each):
//   engine  e(n) = T_0(n) / T_0(full) = (n / n_full)², the bollard thrust at this shaft
//           speed over the bollard thrust at full ahead (n > 0) or full astern (n < 0)
//           (both quadrants of propulsion.hpp give T ∝ n² at u_P = 0); the force it gives
//           at rest in a current is the model's X_P(n, u_P), so a current's inflow costs
//           shaft speed. n is limited to the telegraph's [full astern, full ahead].
//   rudder  |δ| / δ_max (Rudder::max_angle); its force is rudder.hpp's with the slipstream
//           of the propeller at n, so at rest it steers only with the engine ahead (or in
//           a current's cross-flow): the rudder is coupled to the engine, handled exactly
//           (the search is over (n, δ) together, below).
//   tug     F / A(θ), A(θ) = tug_available_force(tug, θ, U_c, Hs): its capability diagram
//           at the ship's speed through the water (at rest, the current's speed U_c; the
//           tug holds station in the same stream) and the env's Hs. A tug gives force only
//           where its diagram is > 0 (which carries a towline's sector: the bundled stern
//           and centre-lead-aft tables are 0 forward of 60°, bow tables abaft 120°), on
//           either side of the ship for a towline (bow, stern, centre lead aft), and only
//           into the ship's side for a tug alongside (pushes only: a tug at y >= 0, the
//           starboard side, pushes to port, θ in [−π, 0]).
// Method:
//   * Tugs: the reachable set of one tug on one side, {F e(θ): F <= A(θ)}, is replaced by
//     the polygon conv{0, A(θ_k) e(θ_k)} over kCapabilityTugSegments equal steps of θ
//     across the half circle plus the diagram's own direction nodes. Where A(θ) is
//     concave in θ, as in the bundled bow, stern and centre-lead-aft tables on one side
//     (their 60-90° ramp, which the tug file calls an interpolation artefact, included:
//     it is what the simulated tug gives), the set is convex and this is an inner polygon,
//     short of it by at most 1 − cos(Δθ/2) = 0.21 % (Δθ = 7.5°) between vertices. The
//     bundled alongside table (½ at 60° and 120°, 1 at 90°) is not convex: its polygon
//     over-reaches below 60° and above 120°, and there the exact evaluation (below)
//     reports the tug's true F/A(θ), above the LP's value. Each tug's side is a separate
//     case (2 per towline tug, 2^n combinations), so the union of the two sides, never
//     convex, is not taken as one set. F_i / A_i ≈ Σ_k λ_ik with f_i = Σ_k λ_ik p_ik, λ >= 0.
//   * Engine and rudder: F_ship is tabulated on a grid of (ν, δ), ν = n / n_full in equal
//     steps of [−1, 1] (the thrust, ρD²(k0 n²D² + k1 nD u_P + k2 u_P²), is smooth in n,
//     not in e, when a current gives u_P ≠ 0), δ in equal steps of δ_max, and interpolated
//     linearly on the two triangles of each cell, so that inside a triangle F_ship, |δ|
//     and the chord of e = ν² (above e by at most Δν²/4) are linear in its two
//     barycentric coordinates.
//   * Each triangle and side combination is then a small linear programme
//       min t  s.t.  F_ship(s) + Σ λ_ik q_ik = 0,  Σ_k λ_ik <= t,  |e|(s) <= t,
//                    |δ|(s)/δ_max <= t,  s in the triangle,  λ, s >= 0,
//     solved by a dense two-phase simplex with Bland's rule (written here: a few dozen
//     variables, no allocation; a general LP library would allocate in every call).
//     Triangles whose least possible max(e, |δ|/δ_max) exceeds the best utilisation found
//     (or max_utilisation) are skipped. A coarse grid is searched first, then twice a
//     window of 3 x 3 cells around the best, each time subdivided by refine_factor; in a
//     window a tug that pulls clearly to one side in the best allocation (> 5 % of its
//     force, > 15° off the centreline) is kept on that side.
//   * The allocation found is evaluated exactly: u is the largest of e(n), |δ|/δ_max and
//     each tug's F/A(θ) with A from its diagram at the exact direction; imbalance_b is
//     F_ship(n, δ) + Σ tug loads of that allocation (the interpolation error, of order
//     1e-4 of the rudder's force at the finest grid).
// Limits (stated, not hidden): the heading is given, as in a DP capability plot (a ship
// free to weathervane would choose it); an environment that only a set of (n, δ) smaller
// than the coarse grid's interpolation error can hold may be reported +inf; the least is
// global on the coarse grid and local within the windows. The engine has no power limit in
// propulsion.hpp, so its full-ahead bollard thrust is ρ K_T0 n² D⁴ at the telegraph's
// full-ahead rpm (KVLCC2: 8.7 MN), which is generous.
// Frames and units: b = body at midship (x forward, y starboard), n = earth NED; the
// heading psi clockwise from north; SI (N, N m, rad, rev/s).
#pragma once
#include <array>

#include <Eigen/Core>

#include "engine/tug.hpp"
#include "engine/vessel.hpp"

namespace offrisk::engine {

/// Most tugs the capability check allocates (the autopilot's kMaxTugs, autopilot.hpp).
constexpr int kCapabilityMaxTugs = 4;
/// Steps of θ over each half circle (side) for a tug's polygon: 7.5°, at most 0.21 % short.
constexpr int kCapabilityTugSegments = 24;

/// How finely the check searches. The defaults give engine steps of 1/16 → 1/576 of the
/// full shaft speed and rudder steps of 2.5° → 0.07°. Values outside the stated ranges
/// are clamped into them (steps to at most 64, refine_factor to at most 42: the grids are
/// fixed-size arrays), never an error: the options are the caller's, not user input.
struct CapabilityOptions {
  double utilisation_limit = 0.6;  ///< the limit `within_limit` is judged by [-], in (0, 1]; issue 12 default
  double max_utilisation = 1.0;    ///< allocations with any actuator above this are not searched [-], in (0, 1]
  int engine_steps = 16;           ///< coarse grid: steps of ν = n / n_full per direction (ahead, astern), >= 1
  int rudder_steps = 14;           ///< coarse grid: steps of δ per side, >= 1
  int refine_factor = 6;           ///< each refinement divides the cells by this, >= 1
  int refinements = 2;             ///< windows searched after the coarse grid, >= 0
};

/// What the check found. When no allocation balances the load within max_utilisation,
/// utilisation is +inf and the allocation fields are those of the idle ship (0).
struct CapabilityResult {
  /// Least, over all allocations, of the largest actuator utilisation [-], in [0, 1];
  /// +inf if no allocation balances X, Y and N within max_utilisation.
  double utilisation = 0.0;
  bool within_limit = false;       ///< utilisation <= options.utilisation_limit
  Eigen::Vector3d environment_b = Eigen::Vector3d::Zero();  ///< F_env: X [N], Y [N], N [N m] at midship, b
  Eigen::Vector3d imbalance_b = Eigen::Vector3d::Zero();    ///< F_ship + tugs of the allocation found [N, N, N m]
  double engine_fraction = 0.0;    ///< e, signed: bollard thrust fraction of full ahead (> 0) or full astern (< 0) [-]
  double rps = 0.0;                ///< n [rev/s], negative astern
  double rudder_angle_rad = 0.0;   ///< δ [rad], positive turns to starboard
  std::array<double, kCapabilityMaxTugs> tug_fraction{};       ///< F_i / A_i(θ_i) [-]
  std::array<double, kCapabilityMaxTugs> tug_force{};          ///< F_i [N], >= 0
  /// θ_i, direction of the force on the ship in b [rad]: 0 ahead, +π/2 to starboard.
  std::array<double, kCapabilityMaxTugs> tug_direction_rad{};
};

/// The least utilisation with which engine, rudder and tugs hold the vessel at rest at
/// heading heading_n [rad] in env (current, wind, waves; current_rate_n is ignored), by the
/// method of the file comment. tugs: nullable when n_tugs == 0; 0 <= n_tugs <=
/// kCapabilityMaxTugs (asserted). Precondition: an MMG or Abkowitz vessel from
/// finalize_vessel(), tug diagrams valid(). Pure, noexcept, no allocation; safe to call
/// concurrently on shared vessels and tugs; about 60 kB of stack. Cost (KVLCC2, one core):
/// 1-10 ms with one tug, 10-30 ms with two (four side combinations), 0.1-0.2 s with three
/// or four; least in calm. A max_utilisation below 1 (the limit a bisection tests) about
/// halves the cost of a load out of reach.
CapabilityResult static_capability(const Vessel& v, const Tug* tugs, int n_tugs,
                                   const Environment& env, double heading_n,
                                   const CapabilityOptions& options = {}) noexcept;

/// env with every magnitude times scale (>= 0): wind speed, current velocity and Hs; the
/// directions and Tp are kept. Each load then grows as scale² (the actuators' response
/// to it does not, which is what the check measures). Pure.
Environment scaled_environment(const Environment& env, double scale) noexcept;

/// static_capability(v, tugs, n_tugs, scaled_environment(env, scale), heading_n, options)
/// .utilisation: the function a bisection along an environment ray needs.
double capability_utilisation(const Vessel& v, const Tug* tugs, int n_tugs, const Environment& env,
                              double heading_n, double scale, const CapabilityOptions& options = {}) noexcept;

}  // namespace offrisk::engine
