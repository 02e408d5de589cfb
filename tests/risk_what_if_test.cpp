// risk/what_if: overrides parsed and refused with messages that name them, the sum rules
// with and without renormalisation, sector rescaling and sweeps, on the campaign worked
// out on paper (tests/paper_store.hpp).
#include <doctest/doctest.h>

#include <vector>

#include "risk/query.hpp"
#include "risk/what_if.hpp"
#include "tests/near_equal.hpp"
#include "tests/paper_store.hpp"

using namespace offrisk::risk;
using offrisk::engine::FailureType;
using offrisk::testing::paper_table;

namespace {

double P(const RiskTable& t) { return evaluate(t).probability_per_approach; }

}  // namespace

TEST_SUITE("risk/what_if") {
  TEST_CASE("an override is parsed into its target and probability") {
    const Override f = parse_override("failure.engine=1e-3");
    CHECK(f.target == Override::Target::kFailure);
    CHECK(f.failure == FailureType::kEngine);
    CHECK(f.probability == 1e-3);
    const Override k = parse_override("failure.tide_rip.position[1]=0.25");
    CHECK(k.target == Override::Target::kPosition);
    CHECK(k.failure == FailureType::kTideRip);
    CHECK(k.index == 1);
    const Override w = parse_override("climate.waves[4]=0.5");
    CHECK(w.target == Override::Target::kWaveSector);
    CHECK(w.index == 4);
  }

  TEST_CASE("a bad override is refused with a message naming it") {
    using doctest::Contains;
    CHECK_THROWS_WITH_AS(parse_override("failure.nope=0.1"), Contains("unknown failure type (got 'nope'"),
                         OverrideError);
    CHECK_THROWS_WITH_AS(parse_override("failure.none=0.1"), Contains("unknown failure type"), OverrideError);
    CHECK_THROWS_WITH_AS(parse_override("failure.engine=1.5"), Contains("must be in [0, 1] (got 1.5)"), OverrideError);
    CHECK_THROWS_WITH_AS(parse_override("failure.engine=-0.1"), Contains("must be in [0, 1]"), OverrideError);
    CHECK_THROWS_WITH_AS(parse_override("failure.engine=abc"), Contains("not a number"), OverrideError);
    CHECK_THROWS_WITH_AS(parse_override("failure.engine"), Contains("expected PATH=VALUE"), OverrideError);
    CHECK_THROWS_WITH_AS(parse_override("climate.wind[x]=0.1"), Contains("unknown path"), OverrideError);
    CHECK_THROWS_WITH_AS(parse_override("weather.wind[1]=0.1"), Contains("unknown path"), OverrideError);
    CHECK_THROWS_WITH_AS(parse_sweep("failure.engine=0:1"), Contains("FROM:TO:N"), OverrideError);
    CHECK_THROWS_WITH_AS(parse_sweep("failure.engine=0:1:1"), Contains("[2, 100000]"), OverrideError);
  }

  TEST_CASE("a failure probability set is the one the numbers use") {
    RiskTable t = paper_table();
    apply_overrides(t, {parse_override("failure.engine=0.02")});
    // affine in p_f: 0.401 + (0.02 - 0.01) · 0.5
    CHECK_CLOSE(P(t), 0.406);
  }

  TEST_CASE("overrides that break a sum are refused unless renormalisation is asked for") {
    using doctest::Contains;
    RiskTable t = paper_table();
    CHECK_THROWS_WITH_AS(apply_overrides(t, {parse_override("failure.engine.position[0]=0.5")}),
                         Contains("failure.engine.position: the position probabilities do not sum to 1 (got 0.75"),
                         OverrideError);
    t = paper_table();
    CHECK_THROWS_WITH_AS(apply_overrides(t, {parse_override("climate.wind[0]=0.5")}),
                         Contains("climate.wind: the sector probabilities do not sum to 1 (got 0.9"), OverrideError);
    t = paper_table();
    CHECK_THROWS_WITH_AS(apply_overrides(t, {parse_override("failure.engine=0.6"), parse_override("failure.tug=0.6")}),
                         Contains("sum to more than 1 (got 1.2"), OverrideError);
    t = paper_table();
    CHECK_THROWS_WITH_AS(apply_overrides(t, {parse_override("failure.human=0.1")}),
                         Contains("no failure type 'human' (its types: engine, tug)"), OverrideError);
    t = paper_table();
    CHECK_THROWS_WITH_AS(apply_overrides(t, {parse_override("climate.wind[7]=0.1")}), Contains("no sector 7"),
                         OverrideError);
    t = paper_table();
    CHECK_THROWS_WITH_AS(
        apply_overrides(t, {parse_override("failure.engine=0.1"), parse_override("failure.engine=0.2")}),
        Contains("set twice"), OverrideError);

    // renormalised: the position not set takes the rest
    t = paper_table();
    apply_overrides(t, {parse_override("failure.engine.position[0]=0.5")}, {true});
    CHECK(t.failures[0].position_probability[1] == 0.5);
    // both set, summing to 1: no renormalisation needed
    t = paper_table();
    apply_overrides(t, {parse_override("failure.engine.position[0]=0.5"), parse_override("failure.engine.position[1]=0.5")});
    CHECK(t.failures[0].position_probability[0] == 0.5);
  }

  TEST_CASE("a campaign position set rescales the positions refinement added below it") {
    RiskTable t = paper_table();
    RiskFailure& f = t.failures[0];  // engine: position 0 at 0.75, position 1 at 0.25
    REQUIRE(f.position_probability.size() == 2);
    f.position_parent = {-1, -1, 0, 0};  // a round bisected position 0
    f.at_distance_m.insert(f.at_distance_m.end(), {f.at_distance_m[0] - 50.0, f.at_distance_m[0] + 50.0});
    f.position_probability.insert(f.position_probability.end(), {0.375, 0.375});
    const RiskTable refined = t;
    apply_overrides(t, {parse_override("failure.engine.position[0]=0.5")}, {true});
    CHECK(t.failures[0].position_probability[0] == 0.5);
    CHECK(t.failures[0].position_probability[1] == 0.5);
    CHECK(t.failures[0].position_probability[2] == 0.25);  // still half of their parent
    CHECK(t.failures[0].position_probability[3] == 0.25);
    t = refined;
    CHECK_THROWS_WITH_AS(apply_overrides(t, {parse_override("failure.engine.position[2]=0.5")}),
                         doctest::Contains("was added by refinement (it refines position 0)"), OverrideError);
  }

  TEST_CASE("a sector probability rescales the cells of the sector") {
    RiskTable t = paper_table();
    apply_overrides(t, {parse_override("climate.wind[0]=0.5")}, {true});
    CHECK_CLOSE(t.cells[0].probability, 0.5);
    CHECK_CLOSE(t.cells[1].probability, 0.5);
    // A: 0.5 (0.0075 + 0.0025) = 0.005; B: 0.5 (0.97 + 0.0075 + 0.01) = 0.49375
    CHECK_CLOSE(P(t), 0.005 + 0.49375);
  }

  TEST_CASE("a sweep gives P at evenly spaced assumptions, ends included") {
    const Sweep s = parse_sweep("failure.engine=0:0.02:3");
    const std::vector<SweepPoint> points = sweep(paper_table(), {}, s);
    REQUIRE(points.size() == 3);
    CHECK(points[0].value == 0.0);
    CHECK(points[1].value == 0.01);
    CHECK(points[2].value == 0.02);
    CHECK_CLOSE(points[0].probability_per_approach, 0.396);
    CHECK_CLOSE(points[1].probability_per_approach, 0.401);
    CHECK_CLOSE(points[2].probability_per_approach, 0.406);
    CHECK_CLOSE(points[2].frequency_per_year, 0.406 * 250.0);
    CHECK_THROWS_AS(sweep(paper_table(), {parse_override("failure.engine=0.1")}, s), OverrideError);
  }
}
