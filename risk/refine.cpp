// Refinement, the tree side (refine.hpp): which cells and positions differ from their
// neighbours, the splits of a round, and the Cases that enter P.
#include "risk/refine.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <tuple>

#include "risk/refine_internal.hpp"

namespace offrisk::risk {
namespace {

// Where each cell's Cases are: its reference run and, per failure, position -> Case; and
// per failure, each position's children.
struct Index {
  std::vector<int> reference;                            // [cell] -> case, -1: none
  std::vector<std::vector<std::map<int, int>>> at;        // [cell][failure] position -> case
  std::vector<std::vector<std::vector<int>>> children;    // [failure][position] -> child positions

  explicit Index(const RefineTable& t)
      : reference(t.cells.size(), -1),
        at(t.cells.size(), std::vector<std::map<int, int>>(t.failures.size())),
        children(t.failures.size()) {
    for (std::size_t f = 0; f < t.failures.size(); ++f) {
      const auto& pos = t.failures[f].positions;
      children[f].resize(pos.size());
      for (std::size_t k = 0; k < pos.size(); ++k)
        if (pos[k].parent >= 0) children[f][static_cast<std::size_t>(pos[k].parent)].push_back(static_cast<int>(k));
    }
    for (std::size_t i = 0; i < t.cases.size(); ++i) {
      const RefineCase& x = t.cases[i];
      if (x.failure < 0)
        reference[static_cast<std::size_t>(x.cell)] = static_cast<int>(i);
      else
        at[static_cast<std::size_t>(x.cell)][static_cast<std::size_t>(x.failure)][x.position] = static_cast<int>(i);
    }
  }

  // the cell's cut for failure f, ordered along the distance to go
  std::vector<int> cut(const RefineTable& t, std::size_t cell, std::size_t f) const {
    std::vector<int> out;
    for (const auto& [k, c] : at[cell][f]) {
      bool superseded = false;
      for (const int child : children[f][static_cast<std::size_t>(k)]) superseded = superseded || at[cell][f].count(child);
      if (!superseded) out.push_back(k);
    }
    const auto& pos = t.failures[f].positions;
    std::sort(out.begin(), out.end(), [&](int a, int b) {
      return pos[static_cast<std::size_t>(a)].span_m.lower < pos[static_cast<std::size_t>(b)].span_m.lower;
    });
    return out;
  }
};

int position_depth(const RefineFailure& f, int k) {
  int d = 0;
  for (int p = f.positions[static_cast<std::size_t>(k)].parent; p >= 0; p = f.positions[static_cast<std::size_t>(p)].parent) ++d;
  return d;
}

int cell_depth(const RefineTable& t, std::size_t e) {
  int d = 0;
  for (int p = t.cells[e].parent; p >= 0; p = t.cells[static_cast<std::size_t>(p)].parent) ++d;
  return d;
}

// x is y or lies below it in the failure's tree
bool within(const RefineFailure& f, int x, int y) {
  for (int p = x; p >= 0; p = f.positions[static_cast<std::size_t>(p)].parent)
    if (p == y) return true;
  return false;
}

double eps_for(double a, double b) { return 1e-9 * std::max({1.0, std::abs(a), std::abs(b)}); }

// b shifted by whole turns next to a (directions only)
Span near(const Span& a, Span b, bool circular) {
  return circular ? detail::aligned(b, 0.5 * (a.lower + a.upper)) : b;
}

bool abut(const Span& a, Span b, bool circular) {
  if (!(a.width() > 0.0) || !(b.width() > 0.0)) return false;
  b = near(a, b, circular);
  return std::abs(a.upper - b.lower) <= eps_for(a.upper, b.lower) || std::abs(b.upper - a.lower) <= eps_for(b.upper, a.lower);
}

bool overlap(const Span& a, Span b, bool circular) {
  b = near(a, b, circular);
  const double lo = std::max(a.lower, b.lower), hi = std::min(a.upper, b.upper);
  const double eps = eps_for(lo, hi);
  if (a.width() > eps && b.width() > eps) return hi - lo > eps;
  return hi - lo >= -eps;  // a point inside (or on) the other
}

class Finder {
 public:
  Finder(const RefineTable& t, const RefineOptions& o) : t_(t), o_(o), ix_(t) {
    for (const RefineFailure& f : t.failures) no_failure_ -= f.probability;
  }

  std::optional<bool> ind(int c) const {
    return c < 0 ? std::nullopt : indicator(t_.cases[static_cast<std::size_t>(c)].status, o_.near_miss_counts);
  }
  std::optional<bool> ind_at(std::size_t cell, std::size_t f, int k) const { return ind(ix_.at[cell][f].at(k)); }

