// Output paths checked before any work; see output_path.hpp.
#include "tools/output_path.hpp"

#include <array>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <system_error>

#include <fmt/format.h>

#include "tools/commands.hpp"

namespace offrisk::tools {

namespace fs = std::filesystem;

namespace {

bool is_sqlite_file(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::array<char, 16> head{};
  if (!in.read(head.data(), head.size())) return false;
  return std::memcmp(head.data(), "SQLite format 3", 16) == 0;  // with its terminating NUL: 16 bytes
}

}  // namespace

void check_not_an_input(const std::string& flag, const std::string& path, const std::vector<std::string>& inputs) {
  for (const std::string& in : inputs) {
    std::error_code eq;
    if (fs::equivalent(path, in, eq))
      throw UsageError(fmt::format("{} {}: that is the input {}; refusing to overwrite it (write to another file)",
                                   flag, path, in));
  }
}

void check_output_path(const std::string& flag, const std::string& path, const std::vector<std::string>& inputs) {
  const fs::path p(path);
  fs::path dir = p.parent_path();
  if (dir.empty()) dir = ".";
  std::error_code ec;
  if (!fs::is_directory(dir, ec))
    throw UsageError(fmt::format("{} {}: no such directory (got '{}', expected an existing directory)", flag, path,
                                 dir.string()));
  const fs::file_status st = fs::status(p, ec);
  if (ec || !fs::exists(st)) return;  // a new file
  if (fs::is_directory(st))
    throw UsageError(fmt::format("{} {}: is a directory (expected a file to write)", flag, path));
  check_not_an_input(flag, path, inputs);
  if (!fs::is_regular_file(st)) return;  // /dev/stdout, a pipe: nothing to lose
  if (is_sqlite_file(p))
    throw UsageError(fmt::format("{} {}: the file exists and is an SQLite database (a store?); refusing to overwrite "
                                 "it (write to another file, or remove it first)",
                                 flag, path));
  if (p.extension() == ".toml")
    throw UsageError(fmt::format("{} {}: the file exists and is a TOML file (an input?); refusing to overwrite it "
                                 "(write to another file, or remove it first)",
                                 flag, path));
}

}  // namespace offrisk::tools
