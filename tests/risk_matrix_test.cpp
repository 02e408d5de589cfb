// risk/matrix: the default campaign's run matrix, probabilities and case keys.
#include <doctest/doctest.h>

#include <set>

#include "risk/matrix.hpp"
#include "scenarios/campaign_file.hpp"
#include "tests/support.hpp"

using namespace offrisk;
using offrisk::testing::source_path;

TEST_SUITE("risk/matrix") {
  TEST_CASE("the default campaign expands to 3024 failure runs and 216 reference runs") {
    const auto c = scenarios::load_campaign(source_path("scenarios/campaigns/west_africa_sectors.toml"));
    const risk::Matrix m = risk::expand_matrix(c);
    CHECK(m.cells.size() == 216);
    CHECK(m.failure_runs == 3024);
    CHECK(m.reference_runs == 216);
    CHECK(m.cases.size() == 3240);
    CHECK(m.failure_types == 7);
    CHECK(m.positions == 2);
  }

  TEST_CASE("environment cell probabilities sum to one and every case's weight is traceable") {
    const auto c = scenarios::load_campaign(source_path("scenarios/campaigns/west_africa_sectors.toml"));
    const risk::Matrix m = risk::expand_matrix(c);
    double cells = 0.0;
    for (const auto& e : m.cells) cells += e.probability;
    CHECK(cells == doctest::Approx(1.0).epsilon(1e-12));
    double failure_weight = 0.0, failure_probability = 0.0, all = 0.0;
    for (const auto& f : c.failures) failure_probability += f.probability;
    for (const auto& rc : m.cases) {
      if (rc.failure != engine::FailureType::kNone) failure_weight += rc.weight;
      all += rc.weight;
      CHECK(rc.weight <= m.cells[static_cast<std::size_t>(rc.cell)].probability);
    }
    CHECK(failure_weight == doctest::Approx(failure_probability).epsilon(1e-12));
    CHECK(all == doctest::Approx(1.0).epsilon(1e-12));  // the reference runs carry 1 - sum p_f
  }

  TEST_CASE("case keys are unique, stable across loads, and follow the physics") {
    const auto a = scenarios::load_campaign(source_path("scenarios/campaigns/west_africa_sectors.toml"));
    const auto b = scenarios::load_campaign(source_path("scenarios/campaigns/west_africa_sectors.toml"));
    const risk::Matrix ma = risk::expand_matrix(a), mb = risk::expand_matrix(b);
    std::set<std::uint64_t> keys;
    for (std::size_t i = 0; i < ma.cases.size(); ++i) {
      CHECK(ma.cases[i].key == mb.cases[i].key);
      keys.insert(ma.cases[i].key);
    }
    CHECK(keys.size() == ma.cases.size());
    // a different position of the same failure is a different case
    engine::ApproachCase run = risk::make_case(a, ma.cells[0], ma.cases[1]);
    const std::uint64_t k0 = risk::case_key(a, run);
    run.failure.at_distance = *run.failure.at_distance + 1.0;
    CHECK(risk::case_key(a, run) != k0);
    CHECK(risk::key_text(0x1234).size() == 16);
  }

  TEST_CASE("the adaptive integrator gives other keys, the reference integrator those it always had") {
    auto c = scenarios::load_campaign(source_path("scenarios/campaigns/west_africa_sectors.toml"));
    REQUIRE(c.base.model.scenario.integrator == engine::Integrator::kRk4);  // the default
    const risk::Matrix m = risk::expand_matrix(c);
    const engine::ApproachCase run = risk::make_case(c, m.cells[0], m.cases[1]);
    // the reference's key is the one from before the choice existed: its text has no integrator
    const std::uint64_t rk4 = risk::case_key(c, run);
    c.base.model.scenario.integrator = engine::Integrator::kAdaptive;
    const std::uint64_t adaptive = risk::case_key(c, run);
    CHECK(adaptive != rk4);
    c.base.model.scenario.integrator = engine::Integrator::kRk4;
    CHECK(risk::case_key(c, run) == rk4);
  }
}