  // the cut of coarse's node b against the finer nodes S of fine: a difference when all of
  // S are known, equal, and not what b says (mixed S is resolution, not a difference)
  bool differs_at(std::size_t coarse, int b, std::size_t fine, const std::vector<int>& s, std::size_t f) const {
    const std::optional<bool> ib = ind_at(coarse, f, b);
    if (!ib) return false;
    std::optional<bool> common;
    for (const int a : s) {
      const std::optional<bool> ia = ind_at(fine, f, a);
      if (!ia || (common && *common != *ia)) return false;
      common = ia;
    }
    return common && *common != *ib;
  }

  bool failure_differs(std::size_t a, std::size_t b, std::size_t f) const {
    const RefineFailure& rf = t_.failures[f];
    const std::vector<int> ca = ix_.cut(t_, a, f), cb = ix_.cut(t_, b, f);
    for (int pass = 0; pass < 2; ++pass) {
      const std::size_t coarse = pass == 0 ? b : a, fine = pass == 0 ? a : b;
      const std::vector<int>& cc = pass == 0 ? cb : ca;
      const std::vector<int>& cf = pass == 0 ? ca : cb;
      for (const int node : cc) {
        std::vector<int> s;
        for (const int x : cf)
          if (within(rf, x, node) && (pass == 0 || x != node)) s.push_back(x);
        if (!s.empty() && differs_at(coarse, node, fine, s, f)) return true;
      }
    }
    return false;
  }

  // the probability of the classes (reference, failures) whose outcomes differ
  double difference(std::size_t a, std::size_t b) const {
    double w = 0.0;
    const std::optional<bool> ra = ind(ix_.reference[a]), rb = ind(ix_.reference[b]);
    if (ra && rb && *ra != *rb) w += no_failure_;
    for (std::size_t f = 0; f < t_.failures.size(); ++f)
      if (t_.failures[f].probability > 0.0 && failure_differs(a, b, f)) w += t_.failures[f].probability;
    return w;
  }

  const Index& index() const { return ix_; }

