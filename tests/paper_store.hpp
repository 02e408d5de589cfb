// A campaign small enough to work out on paper: its Cases, its probability tables, and
// every risk number it must give. Used as a RiskTable (tests/risk_query_test.cpp) and as a
// store built with the db/ writers (tests/db_risk_reader_test.cpp, the CLI tests).
//
// Two environment cells (wind sectors 0 and 1; one wave and one current sector):
//   A: p_e = 0.6, wind from 300 deg;  B: p_e = 0.4, wind from 330 deg.
// Two failure types, two positions each:
//   engine: p_f = 0.01, p_k|f = 0.75 at 1000 m, 0.25 at 300 m;
//   tug:    p_f = 0.02, p_k|f = 0.5 at 1000 m, 0.5 at 300 m.
// Σ p_f = 0.03, so a reference run weighs p_e · 0.97. Weights w and outcomes:
//   A ref        0.6 · 0.97        = 0.582   connected
//   A engine@1000 0.6 · 0.01 · 0.75 = 0.0045  collision  v_n 0.25, v 0.45, E 2e6 J
//   A engine@300  0.6 · 0.01 · 0.25 = 0.0015  near miss  v_n 0.05, v 0.15, E 1e5 J
//   A tug@1000    0.6 · 0.02 · 0.5  = 0.006   aborted clear
//   A tug@300     0.6 · 0.02 · 0.5  = 0.006   timeout            (unassessed)
//   B ref        0.4 · 0.97        = 0.388   near miss  v_n 0.12, v 0.33, E 5e5 J
//   B engine@1000 0.4 · 0.01 · 0.75 = 0.003   collision  v_n 3.5, v 3.7, E 8e7 J (last bin)
//   B engine@300  0.4 · 0.01 · 0.25 = 0.001   diverged           (unassessed)
//   B tug@1000    0.4 · 0.02 · 0.5  = 0.004   no outcome yet     (unassessed)
//   B tug@300     0.4 · 0.02 · 0.5  = 0.004   collision  v_n 0.25, v 0.45, E 2e6 J
// Collisions also carry a domain entry (near_miss impact) at other speeds: the collision's
// own speeds must be the ones binned.
//
// Near misses counted (the default):
//   P = 0.0045 + 0.0015 + 0.388 + 0.003 + 0.004 = 0.401; per year × 250 = 100.25
//   collisions 0.0045 + 0.003 + 0.004 = 0.0115; near misses 0.0015 + 0.388 = 0.3895
//   unassessed 0.006 + 0.001 + 0.004 = 0.011; reference term 0.388
//   by failure: engine 0.009, tug 0.004, none 0.388
//   by position: engine@1000m 0.0075, engine@300m 0.0015, tug@1000m 0, tug@300m 0.004, none 0.388
//   by wind sector: from 300 deg 0.006, from 330 deg 0.395
//   ∂P/∂p_f = Σ_e p_e (Σ_k p_k|f I − I_ref):  Σ_e p_e I_ref = 0.4 (B ref)
//     engine: 0.6 (0.75 + 0.25) + 0.4 (0.75 + 0) − 0.4 = 0.5
//     tug:    0.6 (0 + 0)       + 0.4 (0 + 0.5)  − 0.4 = −0.2
//     check: 0.4 · 0.97 + 0.01 · 0.9 + 0.02 · 0.2 = 0.401
//   normal-speed bins: [0, 0.1) 0.0015; [0.1, 0.2) 0.388; [0.2, 0.3) 0.0085; last 0.003
//   total-speed bins:  [0.1, 0.2) 0.0015; [0.3, 0.4) 0.388; [0.4, 0.5) 0.0085; last 0.003
//   exceedance: P(E ≥ 1e5) 0.401, ≥ 5e5 0.3995, ≥ 2e6 0.0115, ≥ 8e7 0.003
// Near misses not counted:
//   P = 0.0115; reference term 0; engine 0.0075, tug 0.004
//   ∂P/∂p_f: engine 0.6 · 0.75 + 0.4 · 0.75 = 0.75; tug 0.4 · 0.5 = 0.2
#pragma once
#include <algorithm>
#include <optional>
#include <string>
#include <vector>

#include "db/database.hpp"
#include "db/schema.hpp"
#include "db/store.hpp"
#include "engine/approach.hpp"
#include "risk/query.hpp"

