// engine/conduct: the tally of the mooring master's orders, and the conduct of the bundled
// ballast approach measured with it (the figures of a competent crew: a few engine orders
// an hour, no reversals without need, a stern tug that keeps pulling, no limit cycles).
#include <doctest/doctest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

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
// calm.toml with the 60 t ASD on a towline from the port quarter chock added (the second
// tug configuration of scenarios/limits/west_africa_spread.toml), in role `role`, written
// to a scratch file whose paths point into the source tree
std::string calm_with_quarter_tug(const std::string& role) {
  std::ifstream in(source_path("scenarios/cases/calm.toml"));
  std::stringstream text;
  text << in.rdbuf();
  std::string t = text.str();
  const std::string dir = source_path("scenarios/");
  for (std::size_t at = t.find("\"../"); at != std::string::npos; at = t.find("\"../", at + 1))
    t.replace(at + 1, 3, dir);
  const std::string tug = "[[tug]]\nfile = \"" + dir + "tugs/asd_escort_60t.toml\"\nattachment = \"stern\"\n"
                          "attach_x_m = -150.0\nattach_y_m = -24.0\n\n[environment]";
  t.replace(t.find("[environment]"), 13, tug);
  t += "\n[autopilot]\nquarter_tug_role = \"" + role + "\"\n";
  const std::string f = (std::filesystem::temp_directory_path() /
                         ("offrisk_quarter_tug_" + role + "_" + std::to_string(::getpid()) + ".toml")).string();
  std::ofstream(f) << t;
  return f;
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

  TEST_CASE("a second tug on a quarter towline shares the steering of the calm approach, and stands by when told to") {
    const auto run = [](const std::string& role) {
      const std::string f = calm_with_quarter_tug(role);
      const auto sc = offrisk::scenarios::load_scenario(f);
      std::filesystem::remove(f);
      REQUIRE(sc.model.tugs.size() == 2);
      return simulate_approach(sc.model, sc.run);
    };
    const Outcome share = run("share"), standby = run("standby");
    INFO("share: " << share.reason << "; standby: " << standby.reason);
    REQUIRE(share.status == RunStatus::kConnected);
    REQUIRE(standby.status == RunStatus::kConnected);
    // standing by it gives no order; sharing it pulls (18 % of its bollard pull measured on
    // offrisk-engine/9), as a competent crew's second tug does, within the reserve
    CHECK(standby.tug_max_fraction[1] == 0.0);
    CHECK(share.tug_max_fraction[1] > 0.05);
    CHECK(share.tug_max_fraction[1] <= 0.8);
    // and the crew's conduct stays that of the single tug's criteria above
    const Conduct& c = share.conduct;
    CHECK(c.per_hour(c.telegraph_changes) <= 12.0);
    CHECK(c.per_hour(c.flip_backs) <= 2.0);
    CHECK(c.per_hour(c.tug_on_off_cycles) <= 2.0);
  }
}
