// The mooring hawser of tandem offloading: a nylon rope between the facility's hawser point
// (stern chock of an FPSO, or a CALM buoy's hawser arm) and the tanker's bow chock
// (docs/physics.md §5). Peak hawser tension is an outcome of a run.
//
// Model (quasi-static, no rope dynamics; the rope's weight and catenary are neglected):
//   d = |p_F − p_C|                        distance between the chocks, in n [m]
//   ε = d / L − 1                          strain of the unstretched length L [-]
//   T(ε) = 0 for ε <= 0 (slack), else the load-elongation table, linear between its points,
//          continued beyond its last point with its last segment's slope (a rope stretched
//          past its table keeps pulling harder, so the break test below still fires)
//   break: T > breaking load  ⇒  broken, and T = 0 from then on (update_hawser)
//   force on the tanker: T along the unit vector from the bow chock C to the facility point F,
//          rotated into b; N = x_C Y − y_C X about midship (hawser_force_b)
// Nylon stiffens with strain, so the table is convex; the bundled 21" double-braid nylon
// curve and its assumptions are in scenarios/hawsers/nylon_21in.toml.
//
// Frames and units: n = earth NED; b = body (x forward, y starboard, origin at MIDSHIP) of
// the tanker, State [x_n, y_n, psi, u, v, r] as engine/vessel.hpp. SI: m, N, N m, rad.
#pragma once
#include <Eigen/Core>

#include "engine/table.hpp"
#include "engine/vessel.hpp"

namespace offrisk::engine {

/// The read-only model of one hawser.
struct Hawser {
  double length = 0.0;   ///< L, unstretched length chock to chock [m], > 0
  Table1d tension;       ///< strain ε [-] → tension T [N]; x from 0 increasing, y from 0 non-decreasing, >= 2 points
  double breaking_load = 0.0;  ///< MBL [N], > 0: the line parts when T exceeds it
  /// The tension the crew let go at, watching the load cell [N]; 0: none (they ride it out).
  double working_limit = 0.0;
};

/// Tension [N] of the hawser when its chocks are distance_between_chocks [m] apart: 0 when
/// slack (d <= L), the table for ε = d/L − 1 within it, its last slope beyond. Ignores the
/// break (see HawserState). Pure, noexcept, no allocation.
double hawser_tension(const Hawser& h, double distance_between_chocks) noexcept;

/// What evolves in time for the hawser.
struct HawserState {
  bool connected = false;    ///< made fast at both ends (set by the scenario's connection event)
  bool broken = false;       ///< parted: no tension for the rest of the run
  double peak_tension = 0.0; ///< largest tension seen while connected [N], incl. the one that broke it
};

/// What one update reports.
struct HawserStep {
  double tension = 0.0;    ///< tension acting after the update [N]: 0 if disconnected or broken
  bool broke_now = false;  ///< true in the one update in which the line parted
};

/// Updates s at the chock distance of the end of a time step [m]: records the peak and
/// parts the line when the tension exceeds the breaking load. Call once per step.
HawserStep update_hawser(const Hawser& h, HawserState& s, double distance_between_chocks) noexcept;

/// Distance [m] between the tanker's chock chock_b (b, from midship [m]) with the tanker in
/// state x and the facility's hawser point facility_point_n (n [m]).
double chock_distance(const State& x, const Eigen::Vector2d& chock_b,
                      const Eigen::Vector2d& facility_point_n) noexcept;

/// Load of the hawser on the tanker [X N, Y N, N N m] in b about midship: the tension at
/// the present chock distance, pulling the chock towards the facility point. Zero when the
/// hawser is not connected, is broken or is slack. Pure, noexcept, no allocation: safe to
/// call in every RK4 stage (the break itself is decided by update_hawser once per step).
Eigen::Vector3d hawser_force_b(const Hawser& h, const HawserState& s, const State& x,
                               const Eigen::Vector2d& chock_b,
                               const Eigen::Vector2d& facility_point_n) noexcept;

}  // namespace offrisk::engine
