// Facility files (TOML) to engine::Facility; see facility_file.hpp and scenarios/README.md.
#include "scenarios/facility_file.hpp"

#include <fmt/format.h>

#include <cmath>
#include <cstddef>
#include <optional>
#include <string>
#include <utility>

#include "engine/geometry.hpp"
#include "engine/units.hpp"
#include "scenarios/toml_reader.hpp"

namespace offrisk::scenarios {
namespace {

namespace fs = std::filesystem;
namespace eng = offrisk::engine;
using namespace toml_reader;  // Section, Range, kPositive, ...: the vocabulary of a loader

/// How far outside the outline the hawser point may lie [m]: a chock is on the deck edge,
/// a buoy's hawser bracket a few metres out. Beyond this the point is taken to be in the
/// wrong frame or of the wrong sign (assumption).
constexpr double kHawserPointReach = 10.0;

/// "(x, y)" for messages.
std::string point_text(const eng::Point& p) { return fmt::format("({}, {})", p.x(), p.y()); }

/// A point given as two keys <stem>_x_m and <stem>_y_m, both required.
std::optional<eng::Point> read_point(Section& s, const std::string& stem) {
  const auto x = s.number(stem + "_x_m");
  const auto y = s.number(stem + "_y_m");
  if (!x || !y) return std::nullopt;
  return eng::Point(*x, *y);
}

/// Checks that the vertices form a simple polygon, reporting the first defect found at
/// the outline's keys; true when the polygon is usable.
// Plausible upper bounds (scenarios/README.md): a facility's outline is drawn with tens of
// vertices; a domain corner with a handful of segments.
constexpr std::size_t kMaxOutlineVertices = 10000;
constexpr long long kMaxDomainArcSegments = 64;

bool check_outline(const Section& s, const eng::Polygon& p) {
  const std::vector<eng::Point>& v = p.vertices;
  const std::size_t n = v.size();
  const toml::array* xs = s.peek("outline_x_m")->as_array();
  const auto at_vertex = [&](std::size_t k, std::string message) {
    s.doc().add(xs->get(k)->source(), fmt::format("{}[{}]", s.key_path("outline_x_m"), k),
                std::move(message));
  };

  // a vertex equal to the next one: a zero-length edge (often the closing vertex repeated)
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t next = (k + 1) % n;
    if (v[k] != v[next]) continue;
    if (next == 0) {
      at_vertex(n - 1, fmt::format("repeats the first vertex (got {} twice, expected the outline "
                                   "without its closing vertex: it is closed implicitly)",
                                   point_text(v[0])));
    } else {
      at_vertex(next, fmt::format("repeats vertex {} (got {} twice, expected distinct "
                                  "consecutive vertices)", k, point_text(v[k])));
    }
    return false;
  }

  // two edges that cross or touch (edge k joins vertex k to vertex k + 1, the last one
  // to vertex 0); adjacent edges share a vertex and are tested for folding back instead
  const auto edge_name = [&](std::size_t k) { return fmt::format("{}-{}", k, (k + 1) % n); };
  for (std::size_t i = 0; i < n; ++i) {
    const eng::Point& a0 = v[i];
    const eng::Point& a1 = v[(i + 1) % n];
    for (std::size_t j = i + 1; j < n; ++j) {
      const eng::Point& b0 = v[j];
      const eng::Point& b1 = v[(j + 1) % n];
      const bool adjacent = j == i + 1 || (i == 0 && j == n - 1);
      if (adjacent) {
        // the shared vertex, and the two edges pointing away from it
        const eng::Point shared = j == i + 1 ? a1 : a0;
        const eng::Point ea = (j == i + 1 ? a0 : a1) - shared;
        const eng::Point eb = (j == i + 1 ? b1 : b0) - shared;
        const double cross = ea.x() * eb.y() - ea.y() * eb.x();
        if (cross == 0.0 && ea.dot(eb) > 0.0) {
          s.problem_at("outline_x_m",
                       fmt::format("not a simple polygon (got edge {} folding back onto edge {} at "
                                   "{}, expected edges that meet only at their shared vertices)",
                                   edge_name(j), edge_name(i), point_text(shared)));
          return false;
        }
        continue;
      }
      if (const auto hit = eng::segment_intersection(a0, a1, b0, b1)) {
        s.problem_at("outline_x_m",
                     fmt::format("not a simple polygon (got edge {} crossing edge {} at {}, "
                                 "expected edges that meet only at their shared vertices)",
                                 edge_name(i), edge_name(j), point_text(*hit)));
        return false;
      }
    }
  }

