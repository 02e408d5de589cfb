// The readers of `offrisk report` (db/report_reader.hpp) on the hand-written store of
// tests/report_store.hpp, whose contents are known row by row.
#include <doctest/doctest.h>

#include "db/database.hpp"
#include "db/refinement.hpp"
#include "db/report_reader.hpp"
#include "db/schema.hpp"
#include "db/store.hpp"
#include "support.hpp"
#include "temp_file.hpp"
#include "tests/report_store.hpp"

namespace {

using namespace offrisk;

}  // namespace

TEST_SUITE("db/report_reader") {
  TEST_CASE("the campaign, its inputs in stored order and its rounds read back") {
    testing::TempFile file("report_reader");
    testing::write_report_store(file.path, OFFRISK_SOURCE_DIR, true);
    db::Database store(file.path);
    const auto campaign = db::read_campaign(store);
    REQUIRE(campaign);
    CHECK(campaign->row.name == testing::kHostileCampaignName);
    CHECK(campaign->row.approaches_per_year == 77.0);
    const std::vector<db::InputFileRow> inputs = db::read_input_files(store, campaign->campaign_id);
    REQUIRE(inputs.size() == 4);
    CHECK(inputs[0].path == "scenarios/campaigns/west_africa_sectors.toml");
    CHECK(inputs[3].path == "scenarios/cases/../facilities/spread_fpso_west_africa.toml");
    CHECK(inputs[2].content.find(testing::kHostileVesselName) == std::string::npos);  // TOML-quoted in the file
    const std::vector<risk::RoundRecord> rounds = db::read_rounds(store, campaign->campaign_id);
    REQUIRE(rounds.size() == 1);
    CHECK(rounds[0].cases_added == 8);
    CHECK(!rounds[0].probability_per_approach);
  }

  TEST_CASE("the collisions and near misses read back with their probabilities and impacts") {
    testing::TempFile file("report_events");
    testing::write_report_store(file.path, OFFRISK_SOURCE_DIR, false);
    db::Database store(file.path);
    const std::vector<db::EventCaseRow> events = db::read_event_cases(store, db::read_campaign(store)->campaign_id);
    REQUIRE(events.size() == 2);
    const db::EventCaseRow& c = events[0];
    CHECK(c.case_key == testing::kCollisionKey);
    CHECK(c.status == engine::RunStatus::kCollision);
    CHECK(c.failure == engine::FailureType::kEngine);
    CHECK(c.at_distance_m == 300.0);
    CHECK(c.cell_probability == 0.5);
    CHECK(c.failure_probability == 1e-3);
    CHECK(c.position_probability == 0.5);
    CHECK(c.wind_from_deg == 305.0);
    CHECK(c.failure_time_s == 1200.0);
    REQUIRE(c.collision);
    CHECK(c.collision->normal_speed == 1.1);
    CHECK(c.near_miss);
    const db::EventCaseRow& n = events[1];
    CHECK(n.case_key == testing::kNearMissKey);
    CHECK(n.status == engine::RunStatus::kNearMiss);
    CHECK(n.failure == engine::FailureType::kTug);
    CHECK(n.position_probability == 1.0);
    CHECK(n.wind_from_deg == 335.0);
    CHECK(!n.collision);
    REQUIRE(n.near_miss);
    CHECK(n.near_miss->energy == 2.5e7);
    CHECK(!db::read_trace(store, n.case_key).empty());
  }

  TEST_CASE("a run in a refined cell is not among the runs that enter P") {
    testing::TempFile file("report_refined");
    testing::write_report_store(file.path, OFFRISK_SOURCE_DIR, false);
    db::Database store(file.path);
    const std::int64_t id = db::read_campaign(store)->campaign_id;
    // a child of the first cell (the collision's): that cell is no longer a leaf
    db::EnvironmentCellRow child;
    child.round = 2;
    child.parent_cell_id = 1;
    child.probability = 0.25;
    db::insert_cells(store, id, {child});
    const std::vector<db::EventCaseRow> events = db::read_event_cases(store, id);
    REQUIRE(events.size() == 1);
    CHECK(events[0].case_key == testing::kNearMissKey);
  }

  TEST_CASE("a run at a failure position its cell refines is not among the runs that enter P") {
    testing::TempFile file("report_refined_position");
    testing::write_report_store(file.path, OFFRISK_SOURCE_DIR, false);
    db::Database store(file.path);
    const std::int64_t id = db::read_campaign(store)->campaign_id;
    db::Statement cell(store, "SELECT cell_id FROM run_case WHERE case_key = ?1");
    cell.bind(1, std::string_view(testing::kCollisionKey));
    REQUIRE(cell.step());
    // engine@300m (the collision's position) bisected; the collision's cell runs the child,
    // which carries that position's probability from now on (the leaf_case view)
    db::FailurePositionRow child{engine::FailureType::kEngine, 2, 250.0, 0.25, 1, 2, 200.0, 300.0};
    db::insert_failure_positions(store, id, {child});
    db::insert_run_cases(store, id, {{"00000000000000e0", cell.column_int64(0), engine::FailureType::kEngine, 2, 250.0, 2}});
    const std::vector<db::EventCaseRow> events = db::read_event_cases(store, id);
    REQUIRE(events.size() == 1);
    CHECK(events[0].case_key == testing::kNearMissKey);
  }

  TEST_CASE("an empty store has no campaign") {
    testing::TempFile file("report_empty");
    db::Database store(file.path);
    db::migrate(store);
    CHECK(!db::read_campaign(store));
  }
}
