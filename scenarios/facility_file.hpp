// Reading a facility file (TOML) into the engine's facility model (engine/facility.hpp):
// a spread-moored FPSO, a turret-moored FPSO or a CALM buoy, its outline, where it lies
// and points, its hawser point, the connection point and the margin of its domain.
//
// The format is specified key by key in scenarios/README.md ("The facility file"); the
// bundled files are scenarios/facilities/*.toml. Coordinates are in the facility frame f
// (x forward, y starboard, origin at the reference point: midship of a spread-moored FPSO,
// the turret of a turret-moored one, the centre of a CALM buoy); the outline is a polygon
// closed implicitly, or, for a CALM buoy, a circle of radius `radius_m`. Angles are
// converted to radians once. The reader is strict (scenarios/toml_reader.hpp): every
// problem is reported with file, line, column and key; an outline that is not a simple
// polygon is reported with the first pair of edges that cross.
#pragma once
#include <filesystem>
#include <string_view>
#include <vector>

#include "engine/facility.hpp"
#include "scenarios/error.hpp"

namespace offrisk::scenarios {

/// Sides of the polygon that stands for a CALM buoy's circular hull: circumscribed
/// (engine::circle_outline), so it contains the circle and lies at most
/// 1/cos(π/24) − 1 = 0.86 % outside it (0.05 m for a 6 m buoy).
constexpr int kCalmBuoySides = 24;

/// Default domain margin [m]: one beam of the bundled offtake tanker, the KVLCC2 (B = 58 m,
/// scenarios/vessels/kvlcc2.toml); the source paper takes "about one beam".
constexpr double kDefaultDomainMarginM = 58.0;

/// Loads the facility file at path in SI and calls engine::finalize_facility, so the
/// result (with its domain) is ready to share between threads. Throws InputError listing
/// every problem of the file if there is any; a file that cannot be read is one Problem at
/// line 0, column 0.
engine::Facility load_facility(const std::filesystem::path& path);

/// Loads a facility file from its text, as load_facility() does the file at path: for an
/// input file kept verbatim in a store (`input_file.content`). path names the file in the
/// problems (`path:line:col: key: ...`, line and column in text). Throws InputError.
engine::Facility load_facility_text(std::string_view text, const std::filesystem::path& path);

/// Reads and checks the facility file at path exactly as load_facility() does, but
/// returns the problems instead of throwing (for `offrisk validate`). Empty means the file
/// loads.
std::vector<Problem> check_facility_file(const std::filesystem::path& path);

}  // namespace offrisk::scenarios
