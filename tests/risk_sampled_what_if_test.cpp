// What-ifs on a sampled campaign's estimate (risk::reweight_sampled, docs/store.md §8 and
// §10) on hand-made tables whose answers are worked by hand, and the sampled tug response
// lag (risk/sampled_matrix.hpp u_9, risk::model_of).
#include <doctest/doctest.h>

#include <cmath>
#include <optional>
#include <string>

#include "risk/matrix.hpp"
#include "risk/near_miss.hpp"
#include "risk/query.hpp"
#include "risk/sampled_matrix.hpp"
#include "risk/sampled_query.hpp"
#include "risk/scheduler.hpp"
#include "scenarios/campaign_file.hpp"
#include "tests/support.hpp"

using namespace offrisk;
using offrisk::testing::source_path;

namespace {

// the grid: 2 cells (p_e 0.4, 0.6), the engine failure (p_f 0.5) at 2 positions (0.5 each)
risk::RiskTable grid() {
  risk::RiskTable t;
  risk::RiskCell a, b;
  a.cell_id = 1, a.probability = 0.4;
  b.cell_id = 2, b.probability = 0.6, b.wind_sector = 1;
  t.cells = {a, b};
  risk::RiskFailure f;
  f.type = engine::FailureType::kEngine;
  f.probability = 0.5;
  f.at_distance_m = {1000.0, 300.0};
  f.position_probability = {0.5, 0.5};
  t.failures = {f};
  return t;
}

// one replicate of plain sampling: cell 0's engine stratum (W 0.4 x 0.5) with 4 Cases,
// two at each position, one collision at position 0; cell 1's engine stratum (W 0.3) with
// 2 Cases, one collision at position 1; the reference strata (W 0.2, 0.3) with 2 misses each
risk::SampledTable sampled(risk::SamplingMethod method) {
  risk::SampledTable t;
  t.method = method;
  t.failures = {engine::FailureType::kEngine};
  t.failure_probability = {0.5};
  const auto add = [&](int cell, int failure, int position, bool hit) {
    risk::SampledRiskCase c;
    c.stratum = cell * 2 + failure + 1;
    c.failure = failure;
    c.cell = cell;
    c.position = position;
    c.stratum_weight = cell == 0 ? 0.2 : 0.3;  // p_e x 0.5, the failure's and the reference's alike
    c.has_outcome = true;
    c.status = hit ? engine::RunStatus::kCollision : engine::RunStatus::kConnected;
    c.normal_speed_mps = 0.35;
    t.cases.push_back(c);
  };
  add(0, 0, 0, true), add(0, 0, 0, false), add(0, 0, 1, false), add(0, 0, 1, false);
  add(1, 0, 0, false), add(1, 0, 1, true);
  add(0, -1, -1, false), add(0, -1, -1, false), add(1, -1, -1, false), add(1, -1, -1, false);
  return t;
}

}  // namespace

