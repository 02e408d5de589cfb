// Refinement, the grid side (refine.hpp): round 1's boxes and positions from the
// campaign, the engine environment of a cell, the runnable matrix, the uniform-grid count.
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>

#include <fmt/format.h>

#include "engine/units.hpp"
#include "risk/refine.hpp"
#include "risk/refine_internal.hpp"

namespace offrisk::risk {
namespace {

using engine::kDeg;
constexpr double kInf = std::numeric_limits<double>::infinity();

// the spans of distinct directions (see refine.hpp): taken clockwise round the circle from
// the far end of the widest gap (the side no sector faces), half the gap to each
// neighbour, an end mirrored but never past the other end; each span around its own value
std::vector<Span> direction_spans(const std::vector<double>& d) {
  const std::size_t n = d.size();
  if (n == 1) return {Span{d[0], d[0]}};
  std::vector<std::size_t> order(n);
  for (std::size_t i = 0; i < n; ++i) order[i] = i;
  const auto angle = [&](std::size_t i) { return detail::clockwise_gap(0.0, d[i]); };
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return angle(a) < angle(b); });
  // the widest gap closes the circle: start right after it
  std::size_t widest = n - 1;
  double widest_gap = -1.0;
  for (std::size_t i = 0; i < n; ++i) {
    const double g = detail::clockwise_gap(d[order[i]], d[order[(i + 1) % n]]);
    if (g > widest_gap + detail::kEpsDeg) widest = i, widest_gap = g;
  }
  std::rotate(order.begin(), order.begin() + static_cast<std::ptrdiff_t>((widest + 1) % n), order.end());
  std::vector<double> gap(n - 1);
  for (std::size_t i = 0; i + 1 < n; ++i) gap[i] = detail::clockwise_gap(d[order[i]], d[order[i + 1]]);
  const double closing = widest_gap;
  const double first_out = std::min(gap[0] / 2.0, closing / 2.0);
  const double last_out = std::min(gap[n - 2] / 2.0, closing / 2.0);
  std::vector<Span> s(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double v = d[order[i]];
    s[order[i]] = {v - (i > 0 ? gap[i - 1] / 2.0 : first_out), v + (i + 1 < n ? gap[i] / 2.0 : last_out)};
  }
  return s;
}

// the span of value among sorted distinct values: half-way to each neighbour, an end
// mirrored, then clipped to [low, high] (always containing the value itself)
Span linear_span(const std::vector<double>& sorted, double value, double low, double high) {
  if (sorted.size() < 2) return {value, value};
  const auto it = std::lower_bound(sorted.begin(), sorted.end(), value);
  const std::size_t i = static_cast<std::size_t>(it - sorted.begin());
  const std::size_t n = sorted.size();
  const double below = i > 0 ? (value - sorted[i - 1]) / 2.0 : (sorted[1] - value) / 2.0;
  const double above = i + 1 < n ? (sorted[i + 1] - value) / 2.0 : (value - sorted[n - 2]) / 2.0;
  return {std::min(std::max(value - below, low), value), std::max(std::min(value + above, high), value)};
}

// one climate component's entries: the direction and magnitude spans of each
struct EntrySpans {
  std::vector<Span> direction, magnitude;
};
EntrySpans component_spans(const std::vector<double>& direction_deg, const std::vector<double>& magnitude) {
  // group the entries by direction, in order of first appearance
  std::vector<double> distinct;
  std::vector<std::size_t> group(direction_deg.size());
  for (std::size_t i = 0; i < direction_deg.size(); ++i) {
    std::size_t g = 0;
    while (g < distinct.size() && std::abs(detail::wrap180(direction_deg[i] - distinct[g])) > detail::kEpsDeg) ++g;
    if (g == distinct.size()) distinct.push_back(direction_deg[i]);
    group[i] = g;
  }
  const std::vector<Span> dir = direction_spans(distinct);
  EntrySpans out;
  for (std::size_t i = 0; i < direction_deg.size(); ++i) {
    std::vector<double> mags;
    for (std::size_t j = 0; j < direction_deg.size(); ++j)
      if (group[j] == group[i]) mags.push_back(magnitude[j]);
    std::sort(mags.begin(), mags.end());
    mags.erase(std::unique(mags.begin(), mags.end()), mags.end());
    out.direction.push_back(detail::aligned(dir[group[i]], direction_deg[i]));
    out.magnitude.push_back(linear_span(mags, magnitude[i], 0.0, kInf));
  }
  return out;
}

