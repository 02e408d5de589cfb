// engine/geometry: polygons, distances, the domain offset and the rigid transform.
#include <doctest/doctest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <random>

#include "engine/geometry.hpp"
#include "engine/units.hpp"

using namespace offrisk::engine;

namespace {
Polygon rectangle(double x0, double y0, double x1, double y1) {
  return Polygon{{{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}};
}

// closest_points as it was before any pair was skipped: every pair of segments in order
ClosestPoints closest_points_of_all_pairs(const Polygon& a, const Polygon& b) {
  ClosestPoints best{std::numeric_limits<double>::infinity(), {0, 0}, {0, 0}};
  const std::size_t na = a.vertices.size(), nb = b.vertices.size();
  const auto consider = [&best](const Point& pa, const Point& pb) {
    const double d = (pa - pb).norm();
    if (d < best.distance) best = {d, pa, pb};
  };
  for (std::size_t i = 0; i < na; ++i) {
    const Point& a0 = a.vertices[i];
    const Point& a1 = a.vertices[(i + 1) % na];
    for (std::size_t j = 0; j < nb; ++j) {
      const Point& b0 = b.vertices[j];
      const Point& b1 = b.vertices[(j + 1) % nb];
      if (const auto x = segment_intersection(a0, a1, b0, b1)) return {0.0, *x, *x};
      consider(a0, closest_on_segment(b0, b1, a0).point);
      consider(closest_on_segment(a0, a1, b0).point, b0);
    }
  }
  if (contains(b, a.vertices[0])) return {0.0, a.vertices[0], a.vertices[0]};
  if (contains(a, b.vertices[0])) return {0.0, b.vertices[0], b.vertices[0]};
  return best;
}

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }
}  // namespace