TEST_SUITE("risk/sampled what-if") {
  TEST_CASE("a position what-if re-weights each sampled Case by the ratio of its interval's new probability to its old") {
    // P = 0.2 x 1/4 + 0.3 x 1/2 = 0.2. All the engine's mass at position 0: cell 0's hit
    // weighs 0.5 -> 1 (ratio 2), cell 1's position-1 hit 0 -> P' = 0.2 x 2/4 = 0.1, as the
    // grid's sum of the same points with p_0|f = 1 gives
    risk::SampledTable t = sampled(risk::SamplingMethod::kPlain);
    CHECK(risk::evaluate_sampled(t).probability.mean == doctest::Approx(0.2).epsilon(1e-15));
    risk::RiskTable after = grid();
    after.failures[0].position_probability = {1.0, 0.0};
    REQUIRE(risk::reweight_sampled(t, grid(), after));
    const risk::SampledResult r = risk::evaluate_sampled(t);
    CHECK(r.probability.mean == doctest::Approx(0.1).epsilon(1e-15));
    // the error is that of the re-weighted values: cell 0's y = 2, 0, 0, 0 (s² = 1), cell 1's 0, 0
    CHECK(r.probability.standard_error == doctest::Approx(std::sqrt(0.2 * 0.2 * 1.0 / 4)).epsilon(1e-14));
    CHECK(r.normal_speed_histogram[3].estimate.mean == doctest::Approx(0.1).epsilon(1e-15));
    CHECK(t.cases[0].likelihood_ratio == 2.0);
    CHECK(t.cases[2].likelihood_ratio == 0.0);
    CHECK(t.cases[0].stratum_weight == 0.2);  // the stratum's weight is not the position's
  }

  TEST_CASE("a cell or failure what-if scales its strata's weights, and importance sampling's ratios, exactly") {
    risk::RiskTable after = grid();
    after.cells[0].probability = 0.8, after.cells[1].probability = 0.2;  // wind sector 0 set to 0.8
    after.failures[0].probability = 0.25;
    risk::SampledTable t = sampled(risk::SamplingMethod::kPlain);
    REQUIRE(risk::reweight_sampled(t, grid(), after));
    CHECK(t.cases[0].stratum_weight == doctest::Approx(0.2 * 2.0 * 0.5).epsilon(1e-15));
    CHECK(t.cases[4].stratum_weight == doctest::Approx(0.3 / 3.0 * 0.5).epsilon(1e-15));
    CHECK(t.cases[6].stratum_weight == doctest::Approx(0.2 * 2.0 * 1.5).epsilon(1e-15));  // (1 − 0.25)/(1 − 0.5)
    CHECK(t.failure_probability[0] == 0.25);
    // P' = 0.2 x 1/4 + 0.05 x 1/2
    CHECK(risk::evaluate_sampled(t).probability.mean == doctest::Approx(0.075).epsilon(1e-15));
    risk::SampledTable is = sampled(risk::SamplingMethod::kImportance);
    for (risk::SampledRiskCase& c : is.cases) c.stratum_weight = 1.0, c.likelihood_ratio = 0.5;
    REQUIRE(risk::reweight_sampled(is, grid(), after));
    CHECK(is.cases[0].likelihood_ratio == doctest::Approx(0.5 * 2.0 * 0.5).epsilon(1e-15));
    CHECK(is.cases[0].stratum_weight == 1.0);
  }

  TEST_CASE("a what-if that changes nothing changes no bit, and one with no weight to scale is refused untouched") {
    const risk::SampledTable t = sampled(risk::SamplingMethod::kLatinHypercube);
    risk::SampledTable same = t;
    REQUIRE(risk::reweight_sampled(same, grid(), grid()));
    for (std::size_t i = 0; i < t.cases.size(); ++i) {
      CHECK(same.cases[i].stratum_weight == t.cases[i].stratum_weight);
      CHECK(same.cases[i].likelihood_ratio == t.cases[i].likelihood_ratio);
    }
    // a position of probability 0 set above 0: nothing was sampled in it
    risk::RiskTable zero = grid();
    zero.failures[0].position_probability = {1.0, 0.0};
    risk::RiskTable up = grid();
    risk::SampledTable refused = t;
    CHECK_FALSE(risk::reweight_sampled(refused, zero, up));
    CHECK(refused.cases[2].likelihood_ratio == 1.0);
    // the Cases' atoms not read, and a position changed: refused
    risk::SampledTable unread = t;
    for (risk::SampledRiskCase& c : unread.cases) c.cell = -1, c.position = -1;
    CHECK_FALSE(risk::reweight_sampled(unread, grid(), zero));
    // ... but a failure probability needs no atom
    risk::RiskTable pf = grid();
    pf.failures[0].probability = 0.1;
    CHECK(risk::reweight_sampled(unread, grid(), pf));
  }

  TEST_CASE("a grid near miss's weight under a what-if is its Case's weight with the new probabilities") {
    risk::RiskTable t = grid();
    risk::NearMissAtom engine_at_300;
    engine_at_300.cell = 1, engine_at_300.failure = 0, engine_at_300.position = 1;
    risk::NearMissAtom reference;
    reference.cell = 0;
    CHECK(risk::weight_under(engine_at_300, t) == doctest::Approx(0.6 * 0.5 * 0.5).epsilon(1e-15));
    CHECK(risk::weight_under(reference, t) == doctest::Approx(0.4 * 0.5).epsilon(1e-15));
    t.failures[0].probability = 0.1;
    t.failures[0].position_probability = {0.2, 0.8};
    CHECK(risk::weight_under(engine_at_300, t) == doctest::Approx(0.6 * 0.1 * 0.8).epsilon(1e-15));
    CHECK(risk::weight_under(reference, t) == doctest::Approx(0.4 * 0.9).epsilon(1e-15));
    risk::NearMissAtom unread;  // its indices were not read: no weight
    CHECK(std::isnan(risk::weight_under(unread, t)));
    unread.cell = 0, unread.failure = -2;  // a failure the table lacks
    CHECK(std::isnan(risk::weight_under(unread, t)));
  }

  TEST_CASE("a sampled tug lag multiplies every tug's time constant of its Case and enters its key, and with no spread nothing changes") {
    scenarios::Campaign c = scenarios::load_campaign(source_path("tests/data/small_campaign.toml"));
    c.sampling = scenarios::SamplingSpec{};
    c.sampling->samples_per_stratum = 4;
    c.sampling->replicates = 2;
    c.sampling->human_delay_log_sd = 0.5;
    const risk::Matrix m = risk::expand_matrix(c);
    const risk::SampledMatrix fixed = risk::expand_sampled(c, m, {});
    c.sampling->tug_time_constant_log_sd = 0.5;
    const risk::SampledMatrix lagged = risk::expand_sampled(c, m, {});
    REQUIRE(fixed.matrix.cases.size() == lagged.matrix.cases.size());
    int above = 0;
    for (std::size_t i = 0; i < fixed.matrix.cases.size(); ++i) {
      CHECK(fixed.info[i].tug_time_constant_scale == 1.0);
      const double s = lagged.info[i].tug_time_constant_scale;
      CHECK(s > 0.0);
      CHECK(lagged.matrix.cases[i].tug_time_constant_scale == s);
      above += s > 1.0;
      CHECK(lagged.matrix.cases[i].key != fixed.matrix.cases[i].key);
      // the other variables are drawn from their own dimensions: the same values
      CHECK(lagged.info[i].human_delay_s == fixed.info[i].human_delay_s);
      CHECK(lagged.matrix.cases[i].at_distance == fixed.matrix.cases[i].at_distance);
    }
    // log-normal of median 1: about half above (256 Cases; 128 ± 3 sd of 8)
    CHECK(above > 104);
    CHECK(above < 152);
    // the model: a factor of 1 is the campaign's own, another a copy with T scaled
    REQUIRE_FALSE(c.base.model.tugs.empty());
    std::optional<engine::ApproachModel> copy;
    CHECK(&risk::model_of(c, fixed.matrix.cases[0], copy) == &c.base.model);
    CHECK_FALSE(copy.has_value());
    const risk::RunCase& rc = lagged.matrix.cases[0];
    const engine::ApproachModel& scaled = risk::model_of(c, rc, copy);
    REQUIRE(scaled.tugs.size() == c.base.model.tugs.size());
    for (std::size_t k = 0; k < scaled.tugs.size(); ++k) {
      CHECK(scaled.tugs[k].time_constant == c.base.model.tugs[k].time_constant * rc.tug_time_constant_scale);
      CHECK(scaled.tugs[k].rate == c.base.model.tugs[k].rate);
    }
  }

  TEST_CASE("a Case run with a slower tug response than its tug file's ends otherwise, and with the file's exactly as before") {
    const scenarios::Campaign c = scenarios::load_campaign(source_path("tests/data/small_campaign.toml"));
    risk::Matrix m = risk::expand_matrix(c);
    m.cases.resize(1);  // cell 0's reference run: the stern tug holds the speed throughout
    const risk::CaseResult nominal = risk::run_case(c, m, 0);
    m.cases[0].tug_time_constant_scale = 1.0;  // as sampled with no spread
    const risk::CaseResult same = risk::run_case(c, m, 0);
    CHECK(same.outcome.end_time == nominal.outcome.end_time);
    CHECK(same.outcome.min_distance == nominal.outcome.min_distance);
    CHECK(same.outcome.tug_mean_fraction == nominal.outcome.tug_mean_fraction);
    m.cases[0].tug_time_constant_scale = 4.0;
    const risk::CaseResult slow = risk::run_case(c, m, 0);
    CHECK(slow.outcome.tug_mean_fraction != nominal.outcome.tug_mean_fraction);
  }
}
