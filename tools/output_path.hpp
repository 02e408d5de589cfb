// Output paths (--html, --trace, ...) checked before any work is done (issue 18, item 1):
// a typo must never overwrite a store or an input file, and a path in a missing folder is
// said at once, not after a long run.
#pragma once
#include <string>
#include <vector>

namespace offrisk::tools {

/// Checks the file a command will write at `path` (named by `flag`, e.g. "--html").
/// Throws UsageError (exit 2), naming the flag and the path, when:
///  - its folder does not exist (or is not a folder);
///  - it is a directory;
///  - it is the same file as one of `inputs` (compared by filesystem identity,
///    std::filesystem::equivalent, so `./S.db`, a hard link or a symlink count too);
///  - it exists and is an SQLite database (its first 16 bytes are "SQLite format 3\0": a
///    store, or another program's database);
///  - it exists and its name ends in ".toml" (an input file of offrisk, named or
///    referenced: no output of offrisk is TOML).
/// Anything else, a new file, or an existing non-regular file such as /dev/stdout, passes.
void check_output_path(const std::string& flag, const std::string& path, const std::vector<std::string>& inputs);

/// Throws UsageError when path is the same file as one of inputs (filesystem identity):
/// for a store path (--db), whose other checks are db::check_store_for_writing's.
void check_not_an_input(const std::string& flag, const std::string& path, const std::vector<std::string>& inputs);

}  // namespace offrisk::tools
