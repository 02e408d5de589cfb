// risk/query: the numbers of a campaign worked out on paper (tests/paper_store.hpp), the
// model's linearity in p_f, leaf cells only, the histogram's edges.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "risk/query.hpp"
#include "tests/near_equal.hpp"
#include "tests/paper_store.hpp"

using namespace offrisk::risk;
using offrisk::engine::FailureType;
using offrisk::engine::RunStatus;
using offrisk::testing::near_equal;
using offrisk::testing::paper_table;

namespace {

double bin(const std::vector<HistogramBin>& bins, int k) { return bins[static_cast<std::size_t>(k)].probability; }

// A bigger table with mixed outcomes from a fixed LCG: 30 cells, 3 failures x 3 positions.
RiskTable mixed_table() {
  RiskTable t;
  t.approaches_per_year = 100.0;
  std::uint64_t state = 12345;
  const auto next = [&state] {
    state = state * 6364136223846793005ull + 1442695040888963407ull;
    return static_cast<double>(state >> 11) / 9007199254740992.0;  // [0, 1)
  };
  for (int e = 0; e < 30; ++e) {
    RiskCell c;
    c.cell_id = e + 1;
    c.probability = 1.0 / 30.0;
    c.wind_sector = e % 5;
    c.wave_sector = e % 3;
    c.current_sector = e % 2;
    t.cells.push_back(c);
  }
  t.failures = {{FailureType::kEngine, 1e-3, {1000, 500, 300}, {0.2, 0.3, 0.5}},
                {FailureType::kRudder, 5e-4, {1000, 500, 300}, {0.6, 0.2, 0.2}},
                {FailureType::kSquall, 2e-3, {1000, 500, 300}, {1.0 / 3, 1.0 / 3, 1.0 / 3}}};
  const RunStatus kinds[] = {RunStatus::kConnected, RunStatus::kCollision, RunStatus::kNearMiss, RunStatus::kTimeout};
  for (int e = 0; e < 30; ++e)
    for (int f = -1; f < 3; ++f)
      for (int k = f < 0 ? -1 : 0; k < (f < 0 ? 0 : 3); ++k) {
        RiskCase c;
        c.cell = e;
        c.failure = f;
        c.position = k;
        c.has_outcome = true;
        c.status = kinds[static_cast<int>(next() * 4)];
        RiskContact contact;
        contact.speed_mps = 3.5 * next();
        contact.normal_speed_mps = 0.5 * contact.speed_mps;
        contact.energy_J = 1e6 * next();
        if (c.status == RunStatus::kCollision || c.status == RunStatus::kNearMiss) set_contact(t, c, contact);
        t.cases.push_back(c);
      }
  return t;
}

double P(const RiskTable& t, const QueryOptions& o = {}) { return evaluate(t, o).probability_per_approach; }

}  // namespace