// round 1 of a campaign in the sector form: the boxes of the sectors (the file comment of
// refine.hpp)
void sector_cells(const scenarios::Campaign& c, const Matrix& m, RefineTable& t) {
  std::vector<double> wind_dir, wind_mag, wave_dir, wave_mag, cur_dir, cur_mag;
  for (const auto& w : c.wind) wind_dir.push_back(w.from / kDeg), wind_mag.push_back(w.speed);
  for (const auto& w : c.waves) wave_dir.push_back(w.from / kDeg), wave_mag.push_back(w.hs);
  for (const auto& k : c.current) cur_dir.push_back(k.towards / kDeg), cur_mag.push_back(k.speed);
  const EntrySpans wind = component_spans(wind_dir, wind_mag);
  const EntrySpans waves = component_spans(wave_dir, wave_mag);
  const EntrySpans current = component_spans(cur_dir, cur_mag);
  for (const EnvironmentCell& e : m.cells) {
    const auto w = static_cast<std::size_t>(e.wind), h = static_cast<std::size_t>(e.waves),
               k = static_cast<std::size_t>(e.current);
    RefineCell cell;
    cell.wind_sector = e.wind;
    cell.wave_sector = e.waves;
    cell.current_sector = e.current;
    cell.value = {wind_dir[w], wave_dir[h], cur_dir[k], wind_mag[w], wave_mag[h], cur_mag[k]};
    cell.span = {wind.direction[w], waves.direction[h], current.direction[k],
                 wind.magnitude[w], waves.magnitude[h], current.magnitude[k]};
    cell.tp_s = c.waves[h].tp;
    cell.probability = e.probability;
    t.cells.push_back(cell);
  }
}

// round 1 of a campaign in the joint form: every cell a point on all six axes (the file
// gives one probability per whole environment and nothing about its neighbourhood, so a
// cell has no box to bisect; refine.hpp: only the failure positions are refined)
void joint_cells(const scenarios::Campaign& c, const Matrix& m, RefineTable& t) {
  for (const EnvironmentCell& e : m.cells) {
    const scenarios::JointCell& j = c.cells[static_cast<std::size_t>(e.wind)];
    RefineCell cell;
    cell.wind_sector = e.wind;
    cell.wave_sector = e.waves;
    cell.current_sector = e.current;
    cell.value = {j.wind_from / kDeg, j.waves_from / kDeg, j.current_towards / kDeg, j.wind_speed, j.hs, j.current_speed};
    for (int a = 0; a < kAxes; ++a)
      cell.span[static_cast<std::size_t>(a)] = {cell.value[static_cast<std::size_t>(a)], cell.value[static_cast<std::size_t>(a)]};
    cell.tp_s = j.tp;
    cell.probability = e.probability;
    t.cells.push_back(cell);
  }
}

}  // namespace

RefineTable initial_table(const scenarios::Campaign& c, const Matrix& m) {
  RefineTable t;
  if (!c.cells.empty()) {
    joint_cells(c, m, t);
  } else {
    sector_cells(c, m, t);
  }

  // positions are clipped to the distances the run covers: an approach's start distance,
  // a departure's depart distance (its failures happen at a distance from the connection
  // point while leaving, engine/failure.hpp)
  const engine::ApproachScenario& sc = c.base.model.scenario;
  const double covered = sc.kind == engine::ScenarioKind::kDeparture ? sc.depart_distance : sc.start_distance;
  const double start = covered > 0.0 ? covered : kInf;
  for (const scenarios::CampaignFailure& f : c.failures) {
    RefineFailure rf;
    rf.type = f.type;
    rf.probability = f.probability;
    std::vector<double> sorted = f.at_distance;
    std::sort(sorted.begin(), sorted.end());
    sorted.erase(std::unique(sorted.begin(), sorted.end()), sorted.end());
    for (std::size_t k = 0; k < f.at_distance.size(); ++k) {
      PositionNode n;
      n.at_distance_m = f.at_distance[k];
      n.span_m = linear_span(sorted, f.at_distance[k], 0.0, start);
      n.probability = f.position_probability[k];
      rf.positions.push_back(n);
    }
    t.failures.push_back(rf);
  }

  for (const RunCase& rc : m.cases) {
    RefineCase x;
    x.cell = rc.cell;
    x.position = rc.position;
    if (rc.failure != engine::FailureType::kNone) {
      for (std::size_t f = 0; f < t.failures.size(); ++f)
        if (t.failures[f].type == rc.failure) x.failure = static_cast<int>(f);
    }
    t.cases.push_back(x);
  }
  return t;
}

