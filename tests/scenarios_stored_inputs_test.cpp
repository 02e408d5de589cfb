// Input files read back from their stored text (scenarios/stored_inputs.hpp and
// load_facility_text): the same facility as from the file, problems placed in the stored
// text, the kind and name of every stored file, and the files a scenario names found by
// the paths `offrisk run` stores.
#include <doctest/doctest.h>

#include <algorithm>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "engine/facility.hpp"
#include "scenarios/error.hpp"
#include "scenarios/facility_file.hpp"
#include "scenarios/stored_inputs.hpp"
#include "support.hpp"

namespace {

namespace sc = offrisk::scenarios;
using offrisk::testing::source_path;

std::string text_of(const std::string& relative) {
  std::ifstream in(source_path(relative), std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

/// The default campaign's inputs under the paths `offrisk run` stores them.
std::vector<sc::InputFile> default_inputs() {
  return {{"scenarios/campaigns/west_africa_sectors.toml", text_of("scenarios/campaigns/west_africa_sectors.toml")},
          {"scenarios/cases/../facilities/spread_fpso_west_africa.toml",
           text_of("scenarios/facilities/spread_fpso_west_africa.toml")},
          {"scenarios/cases/../vessels/kvlcc2_ballast.toml", text_of("scenarios/vessels/kvlcc2_ballast.toml")},
          {"scenarios/cases/../vessels/ocimf_vlcc_ballast.toml", text_of("scenarios/vessels/ocimf_vlcc_ballast.toml")},
          {"scenarios/cases/calm.toml", text_of("scenarios/cases/calm.toml")}};
}

}  // namespace

TEST_SUITE("scenarios/stored_inputs") {
  TEST_CASE("a facility loaded from its stored text is the facility loaded from its file") {
    const char* file = "scenarios/facilities/spread_fpso_west_africa.toml";
    const offrisk::engine::Facility a = sc::load_facility(source_path(file));
    const offrisk::engine::Facility b = sc::load_facility_text(text_of(file), file);
    CHECK(a.heading == b.heading);
    REQUIRE(a.outline_f.vertices.size() == b.outline_f.vertices.size());
    for (std::size_t i = 0; i < a.outline_f.vertices.size(); ++i) CHECK(a.outline_f.vertices[i] == b.outline_f.vertices[i]);
    REQUIRE(a.domain_f.vertices.size() == b.domain_f.vertices.size());
    CHECK(!b.domain_f.vertices.empty());
    CHECK(a.connection_point_f == b.connection_point_f);
  }

  TEST_CASE("a problem in a stored facility names the stored path, line and column") {
    std::string text = text_of("scenarios/facilities/spread_fpso_west_africa.toml");
    const std::string good = "heading_deg = 200.0";
    const std::size_t at = text.find(good);
    REQUIRE(at != std::string::npos);
    const int line = 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(at), '\n'));
    text.replace(at, good.size(), "heading_deg = 400.0");
    const std::string expected = "stored/facility.toml:" + std::to_string(line) + ":15: heading_deg: out of range (got 400";
    CHECK_THROWS_WITH_AS(sc::load_facility_text(text, "stored/facility.toml"), doctest::Contains(expected.c_str()),
                         sc::InputError);
    CHECK_THROWS_WITH_AS(sc::load_facility_text("name = [", "stored/facility.toml"),
                         doctest::Contains("stored/facility.toml:1:"), sc::InputError);
  }

  TEST_CASE("each stored input is told by its kind and name") {
    const std::vector<sc::StoredInputSummary> s = sc::summarize_inputs(default_inputs());
    REQUIRE(s.size() == 5);
    CHECK(s[0].kind == "campaign");
    CHECK(s[0].name == "west_africa_sectors");
    CHECK(s[1].kind == "facility");
    CHECK(s[1].name == "spread-moored FPSO, West Africa");
    CHECK(s[2].kind == "vessel");
    CHECK(s[2].name == "KVLCC2 ballast");
    CHECK(s[3].kind.empty());  // the OCIMF table is read through its vessel file
    CHECK(s[4].kind == "scenario");
    CHECK(sc::summarize_inputs({{"x.toml", "not = toml = at all"}})[0].kind.empty());
  }

  TEST_CASE("the files the scenario names are found under the paths run stores") {
    const std::vector<sc::InputFile> inputs = default_inputs();
    const sc::InputFile* facility = sc::scenario_reference(inputs, "facility");
    REQUIRE(facility != nullptr);
    CHECK(facility->path == "scenarios/cases/../facilities/spread_fpso_west_africa.toml");
    const sc::InputFile* vessel = sc::scenario_reference(inputs, "vessel");
    REQUIRE(vessel != nullptr);
    CHECK(vessel->path == "scenarios/cases/../vessels/kvlcc2_ballast.toml");
  }

  TEST_CASE("a reference that cannot be told is no file") {
    std::vector<sc::InputFile> inputs = default_inputs();
    CHECK(sc::scenario_reference(inputs, "no_such_key") == nullptr);
    inputs.erase(inputs.begin() + 1);  // the facility file
    CHECK(sc::scenario_reference(inputs, "facility") == nullptr);
    inputs = default_inputs();
    inputs.push_back({"other/calm.toml", inputs[4].content});  // two scenarios
    CHECK(sc::scenario_reference(inputs, "facility") == nullptr);
  }
}