 private:
  const RefineTable& t_;
  const RefineOptions& o_;
  Index ix_;
  double no_failure_ = 1.0;
};

struct Candidate {
  double priority = 0.0;
  int kind = 0;  // 0: a cell along an axis, 1: a position of a cell and failure
  std::size_t cell = 0;
  int sub = 0;   // the axis, or the failure
  int node = -1;
  int cost = 0;
};

}  // namespace

const char* axis_name(Axis a) noexcept {
  switch (a) {
    case Axis::kWindFrom: return "wind_from";
    case Axis::kWavesFrom: return "waves_from";
    case Axis::kCurrentTowards: return "current_towards";
    case Axis::kWindSpeed: return "wind_speed";
    case Axis::kWaveHeight: return "hs";
    case Axis::kCurrentSpeed: return "current_speed";
  }
  return "";
}

std::optional<bool> indicator(const std::optional<engine::RunStatus>& s, bool near_miss_counts) {
  if (!s || *s == engine::RunStatus::kDiverged || *s == engine::RunStatus::kTimeout) return std::nullopt;
  return *s == engine::RunStatus::kCollision || (near_miss_counts && *s == engine::RunStatus::kNearMiss);
}

double case_weight(const RefineTable& t, const RefineCase& rc) {
  const double pe = t.cells[static_cast<std::size_t>(rc.cell)].probability;
  if (rc.failure < 0) {
    double none = 1.0;
    for (const RefineFailure& f : t.failures) none -= f.probability;
    return pe * none;
  }
  const RefineFailure& f = t.failures[static_cast<std::size_t>(rc.failure)];
  return pe * f.probability * f.positions[static_cast<std::size_t>(rc.position)].probability;
}

std::vector<std::size_t> leaf_cases(const RefineTable& t) {
  const Index ix(t);
  std::vector<std::size_t> out;
  for (std::size_t i = 0; i < t.cases.size(); ++i) {
    const RefineCase& x = t.cases[i];
    const auto e = static_cast<std::size_t>(x.cell);
    if (!t.cells[e].leaf) continue;
    bool superseded = false;
    if (x.failure >= 0) {
      const auto f = static_cast<std::size_t>(x.failure);
      for (const int child : ix.children[f][static_cast<std::size_t>(x.position)])
        superseded = superseded || ix.at[e][f].count(child);
    }
    if (!superseded) out.push_back(i);
  }
  return out;
}

Proposal propose(const RefineTable& t, const RefineOptions& o) {
  const Finder find(t, o);
  const Index& ix = find.index();
  std::vector<std::size_t> leaves;
  for (std::size_t e = 0; e < t.cells.size(); ++e)
    if (t.cells[e].leaf) leaves.push_back(e);

  // neighbours along each axis, and the weight of their differences
  std::vector<std::array<double, kAxes>> weight(t.cells.size(), std::array<double, kAxes>{});
  for (std::size_t i = 0; i < leaves.size(); ++i) {
    for (std::size_t j = i + 1; j < leaves.size(); ++j) {
      const RefineCell& a = t.cells[leaves[i]];
      const RefineCell& b = t.cells[leaves[j]];
      for (int axis = 0; axis < kAxes; ++axis) {
        const auto ax = static_cast<std::size_t>(axis);
        if (!abut(a.span[ax], b.span[ax], axis < 3)) continue;
        bool others = true;
        for (int other = 0; other < kAxes && others; ++other)
          if (other != axis) others = overlap(a.span[static_cast<std::size_t>(other)], b.span[static_cast<std::size_t>(other)], other < 3);
        if (!others) break;
        const double w = find.difference(leaves[i], leaves[j]);
        weight[leaves[i]][ax] = std::max(weight[leaves[i]][ax], w);
        weight[leaves[j]][ax] = std::max(weight[leaves[j]][ax], w);
        break;  // boxes that overlap on the other axes abut on one axis at most
      }
    }
  }

  Proposal p;
  std::vector<Candidate> all;
  for (const std::size_t e : leaves) {
    const RefineCell& cell = t.cells[e];
    int cases_per_child = 1;
    for (std::size_t f = 0; f < t.failures.size(); ++f) cases_per_child += static_cast<int>(ix.cut(t, e, f).size());
    // the cell: along its heaviest differing axis where the children are no narrower than
    // the minimum width (the first of equal weights)
    int best = -1;
    bool differs = false;
    for (int axis = 0; axis < kAxes; ++axis) {
      const auto ax = static_cast<std::size_t>(axis);
      if (!(weight[e][ax] > 0.0)) continue;
      differs = true;
      if (0.5 * cell.span[ax].width() < o.min_width[ax]) continue;
      if (best < 0 || weight[e][ax] > weight[e][static_cast<std::size_t>(best)]) best = axis;
    }
    if (differs && best < 0) {
      ++p.splits_at_resolution;
    } else if (best >= 0) {
      if (cell_depth(t, e) >= o.max_depth) {
        ++p.splits_skipped;
      } else {
        all.push_back({cell.probability * weight[e][static_cast<std::size_t>(best)], 0, e, best, -1, 2 * cases_per_child});
      }
    }
    // its positions: both sides of an indicator change
    for (std::size_t f = 0; f < t.failures.size(); ++f) {
      const RefineFailure& rf = t.failures[f];
      if (!(rf.probability > 0.0)) continue;
      const std::vector<int> cut = ix.cut(t, e, f);
      std::set<int> split;
      for (std::size_t k = 0; k + 1 < cut.size(); ++k) {
        const std::optional<bool> x = find.ind_at(e, f, cut[k]), y = find.ind_at(e, f, cut[k + 1]);
        if (x && y && *x != *y) split.insert({cut[k], cut[k + 1]});
      }
      for (const int k : split) {
        const PositionNode& n = rf.positions[static_cast<std::size_t>(k)];
        if (n.span_m.width() > 0.0 && 0.5 * n.span_m.width() < o.min_position_interval) {
          ++p.splits_at_resolution;
          continue;
        }
        if (!(n.span_m.width() > 0.0) || position_depth(rf, k) >= o.max_depth) {
          ++p.splits_skipped;
          continue;
        }
        all.push_back({cell.probability * rf.probability * n.probability, 1, e, static_cast<int>(f), k, 2});
      }
    }
  }

  // by priority, then a fixed order; within the budget
  std::sort(all.begin(), all.end(), [](const Candidate& a, const Candidate& b) {
    return std::make_tuple(-a.priority, a.kind, a.cell, a.sub, a.node) < std::make_tuple(-b.priority, b.kind, b.cell, b.sub, b.node);
  });
  // the smallest splits, while together they stay negligible
  while (!all.empty() && p.neglected_probability + all.back().priority <= o.negligible_probability) {
    p.neglected_probability += all.back().priority;
    ++p.splits_neglected;
    all.pop_back();
  }
  std::map<std::size_t, int> cell_axis;                 // cell -> axis
  std::set<std::tuple<std::size_t, int, int>> pos_split;  // (cell, failure, position)
  std::int64_t spent = 0;
  for (const Candidate& c : all) {
    if (o.max_cases && spent + c.cost > *o.max_cases) {
      ++p.splits_skipped;
      continue;
    }
    spent += c.cost;
    if (c.kind == 0)
      cell_axis[c.cell] = c.sub;
    else
      pos_split.insert({c.cell, c.sub, c.node});
  }

  // the children of every split position: existing ones (split in another cell before), or new
  std::vector<int> added(t.failures.size(), 0);  // new positions per failure so far
  std::map<std::pair<int, int>, std::array<int, 2>> kids;  // (failure, position) -> children
  for (const auto& [e, f, k] : pos_split) {
    const auto key = std::make_pair(f, k);
    if (kids.count(key)) continue;
    const auto& existing = ix.children[static_cast<std::size_t>(f)][static_cast<std::size_t>(k)];
    if (existing.size() == 2) {
      kids[key] = {existing[0], existing[1]};
      continue;
    }
    const RefineFailure& rf = t.failures[static_cast<std::size_t>(f)];
    const PositionNode& parent = rf.positions[static_cast<std::size_t>(k)];
    const double mid = 0.5 * (parent.span_m.lower + parent.span_m.upper);
    std::array<int, 2> ids{};
    for (int half = 0; half < 2; ++half) {
      PositionNode n;
      n.parent = k;
      n.round = o.round;
      n.span_m = half == 0 ? Span{parent.span_m.lower, mid} : Span{mid, parent.span_m.upper};
      n.at_distance_m = 0.5 * (n.span_m.lower + n.span_m.upper);
      n.probability = 0.5 * parent.probability;  // uniform within the interval: exact halves
      ids[static_cast<std::size_t>(half)] =
          static_cast<int>(rf.positions.size()) + added[static_cast<std::size_t>(f)]++;
      p.positions.push_back({f, n});
    }
    kids[key] = ids;
  }
  p.positions_split = static_cast<int>(pos_split.size());
  p.cells_split = static_cast<int>(cell_axis.size());

  // the Cases, cell by cell in index order
  std::set<std::size_t> touched;
  for (const auto& [e, axis] : cell_axis) touched.insert(e);
  for (const auto& [e, f, k] : pos_split) touched.insert(e);
  for (const std::size_t e : touched) {
    // this cell's cut per failure after its position splits
    std::vector<std::vector<int>> cut(t.failures.size());
    std::vector<std::vector<int>> fresh(t.failures.size());  // the positions new to this cell
    for (std::size_t f = 0; f < t.failures.size(); ++f) {
      for (const int k : ix.cut(t, e, f)) {
        if (pos_split.count({e, static_cast<int>(f), k})) {
          for (const int child : kids.at({static_cast<int>(f), k})) {
            cut[f].push_back(child);
            fresh[f].push_back(child);
          }
        } else {
          cut[f].push_back(k);
        }
      }
    }
    const auto split = cell_axis.find(e);
    if (split == cell_axis.end()) {
      for (std::size_t f = 0; f < t.failures.size(); ++f)
        for (const int k : fresh[f]) p.cases.push_back({static_cast<int>(e), static_cast<int>(f), k, std::nullopt});
      continue;
    }
    const RefineCell& parent = t.cells[e];
    const auto ax = static_cast<std::size_t>(split->second);
    const Span s = parent.span[ax];
    const double mid = 0.5 * (s.lower + s.upper);
    for (int half = 0; half < 2; ++half) {
      RefineCell child = parent;
      child.cell_id = 0;
      child.parent = static_cast<int>(e);
      child.round = o.round;
      child.split_axis = static_cast<Axis>(split->second);
      child.span[ax] = half == 0 ? Span{s.lower, mid} : Span{mid, s.upper};
      child.value[ax] = 0.5 * (child.span[ax].lower + child.span[ax].upper);
      if (ax < 3 && (child.value[ax] < 0.0 || child.value[ax] >= 360.0)) {
        // directions written in [0, 360), the span moved with them
        const double turn = child.value[ax] < 0.0 ? 360.0 : -360.0;
        child.value[ax] += turn;
        child.span[ax].lower += turn;
        child.span[ax].upper += turn;
      }
      child.probability = 0.5 * parent.probability;  // uniform within the box: exact halves
      child.leaf = true;
      const int id = static_cast<int>(t.cells.size() + p.cells.size());
      p.cells.push_back(child);
      p.cases.push_back({id, -1, -1, std::nullopt});
      for (std::size_t f = 0; f < t.failures.size(); ++f)
        for (const int k : cut[f]) p.cases.push_back({id, static_cast<int>(f), k, std::nullopt});
    }
  }
  return p;
}

void apply(RefineTable& t, const Proposal& p) {
  for (const RefineCell& c : p.cells) {
    t.cells[static_cast<std::size_t>(c.parent)].leaf = false;
    t.cells.push_back(c);
  }
  for (const Proposal::NewPosition& n : p.positions) t.failures[static_cast<std::size_t>(n.failure)].positions.push_back(n.node);
  t.cases.insert(t.cases.end(), p.cases.begin(), p.cases.end());
}

}  // namespace offrisk::risk
