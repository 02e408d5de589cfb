// Reading a vessel file (TOML) into the engine's read-only vessel model.
//
// The format is specified key by key in scenarios/README.md. In short: every key carries
// its unit in its name (docs/architecture.md §4: `_m`, `_m2`, `_deg`, `_knots`, `_rpm`, ...;
// non-dimensional coefficients have none), the loader converts every value to SI once
// (engine/units.hpp), and it is strict: an unknown key, a missing required key, a value of
// the wrong type or out of range, or a badly formed table is a Problem with file, line,
// column and key (scenarios/error.hpp). Integers are accepted wherever a number is.
// A wind coefficient table may live in its own file (`[wind] ocimf_table = "x.toml"`),
// resolved relative to the directory of the vessel file.
#pragma once
#include <filesystem>
#include <vector>

#include "engine/vessel.hpp"
#include "scenarios/error.hpp"

namespace offrisk::scenarios {

/// Loads the vessel file at path, converts it to SI and calls engine::finalize_vessel, so
/// the result is ready to share between threads. Throws InputError listing every problem
/// of the file (and of the files it references) if there is any; a file that cannot be
/// read is one Problem at line 0, column 0.
engine::Vessel load_vessel(const std::filesystem::path& path);

/// Reads and checks the vessel file at path exactly as load_vessel() does, but returns the
/// problems instead of throwing (for `offrisk validate`). Empty means the file loads.
std::vector<Problem> check_vessel_file(const std::filesystem::path& path);

}  // namespace offrisk::scenarios
