// Plane geometry of outlines (engine/geometry.hpp).
#include "engine/geometry.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "engine/assert.hpp"
#include "engine/units.hpp"

namespace offrisk::engine {
namespace {

double cross(const Point& a, const Point& b) noexcept { return a.x() * b.y() - a.y() * b.x(); }

// orientation of c relative to the directed line a -> b: > 0 left (positive sense)
double orient(const Point& a, const Point& b, const Point& c) noexcept { return cross(b - a, c - a); }

// c lies within the bounding box of [a, b] (used once c is known to be collinear)
bool in_box(const Point& a, const Point& b, const Point& c) noexcept {
  return std::min(a.x(), b.x()) <= c.x() && c.x() <= std::max(a.x(), b.x()) &&
         std::min(a.y(), b.y()) <= c.y() && c.y() <= std::max(a.y(), b.y());
}

// segments share a point (touching and collinear overlap included); exact predicates
// on the doubles, no tolerance: the callers decide what "touching" means
bool segments_meet(const Point& a0, const Point& a1, const Point& b0, const Point& b1) noexcept {
  const double d1 = orient(b0, b1, a0), d2 = orient(b0, b1, a1);
  const double d3 = orient(a0, a1, b0), d4 = orient(a0, a1, b1);
  if (((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0)))
    return true;
  if (d1 == 0 && in_box(b0, b1, a0)) return true;
  if (d2 == 0 && in_box(b0, b1, a1)) return true;
  if (d3 == 0 && in_box(a0, a1, b0)) return true;
  if (d4 == 0 && in_box(a0, a1, b1)) return true;
  return false;
}

std::size_t next(std::size_t i, std::size_t n) noexcept { return i + 1 == n ? 0 : i + 1; }

}  // namespace

double wrap_360_deg(double deg) noexcept {
  const double w = std::fmod(deg, 360.0);
  return w < 0.0 ? w + 360.0 : w + 0.0;  // + 0.0 turns -0 into 0
}

double wrap_pi(double angle) noexcept {
  // most angles are in range already: std::remainder would return them unchanged (n = 0
  // for |angle| <= π, exactly), so the answer is the same bit for bit, without its cost
  if (angle > -kPi && angle <= kPi) return angle;
  // most of the rest are one turn out (a heading plus a turn, a stern tug's π plus a yaw):
  // for π < |angle| < 2π std::remainder's n is ±1 without a tie, except at angle = -π, whose
  // tie gives π below as angle + 2π does, and angle ∓ 2π is exact (Sterbenz's lemma), so
  // this is its answer bit for bit too (±2π themselves keep the sign of zero it gives)
  if (angle > kPi && angle < 2.0 * kPi) return angle - 2.0 * kPi;
  if (angle <= -kPi && angle > -2.0 * kPi) return angle + 2.0 * kPi;
  const double a = std::remainder(angle, 2.0 * kPi);  // in [−π, π]
  return a <= -kPi ? a + 2.0 * kPi : a;
}

double signed_area(const Polygon& p) noexcept {
  const std::size_t n = p.vertices.size();
  if (n < 3) return 0.0;
  // shoelace about the first vertex, which keeps round-off small far from the origin
  const Point& o = p.vertices[0];
  double twice = 0.0;
  for (std::size_t i = 1; i + 1 < n; ++i) twice += cross(p.vertices[i] - o, p.vertices[i + 1] - o);
  return 0.5 * twice;
}

bool is_simple(const Polygon& p) noexcept {
  const std::size_t n = p.vertices.size();
  if (n < 3) return false;
  for (const Point& v : p.vertices)
    if (!v.allFinite()) return false;

  // size of the polygon, for relative tolerances
  Point lo = p.vertices[0], hi = p.vertices[0];
  for (const Point& v : p.vertices) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  const double size = (hi - lo).norm();
  const double eps = 1e-12 * size;  // round-off scale of the coordinates
  if (!(size > 0.0)) return false;
  if (std::abs(signed_area(p)) <= eps * size) return false;

  for (std::size_t i = 0; i < n; ++i) {
    const Point& a0 = p.vertices[i];
    const Point& a1 = p.vertices[next(i, n)];
    const Point e = a1 - a0;
    if (e.norm() <= eps) return false;  // zero-length edge, e.g. a repeated closing vertex
    // an edge folding back onto the previous one (a spike of zero width)
    const Point f = p.vertices[next(next(i, n), n)] - a1;
    if (std::abs(cross(e, f)) <= eps * (e.norm() + f.norm()) && e.dot(f) < 0.0) return false;
    // non-adjacent edges must not meet at all
    for (std::size_t j = i + 2; j < n; ++j) {
      if (i == 0 && j == n - 1) continue;  // adjacent through the closing vertex
      if (segments_meet(a0, a1, p.vertices[j], p.vertices[next(j, n)])) return false;
    }
  }
  return true;
}

bool contains(const Polygon& p, const Point& q) noexcept {
  // crossing number: count edges crossed by the ray from q towards +x (half-open rule
  // on y so that a vertex on the ray is counted once)
  const std::size_t n = p.vertices.size();
  bool inside = false;
  for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
    const Point& a = p.vertices[i];
    const Point& b = p.vertices[j];
    if ((a.y() > q.y()) != (b.y() > q.y())) {
      const double x_cross = a.x() + (q.y() - a.y()) * (b.x() - a.x()) / (b.y() - a.y());
      if (q.x() < x_cross) inside = !inside;
    }
  }
  return inside;
}

