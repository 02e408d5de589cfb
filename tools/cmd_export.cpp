// offrisk export STORE --dir D: every table of the store as D/<table>.csv (docs/cli.md). The
// header row is the table's column names, which carry the units (db/README.md); fields
// follow RFC 4180 (reports/csv.hpp): doubles with 17 significant digits, NULL as an empty
// field. D is created if needed; the store is opened read-only.
//
// A sampled store (docs/store.md §10) also gets D/monte_carlo_estimate.csv, which is not a
// table: the Monte Carlo estimates `offrisk query` computes from the stored Cases, each
// with its standard error and 95 % interval, under both near-miss rules (column
// near_miss_counts yes/no): P, collisions only, with near misses, the unassessed
// probability, each failure's contribution and each normal-speed histogram bin; and the
// grid's near misses resolved (near_miss_counts empty). Columns: near_miss_counts, quantity,
// label, lower_mps, upper_mps (a bin's edges, else empty), estimate, standard_error,
// lower95, upper95, cov (empty when the estimate is 0), samples, replicates.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>
#include <system_error>
#include <variant>
#include <vector>

#include <fmt/format.h>

#include "db/risk_reader.hpp"
#include "db/sampling_store.hpp"
#include "db/schema.hpp"
#include "db/store.hpp"
#include "db/table_reader.hpp"
#include "reports/csv.hpp"
#include "risk/near_miss.hpp"
#include "risk/query.hpp"
#include "risk/sampled_query.hpp"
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

// one estimate as the fields of its row (see the file comment)
std::vector<std::string> estimate_row(const std::string& rule, const std::string& quantity, const std::string& label,
                                      const risk::SampledBin* bin, const risk::Estimate& e) {
  const double cov = e.cov();
  return {rule,
          reports::csv_text(quantity),
          reports::csv_text(label),
          bin ? reports::csv_real(bin->lower_mps) : "",
          bin ? reports::csv_real(bin->upper_mps) : "",
          reports::csv_real(e.mean),
          reports::csv_real(e.standard_error),
          reports::csv_real(e.lower95),
          reports::csv_real(e.upper95),
          std::isfinite(cov) ? reports::csv_real(cov) : "",
          reports::csv_integer(e.samples),
          reports::csv_integer(e.replicates)};
}

// D/monte_carlo_estimate.csv of a sampled store; returns its row count
long long write_monte_carlo(db::Database& store, const std::string& path) {
  const auto campaign = db::read_campaign(store);
  const risk::SampledTable t = db::read_sampled_table(store, campaign->campaign_id);
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) throw std::runtime_error(fmt::format("{}: cannot open for writing", path));
  out << reports::csv_record({"near_miss_counts", "quantity", "label", "lower_mps", "upper_mps", "estimate",
                              "standard_error", "lower95", "upper95", "cov", "samples", "replicates"});
  long long rows = 0;
  const auto put = [&](const std::vector<std::string>& fields) {
    out << reports::csv_record(fields);
    ++rows;
  };
  int replicates = 0;
  for (const bool counts : {true, false}) {
    const risk::SampledResult r = risk::evaluate_sampled(t, counts);
    replicates = r.replicates_complete;
    const std::string rule = counts ? "yes" : "no";
    put(estimate_row(rule, "probability_per_approach", "", nullptr, r.probability));
    put(estimate_row(rule, "collisions_only", "", nullptr, r.collisions_only));
    put(estimate_row(rule, "with_near_misses", "", nullptr, r.with_near_misses));
    put(estimate_row(rule, "unassessed_probability", "", nullptr, r.unassessed));
    for (const risk::SampledContribution& c : r.by_failure) put(estimate_row(rule, "by_failure", c.label, nullptr, c.estimate));
    for (const risk::SampledBin& b : r.normal_speed_histogram)
      put(estimate_row(rule, "normal_speed_histogram", "", &b, b.estimate));
  }
  // the grid's near misses resolved by their sampled neighbourhoods (query's numbers)
  const risk::RiskTable grid = db::read_risk_table(store, campaign->campaign_id);
  const risk::NearMissResolution nm =
      risk::resolve_near_misses(risk::evaluate(grid, {true}).probability_per_approach,
                                risk::evaluate(grid, {false}).probability_per_approach,
                                db::read_near_miss_atoms(store, replicates));
  put(estimate_row("", "near_misses_resolved", "", nullptr, nm.resolved));
  if (!out.flush()) throw std::runtime_error(fmt::format("{}: write failed", path));
  return rows;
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
  if (db::count_sampled_cases(*store) > 0) {
    const std::string path = (std::filesystem::path(o.dir) / "monte_carlo_estimate.csv").string();
    const long long rows = write_monte_carlo(*store, path);
    std::printf("%s\n", fmt::format("{}: {} rows (the Monte Carlo estimates with their intervals)", path, rows).c_str());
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
