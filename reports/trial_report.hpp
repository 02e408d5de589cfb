// Formatting of trial and load results for the terminal, --json and --trace CSV.
// Pure functions from engine result structs to text (fmt); no I/O. Keys and column
// headers carry units (docs/cli.md).
#pragma once
#include <string>
#include <vector>

#include "engine/trials.hpp"
#include "engine/vessel.hpp"

namespace offrisk::reports {

/// JSON object of a turning trial (docs/cli.md keys: advance_m, transfer_m, ...).
std::string turning_json(const engine::TurningResult& r, double length_m, double rudder_rad);
std::string turning_text(const engine::TurningResult& r, double length_m, double rudder_rad);
std::string zigzag_json(const engine::ZigzagResult& r, double delta_rad, double psi_rad, bool port_first);
std::string zigzag_text(const engine::ZigzagResult& r, double delta_rad, double psi_rad, bool port_first);
std::string stopping_json(const engine::StoppingResult& r, double length_m);
std::string stopping_text(const engine::StoppingResult& r, double length_m);

/// The time series of a trial as CSV with a unit-carrying header.
std::string trial_trace_csv(const std::vector<engine::TrialSample>& trace);

/// Static loads by source on a vessel at rest, and their total.
struct LoadBreakdown {
  engine::Loads wind, current, waves;  ///< each in b at midship [N, N, N m]
  double length_pp = 0.0;              ///< lever for the fore/aft split [m]
};
std::string loads_json(const LoadBreakdown& b);
std::string loads_text(const LoadBreakdown& b);

}  // namespace offrisk::reports
