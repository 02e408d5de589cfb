// db/refinement: a refinement tree written round by round reads back as it was, the
// leaf_case view gives the Cases of P with weights summing to 1 (and the risk reader the
// same P), a store of schema v1
// migrates and reads with round 1's boxes from the campaign, and rounds read back with
// their relative changes.
#include <doctest/doctest.h>

#include <cmath>
#include <string>
#include <vector>

#include "db/database.hpp"
#include "db/refinement.hpp"
#include "db/risk_reader.hpp"
#include "db/schema.hpp"
#include "db/store.hpp"
#include "risk/query.hpp"
#include "risk/refine.hpp"
#include "tests/temp_file.hpp"

using namespace offrisk;
using offrisk::testing::TempFile;

namespace {

constexpr int kWind = static_cast<int>(risk::Axis::kWindFrom);

// four wind sectors of 30 deg, one failure at 1000 m and 300 m
risk::RefineTable small_table() {
  risk::RefineTable t;
  for (int w = 0; w < 4; ++w) {
    risk::RefineCell c;
    c.wind_sector = w;
    c.value[kWind] = 15.0 + 30.0 * w;
    c.span[kWind] = {30.0 * w, 30.0 * w + 30.0};
    c.value[static_cast<int>(risk::Axis::kWindSpeed)] = 12.0;
    c.span[static_cast<int>(risk::Axis::kWindSpeed)] = {12.0, 12.0};
    c.tp_s = 9.0;
    c.probability = 0.25;
    t.cells.push_back(c);
  }
  risk::RefineFailure f;
  f.type = engine::FailureType::kEngine;
  f.probability = 1e-3;
  f.positions.push_back({-1, 1, 1000.0, {650.0, 1350.0}, 0.5});
  f.positions.push_back({-1, 1, 300.0, {0.0, 650.0}, 0.5});
  t.failures.push_back(f);
  for (int e = 0; e < 4; ++e) {
    t.cases.push_back({e, -1, -1, std::nullopt});
    t.cases.push_back({e, 0, 0, std::nullopt});
    t.cases.push_back({e, 0, 1, std::nullopt});
  }
  return t;
}

std::string key_of(std::size_t i) { return risk::key_text(0xabc0000ull + i); }

// writes round 1 of t as cmd_run does (the v2 boxes included) and returns the campaign id
std::int64_t write_round_one(db::Database& store, risk::RefineTable& t) {
  db::Transaction tx(store);
  const std::int64_t id = db::insert_campaign(store, {"small", risk::kEngineModelVersion, 1, 100.0, "00", "2024-01-01T00:00:00Z"});
  const std::vector<std::int64_t> ids = db::insert_cells(store, id, db::cell_rows(t));
  for (std::size_t e = 0; e < ids.size(); ++e) t.cells[e].cell_id = ids[e];
  db::insert_failure_types(store, id, {{engine::FailureType::kEngine, 1e-3}});
  db::insert_failure_positions(store, id, db::position_rows(t));
  std::vector<db::RunCaseRow> cases;
  for (std::size_t i = 0; i < t.cases.size(); ++i) {
    const risk::RefineCase& x = t.cases[i];
    db::RunCaseRow r;
    r.case_key = key_of(i);
    r.cell_id = ids[static_cast<std::size_t>(x.cell)];
    if (x.failure >= 0) {
      r.failure = engine::FailureType::kEngine;
      r.position_index = x.position;
      r.at_distance_m = t.failures[0].positions[static_cast<std::size_t>(x.position)].at_distance_m;
    }
    cases.push_back(r);
  }
  db::insert_run_cases(store, id, cases);
  db::RoundRow round;
  round.cases_added = static_cast<std::int64_t>(cases.size());
  db::insert_round(store, id, round);
  tx.commit();
  return id;
}

// collision iff the wind comes from 40..70 deg and the failure happens within 500 m
void run_all(db::Database& store, const db::StoredRefinement& s) {
  std::vector<db::StoredOutcome> batch;
  for (std::size_t i = 0; i < s.table.cases.size(); ++i) {
    const risk::RefineCase& x = s.table.cases[i];
    if (x.status) continue;
    const double w = s.table.cells[static_cast<std::size_t>(x.cell)].value[kWind];
    db::StoredOutcome o;
    o.case_key = s.case_keys[i];
    o.outcome.status = engine::RunStatus::kAbortedClear;
    if (x.failure >= 0) {
      o.outcome.failure = engine::FailureType::kEngine;
      const double d = s.table.failures[0].positions[static_cast<std::size_t>(x.position)].at_distance_m;
      if (w > 40.0 && w < 70.0 && d < 500.0) o.outcome.status = engine::RunStatus::kCollision;
    }
    batch.push_back(o);
  }
  db::write_outcomes(store, batch);
}

double view_sum(db::Database& store, const std::string& where) {
  db::Statement st(store, "SELECT total(weight) FROM leaf_case JOIN outcome USING (case_key) " + where);
  REQUIRE(st.step());
  return st.column_double(0);
}

}  // namespace

