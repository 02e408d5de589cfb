// engine/propulsion: four-quadrant thrust and the engine's telegraph dynamics.
#include <doctest/doctest.h>

#include <cmath>
#include <cstring>

#include "engine/propeller_series.hpp"
#include "engine/propulsion.hpp"
#include "engine/units.hpp"
#include "tests/support.hpp"

using namespace offrisk::engine;
using offrisk::testing::bundled_vessel;

TEST_SUITE("engine/propulsion") {
  TEST_CASE("thrust has the sign of each quadrant") {
    const Propeller p = bundled_vessel("kvlcc2").propeller;
    const double n = 1.5, u = 3.0;
    CHECK(propeller_thrust(p, 1025, u, n) > 0.0);    // ahead rpm, ahead speed
    CHECK(propeller_thrust(p, 1025, u, -n) < 0.0);   // crash stop
    CHECK(propeller_thrust(p, 1025, -u, -n) < 0.0);  // astern rpm, astern speed
    CHECK(propeller_thrust(p, 1025, -u, n) > 0.0);   // ahead rpm, going astern
    CHECK(propeller_thrust(p, 1025, 0.0, 0.0) == 0.0);
  }

  TEST_CASE("the first quadrant is the vessel's own K_T(J)") {
    const Propeller p = bundled_vessel("kvlcc2").propeller;
    const double rho = 1025, n = 1.75, D = p.diameter;
    for (const double J : {0.0, 0.2, 0.4, 0.6}) {
      CAPTURE(J);
      const double kt = p.k0 + p.k1 * J + p.k2 * J * J;
      CHECK(propeller_thrust(p, rho, J * n * D, n) == doctest::Approx(rho * n * n * D * D * D * D * kt));
    }
  }

  TEST_CASE("thrust is continuous where the quadrants meet") {
    const Propeller p = bundled_vessel("kvlcc2").propeller;
    const double e = 1e-7;
    for (const double u : {-2.0, 2.0}) {  // n crosses zero
      CAPTURE(u);
      CHECK(propeller_thrust(p, 1025, u, e) == doctest::Approx(propeller_thrust(p, 1025, u, -e)).epsilon(1e-5));
    }
    for (const double n : {-1.5, 1.5}) {  // u crosses zero
      CAPTURE(n);
      CHECK(propeller_thrust(p, 1025, e, n) == doctest::Approx(propeller_thrust(p, 1025, -e, n)).epsilon(1e-5));
    }
  }

  TEST_CASE("the B4-70 series reproduces its published bollard values") {
    // K_T(J=0) = C_T*(0) (pi/8)(0.49 pi^2) = 0.346 and astern/ahead bollard thrust 0.74
    // (Roddy et al. 2006 coefficients, checked in the issue-2 research note)
    const double kt0 = b4_70_thrust_coefficient(0.0) * kPi / 8.0 * 0.49 * kPi * kPi;
    CHECK(kt0 == doctest::Approx(0.346).epsilon(0.005));
    CHECK(-b4_70_thrust_coefficient(kPi) / b4_70_thrust_coefficient(0.0) == doctest::Approx(0.737).epsilon(0.005));
    CHECK(b4_70_thrust_coefficient(2.0 * kPi + 0.3) == doctest::Approx(b4_70_thrust_coefficient(0.3)));
  }

  TEST_CASE("the unrolled B4-70 series equals the counted loop bit for bit at any angle") {
    // the series as it was written before it was unrolled (propeller_series.cpp's tables)
    constexpr double A[31] = {2.8757,   13.007,   0.62869,   2.8104,    -1.6832,  -4.4894,  0.37703,  3.1647,
                              -0.13492, -1.9905,  0.17576,   1.975,     -0.11063, -0.069828, 0.25665, 0.80681,
                              -0.18781, 0.29821,  0.48643,   0.33893,   -0.26851, 0.096098, 0.2145,   0.06644,
                              -0.1321,  0.016378, 0.012367,  -0.16113,  -0.10536, -0.041139, -0.0089569};
    constexpr double B[31] = {0.0,      -77.762,  -1.3032,   10.58,     -1.0413,  4.5769,   1.4296,   -0.39612,
                              -0.9917,  2.0759,   0.90153,   -0.029877, -0.56354, 0.94773,  0.23681,  -0.53204,
                              -0.071537, 0.52768, 0.0174,    -0.68105,  -0.204,   0.14086,  -0.057914, -0.44898,
                              -0.11454, -0.012005, -0.11932, -0.24427,  0.049882, 0.063587, -0.073611};
    const auto counted = [&](double beta) {
      const double c1 = std::cos(beta), s1 = std::sin(beta);
      double ck = 1.0, sk = 0.0, sum = 0.0;
      for (int k = 0; k < 31; ++k) {
        sum += A[k] * ck + B[k] * sk;
        const double c_next = ck * c1 - sk * s1;
        sk = sk * c1 + ck * s1;
        ck = c_next;
      }
      return sum / 100.0;
    };
    int differ = 0, tried = 0;
    const auto check = [&](double beta) {
      const double a = b4_70_thrust_coefficient(beta), b = counted(beta);
      differ += std::memcmp(&a, &b, sizeof a) != 0;
      ++tried;
    };
    for (int i = -200000; i <= 200000; ++i) check(i * (2.0 * kPi / 100000.0) + 1e-7 * (i % 13));
    for (const double beta : {0.0, -0.0, 0.5 * kPi, -0.5 * kPi, kPi, -kPi, 1e-300, 40.0})
      check(beta);
    CHECK(tried == 400009);
    CHECK(differ == 0);
  }

  TEST_CASE("shaft speed follows the order at the rate limit") {
    const Engine e = bundled_vessel("kvlcc2").engine;
    EngineState s;
    const double full = telegraph_rps(e, Telegraph::kFullAhead);
    s = advance_engine(e, s, full, 10.0);
    CHECK(s.n == doctest::Approx(std::min(full, 10.0 * e.rate)));
    for (int i = 0; i < 1000; ++i) s = advance_engine(e, s, full, 1.0);
    CHECK(s.n == doctest::Approx(full));
  }

  TEST_CASE("an engine reversal takes the run-down time plus its documented delay") {
    const Engine e = bundled_vessel("kvlcc2").engine;
    const double full = telegraph_rps(e, Telegraph::kFullAhead);
    const double astern = telegraph_rps(e, Telegraph::kFullAstern);
    EngineState s{full, 1, 0.0};
    const double dt = 0.01;
    double t = 0.0;
    while (s.n >= 0.0 && t < 1000.0) {
      s = advance_engine(e, s, astern, dt);
      t += dt;
    }
    CHECK(e.reversal_delay > 0.0);
    CHECK(t == doctest::Approx(full / e.rate + e.reversal_delay).epsilon(0.002));
    // an order in the same direction never waits
    EngineState ahead{0.5 * full, 1, 0.0};
    CHECK(advance_engine(e, ahead, full, 1.0).n > ahead.n);
  }
}
