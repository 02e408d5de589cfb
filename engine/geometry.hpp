// Plane geometry of outlines: polygons, their area, simplicity, containment, distances,
// the offset that turns a facility's outline into its domain, and the rigid transform that
// places an outline given in a body frame into the earth frame n.
//
// Frames and orientation. A polygon is a list of vertices in one frame (b, f or n: all are
// right-handed with x forward or north and y starboard or east, seen from above). It is
// closed implicitly: the last vertex connects to the first, which must NOT be repeated.
// Its orientation is the sign of the shoelace area
//     A = ½ Σ_i (x_i y_{i+1} − x_{i+1} y_i):
// positive when the vertices run in the frame's positive rotation sense, from +x towards
// +y — the sense of a positive heading or yaw rate, i.e. CLOCKWISE on a chart seen from
// above with north up. Every function here accepts either orientation; every polygon this
// module and contact.hpp build is positively oriented. The outward normal of edge
// (a -> b) of a positive polygon is (e_y, −e_x) with e = (b − a)/|b − a|.
//
// Rigid transform (Fossen 2021 eq. (2.41), planar): p_n = o_n + R(ψ) p_local with
//     R(ψ) = [cos ψ  −sin ψ ; sin ψ  cos ψ],  ψ clockwise from north.
//
// Units: metres, radians. Cost: distance and overlap tests are O(N M) for N and M
// vertices (outlines have tens of vertices; a spatial index would not pay). Functions
// marked noexcept never allocate; the builders (convex_hull, offset_convex_hull,
// circle_outline) allocate and are for set-up only.
#pragma once
#include <Eigen/Core>

#include <cstddef>
#include <optional>
#include <vector>

namespace offrisk::engine {

using Point = Eigen::Vector2d;  ///< a point or vector in one frame [m]

/// A simple polygon, closed implicitly (last vertex -> first). See the file comment for
/// orientation. Validated with is_simple() where it enters the program (scenarios/).
struct Polygon {
  std::vector<Point> vertices;
};

/// Wraps an angle to (−π, π] [rad]. (Named so as not to clash with the file-local
/// wrap_angle/wrap helpers elsewhere in engine/.)
double wrap_pi(double angle) noexcept;

/// Wraps a direction to [0, 360) [deg], as a compass reads it (never "-0").
double wrap_360_deg(double deg) noexcept;

/// Shoelace area [m^2]: positive for vertices running from +x towards +y (see file
/// comment), negative for the other sense, 0 for fewer than 3 vertices.
double signed_area(const Polygon& p) noexcept;

/// True when p is a usable outline: at least 3 finite vertices, no zero-length edge (so a
/// repeated closing vertex is rejected), non-zero area, no two edges that cross or touch
/// other than adjacent edges at their shared vertex, and no edge folding back onto the
/// previous one. Tolerances are relative to the size of the polygon (1e-12 of its
/// bounding-box diagonal). Used by input validation.
bool is_simple(const Polygon& p) noexcept;

/// True when q lies inside p (crossing-number rule). A point exactly on the boundary may
/// be reported either way; use signed_distance() when a tolerance matters.
bool contains(const Polygon& p, const Point& q) noexcept;

/// Distance from q to the boundary of p [m], >= 0.
double boundary_distance(const Polygon& p, const Point& q) noexcept;

/// Signed distance from q to p [m]: positive outside, negative inside, 0 on the boundary.
double signed_distance(const Polygon& p, const Point& q) noexcept;

/// True when the two polygons share any point (boundaries touch or cross, or one lies
/// inside the other).
bool overlap(const Polygon& a, const Polygon& b) noexcept;

/// Least distance between the two polygons [m]; 0 when they overlap.
double distance(const Polygon& a, const Polygon& b) noexcept;

/// The two points that realise distance(a, b). When the polygons overlap, distance is 0
/// and on_a == on_b is one shared point.
struct ClosestPoints {
  double distance = 0.0;  ///< [m], >= 0
  Point on_a{0.0, 0.0};   ///< on the boundary of a
  Point on_b{0.0, 0.0};   ///< on the boundary of b
};
ClosestPoints closest_points(const Polygon& a, const Polygon& b) noexcept;

/// The point of segment [a, b] nearest to q, and its parameter t in [0, 1] (point = a + t (b − a)).
struct SegmentPoint {
  Point point{0.0, 0.0};
  double t = 0.0;
};
SegmentPoint closest_on_segment(const Point& a, const Point& b, const Point& q) noexcept;

/// The intersection of segments [a0, a1] and [b0, b1] (one common point if they overlap
/// along a line), or nullopt when they share no point.
std::optional<Point> segment_intersection(const Point& a0, const Point& a1, const Point& b0,
                                          const Point& b1) noexcept;

/// Unit outward normal of edge i (vertex i -> vertex i+1) of p; positive tells the
/// orientation (signed_area(p) > 0), passed in so that the call stays O(1).
Point outward_normal(const Polygon& p, std::size_t i, bool positive) noexcept;

/// Convex hull of the vertices, positively oriented, collinear points dropped (Andrew's
/// monotone chain). Allocates.
Polygon convex_hull(const Polygon& p);

/// The facility's DOMAIN: the set of points within `margin` [m] of the convex hull of p,
/// approximated from OUTSIDE by a polygon (positively oriented). Choice and its reasons:
/// - The hull, not the outline itself, is offset: a domain is a keep-out zone, and a
///   notch in an outline is not a place the tanker may enter. For the convex outlines of
///   FPSOs and buoys the two agree.
/// - Straight sides are the hull's edges moved out by exactly `margin`.
/// - Each corner is a circular arc of radius `margin` about the hull vertex, replaced by
///   k tangent segments (a circumscribed polygon: vertices at radius margin / cos(Δ/2)
///   on the bisectors of k equal sub-angles Δ). So every point of the domain's boundary is
///   between margin and margin / cos(Δ/2) from the hull — never closer, hence
///   conservative. k = max(arc_segments, ceil(corner angle / 90°)); arc_segments = 1
///   gives the mitred corner for a rectangle.
/// margin <= 0 returns the hull. Precondition: p has >= 3 non-collinear vertices.
/// Allocates (set-up only).
Polygon offset_convex_hull(const Polygon& p, double margin, int arc_segments);

/// A regular polygon with `sides` vertices CIRCUMSCRIBING the circle of `radius` [m]
/// about the origin (so it contains the circle), positively oriented, one vertex on +x.
/// For a CALM buoy's outline. Allocates.
Polygon circle_outline(double radius, int sides);

/// Rotation by heading ψ [rad] (clockwise from north): R(ψ) p.
Point rotate_by(double heading, const Point& p) noexcept;

/// Places a point given in a local frame (b or f): o_n + R(ψ) p_local.
Point to_n(const Point& p_local, const Point& origin_n, double heading) noexcept;

/// Places an outline given in a local frame (b or f) into n: dst_n[i] = o_n + R(ψ) src[i].
/// dst_n must already hold src_local.vertices.size() vertices (checked by assertion);
/// nothing is allocated. Orientation and area are preserved (det R = 1).
void transform_into(const Polygon& src_local, const Point& origin_n, double heading,
                    Polygon& dst_n) noexcept;

/// Largest distance of a vertex from the frame's origin [m]: the radius of the circle
/// about the origin that contains the polygon.
double max_radius(const Polygon& p) noexcept;

}  // namespace offrisk::engine
