// engine/tug: the capability diagram, the force build-up with lag and rate limit,
// repositioning, failure and the load on the ship.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <vector>

#include "engine/geometry.hpp"
#include "engine/tug.hpp"
#include "engine/units.hpp"

using namespace offrisk::engine;

namespace {

// A small diagram with distinct values at every node:
// speed [0, 2] m/s × direction [0, 90°, 180°] × hs [0, 4] m.
TugCapability test_capability() {
  TugCapability c;
  c.speed = {0.0, 2.0};
  c.direction = {0.0, 0.5 * kPi, kPi};
  c.hs = {0.0, 4.0};
  c.fraction = {
      // speed 0: rows direction 0, 90°, 180°; columns hs 0, 4
      0.2, 0.1,  //
      1.0, 0.6,  //
      1.0, 0.7,  //
      // speed 2 m/s
      0.0, 0.0,  //
      0.5, 0.3,  //
      0.9, 0.5,  //
  };
  return c;
}

// A stern tug of 50 t on a 320 m ship, with the test diagram.
Tug test_tug() {
  Tug t;
  t.attachment = TugAttachment::kCentreLeadAft;
  t.type = TugType::kConventional;
  t.attach_b = {-160.0, 0.0};
  t.bollard_pull = 50.0 * kTonneForce;
  t.capability = test_capability();
  t.time_constant = 10.0;
  t.rate = 2.0e4;
  t.reposition_time = 60.0;
  t.turn_rate = 2.0 * kDeg;
  return t;
}

// Runs the tug from s for `seconds` at a fixed order, still water, at rest.
TugState run(const Tug& t, TugState s, const TugOrder& o, double seconds, double dt = 0.5) {
  const int n = static_cast<int>(std::lround(seconds / dt));
  for (int i = 0; i < n; ++i) s = advance_tug(t, s, o, 0.0, 0.0, dt);
  return s;
}

}  // namespace

