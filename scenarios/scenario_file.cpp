// Scenario files: one approach or departure run; see scenario_file.hpp and README.md.
#include "scenarios/scenario_file.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include <fmt/format.h>

#include "engine/shallow_water.hpp"
#include "engine/units.hpp"
#include "scenarios/facility_file.hpp"
#include "scenarios/failure_keys.hpp"
#include "scenarios/hawser_file.hpp"
#include "scenarios/toml_reader.hpp"
#include "scenarios/tug_file.hpp"
#include "scenarios/vessel_file.hpp"

namespace offrisk::scenarios {
namespace {

namespace eng = offrisk::engine;
using toml_reader::Range;
using toml_reader::Section;
using toml_reader::referenced;

const Range kPositive{0.0, toml_reader::kInf, false, false};
const Range kNonNegative{0.0, toml_reader::kInf, true, false};
const Range kAngle{-360.0, 360.0, true, true};

void read_environment(Section& root, eng::Vessel& vessel, eng::ApproachCase& run) {
  auto s = root.table("environment", true);
  if (!s) return;
  eng::Environment& env = run.env;
  env.wind_speed = s->number("wind_speed_knots", kNonNegative).value_or(0.0) * eng::kKnot;
  env.wind_from = s->number("wind_from_deg", kAngle).value_or(0.0) * eng::kDeg;
  const double current = s->number("current_speed_knots", kNonNegative).value_or(0.0) * eng::kKnot;
  const double towards = s->number("current_towards_deg", kAngle).value_or(0.0) * eng::kDeg;
  env.current_n = {current * std::cos(towards), current * std::sin(towards)};
  env.hs = s->number("hs_m", kNonNegative).value_or(0.0);
  env.tp = s->number("tp_s", kPositive).value_or(10.0);
  env.waves_from = s->number("waves_from_deg", kAngle).value_or(0.0) * eng::kDeg;
  if (const auto depth = s->optional_number("water_depth_m", kPositive)) {
    if (*depth <= vessel.draught) {
      // {} is the shortest form that reads back: std::to_string printed 1e308 as 309 digits
      s->problem_at("water_depth_m", fmt::format("out of range (got {}, expected > the vessel's draught {})", *depth,
                                                 vessel.draught));
    } else {
      eng::apply_shallow_water(vessel, *depth);
    }
  }
  // gusts (engine/gust.hpp): off unless asked for, so every other scenario runs as before
  if (const auto spectrum = s->optional_choice("gust_spectrum", {"none", "froya"}))
    run.gust.spectrum = *eng::gust_spectrum_from_name(*spectrum);
  if (const auto seed = s->optional_integer("gust_seed", 0)) {
    if (run.gust.spectrum == eng::GustSpectrum::kNone)
      s->problem_at("gust_seed", "a seed without gusts (got gust_seed, expected gust_spectrum = \"froya\" beside it)");
    run.gust.seed = static_cast<std::uint64_t>(*seed);
  }
  // wave groups (engine/slow_drift.hpp): the mean drift modulated, off unless asked for
  if (const toml::node* n = s->find("wave_groups")) {
    if (const auto b = n->value<bool>()) run.wave_groups.on = *b;
    else s->problem_at("wave_groups", "wrong type (got " + toml_reader::describe(*n) + ", expected true or false)");
  }
  if (const auto seed = s->optional_integer("wave_groups_seed", 0)) {
    if (!run.wave_groups.on)
      s->problem_at("wave_groups_seed", "a seed without wave groups (got wave_groups_seed, expected wave_groups = true beside it)");
    run.wave_groups.seed = static_cast<std::uint64_t>(*seed);
  }
  s->finish();
}

void read_approach(Section& root, eng::ApproachScenario& a) {
  auto s = root.table("approach", true);
  if (!s) return;
  const auto kind = s->choice("kind", {"approach", "departure"});
  a.kind = kind && *kind == "departure" ? eng::ScenarioKind::kDeparture : eng::ScenarioKind::kApproach;
  a.track_angle_f = s->number("track_angle_deg", kAngle).value_or(0.0) * eng::kDeg;
  if (a.kind == eng::ScenarioKind::kApproach) {
    a.start_distance = s->number("start_distance_m", kPositive).value_or(1.0);
    a.start_speed = s->number("start_speed_knots", kNonNegative).value_or(0.0) * eng::kKnot;
    const auto d = s->numbers("speed_distance_m", kNonNegative, 2);
    const auto u = s->numbers("speed_knots", kNonNegative, 2);
    if (d && u && toml_reader::check_strictly_monotonic(*s, "speed_distance_m", *d) &&
        toml_reader::check_same_length(*s, "speed_distance_m", d->size(), "speed_knots", u->size())) {
      a.speed_by_distance.x = *d;
      a.speed_by_distance.y = *u;
      for (double& v : a.speed_by_distance.y) v *= eng::kKnot;
    }
    a.tug_fast_distance = s->number("tug_fast_distance_m", kNonNegative).value_or(0.0);
    a.connect_tolerance = s->number("connect_tolerance_m", kPositive).value_or(1.0);
    a.connect_speed = s->number("connect_speed_knots", kPositive).value_or(1.0) * eng::kKnot;
    // 15 t: the pull of a bow-mooring pick-up (traction) winch, OCIMF "Recommendations for
    // Equipment Employed in the Bow Mooring of Conventional Tankers at Single Point
    // Moorings" (assumption of the value for this tanker)
    a.connect_max_tension = s->optional_number("connect_max_tension_kN", kNonNegative).value_or(147.1) * 1e3;
    a.hold_duration = s->number("hold_duration_s", kNonNegative).value_or(0.0);
    a.abort_cross_track = s->optional_number("abort_cross_track_m", kNonNegative).value_or(0.0);
    a.abort_corridor = s->optional_number("abort_corridor_deg", Range{0.0, 60.0, true, true}).value_or(0.0) * eng::kDeg;
    a.abort_after = s->optional_number("abort_after_s", kNonNegative).value_or(0.0);
    a.abort_missed_by = s->optional_number("abort_missed_by_m", kNonNegative).value_or(0.0);
    s->forbid("depart_distance_m", "only for kind = \"departure\"");
    s->forbid("depart_speed_knots", "only for kind = \"departure\"");
  } else {
    a.depart_distance = s->number("depart_distance_m", kPositive).value_or(1.0);
    a.depart_speed = s->number("depart_speed_knots", kPositive).value_or(1.0) * eng::kKnot;
    for (const char* k : {"start_distance_m", "start_speed_knots", "speed_distance_m", "speed_knots",
                          "tug_fast_distance_m", "connect_tolerance_m", "connect_speed_knots", "connect_max_tension_kN", "hold_duration_s",
                          "abort_cross_track_m", "abort_corridor_deg", "abort_after_s", "abort_missed_by_m"}) {
      s->forbid(k, "only for kind = \"approach\"");
    }
  }
  if (const toml::node* stopped = s->find("engine_stopped")) {
    if (const auto b = stopped->value<bool>()) {
      a.engine_available = !*b;
    } else {
      s->problem_at("engine_stopped", "wrong type (got " + toml_reader::describe(*stopped) + ", expected true or false)");
    }
  }
  a.area_radius = s->number("area_radius_m", kPositive).value_or(1.0);
  a.dt = s->number("time_step_s", toml_reader::kTimeStep).value_or(0.5);
  if (const auto i = s->optional_choice("integrator", {"rk4", "adaptive"}))
    a.integrator = *i == "adaptive" ? eng::Integrator::kAdaptive : eng::Integrator::kRk4;
  a.max_duration = s->number("max_duration_s", toml_reader::kMaxDuration).value_or(1.0);
  a.trace_interval = s->optional_number("trace_interval_s", kPositive).value_or(10.0);
  s->finish();
}

void read_autopilot(Section& root, eng::AutopilotParams& p) {
  // defaults: assumptions, documented in scenarios/README.md (Scenario files)
  p.max_error << 25.0, 25.0, 3.0 * eng::kDeg, 0.5 * eng::kKnot, 0.25 * eng::kKnot, 0.05 * eng::kDeg;
  p.max_force << 250e3, 500e3, 80e6;
  p.design_speed = 2.0 * eng::kKnot;
  p.control_interval = 2.0;
  p.engine_interval = 200.0;
  p.rudder_interval = 10.0;
  p.tug_interval = 30.0;
  p.rudder_step = 5.0 * eng::kDeg;
  p.tug_force_step = 0.02;
  p.tug_direction_step = 5.0 * eng::kDeg;
  p.stern_tug_holdback = 2.0 * eng::kTonneForce;
  p.hold_tug_holdback = 25.0 * eng::kTonneForce;
  p.stern_tug_max_angle = 60.0 * eng::kDeg;
  p.hold_tug_max_angle = 30.0 * eng::kDeg;
  p.tug_side_change_fraction = 0.5;
  auto s = root.table("autopilot", false);
  if (!s) return;
  const auto set = [&](const char* key, double& field, double unit) {
    if (const auto v = s->optional_number(key, kPositive)) field = *v * unit;
  };
  set("max_along_error_m", p.max_error[0], 1.0);
  set("max_cross_error_m", p.max_error[1], 1.0);
  set("max_heading_error_deg", p.max_error[2], eng::kDeg);
  set("max_speed_error_knots", p.max_error[3], eng::kKnot);
  set("max_sway_speed_knots", p.max_error[4], eng::kKnot);
  set("max_yaw_rate_deg_per_s", p.max_error[5], eng::kDeg);
  set("max_surge_force_kN", p.max_force[0], 1e3);
  set("max_sway_force_kN", p.max_force[1], 1e3);
  set("max_yaw_moment_kNm", p.max_force[2], 1e3);
  set("design_speed_knots", p.design_speed, eng::kKnot);
  set("control_interval_s", p.control_interval, 1.0);
  set("engine_order_interval_s", p.engine_interval, 1.0);
  set("rudder_order_interval_s", p.rudder_interval, 1.0);
  set("tug_order_interval_s", p.tug_interval, 1.0);
  set("rudder_step_deg", p.rudder_step, eng::kDeg);
  set("tug_force_step_fraction", p.tug_force_step, 1.0);
  set("tug_direction_step_deg", p.tug_direction_step, eng::kDeg);
  if (const auto v = s->optional_number("stern_tug_holdback_tonnes", kNonNegative)) {
    p.stern_tug_holdback = *v * eng::kTonneForce;
  }
  if (const auto v = s->optional_number("hold_tug_holdback_tonnes", kNonNegative)) {
    p.hold_tug_holdback = *v * eng::kTonneForce;
  }
  set("stern_tug_max_angle_deg", p.stern_tug_max_angle, eng::kDeg);
  set("hold_tug_max_angle_deg", p.hold_tug_max_angle, eng::kDeg);
  if (const auto v = s->optional_number("tug_side_change_fraction", kNonNegative)) p.tug_side_change_fraction = *v;
  set("surge_filter_time_s", p.surge_filter_time, 1.0);
  set("tug_yaw_filter_time_s", p.tug_yaw_filter_time, 1.0);
  if (const auto v = s->optional_number("tug_yaw_dead_zone_fraction", kNonNegative)) p.tug_yaw_dead_zone = *v;
  if (const auto v = s->optional_number("order_dead_band_steps", kNonNegative)) p.order_dead_band = *v;
  if (const auto v = s->optional_number("rudder_dead_band_steps", kNonNegative)) p.rudder_dead_band = *v;
  if (const auto v = s->optional_number("tug_direction_dead_band_steps", kNonNegative)) p.tug_direction_dead_band = *v;
  set("engine_dwell_s", p.engine_dwell, 1.0);
  set("reversal_dwell_s", p.reversal_dwell, 1.0);
  set("stern_tug_max_fraction", p.stern_tug_max_fraction, 1.0);
  set("side_change_dwell_s", p.side_change_dwell, 1.0);
  set("take_back_dwell_s", p.take_back_dwell, 1.0);
  if (const auto v = s->optional_number("take_back_steps", kNonNegative)) p.take_back_steps = *v;
  set("rudder_min_moment_fraction", p.rudder_min_moment_fraction, 1.0);
  set("rudder_min_inflow_knots", p.rudder_min_inflow, eng::kKnot);
  set("hold_closing_speed_knots", p.hold_closing_speed, eng::kKnot);
  if (const auto v = s->optional_integer("kick_steps", 0)) {
    if (*v > 4) s->problem_at("kick_steps", fmt::format("out of range (got {}, expected 0 to 4: stop + 4 is full ahead)", *v));
    else p.kick_step = static_cast<int>(*v);
  }
  set("kick_duration_s", p.kick_duration, 1.0);
  set("kick_interval_s", p.kick_interval, 1.0);
  set("kick_heading_error_deg", p.kick_heading_error, eng::kDeg);
  set("speed_kick_interval_s", p.speed_kick_interval, 1.0);
  set("speed_kick_max_s", p.speed_kick_max, 1.0);
  if (const auto v = s->optional_number("drift_allowance_time_s", kNonNegative)) p.drift_time = *v;
  set("drift_allowance_max_deg", p.drift_max, eng::kDeg);
  set("drift_allowance_min_speed_knots", p.drift_min_speed, eng::kKnot);
  if (const auto v = s->optional_number("tug_only_gain_fraction", Range{0.0, 1.0, false, true})) p.tug_only_gain = *v;
  if (const auto r = s->optional_choice("quarter_tug_role", {"share", "standby"})) p.quarter_tug_standby = *r == "standby";
  s->finish();
}

// [failure]: the failure of this run and the parameters of every failure model (defaults
// in engine/failure.hpp, assumptions)
void read_failure(Section& root, eng::FailureSpec& f, std::size_t tugs) {
  auto s = root.table("failure", false);
  if (!s) return;
  if (const auto type = s->optional_choice("type", {"none", "engine", "rudder", "rudder_hard_over", "human",
                                                    "tug", "squall", "tide_rip", "blackout"})) {
    f.type = *eng::failure_from_name(*type);
  }
  f.at_distance = s->optional_number("at_distance_m", kNonNegative);
  f.at_time = s->optional_number("at_time_s", kNonNegative);
  if (f.type != eng::FailureType::kNone && !f.at_distance && !f.at_time) {
    s->missing("at_distance_m", "a number >= 0, or at_time_s");
  }
  read_failure_parameters(*s, f.p);
  // the tug that loses its line must be one of this scenario's
  if (s->has("tug_index") && static_cast<std::size_t>(f.p.tug) >= tugs)
    s->problem_at("tug_index", fmt::format("no such tug (got {}, expected {}: the scenario has {} [[tug]])", f.p.tug,
                                           tugs == 0 ? std::string("no tug_index") : fmt::format("0 to {}", tugs - 1),
                                           tugs));
  s->finish();
}

std::vector<Problem> read_scenario(const std::filesystem::path& path, Scenario& out) {
  return toml_reader::read_file(path, [&](Section& root) {
    out.name = root.string("name", true).value_or("");
    root.string("description", false);
    eng::ApproachModel& m = out.model;
    const auto vessel = referenced(root, "vessel", true, [](const auto& p) { return load_vessel(p); });
    const auto facility = referenced(root, "facility", true, [](const auto& p) { return load_facility(p); });
    const auto hawser = referenced(root, "hawser", false, [](const auto& p) { return load_hawser(p); });
    if (vessel) m.vessel = *vessel;
    if (facility) m.facility = *facility;
    if (hawser) m.hawser = *hawser;
    const double L = m.vessel.length;
    m.bow_chock_b = {root.optional_number("bow_chock_x_m").value_or(0.5 * L), 0.0};
    m.outline_b = eng::tanker_outline(m.vessel.length, m.vessel.beam);
    if (const auto tugs = root.tables("tug", false)) {
      if (tugs->size() > static_cast<std::size_t>(eng::kMaxTugs)) {
        root.problem_at("tug", "too many tugs (got " + std::to_string(tugs->size()) + ", expected at most " +
                                   std::to_string(eng::kMaxTugs) + ")");
      }
      for (Section t : *tugs) {
        const auto spec = referenced(t, "file", true, [](const auto& p) { return load_tug(p); });
        const auto how = t.choice("attachment", {"bow", "stern", "centre_lead_aft", "alongside"});
        const auto ax = t.optional_number("attach_x_m");
        const auto ay = t.optional_number("attach_y_m");
        if (spec && how) {
          const eng::TugAttachment a = *tug_attachment_from_name(*how);
          if (!spec->works(a)) {
            t.problem_at("attachment", "the tug file has no table for it (got \"" + *how +
                                           "\", expected an attachment the tug file describes)");
          } else {
            Eigen::Vector2d at = default_attach_point(a, L, m.vessel.beam);
            if (ax) at.x() = *ax;
            if (ay) at.y() = *ay;
            m.tugs.push_back(make_fast(*spec, a, at));
          }
        }
        t.finish();
      }
    }
    read_environment(root, m.vessel, out.run);
    read_approach(root, m.scenario);
    read_autopilot(root, m.autopilot);
    read_failure(root, out.run.failure, m.tugs.size());
  });
}

}  // namespace

Scenario load_scenario(const std::filesystem::path& path) {
  Scenario s;
  std::vector<Problem> problems = read_scenario(path, s);
  if (problems.empty() && !eng::design_autopilot(s.model.vessel, s.model.autopilot, s.model.design)) {
    problems.push_back({path.string(), 1, 1, "autopilot",
                        "no stabilising LQ gain for these weights (expected a stabilisable design)"});
  }
  if (!problems.empty()) throw InputError(std::move(problems));
  return s;
}

std::vector<Problem> check_scenario_file(const std::filesystem::path& path) {
  try {
    load_scenario(path);
  } catch (const InputError& e) {
    return e.problems();
  }
  return {};
}

}  // namespace offrisk::scenarios