namespace offrisk::testing {

struct PaperCase {
  int cell;                        // 0: A, 1: B
  engine::FailureType failure;     // kNone: the reference run
  int position;                    // -1 for the reference run
  std::optional<engine::RunStatus> status;  // nullopt: not run yet
  double normal_mps, total_mps, energy_J;   // of the contact that counts (collision or near miss)
};

inline std::vector<PaperCase> paper_cases() {
  using engine::FailureType;
  using S = engine::RunStatus;
  const FailureType E = FailureType::kEngine, T = FailureType::kTug, N = FailureType::kNone;
  return {
      {0, N, -1, S::kConnected, 0, 0, 0},          {0, E, 0, S::kCollision, 0.25, 0.45, 2e6},
      {0, E, 1, S::kNearMiss, 0.05, 0.15, 1e5},    {0, T, 0, S::kAbortedClear, 0, 0, 0},
      {0, T, 1, S::kTimeout, 0, 0, 0},             {1, N, -1, S::kNearMiss, 0.12, 0.33, 5e5},
      {1, E, 0, S::kCollision, 3.5, 3.7, 8e7},     {1, E, 1, S::kDiverged, 0, 0, 0},
      {1, T, 0, std::nullopt, 0, 0, 0},            {1, T, 1, S::kCollision, 0.25, 0.45, 2e6},
  };
}

constexpr double kPaperApproachesPerYear = 250.0;

/// The example as a RiskTable, in the order a store gives it back.
inline risk::RiskTable paper_table() {
  risk::RiskTable t;
  t.approaches_per_year = kPaperApproachesPerYear;
  risk::RiskCell a, b;
  a.cell_id = 1;
  a.probability = 0.6;
  a.wind_sector = 0;
  a.wind_from_deg = 300.0;
  b.cell_id = 2;
  b.probability = 0.4;
  b.wind_sector = 1;
  b.wind_from_deg = 330.0;
  a.waves_from_deg = b.waves_from_deg = 310.0;
  a.current_towards_deg = b.current_towards_deg = 120.0;
  t.cells = {a, b};
  t.failures = {{engine::FailureType::kEngine, 0.01, {1000.0, 300.0}, {0.75, 0.25}},
                {engine::FailureType::kTug, 0.02, {1000.0, 300.0}, {0.5, 0.5}}};
  for (const PaperCase& p : paper_cases()) {
    risk::RiskCase c;
    c.cell = p.cell;
    c.failure = p.failure == engine::FailureType::kNone ? -1 : p.failure == engine::FailureType::kEngine ? 0 : 1;
    c.position = p.position;
    c.has_outcome = p.status.has_value();
    if (p.status) c.status = *p.status;
    // the contact that counts (a collision's domain entry before it is in the store, not here)
    if (c.status == engine::RunStatus::kCollision || c.status == engine::RunStatus::kNearMiss)
      risk::set_contact(t, c, {p.total_mps, p.normal_mps, p.energy_J});
    t.cases.push_back(c);
  }
  return t;
}

/// The order of the outcome rows: that of their Cases (as `offrisk run` stores them), the
/// second half of the Cases first (blocks out of order, as an MPI run's writer may store
/// them), or reversed (every row out of order, as an edit may leave them).
enum class OutcomeOrder { kCases, kBlocksSwapped, kReversed };

/// Writes the example into a migrated, empty store (cell ids 1 and 2); returns the
/// campaign_id.
inline std::int64_t write_paper_store(db::Database& store, OutcomeOrder order = OutcomeOrder::kCases) {
  using engine::FailureType;
  const std::int64_t id =
      db::insert_campaign(store, {"paper", "test-engine", 7, kPaperApproachesPerYear, "0123", "2024-01-01T00:00:00Z"});
  db::insert_input_files(store, id, {{"campaign.toml", "h", "name = \"paper, \"\"quoted\"\"\"\nline two\n"}});
  const risk::RiskTable t = paper_table();
  std::vector<db::EnvironmentCellRow> cells;
  for (const risk::RiskCell& c : t.cells) {
    db::EnvironmentCellRow r;
    r.cell_id = c.cell_id;
    r.wind_sector = c.wind_sector;
    r.wind_speed_mps = 12.5;
    r.wind_from_deg = c.wind_from_deg;
    r.hs_m = 2.5;
    r.tp_s = 10.0;
    r.waves_from_deg = c.waves_from_deg;
    r.current_speed_mps = 0.5;
    r.current_towards_deg = c.current_towards_deg;
    r.probability = c.probability;
    cells.push_back(r);
  }
  db::insert_cells(store, id, cells);
  db::insert_failure_types(store, id, {{FailureType::kEngine, 0.01}, {FailureType::kTug, 0.02}});
  db::insert_failure_positions(store, id,
                               {{FailureType::kEngine, 0, 1000.0, 0.75}, {FailureType::kEngine, 1, 300.0, 0.25},
                                {FailureType::kTug, 0, 1000.0, 0.5}, {FailureType::kTug, 1, 300.0, 0.5}});
  std::vector<db::RunCaseRow> cases;
  std::vector<db::StoredOutcome> outcomes;
  const std::vector<PaperCase> paper = paper_cases();
  for (std::size_t i = 0; i < paper.size(); ++i) {
    const PaperCase& p = paper[i];
    const std::string key = "00000000000000" + std::string(1, "0123456789"[i / 10]) + std::string(1, "0123456789"[i % 10]);
    db::RunCaseRow r;
    r.case_key = key;
    r.cell_id = t.cells[static_cast<std::size_t>(p.cell)].cell_id;
    r.failure = p.failure;
    if (p.position >= 0) {
      r.position_index = p.position;
      r.at_distance_m = p.position == 0 ? 1000.0 : 300.0;
    }
    cases.push_back(r);
    if (!p.status) continue;
    engine::Outcome o;
    o.status = *p.status;
    o.reason = "a test outcome, with a comma";
    o.failure = p.failure;
    const engine::Impact contact{100.0, {1.0, 2.0}, p.total_mps, p.normal_mps, p.energy_J};
    if (o.status == engine::RunStatus::kCollision) {
      o.collision = contact;
      o.near_miss = engine::Impact{90.0, {1.0, 2.0}, 1.02, 1.01, 3.0};
    } else if (o.status == engine::RunStatus::kNearMiss) {
      o.near_miss = contact;
    }
    outcomes.push_back({key, o, {}});
  }
  db::insert_run_cases(store, id, cases);
  if (order == OutcomeOrder::kReversed) std::reverse(outcomes.begin(), outcomes.end());
  if (order == OutcomeOrder::kBlocksSwapped)
    std::rotate(outcomes.begin(), outcomes.begin() + static_cast<std::ptrdiff_t>(outcomes.size() / 2), outcomes.end());
  db::write_outcomes(store, outcomes);
  return id;
}

}  // namespace offrisk::testing
