// Benchmarks of the risk query (issue 6: the default campaign's store under 50 ms of
// compute, a synthetic 1 000 000-Case table under 1 s):
//   BM_Evaluate/N             risk::evaluate() on a synthetic table of about N Cases;
//   BM_ReadAndEvaluate/cases:N/order:K
//                             db::read_risk_table() + evaluate() of a synthetic store of
//                             about N Cases (built once per N and K under /tmp, removed at
//                             exit), its outcome rows in the order of their Cases (K = 0, as
//                             `offrisk run` stores them), in shuffled blocks of 64 (K = 1, as
//                             an MPI run may) or each row shuffled (K = 2, the reader's worst
//                             case, db/risk_reader.cpp). The rows are as wide as a real
//                             store's (reasons, every column a run fills).
// The synthetic campaign has the default's shape: per cell one reference run and 7
// failures x 2 positions (15 Cases), 1 % collisions, 2 % near misses, 5 % timeouts, from a
// fixed LCG. Run e.g. `build/release/tests/bench/offrisk_bench --benchmark_filter=Evaluate
// --benchmark_repetitions=5`.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <unistd.h>

#include "db/database.hpp"
#include "db/risk_reader.hpp"
#include "db/schema.hpp"
#include "db/store.hpp"
#include "risk/query.hpp"

