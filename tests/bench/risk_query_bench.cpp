// Benchmarks of the risk query (issue 6: the default campaign's store under 50 ms of
// compute, a synthetic 1 000 000-Case table under 1 s):
//   BM_Evaluate/N             risk::evaluate() on a synthetic table of about N Cases;
//   BM_ReadAndEvaluate/cases:N/shuffled:S
//                             db::read_risk_table() + evaluate() of a synthetic store of
//                             about N Cases (built once per N under /tmp, removed at exit);
//                             S = 1: the outcomes written in a shuffled order, not in the
//                             order of their Cases as the campaign writer stores them (the
//                             reader's slow path, db/risk_reader.cpp).
// The synthetic campaign has the default's shape: per cell one reference run and 7
// failures x 2 positions (15 Cases), 1 % collisions, 2 % near misses, 5 % timeouts, from a
// fixed LCG. Run e.g. `build/release/tests/bench/offrisk_bench --benchmark_filter=Evaluate
// --benchmark_repetitions=5`.
#include <benchmark/benchmark.h>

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

// the synthetic table written with the store's own writers, one file per size
struct SyntheticStore {
  std::string path;
  SyntheticStore(std::int64_t cases, bool shuffled)
      : path("/tmp/offrisk_bench_store_" + std::to_string(::getpid()) + "_" + std::to_string(cases) +
             (shuffled ? "_shuffled" : "") + ".db") {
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
    for (std::size_t i = 0; i < t.cases.size(); ++i) {
      const risk::RiskCase& c = t.cases[i];
      char key[17];
      std::snprintf(key, sizeof key, "%016zx", i);
      db::RunCaseRow r;
      r.case_key = key;
      r.cell_id = t.cells[static_cast<std::size_t>(c.cell)].cell_id;
      r.failure = c.failure < 0 ? FailureType::kNone : kFailures[c.failure];
      if (c.position >= 0) {
        r.position_index = c.position;
        r.at_distance_m = c.position == 0 ? 1000.0 : 300.0;
      }
      rows.push_back(r);
      offrisk::engine::Outcome o;
      o.status = c.status;
      o.failure = r.failure;
      if (c.contact >= 0) {
        const risk::RiskContact& k = t.contacts[static_cast<std::size_t>(c.contact)];
        const offrisk::engine::Impact contact{1.0, {0.0, 0.0}, k.speed_mps, k.normal_speed_mps, k.energy_J};
        (c.status == RunStatus::kCollision ? o.collision : o.near_miss) = contact;
      }
      outcomes.push_back({key, o, {}});
    }
    if (shuffled) {  // Fisher-Yates with the fixed LCG
      Lcg g;
      for (std::size_t i = outcomes.size(); i > 1; --i)
        std::swap(outcomes[i - 1], outcomes[static_cast<std::size_t>(g.next() * static_cast<double>(i))]);
    }
    db::insert_run_cases(store, id, rows);
    db::write_outcomes(store, outcomes);
    tx.commit();
  }
  ~SyntheticStore() { remove_files(); }
  void remove_files() const {
    for (const char* suffix : {"", "-wal", "-shm"}) std::remove((path + suffix).c_str());
  }
};

void BM_ReadAndEvaluate(benchmark::State& state) {
  static std::map<std::pair<std::int64_t, bool>, std::unique_ptr<SyntheticStore>> stores;
  const bool shuffled = state.range(1) != 0;
  auto& store = stores[{state.range(0), shuffled}];
  if (!store) store = std::make_unique<SyntheticStore>(state.range(0), shuffled);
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
    ->ArgNames({"cases", "shuffled"})
    ->Args({3240, 0})
    ->Args({1000000, 0})
    ->Args({1000000, 1})
    ->Unit(benchmark::kMillisecond);
