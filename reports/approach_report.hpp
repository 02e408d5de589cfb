// Formatting of one approach run: the Outcome as text and as JSON (docs/cli.md keys), and the
// decimated trace as CSV with unit-carrying headers. Pure functions (fmt), no I/O.
#pragma once
#include <string>
#include <vector>

#include "engine/approach.hpp"

namespace offrisk::reports {

/// One JSON object: status, reason, min_distance_m, impact_speed_mps,
/// impact_normal_speed_mps, impact_energy_J (null without a collision), the same for the
/// first domain entry (near_miss_*), time_to_connect_s, peak_hawser_tension_N,
/// max_tug_force_fraction, per-tug mean/max fractions, max_engine_fraction,
/// max_rudder_deg, stayed_in_area, end_time_s, and `conduct` (conduct_json).
std::string outcome_json(const engine::Outcome& o, int n_tugs);
std::string outcome_text(const engine::Outcome& o, int n_tugs);

/// The mooring master's conduct (engine/conduct.hpp) as one JSON object: duration_s; for
/// each count (telegraph_changes, engine_reversals, tug_on_off_cycles, tug_order_changes,
/// flip_backs) the count and <count>_per_hour; rudder_at_limit_fraction;
/// cross_track_rms_m, cross_track_max_m, speed_error_rms_mps, speed_error_max_mps.
std::string conduct_json(const engine::Conduct& c);
/// The same as lines of text, per hour.
std::string conduct_text(const engine::Conduct& c);

/// The trace as CSV: time_s, x_m, y_m, heading_deg, u_mps, v_mps, r_degps, rpm,
/// rudder_deg, telegraph, rudder_order_deg, tug<i>_force_kN, tug<i>_direction_deg,
/// hawser_tension_kN, distance_to_go_m.
std::string approach_trace_csv(const std::vector<engine::TraceSample>& trace, int n_tugs);

}  // namespace offrisk::reports
