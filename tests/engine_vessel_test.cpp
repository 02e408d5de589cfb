// engine/vessel: the equations of motion and the integrators.
#include <doctest/doctest.h>

#include <cmath>
#include <initializer_list>
#include <limits>

#include "engine/embedded_rk.hpp"
#include "engine/rk4.hpp"
#include "engine/trials.hpp"
#include "engine/units.hpp"
#include "engine/vessel.hpp"
#include "tests/support.hpp"

using namespace offrisk::engine;
using offrisk::testing::bundled_vessel;

TEST_SUITE("engine/vessel") {
  TEST_CASE("a vessel at rest in still water with no load stays at rest") {
    for (const char* name : {"kvlcc2", "kvlcc2_model", "mariner"}) {
      CAPTURE(name);
      const Vessel v = bundled_vessel(name);
      VesselState s;
      for (int i = 0; i < 1000; ++i) REQUIRE(step(v, s, {}, {}, Eigen::Vector3d::Zero(), 0.5));
      CHECK(s.x.isZero(0.0));
    }
  }

  TEST_CASE("a straight run at the self-propulsion point keeps its speed") {
    for (const char* name : {"kvlcc2", "kvlcc2_model"}) {
      CAPTURE(name);
      const Vessel v = bundled_vessel(name);
      VesselState s;
      s.x[kU] = v.service_speed;
      const double n = self_propulsion_rps(v, v.service_speed);
      s.engine = {n, 1, 0.0};
      const double dt = 0.01 * v.length / v.service_speed;
      for (int i = 0; i < 2000; ++i) REQUIRE(step(v, s, {0.0, n}, {}, Eigen::Vector3d::Zero(), dt));
      CHECK(s.x[kU] == doctest::Approx(v.service_speed).epsilon(1e-9));
      CHECK(s.x[kV] == doctest::Approx(0.0));
      CHECK(s.x[kY] == doctest::Approx(0.0));
    }
    // the KVLCC2 model self-propels at about 11.85 rps at 1.179 m/s (docs/physics.md §8)
    const Vessel m = bundled_vessel("kvlcc2_model");
    CHECK(self_propulsion_rps(m, 1.179) == doctest::Approx(11.85).epsilon(0.005));
  }

  TEST_CASE("the published Abkowitz series is reproduced at its nominal propeller rate") {
    const Vessel v = bundled_vessel("mariner");
    State x = State::Zero();
    x[kU] = v.abkowitz.U0 * 0.95;
    x[kV] = -0.2;
    x[kR] = 0.002;
    const double delta = 10 * kDeg;
    REQUIRE(high_speed_weight(v.blend, v.length, relative_flow(x[kU], x[kV], x[kR])) == 1.0);
    const Loads f = compute_loads(v, x, {delta, v.abkowitz_inertia.nominal_rps}, {});
    const Eigen::Vector3d series = abkowitz_hull_force(v.abkowitz, v.scale, x[kU], x[kV], x[kR], delta);
    CHECK((f.total() - series).norm() < 1e-9 * series.norm());
  }

  TEST_CASE("port and starboard turns of a symmetric hull are mirror images") {
    Vessel v = bundled_vessel("kvlcc2");
    v.propeller.wake_c2_neg = v.propeller.wake_c2_pos;  // remove the propeller's handedness
    v.rudder.gamma_neg = v.rudder.gamma_pos;
    const TrialSettings s{v.service_speed, 0.5, 3000.0};
    const auto a = turning_trial(v, s, 35 * kDeg);
    const auto b = turning_trial(v, s, -35 * kDeg);
    REQUIRE(a.tactical_diameter);
    REQUIRE(b.tactical_diameter);
    CHECK(*a.advance == doctest::Approx(*b.advance).epsilon(1e-9));
    CHECK(*a.tactical_diameter == doctest::Approx(*b.tactical_diameter).epsilon(1e-9));
  }

  TEST_CASE("RK4 results converge as the time step shrinks") {
    const Vessel v = bundled_vessel("kvlcc2");
    const auto advance = [&](double dt) {
      return *turning_trial(v, {v.service_speed, dt, 3000.0}, 35 * kDeg).advance;
    };
    const double fine = advance(0.05);
    const double e1 = std::abs(advance(1.0) - fine);
    const double e2 = std::abs(advance(0.5) - fine);
    const double e4 = std::abs(advance(0.25) - fine);
    CHECK(e1 < 0.002 * fine);  // docs/physics.md §8: results do not change between 0.05 s and 1 s
    CHECK(e2 < e1);
    CHECK(e4 < e2);
  }

  TEST_CASE("rk4_step is fourth order: halving the step divides the error by 16") {
    // x' = x cos t from x(0) = 1 (non-autonomous, so the stage times matter too): x = e^sin t
    const auto f = [](double t, const double& x) { return x * std::cos(t); };
    const auto error = [&](int steps) {
      const double h = 2.0 / steps;
      double x = 1.0;
      for (int i = 0; i < steps; ++i) x = rk4_step(f, i * h, x, h);
      return std::abs(x - std::exp(std::sin(2.0)));
    };
    // a scheme of lower order (k3 built from k1, say) gives 2, 4 or 8 here
    for (const int n : {10, 20, 40}) {
      CAPTURE(n);
      const double ratio = error(n) / error(2 * n);
      CHECK(ratio > 14.0);
      CHECK(ratio < 18.0);
    }
  }

  TEST_CASE("the Bogacki-Shampine pair is third order, its estimate second, and its dense output third") {
    // the same x' = x cos t: halving the step divides the global error of x1 by 8, the
    // local error estimate of one step by 8 (it is the second-order solution's, O(h^3)),
    // and the dense output's error at mid-step by about 16 (local, O(h^4))
    const auto f = [](double t, const double& x) { return x * std::cos(t); };
    const auto exact = [](double t) { return std::exp(std::sin(t)); };
    const auto error = [&](int steps) {
      const double h = 2.0 / steps;
      double x = 1.0;
      for (int i = 0; i < steps; ++i) x = bs32_step(f, i * h, x, f(i * h, x), h).x1;
      return std::abs(x - exact(2.0));
    };
    for (const int n : {20, 40, 80}) {
      CAPTURE(n);
      const double ratio = error(n) / error(2 * n);
      CHECK(ratio > 7.0);
      CHECK(ratio < 9.0);
    }
    const auto one = [&](double h) { return bs32_step(f, 0.3, exact(0.3), f(0.3, exact(0.3)), h); };
    for (const double h : {0.2, 0.1}) {
      CAPTURE(h);
      const auto a = one(h), b = one(0.5 * h);
      const double estimate_ratio = std::abs(a.err) / std::abs(b.err);
      CHECK(estimate_ratio > 6.5);
      CHECK(estimate_ratio < 9.5);
      // the estimate is of the right size: within a factor 3 of the lower order's true error
      const double lower = std::abs(a.x1 - a.err - exact(0.3 + h));
      CHECK(std::abs(a.err) > lower / 3.0);
      CHECK(std::abs(a.err) < lower * 3.0);
      const auto mid = [&](const Bs32Step<double>& s, double step) {
        return std::abs(bs32_dense(exact(0.3), f(0.3, exact(0.3)), s.x1, s.k4, step, 0.5) - exact(0.3 + 0.5 * step));
      };
      const double dense_ratio = mid(a, h) / mid(b, 0.5 * h);
      CHECK(dense_ratio > 12.0);
      CHECK(dense_ratio < 24.0);
    }
  }

  TEST_CASE("the adaptive step follows the RK4 reference within its tolerance, in fewer evaluations") {
    // a 35 deg turn at speed for 120 s, in steps of 4 s (adaptive) against 0.05 s RK4
    const Vessel v = bundled_vessel("kvlcc2");
    const Environment env = offrisk::testing::mixed_weather();
    VesselState start;
    start.x[kU] = v.service_speed;
    start.engine = {1.2, 1, 0.0};
    const Orders o{35 * kDeg, 1.2};
    VesselState ref = start, ada = start;
    for (int i = 0; i < 2400; ++i) REQUIRE(step(v, ref, o, env, Eigen::Vector3d::Zero(), 0.05));
    double substep = 0.5;
    AdaptiveCount count;
    for (int i = 0; i < 30; ++i) REQUIRE(step_adaptive(v, ada, o, env, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), 4.0, {}, substep, count));
    CHECK(ada.time == doctest::Approx(ref.time).epsilon(1e-12));
    CHECK(ada.rudder == ref.rudder);
    CHECK(ada.engine.n == ref.engine.n);
    CAPTURE(count.substeps);
    CAPTURE(count.rejected);
    // 30 steps' worth of local tolerance (1 mm, 1e-5 m/s a substep) bounds what may pile up
    // in 120 s of a hard turn; a 0.5 s RK4 run would take 960 evaluations
    CHECK(std::hypot(ada.x[kX] - ref.x[kX], ada.x[kY] - ref.x[kY]) < 0.5);
    CHECK(std::abs(ada.x[kU] - ref.x[kU]) < 1e-3);
    CHECK(std::abs(ada.x[kR] - ref.x[kR]) < 1e-5);
    CHECK(count.evaluations < 960);
  }

  TEST_CASE("a non-finite state ends an adaptive step and keeps the last finite state") {
    const Vessel v = bundled_vessel("kvlcc2");
    VesselState s;
    s.x[kU] = 3.0;
    const VesselState before = s;
    Environment env;
    env.current_n.x() = std::numeric_limits<double>::quiet_NaN();
    double substep = 0.5;
    AdaptiveCount count;
    CHECK_FALSE(step_adaptive(v, s, {}, env, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), 2.0, {}, substep, count));
    CHECK(s.x == before.x);
    CHECK(s.time == 0.0);
  }

  TEST_CASE("repeated runs are bitwise identical") {
    const Vessel v = bundled_vessel("kvlcc2");
    const TrialSettings s{v.service_speed, 0.5, 3000.0};
    const auto a = turning_trial(v, s, 20 * kDeg);
    const auto b = turning_trial(v, s, 20 * kDeg);
    CHECK(*a.advance == *b.advance);
    CHECK(*a.tactical_diameter == *b.tactical_diameter);
  }

  TEST_CASE("a non-finite state ends the step and keeps the last finite state") {
    const Vessel v = bundled_vessel("kvlcc2");
    VesselState s;
    s.x[kU] = 3.0;
    const State before = s.x;
    Environment env;
    env.current_n.x() = std::numeric_limits<double>::quiet_NaN();
    CHECK_FALSE(step(v, s, {}, env, Eigen::Vector3d::Zero(), 0.5));
    CHECK(s.x == before);
    CHECK(s.time == 0.0);
  }
}
