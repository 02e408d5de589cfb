// offrisk export STORE --dir D: every table of the store as D/<table>.csv (docs/cli.md). The
// header row is the table's column names, which carry the units (db/README.md); fields
// follow RFC 4180 (reports/csv.hpp): doubles with 17 significant digits, NULL as an empty
// field. D is created if needed; the store is opened read-only.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>
#include <system_error>
#include <variant>
#include <vector>

#include <fmt/format.h>

#include "db/schema.hpp"
#include "db/table_reader.hpp"
#include "reports/csv.hpp"
#include "tools/commands.hpp"

namespace offrisk::tools {
namespace {

struct ExportOptions {
  std::string store;
  std::string dir;
};

// a stored value as a CSV field: NULL empty, numbers locale-independent
std::string field(const db::SqlValue& v) {
  struct {
    std::string operator()(std::monostate) const { return {}; }
    std::string operator()(std::int64_t i) const { return reports::csv_integer(i); }
    std::string operator()(double d) const { return reports::csv_real(d); }
    std::string operator()(const std::string& s) const { return reports::csv_text(s); }
  } to_field;
  return std::visit(to_field, v);
}

void run_export(const ExportOptions& o) {
  std::unique_ptr<db::Database> store;
  try {
    store = db::open_store_read_only(o.store);
  } catch (const db::NotAStore& e) {
    throw UsageError(e.what());
  }
  std::error_code ec;
  std::filesystem::create_directories(o.dir, ec);
  if (!std::filesystem::is_directory(o.dir))
    throw UsageError(fmt::format("--dir {}: cannot create the directory{}", o.dir, ec ? " (" + ec.message() + ")" : ""));

  for (const std::string& table : db::table_names(*store)) {
    const std::string path = (std::filesystem::path(o.dir) / (table + ".csv")).string();
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    if (!out) throw std::runtime_error(fmt::format("{}: cannot open for writing", path));
    std::vector<std::string> fields;
    long long rows = 0;
    db::read_table(
        *store, table,
        [&](const std::vector<std::string>& columns) {
          fields.clear();
          for (const std::string& c : columns) fields.push_back(reports::csv_text(c));
          out << reports::csv_record(fields);
        },
        [&](const std::vector<db::SqlValue>& row) {
          fields.clear();
          for (const db::SqlValue& v : row) fields.push_back(field(v));
          out << reports::csv_record(fields);
          ++rows;
        });
    if (!out.flush()) throw std::runtime_error(fmt::format("{}: write failed", path));
    std::printf("%s\n", fmt::format("{}: {} rows", path, rows).c_str());
  }
}

}  // namespace

void register_export(CLI::App& app) {
  auto o = std::make_shared<ExportOptions>();
  CLI::App* cmd = app.add_subcommand("export", "Every table of a store as CSV (headers carry the units)");
  cmd->add_option("store", o->store, "The store (SQLite, opened read-only)")->required();
  cmd->add_option("--dir", o->dir, "Directory for the CSV files (created if needed)")->required();
  cmd->callback([o] { run_export(*o); });
}

}  // namespace offrisk::tools
