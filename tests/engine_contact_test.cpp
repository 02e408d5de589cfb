// engine/contact: continuous collision detection, impact velocity and energy.
#include <doctest/doctest.h>

#include <cmath>
#include <cstdint>
#include <optional>
#include <random>

#include "engine/contact.hpp"
#include "engine/facility.hpp"
#include "engine/units.hpp"

using namespace offrisk::engine;

namespace {

Polygon box(double x0, double y0, double x1, double y1) {
  return Polygon{{{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}};
}

// a state moving at constant velocity over ground: position, heading, (u, v) in b
State coasting(const Point& p, double psi, double u, double v) {
  State x = State::Zero();
  x[kX] = p.x();
  x[kY] = p.y();
  x[kPsi] = psi;
  x[kU] = u;
  x[kV] = v;
  return x;
}

// the state dt later, in straight, steady motion (still water, no forces)
State advanced(const State& x, double dt) {
  State y = x;
  const double c = std::cos(x[kPsi]), s = std::sin(x[kPsi]);
  y[kX] += (c * x[kU] - s * x[kV]) * dt;
  y[kY] += (s * x[kU] + c * x[kV]) * dt;
  return y;
}

// the first contact of a steady run, with the state at contact
struct Hit {
  Contact contact;
  State x;
};
std::optional<Hit> run_until_contact(const Polygon& body_b, State x, const Polygon& obstacle_n,
                                     double dt, int steps) {
  ContactWorkspace ws;
  prepare(ws, body_b);
  for (int i = 0; i < steps; ++i) {
    const State next = advanced(x, dt);
    if (const auto c = first_contact(body_b, pose_of(x), pose_of(next), obstacle_n, ws))
      return Hit{*c, interpolate_state(x, next, c->tau)};
    x = next;
  }
  return std::nullopt;
}

// a spread-moored FPSO, 300 m x 60 m box, heading north at the origin, and its domain
struct Site {
  Facility f;
  PlacedFacility placed;
};
Site box_fpso() {
  Site s;
  s.f.type = FacilityType::kSpreadMoored;
  s.f.outline_f = box(-150, -30, 150, 30);
  s.f.domain_margin = 46.0;
  finalize_facility(s.f);
  s.placed = make_placed_facility(s.f);
  return s;
}

constexpr double kTankerLength = 280.0, kTankerBeam = 46.0;

}  // namespace

TEST_SUITE("engine/contact") {
  TEST_CASE("a tanker coasting into the outline hits at its coasting speed, the normal part speed times cos(incidence)") {
    const Site site = box_fpso();
    const Polygon tanker = tanker_outline(kTankerLength, kTankerBeam);
    const double speed = 1.5, incidence = 30.0 * kDeg;
    // course: into the FPSO's starboard side (normal +y), 30 deg off the normal towards north
    const Point course(std::sin(incidence), -std::cos(incidence));
    const double psi = std::atan2(course.y(), course.x());
    const Point start = Point(0.0, 30.0) - 200.0 * course;
    const auto hit = run_until_contact(tanker, coasting(start, psi, speed, 0.0), site.placed.outline_n, 0.5, 1000);
    REQUIRE(hit);
    const Contact& c = hit->contact;
    CHECK((c.normal_n - Point(0.0, 1.0)).norm() < 1e-9);
    CHECK(c.point_n.y() == doctest::Approx(30.0).epsilon(1e-6));
    ContactWorkspace ws;
    CHECK(outline_distance(tanker, pose_of(hit->x), site.placed.outline_n, ws) < 1e-5);

    const ImpactVelocity iv = contact_velocity(hit->x, c.point_n, c.normal_n);
    CHECK(iv.speed == doctest::Approx(speed));
    CHECK(iv.normal_speed == doctest::Approx(speed * std::cos(incidence)));
    // the normal is 30 deg off the tanker's axis: a bow impact
    const double a = added_mass_factor(hit->x[kPsi], c.normal_n);
    CHECK(a == 0.1);
    const double mass = 1.2e8;
    CHECK(impact_energy(mass, iv.normal_speed, a) ==
          doctest::Approx(0.5 * (mass + a * mass) * std::pow(speed * std::cos(incidence), 2)));
  }

  TEST_CASE("a pass between the outline and the domain edge touches the domain but not the outline") {
    const Site site = box_fpso();
    const Polygon tanker = tanker_outline(kTankerLength, kTankerBeam);
    // northbound, the tanker's starboard side half a margin off the FPSO's port side
    const double gap = 0.5 * site.f.domain_margin;
    const State x0 = coasting({-600.0, -30.0 - gap - 0.5 * kTankerBeam}, 0.0, 2.0, 0.0);
    CHECK_FALSE(run_until_contact(tanker, x0, site.placed.outline_n, 1.0, 600));
    const auto near = run_until_contact(tanker, x0, site.placed.domain_n, 1.0, 600);
    REQUIRE(near);
    CHECK(near->contact.point_n.x() > -150.0 - site.f.domain_margin - 1e-6);
    // and the closest approach to the outline abeam is the gap
    ContactWorkspace ws;
    CHECK(outline_distance(tanker, {{0.0, x0[kY]}, 0.0}, site.placed.outline_n, ws) == doctest::Approx(gap));
  }

  TEST_CASE("a pass outside the domain touches neither the domain nor the outline") {
    const Site site = box_fpso();
    const Polygon tanker = tanker_outline(kTankerLength, kTankerBeam);
    const double gap = 1.5 * site.f.domain_margin;
    const State x0 = coasting({-600.0, 30.0 + gap + 0.5 * kTankerBeam}, 0.0, 2.0, 0.0);
    CHECK_FALSE(run_until_contact(tanker, x0, site.placed.outline_n, 1.0, 600));
    CHECK_FALSE(run_until_contact(tanker, x0, site.placed.domain_n, 1.0, 600));
  }

  TEST_CASE("a ship at 3 m/s cutting a polygon corner within one 2 s step is detected as a contact, which an end-of-step overlap test misses") {
    // a box-shaped ship 200 m x 40 m heading north, crabbing at 45 deg to port at 3 m/s;
    // its aft-port corner sweeps diagonally across the corner (0, 0) of a square obstacle
    const Polygon ship = box(-100, -20, 100, 20);
    const Polygon obstacle = box(-100, -100, 0, 0);
    const double dt = 2.0, speed = 3.0;
    const State x0 = coasting({97.5, 21.75}, 0.0, speed / std::sqrt(2.0), -speed / std::sqrt(2.0));
    const State x1 = advanced(x0, dt);
    // the naive test: no overlap at either end of the step
    ContactWorkspace ws;
    CHECK(outline_distance(ship, pose_of(x0), obstacle, ws) > 1.0);
    CHECK(outline_distance(ship, pose_of(x1), obstacle, ws) > 1.0);
    // yet they overlap in mid-step (by 0.37 m at τ = 0.5) ...
    CHECK(outline_distance(ship, pose_of(interpolate_state(x0, x1, 0.5)), obstacle, ws) == 0.0);
    // ... and the continuous test finds the first touch, at τ = 1.75 / (6 / √2)
    const auto c = first_contact(ship, pose_of(x0), pose_of(x1), obstacle, ws);
    REQUIRE(c);
    const double tau = 1.75 / (speed * dt / std::sqrt(2.0));
    CHECK(c->tau <= tau);
    CHECK(c->tau >= tau - 2.0 * kContactTimeResolution);
    CHECK((c->normal_n - Point(0.0, 1.0)).norm() < 1e-6);
    const ImpactVelocity iv = contact_velocity(interpolate_state(x0, x1, c->tau), c->point_n, c->normal_n);
    CHECK(iv.speed == doctest::Approx(speed));
    CHECK(iv.normal_speed == doctest::Approx(speed / std::sqrt(2.0)));
  }

  TEST_CASE("the contact time of a head-on approach is found to a millionth of the step") {
    const Polygon ship = box(-100, -20, 100, 20);
    const Polygon wall = box(101, -50, 120, 50);  // 1 m ahead of the bow
    ContactWorkspace ws;
    const auto c = first_contact(ship, {{0.0, 0.0}, 0.0}, {{3.0, 0.0}, 0.0}, wall, ws);
    REQUIRE(c);
    CHECK(c->tau <= 1.0 / 3.0);
    CHECK(c->tau >= 1.0 / 3.0 - 2.0 * kContactTimeResolution);
    CHECK((c->normal_n - Point(-1.0, 0.0)).norm() < 1e-12);
    CHECK(c->point_n.x() == doctest::Approx(101.0).epsilon(1e-6));
  }

  TEST_CASE("a turning ship's swinging bow is detected as a contact at the yaw rate times its lever arm") {
    const Polygon tanker = tanker_outline(kTankerLength, kTankerBeam);
    // a quay 5 m off the starboard bow; the tanker turns to starboard on the spot
    const Polygon quay = box(60, 28, 200, 100);
    State x0 = State::Zero();
    const double dt = 2.0, r = 0.05;
    x0[kR] = r;
    State x1 = x0;
    x1[kPsi] = r * dt;
    ContactWorkspace ws;
    REQUIRE(outline_distance(tanker, pose_of(x0), quay, ws) == doctest::Approx(5.0));
    REQUIRE(outline_distance(tanker, pose_of(x1), quay, ws) == 0.0);
    const auto c = first_contact(tanker, pose_of(x0), pose_of(x1), quay, ws);
    REQUIRE(c);
    CHECK((c->normal_n - Point(0.0, -1.0)).norm() < 1e-9);
    const State xc = interpolate_state(x0, x1, c->tau);
    const ImpactVelocity iv = contact_velocity(xc, c->point_n, c->normal_n);
    // pure rotation about midship: v = r (−y, x), its part into the quay (+y) is r x
    CHECK(iv.normal_speed == doctest::Approx(r * c->point_n.x()));
    CHECK(iv.speed == doctest::Approx(r * c->point_n.norm()));
    CHECK(added_mass_factor(xc[kPsi], c->normal_n) == 0.4);
  }

  TEST_CASE("continuous contact detection agrees with a dense sampling of random steps") {
    const Polygon obstacle = tanker_outline(300.0, 60.0);
    const Polygon body = tanker_outline(250.0, 44.0);
    std::mt19937_64 gen(20240611);
    const auto uniform = [&gen](double lo, double hi) {
      return lo + (hi - lo) * static_cast<double>(gen() >> 11) * 0x1.0p-53;
    };
    ContactWorkspace ws, probe;
    int hits = 0, misses = 0;
    while (hits + misses < 120) {
      // a start pose a few metres clear of the obstacle, then a step of up to 8 m and 5 deg
      const Pose from{{uniform(-300, 300), uniform(-120, 120)}, uniform(-kPi, kPi)};
      const double d0 = outline_distance(body, from, obstacle, probe);
      if (!(d0 > 0.0 && d0 < 6.0)) continue;
      const double len = uniform(0.0, 8.0), dir = uniform(-kPi, kPi);
      const Pose to{from.p_n + len * Point(std::cos(dir), std::sin(dir)), from.psi + uniform(-0.09, 0.09)};
      const auto c = first_contact(body, from, to, obstacle, ws);
      // the first overlapping sample of 1000
      std::optional<double> sampled;
      for (int i = 1; i <= 1000 && !sampled; ++i) {
        const double tau = i / 1000.0;
        const Pose p{from.p_n + tau * (to.p_n - from.p_n), from.psi + tau * wrap_pi(to.psi - from.psi)};
        if (outline_distance(body, p, obstacle, probe) == 0.0) sampled = tau;
      }
      if (sampled) {
        REQUIRE(c);
        CHECK(c->tau <= *sampled);
      }
      if (c) {
        ++hits;
        // the reported pose is touching, within the time resolution
        const Pose p{from.p_n + c->tau * (to.p_n - from.p_n), from.psi + c->tau * wrap_pi(to.psi - from.psi)};
        const double sweep = (to.p_n - from.p_n).norm() + std::abs(wrap_pi(to.psi - from.psi)) * max_radius(body);
        CHECK(outline_distance(body, p, obstacle, probe) <= kContactTimeResolution * sweep + 1e-9);
        CHECK(std::abs(c->normal_n.norm() - 1.0) < 1e-12);
        CHECK(signed_distance(obstacle, c->point_n + 0.01 * c->normal_n) > 0.0);  // normal points out
      } else {
        ++misses;
      }
    }
    CHECK(hits > 20);
    CHECK(misses > 20);
  }

  TEST_CASE("a ship sliding along the obstacle half a millimetre off is no contact, and the search ends") {
    const Polygon ship = box(-100, -20, 100, 20);
    const Polygon wall = box(-500, 20.0005, 500, 60);
    ContactWorkspace ws;
    CHECK_FALSE(first_contact(ship, {{0.0, 0.0}, 0.0}, {{6.0, 0.0}, 0.0}, wall, ws));
  }

  TEST_CASE("bodies that already overlap at the start of the step report a contact at its start") {
    const Polygon ship = box(-100, -20, 100, 20);
    const Polygon wall = box(90, -50, 120, 50);
    ContactWorkspace ws;
    const auto c = first_contact(ship, {{0.0, 0.0}, 0.0}, {{1.0, 0.0}, 0.0}, wall, ws);
    REQUIRE(c);
    CHECK(c->tau == 0.0);
    CHECK(std::abs(c->normal_n.norm() - 1.0) < 1e-12);
    // the normal points OUT of the obstacle, towards the ship: the wall's face at x = 90
    // faces -x (an inward normal would make the ship's 1 m/s into the wall an impact of 0)
    CHECK(c->normal_n.x() < -0.999);
    State moving = State::Zero();
    moving[kU] = 1.0;  // ahead at 1 m/s, heading north: into the wall
    CHECK(contact_velocity(moving, c->point_n, c->normal_n).normal_speed > 0.99);
  }

  TEST_CASE("the added-mass factor is 0.4 for a sideways contact and 0.1 for a bow or stern contact") {
    CHECK(added_mass_factor(0.0, {0.0, 1.0}) == 0.4);
    CHECK(added_mass_factor(0.0, {0.0, -1.0}) == 0.4);
    CHECK(added_mass_factor(0.0, {-1.0, 0.0}) == 0.1);
    CHECK(added_mass_factor(0.0, {1.0, 0.0}) == 0.1);
    CHECK(added_mass_factor(0.5 * kPi, {1.0, 0.0}) == 0.4);  // heading east, struck from the north
    const Point at_40(std::cos(40 * kDeg), std::sin(40 * kDeg)), at_50(std::cos(50 * kDeg), std::sin(50 * kDeg));
    CHECK(added_mass_factor(0.0, at_40) == 0.1);
    CHECK(added_mass_factor(0.0, at_50) == 0.4);
  }

  TEST_CASE("the design reference contact energy: 5000 t at 2 m/s gives 14 MJ sideways and 11 MJ bow or stern") {
    CHECK(impact_energy(5.0e6, 2.0, 0.4) == doctest::Approx(14.0e6));
    CHECK(impact_energy(5.0e6, 2.0, 0.1) == doctest::Approx(11.0e6));
  }

  TEST_CASE("the velocity of the contact point adds the yaw rate times the lever arm") {
    State x = State::Zero();
    x[kX] = 10.0;
    x[kY] = 20.0;
    x[kPsi] = 0.5 * kPi;  // heading east
    x[kU] = 2.0;          // so moving east
    x[kR] = 0.01;         // turning to starboard
    // the bow, 100 m east of midship, swings south at 1 m/s
    const ImpactVelocity iv = contact_velocity(x, {10.0, 120.0}, {1.0, 0.0});
    CHECK(iv.speed == doctest::Approx(std::sqrt(5.0)));
    CHECK(iv.normal_speed == doctest::Approx(1.0));
    // moving away from the obstacle has no normal speed
    CHECK(contact_velocity(x, {10.0, 120.0}, {0.0, 1.0}).normal_speed == 0.0);
  }

  TEST_CASE("the tanker outline is a simple, convex, ship-shaped polygon of the given length and beam") {
    const Polygon t = tanker_outline(kTankerLength, kTankerBeam);
    REQUIRE(is_simple(t));
    CHECK(signed_area(t) > 0.0);
    CHECK(convex_hull(t).vertices.size() == t.vertices.size());
    Point lo = t.vertices[0], hi = t.vertices[0];
    for (const Point& v : t.vertices) {
      lo = lo.cwiseMin(v);
      hi = hi.cwiseMax(v);
    }
    CHECK(hi.x() == doctest::Approx(0.5 * kTankerLength));
    CHECK(lo.x() == doctest::Approx(-0.5 * kTankerLength));
    CHECK(hi.y() == doctest::Approx(0.5 * kTankerBeam));
    CHECK(lo.y() == doctest::Approx(-0.5 * kTankerBeam));
    const double fullness = signed_area(t) / (kTankerLength * kTankerBeam);
    CHECK(fullness > 0.8);
    CHECK(fullness < 0.95);
    CHECK(contains(t, {0.0, 0.0}));
  }
}
