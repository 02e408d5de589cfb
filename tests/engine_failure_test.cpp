// engine/failure: each failure's effect on a run, the emergency procedure, and robustness.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

#include "engine/approach.hpp"
#include "engine/failure.hpp"
#include "engine/units.hpp"
#include "scenarios/scenario_file.hpp"
#include "tests/support.hpp"

using namespace offrisk::engine;
using offrisk::testing::source_path;

namespace {

offrisk::scenarios::Scenario bundled_case(const char* stem) {
  return offrisk::scenarios::load_scenario(source_path(std::string("scenarios/cases/") + stem + ".toml"));
}

struct Run {
  Outcome out;
  std::vector<TraceSample> trace;
};

Run run_with(const offrisk::scenarios::Scenario& sc, FailureType type, double at_distance,
             double trace_interval = 2.0) {
  ApproachModel m = sc.model;
  m.scenario.trace_interval = trace_interval;
  ApproachCase c = sc.run;
  c.failure.type = type;
  c.failure.at_distance = at_distance;
  Run r;
  r.out = simulate_approach(m, c, &r.trace);
  return r;
}

}  // namespace

TEST_SUITE("engine/failure") {
  TEST_CASE("failure names round-trip and unknown names are refused") {
    for (const FailureType t : {FailureType::kEngine, FailureType::kRudder, FailureType::kRudderHardOver,
                                FailureType::kHuman, FailureType::kTug, FailureType::kSquall,
                                FailureType::kTideRip, FailureType::kBlackout}) {
      CHECK(failure_from_name(failure_name(t)) == t);
    }
    CHECK_FALSE(failure_from_name("meteor"));
  }

  TEST_CASE("after an engine failure the shaft runs down to rest at the engine's rate and stays there") {
    const auto sc = bundled_case("calm");
    const Run r = run_with(sc, FailureType::kEngine, 1000.0);
    REQUIRE(r.out.failure_time);
    const double rate = sc.model.vessel.engine.rate;
    double previous = -1.0;
    bool stopped = false;
    for (const TraceSample& t : r.trace) {
      if (t.t < *r.out.failure_time) continue;
      if (previous >= 0.0) CHECK(std::abs(t.rps) <= std::abs(previous) + 1e-12);  // never up again
      if (previous >= 0.0) CHECK(std::abs(previous) - std::abs(t.rps) <= rate * 2.0 + 1e-12);  // rate limit over 2 s
      previous = std::abs(t.rps);
      if (t.rps == 0.0) stopped = true;
    }
    CHECK(stopped);
    CHECK(r.trace.back().rps == 0.0);
  }

  TEST_CASE("a rudder failure freezes the rudder and a runaway puts it hard over") {
    const auto sc = bundled_case("onshore_wind");
    const Run stuck = run_with(sc, FailureType::kRudder, 1000.0);
    const Run hard = run_with(sc, FailureType::kRudderHardOver, 1000.0);
    REQUIRE(stuck.out.failure_time);
    double angle = 0.0;
    bool first = true;
    for (const TraceSample& t : stuck.trace) {
      if (t.t <= *stuck.out.failure_time) continue;
      if (first) angle = t.rudder, first = false;
      CHECK(t.rudder == angle);
    }
    CHECK(std::abs(hard.trace.back().rudder) == doctest::Approx(sc.model.vessel.rudder.max_angle));
  }

  TEST_CASE("a human slip gives late orders, then the wrong telegraph order, then the right one") {
    const auto sc = bundled_case("calm");
    const Run r = run_with(sc, FailureType::kHuman, 1000.0);
    REQUIRE(r.out.failure_time);
    CHECK_FALSE(r.out.abort_time);  // a slip is corrected, not aborted
    const double t0 = *r.out.failure_time, delay = sc.run.failure.p.human_delay;
    int wrong = 0;
    const TraceSample* at_failure = nullptr;
    for (const TraceSample& t : r.trace) {
      if (t.t >= t0 && !at_failure) at_failure = &t;
      if (t.t >= t0 && t.t < t0 + delay) {  // late: the orders stay as they were
        CHECK(t.telegraph_intended == at_failure->telegraph_intended);
        CHECK(t.rudder_order == at_failure->rudder_order);
      } else if (t.t >= t0 + delay && t.t < t0 + 2.0 * delay) {  // wrong: the other way
        const int stop = telegraph_index(Telegraph::kStop);
        const int expected = t.telegraph_intended == stop ? telegraph_index(Telegraph::kDeadSlowAhead)
                                                          : kTelegraphSteps - 1 - t.telegraph_intended;
        CHECK(t.telegraph == expected);
        ++wrong;
      } else if (t.t >= t0 + 2.0 * delay) {
        CHECK(t.telegraph == t.telegraph_intended);
      }
    }
    CHECK(wrong > 10);
  }

  TEST_CASE("a tug whose line parts gives no force from then on") {
    const auto sc = bundled_case("onshore_wind");
    const Run r = run_with(sc, FailureType::kTug, 1000.0);
    REQUIRE(r.out.failure_time);
    for (const TraceSample& t : r.trace) {
      if (t.t > *r.out.failure_time) CHECK(t.tug_force[0] == 0.0);
    }
  }

  TEST_CASE("a squall ramps the wind up to its peak and a tide rip changes the current") {
    const auto sc = bundled_case("calm");
    const FailureParams& p = sc.run.failure.p;
    const Run squall = run_with(sc, FailureType::kSquall, 1000.0);
    REQUIRE(squall.out.failure_time);
    double peak = 0.0;
    for (const TraceSample& t : squall.trace) {
      const double tau = t.t - *squall.out.failure_time;
      if (tau >= 0.0 && tau <= p.squall_rise_time) {  // linear ramp from calm
        CHECK(t.wind_speed == doctest::Approx(p.squall_peak_speed * tau / p.squall_rise_time).epsilon(1e-9));
      }
      peak = std::max(peak, t.wind_speed);
    }
    if (squall.trace.back().t - *squall.out.failure_time > p.squall_rise_time) {
      CHECK(peak == doctest::Approx(p.squall_peak_speed));
    }
    const Run rip = run_with(sc, FailureType::kTideRip, 1000.0);
    REQUIRE(rip.out.failure_time);
    for (const TraceSample& t : rip.trace) {
      const double tau = t.t - *rip.out.failure_time;
      if (tau < 0.0) CHECK(t.current_speed == 0.0);
      if (tau >= p.tide_rip_time) CHECK(t.current_speed == doctest::Approx(p.tide_rip_speed_change));
    }
  }

  TEST_CASE("a blackout loses both the engine and the rudder") {
    const auto sc = bundled_case("calm");
    const Run r = run_with(sc, FailureType::kBlackout, 1000.0);
    REQUIRE(r.out.failure_time);
    double angle = 0.0;
    bool first = true;
    for (const TraceSample& t : r.trace) {
      if (t.t <= *r.out.failure_time) continue;
      if (first) angle = t.rudder, first = false;
      CHECK(t.rudder == angle);
    }
    CHECK(r.trace.back().rps == 0.0);
  }

  TEST_CASE("the mooring master aborts after the detection delay and the run ends clear") {
    const auto sc = bundled_case("onshore_wind");
    const Run r = run_with(sc, FailureType::kEngine, 300.0);
    REQUIRE(r.out.failure_time);
    REQUIRE(r.out.abort_time);
    CHECK(*r.out.abort_time - *r.out.failure_time == doctest::Approx(sc.run.failure.p.detection_delay).epsilon(0.05));
    CHECK(r.out.status == RunStatus::kAbortedClear);  // the stern tug holds her off
  }

  TEST_CASE("a departure fails when its bow has backed away to the failure's distance from the connection point") {
    const auto sc = bundled_case("departure");
    const Run r = run_with(sc, FailureType::kEngine, 150.0);
    REQUIRE(r.out.failure_time);
    CHECK(*r.out.failure_time > 0.0);
    // the trace sample before the failure is short of 150 m, the one after it past it
    const TraceSample* before = nullptr;
    const TraceSample* after = nullptr;
    for (const TraceSample& t : r.trace) {
      if (t.t < *r.out.failure_time) before = &t;
      if (t.t >= *r.out.failure_time && !after) after = &t;
    }
    REQUIRE(before);
    REQUIRE(after);
    CHECK(before->distance_to_go < 150.0);
    CHECK(after->distance_to_go >= 150.0 - 1.0);  // within a step's travel at under 1 kn
    // and a position it never backs away to is never reached
    const Run never = run_with(sc, FailureType::kEngine, 1.0e6);
    CHECK(!never.out.failure_time);
  }

  TEST_CASE("after an engine failure without tugs a tanker faster at the failure never hits more slowly") {
    // the tanker carries its way onto the FPSO in the onshore weather: along the track the
    // speeds of two runs from the failure on never cross, so the order of the speeds at the
    // failure is the order of the impact speeds (the mooring master's orders before the
    // failure decide those speeds, not this test)
    auto sc = bundled_case("onshore_wind");
    sc.model.tugs.clear();
    std::vector<std::pair<double, double>> at_failure_and_impact;
    for (const double k : {0.5, 1.0, 1.5, 2.0, 3.0}) {
      ApproachModel m = sc.model;
      for (double& u : m.scenario.speed_by_distance.y) u *= k;
      m.scenario.start_speed *= k;
      m.scenario.trace_interval = m.scenario.dt;
      ApproachCase c = sc.run;
      c.failure.type = FailureType::kEngine;
      c.failure.at_distance = 300.0;
      std::vector<TraceSample> trace;
      const Outcome o = simulate_approach(m, c, &trace);
      CAPTURE(k);
      REQUIRE(o.collision);
      REQUIRE(o.failure_time);
      double u_fail = 0.0;
      for (const TraceSample& t : trace)
        if (t.t <= *o.failure_time) u_fail = t.u;
      at_failure_and_impact.emplace_back(u_fail, o.collision->speed);
    }
    std::sort(at_failure_and_impact.begin(), at_failure_and_impact.end());
    for (std::size_t i = 1; i < at_failure_and_impact.size(); ++i) {
      CAPTURE(at_failure_and_impact[i - 1].first);
      CAPTURE(at_failure_and_impact[i].first);
      CHECK(at_failure_and_impact[i].second >= at_failure_and_impact[i - 1].second);
    }
  }

  TEST_CASE("no failure makes a run hang, even in a 70 kn squall or a 5 kn current") {
    auto sc = bundled_case("onshore_wind");
    sc.model.scenario.max_duration = 4000.0;
    for (const FailureType type : {FailureType::kEngine, FailureType::kRudder, FailureType::kRudderHardOver,
                                   FailureType::kHuman, FailureType::kTug, FailureType::kSquall,
                                   FailureType::kTideRip, FailureType::kBlackout}) {
      ApproachCase c = sc.run;
      c.failure.type = type;
      c.failure.at_distance = 300.0;
      c.failure.p.squall_peak_speed = 70.0 * kKnot;
      c.failure.p.tide_rip_speed_change = 5.0 * kKnot;
      const Outcome o = simulate_approach(sc.model, c);
      CAPTURE(failure_name(type));
      CHECK(o.end_time <= sc.model.scenario.max_duration + sc.model.scenario.dt);
      CHECK(std::string(status_name(o.status)) != "unknown");
    }
  }
}
