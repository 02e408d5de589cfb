// Failure-model keys; see failure_keys.hpp.
#include "scenarios/failure_keys.hpp"

#include <cmath>

#include <fmt/format.h>

#include "engine/autopilot.hpp"
#include "engine/units.hpp"

namespace offrisk::scenarios {

void read_failure_parameters(toml_reader::Section& s, engine::FailureParams& p) {
  namespace eng = offrisk::engine;
  using toml_reader::Range;
  const Range kPositive{0.0, toml_reader::kInf, false, false};
  const Range kNonNegative{0.0, toml_reader::kInf, true, false};
  const Range kAngle{-360.0, 360.0, true, true};
  const auto set = [&](const char* key, double& field, double unit, Range r) {
    if (const auto v = s.optional_number(key, r)) field = *v * unit;
  };
  set("detection_delay_s", p.detection_delay, 1.0, kNonNegative);
  set("clear_time_s", p.clear_time, 1.0, kPositive);
  set("human_delay_s", p.human_delay, 1.0, kPositive);
  if (const auto i = s.optional_number("tug_index", Range{0.0, eng::kMaxTugs - 1.0, true, true})) {
    if (*i != std::floor(*i))
      s.problem_at("tug_index", fmt::format("not an integer (got {}, expected 0 to {})", *i, eng::kMaxTugs - 1));
    else
      p.tug = static_cast<int>(*i);
  }
  set("squall_peak_knots", p.squall_peak_speed, eng::kKnot, kNonNegative);
  set("squall_from_deg", p.squall_from, eng::kDeg, kAngle);
  set("squall_rise_s", p.squall_rise_time, 1.0, kPositive);
  set("squall_hold_s", p.squall_hold_time, 1.0, kNonNegative);
  set("tide_rip_speed_change_knots", p.tide_rip_speed_change, eng::kKnot, Range{-20.0, 20.0, true, true});
  set("tide_rip_turn_deg", p.tide_rip_turn, eng::kDeg, kAngle);
  set("tide_rip_time_s", p.tide_rip_time, 1.0, kPositive);
}

}  // namespace offrisk::scenarios