  // what is left for the engine's test: a zero area, or contacts within its tolerance
  if (!eng::is_simple(p)) {
    s.problem_at("outline_x_m",
                 fmt::format("not a simple polygon (got area {} m2 with edges touching within "
                             "rounding, expected a simple polygon of non-zero area)",
                             eng::signed_area(p)));
    return false;
  }
  return true;
}

/// outline_x_m / outline_y_m: >= 3 vertices, as many of each, a simple polygon.
std::optional<eng::Polygon> read_outline(Section& s) {
  const auto x = s.numbers("outline_x_m", kAny, 3);
  const auto y = s.numbers("outline_y_m", kAny, 3);
  if (!x || !y || !check_same_length(s, "outline_x_m", x->size(), "outline_y_m", y->size()))
    return std::nullopt;
  // the simplicity check below is O(n^2), the contact detection O(n) per step
  if (x->size() > kMaxOutlineVertices) {
    s.problem_at("outline_x_m", fmt::format("too many vertices (got {}, expected at most {})", x->size(),
                                            kMaxOutlineVertices));
    return std::nullopt;
  }
  eng::Polygon p;
  for (std::size_t i = 0; i < x->size(); ++i) p.vertices.emplace_back((*x)[i], (*y)[i]);
  if (!check_outline(s, p)) return std::nullopt;
  return p;
}

/// Reads the top level of a facility file into f (every problem goes to root's Document).
void read_facility_root(Section& root, eng::Facility& f) {
  root.string("name", true);
  root.string("description", false);
  const auto type = root.choice("type", {"spread_moored", "turret_moored", "calm_buoy"});
  if (type)
    f.type = *type == "spread_moored" ? eng::FacilityType::kSpreadMoored
             : *type == "turret_moored" ? eng::FacilityType::kTurretMoored
                                        : eng::FacilityType::kCalmBuoy;

  // where it lies and points
  f.position_n.x() = root.optional_number("position_north_m").value_or(0.0);
  f.position_n.y() = root.optional_number("position_east_m").value_or(0.0);
  // [0, 360) deg to (-pi, pi] rad, the engine's range for a heading
  const double heading = root.number("heading_deg", Range{0.0, 360.0, true, false}).value_or(0.0);
  f.heading = (heading > 180.0 ? heading - 360.0 : heading) * eng::kDeg;

  // the outline: a polygon, or a circle for a CALM buoy
  std::optional<eng::Polygon> outline;
  if (!type) {
    for (const char* k : {"outline_x_m", "outline_y_m", "radius_m", "weathervane_time_s"})
      root.find(k);  // known keys: their checks depend on the type, which is bad
  } else if (f.type == eng::FacilityType::kCalmBuoy) {
    for (const char* k : {"outline_x_m", "outline_y_m"})
      root.forbid(k, "type is \"calm_buoy\": the outline is the circle of radius_m");
    if (const auto r = root.number("radius_m", kPositive))
      outline = eng::circle_outline(*r, kCalmBuoySides);
  } else {
    root.forbid("radius_m", "only a calm_buoy is given by its radius");
    outline = read_outline(root);
  }
  if (outline) f.outline_f = *outline;

  const auto hawser = read_point(root, "hawser_point");
  const auto connection = read_point(root, "connection_point");
  f.domain_margin = root.optional_number("domain_margin_m", kPositive).value_or(kDefaultDomainMarginM);
  if (const auto k = root.optional_integer("domain_arc_segments", 1)) {
    // range-checked before the cast: 2^31 would wrap, 1e9 exhaust memory
    if (*k > kMaxDomainArcSegments)
      root.problem_at("domain_arc_segments",
                      fmt::format("out of range (got {}, expected 1 to {})", *k, kMaxDomainArcSegments));
    else
      f.domain_arc_segments = static_cast<int>(*k);
  }

  if (type && f.type == eng::FacilityType::kTurretMoored) {
    f.weathervane_time = root.optional_number("weathervane_time_s", kNonNegative)
                             .value_or(eng::Facility{}.weathervane_time);
  } else if (type) {
    root.forbid("weathervane_time_s", "only a turret_moored FPSO weathervanes");
  }
  if (!outline) return;

  // the points against the outline and the domain
  if (hawser) {
    f.hawser_point_f = *hawser;
    const double d = eng::signed_distance(f.outline_f, *hawser);
    if (d > kHawserPointReach)
      root.problem_at("hawser_point_x_m",
                      fmt::format("off the facility (got {}, {} m outside the outline, expected "
                                  "on it or within {} m of it)", point_text(*hawser), d,
                                  kHawserPointReach));
  }
  if (connection) {
    f.connection_point_f = *connection;
    const double d = eng::signed_distance(f.outline_f, *connection);
    if (d <= 0.0) {
      root.problem_at("connection_point_x_m",
                      fmt::format("inside the facility (got {}, expected a point outside the "
                                  "outline)", point_text(*connection)));
    } else if (root.doc().problems().empty()) {
      eng::finalize_facility(f);
      if (eng::contains(f.domain_f, *connection))
        root.problem_at("connection_point_x_m",
                        fmt::format("inside the domain (got {}, {} m from the outline, expected "
                                    "a point outside the domain, more than about domain_margin_m = {} m "
                                    "from the outline: every connection would be a near miss)",
                                    point_text(*connection), d, f.domain_margin));
    }
  }
}

/// Reads the facility file into f; returns every problem found (empty: f is finalized).
std::vector<Problem> read_facility(const fs::path& path, eng::Facility& f) {
  std::vector<Problem> problems = read_file(path, [&](Section& root) { read_facility_root(root, f); });
  if (problems.empty()) eng::finalize_facility(f);
  return problems;
}

}  // namespace

engine::Facility load_facility(const std::filesystem::path& path) {
  engine::Facility f;
  std::vector<Problem> problems = read_facility(path, f);
  if (!problems.empty()) throw InputError(std::move(problems));
  return f;
}

engine::Facility load_facility_text(std::string_view text, const std::filesystem::path& path) {
  engine::Facility f;
  std::vector<Problem> problems = read_string(path, text, [&](Section& root) { read_facility_root(root, f); });
  if (!problems.empty()) throw InputError(std::move(problems));
  eng::finalize_facility(f);
  return f;
}

std::vector<Problem> check_facility_file(const std::filesystem::path& path) {
  engine::Facility f;
  return read_facility(path, f);
}

}  // namespace offrisk::scenarios
