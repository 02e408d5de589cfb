// risk/scheduler: results do not depend on the thread count, and any Case replays alone.
#include <doctest/doctest.h>

#include <cstring>
#include <numeric>
#include <string>
#include <vector>

#include <tbb/global_control.h>

#include "risk/scheduler.hpp"
#include "scenarios/campaign_file.hpp"
#include "tests/support.hpp"

using namespace offrisk;

namespace {

bool same(const engine::Outcome& a, const engine::Outcome& b) {
  const auto bits = [](double x, double y) { return std::memcmp(&x, &y, sizeof x) == 0; };
  return a.status == b.status && bits(a.end_time, b.end_time) && bits(a.min_distance, b.min_distance) &&
         bits(a.peak_hawser_tension, b.peak_hawser_tension) && bits(a.tug_mean_fraction[0], b.tug_mean_fraction[0]) &&
         a.collision.has_value() == b.collision.has_value() &&
         (!a.collision || bits(a.collision->normal_speed, b.collision->normal_speed));
}

}  // namespace

TEST_SUITE("risk/scheduler") {
  TEST_CASE("results do not depend on the number of worker threads and any case replays alone") {
    const auto c = scenarios::load_campaign(offrisk::testing::source_path("scenarios/campaigns/west_africa_sectors.toml"));
    const risk::Matrix m = risk::expand_matrix(c);
    std::vector<std::size_t> indices(12);
    std::iota(indices.begin(), indices.end(), std::size_t{30});  // a reference run and failures of cells 1-2
    std::vector<risk::CaseResult> serial, parallel;
    {
      tbb::global_control one(tbb::global_control::max_allowed_parallelism, 1);
      risk::run_cases(c, m, indices, 5, [&](std::vector<risk::CaseResult>& b) { serial.insert(serial.end(), b.begin(), b.end()); }, {});
    }
    {
      tbb::global_control four(tbb::global_control::max_allowed_parallelism, 4);
      risk::run_cases(c, m, indices, 7, [&](std::vector<risk::CaseResult>& b) { parallel.insert(parallel.end(), b.begin(), b.end()); }, {});
    }
    REQUIRE(serial.size() == indices.size());
    REQUIRE(parallel.size() == indices.size());
    for (std::size_t i = 0; i < indices.size(); ++i) {
      CAPTURE(i);
      CHECK(serial[i].index == indices[i]);
      CHECK(parallel[i].key == serial[i].key);
      CHECK(same(serial[i].outcome, parallel[i].outcome));
    }
    const risk::CaseResult alone = risk::run_case(c, m, indices[5]);
    CHECK(same(alone.outcome, serial[5].outcome));
  }

  TEST_CASE("a stop request ends the run after the blocks already handed on") {
    const auto c = scenarios::load_campaign(offrisk::testing::source_path("scenarios/campaigns/west_africa_sectors.toml"));
    const risk::Matrix m = risk::expand_matrix(c);
    std::vector<std::size_t> indices(6);
    std::iota(indices.begin(), indices.end(), std::size_t{0});
    std::size_t received = 0;
    int blocks = 0;
    risk::run_cases(c, m, indices, 2, [&](std::vector<risk::CaseResult>& b) { received += b.size(); ++blocks; },
                    [&] { return blocks >= 1; });
    CHECK(received == 2);
  }
}

TEST_SUITE("risk/scheduler") {
  TEST_CASE("a diverging case is handed on with its status and reason, and the others go on") {
    auto c = scenarios::load_campaign(offrisk::testing::source_path("scenarios/campaigns/west_africa_sectors.toml"));
    c.base.model.scenario.dt = 5000.0;  // absurd: RK4 over 5000 s of a ship diverges
    const risk::Matrix m = risk::expand_matrix(c);
    std::vector<std::size_t> indices{0, 1, 2};
    std::vector<risk::CaseResult> got;
    risk::run_cases(c, m, indices, 2, [&](std::vector<risk::CaseResult>& b) { got.insert(got.end(), b.begin(), b.end()); }, {});
    REQUIRE(got.size() == 3);
    for (const risk::CaseResult& r : got) {
      CAPTURE(r.index);
      CHECK(r.outcome.status == engine::RunStatus::kDiverged);
      CHECK(std::string(r.outcome.reason) == "the state became non-finite");
    }
  }
}
