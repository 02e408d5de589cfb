// risk/refine: refinement rounds on a synthetic outcome (no ship is simulated) converge to
// the exact P with fewer Cases than a uniform grid, and the probability bookkeeping stays
// exact: leaf cells sum to 1, each cell's positions per failure sum to 1, and every
// weight is its round-1 ancestor's halved once per split.
#include <doctest/doctest.h>

#include <cmath>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>
#include <vector>

#include "risk/matrix.hpp"
#include "risk/refine.hpp"
#include "risk/rounds.hpp"
#include "scenarios/campaign_file.hpp"
#include "tests/support.hpp"
#include "tests/temp_file.hpp"

using namespace offrisk;
using risk::Axis;
using risk::RefineCase;
using risk::RefineTable;

namespace {

constexpr int kWind = static_cast<int>(Axis::kWindFrom);
constexpr int kCurrent = static_cast<int>(Axis::kCurrentTowards);

// wind from 0..180 deg in six sectors of 30 deg (a third component, the current, in
// three sectors of 60 deg when asked), one failure with p_f at 1000 m and 300 m
RefineTable synthetic(double p_f, bool with_current = false) {
  RefineTable t;
  const int currents = with_current ? 3 : 1;
  for (int w = 0; w < 6; ++w) {
    for (int k = 0; k < currents; ++k) {
      risk::RefineCell cell;
      cell.wind_sector = w;
      cell.current_sector = k;
      cell.value[kWind] = 15.0 + 30.0 * w;
      cell.span[kWind] = {30.0 * w, 30.0 * w + 30.0};
      if (with_current) {
        cell.value[kCurrent] = 90.0 + 60.0 * k;
        cell.span[kCurrent] = {60.0 + 60.0 * k, 120.0 + 60.0 * k};
      }
      cell.probability = 1.0 / (6.0 * currents);
      t.cells.push_back(cell);
    }
  }
  risk::RefineFailure f;
  f.type = engine::FailureType::kEngine;
  f.probability = p_f;
  f.positions.push_back({-1, 1, 1000.0, {650.0, 1350.0}, 0.5});
  f.positions.push_back({-1, 1, 300.0, {0.0, 650.0}, 0.5});
  t.failures.push_back(f);
  for (int e = 0; e < static_cast<int>(t.cells.size()); ++e) {
    t.cases.push_back({e, -1, -1, std::nullopt});
    t.cases.push_back({e, 0, 0, std::nullopt});
    t.cases.push_back({e, 0, 1, std::nullopt});
  }
  return t;
}

using Oracle = std::function<bool(const risk::RefineCell&, double at_distance_m)>;

// "runs" every Case not run yet with the oracle (failure runs only; the reference never collides)
int run(RefineTable& t, const Oracle& collides) {
  int ran = 0;
  for (RefineCase& x : t.cases) {
    if (x.status) continue;
    bool hit = false;
    if (x.failure >= 0) {
      const double d = t.failures[static_cast<std::size_t>(x.failure)].positions[static_cast<std::size_t>(x.position)].at_distance_m;
      hit = collides(t.cells[static_cast<std::size_t>(x.cell)], d);
    }
    x.status = hit ? engine::RunStatus::kCollision : engine::RunStatus::kAbortedClear;
    ++ran;
  }
  return ran;
}

// P of docs/store.md §5 over the Cases that enter it (a stand-in for risk::evaluate)
double probability(const RefineTable& t) {
  double p = 0.0;
  for (const std::size_t i : risk::leaf_cases(t))
    if (risk::indicator(t.cases[i].status, true).value_or(false)) p += risk::case_weight(t, t.cases[i]);
  return p;
}

struct Converged {
  double p = 0.0;
  int rounds = 0;
  int runs = 0;
};

// rounds until risk::converged (|ΔP| / P below the tolerance twice running) or no
// neighbours differ
Converged refine_until(RefineTable& t, const Oracle& collides, double tolerance) {
  Converged c;
  c.runs = run(t, collides);
  std::vector<risk::RoundRecord> rounds{{1, c.runs, probability(t), {}, {}, {}}};
  for (int round = 2; round < 40 && !risk::converged(rounds, tolerance); ++round) {
    risk::RefineOptions o;
    o.round = round;
    const risk::Proposal p = risk::propose(t, o);
    if (p.cases.empty()) break;
    risk::apply(t, p);
    const int ran = run(t, collides);
    c.runs += ran;
    rounds.push_back({round, ran, probability(t), {}, {}, {}});
    risk::fill_relative_changes(rounds);
  }
  c.p = *rounds.back().probability_per_approach;
  c.rounds = rounds.back().round;
  return c;
}

int depth_of_cell(const RefineTable& t, int e) {
  int d = 0;
  for (int p = t.cells[static_cast<std::size_t>(e)].parent; p >= 0; p = t.cells[static_cast<std::size_t>(p)].parent) ++d;
  return d;
}

}  // namespace

