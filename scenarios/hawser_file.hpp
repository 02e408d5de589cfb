// Reading a hawser file (TOML) into the engine's hawser model (engine/hawser.hpp).
//
// The format is specified key by key in scenarios/README.md ("The hawser file"); the
// bundled file is scenarios/hawsers/nylon_21in.toml. In short: the unstretched length
// `length_m`, the breaking load `breaking_load_kN`, an optional `working_limit_fraction`,
// and a `[load_elongation]` table of `strain` [-] against `tension_kN`, both starting at 0,
// strain strictly increasing and tension non-decreasing. Values are converted to SI once
// (kN -> N). The reader is strict (scenarios/toml_reader.hpp): every problem is reported
// with file, line, column and key.
#pragma once
#include <filesystem>
#include <vector>

#include "engine/hawser.hpp"
#include "scenarios/error.hpp"

namespace offrisk::scenarios {

/// Loads the hawser file at path into SI (length [m], tension table strain [-] -> [N],
/// breaking load [N], working limit = working_limit_fraction x breaking load [N], 0 when
/// the key is absent). Throws InputError listing every problem of the file if there is
/// any; a file that cannot be read is one Problem at line 0, column 0.
engine::Hawser load_hawser(const std::filesystem::path& path);

/// Reads and checks the hawser file at path exactly as load_hawser() does, but returns
/// the problems instead of throwing (for `offrisk validate`). Empty means the file loads.
std::vector<Problem> check_hawser_file(const std::filesystem::path& path);

}  // namespace offrisk::scenarios