TEST_SUITE("db/refinement") {
  TEST_CASE("rounds written to a store read back as the tree that was proposed, and leaf_case weighs P") {
    const TempFile file("refine_tree");
    db::Database store(file.path);
    db::migrate(store);
    risk::RefineTable t = small_table();
    const std::int64_t id = write_round_one(store, t);
    const risk::RefineTable round_one = t;

    for (int round = 2; round <= 4; ++round) {
      db::StoredRefinement s = db::read_refinement(store, id, round_one);
      run_all(store, s);
      s = db::read_refinement(store, id, round_one);
      risk::RefineOptions o;
      o.round = round;
      const risk::Proposal p = risk::propose(s.table, o);
      REQUIRE_FALSE(p.cases.empty());
      std::vector<std::string> keys;
      for (std::size_t i = 0; i < p.cases.size(); ++i) keys.push_back(key_of(1000 * static_cast<std::size_t>(round) + i));
      const std::vector<std::int64_t> ids = db::insert_round_proposal(store, id, round, s.table, p, keys);
      CHECK(ids.size() == p.cells.size());

      // what was proposed is what reads back
      risk::RefineTable expected = s.table;
      risk::apply(expected, p);
      const db::StoredRefinement back = db::read_refinement(store, id, round_one);
      REQUIRE(back.table.cells.size() == expected.cells.size());
      for (std::size_t e = 0; e < expected.cells.size(); ++e) {
        CAPTURE(e);
        const risk::RefineCell& a = expected.cells[e];
        const risk::RefineCell& b = back.table.cells[e];
        CHECK(a.parent == b.parent);
        CHECK(a.leaf == b.leaf);
        CHECK(a.round == b.round);
        CHECK(a.split_axis == b.split_axis);
        CHECK(a.probability == b.probability);
        for (int ax = 0; ax < risk::kAxes; ++ax) {
          CHECK(a.value[static_cast<std::size_t>(ax)] == b.value[static_cast<std::size_t>(ax)]);
          CHECK(a.span[static_cast<std::size_t>(ax)].lower == b.span[static_cast<std::size_t>(ax)].lower);
          CHECK(a.span[static_cast<std::size_t>(ax)].upper == b.span[static_cast<std::size_t>(ax)].upper);
        }
      }
      const auto& pa = expected.failures[0].positions;
      const auto& pb = back.table.failures[0].positions;
      REQUIRE(pa.size() == pb.size());
      for (std::size_t k = 0; k < pa.size(); ++k) {
        CHECK(pa[k].parent == pb[k].parent);
        CHECK(pa[k].round == pb[k].round);
        CHECK(pa[k].at_distance_m == pb[k].at_distance_m);
        CHECK(pa[k].probability == pb[k].probability);
        CHECK(pa[k].span_m.lower == pb[k].span_m.lower);
      }
      REQUIRE(back.table.cases.size() == expected.cases.size());
      for (std::size_t i = 0; i < expected.cases.size(); ++i) {
        CHECK(back.table.cases[i].cell == expected.cases[i].cell);
        CHECK(back.table.cases[i].failure == expected.cases[i].failure);
        CHECK(back.table.cases[i].position == expected.cases[i].position);
      }
    }

    // the view lists the Cases of P: weights sum to 1, and the collisions weigh what risk/ says
    db::StoredRefinement s = db::read_refinement(store, id, round_one);
    run_all(store, s);
    s = db::read_refinement(store, id, round_one);
    double p = 0.0;
    const std::vector<std::size_t> leaves = risk::leaf_cases(s.table);
    for (const std::size_t i : leaves)
      if (s.table.cases[i].status == engine::RunStatus::kCollision) p += risk::case_weight(s.table, s.table.cases[i]);
    CHECK(p > 0.0);
    CHECK(view_sum(store, "") == doctest::Approx(1.0).epsilon(1e-12));
    CHECK(view_sum(store, "WHERE status = 'collision'") == doctest::Approx(p).epsilon(1e-12));
    db::Statement n(store, "SELECT count(*) FROM leaf_case");
    REQUIRE(n.step());
    CHECK(static_cast<std::size_t>(n.column_int64(0)) == leaves.size());
    // and the risk query reads the same P from the refined store (refined positions' parents left out)
    const risk::RiskResult r = risk::evaluate(db::read_risk_table(store, id));
    CHECK(r.probability_per_approach == doctest::Approx(p).epsilon(1e-12));
    CHECK(r.unassessed_probability == 0.0);

    const std::vector<risk::RoundRecord> rounds = db::read_rounds(store, id);
    REQUIRE(rounds.size() == 4);
    CHECK(rounds[3].round == 4);
    CHECK(rounds[3].cases_added > 0);
    CHECK_FALSE(rounds[3].probability_per_approach);
  }

  TEST_CASE("a position whose parent is not a position of its failure is refused") {
    const TempFile file("refine_trigger");
    db::Database store(file.path);
    db::migrate(store);
    risk::RefineTable t = small_table();
    const std::int64_t id = write_round_one(store, t);
    db::FailurePositionRow orphan;
    orphan.failure = engine::FailureType::kEngine;
    orphan.position_index = 2;
    orphan.at_distance_m = 100.0;
    orphan.probability = 0.25;
    orphan.parent_position_index = 7;
    CHECK_THROWS_WITH_AS(db::insert_failure_positions(store, id, {orphan}), doctest::Contains("parent_position_index"),
                         db::DbError);
  }

  TEST_CASE("a store of schema v1 migrates, and its round-1 boxes come from the campaign") {
    const TempFile file("refine_v1");
    risk::RefineTable t = small_table();
    std::int64_t id = 0;
    {
      db::Database store(file.path);
      // a file as offrisk wrote it before schema v2
      store.exec(db::migrations().front().sql);
      store.exec("PRAGMA user_version = 1");
      store.exec("INSERT INTO campaign VALUES (1, 'small', 'offrisk-engine/1', 1, 100.0, '00', '2024-01-01T00:00:00Z')");
      for (int w = 0; w < 4; ++w)
        store.exec("INSERT INTO environment_cell (campaign_id, round, wind_sector, wave_sector, current_sector, "
                   "wind_speed_mps, wind_from_deg, hs_m, tp_s, waves_from_deg, current_speed_mps, current_towards_deg, "
                   "probability) VALUES (1, 1, " + std::to_string(w) + ", 0, 0, 12.0, " + std::to_string(15 + 30 * w) +
                   ", 0, 9, 0, 0, 0, 0.25)");
      store.exec("INSERT INTO failure_type VALUES (1, 'engine', 0.001)");
      store.exec("INSERT INTO failure_position VALUES (1, 'engine', 0, 1000.0, 0.5), (1, 'engine', 1, 300.0, 0.5)");
      store.exec("INSERT INTO run_case VALUES ('00000000000000a1', 1, 1, 'engine', 1, 300.0, 1)");
      id = 1;
    }
    db::Database store(file.path);
    CHECK(db::migrate(store) == db::schema_version() - 1);
    const db::StoredRefinement s = db::read_refinement(store, id, t);
    REQUIRE(s.table.cells.size() == 4);
    CHECK(s.table.cells[2].span[kWind].lower == 60.0);
    CHECK(s.table.cells[2].span[kWind].upper == 90.0);
    CHECK(s.table.failures[0].positions[1].span_m.upper == 650.0);
    CHECK(s.table.failures[0].positions[1].round == 1);
    REQUIRE(s.table.cases.size() == 1);
    CHECK(s.table.cases[0].position == 1);
    CHECK_FALSE(s.table.cases[0].status);
  }
}