TEST_SUITE("risk/refine") {
  TEST_CASE("refinement converges to the exact P of a known collision region with fewer Cases than the uniform grid") {
    // collision iff the wind comes from 50..110 deg and the failure happens closer than
    // 400 m: with uniform sectors and positions, P = p_f * (60 / 180) * (0.5 * 400 / 650)
    const double p_f = 0.01, tolerance = 0.01;
    const Oracle region = [](const risk::RefineCell& c, double d) {
      return c.value[kWind] >= 50.0 && c.value[kWind] <= 110.0 && d < 400.0;
    };
    const double exact = p_f * (60.0 / 180.0) * (0.5 * 400.0 / 650.0);
    RefineTable t = synthetic(p_f);
    const Converged c = refine_until(t, region, tolerance);
    CAPTURE(c.rounds);
    CAPTURE(c.p);
    CHECK(c.rounds > 3);
    CHECK(std::abs(c.p - exact) / exact < tolerance);
    const double uniform = risk::uniform_grid_cases(t);
    CAPTURE(uniform);
    CHECK(static_cast<double>(c.runs) < uniform);
    CHECK(static_cast<double>(t.cases.size()) == c.runs);
    // the coarse grid alone is far off: refinement did the work
    RefineTable coarse = synthetic(p_f);
    run(coarse, region);
    CHECK(std::abs(probability(coarse) - exact) / exact > 0.2);
  }

  TEST_CASE("a region bounded in two directions is refined along both, and near the boundary only") {
    const Oracle region = [](const risk::RefineCell& c, double) {
      return c.value[kWind] >= 50.0 && c.value[kWind] <= 110.0 && c.value[kCurrent] < 130.0;
    };
    const double exact = 0.01 * (60.0 / 180.0) * (70.0 / 180.0);
    RefineTable t = synthetic(0.01, true);
    const Converged c = refine_until(t, region, 0.01);
    CHECK(std::abs(c.p - exact) / exact < 0.01);
    bool wind = false, current = false;
    for (const risk::RefineCell& cell : t.cells) {
      wind = wind || cell.split_axis == Axis::kWindFrom;
      current = current || cell.split_axis == Axis::kCurrentTowards;
      // a leaf well inside or well outside the region is never split
      if (cell.parent < 0 && (cell.value[kWind] > 150.0 || cell.value[kWind] < 20.0)) CHECK(cell.leaf);
    }
    CHECK(wind);
    CHECK(current);
    CHECK(static_cast<double>(c.runs) < risk::uniform_grid_cases(t));
  }

  TEST_CASE("after several rounds the probabilities still sum to 1 and every weight traces to its parent") {
    const Oracle region = [](const risk::RefineCell& c, double d) {
      return c.value[kWind] >= 50.0 && c.value[kWind] <= 110.0 && d < 400.0;
    };
    RefineTable t = synthetic(0.01, true);
    refine_until(t, region, 0.0);  // as many rounds as there are differences (to max_depth)
    REQUIRE(t.cells.size() > 50);

    double leaves = 0.0;
    std::vector<double> children_sum(t.cells.size(), 0.0);
    std::vector<int> children(t.cells.size(), 0);
    for (std::size_t e = 0; e < t.cells.size(); ++e) {
      const risk::RefineCell& c = t.cells[e];
      if (c.leaf) leaves += c.probability;
      if (c.parent < 0) continue;
      const risk::RefineCell& parent = t.cells[static_cast<std::size_t>(c.parent)];
      CHECK_FALSE(parent.leaf);
      CHECK(c.probability == parent.probability / 2.0);  // exact halves
      REQUIRE(c.split_axis);
      const auto ax = static_cast<std::size_t>(*c.split_axis);
      CHECK(c.span[ax].width() == parent.span[ax].width() / 2.0);
      CHECK(c.span[ax].lower >= parent.span[ax].lower);
      CHECK(c.span[ax].upper <= parent.span[ax].upper);
      children_sum[static_cast<std::size_t>(c.parent)] += c.probability;
      ++children[static_cast<std::size_t>(c.parent)];
    }
    CHECK(leaves == doctest::Approx(1.0).epsilon(1e-14));
    for (std::size_t e = 0; e < t.cells.size(); ++e) {
      if (t.cells[e].leaf) continue;
      CHECK(children[e] == 2);
      CHECK(children_sum[e] == t.cells[e].probability);
    }

    // per leaf cell and failure, the positions it runs (its cut) sum to 1
    const risk::RefineFailure& f = t.failures[0];
    CHECK(f.positions.size() > 4);
    std::vector<double> cut_sum(t.cells.size(), 0.0);
    double total_weight = 0.0;
    for (const std::size_t i : risk::leaf_cases(t)) {
      const RefineCase& x = t.cases[i];
      total_weight += risk::case_weight(t, x);
      if (x.failure < 0) continue;
      const risk::PositionNode& n = f.positions[static_cast<std::size_t>(x.position)];
      cut_sum[static_cast<std::size_t>(x.cell)] += n.probability;
      // the weight is the round-1 ancestors' halved once per split
      int root_cell = x.cell, root_pos = x.position, pos_depth = 0;
      while (t.cells[static_cast<std::size_t>(root_cell)].parent >= 0) root_cell = t.cells[static_cast<std::size_t>(root_cell)].parent;
      while (f.positions[static_cast<std::size_t>(root_pos)].parent >= 0) {
        root_pos = f.positions[static_cast<std::size_t>(root_pos)].parent;
        ++pos_depth;
      }
      const double traced = t.cells[static_cast<std::size_t>(root_cell)].probability * std::ldexp(1.0, -depth_of_cell(t, x.cell)) *
                            f.probability * f.positions[static_cast<std::size_t>(root_pos)].probability * std::ldexp(1.0, -pos_depth);
      CHECK(risk::case_weight(t, x) == doctest::Approx(traced).epsilon(1e-15));
    }
    for (std::size_t e = 0; e < t.cells.size(); ++e)
      if (t.cells[e].leaf) CHECK(cut_sum[e] == 1.0);
    CHECK(total_weight == doctest::Approx(1.0).epsilon(1e-14));
  }

  TEST_CASE("nothing is proposed when no neighbours differ, a budget caps the new Cases, negligible splits are left out") {
    RefineTable same = synthetic(0.01);
    run(same, [](const risk::RefineCell&, double) { return true; });
    CHECK(risk::propose(same, {}).cases.empty());

    RefineTable t = synthetic(0.01);
    run(t, [](const risk::RefineCell& c, double d) { return c.value[kWind] > 70.0 && d < 400.0; });
    const risk::Proposal all = risk::propose(t, {});
    risk::RefineOptions o;
    o.max_cases = 8;
    const risk::Proposal some = risk::propose(t, o);
    CHECK(all.cases.size() > 8);
    CHECK(some.cases.size() <= 8);
    CHECK(some.cases.size() > 0);
    CHECK(some.splits_skipped > 0);

    // splits that together could move P by no more than the negligible probability are left out
    risk::RefineOptions all_small;
    all_small.negligible_probability = 1.0;
    const risk::Proposal none = risk::propose(t, all_small);
    CHECK(none.cases.empty());
    CHECK(none.splits_neglected > 0);
    risk::RefineOptions small;
    small.negligible_probability = 0.5 * none.neglected_probability;
    const risk::Proposal fewer = risk::propose(t, small);
    CHECK(fewer.cases.size() < all.cases.size());
    CHECK(fewer.cases.size() > 0);
    CHECK(fewer.neglected_probability <= small.negligible_probability);
  }

  TEST_CASE("with minimum widths refinement stops at them, and a cell at its width on one axis splits along another") {
    // the region of the first test, bounded in wind direction and failure position: with no
    // limit the rounds go on to max_depth; with 5 deg and 40 m they stop at those widths
    const Oracle region = [](const risk::RefineCell& c, double d) {
      return c.value[kWind] >= 50.0 && c.value[kWind] <= 110.0 && d < 400.0;
    };
    risk::RefineOptions limits;
    limits.min_width[kWind] = 5.0;
    limits.min_position_interval = 40.0;
    RefineTable t = synthetic(0.01);
    run(t, region);
    int rounds = 0;
    for (int round = 2; round < 40; ++round, ++rounds) {
      limits.round = round;
      const risk::Proposal p = risk::propose(t, limits);
      if (p.cases.empty()) {
        CHECK(p.splits_at_resolution > 0);  // differences remain, at the resolution asked for
        break;
      }
      risk::apply(t, p);
      run(t, region);
    }
    CHECK(rounds > 0);
    CHECK(rounds < 12);
    for (const risk::RefineCell& c : t.cells) CHECK(c.span[kWind].width() >= 5.0);
    for (const risk::PositionNode& n : t.failures[0].positions) CHECK(n.span_m.width() >= 40.0);
    // and P is still near the exact one (the boundary cells resolved to 5 deg and 40 m)
    const double exact = 0.01 * (60.0 / 180.0) * (0.5 * 400.0 / 650.0);
    CHECK(std::abs(probability(t) - exact) / exact < 0.1);

    // two cells differing along the wind and the current: at the wind's minimum width the
    // split goes along the current, the other differing axis, even though it weighs less
    RefineTable two = synthetic(0.01, true);
    run(two, [](const risk::RefineCell& c, double) { return c.value[kWind] > 70.0 || (c.value[kCurrent] < 100.0 && c.value[kWind] > 40.0); });
    risk::RefineOptions wide_wind;
    wide_wind.min_width[kWind] = 30.0;  // no wind sector may be halved
    const risk::Proposal p = risk::propose(two, wide_wind);
    REQUIRE(p.cells_split > 0);
    for (const risk::RefineCell& c : p.cells) CHECK(c.split_axis == Axis::kCurrentTowards);
  }

  TEST_CASE("a campaign's [refinement] sets the minimum widths, and without it the stated defaults hold") {
    const std::string path = offrisk::testing::source_path("tests/data/refine_campaign.toml");
    const scenarios::Campaign plain = scenarios::load_campaign(path);
    CHECK(plain.refinement.min_direction_width == 5.0);
    CHECK(plain.refinement.min_wind_speed_width == doctest::Approx(0.514444).epsilon(1e-5));  // 1 kn
    CHECK(plain.refinement.min_hs_width == 0.25);
    CHECK(plain.refinement.min_current_speed_width == doctest::Approx(0.0514444).epsilon(1e-5));  // 0.1 kn
    CHECK(plain.refinement.min_position_interval == 10.0);

    // the same file with a [refinement] table (and its scenario by absolute path)
    std::ifstream in(path);
    std::stringstream text;
    text << in.rdbuf();
    std::string body = text.str();
    const std::string scenario_line = "scenario = \"short_approach.toml\"";
    REQUIRE(body.find(scenario_line) != std::string::npos);
    body.replace(body.find(scenario_line), scenario_line.size(),
                 "scenario = \"" + offrisk::testing::source_path("tests/data/short_approach.toml") + "\"");
    body += "\n[refinement]\nmin_direction_width_deg = 2.5\nmin_wind_speed_width_knots = 2\nmin_hs_width_m = 0.5\n"
            "min_current_speed_width_knots = 0.2\nmin_position_interval_m = 25\n";
    const offrisk::testing::TempFile file("refinement_campaign");
    const std::string toml = file.path + ".toml";
    { std::ofstream(toml) << body; }
    const scenarios::Campaign set = scenarios::load_campaign(toml);
    std::remove(toml.c_str());
    CHECK(set.refinement.min_direction_width == 2.5);
    CHECK(set.refinement.min_wind_speed_width == doctest::Approx(2.0 * 1852.0 / 3600.0).epsilon(1e-12));
    CHECK(set.refinement.min_hs_width == 0.5);
    CHECK(set.refinement.min_current_speed_width == doctest::Approx(0.2 * 1852.0 / 3600.0).epsilon(1e-12));
    CHECK(set.refinement.min_position_interval == 25.0);
  }

  TEST_CASE("sectors round a full circle are neighbours across north") {
    RefineTable t;
    for (int w = 0; w < 12; ++w) {
      risk::RefineCell c;
      c.wind_sector = w;
      c.value[kWind] = 30.0 * w;
      c.span[kWind] = {30.0 * w - 15.0, 30.0 * w + 15.0};
      c.probability = 1.0 / 12.0;
      t.cells.push_back(c);
      t.cases.push_back({w, -1, -1, w == 0 ? engine::RunStatus::kCollision : engine::RunStatus::kConnected});
    }
    const risk::Proposal p = risk::propose(t, {});
    std::vector<int> split;
    for (const risk::RefineCell& c : p.cells) split.push_back(c.wind_sector);
    CHECK(split == std::vector<int>{0, 0, 1, 1, 11, 11});
    for (const risk::RefineCell& c : p.cells) {
      CHECK(c.value[kWind] >= 0.0);
      CHECK(c.value[kWind] < 360.0);
    }
  }

  TEST_CASE("the default campaign's round 1 has 30 deg sectors, position intervals and probabilities summing to 1") {
    const auto c = scenarios::load_campaign(offrisk::testing::source_path("scenarios/campaigns/west_africa_sectors.toml"));
    const risk::Matrix m = risk::expand_matrix(c);
    const RefineTable t = risk::initial_table(c, m);
    REQUIRE(t.cells.size() == 216);
    double sum = 0.0;
    for (const risk::RefineCell& cell : t.cells) {
      sum += cell.probability;
      for (int a = 0; a < 3; ++a) CHECK(cell.span[static_cast<std::size_t>(a)].width() == doctest::Approx(30.0));
      CHECK(cell.span[static_cast<std::size_t>(Axis::kWindSpeed)].width() == 0.0);
    }
    CHECK(sum == doctest::Approx(1.0).epsilon(1e-12));
    CHECK(t.cells[0].span[kWind].lower == doctest::Approx(290.0));
    CHECK(t.cells.back().span[kWind].upper == doctest::Approx(110.0));
    const risk::RefineFailure& f = t.failures[0];
    CHECK(f.positions[0].span_m.lower == doctest::Approx(650.0));
    CHECK(f.positions[0].span_m.upper == doctest::Approx(1350.0));
    CHECK(f.positions[1].span_m.lower == 0.0);
    CHECK(f.positions[1].span_m.upper == doctest::Approx(650.0));
    CHECK(t.cases.size() == m.cases.size());
    // the runnable matrix of round 1 has exactly the campaign's keys
    const risk::Matrix again = risk::runnable_matrix(c, m, t);
    REQUIRE(again.cases.size() == m.cases.size());
    for (std::size_t i = 0; i < m.cases.size(); ++i) CHECK(again.cases[i].key == m.cases[i].key);
    CHECK(risk::uniform_grid_cases(t) == doctest::Approx(216.0 * (1 + 7 * 2)));
  }

  TEST_CASE("convergence needs the relative change below the tolerance in two refinement rounds running") {
    std::vector<risk::RoundRecord> r{{1, 100, 1.0e-3, {}, {}, {}}, {2, 10, 1.0e-3, {}, {}, {}}};
    risk::fill_relative_changes(r);
    CHECK_FALSE(r[0].relative_change);
    CHECK(*r[1].relative_change == 0.0);
    CHECK_FALSE(risk::converged(r, 0.01));     // one quiet round is not enough
    CHECK(risk::converged(r, 0.01, 1));
    r.push_back({3, 10, 1.2e-3, {}, {}, {}});
    r.push_back({4, 10, 1.201e-3, {}, {}, {}});
    risk::fill_relative_changes(r);
    CHECK(*r[2].relative_change == doctest::Approx(0.2e-3 / 1.2e-3));
    CHECK_FALSE(risk::converged(r, 0.01));
    r.push_back({5, 10, 1.201e-3, {}, {}, {}});
    risk::fill_relative_changes(r);
    CHECK(risk::converged(r, 0.01));
    CHECK(std::isinf(*risk::relative_change(1.0, 0.0)));
    CHECK(*risk::relative_change(0.0, 0.0) == 0.0);
  }
}
