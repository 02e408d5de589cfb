// engine/hull: MMG and Abkowitz at speed, cross-flow at any angle, and the blend between.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>

#include "engine/hull.hpp"
#include "engine/table.hpp"
#include "engine/units.hpp"
#include "engine/vessel.hpp"
#include "tests/support.hpp"

using namespace offrisk::engine;
using offrisk::testing::bundled_vessel;

namespace {

// the hull force alone (no propeller, rudder or environment) at a velocity relative to water
Eigen::Vector3d hull(const Vessel& v, double u, double vv, double r) {
  State x = State::Zero();
  x[kU] = u;
  x[kV] = vv;
  x[kR] = r;
  return compute_loads(v, x, {}, {}).hull;
}

// largest jump between neighbouring samples, relative to the largest force sampled
template <class F>
double largest_relative_jump(int n, const F& force_at) {
  Eigen::Vector3d prev = force_at(0);
  Eigen::Vector3d peak = prev.cwiseAbs();
  Eigen::Vector3d jump = Eigen::Vector3d::Zero();
  for (int i = 1; i <= n; ++i) {
    const Eigen::Vector3d f = force_at(i);
    jump = jump.cwiseMax((f - prev).cwiseAbs());
    peak = peak.cwiseMax(f.cwiseAbs());
    prev = f;
  }
  return jump.cwiseQuotient(peak.cwiseMax(1.0)).maxCoeff();
}

}  // namespace