TEST_SUITE("engine/geometry") {
  TEST_CASE("a polygon's area is positive when its vertices turn from x towards y") {
    const Polygon square = rectangle(0, 0, 1, 1);
    CHECK(signed_area(square) == doctest::Approx(1.0));
    const Polygon reversed{std::vector<Point>(square.vertices.rbegin(), square.vertices.rend())};
    CHECK(signed_area(reversed) == doctest::Approx(-1.0));
    // the outward normal of the first edge (along +x) of the positive square points to -y
    const Point n = outward_normal(square, 0, true);
    CHECK(n.x() == doctest::Approx(0.0));
    CHECK(n.y() == doctest::Approx(-1.0));
    CHECK(outward_normal(reversed, 2, false).y() == doctest::Approx(-1.0));
  }

  TEST_CASE("containment and signed distance tell inside from outside in a non-convex outline") {
    // an L shape: the notch at (1.5, 1.5) is outside
    const Polygon ell{{{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}}};
    CHECK(contains(ell, {0.5, 0.5}));
    CHECK(contains(ell, {0.5, 1.5}));
    CHECK_FALSE(contains(ell, {1.5, 1.5}));
    CHECK_FALSE(contains(ell, {3.0, 0.5}));
    CHECK(signed_distance(ell, {0.5, 0.5}) == doctest::Approx(-0.5));
    CHECK(signed_distance(ell, {1.5, 1.5}) == doctest::Approx(0.5));
    CHECK(signed_distance(ell, {5.0, 4.0}) == doctest::Approx(3.0 * std::sqrt(2.0)));  // from the corner (2, 1)
  }

  TEST_CASE("the distance between polygons is the gap, and zero when they cross or nest") {
    const Polygon a = rectangle(0, 0, 10, 4);
    CHECK(distance(a, rectangle(13, 0, 20, 4)) == doctest::Approx(3.0));
    CHECK(distance(a, rectangle(13, 8, 20, 12)) == doctest::Approx(5.0));  // corner to corner, 3-4-5
    CHECK(distance(a, rectangle(8, 2, 20, 12)) == 0.0);                    // crossing
    CHECK(distance(a, rectangle(2, 1, 3, 2)) == 0.0);                      // nested inside a
    CHECK(distance(rectangle(2, 1, 3, 2), a) == 0.0);
    CHECK(overlap(a, rectangle(-1, -1, 11, 5)));  // a nested inside
    CHECK_FALSE(overlap(a, rectangle(10.001, 0, 12, 4)));
    const ClosestPoints cp = closest_points(a, rectangle(13, 8, 20, 12));
    CHECK((cp.on_a - Point(10, 4)).norm() < 1e-12);
    CHECK((cp.on_b - Point(13, 8)).norm() < 1e-12);
  }

  TEST_CASE("is_simple accepts outlines and rejects a bow-tie, too few vertices, collinear points and a repeated closing vertex") {
    CHECK(is_simple(rectangle(0, 0, 300, 60)));
    CHECK(is_simple(Polygon{{{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}}}));  // non-convex is fine
    CHECK(is_simple(circle_outline(10.0, 16)));
    CHECK_FALSE(is_simple(Polygon{{{0, 0}, {1, 1}, {1, 0}, {0, 1}}}));  // bow-tie: edges cross
    CHECK_FALSE(is_simple(Polygon{{{0, 0}, {1, 0}}}));                   // cannot close: a line
    CHECK_FALSE(is_simple(Polygon{}));
    CHECK_FALSE(is_simple(Polygon{{{0, 0}, {1, 1}, {2, 2}, {3, 3}}}));   // zero area
    CHECK_FALSE(is_simple(Polygon{{{0, 0}, {1, 0}, {1, 1}, {0, 1}, {0, 0}}}));  // closed explicitly
    CHECK_FALSE(is_simple(Polygon{{{0, 0}, {2, 0}, {1, 0}, {1, 1}}}));   // an edge folds back
    CHECK_FALSE(is_simple(Polygon{{{0, 0}, {4, 0}, {4, 4}, {2, 0}, {0, 4}}}));  // a vertex on an edge
    CHECK_FALSE(is_simple(Polygon{{{0, 0}, {1, 0}, {std::nan(""), 1}}}));
  }

  TEST_CASE("the offset domain contains the outline, one margin away on the flat sides") {
    const Polygon hull = rectangle(-150, -30, 150, 30);  // an FPSO-sized box
    const double margin = 46.0;
    for (int segments : {1, 2, 4, 8}) {
      CAPTURE(segments);
      const Polygon domain = offset_convex_hull(hull, margin, segments);
      REQUIRE(is_simple(domain));
      CHECK(signed_area(domain) > 0.0);
      CHECK(distance(hull, domain) == 0.0);  // nested
      for (const Point& v : hull.vertices) CHECK(contains(domain, v));
      // abeam and ahead of the flat sides the boundary is exactly `margin` away
      CHECK(boundary_distance(domain, {0.0, 30.0}) == doctest::Approx(margin));
      CHECK(boundary_distance(domain, {0.0, -30.0}) == doctest::Approx(margin));
      CHECK(boundary_distance(domain, {150.0, 0.0}) == doctest::Approx(margin));
      // every boundary vertex is between margin and margin / cos(Δ/2) from the hull
      const double step = 0.5 * kPi / segments;
      for (const Point& v : domain.vertices) {
        const double d = boundary_distance(hull, v);
        CHECK(d >= margin * (1.0 - 1e-12));
        CHECK(d <= margin / std::cos(0.5 * step) * (1.0 + 1e-12));
      }
    }
    // one segment per corner is the mitred (sharp) offset of a rectangle
    CHECK(offset_convex_hull(hull, margin, 1).vertices.size() == 4);
    CHECK(signed_area(offset_convex_hull(hull, margin, 1)) == doctest::Approx(392.0 * 152.0));
  }

  TEST_CASE("the domain of a non-convex outline offsets its convex hull") {
    const Polygon ell{{{0, 0}, {20, 0}, {20, 10}, {10, 10}, {10, 20}, {0, 20}}};
    const Polygon hull = convex_hull(ell);
    CHECK(hull.vertices.size() == 5);
    CHECK(signed_area(hull) == doctest::Approx(350.0));
    const Polygon domain = offset_convex_hull(ell, 5.0, 6);
    CHECK(is_simple(domain));
    CHECK(contains(domain, {13.0, 13.0}));  // the notch is inside the domain
    CHECK(boundary_distance(domain, {13.0, 13.0}) == doctest::Approx(5.0 + 4.0 / std::sqrt(2.0)));
    CHECK(offset_convex_hull(ell, 0.0, 4).vertices.size() == hull.vertices.size());
  }

  TEST_CASE("transform_into turns a polygon clockwise from north and moves it without changing its area") {
    const Polygon local{{{10, 0}, {0, 2}, {-10, 0}, {0, -2}}};
    Polygon placed{std::vector<Point>(4)};
    transform_into(local, {100.0, 50.0}, 0.5 * kPi, placed);  // heading east
    // the bow (10, 0) in b points east: at (100, 60) in n; starboard (0, 2) points south
    CHECK((placed.vertices[0] - Point(100, 60)).norm() < 1e-12);
    CHECK((placed.vertices[1] - Point(98, 50)).norm() < 1e-12);
    CHECK(signed_area(placed) == doctest::Approx(signed_area(local)));
    CHECK((to_n({10, 0}, {100.0, 50.0}, 0.5 * kPi) - placed.vertices[0]).norm() < 1e-12);
    CHECK(max_radius(local) == doctest::Approx(10.0));
  }

  TEST_CASE("geometry angles wrap to the half-open interval from minus pi to pi") {
    CHECK(wrap_pi(kPi) == doctest::Approx(kPi));
    CHECK(wrap_pi(-kPi) == doctest::Approx(kPi));
    CHECK(wrap_pi(3.0 * kPi + 0.1) == doctest::Approx(-kPi + 0.1));
    CHECK(wrap_pi(-0.2) == doctest::Approx(-0.2));
  }

  TEST_CASE("wrap_pi's one-turn shortcut gives std::remainder's answer bit for bit") {
    // the definition the shortcut stands in for (geometry.cpp): remainder, -π taken to π
    const auto by_remainder = [](double a) {
      const double w = std::remainder(a, 2.0 * kPi);
      return w <= -kPi ? w + 2.0 * kPi : w;
    };
    const auto same_bits = [](double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; };
    // the edges (±π, ±2π and their neighbours, where ties and the sign of zero live) and a
    // sweep over ±7 rad
    int differ = 0, tried = 0;
    const auto check = [&](double a) {
      ++tried;
      if (!same_bits(wrap_pi(a), by_remainder(a))) ++differ;
    };
    for (const double edge : {kPi, -kPi, 2.0 * kPi, -2.0 * kPi}) {
      double up = edge, down = edge;
      for (int i = 0; i < 64; ++i) {
        check(up);
        check(down);
        up = std::nextafter(up, 10.0);
        down = std::nextafter(down, -10.0);
      }
    }
    for (int i = -70000; i <= 70000; ++i) check(i * 1e-4 + 1e-9 * (i % 7));
    CHECK(tried == 4 * 128 + 140001);
    CHECK(differ == 0);
  }

  TEST_CASE("directions wrap to 0 up to 360 degrees as a compass reads them, never to minus zero") {
    CHECK(wrap_360_deg(-145.0) == 215.0);  // a current stored as atan2 gave it
    CHECK(wrap_360_deg(360.0) == 0.0);
    CHECK(wrap_360_deg(725.0) == 5.0);
    CHECK(wrap_360_deg(305.0) == 305.0);
    CHECK_FALSE(std::signbit(wrap_360_deg(-0.0)));
    CHECK_FALSE(std::signbit(wrap_360_deg(-720.0)));
  }

  TEST_CASE("a circle outline circumscribes its circle") {
    const Polygon c = circle_outline(5.0, 12);
    CHECK(c.vertices.size() == 12);
    CHECK(signed_area(c) > kPi * 25.0);
    CHECK(boundary_distance(c, {0.0, 0.0}) == doctest::Approx(5.0));
  }

  TEST_CASE("the pruned closest points equal those of all pairs bit for bit, from overlap to far apart") {
    // a tanker-like hull (pointed bow, square stern) placed about a round and a square
    // obstacle at random headings and ranges, many of them within a few metres or touching
    const Polygon hull{{{-160, -28}, {120, -28}, {160, 0}, {120, 28}, {-160, 28}}};
    const Polygon obstacles[] = {circle_outline(60.0, 24), rectangle(-150, -30, 150, 30)};
    std::mt19937_64 gen(20261224);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    Polygon placed = hull;
    int tried = 0, differ = 0, touching = 0;
    for (const Polygon& obstacle : obstacles) {
      for (int k = 0; k < 4000; ++k) {
        const double bearing = 2.0 * kPi * unit(gen), heading = 2.0 * kPi * unit(gen);
        // ranges from overlapping to 1 km, denser near contact
        const double range = 60.0 + 240.0 * std::pow(unit(gen), 3.0) + (k % 10 == 0 ? 1000.0 * unit(gen) : 0.0);
        transform_into(hull, Point(range * std::cos(bearing), range * std::sin(bearing)), heading, placed);
        const ClosestPoints fast = closest_points(placed, obstacle);
        const ClosestPoints all = closest_points_of_all_pairs(placed, obstacle);
        ++tried;
        touching += fast.distance == 0.0;
        differ += !(same_bits(fast.distance, all.distance) && same_bits(fast.on_a.x(), all.on_a.x()) &&
                    same_bits(fast.on_a.y(), all.on_a.y()) && same_bits(fast.on_b.x(), all.on_b.x()) &&
                    same_bits(fast.on_b.y(), all.on_b.y()));
      }
    }
    CHECK(tried == 8000);
    CHECK(touching > 100);  // the overlapping poses are tried too
    CHECK(differ == 0);
  }
}