TEST_SUITE("engine/tug") {
  TEST_CASE("the tug capability diagram is reproduced at its nodes and interpolated between them") {
    const TugCapability c = test_capability();
    REQUIRE(c.valid());
    for (std::size_t i = 0; i < c.speed.size(); ++i)
      for (std::size_t j = 0; j < c.direction.size(); ++j)
        for (std::size_t k = 0; k < c.hs.size(); ++k)
          CHECK(c(c.speed[i], c.direction[j], c.hs[k]) ==
                doctest::Approx(c.fraction[(i * 3 + j) * 2 + k]).epsilon(1e-14));
    // halfway along each axis, and at the centre of a cell (mean of its eight corners)
    CHECK(c(1.0, 0.0, 0.0) == doctest::Approx(0.1));
    CHECK(c(0.0, 0.25 * kPi, 0.0) == doctest::Approx(0.6));
    CHECK(c(0.0, 0.0, 2.0) == doctest::Approx(0.15));
    CHECK(c(1.0, 0.75 * kPi, 2.0) ==
          doctest::Approx((1.0 + 0.6 + 1.0 + 0.7 + 0.5 + 0.3 + 0.9 + 0.5) / 8.0));
    // ends held, port the same as starboard, directions wrapped
    CHECK(c(5.0, 0.5 * kPi, 9.0) == doctest::Approx(0.3));
    CHECK(c(-1.0, 0.5 * kPi, 0.0) == doctest::Approx(c(1.0, 0.5 * kPi, 0.0)));
    CHECK(c(0.5, -0.3, 1.0) == doctest::Approx(c(0.5, 0.3, 1.0)));
    CHECK(c(0.5, 0.3 + 2.0 * kPi, 1.0) == doctest::Approx(c(0.5, 0.3, 1.0)));
  }

  TEST_CASE("the capability look-up equals the bisecting look-up bit for bit, inside, outside and on the nodes") {
    // the trilinear look-up as written with upper_bound on every axis
    const auto bisecting = [](const TugCapability& c, double speed, double direction, double hs) {
      struct At {
        std::size_t lo;
        double t;
      };
      const auto at = [](const std::vector<double>& axis, double x) {
        const std::size_t n = axis.size();
        if (n < 2 || !(x > axis.front())) return At{0, 0.0};
        if (x >= axis.back()) return At{n - 2, 1.0};
        const auto hi = static_cast<std::size_t>(std::upper_bound(axis.begin(), axis.end(), x) - axis.begin());
        return At{hi - 1, (x - axis[hi - 1]) / (axis[hi] - axis[hi - 1])};
      };
      const At bs = at(c.speed, std::abs(speed)), bd = at(c.direction, std::abs(wrap_pi(direction))), bh = at(c.hs, hs);
      const std::size_t nd = c.direction.size(), nh = c.hs.size();
      const std::size_t ds = c.speed.size() > 1 ? 1 : 0, dd = nd > 1 ? 1 : 0, dh = nh > 1 ? 1 : 0;
      double edge[2][2];
      for (std::size_t i = 0; i < 2; ++i)
        for (std::size_t j = 0; j < 2; ++j) {
          const std::size_t base = ((bs.lo + i * ds) * nd + (bd.lo + j * dd)) * nh + bh.lo;
          edge[i][j] = c.fraction[base] + bh.t * (c.fraction[base + dh] - c.fraction[base]);
        }
      const double lo = edge[0][0] + bd.t * (edge[0][1] - edge[0][0]);
      const double hi = edge[1][0] + bd.t * (edge[1][1] - edge[1][0]);
      return lo + bs.t * (hi - lo);
    };
    // the test diagram, and one shaped like the bundled ones (uneven nodes, 7 x 6 x 6)
    TugCapability big;
    for (const double kn : {0.0, 2.0, 4.0, 6.0, 8.0, 10.0, 12.0}) big.speed.push_back(kn * kKnot);
    for (const double deg : {0.0, 60.0, 90.0, 120.0, 150.0, 180.0}) big.direction.push_back(deg * kDeg);
    big.hs = {0.0, 1.0, 2.0, 3.0, 4.0, 5.0};
    for (int i = 0; i < 7 * 6 * 6; ++i) big.fraction.push_back(0.05 + 0.9 * std::fmod(0.618034 * i, 1.0));
    REQUIRE(big.valid());
    int tried = 0, differ = 0;
    for (const TugCapability& c : {test_capability(), big}) {
      const auto check = [&](double speed, double direction, double hs) {
        const double a = c(speed, direction, hs), b = bisecting(c, speed, direction, hs);
        differ += std::memcmp(&a, &b, sizeof a) != 0;
        ++tried;
      };
      for (int i = 0; i < 20000; ++i) {
        // a low-discrepancy walk over and beyond every axis, and its nodes exactly
        const double speed = -1.0 + 9.0 * std::fmod(0.7548776662 * i, 1.0);
        const double direction = -4.0 + 8.0 * std::fmod(0.5698402910 * i, 1.0);
        const double hs = -0.5 + 6.5 * std::fmod(0.4142135624 * i, 1.0);
        check(speed, direction, hs);
        const std::size_t k = static_cast<std::size_t>(i);
        check(c.speed[k % c.speed.size()], c.direction[k % c.direction.size()], c.hs[k % c.hs.size()]);
      }
      check(std::numeric_limits<double>::quiet_NaN(), 0.3, 1.0);
    }
    CHECK(tried == 2 * 40001);
    CHECK(differ == 0);
  }

  TEST_CASE("a malformed tug capability diagram is not valid") {
    TugCapability c = test_capability();
    c.fraction.pop_back();
    CHECK_FALSE(c.valid());
    c = test_capability();
    c.direction = {0.0, kPi, 0.5 * kPi};
    CHECK_FALSE(c.valid());
    c = test_capability();
    c.fraction[3] = -0.1;
    CHECK_FALSE(c.valid());
    c = test_capability();
    c.direction = {0.0, 0.5 * kPi, 4.0};
    CHECK_FALSE(c.valid());
  }

  TEST_CASE("tug force follows its order at the rate limit, then with its first-order lag") {
    const Tug t = test_tug();
    const TugOrder o{40.0 * kTonneForce, kPi};  // well within the 50 t available astern at rest
    const double target = o.force;
    const double ramp_gap = t.rate * t.time_constant;  // the lag takes over this far from target
    const double ramp_time = (target - ramp_gap) / t.rate;
    TugState s;
    s.direction = kPi;
    const double dt = 0.5;
    double time = 0.0;
    for (int i = 0; i < 400; ++i) {
      const TugState next = advance_tug(t, s, o, 0.0, 0.0, dt);
      time += dt;
      CHECK(next.force - s.force <= t.rate * dt * (1.0 + 1e-12));  // never faster than the rate limit
      const double expected = time <= ramp_time
                                  ? t.rate * time
                                  : target - ramp_gap * std::exp(-(time - ramp_time) / t.time_constant);
      CHECK(next.force == doctest::Approx(expected).epsilon(1e-9));
      s = next;
    }
    CHECK(s.force == doctest::Approx(target).epsilon(1e-6));

    // with no rate limit the force is the pure first-order lag, whatever the step
    Tug lag_only = t;
    lag_only.rate = std::numeric_limits<double>::infinity();
    TugState a;
    a.direction = kPi;
    const TugState b = advance_tug(lag_only, a, o, 0.0, 0.0, 7.0);
    CHECK(b.force == doctest::Approx(target * (1.0 - std::exp(-7.0 / t.time_constant))));
    // and it comes down again the same way when the order is reduced
    const TugState c = advance_tug(lag_only, b, TugOrder{0.0, kPi}, 0.0, 0.0, 5.0);
    CHECK(c.force == doctest::Approx(b.force * std::exp(-5.0 / t.time_constant)));
  }

  TEST_CASE("tug force never exceeds the capability diagram at the present speed, direction and Hs") {
    const Tug t = test_tug();
    const TugOrder o{200.0 * kTonneForce, 0.6 * kPi};  // far more than the tug can give
    TugState s;
    s.direction = 0.6 * kPi;
    for (int i = 0; i < 600; ++i) {
      // the ship speeds up and slows down, a sea builds
      const double speed = 1.0 + std::sin(0.01 * i);
      const double hs = 0.01 * i;
      s = advance_tug(t, s, o, speed, hs, 0.5);
      const double available = tug_available_force(t, s.direction, speed, hs);
      CHECK(s.force <= available);
      CHECK(s.force >= 0.0);
    }
    // steady at rest in calm water, it gives exactly what is available
    TugState r = run(t, TugState{0.0, 0.6 * kPi, 0.0, false}, o, 300.0);
    CHECK(r.force == doctest::Approx(tug_available_force(t, 0.6 * kPi, 0.0, 0.0)));
  }

  TEST_CASE("a tug changing side gives no force for its repositioning time, then builds up again") {
    const Tug t = test_tug();
    const TugOrder to_starboard{30.0 * kTonneForce, 0.5 * kPi};
    const TugOrder to_port{30.0 * kTonneForce, -0.5 * kPi};
    TugState s = run(t, TugState{0.0, 0.5 * kPi, 0.0, false}, to_starboard, 200.0);
    REQUIRE(s.force == doctest::Approx(to_starboard.force).epsilon(1e-6));
    const double dt = 0.5;
    const int steps = static_cast<int>(t.reposition_time / dt);
    for (int i = 0; i < steps; ++i) {
      s = advance_tug(t, s, to_port, 0.0, 0.0, dt);
      CHECK(s.force == 0.0);
    }
    CHECK(s.reposition_left == doctest::Approx(0.0));
    s = advance_tug(t, s, to_port, 0.0, 0.0, dt);
    CHECK(s.force > 0.0);
    CHECK(s.direction == doctest::Approx(-0.5 * kPi));
    s = run(t, s, to_port, 200.0);
    CHECK(s.force == doctest::Approx(to_port.force).epsilon(1e-6));
    CHECK(tug_force_b(t, s).y() < 0.0);
  }

  TEST_CASE("a tug swings through dead astern at its turn rate without repositioning") {
    const Tug t = test_tug();
    const double start = kPi - 5.0 * kDeg;  // inside the dead band, just to starboard of astern
    const TugOrder o{30.0 * kTonneForce, -kPi + 25.0 * kDeg};  // 25° to port of astern
    TugState s = run(t, TugState{0.0, start, 0.0, false}, TugOrder{30.0 * kTonneForce, start}, 200.0);
    const TugState next = advance_tug(t, s, o, 0.0, 0.0, 1.0);
    CHECK(next.reposition_left == 0.0);
    CHECK(next.force > 0.0);
    CHECK(next.direction == doctest::Approx(start + t.turn_rate * 1.0));  // the short way, across 180°
    const TugState later = run(t, next, o, 60.0);
    CHECK(later.direction == doctest::Approx(o.direction));
    CHECK(tug_side(later.direction) == -1);
    CHECK(tug_side(kPi) == 0);
    CHECK(tug_side(0.0) == 0);
    CHECK(tug_side(0.5 * kPi) == 1);
  }

  TEST_CASE("on its reference towline a tug is the tug without one, bit for bit") {
    const Tug plain = test_tug();
    Tug lined = plain;
    lined.towline_length = 60.0, lined.towline_min = 30.0, lined.towline_max = 150.0, lined.winch_speed = 0.3;
    TugState a{0.0, 0.5 * kPi, 0.0, false}, b = a;
    b.towline = 60.0;
    // across to the other side (a repositioning), then swinging through astern
    for (const TugOrder& o : {TugOrder{30.0 * kTonneForce, -0.5 * kPi}, TugOrder{30.0 * kTonneForce, kPi - 5.0 * kDeg},
                              TugOrder{30.0 * kTonneForce, -kPi + 25.0 * kDeg}}) {
      a = run(plain, a, o, 150.0);
      b = run(lined, b, o, 150.0);
      CHECK(a.force == b.force);
      CHECK(a.direction == b.direction);
      CHECK(a.reposition_left == b.reposition_left);
    }
    CHECK(b.towline == 60.0);
  }

  TEST_CASE("the winch pays the towline out and heaves it in within its limits, and a longer line swings round more slowly") {
    Tug t = test_tug();
    t.towline_length = 60.0, t.towline_min = 30.0, t.towline_max = 150.0, t.winch_speed = 0.3;
    TugState s{0.0, kPi, 0.0, false};
    s.towline = 60.0;
    // pay out 100 s at 0.3 m/s: 90 m; then on to the 150 m limit and held there
    TugOrder out{10.0 * kTonneForce, kPi, +1};
    s = run(t, s, out, 100.0);
    CHECK(s.towline == doctest::Approx(90.0));
    const TugState longest = run(t, s, out, 1000.0);
    CHECK(longest.towline == 150.0);
    // on 90 m the line swings at 60/90 of its turn rate, the force direction from 180° to 150°
    const TugState swung = advance_tug(t, s, TugOrder{10.0 * kTonneForce, kPi - 30.0 * kDeg}, 0.0, 0.0, 1.0);
    CHECK(wrap_pi(kPi - swung.direction) == doctest::Approx(t.turn_rate * 60.0 / 90.0));
    // and a repositioning to the other side takes 90/60 of its time
    TugState side{0.0, 0.5 * kPi, 0.0, false};
    side.towline = 90.0;
    side = run(t, side, TugOrder{30.0 * kTonneForce, 0.5 * kPi}, 100.0);
    const TugState starts = advance_tug(t, side, TugOrder{30.0 * kTonneForce, -0.5 * kPi}, 0.0, 0.0, 0.5);
    CHECK(starts.reposition_left == doctest::Approx(t.reposition_time * 90.0 / 60.0 - 0.5));
    // heave in to the 30 m limit
    const TugState shortest = run(t, s, TugOrder{10.0 * kTonneForce, kPi, -1}, 1000.0);
    CHECK(shortest.towline == 30.0);
    // a tug without a towline has no winch
    const TugState none = run(test_tug(), TugState{0.0, kPi, 0.0, false}, out, 100.0);
    CHECK(none.towline == 0.0);
  }

  TEST_CASE("a failed tug gives no force and stays at zero") {
    const Tug t = test_tug();
    const TugOrder o{30.0 * kTonneForce, kPi};
    TugState s = run(t, TugState{0.0, kPi, 0.0, false}, o, 200.0);
    REQUIRE(s.force > 0.0);
    fail_tug(s);
    CHECK(s.force == 0.0);
    CHECK(tug_force_b(t, s).isZero(0.0));
    for (int i = 0; i < 200; ++i) {
      s = advance_tug(t, s, o, 0.0, 0.0, 0.5);
      CHECK(s.failed);
      CHECK(s.force == 0.0);
    }
    CHECK(tug_force_b(t, s).isZero(0.0));
  }

  TEST_CASE("a tug pulling straight astern at the stern gives no yaw moment") {
    const Tug t = test_tug();  // on the centreline at the stern
    const TugState s{40.0 * kTonneForce, kPi, 0.0, false};
    const Eigen::Vector3d f = tug_force_b(t, s);
    CHECK(f.x() == doctest::Approx(-40.0 * kTonneForce));
    CHECK(std::abs(f.y()) < 1e-9 * s.force);
    CHECK(std::abs(f.z()) < 1e-6 * s.force * 160.0);
  }

  TEST_CASE("a tug pulling to port at the stern turns the bow to starboard") {
    const Tug t = test_tug();
    const TugState s{40.0 * kTonneForce, -0.5 * kPi, 0.0, false};
    const Eigen::Vector3d f = tug_force_b(t, s);
    CHECK(f.y() == doctest::Approx(-40.0 * kTonneForce));
    CHECK(f.z() == doctest::Approx(160.0 * 40.0 * kTonneForce));  // N = x Y = (−160)(−F) > 0
    // the same pull at the bow turns the bow to port
    Tug bow = t;
    bow.attachment = TugAttachment::kBow;
    bow.attach_b = {160.0, 0.0};
    CHECK(tug_force_b(bow, s).z() < 0.0);
    // an alongside tug at the starboard side pushing ahead turns the bow to port
    Tug side = t;
    side.attachment = TugAttachment::kAlongside;
    side.attach_b = {0.0, 29.0};
    CHECK(tug_force_b(side, TugState{1e5, 0.0, 0.0, false}).z() == doctest::Approx(-29.0e5));
  }
}
