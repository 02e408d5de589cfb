// engine/wind, waves, shallow_water and the current: loads from the environment.
#include <doctest/doctest.h>

#include <cmath>

#include "engine/shallow_water.hpp"
#include "engine/trials.hpp"
#include "engine/units.hpp"
#include "engine/vessel.hpp"
#include "engine/wind.hpp"
#include "tests/support.hpp"

using namespace offrisk::engine;
using offrisk::testing::bundled_vessel;

namespace {
Loads at_rest(const Vessel& v, const Environment& env, double heading = 0.0) {
  State x = State::Zero();
  x[kPsi] = heading;
  return compute_loads(v, x, {}, env);
}
}  // namespace

TEST_SUITE("engine/environment") {
  TEST_CASE("OCIMF wind loads follow the table: head wind pushes astern, beam wind pushes to leeward") {
    const Vessel v = bundled_vessel("kvlcc2");
    REQUIRE(v.wind.model == WindModel::kOcimf);
    Environment env;
    env.wind_speed = 20.0;
    const double q = 0.5 * env.rho_air * 400.0;
    env.wind_from = 0.0;  // from the north, ship heading north: head wind
    const Loads head = at_rest(v, env);
    CHECK(head.wind.x() == doctest::Approx(v.wind.ocimf.cx(kPi) * q * v.wind.frontal_area));
    CHECK(head.wind.x() < 0.0);
    CHECK(std::abs(head.wind.y()) < 1e-9 * std::abs(head.wind.x()));
    env.wind_from = 90.0 * kDeg;  // from the east: on the starboard beam
    const Loads beam = at_rest(v, env);
    CHECK(beam.wind.y() < 0.0);
    CHECK(beam.wind.y() == doctest::Approx(-(v.wind.ocimf.cy_fore(0.5 * kPi) + v.wind.ocimf.cy_aft(0.5 * kPi)) * q * v.wind.lateral_area));
    env.wind_from = -90.0 * kDeg;  // the mirror case
    const Loads mirror = at_rest(v, env);
    CHECK(mirror.wind.y() == doctest::Approx(-beam.wind.y()));
    CHECK(mirror.wind.z() == doctest::Approx(-beam.wind.z()));
  }

  TEST_CASE("the OCIMF yaw moment is the fore and aft forces at their perpendiculars with its sign (N = x Y)") {
    const Vessel v = bundled_vessel("kvlcc2");
    Environment env;
    env.wind_speed = 20.0;
    env.wind_from = 30.0 * kDeg;  // ship heading north: 30 deg on the starboard bow
    const double q = 0.5 * env.rho_air * 400.0;
    const double theta = kPi - 30.0 * kDeg;  // OCIMF's angle from the stern
    const double yf = -v.wind.ocimf.cy_fore(theta) * q * v.wind.lateral_area;  // at the fore perpendicular
    const double ya = -v.wind.ocimf.cy_aft(theta) * q * v.wind.lateral_area;   // at the aft one
    const Loads bow = at_rest(v, env);
    CHECK(bow.wind.y() == doctest::Approx(yf + ya));
    // N = x Y: +L/2 for the fore force, -L/2 for the aft one; r > 0 turns the bow to starboard
    CHECK(bow.wind.z() == doctest::Approx(0.5 * v.length * (yf - ya)));
    // the loaded KVLCC2's table puts more of a 30 deg bow wind aft (the accommodation):
    // the stern goes to port, the bow up into the wind
    CHECK(ya < yf);
    CHECK(bow.wind.z() > 0.0);
    env.wind_from = -30.0 * kDeg;  // the port bow: the mirror image
    CHECK(at_rest(v, env).wind.z() == doctest::Approx(-bow.wind.z()));
  }

  TEST_CASE("in ballast the same beam wind pushes KVLCC2 sideways much harder, and the same beam current less, than loaded") {
    const Vessel loaded = bundled_vessel("kvlcc2");
    const Vessel ballast = bundled_vessel("kvlcc2_ballast");
    Environment wind;
    wind.wind_speed = 30.0 * kKnot;
    wind.wind_from = 90.0 * kDeg;  // on the starboard beam of a ship heading north
    const double yl = at_rest(loaded, wind).wind.y(), yb = at_rest(ballast, wind).wind.y();
    CHECK(yl < 0.0);
    CHECK(yb < 0.0);
    // more than twice the windage area, and OCIMF's ballast beam coefficients are no smaller
    CHECK(ballast.wind.lateral_area > 2.0 * loaded.wind.lateral_area);
    CHECK(ballast.wind.ocimf.cy_fore(0.5 * kPi) + ballast.wind.ocimf.cy_aft(0.5 * kPi) >=
          loaded.wind.ocimf.cy_fore(0.5 * kPi) + loaded.wind.ocimf.cy_aft(0.5 * kPi));
    CHECK(yb < 2.0 * yl);
    Environment current;
    current.current_n = {0.0, -1.0 * kKnot};  // going west: onto the starboard beam
    const double cl = at_rest(loaded, current).hull.y(), cb = at_rest(ballast, current).hull.y();
    CHECK(cl < 0.0);
    CHECK(cb < 0.0);
    // less than half the draught, and a lower drag coefficient at the larger B/2d
    CHECK(cb > 0.5 * cl);
  }

  TEST_CASE("Blendermann wind gives C_Y = CD_t on the beam and C_X = -CD_l,AF head on") {
    WindLoads w;
    w.model = WindModel::kBlendermann;
    w.frontal_area = 818;
    w.lateral_area = 3225;
    w.length_oa = 330;
    w.blendermann = {0.70, 0.90, 0.55, 0.40, 3.1, -10.0};  // loaded tanker, docs/physics.md §8
    const double q = 0.5 * 1.225 * 15.0 * 15.0;
    const Eigen::Vector3d beam = wind_force(w, 1.225, 320, 0.5 * kPi, 15.0);
    CHECK(beam.y() == doctest::Approx(-0.70 * q * 3225));
    CHECK(beam.z() == doctest::Approx(-10.0 * beam.y()));  // N = s_L Y on the beam
    const Eigen::Vector3d head = wind_force(w, 1.225, 320, 0.0, 15.0);
    CHECK(head.x() == doctest::Approx(-0.90 * q * 818));
    const Eigen::Vector3d stern = wind_force(w, 1.225, 320, kPi, 15.0);
    CHECK(stern.x() == doctest::Approx(0.55 * q * 818));
  }

  TEST_CASE("relative wind includes the ship's own speed") {
    const Vessel v = bundled_vessel("kvlcc2");
    State x = State::Zero();
    x[kU] = 5.0;
    Environment env;
    env.wind_speed = 5.0;
    env.wind_from = kPi;  // from astern at the ship's own speed: no apparent wind
    CHECK(compute_loads(v, x, {}, env).wind.isZero(1e-9));
  }

  TEST_CASE("mean wave drift scales with Hs squared and beam seas push the ship to leeward") {
    const Vessel v = bundled_vessel("kvlcc2");
    Environment env;
    env.hs = 2.0;
    env.tp = 10.0;
    env.waves_from = 90.0 * kDeg;  // from starboard
    const Loads a = at_rest(v, env);
    env.hs = 4.0;
    const Loads b = at_rest(v, env);
    CHECK(a.waves.y() < 0.0);
    CHECK(b.waves.y() == doctest::Approx(4.0 * a.waves.y()));
    env.waves_from = 0.0;  // head seas push astern
    CHECK(at_rest(v, env).waves.x() < 0.0);
  }

  TEST_CASE("a ship drifting with a uniform current feels no hull force and keeps drifting") {
    const Vessel v = bundled_vessel("kvlcc2");
    Environment env;
    env.current_n = {0.3, 0.6};
    State x = State::Zero();
    x[kPsi] = 0.4;
    x[kU] = std::cos(0.4) * 0.3 + std::sin(0.4) * 0.6;
    x[kV] = -std::sin(0.4) * 0.3 + std::cos(0.4) * 0.6;
    const State d = derivative(v, x, {}, env, Eigen::Vector3d::Zero());
    CHECK(d[kU] == doctest::Approx(0.0).epsilon(1e-12));
    CHECK(d[kV] == doctest::Approx(0.0).epsilon(1e-12));
    CHECK(d[kR] == doctest::Approx(0.0).epsilon(1e-15));
    CHECK(d[kX] == doctest::Approx(0.3));
    CHECK(d[kY] == doctest::Approx(0.6));
  }

  TEST_CASE("the loads do not depend on a rigid rotation of the whole scene") {
    const Vessel v = bundled_vessel("kvlcc2");
    Environment env;
    env.wind_speed = 12.0;
    env.wind_from = 30 * kDeg;
    env.hs = 2.5;
    env.tp = 9.0;
    env.waves_from = 50 * kDeg;
    env.current_n = {0.5 * std::cos(200 * kDeg), 0.5 * std::sin(200 * kDeg)};
    const Loads a = at_rest(v, env, 10 * kDeg);
    const double turn = 77 * kDeg;
    env.wind_from += turn;
    env.waves_from += turn;
    env.current_n = {0.5 * std::cos(200 * kDeg + turn), 0.5 * std::sin(200 * kDeg + turn)};
    const Loads b = at_rest(v, env, 10 * kDeg + turn);
    CHECK((a.total() - b.total()).norm() == doctest::Approx(0.0).epsilon(1e-9 * a.total().norm()));
  }

  TEST_CASE("shallow water leaves deep water alone and widens the turning circle") {
    const Vessel deep = bundled_vessel("kvlcc2");
    Vessel same = deep;
    CHECK(apply_shallow_water(same, 20.0 * deep.draught) == 0.0);
    CHECK(same.mmg.Yv == deep.mmg.Yv);
    Vessel shallow = deep;
    CHECK(apply_shallow_water(shallow, 1.5 * deep.draught) == doctest::Approx(1.5));
    CHECK(std::abs(shallow.mmg.Yv) > std::abs(deep.mmg.Yv));
    CHECK(std::abs(shallow.mmg.Nr) > std::abs(deep.mmg.Nr));
    Vessel clamped = deep;
    CHECK(apply_shallow_water(clamped, 1.01 * deep.draught) == doctest::Approx(1.2));
    // lower speed keeps the shallow-water trial within its validity (SIMMAN: 7 kn at h/T 1.2)
    const TrialSettings s{7.0 * kKnot, 0.5, 4000.0};
    const auto d = turning_trial(deep, s, 35 * kDeg);
    const auto h = turning_trial(shallow, s, 35 * kDeg);
    REQUIRE(d.tactical_diameter);
    REQUIRE(h.tactical_diameter);
    CHECK(*h.tactical_diameter > 1.1 * *d.tactical_diameter);
  }
}
