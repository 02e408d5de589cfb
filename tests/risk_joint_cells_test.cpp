// Joint environment cells ([[climate.cell]], scenarios/campaign_file.hpp): the campaign
// reader takes either form of the climate, the matrix gives joint cell i the sector
// indices i, i, i, refinement splits only their failure positions, and the sector form's
// case keys are unchanged (the default campaign's keys taken before joint cells existed).
#include <doctest/doctest.h>

#include <cmath>
#include <string>

#include "engine/units.hpp"
#include "risk/matrix.hpp"
#include "risk/refine.hpp"
#include "scenarios/campaign_file.hpp"
#include "tests/support.hpp"

using namespace offrisk;
using offrisk::testing::source_path;

namespace {

std::string problems_text(const std::string& file) {
  std::string out;
  for (const scenarios::Problem& p : scenarios::check_campaign_file(source_path("tests/data/" + file)))
    out += scenarios::to_string(p) + "\n";
  return out;
}

bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

}  // namespace

TEST_SUITE("risk/joint cells") {
  TEST_CASE("the default campaign's case keys are those the sector-only matrix gave") {
    // taken with the sector-only matrix (main before [[climate.cell]] existed; re-taken for
    // each engine model from offrisk-engine/4 to /9 (/9: the exact cross-flow integral,
    // issue 16; the keys moved with the version alone, no input changed), for the campaign's move to
    // west_africa_sectors.toml and for the bundled files' comments pointing at docs/ instead
    // of the design notes, and for the stern tug file's [towline], since every key hashes
    // the engine model and the input files' text): 3240 keys, the first and last, and FNV-1a over all their texts in matrix order. A change here without a new
    // engine model version or an edit of a bundled input means stores no longer resume.
    const auto c = scenarios::load_campaign(source_path("scenarios/campaigns/west_africa_sectors.toml"));
    const risk::Matrix m = risk::expand_matrix(c);
    std::uint64_t h = risk::kFnvOffset;
    for (const risk::RunCase& rc : m.cases) h = risk::fnv1a(h, risk::key_text(rc.key));
    REQUIRE(m.cases.size() == 3240);
    CHECK(risk::key_text(m.cases.front().key) == "0c25f89a7978aa9b");
    CHECK(risk::key_text(m.cases.back().key) == "710e3b16cd48442b");
    CHECK(risk::key_text(h) == "aa1fb644d7235f51");
  }

  TEST_CASE("a campaign of joint cells has one environment cell per entry with its own probability") {
    const auto c = scenarios::load_campaign(source_path("tests/data/small_joint_campaign.toml"));
    CHECK(c.wind.empty());
    CHECK(c.waves.empty());
    CHECK(c.current.empty());
    REQUIRE(c.cells.size() == 3);
    const risk::Matrix m = risk::expand_matrix(c);
    REQUIRE(m.cells.size() == 3);
    CHECK(m.cases.size() == 9);
    CHECK(m.reference_runs == 3);
    CHECK(m.failure_runs == 6);
    const double p[] = {0.5, 0.25, 0.25};
    for (int i = 0; i < 3; ++i) {
      const risk::EnvironmentCell& e = m.cells[static_cast<std::size_t>(i)];
      CHECK(e.wind == i);
      CHECK(e.waves == i);
      CHECK(e.current == i);
      CHECK(e.probability == p[i]);
    }
    const engine::Environment& e = m.cells[1].env;
    CHECK(e.wind_speed == doctest::Approx(25.0 * engine::kKnot));
    CHECK(e.wind_from == doctest::Approx(35.0 * engine::kDeg));
    CHECK(e.waves_from == doctest::Approx(5.0 * engine::kDeg));
    CHECK(e.hs == 2.5);
    CHECK(std::hypot(e.current_n.x(), e.current_n.y()) == doctest::Approx(2.0 * engine::kKnot));
    CHECK(std::atan2(e.current_n.y(), e.current_n.x()) == doctest::Approx(-115.0 * engine::kDeg));
    CHECK(m.cells[2].env.tp == 8.0);
    double total = 0.0;
    for (const risk::RunCase& rc : m.cases) total += rc.weight;
    CHECK(total == doctest::Approx(1.0).epsilon(1e-12));
  }

  TEST_CASE("a climate given in both forms, or joint cells that do not sum to 1, is a problem at its key") {
    const std::string both = problems_text("bad_campaign_both_forms.toml");
    CHECK(contains(both, "bad_campaign_both_forms.toml:12:"));
    CHECK(contains(both, "climate.wind: not allowed here (the climate is given as joint [[climate.cell]] entries; use either "
                         "form, not both)"));
    const std::string sum = problems_text("bad_campaign_cells_sum.toml");
    CHECK(contains(sum, "climate.cell: probabilities of the cells do not sum to 1 (got 1.25, expected 1 within 1e-09)"));
  }

  TEST_CASE("refinement never bisects a joint cell but bisects its failure positions") {
    const auto c = scenarios::load_campaign(source_path("tests/data/small_joint_campaign.toml"));
    const risk::Matrix m = risk::expand_matrix(c);
    risk::RefineTable t = risk::initial_table(c, m);
    REQUIRE(t.cells.size() == 3);
    for (const risk::RefineCell& cell : t.cells)
      for (const risk::Span& s : cell.span) CHECK(s.width() == 0.0);
    // cells 0 and 1 differ in every outcome; in cell 2 the two positions differ
    for (risk::RefineCase& x : t.cases) {
      const bool hit = x.cell == 1 || (x.cell == 2 && x.position == 1);
      x.status = hit ? engine::RunStatus::kCollision : engine::RunStatus::kAbortedClear;
    }
    const risk::Proposal p = risk::propose(t, {});
    CHECK(p.cells.empty());
    CHECK(p.cells_split == 0);
    CHECK(p.positions_split == 2);
    for (const risk::RefineCase& x : p.cases) CHECK(x.cell == 2);
    // the refined Cases run in cell 2's environment, keyed like any other
    risk::apply(t, p);
    const risk::Matrix r = risk::runnable_matrix(c, m, t);
    CHECK(r.cells[2].env.wind_from == m.cells[2].env.wind_from);
    CHECK(r.cases[0].key == m.cases[0].key);
  }

  TEST_CASE("the departure campaign has six joint cells, seven failures at two positions while leaving") {
    const auto c = scenarios::load_campaign(source_path("scenarios/campaigns/departure.toml"));
    CHECK(c.base.model.scenario.kind == engine::ScenarioKind::kDeparture);
    const risk::Matrix m = risk::expand_matrix(c);
    CHECK(m.cells.size() == 6);
    CHECK(m.cases.size() == 90);
    CHECK(m.failure_types == 7);
    // its positions stand for distances within the 500 m it backs away
    const risk::RefineTable t = risk::initial_table(c, m);
    for (const risk::RefineFailure& f : t.failures) {
      REQUIRE(f.positions.size() == 2);
      CHECK(f.positions[0].span_m.lower == 0.0);
      CHECK(f.positions[1].span_m.upper == 350.0);
      CHECK(f.positions[1].span_m.upper <= c.base.model.scenario.depart_distance);
    }
  }
}
