// offrisk refine STORE [--tolerance X] [--max-runs N] [--until-converged] [--threads N]
// [--json]: refinement rounds (docs/cli.md, docs/store.md §6, risk/refine.hpp). The campaign is
// rebuilt from the input files the store holds; a round is proposed from the stored
// outcomes, written (cells, positions, Cases, its `round` row) in one transaction, and
// its Cases run in committed batches like `offrisk run`, so a killed refine resumes where
// it stopped: the next call first runs the stored Cases that have no outcome, then records
// the P of their round. Ctrl-C exits with status 3.
//
// Stop rules, recorded on the last round: |ΔP| / P below --tolerance in
// --converged-rounds rounds running (risk/rounds.hpp says why 2 by default), the run
// budget spent, no outcome changes between neighbours, or only negligible ones left
// (splits that together could move P by at most --negligible-fraction × tolerance × P).
// Without --until-converged one round is done (a round left unfinished by a kill counts
// as that round).
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <unordered_set>
#include <vector>

#include <fmt/format.h>

#include "db/database.hpp"
#include "db/key_index.hpp"
#include "db/refinement.hpp"
#include "db/risk_reader.hpp"
#include "db/schema.hpp"
#include "reports/json.hpp"
#include "risk/query.hpp"
#include "risk/refine.hpp"
#include "risk/rounds.hpp"
#include "tools/commands.hpp"
#include "tools/mpi.hpp"
#include "tools/run_loop.hpp"
#include "tools/stored_campaign.hpp"

