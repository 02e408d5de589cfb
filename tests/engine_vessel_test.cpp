// engine/vessel: the equations of motion and the integrators.
#include <doctest/doctest.h>

#include <cmath>
#include <cstring>
#include <initializer_list>
#include <limits>
#include <random>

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

  TEST_CASE("the loads from a known heading and flow equal compute_loads bit for bit") {
    // random states, actuations and environments (current, wind, waves) on both hull families
    std::mt19937_64 gen(20261224);
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    const auto same = [](const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
      return std::memcmp(a.data(), b.data(), sizeof(double) * 3) == 0;
    };
    int differ = 0, tried = 0;
    for (const char* name : {"kvlcc2", "mariner"}) {
      const Vessel v = bundled_vessel(name);
      for (int i = 0; i < 3000; ++i) {
        State x;
        x << 100.0 * unit(gen), 100.0 * unit(gen), 4.0 * unit(gen), 3.0 * unit(gen), 0.6 * unit(gen),
            0.01 * unit(gen);
        const Actuation a{0.6 * unit(gen), 1.5 * unit(gen)};
        Environment env;
        env.current_n = Eigen::Vector2d(unit(gen), unit(gen));
        if (i % 2 == 0) env.wind_speed = 20.0 * std::abs(unit(gen)), env.wind_from = 4.0 * unit(gen);
        if (i % 3 == 0) env.hs = 3.0 * std::abs(unit(gen)), env.tp = 10.0, env.waves_from = 4.0 * unit(gen);
        const double c = std::cos(x[kPsi]), s = std::sin(x[kPsi]);
        // the flow as the autopilot formed it before it asked water_flow
        const RelativeFlow flow = relative_flow(x[kU] - (c * env.current_n.x() + s * env.current_n.y()),
                                                x[kV] - (-s * env.current_n.x() + c * env.current_n.y()), x[kR]);
        const RelativeFlow w = water_flow(x, env, c, s);
        const Loads known = compute_loads(v, x, a, env, c, s, w);
        const Loads fresh = compute_loads(v, x, a, env);
        ++tried;
        differ += !(std::memcmp(&flow, &w, sizeof flow) == 0 && same(known.hull, fresh.hull) &&
                    same(known.propeller, fresh.propeller) && same(known.rudder, fresh.rudder) &&
                    same(known.wind, fresh.wind) && same(known.waves, fresh.waves) &&
                    std::memcmp(&known.thrust, &fresh.thrust, sizeof(double)) == 0);
      }
    }
    CHECK(tried == 6000);
    CHECK(differ == 0);
  }

  TEST_CASE("a step sharing the rudder angle's sine and cosine between its stages equals one computing them at each") {
    // the step as written before it shared them: RK4 over derivative(), which computes its own
    const Vessel v = bundled_vessel("kvlcc2");
    const auto reference = [&v](VesselState s, const Orders& o, const Environment& env, double dt) {
      const double delta0 = s.rudder, delta1 = advance_rudder(v.rudder, delta0, o.rudder, dt);
      const EngineState e1 = advance_engine(v.engine, s.engine, o.rps, dt);
      const double n0 = s.engine.n, n1 = e1.n;
      const auto f = [&](double t, const State& x) {
        const double k = t / dt;
        return derivative(v, x, {delta0 + k * (delta1 - delta0), n0 + k * (n1 - n0)}, env, Eigen::Vector3d::Zero());
      };
      State next = rk4_step(f, 0.0, s.x, dt);
      next[kPsi] = next[kPsi] - 2.0 * kPi * std::floor((next[kPsi] + kPi) / (2.0 * kPi));
      return next;
    };
    Environment env;
    env.current_n = Eigen::Vector2d(0.3, -0.2);
    VesselState s;
    s.x << 0.0, 0.0, 0.3, 3.0, 0.1, 0.001;
    s.engine = {0.5, 1, 0.0};
    int differ = 0, tried = 0;
    // the rudder moving to its orders and resting at them, ahead and astern
    for (const Orders o : {Orders{0.3, 0.8}, Orders{0.3, 0.8}, Orders{-0.1, -0.5}, Orders{-0.1, -0.5}, Orders{0.0, 0.0}}) {
      for (int i = 0; i < 300; ++i, ++tried) {
        const State want = reference(s, o, env, 0.5);
        REQUIRE(step(v, s, o, env, Eigen::Vector3d::Zero(), 0.5));
        differ += std::memcmp(want.data(), s.x.data(), sizeof(double) * 6) != 0;
      }
    }
    CHECK(tried == 1500);
    CHECK(differ == 0);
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