namespace {

using offrisk::engine::FailureType;
using offrisk::engine::RunStatus;
namespace risk = offrisk::risk;
namespace db = offrisk::db;

constexpr FailureType kFailures[] = {FailureType::kEngine, FailureType::kRudder, FailureType::kHuman,
                                     FailureType::kTug,    FailureType::kSquall, FailureType::kTideRip,
                                     FailureType::kBlackout};
constexpr int kCasesPerCell = 15;

struct Lcg {
  std::uint64_t state = 20261213;
  double next() {  // [0, 1)
    state = state * 6364136223846793005ull + 1442695040888963407ull;
    return static_cast<double>(state >> 11) / 9007199254740992.0;
  }
};

RunStatus draw_status(Lcg& g) {
  const double u = g.next();
  return u < 0.01 ? RunStatus::kCollision : u < 0.03 ? RunStatus::kNearMiss : u < 0.08 ? RunStatus::kTimeout
                                                                                       : RunStatus::kAbortedClear;
}

risk::RiskTable synthetic_table(std::int64_t cases) {
  risk::RiskTable t;
  t.approaches_per_year = 77.0;
  const auto cells = static_cast<int>(cases / kCasesPerCell);
  for (int e = 0; e < cells; ++e) {
    risk::RiskCell c;
    c.cell_id = e + 1;
    c.probability = 1.0 / cells;
    c.wind_sector = e % 6;
    c.wave_sector = (e / 6) % 6;
    c.current_sector = (e / 36) % 6;
    t.cells.push_back(c);
  }
  for (FailureType f : kFailures) t.failures.push_back({f, 1e-3, {1000.0, 300.0}, {0.5, 0.5}});
  Lcg g;
  t.cases.reserve(static_cast<std::size_t>(cells) * kCasesPerCell);
  for (int e = 0; e < cells; ++e)
    for (int f = -1; f < 7; ++f)
      for (int k = f < 0 ? -1 : 0; k < (f < 0 ? 0 : 2); ++k) {
        risk::RiskCase c;
        c.cell = e;
        c.failure = f;
        c.position = k;
        c.has_outcome = true;
        c.status = draw_status(g);
        risk::RiskContact contact;
        contact.speed_mps = 3.2 * g.next();
        contact.normal_speed_mps = 0.6 * contact.speed_mps;
        contact.energy_J = 1e8 * g.next();
        if (c.status == RunStatus::kCollision || c.status == RunStatus::kNearMiss) risk::set_contact(t, c, contact);
        t.cases.push_back(c);
      }
  return t;
}

void BM_Evaluate(benchmark::State& state) {
  const risk::RiskTable t = synthetic_table(state.range(0));
  for (auto _ : state) {
    const risk::RiskResult r = risk::evaluate(t);
    benchmark::DoNotOptimize(r.probability_per_approach);
  }
  state.counters["cases"] = static_cast<double>(t.cases.size());
}

// a hash-like case key, as risk::case_key's FNV-1a gives (splitmix64's finaliser)
std::uint64_t splitmix64(std::uint64_t i) {
  std::uint64_t z = (i + 1) * 0x9E3779B97F4A7C15ull;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

// An outcome row as wide as a real one (the default campaign's store: 205 bytes of table
// per outcome, of which 75 the reason): every column a run fills, the engine's sentences.
offrisk::engine::Outcome typical_outcome(RunStatus status, Lcg& g) {
  offrisk::engine::Outcome o;
  o.status = status;
  o.reason = status == RunStatus::kCollision  ? "the tanker touched the facility"
             : status == RunStatus::kNearMiss ? "the tanker entered the facility's domain"
             : status == RunStatus::kTimeout  ? "the scenario did not finish within its maximum duration"
                                              : "the approach was called off (off its track or too slow) and stayed "
                                                "clear of the facility";
  o.end_time = 10800.0 * g.next();
  o.min_distance = 500.0 * g.next();
  o.max_engine_fraction = g.next();
  o.max_rudder = 0.6 * g.next();
  o.tug_mean_fraction = {g.next(), 0.0};
  o.tug_max_fraction = {g.next(), 0.0};
  o.peak_hawser_tension = 1e6 * g.next();
  o.failure_time = o.end_time * g.next();
  o.abort_time = *o.failure_time + 30.0;
  return o;
}

// the order of the outcome rows in the file
enum class Order {
  kCases,   // that of their Cases, as `offrisk run` on one machine stores them
  kBlocks,  // blocks of 64 Cases in a shuffled order, as an MPI run's writer may store them
  kRows,    // every row shuffled (an edited file): the reader's worst case
};

// the synthetic table written with the store's own writers, one file per size and order
struct SyntheticStore {
  std::string path;
  SyntheticStore(std::int64_t cases, Order order)
      : path("/tmp/offrisk_bench_store_" + std::to_string(::getpid()) + "_" + std::to_string(cases) + "_" +
             std::to_string(static_cast<int>(order)) + ".db") {
    remove_files();
    const risk::RiskTable t = synthetic_table(cases);
    db::Database store(path);
    db::migrate(store);
    db::Transaction tx(store);
    const std::int64_t id = db::insert_campaign(store, {"bench", "bench", 1, 77.0, "0", "2024-01-01T00:00:00Z"});
    std::vector<db::EnvironmentCellRow> cells;
    for (const risk::RiskCell& c : t.cells) {
      db::EnvironmentCellRow r;
      r.cell_id = c.cell_id;
      r.wind_sector = c.wind_sector;
      r.wave_sector = c.wave_sector;
      r.current_sector = c.current_sector;
      r.probability = c.probability;
      cells.push_back(r);
    }
    db::insert_cells(store, id, cells);
    std::vector<db::FailureTypeRow> types;
    std::vector<db::FailurePositionRow> positions;
    for (const risk::RiskFailure& f : t.failures) {
      types.push_back({f.type, f.probability});
      for (int k = 0; k < 2; ++k) positions.push_back({f.type, k, f.at_distance_m[static_cast<std::size_t>(k)], 0.5});
    }
    db::insert_failure_types(store, id, types);
    db::insert_failure_positions(store, id, positions);
    std::vector<db::RunCaseRow> rows;
    std::vector<db::StoredOutcome> outcomes;
    Lcg filler;
    filler.state = 7;
    for (std::size_t i = 0; i < t.cases.size(); ++i) {
      const risk::RiskCase& c = t.cases[i];
      char key[17];
      std::snprintf(key, sizeof key, "%016llx", static_cast<unsigned long long>(splitmix64(i)));
      db::RunCaseRow r;
      r.case_key = key;
      r.cell_id = t.cells[static_cast<std::size_t>(c.cell)].cell_id;
      r.failure = c.failure < 0 ? FailureType::kNone : kFailures[c.failure];
      if (c.position >= 0) {
        r.position_index = c.position;
        r.at_distance_m = c.position == 0 ? 1000.0 : 300.0;
      }
      rows.push_back(r);
      offrisk::engine::Outcome o = typical_outcome(c.status, filler);
      o.failure = r.failure;
      if (c.contact >= 0) {
        const risk::RiskContact& k = t.contacts[static_cast<std::size_t>(c.contact)];
        const offrisk::engine::Impact contact{1.0, {0.0, 0.0}, k.speed_mps, k.normal_speed_mps, k.energy_J};
        (c.status == RunStatus::kCollision ? o.collision : o.near_miss) = contact;
      }
      outcomes.push_back({key, o, {}});
    }
    if (order != Order::kCases) {  // Fisher-Yates with the fixed LCG, of rows or of blocks of 64 rows
      const std::size_t block = order == Order::kBlocks ? 64 : 1, blocks = (outcomes.size() + block - 1) / block;
      std::vector<std::size_t> perm(blocks);
      for (std::size_t i = 0; i < blocks; ++i) perm[i] = i;
      Lcg g;
      for (std::size_t i = blocks; i > 1; --i)
        std::swap(perm[i - 1], perm[static_cast<std::size_t>(g.next() * static_cast<double>(i))]);
      std::vector<db::StoredOutcome> moved;
      moved.reserve(outcomes.size());
      for (const std::size_t b : perm)
        for (std::size_t i = b * block; i < std::min(outcomes.size(), (b + 1) * block); ++i)
          moved.push_back(std::move(outcomes[i]));
      outcomes = std::move(moved);
    }
    db::insert_run_cases(store, id, rows);
    db::write_outcomes(store, outcomes);
    tx.commit();
    store.exec("PRAGMA wal_checkpoint(TRUNCATE)");
    // the file written back before it is timed: a write-back of its 0.4 GB during the
    // reads made them 0.8 to 1.3 s from one run to the next
    ::sync();
  }
  ~SyntheticStore() { remove_files(); }
  void remove_files() const {
    for (const char* suffix : {"", "-wal", "-shm"}) std::remove((path + suffix).c_str());
  }
};

void BM_ReadAndEvaluate(benchmark::State& state) {
  static std::map<std::pair<std::int64_t, std::int64_t>, std::unique_ptr<SyntheticStore>> stores;
  auto& store = stores[{state.range(0), state.range(1)}];
  if (!store) store = std::make_unique<SyntheticStore>(state.range(0), static_cast<Order>(state.range(1)));
  std::size_t cases = 0;
  for (auto _ : state) {
    const auto connection = db::open_store_read_only(store->path);
    const risk::RiskTable t = db::read_risk_table(*connection);
    const risk::RiskResult r = risk::evaluate(t);
    cases = t.cases.size();
    benchmark::DoNotOptimize(r.probability_per_approach);
  }
  state.counters["cases"] = static_cast<double>(cases);
}

}  // namespace

BENCHMARK(BM_Evaluate)->Arg(3240)->Arg(1000000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ReadAndEvaluate)
    ->ArgNames({"cases", "order"})
    ->Args({3240, 0})
    ->Args({1000000, 0})
    ->Args({1000000, 1})
    ->Args({1000000, 2})
    ->Unit(benchmark::kMillisecond);