namespace offrisk::tools {
namespace {

struct RefineFlags {
  std::string store;
  double tolerance = 0.05;
  int converged_rounds = 2;
  double negligible_fraction = 0.1;
  long long max_runs = -1;  // -1: no budget
  bool until_converged = false;
  unsigned threads = 0;
  std::size_t batch = 64;
  std::string near_miss_counts = "yes";
  bool force = false;
  bool json = false;
};

std::string fmt_change(const std::optional<double>& r) { return r ? fmt::format("{:.3g}", *r) : std::string("-"); }

void refine(const RefineFlags& o) {
  if (mpi::distributed()) throw UsageError("refine: rounds run on one machine (its threads); start it without mpirun or srun");
  if (!std::filesystem::is_regular_file(o.store)) throw UsageError(fmt::format("{}: no such store", o.store));
  if (!(o.tolerance >= 0.0)) throw UsageError(fmt::format("--tolerance: must be >= 0 (got {})", o.tolerance));
  if (!(o.negligible_fraction >= 0.0 && o.negligible_fraction <= 1.0))
    throw UsageError(fmt::format("--negligible-fraction: must be in [0, 1] (got {})", o.negligible_fraction));
  if (o.converged_rounds < 1)
    throw UsageError(fmt::format("--converged-rounds: must be >= 1 (got {})", o.converged_rounds));
  if (o.max_runs < -1) throw UsageError(fmt::format("--max-runs: must be >= 0 (got {})", o.max_runs));
  const bool near_miss_counts = o.near_miss_counts == "yes";

  try {
    db::check_store_for_writing(o.store);  // a wrong file stays untouched
  } catch (const db::NotAStore& e) {
    throw UsageError(e.what());
  }
  if (std::filesystem::file_size(o.store) == 0) throw UsageError(fmt::format("{}: the store holds no campaign", o.store));
  db::Database store(o.store);
  db::migrate(store);
  const std::optional<db::StoredCampaign> sc = db::read_campaign(store);
  if (!sc) throw UsageError(fmt::format("{}: the store holds no campaign", o.store));
  if (sc->row.engine_version != risk::kEngineModelVersion && !o.force)
    throw UsageError(fmt::format("{}: written by engine model version '{}', this program is '{}': its case keys would "
                                 "not match (run the campaign again, or --force to refine it anyway)",
                                 o.store, sc->row.engine_version, risk::kEngineModelVersion));
  const std::int64_t id = sc->campaign_id;
  const scenarios::Campaign c = load_stored_campaign(store, *sc);
  // a sampled campaign's Cases after its grid are the Monte Carlo estimate's: rounds would
  // be written after them, where the grid's reader does not look (docs/store.md §10)
  if (c.sampling)
    throw UsageError(fmt::format("{}: a sampled campaign ([sampling]) is not refined (got a store with sampled "
                                 "Cases, expected a grid campaign's)", o.store));
  const risk::Matrix round_one = risk::expand_matrix(c);
  const risk::RefineTable initial = risk::initial_table(c, round_one);

  long long runs = 0;       // run by this call
  int rounds_done = 0;      // rounds this call completed
  std::optional<std::string> stop_rule;
  RunStats last_stats;
  for (;;) {
    db::StoredRefinement s = db::read_refinement(store, id, initial);
    const risk::Matrix m = risk::runnable_matrix(c, round_one, s.table);
    if (!o.force) {
      // the keys this program gives the stored Cases must be the stored ones
      for (std::size_t i = 0; i < m.cases.size(); ++i)
        if (risk::key_text(m.cases[i].key) != s.case_keys[i])
          throw std::runtime_error(fmt::format("{}: case {} is stored under key {} but this program's key is {} "
                                               "(the store's keys would not match)",
                                               o.store, i, s.case_keys[i], risk::key_text(m.cases[i].key)));
    }

    // 1. the stored Cases without an outcome (a round committed, then interrupted)
    std::vector<std::size_t> todo;
    for (std::size_t i = 0; i < s.table.cases.size(); ++i)
      if (!s.table.cases[i].status) todo.push_back(i);
    if (!todo.empty()) {
      risk::Matrix stored_keys = m;  // under --force the stored keys, not this program's
      for (std::size_t i = 0; i < m.cases.size(); ++i) {
        const auto key = db::case_key_value(s.case_keys[i]);
        if (!key) throw std::runtime_error(fmt::format("{}: case key '{}' is not 16 hex digits", o.store, s.case_keys[i]));
        stored_keys.cases[i].key = *key;
      }
      last_stats = run_into_store(store, c, stored_keys, todo, o.threads, o.batch);
      runs += static_cast<long long>(last_stats.ran);
      if (last_stats.interrupted) throw CampaignIncomplete("interrupted: the round is incomplete; refine again to finish it");
      continue;  // read the outcomes back
    }

    // 2. the P of the last round, once its Cases are all done
    std::vector<risk::RoundRecord> rounds = db::read_rounds(store, id);
    if (rounds.empty()) throw std::runtime_error(fmt::format("{}: the store has no round 1", o.store));
    risk::QueryOptions q;
    q.near_miss_counts = near_miss_counts;
    const risk::RiskResult r = risk::evaluate(db::read_risk_table(store, id), q);
    const int last = rounds.back().round;
    if (!rounds.back().probability_per_approach) {
      db::finish_round(store, id, last, r.probability_per_approach, std::nullopt, r.unassessed_probability);
      rounds = db::read_rounds(store, id);
      if (last > 1) ++rounds_done;  // round 1 is `offrisk run`'s
    }

    // 3. stop?
    if (rounds_done > 0 && risk::converged(rounds, o.tolerance, o.converged_rounds)) {
      stop_rule = fmt::format("relative change {:.3g} below tolerance {:g} ({} rounds running)",
                              *rounds.back().relative_change, o.tolerance, o.converged_rounds);
      break;
    }
    if (rounds_done > 0 && !o.until_converged) break;
    const std::optional<long long> left = o.max_runs >= 0 ? std::optional<long long>(o.max_runs - runs) : std::nullopt;
    if (left && *left <= 0) {
      stop_rule = fmt::format("run budget of {} spent", o.max_runs);
      break;
    }

    // 4. the next round
    risk::RefineOptions ro;
    ro.round = last + 1;
    ro.near_miss_counts = near_miss_counts;
    if (left) ro.max_cases = *left;
    const scenarios::RefinementLimits& lim = c.refinement;  // the campaign's [refinement], or its defaults
    ro.min_width = {lim.min_direction_width, lim.min_direction_width, lim.min_direction_width, lim.min_wind_speed_width,
                    lim.min_hs_width, lim.min_current_speed_width};
    ro.min_position_interval = lim.min_position_interval;
    if (rounds.back().probability_per_approach)
      ro.negligible_probability = o.negligible_fraction * o.tolerance * *rounds.back().probability_per_approach;
    const risk::Proposal p = risk::propose(s.table, ro);
    if (p.cases.empty()) {
      stop_rule = p.splits_skipped > 0 && left ? fmt::format("run budget of {} spent", o.max_runs)
                  : p.splits_skipped > 0      ? std::string("every change is at the maximum refinement depth")
                  : p.splits_at_resolution > 0
                      ? fmt::format("every change left ({}) is at the campaign's minimum cell width or position "
                                    "interval ([refinement])",
                                    p.splits_at_resolution)
                  : p.splits_neglected > 0
                      ? fmt::format("the {} remaining splits could move P by {:.3g} at most (negligible)",
                                    p.splits_neglected, p.neglected_probability)
                      : std::string("no outcome changes between neighbours");
      break;
    }
    risk::RefineTable next = s.table;
    risk::apply(next, p);
    const risk::Matrix with_new = risk::runnable_matrix(c, round_one, next);
    const std::unordered_set<std::string> known(s.case_keys.begin(), s.case_keys.end());
    std::vector<std::string> keys;
    for (std::size_t i = m.cases.size(); i < with_new.cases.size(); ++i) {
      keys.push_back(risk::key_text(with_new.cases[i].key));
      if (known.count(keys.back()))
        throw std::runtime_error(fmt::format("round {}: a new case has the stored key {}", ro.round, keys.back()));
    }
    db::insert_round_proposal(store, id, ro.round, s.table, p, keys);
    std::fprintf(stderr,
                 "round %d: %d cells and %d positions bisected, %zu new runs (%d negligible splits left out, %d at the "
                 "minimum width)\n",
                 ro.round, p.cells_split, p.positions_split, p.cases.size(), p.splits_neglected, p.splits_at_resolution);
  }

  // the stop rule on the last round, and the summary
  std::vector<risk::RoundRecord> rounds = db::read_rounds(store, id);
  const risk::RoundRecord& last = rounds.back();
  if (stop_rule && last.probability_per_approach)
    db::finish_round(store, id, last.round, *last.probability_per_approach, stop_rule, last.unassessed_probability);
  rounds = db::read_rounds(store, id);
  const db::StoredRefinement s = db::read_refinement(store, id, initial);
  const double uniform = risk::uniform_grid_cases(s.table);

  if (o.json) {
    std::vector<std::string> rows;
    for (const risk::RoundRecord& r : rounds) {
      reports::JsonObject j;
      j.add("round", r.round).add("cases_added", static_cast<long long>(r.cases_added))
          .add("probability_per_approach", r.probability_per_approach).add("relative_change", r.relative_change)
          .add("unassessed_probability", r.unassessed_probability);
      if (r.stop_rule) j.add("stop_rule", *r.stop_rule);
      rows.push_back(j.str());
    }
    reports::JsonObject j;
    j.add("round", rounds.back().round).add("runs_added", runs)
        .add("probability_per_approach", rounds.back().probability_per_approach)
        .add("relative_change", rounds.back().relative_change)
        .add("unassessed_probability", rounds.back().unassessed_probability);
    if (stop_rule) j.add("stop_rule", *stop_rule);
    j.add("cases_total", static_cast<long long>(s.table.cases.size())).add("uniform_grid_cases", uniform)
        .add_raw("rounds", reports::json_array(rows));
    std::printf("%s\n", j.str().c_str());
    return;
  }
  std::string out = fmt::format("{:>5}  {:>9}  {:>14}  {:>8}  {}\n", "round", "cases", "P/approach", "dP/P", "stop rule");
  for (const risk::RoundRecord& r : rounds)
    out += fmt::format("{:>5}  {:>9}  {:>14}  {:>8}  {}\n", r.round, r.cases_added,
                       r.probability_per_approach ? fmt::format("{:.6g}", *r.probability_per_approach) : "-",
                       fmt_change(r.relative_change), r.stop_rule.value_or(""));
  out += fmt::format("{}: {} runs this time; {} Cases in all, against {:.0f} for a uniform grid as fine as the finest "
                     "refined region\n",
                     o.store, runs, s.table.cases.size(), uniform);
  std::printf("%s", out.c_str());
}

}  // namespace

void register_refine(CLI::App& app) {
  auto o = std::make_shared<RefineFlags>();
  CLI::App* cmd = app.add_subcommand("refine", "Refinement rounds: more runs where the outcome changes between neighbours");
  cmd->add_option("store", o->store, "The store of a campaign run with `offrisk run`")->required();
  cmd->add_option("--tolerance", o->tolerance, "Stop when |dP| / P of a round falls below this (default 0.05)");
  cmd->add_option("--converged-rounds", o->converged_rounds,
                  "Rounds in a row whose |dP| / P must be below the tolerance (default 2; 1: the plain rule)");
  cmd->add_option("--negligible-fraction", o->negligible_fraction,
                  "Leave out the smallest splits while together they could move P by at most this fraction of "
                  "tolerance x P (default 0.1; 0: split everything that differs)");
  cmd->add_option("--max-runs", o->max_runs, "At most this many new Cases in this call (a round left unfinished is finished first)");
  cmd->add_flag("--until-converged", o->until_converged, "Repeat rounds until a stop rule holds (default: one round)");
  cmd->add_option("--threads", o->threads, "Worker threads (default: all cores)");
  cmd->add_option("--batch", o->batch, "Runs per committed batch")->check(positive());
  cmd->add_option("--near-miss-counts", o->near_miss_counts, "Count near misses as collisions (yes/no; default yes)")
      ->check(CLI::IsMember({"yes", "no"}));
  cmd->add_flag("--force", o->force, "Refine a store written by another engine model version (its keys differ)");
  cmd->add_flag("--json", o->json, "Print the summary as one JSON object on stdout");
  cmd->callback([o] { refine(*o); });
}

}  // namespace offrisk::tools
