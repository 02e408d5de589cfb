// offrisk run CAMPAIGN.toml --db F [--threads N]: run (or resume) a campaign into a store
// (cli.md, campaign.md §3-4). The campaign is loaded and checked before the store is
// touched, so a bad file creates no database. Results are committed one batch per
// transaction; running again on the same store skips the stored keys. Ctrl-C finishes the
// runs in flight, commits them and exits with status 3 (campaign incomplete). Under MPI
// (tools/mpi.hpp) rank 0 is the only writer and the launcher owns Ctrl-C: an interrupted
// job keeps every committed block and is finished by running it again.
#include <atomic>
#include <cmath>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <ctime>
#include <memory>
#include <optional>
#include <string>
#include <thread>
#include <unordered_set>
#include <vector>

#include <fmt/format.h>
#include <tbb/global_control.h>
#include <unistd.h>

#include "db/database.hpp"
#include "db/schema.hpp"
#include "db/store.hpp"
#include "engine/units.hpp"
#include "reports/json.hpp"
#include "risk/matrix.hpp"
#include "risk/scheduler.hpp"
#include "scenarios/campaign_file.hpp"
#include "tools/commands.hpp"
#include "tools/mpi.hpp"

namespace offrisk::tools {
namespace {

std::atomic<bool> g_interrupted{false};
extern "C" void on_sigint(int) { g_interrupted.store(true); }

struct RunOptions {
  std::string campaign;
  std::string db;
  unsigned threads = 0;
  std::size_t batch = 64;
  bool json = false;
};

std::string utc_now() {
  const std::time_t t = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

// FNV-1a 64 over texts, in order, as 16 hex digits (the store's content and input hashes)
std::string text_hash(const std::vector<const std::string*>& texts) {
  std::uint64_t h = 0xcbf29ce484222325ull;
  for (const std::string* t : texts)
    for (const char ch : *t) h = (h ^ static_cast<unsigned char>(ch)) * 0x100000001b3ull;
  return risk::key_text(h);
}

std::string input_hash(const scenarios::Campaign& c) {
  std::vector<const std::string*> texts;
  for (const auto& f : c.inputs) texts.push_back(&f.content);
  return text_hash(texts);
}

// a new store gets the campaign, its inputs verbatim, the probability tables and every Case
void write_campaign(db::Database& store, const scenarios::Campaign& c, const risk::Matrix& m, const std::string& hash) {
  db::Transaction tx(store);
  const std::int64_t id = db::insert_campaign(store, {c.name, risk::kEngineModelVersion, static_cast<std::int64_t>(c.seed),
                                                      c.approaches_per_year, hash, utc_now()});
  std::vector<db::InputFileRow> inputs;
  for (const auto& f : c.inputs) inputs.push_back({f.path, text_hash({&f.content}), f.content});
  db::insert_input_files(store, id, inputs);
  std::vector<db::EnvironmentCellRow> cells;
  for (const risk::EnvironmentCell& e : m.cells) {
    db::EnvironmentCellRow r;
    r.wind_sector = e.wind;
    r.wave_sector = e.waves;
    r.current_sector = e.current;
    r.wind_speed_mps = e.env.wind_speed;
    r.wind_from_deg = e.env.wind_from / engine::kDeg;
    r.hs_m = e.env.hs;
    r.tp_s = e.env.tp;
    r.waves_from_deg = e.env.waves_from / engine::kDeg;
    r.current_speed_mps = e.env.current_n.norm();
    r.current_towards_deg = std::atan2(e.env.current_n.y(), e.env.current_n.x()) / engine::kDeg;
    r.probability = e.probability;
    cells.push_back(r);
  }
  const std::vector<std::int64_t> cell_ids = db::insert_cells(store, id, cells);
  std::vector<db::FailureTypeRow> types;
  std::vector<db::FailurePositionRow> positions;
  for (const auto& f : c.failures) {
    types.push_back({f.type, f.probability});
    for (std::size_t k = 0; k < f.at_distance.size(); ++k)
      positions.push_back({f.type, static_cast<int>(k), f.at_distance[k], f.position_probability[k]});
  }
  db::insert_failure_types(store, id, types);
  db::insert_failure_positions(store, id, positions);
  std::vector<db::RunCaseRow> cases;
  for (const risk::RunCase& rc : m.cases) {
    db::RunCaseRow r;
    r.case_key = risk::key_text(rc.key);
    r.cell_id = cell_ids[static_cast<std::size_t>(rc.cell)];
    r.failure = rc.failure;
    if (rc.position >= 0) {
      r.position_index = rc.position;
      r.at_distance_m = rc.at_distance;
    }
    cases.push_back(r);
  }
  db::insert_run_cases(store, id, cases);
  db::insert_round(store, id, {1, static_cast<std::int64_t>(m.cases.size()), std::nullopt, std::nullopt});
  tx.commit();
}

// the Cases of m not yet in the store, in matrix order
std::vector<std::size_t> open_store(const RunOptions& o, db::Database& store, const scenarios::Campaign& c,
                                    const risk::Matrix& m, const std::string& hash, std::size_t& done_before) {
  db::migrate(store);
  {
    db::Statement q(store, "SELECT input_hash, engine_version FROM campaign LIMIT 1");
    if (q.step()) {
      const std::string stored = q.column_text(0);
      if (stored != hash) {
        throw UsageError(fmt::format("--db {}: the store holds another campaign (got inputs {}, expected {})", o.db,
                                     stored, hash));
      }
      // another engine's Outcomes must not be mixed with this one's (its keys differ too)
      const std::string engine = q.column_text(1);
      if (engine != risk::kEngineModelVersion) {
        throw UsageError(fmt::format("--db {}: the store was made by another engine (got {}, expected {}); run into a new store",
                                     o.db, engine, risk::kEngineModelVersion));
      }
    } else {
      q.reset();
      write_campaign(store, c, m, hash);
    }
  }
  const std::unordered_set<std::string> done = db::stored_keys(store);
  std::vector<std::size_t> todo;
  for (std::size_t i = 0; i < m.cases.size(); ++i)
    if (!done.count(risk::key_text(m.cases[i].key))) todo.push_back(i);
  done_before = m.cases.size() - todo.size();
  return todo;
}

// a rank > 0 of a distributed run: rank 0 says whether to go on and what is left to run
void run_worker(const RunOptions& o, const scenarios::Campaign& c, const risk::Matrix& m) {
  const long long status = mpi::broadcast(0);
  if (status != 0) throw SilentExit(static_cast<int>(status));  // rank 0 reports why
  std::vector<std::size_t> todo;
  mpi::broadcast(todo);
  const unsigned threads = o.threads ? o.threads : std::max(1u, std::thread::hardware_concurrency());
  tbb::global_control limit(tbb::global_control::max_allowed_parallelism, threads);
  mpi::run_distributed(c, m, todo, o.batch, {});
}

void run_campaign(const RunOptions& o) {
  // everything about the input is checked before the store is opened (on every rank)
  const scenarios::Campaign c = scenarios::load_campaign(o.campaign);
  const risk::Matrix m = risk::expand_matrix(c);
  const std::string hash = input_hash(c);
  const bool distributed = mpi::distributed();
  if (distributed && mpi::rank() != 0) return run_worker(o, c, m);

  std::optional<db::Database> store;
  std::vector<std::size_t> todo;
  std::size_t done_before = 0;
  try {
    store.emplace(o.db);
    todo = open_store(o, *store, c, m, hash, done_before);
  } catch (const UsageError&) {
    if (distributed) mpi::broadcast(2);
    throw;
  } catch (...) {
    if (distributed) mpi::broadcast(1);
    throw;
  }
  if (distributed) {
    mpi::broadcast(0);
    mpi::broadcast(todo);
  }

  const unsigned threads = o.threads ? o.threads : std::max(1u, std::thread::hardware_concurrency());
  tbb::global_control limit(tbb::global_control::max_allowed_parallelism, threads);
  if (!distributed) std::signal(SIGINT, on_sigint);  // under MPI the launcher owns Ctrl-C
  const bool tty = isatty(2);
  const auto start = std::chrono::steady_clock::now();
  auto last_report = start;
  std::size_t ran = 0, failed = 0, collisions = 0, near_misses = 0;
  std::vector<db::StoredOutcome> batch;
  const auto sink = [&](std::vector<risk::CaseResult>& results) {
    batch.clear();
    for (risk::CaseResult& r : results) {
      const engine::RunStatus s = r.outcome.status;
      failed += s == engine::RunStatus::kDiverged || s == engine::RunStatus::kTimeout;
      collisions += s == engine::RunStatus::kCollision;
      near_misses += s == engine::RunStatus::kNearMiss;
      batch.push_back({risk::key_text(r.key), r.outcome, std::move(r.trace)});
    }
    db::write_outcomes(*store, batch);  // one transaction: a kill loses at most this batch
    ran += results.size();
    const auto now = std::chrono::steady_clock::now();
    const double wall = std::chrono::duration<double>(now - start).count();
    if (tty || std::chrono::duration<double>(now - last_report).count() >= 5.0 || ran == todo.size()) {
      const double rate = wall > 0.0 ? static_cast<double>(ran) / wall : 0.0;
      const double eta = rate > 0.0 ? static_cast<double>(todo.size() - ran) / rate : 0.0;
      std::string bar;  // a live bar on a terminal; a plain line every few seconds in a log
      if (tty) {
        const std::size_t width = 30, filled = width * (done_before + ran) / std::max<std::size_t>(m.cases.size(), 1);
        bar = "\r[" + std::string(filled, '#') + std::string(width - filled, ' ') + "] ";
      }
      std::fprintf(stderr, "%s%zu/%zu runs (%zu done before), %.1f runs/s, ETA %.0f s, %zu collisions, %zu near misses%s",
                   bar.c_str(), done_before + ran, m.cases.size(), done_before, rate, eta, collisions, near_misses,
                   tty ? "   " : "\n");
      last_report = now;
    }
  };
  if (distributed) {
    mpi::run_distributed(c, m, todo, o.batch, sink);
  } else {
    risk::run_cases(c, m, todo, o.batch, sink, [] { return g_interrupted.load(); });
  }
  if (tty) std::fputc('\n', stderr);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  const std::size_t stored = done_before + ran;
  if (o.json) {
    reports::JsonObject j;
    j.add("runs_done", static_cast<long long>(stored)).add("runs_total", static_cast<long long>(m.cases.size()))
        .add("runs_this_time", static_cast<long long>(ran)).add("runs_failed", static_cast<long long>(failed))
        .add("collisions", static_cast<long long>(collisions)).add("near_misses", static_cast<long long>(near_misses))
        .add("wall_s", wall).add("complete", stored == m.cases.size())
        .add("ranks", static_cast<long long>(mpi::size()));
    std::printf("%s\n", j.str().c_str());
  } else {
    const std::string where = distributed ? fmt::format("{} ranks x {} threads", mpi::size(), threads)
                                          : fmt::format("{} threads", threads);
    std::printf("%s", fmt::format("{}: {}/{} runs stored ({} this time in {:.1f} s on {}), {} diverged or timed out\n",
                                  o.db, stored, m.cases.size(), ran, wall, where, failed).c_str());
  }
  if (stored < m.cases.size()) throw CampaignIncomplete("interrupted: the campaign is incomplete; run again to finish it");
}

}  // namespace

void register_run(CLI::App& app) {
  auto o = std::make_shared<RunOptions>();
  CLI::App* cmd = app.add_subcommand("run", "Run (or resume) a campaign into a store");
  cmd->add_option("campaign", o->campaign, "Campaign file (TOML)")->required();
  cmd->add_option("--db", o->db, "The store (SQLite; created if absent, resumed if present)")->required();
  cmd->add_option("--threads", o->threads, "Worker threads (default: all cores)");
  cmd->add_option("--batch", o->batch, "Runs per committed batch")->check(CLI::PositiveNumber);
  cmd->add_flag("--json", o->json, "Print the summary as one JSON object on stdout");
  cmd->callback([o] { run_campaign(*o); });
}

}  // namespace offrisk::tools
