// offrisk compare STORE... [--label NAME]... [--near-miss-counts yes|no] [--set PATH=P]...
//                         [--renormalise] [--json] [--html OUT.html]
// Several campaigns side by side (e.g. one campaign run with three tug configurations):
// each store answered exactly as `offrisk query` answers it (tools/store_query.hpp: opened
// read-only, the same --set what-ifs applied to each), then formatted together by
// reports/compare_report (text or JSON on stdout; --html also writes one self-contained
// report). Bad input exits 2 with one line "offrisk compare: ..." and writes nothing: fewer
// than two stores, a --label count that is not the store count, a missing store or a file
// that is no store, a --set a store cannot take (the line names the store), two stores with
// the same label, or an --html path that is one of the stores.
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <fmt/format.h>

#include "db/store.hpp"
#include "reports/chart_libraries.hpp"
#include "reports/compare_report.hpp"
#include "tools/commands.hpp"
#include "tools/output_path.hpp"
#include "tools/store_query.hpp"

namespace offrisk::tools {
namespace {

struct CompareOptions {
  std::vector<std::string> stores;
  std::vector<std::string> labels;
  std::string near_miss_counts = "yes";
  std::vector<std::string> sets;
  bool renormalise = false;
  bool json = false;
  std::string html;
};

// the flags that need no store: checked before any store is read
void check_flags(const CompareOptions& o) {
  if (o.stores.size() < 2)
    throw UsageError(fmt::format("at least two stores to compare (got {})", o.stores.size()));
  if (!o.labels.empty() && o.labels.size() != o.stores.size())
    throw UsageError(fmt::format("--label: one per store, in order (got {} for {} stores)", o.labels.size(),
                                 o.stores.size()));
  if (o.html.empty()) return;
  for (const std::string& store : o.stores) {
    std::error_code ec;
    if (o.html == store || std::filesystem::equivalent(o.html, store, ec))
      throw UsageError(fmt::format("--html {}: that is the store {}; the report must go to another file", o.html, store));
  }
  check_output_path("--html", o.html, o.stores);  // a missing folder, another store, an input file
}

void run_compare(const CompareOptions& o) {
  check_flags(o);
  const std::vector<risk::Override> overrides = parse_sets(o.sets);
  // a build without the libraries must not write a report whose charts cannot render
  std::optional<reports::ChartLibraries> libraries;
  if (!o.html.empty()) {
    libraries = reports::bundled_chart_libraries();
    if (!libraries)
      throw std::runtime_error(fmt::format("this offrisk was built without the report's charting libraries "
                                           "(expected in {}): install them with `npm ci --prefix reports/web` and "
                                           "build again",
                                           reports::chart_libraries_folder()));
  }

  // each store as `offrisk query` answers it
  const risk::QueryOptions q{o.near_miss_counts == "yes"};
  const risk::OverrideOptions what_if{o.renormalise};
  std::vector<reports::CompareStore> compared;
  for (std::size_t i = 0; i < o.stores.size(); ++i) {
    StoreQuery s = read_store_query(o.stores[i]);
    reports::CompareStore c;
    c.path = o.stores[i];
    c.label = o.labels.empty() ? db::read_campaign(*s.store)->row.name : o.labels[i];
    try {
      c.result = answer_query(s, overrides, q, what_if);
    } catch (const risk::OverrideError& e) {
      throw UsageError(fmt::format("{}: --set {}", o.stores[i], e.what()));
    }
    c.rounds = std::move(s.rounds);
    compared.push_back(std::move(c));
  }

  // the labels tell the stores apart in every table and chart
  for (std::size_t i = 0; i < compared.size(); ++i)
    for (std::size_t j = 0; j < i; ++j)
      if (compared[i].label == compared[j].label)
        throw UsageError(fmt::format("{} and {} are both labelled \"{}\"{}: give each store its own --label",
                                     compared[j].path, compared[i].path, compared[i].label,
                                     o.labels.empty() ? " (their campaign's name)" : ""));

  std::string out = o.json ? reports::compare_json(compared) + "\n" : reports::compare_text(compared);
  if (libraries) {
    const std::string page = reports::render_compare_html(compared, *libraries);
    write_file(o.html, page);
    if (!o.json) out += fmt::format("\n{}: the compare report of {} stores ({} bytes)\n", o.html, compared.size(),
                                    page.size());
  }
  std::fputs(out.c_str(), stdout);
}

}  // namespace

void register_compare(CLI::App& app) {
  auto o = std::make_shared<CompareOptions>();
  CLI::App* cmd = app.add_subcommand(
      "compare", "Several stores side by side: P, contributions by failure and collision-velocity histograms, each "
                 "store answered as `offrisk query` answers it, with the ratio of each P to the first store's");
  cmd->add_option("stores", o->stores, "The stores (two or more, opened read-only); the first is the baseline")
      ->required();
  cmd->add_option("--label", o->labels,
                  "The name a store is shown by, one per store in order (default: its campaign's name)")
      ->allow_extra_args(false);  // one value per --label: the stores may follow
  cmd->add_option("--near-miss-counts", o->near_miss_counts,
                  "Count near misses (domain entries) as collisions, the source paper's rule")
      ->check(CLI::IsMember({"yes", "no"}))
      ->default_str("yes");
  cmd->add_option("--set", o->sets,
                  "Assume another probability in every store, as query --set: failure.TYPE=P, "
                  "failure.TYPE.position[K]=P, climate.wind[K]=P, climate.waves[K]=P, climate.current[K]=P (repeatable)")
      ->allow_extra_args(false);
  cmd->add_flag("--renormalise", o->renormalise,
                "When --set breaks a sum (positions or sectors of a component must sum to 1), scale the ones not set");
  cmd->add_flag("--json", o->json, "Print one JSON object on stdout: {\"stores\": [...], \"ratios\": [...]}");
  cmd->add_option("--html", o->html,
                  "Also write the comparison as one self-contained HTML report (works offline); not a store's path");
  cmd->callback([o] {
    try {
      run_compare(*o);
    } catch (const UsageError& e) {
      throw UsageError("compare", e.what());  // "offrisk compare: ..."
    }
  });
}

}  // namespace offrisk::tools