engine::Environment cell_environment(const scenarios::Campaign& c, const Matrix& round_one, const RefineCell& cell) {
  if (cell.parent < 0) {
    // round 1: exactly the environment expand_matrix() made, found by the sector indices
    // (its loops run wind, then waves, then current; a joint cell i has sectors i, i, i)
    const std::size_t index = !c.cells.empty() ? static_cast<std::size_t>(cell.wind_sector)
                                               : (static_cast<std::size_t>(cell.wind_sector) * c.waves.size() +
                                                  static_cast<std::size_t>(cell.wave_sector)) * c.current.size() +
                                                     static_cast<std::size_t>(cell.current_sector);
    if (index >= round_one.cells.size() || round_one.cells[index].wind != cell.wind_sector ||
        round_one.cells[index].waves != cell.wave_sector || round_one.cells[index].current != cell.current_sector)
      throw std::logic_error(fmt::format("no round-1 cell with sectors {}, {}, {} in the campaign's matrix",
                                         cell.wind_sector, cell.wave_sector, cell.current_sector));
    return round_one.cells[index].env;
  }
  engine::Environment env = c.base.run.env;
  const auto& v = cell.value;
  env.wind_speed = v[static_cast<int>(Axis::kWindSpeed)];
  env.wind_from = v[static_cast<int>(Axis::kWindFrom)] * kDeg;
  env.hs = v[static_cast<int>(Axis::kWaveHeight)];
  env.tp = cell.tp_s;
  env.waves_from = v[static_cast<int>(Axis::kWavesFrom)] * kDeg;
  const double speed = v[static_cast<int>(Axis::kCurrentSpeed)];
  const double towards = v[static_cast<int>(Axis::kCurrentTowards)] * kDeg;
  env.current_n = {speed * std::cos(towards), speed * std::sin(towards)};
  return env;
}

Matrix runnable_matrix(const scenarios::Campaign& c, const Matrix& round_one, const RefineTable& t) {
  Matrix m;
  for (const RefineCell& cell : t.cells) {
    EnvironmentCell e;
    e.wind = cell.wind_sector;
    e.waves = cell.wave_sector;
    e.current = cell.current_sector;
    e.probability = cell.probability;
    e.env = cell_environment(c, round_one, cell);
    m.cells.push_back(e);
  }
  m.failure_types = static_cast<int>(t.failures.size());
  for (const RefineFailure& f : t.failures) m.positions = std::max(m.positions, static_cast<int>(f.positions.size()));
  const std::uint64_t inputs = inputs_key(c);  // once, not per Case
  for (const RefineCase& x : t.cases) {
    RunCase rc;
    rc.cell = x.cell;
    rc.weight = case_weight(t, x);
    if (x.failure >= 0) {
      const RefineFailure& f = t.failures[static_cast<std::size_t>(x.failure)];
      rc.failure = f.type;
      rc.position = x.position;
      rc.at_distance = f.positions[static_cast<std::size_t>(x.position)].at_distance_m;
      ++m.failure_runs;
    } else {
      ++m.reference_runs;
    }
    rc.key = case_key(inputs, c, make_case(c, m.cells[static_cast<std::size_t>(x.cell)], rc));
    m.cases.push_back(rc);
  }
  return m;
}

double uniform_grid_cases(const RefineTable& t) {
  // the deepest split along each axis among the leaf cells
  std::array<int, kAxes> depth{};
  double roots = 0.0;
  for (const RefineCell& cell : t.cells) {
    if (cell.parent < 0) roots += 1.0;
    if (!cell.leaf) continue;
    std::array<int, kAxes> d{};
    for (const RefineCell* c = &cell; c->parent >= 0; c = &t.cells[static_cast<std::size_t>(c->parent)])
      if (c->split_axis) ++d[static_cast<std::size_t>(*c->split_axis)];
    for (int a = 0; a < kAxes; ++a)
      depth[static_cast<std::size_t>(a)] = std::max(depth[static_cast<std::size_t>(a)], d[static_cast<std::size_t>(a)]);
  }
  double cells = roots;
  for (const int d : depth) cells = std::ldexp(cells, d);
  // per failure: its campaign positions, each split as deep as the deepest position in use
  const std::vector<std::size_t> used = leaf_cases(t);
  double per_cell = 1.0;  // the reference run
  for (std::size_t f = 0; f < t.failures.size(); ++f) {
    const RefineFailure& rf = t.failures[f];
    double root_positions = 0.0;
    for (const PositionNode& n : rf.positions) root_positions += n.parent < 0 ? 1.0 : 0.0;
    int deepest = 0;
    for (const std::size_t i : used) {
      if (t.cases[i].failure != static_cast<int>(f)) continue;
      int d = 0;
      for (int p = rf.positions[static_cast<std::size_t>(t.cases[i].position)].parent; p >= 0;
           p = rf.positions[static_cast<std::size_t>(p)].parent)
        ++d;
      deepest = std::max(deepest, d);
    }
    per_cell += std::ldexp(root_positions, deepest);
  }
  return cells * per_cell;
}

}  // namespace offrisk::risk