SegmentPoint closest_on_segment(const Point& a, const Point& b, const Point& q) noexcept {
  const Point e = b - a;
  const double len2 = e.squaredNorm();
  // a degenerate segment is its end point
  const double t = len2 > 0.0 ? std::clamp((q - a).dot(e) / len2, 0.0, 1.0) : 0.0;
  return {a + t * e, t};
}

std::optional<Point> segment_intersection(const Point& a0, const Point& a1, const Point& b0,
                                          const Point& b1) noexcept {
  if (!segments_meet(a0, a1, b0, b1)) return std::nullopt;
  const Point r = a1 - a0, s = b1 - b0;
  const double denom = cross(r, s);
  if (denom != 0.0) {
    const double t = std::clamp(cross(b0 - a0, s) / denom, 0.0, 1.0);
    return Point(a0 + t * r);
  }
  // collinear overlap: an end point that lies on the other segment
  if (in_box(b0, b1, a0)) return a0;
  if (in_box(b0, b1, a1)) return a1;
  return b0;
}

double boundary_distance(const Polygon& p, const Point& q) noexcept {
  const std::size_t n = p.vertices.size();
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < n; ++i)
    best = std::min(best, (closest_on_segment(p.vertices[i], p.vertices[next(i, n)], q).point - q).norm());
  return best;
}

double signed_distance(const Polygon& p, const Point& q) noexcept {
  const double d = boundary_distance(p, q);
  return contains(p, q) ? -d : d;
}

bool overlap(const Polygon& a, const Polygon& b) noexcept {
  const std::size_t na = a.vertices.size(), nb = b.vertices.size();
  if (na == 0 || nb == 0) return false;
  for (std::size_t i = 0; i < na; ++i)
    for (std::size_t j = 0; j < nb; ++j)
      if (segments_meet(a.vertices[i], a.vertices[next(i, na)], b.vertices[j], b.vertices[next(j, nb)]))
        return true;
  // no boundary contact: overlapping only if one lies inside the other
  return contains(b, a.vertices[0]) || contains(a, b.vertices[0]);
}

ClosestPoints closest_points(const Polygon& a, const Polygon& b) noexcept {
  const std::size_t na = a.vertices.size(), nb = b.vertices.size();
  ClosestPoints best{std::numeric_limits<double>::infinity(), {0, 0}, {0, 0}};
  if (na == 0 || nb == 0) return best;
  const auto consider = [&best](const Point& pa, const Point& pb) {
    const double d = (pa - pb).norm();
    if (d < best.distance) best = {d, pa, pb};
  };
  // A pair of segments whose bounding boxes lie further apart than the best distance so far
  // can neither touch nor come closer (every distance between them is at least the boxes'
  // gap; touching boxes have a gap of exactly 0), so it is skipped: the pairs left are taken
  // in the same order, so the result is bit for bit the one of all pairs — at a fraction of
  // the work when the polygons are far apart. The margin (1 nm, and 1e-9 relative) is far
  // above the rounding of a computed distance, which could otherwise fall a few ulps below
  // the computed gap. The gap is compared squared (no hypot per pair): its rounding is as
  // far below the margin, and a square that overflows is of a gap beyond any finite best.
  // Skipping fewer pairs is always exact (the brute force); only a skip must be sound.
  const auto beaten = [&best](double gap2) {
    const double bound = best.distance + 1e-9 * (1.0 + best.distance);
    return gap2 > bound * bound;
  };
  Point b_lo = b.vertices[0], b_hi = b.vertices[0];
  for (const Point& q : b.vertices) b_lo = b_lo.cwiseMin(q), b_hi = b_hi.cwiseMax(q);
  const auto gap = [](const Point& lo0, const Point& hi0, const Point& lo1, const Point& hi1) {
    const double gx = std::max({0.0, lo0.x() - hi1.x(), lo1.x() - hi0.x()});
    const double gy = std::max({0.0, lo0.y() - hi1.y(), lo1.y() - hi0.y()});
    return gx * gx + gy * gy;  // squared
  };
  for (std::size_t i = 0; i < na; ++i) {
    const Point& a0 = a.vertices[i];
    const Point& a1 = a.vertices[next(i, na)];
    const Point a_lo = a0.cwiseMin(a1), a_hi = a0.cwiseMax(a1);
    if (beaten(gap(a_lo, a_hi, b_lo, b_hi))) continue;  // no segment of b can do better
    for (std::size_t j = 0; j < nb; ++j) {
      const Point& b0 = b.vertices[j];
      const Point& b1 = b.vertices[next(j, nb)];
      if (beaten(gap(a_lo, a_hi, b0.cwiseMin(b1), b0.cwiseMax(b1)))) continue;
      if (const auto x = segment_intersection(a0, a1, b0, b1)) return {0.0, *x, *x};
      // disjoint segments: the least distance has an end point of one of them
      consider(a0, closest_on_segment(b0, b1, a0).point);
      consider(closest_on_segment(a0, a1, b0).point, b0);
    }
  }
  // boundaries apart: nested polygons still overlap
  if (contains(b, a.vertices[0])) return {0.0, a.vertices[0], a.vertices[0]};
  if (contains(a, b.vertices[0])) return {0.0, b.vertices[0], b.vertices[0]};
  return best;
}