TEST_SUITE("engine/hull") {
  TEST_CASE("the hull force is exactly zero at rest in still water") {
    for (const char* name : {"kvlcc2", "mariner"}) {
      CAPTURE(name);
      const Vessel v = bundled_vessel(name);
      CHECK(hull(v, 0.0, 0.0, 0.0).isZero(0.0));
    }
  }

  TEST_CASE("a pure 90 degree drift gives the lateral cross-flow drag of the model") {
    const Vessel v = bundled_vessel("kvlcc2");
    const double vv = 0.5;  // m/s to starboard
    const Eigen::Vector3d f = hull(v, 0.0, vv, 0.0);
    const double drag = 0.5 * v.rho * v.crossflow.cd_lateral * v.length * v.draught * vv * vv;
    CHECK(f.y() == doctest::Approx(-drag).epsilon(1e-12));
    CHECK(f.x() == doctest::Approx(0.0));
    CHECK(std::abs(f.z()) < 1e-6 * drag * v.length);  // symmetric strips: no moment
    // Hoerner's curve at KVLCC2's B/2T = 1.39 (docs/physics.md §8: C_D ~ 0.74)
    CHECK(v.crossflow.cd_lateral == doctest::Approx(0.74).epsilon(0.01));
  }

  TEST_CASE("a trim by the stern keeps the beam drag and yaws the bow the way the hull drifts") {
    Vessel v = bundled_vessel("kvlcc2");
    const double vv = 0.5;  // m/s to starboard, at rest otherwise: cross-flow only
    const Eigen::Vector3d even = hull(v, 0.0, vv, 0.0);
    v.trim = 4.0;  // m by the stern
    finalize_vessel(v);
    const Eigen::Vector3d trimmed = hull(v, 0.0, vv, 0.0);
    // T(x) = d - trim x/L is linear with mean d: the same area, so the same drag
    CHECK(trimmed.y() == doctest::Approx(even.y()).epsilon(1e-12));
    // the deeper stern takes more of it: the stern is pushed back, the bow turns to
    // starboard, N = ½ρ C_D v² trim L²/12 (the strip integral is exact, hull.hpp)
    const double expected = 0.5 * v.rho * v.crossflow.cd_lateral * vv * vv * v.trim * v.length * v.length / 12.0;
    CHECK(trimmed.z() > 0.0);
    CHECK(trimmed.z() == doctest::Approx(expected).epsilon(1e-9));
  }

  TEST_CASE("the cross-flow strip integral is exact: a fine quadrature agrees, the old 20 strips nearly") {
    // Y and N of crossflow_hull_force at u = 0 are the strip integral alone (no Munk moment,
    // no inertia coupling in sway and yaw)
    Vessel v = bundled_vessel("kvlcc2");
    const double L = v.length, h = 0.5 * L;
    const auto midpoint = [&](int strips, double vv, double r, double a) {
      const double dx = L / strips;
      double Y = 0.0, N = 0.0;
      for (int i = 0; i < strips; ++i) {
        const double x = -h + (i + 0.5) * dx;
        const double w = vv + x * r;
        const double f = (1.0 - a * x) * std::abs(w) * w;
        Y += f * dx;
        N += x * f * dx;
      }
      const double k = -0.5 * v.rho * v.draught * v.crossflow.cd_lateral;
      return Eigen::Vector2d(k * Y, k * N);
    };
    struct Flow {
      double v, r, trim;
      const char* what;
    };
    const Flow flows[] = {
        {0.5, 0.0, 0.0, "r = 0, pure drift"},
        {-0.3, 0.0, 4.0, "r = 0, trimmed"},
        {0.0, 0.002, 0.0, "v = 0, pure rotation (root at midship)"},
        {0.0, -0.003, 3.0, "v = 0, trimmed"},
        {0.2, 0.001, 0.0, "root outside (|v| > |r| L/2)"},
        {-0.4, 0.0015, -2.0, "root outside, trimmed by the head"},
        {0.1, 0.002, 0.0, "root inside, aft of midship"},
        {-0.12, -0.004, 4.0, "root inside, trimmed"},
        {0.05, -0.0006, 2.0, "root inside, forward of midship"},
        {0.3, 1e-12, 4.0, "r tiny against v"},
        {1e-12, 0.001, 4.0, "v tiny against r"},
    };
    for (const Flow& f : flows) {
      CAPTURE(f.what);
      v.trim = f.trim;
      finalize_vessel(v);
      const double a = f.trim / (v.draught * L);
      const Eigen::Vector3d exact = crossflow_hull_force(v.crossflow, v.scale, 0.0, f.v, f.r);
      // the scale of the forces: the drag of the largest cross-flow speed along the whole hull
      const double w_max = std::abs(f.v) + std::abs(f.r) * h;
      const double y_scale = 0.5 * v.rho * v.draught * v.crossflow.cd_lateral * w_max * w_max * L;
      const double n_scale = y_scale * h;
      // 100 000 strips: the midpoint rule's error is O(Δx²) ~ 1e-10 of the scale (the kink
      // at the root, where g'' jumps, adds O(Δx³)); tolerance relative 1e-9 of the scale
      const Eigen::Vector2d fine = midpoint(100000, f.v, f.r, a);
      CHECK(std::abs(exact.y() - fine.x()) <= 1e-9 * y_scale);
      CHECK(std::abs(exact.z() - fine.y()) <= 1e-9 * n_scale);
      // the 20 strips of MSS crossFlowDrag.m used before: within 1 % of the scale (their
      // error for ∫x² is (Δx/L)² = 1/400 of it; the root's kink adds a little more)
      const Eigen::Vector2d old = midpoint(20, f.v, f.r, a);
      CHECK(std::abs(exact.y() - old.x()) <= 1e-2 * y_scale);
      CHECK(std::abs(exact.z() - old.y()) <= 1e-2 * n_scale);
    }
    // the moments alone at r = 0 and at v = 0, by hand: m0 = 2h v|v|, m2 = 2h³/3 v|v|;
    // pure rotation: m1 = r|r| h⁴/2, m0 = m2 = 0
    const SquareMoments drift = cross_flow_moments(-0.5, 0.0, h);
    CHECK(drift.m0 == doctest::Approx(-0.25 * 2.0 * h).epsilon(1e-14));
    CHECK(drift.m1 == 0.0);
    CHECK(drift.m2 == doctest::Approx(-0.25 * 2.0 * h * h * h / 3.0).epsilon(1e-14));
    const SquareMoments spin = cross_flow_moments(0.0, 0.002, h);
    const double rr = 0.002 * 0.002;
    CHECK(std::abs(spin.m0) <= 1e-14 * rr * h * h * h);
    CHECK(spin.m1 == doctest::Approx(rr * h * h * h * h / 2.0).epsilon(1e-13));
    CHECK(std::abs(spin.m2) <= 1e-14 * rr * h * h * h * h * h);
    CHECK(cross_flow_moments(0.0, 0.0, h).m0 == 0.0);
  }

  TEST_CASE("small drift at service speed gives the MMG result unchanged") {
    const Vessel v = bundled_vessel("kvlcc2");
    const double U = v.service_speed;
    const double beta = 5.0 * kDeg;
    const double u = U * std::cos(beta), vv = -U * std::sin(beta), r = 0.2 * U / v.length;
    CHECK(high_speed_weight(v.blend, v.length, relative_flow(u, vv, r)) == 1.0);
    const Eigen::Vector3d expected = mmg_hull_force(v.mmg, v.scale, u, vv, r);
    CHECK((hull(v, u, vv, r) - expected).norm() == doctest::Approx(0.0).epsilon(1e-12));
  }

  TEST_CASE("the hull force is continuous across the low-speed blend") {
    for (const char* name : {"kvlcc2", "mariner"}) {
      CAPTURE(name);
      const Vessel v = bundled_vessel(name);
      const int n = 4000;
      SUBCASE("in speed, at 10 degrees drift and a small yaw rate") {
        const double top = 1.5 * v.blend.speed_hi;
        const double jump = largest_relative_jump(n, [&](int i) {
          const double U = top * i / n;
          return hull(v, U * std::cos(10 * kDeg), -U * std::sin(10 * kDeg), 0.0002);
        });
        CHECK(jump < 0.01);
      }
      SUBCASE("in drift angle, from ahead through beam to astern") {
        const double U = 0.5 * (v.blend.speed_hi + v.service_speed);
        const double jump = largest_relative_jump(n, [&](int i) {
          const double b = kPi * i / n;
          return hull(v, U * std::cos(b), -U * std::sin(b), 0.0);
        });
        CHECK(jump < 0.01);
      }
      SUBCASE("in yaw rate, through the r' limits") {
        const double U = v.service_speed;
        const double top = 1.5 * v.blend.rprime_hi * U / v.length;
        const double jump = largest_relative_jump(n, [&](int i) { return hull(v, U, 0.0, top * i / n); });
        CHECK(jump < 0.01);
      }
    }
  }

  TEST_CASE("a hull mirrored port to starboard gives mirrored forces") {
    const Vessel v = bundled_vessel("kvlcc2");
    for (const double u : {0.0, 0.3, 2.0, 7.0}) {
      for (const double vv : {0.1, 1.0}) {
        CAPTURE(u);
        CAPTURE(vv);
        const Eigen::Vector3d a = hull(v, u, vv, 0.002);
        const Eigen::Vector3d b = hull(v, u, -vv, -0.002);
        CHECK(b.x() == doctest::Approx(a.x()));
        CHECK(b.y() == doctest::Approx(-a.y()));
        CHECK(b.z() == doctest::Approx(-a.z()));
      }
    }
  }

  TEST_CASE("the cross-flow model resists every motion below the blend speed") {
    const Vessel v = bundled_vessel("kvlcc2");
    // the hull alone does negative work on any small velocity, ahead, astern, sideways or turning
    for (int k = 0; k < 16; ++k) {
      const double a = 2.0 * kPi * k / 16;
      const double u = 0.1 * std::cos(a), vv = 0.1 * std::sin(a), r = 0.0003 * std::sin(3 * a);
      const Eigen::Vector3d f = hull(v, u, vv, r);
      const Eigen::Vector3d coupling(
          (v.scale.mass + v.scale.m_y) * vv * r + v.scale.x_g * v.scale.mass * r * r,
          -(v.scale.mass + v.scale.m_x) * u * r, -v.scale.x_g * v.scale.mass * u * r);
      const double power = (f - coupling).dot(Eigen::Vector3d(u, vv, r)) +
                           (v.scale.m_y - v.scale.m_x) * u * vv * r;  // Munk moment is ideal flow: no work
      CAPTURE(k);
      CHECK(power < 0.0);
    }
  }
}

TEST_SUITE("engine/table") {
  TEST_CASE("a table holds its end values outside its range and gives NaN for NaN") {
    const Table1d t{{0.0, 1.0, 2.0}, {10.0, 20.0, 40.0}};
    CHECK(t(-1.0) == 10.0);
    CHECK(t(0.5) == doctest::Approx(15.0));
    CHECK(t(1.5) == doctest::Approx(30.0));
    CHECK(t(3.0) == 40.0);
    CHECK(std::isnan(t(std::nan(""))));
  }
}
