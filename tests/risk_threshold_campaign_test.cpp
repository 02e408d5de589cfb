// risk/threshold_campaign: the campaign `limits --write-campaign` writes, from synthetic
// limit results (no ship is simulated): which directions are critical, the cells at
// fraction x limit, the skipped and capped directions, the probabilities, and that the
// campaign reader takes the text.
#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <unistd.h>

#include "engine/units.hpp"
#include "risk/threshold_campaign.hpp"
#include "scenarios/campaign_file.hpp"
#include "scenarios/limits_file.hpp"
#include "tests/support.hpp"

using namespace offrisk;
using offrisk::testing::source_path;
namespace fs = std::filesystem;

namespace {

// limits_write.toml's study (directions 0, 150, 210 deg; 2 kn, 0.2 m, 0.08 kn per unit)
const scenarios::LimitStudy& study() {
  static const scenarios::LimitStudy s = scenarios::load_limits(source_path("tests/data/limits_write.toml"));
  return s;
}

risk::LimitRecord record(double theta, risk::SearchResult result, double limit) {
  risk::LimitRecord r;
  r.operation = "approach";
  r.tug_configuration = "stern 75 t";
  r.direction_deg = theta;
  r.directions = risk::limit_directions(study(), study().operations[0], theta);
  r.search.result = result;
  r.search.limit = limit;
  if (result != risk::SearchResult::kPassesAtMax) r.search.fail_magnitude = limit + 0.25;
  return r;
}

// where the text is written: under /tmp, so the scenario path it gives (relative to the
// written file's folder) must lead back to the template's folder
std::string written_path() {
  return (fs::temp_directory_path() / ("offrisk_threshold_test_" + std::to_string(::getpid()) + ".toml")).string();
}

// the text as the campaign reader takes it, from where spec() says it is written
scenarios::Campaign read_back(const std::string& text) {
  { std::ofstream(written_path()) << text; }
  const scenarios::Campaign c = scenarios::load_campaign(written_path());
  fs::remove(written_path());
  return c;
}

risk::ThresholdSpec spec(double fraction = 1.0) {
  risk::ThresholdSpec s;
  s.limits_path = "limits_write.toml";
  s.template_path = "small_campaign.toml";
  s.output_path = written_path();
  s.fraction = fraction;
  return s;
}

const scenarios::Campaign& templ() {
  static const scenarios::Campaign c = scenarios::load_campaign(source_path("tests/data/small_campaign.toml"));
  return c;
}

}  // namespace

TEST_SUITE("risk/threshold campaign") {
  TEST_CASE("a direction is critical when a scaled component comes from abaft the beam") {
    scenarios::LimitStudy s = study();
    for (const double d : {0.0, 30.0, 90.0, 270.0, 300.0}) CHECK(!risk::critical_direction(s, d));
    for (const double d : {91.0, 120.0, 180.0, 240.0, 269.0, -90.5}) CHECK(risk::critical_direction(s, d));
    s.waves_offset = -30.0 * engine::kDeg;  // the bundled study's swell: 270 deg puts the waves from 240
    CHECK(risk::critical_direction(s, 270.0));
    CHECK(!risk::critical_direction(s, 90.0));
    s.scaling.hs_per_unit = 0.0;  // a component the study does not scale does not count
    CHECK(!risk::critical_direction(s, 270.0));
  }

  TEST_CASE("the critical directions are written at fraction x their limit with uniform probabilities") {
    const std::vector<risk::LimitRecord> records = {record(0.0, risk::SearchResult::kLimitFound, 1.5),
                                                    record(150.0, risk::SearchResult::kLimitFound, 1.0),
                                                    record(210.0, risk::SearchResult::kPassesAtMax, 2.0)};
    const std::string text = risk::threshold_campaign_text(study(), records, templ(), spec(0.5));
    CHECK(text.find("2.0") == std::string::npos);  // 12 significant digits, shortest form
    CHECK(text.find("direction 210 deg passed at the study's max_magnitude 2") != std::string::npos);
    const scenarios::Campaign c = read_back(text);
    REQUIRE(c.cells.size() == 2);  // 0 deg is not critical
    CHECK(c.cells[0].probability == 0.5);
    CHECK(c.cells[1].probability == 0.5);
    CHECK(c.cells[0].wind_speed == doctest::Approx(0.5 * 1.0 * 2.0 * engine::kKnot));
    CHECK(c.cells[0].hs == doctest::Approx(0.5 * 1.0 * 0.2));
    CHECK(c.cells[1].current_speed == doctest::Approx(0.5 * 2.0 * 0.08 * engine::kKnot));
    CHECK(c.cells[0].wind_from == doctest::Approx(350.0 * engine::kDeg));  // the FPSO's 200 deg + 150
    CHECK(c.cells[1].current_towards == doctest::Approx(230.0 * engine::kDeg));  // (200 + 210 + 180) mod 360
    CHECK(c.cells[0].tp == 10.0);
    CHECK(c.failures.size() == templ().failures.size());
    CHECK(c.base.model.scenario.dt == templ().base.model.scenario.dt);
    CHECK(c.base.model.scenario.max_duration == templ().base.model.scenario.max_duration);
    CHECK(c.failure_params.squall_peak_speed == doctest::Approx(templ().failure_params.squall_peak_speed));
    CHECK(c.seed == templ().seed);
    CHECK(risk::threshold_campaign_text(study(), records, templ(), spec(0.5)) == text);
  }

  TEST_CASE("a direction with limit 0 is skipped and named, and none left is refused") {
    std::vector<risk::LimitRecord> records = {record(150.0, risk::SearchResult::kFailsAtZero, 0.0),
                                              record(210.0, risk::SearchResult::kLimitFound, 1.0)};
    const std::string text = risk::threshold_campaign_text(study(), records, templ(), spec());
    CHECK(text.find("skipped: direction 150 deg, limit 0 (not controllable even in calm)") != std::string::npos);
    const scenarios::Campaign c = read_back(text);
    REQUIRE(c.cells.size() == 1);
    CHECK(c.cells[0].probability == 1.0);
    records[1] = record(210.0, risk::SearchResult::kLimitFound, 0.0);
    CHECK_THROWS_AS(risk::threshold_campaign_text(study(), records, templ(), spec()), std::invalid_argument);
  }

  TEST_CASE("the template's probabilities for the same wind directions are used, scaled to sum to 1") {
    scenarios::Campaign t = templ();
    t.wind = {{350.0 * engine::kDeg, 10.0, 0.1}, {50.0 * engine::kDeg, 10.0, 0.3}, {200.0 * engine::kDeg, 10.0, 0.6}};
    const std::vector<risk::LimitRecord> records = {record(150.0, risk::SearchResult::kLimitFound, 1.0),
                                                    record(210.0, risk::SearchResult::kLimitFound, 1.0)};
    const std::string text = risk::threshold_campaign_text(study(), records, t, spec());
    CHECK(text.find("the template's for the same wind directions") != std::string::npos);
    const scenarios::Campaign c = read_back(text);
    REQUIRE(c.cells.size() == 2);
    CHECK(c.cells[0].probability == doctest::Approx(0.25));
    CHECK(c.cells[1].probability == doctest::Approx(0.75));
    CHECK(c.cells[0].probability + c.cells[1].probability == 1.0);
  }
}