double distance(const Polygon& a, const Polygon& b) noexcept { return closest_points(a, b).distance; }

Point outward_normal(const Polygon& p, std::size_t i, bool positive) noexcept {
  const std::size_t n = p.vertices.size();
  const Point e = (p.vertices[next(i, n)] - p.vertices[i]).normalized();
  return positive ? Point(e.y(), -e.x()) : Point(-e.y(), e.x());
}

Polygon convex_hull(const Polygon& p) {
  std::vector<Point> pts = p.vertices;
  std::sort(pts.begin(), pts.end(), [](const Point& l, const Point& r) {
    return l.x() < r.x() || (l.x() == r.x() && l.y() < r.y());
  });
  pts.erase(std::unique(pts.begin(), pts.end()), pts.end());
  if (pts.size() < 3) return Polygon{pts};
  // Andrew's monotone chain: lower then upper hull, keeping strict left turns only
  std::vector<Point> hull(2 * pts.size());
  std::size_t k = 0;
  for (const Point& q : pts) {
    while (k >= 2 && orient(hull[k - 2], hull[k - 1], q) <= 0.0) --k;
    hull[k++] = q;
  }
  for (std::size_t i = pts.size() - 1, lower = k + 1; i-- > 0;) {
    const Point& q = pts[i];
    while (k >= lower && orient(hull[k - 2], hull[k - 1], q) <= 0.0) --k;
    hull[k++] = q;
  }
  hull.resize(k - 1);  // the last point repeats the first
  return Polygon{hull};
}

Polygon offset_convex_hull(const Polygon& p, double margin, int arc_segments) {
  Polygon hull = convex_hull(p);
  OFFRISK_ASSERT(hull.vertices.size() >= 3);
  if (!(margin > 0.0)) return hull;
  const std::size_t n = hull.vertices.size();
  Polygon out;
  out.vertices.reserve(n * static_cast<std::size_t>(std::max(arc_segments, 1) + 2));
  for (std::size_t i = 0; i < n; ++i) {
    // outward normals of the edges before and after vertex i (the hull is positive)
    const Point n_before = outward_normal(hull, (i + n - 1) % n, true);
    const Point n_after = outward_normal(hull, i, true);
    const double th0 = std::atan2(n_before.y(), n_before.x());
    double turn = std::atan2(n_after.y(), n_after.x()) - th0;  // exterior angle, in (0, π)
    if (turn < 0.0) turn += 2.0 * kPi;
    // at most 90 degrees per tangent segment, so that 1/cos(Δ/2) stays <= √2
    const int k = std::max({arc_segments, 1, static_cast<int>(std::ceil(turn / (0.5 * kPi) - 1e-12))});
    const double step = turn / k;
    const double radius = margin / std::cos(0.5 * step);  // circumscribes the arc
    for (int j = 0; j < k; ++j) {
      const double th = th0 + (j + 0.5) * step;
      out.vertices.emplace_back(hull.vertices[i] + radius * Point(std::cos(th), std::sin(th)));
    }
  }
  return out;
}

Polygon circle_outline(double radius, int sides) {
  OFFRISK_ASSERT(sides >= 3 && radius > 0.0);
  const double r = radius / std::cos(kPi / sides);  // vertices outside, edges tangent
  Polygon out;
  out.vertices.reserve(static_cast<std::size_t>(sides));
  for (int i = 0; i < sides; ++i) {
    const double th = 2.0 * kPi * i / sides;
    out.vertices.emplace_back(r * std::cos(th), r * std::sin(th));
  }
  return out;
}

Point rotate_by(double heading, const Point& p) noexcept {
  const double c = std::cos(heading), s = std::sin(heading);
  return {c * p.x() - s * p.y(), s * p.x() + c * p.y()};
}

Point to_n(const Point& p_local, const Point& origin_n, double heading) noexcept {
  return origin_n + rotate_by(heading, p_local);
}

void transform_into(const Polygon& src_local, const Point& origin_n, double heading,
                    Polygon& dst_n) noexcept {
  OFFRISK_ASSERT(dst_n.vertices.size() == src_local.vertices.size());
  const double c = std::cos(heading), s = std::sin(heading);
  const std::size_t n = src_local.vertices.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Point& q = src_local.vertices[i];
    dst_n.vertices[i] = Point(origin_n.x() + c * q.x() - s * q.y(), origin_n.y() + s * q.x() + c * q.y());
  }
}

double max_radius(const Polygon& p) noexcept {
  double r = 0.0;
  for (const Point& v : p.vertices) r = std::max(r, v.norm());
  return r;
}

}  // namespace offrisk::engine
