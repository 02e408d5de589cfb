// engine/conduct: the tally of the mooring master's orders, and the conduct of the bundled
// ballast approach measured with it (the figures of a competent crew: a few engine orders
// an hour, no reversals without need, a stern tug that keeps pulling, no limit cycles).
#include <doctest/doctest.h>

#include "engine/approach.hpp"
#include "engine/conduct.hpp"
#include "engine/propulsion.hpp"
#include "engine/units.hpp"
#include "scenarios/scenario_file.hpp"
#include "tests/support.hpp"

using namespace offrisk::engine;
using offrisk::testing::source_path;

namespace {
constexpr int kStop = telegraph_index(Telegraph::kStop);

// one hour of orders, one step a second, with telegraph t(time) and tug force f(time)
template <class Telegraph, class Force>
Conduct tally_hour(Telegraph t, Force f) {
  ConductTally tally;
  AutopilotState o;
  for (int i = 0; i < 3600; ++i) {
    o.telegraph = t(i);
    o.tug[0] = {f(i), kPi};
    tally.observe(i, 1.0, o, 1, 35.0 * kDeg, 0.0, 0.0);
  }
  return tally.finish();
}
}  // namespace

TEST_SUITE("engine/conduct") {
  TEST_CASE("an order given and taken back within three minutes is a flip-back, after longer it is not") {
    // dead slow ahead at 600 s, stop at 700 s (a flip-back); again at 1800 s, stop at 2100 s (none)
    const Conduct c = tally_hour(
        [](int s) { return (s >= 600 && s < 700) || (s >= 1800 && s < 2100) ? kStop + 1 : kStop; },
        [](int) { return 1e5; });
    CHECK(c.telegraph_changes == 4);
    CHECK(c.flip_backs == 1);
    CHECK(c.engine_reversals == 0);
    CHECK(c.per_hour(c.telegraph_changes) == doctest::Approx(4.0));
  }

  TEST_CASE("ahead, stop, astern is one reversal of the shaft, and stop alone is none") {
    const Conduct c = tally_hour(
        [](int s) { return s < 1000 ? kStop + 1 : (s < 2000 ? kStop : kStop - 1); },
        [](int) { return 1e5; });
    CHECK(c.telegraph_changes == 2);
    CHECK(c.engine_reversals == 1);
  }

  TEST_CASE("a tug let go slack and asked again counts one on/off cycle each time it comes back") {
    const Conduct c = tally_hour([](int) { return kStop; },
                                 [](int s) { return (s / 600) % 2 == 1 ? 0.0 : 2e5; });  // off 600-1200, 1800-2400, 3000-3600
    CHECK(c.tug_on_off_cycles == 2);
    CHECK(c.tug_order_changes == 5);
  }

  TEST_CASE("the time with the rudder at its limit is measured to within half a degree") {
    ConductTally tally;
    AutopilotState o;
    o.rudder = 34.6 * kDeg;
    tally.observe(0.0, 10.0, o, 0, 35.0 * kDeg, 3.0, -0.1);
    o.rudder = 30.0 * kDeg;
    tally.observe(10.0, 30.0, o, 0, 35.0 * kDeg, -1.0, 0.1);
    const Conduct c = tally.finish();
    CHECK(c.rudder_limit_fraction() == doctest::Approx(0.25));
    CHECK(c.cross_track_max == doctest::Approx(3.0));
    CHECK(c.cross_track_rms == doctest::Approx(std::sqrt((9.0 * 10.0 + 1.0 * 30.0) / 40.0)));
  }

  TEST_CASE("the calm and the onshore-wind ballast approaches are handled as a competent mooring master would") {
    // the criteria of the issue that asked for a steady mooring master, per hour until connected
    const char* name = nullptr;
    SUBCASE("calm") { name = "scenarios/cases/calm.toml"; }
    SUBCASE("25 kn, Hs 1.5 m and 0.5 kn setting the tanker onto the FPSO") { name = "scenarios/cases/onshore_wind.toml"; }
    const auto sc = offrisk::scenarios::load_scenario(source_path(name));
    const Outcome o = simulate_approach(sc.model, sc.run);
    INFO("status " << status_name(o.status) << ": " << o.reason);
    REQUIRE(o.status == RunStatus::kConnected);
    const Conduct& c = o.conduct;
    CHECK(c.duration == doctest::Approx(*o.time_to_connect).epsilon(0.001));
    CHECK(c.per_hour(c.telegraph_changes) <= 12.0);
    CHECK(c.per_hour(c.engine_reversals) <= 2.0);
    CHECK(c.per_hour(c.tug_on_off_cycles) <= 1.0);
    CHECK(c.rudder_limit_fraction() <= 0.10);
    CHECK(c.per_hour(c.flip_backs) <= 2.0);
    CHECK(o.tug_max_fraction[0] <= 0.8);  // within the reserve the weather window asks for
  }
}