TEST_SUITE("risk/query") {
  TEST_CASE("the campaign worked out on paper gives exactly its probability, contributions and histograms") {
    const RiskResult r = evaluate(paper_table());
    CHECK_CLOSE(r.probability_per_approach, 0.401);
    CHECK_CLOSE(r.frequency_per_year, 100.25);
    CHECK_CLOSE(r.collision_probability, 0.0115);
    CHECK_CLOSE(r.near_miss_probability, 0.3895);
    CHECK_CLOSE(r.unassessed_probability, 0.011);
    CHECK_CLOSE(r.reference_probability, 0.388);
    CHECK(r.cases == 10);
    CHECK(r.cases_counted == 5);
    CHECK(r.cases_unassessed == 3);
    CHECK(r.cases_collision == 3);  // A engine@1000, B engine@1000, B tug@300
    CHECK(r.cases_near_miss == 2);  // A engine@300, B ref
    CHECK(evaluate(paper_table(), {false}).cases_near_miss == 2);  // counted in P or not

    REQUIRE(r.by_failure.size() == 3);
    CHECK(r.by_failure[0].label == "engine");
    CHECK_CLOSE(r.by_failure[0].probability, 0.009);
    CHECK_CLOSE(r.by_failure[0].fraction, 0.009 / 0.401);
    CHECK(r.by_failure[1].label == "tug");
    CHECK_CLOSE(r.by_failure[1].probability, 0.004);
    CHECK(r.by_failure[2].label == "none");
    CHECK_CLOSE(r.by_failure[2].probability, 0.388);

    REQUIRE(r.by_position.size() == 5);
    const char* labels[] = {"engine@1000m", "engine@300m", "tug@1000m", "tug@300m", "none"};
    const double parts[] = {0.0075, 0.0015, 0.0, 0.004, 0.388};
    for (std::size_t i = 0; i < 5; ++i) {
      CAPTURE(i);
      CHECK(r.by_position[i].label == labels[i]);
      CHECK_CLOSE(r.by_position[i].probability, parts[i]);
    }
    REQUIRE(r.by_wind_sector.size() == 2);
    CHECK(r.by_wind_sector[0].label == "wind from 300deg");
    CHECK_CLOSE(r.by_wind_sector[0].probability, 0.006);
    CHECK_CLOSE(r.by_wind_sector[1].probability, 0.395);
    REQUIRE(r.by_wave_sector.size() == 1);
    CHECK(r.by_wave_sector[0].label == "waves from 310deg");
    CHECK_CLOSE(r.by_wave_sector[0].fraction, 1.0);
    REQUIRE(r.by_current_sector.size() == 1);
    CHECK(r.by_current_sector[0].label == "current to 120deg");

    REQUIRE(r.sensitivities.size() == 2);
    CHECK(r.sensitivities[0].failure == FailureType::kEngine);
    CHECK(r.sensitivities[0].p == 0.01);
    CHECK_CLOSE(r.sensitivities[0].dP_dp, 0.5);
    CHECK_CLOSE(r.sensitivities[0].elasticity, 0.01 * 0.5 / 0.401);
    CHECK_CLOSE(r.sensitivities[1].dP_dp, -0.2);
    CHECK_CLOSE(r.sensitivities[1].elasticity, 0.02 * -0.2 / 0.401);

    REQUIRE(r.normal_speed_histogram.size() == 30);
    REQUIRE(r.total_speed_histogram.size() == 30);
    CHECK(r.normal_speed_histogram[29].lower_mps == 2.9);
    CHECK(r.normal_speed_histogram[29].upper_mps == 3.0);
    double normal_sum = 0.0, total_sum = 0.0;
    for (int k = 0; k < 30; ++k) {
      normal_sum += bin(r.normal_speed_histogram, k);
      total_sum += bin(r.total_speed_histogram, k);
    }
    CHECK_CLOSE(bin(r.normal_speed_histogram, 0), 0.0015);
    CHECK_CLOSE(bin(r.normal_speed_histogram, 1), 0.388);
    CHECK_CLOSE(bin(r.normal_speed_histogram, 2), 0.0085);
    CHECK_CLOSE(bin(r.normal_speed_histogram, 29), 0.003);
    CHECK_CLOSE(normal_sum, 0.401);
    CHECK_CLOSE(bin(r.total_speed_histogram, 1), 0.0015);
    CHECK_CLOSE(bin(r.total_speed_histogram, 3), 0.388);
    CHECK_CLOSE(bin(r.total_speed_histogram, 4), 0.0085);
    CHECK_CLOSE(bin(r.total_speed_histogram, 29), 0.003);
    CHECK_CLOSE(total_sum, 0.401);

    REQUIRE(r.energy_exceedance.size() == 4);
    const double energies[] = {1e5, 5e5, 2e6, 8e7}, exceed[] = {0.401, 0.3995, 0.0115, 0.003};
    for (std::size_t i = 0; i < 4; ++i) {
      CAPTURE(i);
      CHECK(r.energy_exceedance[i].energy_J == energies[i]);
      CHECK_CLOSE(r.energy_exceedance[i].probability, exceed[i]);
    }
  }

  TEST_CASE("near misses left out of P are still reported, and the sensitivities follow") {
    const RiskResult r = evaluate(paper_table(), {false});
    CHECK_FALSE(r.near_miss_counts);
    CHECK_CLOSE(r.probability_per_approach, 0.0115);
    CHECK_CLOSE(r.collision_probability, 0.0115);
    CHECK_CLOSE(r.near_miss_probability, 0.3895);
    CHECK(r.reference_probability == 0.0);
    CHECK_CLOSE(r.unassessed_probability, 0.011);
    CHECK(r.cases_counted == 3);
    CHECK_CLOSE(r.sensitivities[0].dP_dp, 0.75);
    CHECK_CLOSE(r.sensitivities[1].dP_dp, 0.2);
    CHECK(r.energy_exceedance.size() == 2);  // 2e6 and 8e7 J only
  }

  TEST_CASE("doubling one failure probability adds exactly p_f times its sensitivity") {
    for (const bool near_miss : {true, false}) {
      const RiskTable t = mixed_table();
      const RiskResult base = evaluate(t, {near_miss});
      REQUIRE(base.probability_per_approach > 0.0);
      for (std::size_t f = 0; f < t.failures.size(); ++f) {
        CAPTURE(f);
        CAPTURE(near_miss);
        RiskTable doubled = t;
        doubled.failures[f].probability *= 2.0;
        const double expected = base.probability_per_approach + t.failures[f].probability * base.sensitivities[f].dP_dp;
        CHECK(near_equal(P(doubled, {near_miss}), expected, 1e-12));
        CHECK(base.sensitivities[f].dP_dp != 0.0);  // the check above can fail
      }
    }
  }

  TEST_CASE("with every failure probability zero only the reference term is left") {
    RiskTable t = mixed_table();
    const double reference_indicator = [&] {
      double s = 0.0;  // Σ_e p_e I_e,ref, worked out directly
      for (const RiskCase& c : t.cases)
        if (c.failure < 0 && (c.status == RunStatus::kCollision || c.status == RunStatus::kNearMiss))
          s += t.cells[static_cast<std::size_t>(c.cell)].probability;
      return s;
    }();
    REQUIRE(reference_indicator > 0.0);
    for (RiskFailure& f : t.failures) f.probability = 0.0;
    const RiskResult r = evaluate(t);
    CHECK(near_equal(r.probability_per_approach, reference_indicator, 1e-14));
    CHECK(r.reference_probability == r.probability_per_approach);
    for (std::size_t f = 0; f < 3; ++f) CHECK(r.by_failure[f].probability == 0.0);
  }

  TEST_CASE("the Cases of a refined cell do not enter P, its children's do") {
    RiskTable t = paper_table();
    t.cells[1].leaf = false;  // B refined into B1, B2 sharing its 0.4
    for (int child = 0; child < 2; ++child) {
      RiskCell c = t.cells[1];
      c.cell_id = 10 + child;
      c.probability = 0.2;
      c.leaf = true;
      t.cells.push_back(c);
    }
    // B1: the reference run collides; B2: nothing happens
    RiskCase b1;
    b1.cell = 2;
    b1.has_outcome = true;
    b1.status = RunStatus::kCollision;
    RiskCase b2 = b1;
    b2.cell = 3;
    b2.status = RunStatus::kConnected;
    t.cases.push_back(b1);
    t.cases.push_back(b2);
    const RiskResult r = evaluate(t);
    // A's 0.006 plus B1's reference 0.2 · 0.97; B's own Cases are left out
    CHECK_CLOSE(r.probability_per_approach, 0.006 + 0.194);
    CHECK(r.cases == 7);
    CHECK_CLOSE(r.unassessed_probability, 0.006);
  }

  TEST_CASE("a speed on a bin edge goes into the bin it opens, and faster than 3 m/s into the last") {
    RiskTable t = paper_table();
    t.cases.resize(2);  // A ref, A engine@1000 (a collision of weight 0.0045)
    for (int k = 0; k <= 30; ++k) {
      CAPTURE(k);
      RiskContact& contact = t.contacts[static_cast<std::size_t>(t.cases[1].contact)];
      contact.normal_speed_mps = k / 10.0;
      contact.speed_mps = std::nextafter(k / 10.0, -1.0);
      const RiskResult r = evaluate(t);
      CHECK_CLOSE(bin(r.normal_speed_histogram, std::min(k, 29)), 0.0045);
      CHECK_CLOSE(bin(r.total_speed_histogram, std::clamp(k - 1, 0, 29)), 0.0045);
    }
  }

  TEST_CASE("the numbers do not change from one evaluation to the next, nor with the order of the Cases beyond rounding") {
    const RiskTable t = mixed_table();
    const RiskResult a = evaluate(t), b = evaluate(t);
    CHECK(a.probability_per_approach == b.probability_per_approach);
    CHECK(a.energy_exceedance.size() == b.energy_exceedance.size());
    CHECK(a.energy_exceedance.back().probability == b.energy_exceedance.back().probability);

    // the Cases as a store in another write order gives them back: the same sums, but for
    // the rounding of their order (a few ulps of ~100 terms)
    RiskTable reversed = t;
    std::reverse(reversed.cases.begin(), reversed.cases.end());
    const RiskResult r = evaluate(reversed);
    CHECK(near_equal(r.probability_per_approach, a.probability_per_approach, 1e-13));
    CHECK(near_equal(r.unassessed_probability, a.unassessed_probability, 1e-13));
    for (std::size_t f = 0; f < a.sensitivities.size(); ++f)
      CHECK(near_equal(r.sensitivities[f].dP_dp, a.sensitivities[f].dP_dp, 1e-13));
    REQUIRE(r.energy_exceedance.size() == a.energy_exceedance.size());
    CHECK(near_equal(r.energy_exceedance.front().probability, a.energy_exceedance.front().probability, 1e-13));
  }
}
