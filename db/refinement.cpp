// Readers and writers for refinement rounds; see refinement.hpp.
#include "db/refinement.hpp"

#include <map>
#include <tuple>

#include <fmt/format.h>

#include "db/columns.hpp"
#include "risk/refine_internal.hpp"

namespace offrisk::db {
namespace {

using risk::Axis;
using risk::Span;

constexpr int kAxes = risk::kAxes;

std::optional<std::string> optional_text(const Statement& st, int column) {
  if (st.column_is_null(column)) return std::nullopt;
  return st.column_text(column);
}

std::optional<Axis> axis_from_name(const std::optional<std::string>& name) {
  if (!name) return std::nullopt;
  for (int a = 0; a < kAxes; ++a)
    if (*name == risk::axis_name(static_cast<Axis>(a))) return static_cast<Axis>(a);
  throw DbError(fmt::format("unknown axis '{}' -- in: environment_cell.split_axis", *name));
}

// the columns of a cell's values and boxes, by axis
constexpr const char* kCellColumns =
    "cell_id, round, parent_cell_id, wind_sector, wave_sector, current_sector, tp_s, probability, "
    "wind_from_deg, waves_from_deg, current_towards_deg, wind_speed_mps, hs_m, current_speed_mps, "
    "wind_from_lower_deg, wind_from_upper_deg, waves_from_lower_deg, waves_from_upper_deg, "
    "current_towards_lower_deg, current_towards_upper_deg, wind_speed_lower_mps, wind_speed_upper_mps, "
    "hs_lower_m, hs_upper_m, current_speed_lower_mps, current_speed_upper_mps, split_axis";
constexpr int kFirstValue = 8, kFirstBound = 14, kSplitAxis = 26;

EnvironmentCellRow to_row(const risk::RefineCell& c) {
  EnvironmentCellRow r;
  r.round = c.round;
  r.wind_sector = c.wind_sector;
  r.wave_sector = c.wave_sector;
  r.current_sector = c.current_sector;
  const auto v = [&](Axis a) { return c.value[static_cast<std::size_t>(a)]; };
  const auto s = [&](Axis a) { return c.span[static_cast<std::size_t>(a)]; };
  r.wind_speed_mps = v(Axis::kWindSpeed);
  r.wind_from_deg = v(Axis::kWindFrom);
  r.hs_m = v(Axis::kWaveHeight);
  r.tp_s = c.tp_s;
  r.waves_from_deg = v(Axis::kWavesFrom);
  r.current_speed_mps = v(Axis::kCurrentSpeed);
  r.current_towards_deg = v(Axis::kCurrentTowards);
  r.probability = c.probability;
  r.wind_from_lower_deg = s(Axis::kWindFrom).lower;
  r.wind_from_upper_deg = s(Axis::kWindFrom).upper;
  r.waves_from_lower_deg = s(Axis::kWavesFrom).lower;
  r.waves_from_upper_deg = s(Axis::kWavesFrom).upper;
  r.current_towards_lower_deg = s(Axis::kCurrentTowards).lower;
  r.current_towards_upper_deg = s(Axis::kCurrentTowards).upper;
  r.wind_speed_lower_mps = s(Axis::kWindSpeed).lower;
  r.wind_speed_upper_mps = s(Axis::kWindSpeed).upper;
  r.hs_lower_m = s(Axis::kWaveHeight).lower;
  r.hs_upper_m = s(Axis::kWaveHeight).upper;
  r.current_speed_lower_mps = s(Axis::kCurrentSpeed).lower;
  r.current_speed_upper_mps = s(Axis::kCurrentSpeed).upper;
  if (c.split_axis) r.split_axis = risk::axis_name(*c.split_axis);
  return r;
}

FailurePositionRow to_row(engine::FailureType type, int index, const risk::PositionNode& n) {
  FailurePositionRow r;
  r.failure = type;
  r.position_index = index;
  r.at_distance_m = n.at_distance_m;
  r.probability = n.probability;
  if (n.parent >= 0) r.parent_position_index = n.parent;
  r.round = n.round;
  r.lower_m = n.span_m.lower;
  r.upper_m = n.span_m.upper;
  return r;
}

}  // namespace

StoredRefinement read_refinement(Database& db, std::int64_t campaign_id, const risk::RefineTable& round_one) {
  StoredRefinement out;
  risk::RefineTable& t = out.table;

  // cells
  std::map<std::tuple<int, int, int>, std::size_t> first_round;
  for (std::size_t i = 0; i < round_one.cells.size(); ++i) {
    const risk::RefineCell& c = round_one.cells[i];
    first_round[{c.wind_sector, c.wave_sector, c.current_sector}] = i;
  }
  std::map<std::int64_t, int> cell_index;
  std::vector<std::optional<std::int64_t>> parent_id;
  {
    Statement st(db, fmt::format("SELECT {} FROM environment_cell WHERE campaign_id = ?1 ORDER BY cell_id", kCellColumns));
    st.bind(1, campaign_id);
    while (st.step()) {
      risk::RefineCell c;
      c.cell_id = st.column_int64(0);
      c.round = static_cast<int>(st.column_int64(1));
      parent_id.push_back(st.column_is_null(2) ? std::nullopt : std::optional<std::int64_t>(st.column_int64(2)));
      c.wind_sector = static_cast<int>(st.column_int64(3));
      c.wave_sector = static_cast<int>(st.column_int64(4));
      c.current_sector = static_cast<int>(st.column_int64(5));
      c.tp_s = st.column_double(6);
      c.probability = st.column_double(7);
      c.split_axis = axis_from_name(optional_text(st, kSplitAxis));
      const auto found = first_round.find({c.wind_sector, c.wave_sector, c.current_sector});
      for (int a = 0; a < kAxes; ++a) {
        const auto ax = static_cast<std::size_t>(a);
        c.value[ax] = st.column_double(kFirstValue + a);
        const int lo = kFirstBound + 2 * a;
        if (!st.column_is_null(lo) && !st.column_is_null(lo + 1)) {
          c.span[ax] = {st.column_double(lo), st.column_double(lo + 1)};
        } else if (!parent_id.back() && found != first_round.end()) {
          // written before schema v2: round 1's box from the campaign, around the stored value
          const Span s = round_one.cells[found->second].span[ax];
          c.span[ax] = a < 3 ? risk::detail::aligned(s, c.value[ax]) : s;
        } else {
          throw DbError(fmt::format("environment_cell {} has no box along {} and is not a cell of the campaign's "
                                    "round 1 -- in: environment_cell",
                                    c.cell_id, risk::axis_name(static_cast<Axis>(a))));
        }
      }
      cell_index[c.cell_id] = static_cast<int>(t.cells.size());
      t.cells.push_back(c);
    }
  }
  for (std::size_t i = 0; i < t.cells.size(); ++i) {
    if (!parent_id[i]) continue;
    const auto p = cell_index.find(*parent_id[i]);
    if (p == cell_index.end())
      throw DbError(fmt::format("environment_cell {}: parent {} is not a cell of the campaign", t.cells[i].cell_id, *parent_id[i]));
    t.cells[i].parent = p->second;
    t.cells[static_cast<std::size_t>(p->second)].leaf = false;
  }

  // failures and their positions
  std::map<std::string, int> failure_index;
  {
    Statement st(db, "SELECT name, probability_per_approach FROM failure_type WHERE campaign_id = ?1 ORDER BY rowid");
    st.bind(1, campaign_id);
    while (st.step()) {
      risk::RefineFailure f;
      f.type = failure_from_column(st.column_text(0));
      f.probability = st.column_double(1);
      failure_index[st.column_text(0)] = static_cast<int>(t.failures.size());
      t.failures.push_back(f);
    }
  }
  {
    Statement st(db,
                 "SELECT failure, position_index, parent_position_index, round, at_distance_m, lower_m, upper_m, "
                 "probability FROM failure_position WHERE campaign_id = ?1 ORDER BY failure, position_index");
    st.bind(1, campaign_id);
    while (st.step()) {
      const std::string name = st.column_text(0);
      const auto fi = failure_index.find(name);
      if (fi == failure_index.end()) throw DbError(fmt::format("failure_position of unknown failure '{}'", name));
      risk::RefineFailure& f = t.failures[static_cast<std::size_t>(fi->second)];
      const auto k = static_cast<std::size_t>(st.column_int64(1));
      if (k != f.positions.size())
        throw DbError(fmt::format("failure '{}': position_index {} follows {} positions (expected 0, 1, 2, ...)", name, k,
                                  f.positions.size()));
      risk::PositionNode n;
      n.parent = st.column_is_null(2) ? -1 : static_cast<int>(st.column_int64(2));
      n.round = static_cast<int>(st.column_int64(3));
      n.at_distance_m = st.column_double(4);
      n.probability = st.column_double(7);
      if (!st.column_is_null(5) && !st.column_is_null(6)) {
        n.span_m = {st.column_double(5), st.column_double(6)};
      } else {
        // written before schema v2: the campaign's interval of the same position
        const risk::RefineFailure* campaign = nullptr;
        for (const risk::RefineFailure& g : round_one.failures)
          if (g.type == f.type) campaign = &g;
        if (n.parent >= 0 || !campaign || k >= campaign->positions.size())
          throw DbError(fmt::format("failure '{}' position {} has no interval and is not a campaign position", name, k));
        n.span_m = campaign->positions[k].span_m;
      }
      f.positions.push_back(n);
    }
  }

  // the Cases with their outcomes' status
  {
    Statement st(db,
                 "SELECT c.case_key, c.cell_id, c.failure, c.position_index, o.status FROM run_case AS c "
                 "LEFT JOIN outcome AS o USING (case_key) WHERE c.campaign_id = ?1 ORDER BY c.rowid");
    st.bind(1, campaign_id);
    while (st.step()) {
      risk::RefineCase x;
      const auto cell = cell_index.find(st.column_int64(1));
      if (cell == cell_index.end()) throw DbError(fmt::format("run_case {}: no such cell", st.column_text(0)));
      x.cell = cell->second;
      const std::string failure = st.column_text(2);
      if (failure != "none") {
        const auto fi = failure_index.find(failure);
        if (fi == failure_index.end() || st.column_is_null(3))
          throw DbError(fmt::format("run_case {}: failure '{}' without a position of the campaign", st.column_text(0), failure));
        x.failure = fi->second;
        x.position = static_cast<int>(st.column_int64(3));
      }
      if (!st.column_is_null(4)) x.status = status_from_name(st.column_text(4));
      out.case_keys.push_back(st.column_text(0));
      t.cases.push_back(x);
    }
  }
  return out;
}

std::vector<EnvironmentCellRow> cell_rows(const risk::RefineTable& t) {
  std::vector<EnvironmentCellRow> rows;
  for (const risk::RefineCell& c : t.cells) rows.push_back(to_row(c));
  return rows;
}

std::vector<FailurePositionRow> position_rows(const risk::RefineTable& t) {
  std::vector<FailurePositionRow> rows;
  for (const risk::RefineFailure& f : t.failures)
    for (std::size_t k = 0; k < f.positions.size(); ++k) rows.push_back(to_row(f.type, static_cast<int>(k), f.positions[k]));
  return rows;
}

std::vector<std::int64_t> insert_round_proposal(Database& db, std::int64_t campaign_id, int round,
                                                const risk::RefineTable& t, const risk::Proposal& p,
                                                const std::vector<std::string>& keys) {
  if (keys.size() != p.cases.size())
    throw DbError(fmt::format("{} keys for {} proposed cases", keys.size(), p.cases.size()));
  Transaction tx(db);
  std::vector<EnvironmentCellRow> cells;
  for (const risk::RefineCell& c : p.cells) {
    EnvironmentCellRow r = to_row(c);
    r.parent_cell_id = t.cells.at(static_cast<std::size_t>(c.parent)).cell_id;
    cells.push_back(r);
  }
  const std::vector<std::int64_t> ids = insert_cells(db, campaign_id, cells);

  std::vector<FailurePositionRow> positions;
  std::vector<std::size_t> next(t.failures.size());
  for (std::size_t f = 0; f < t.failures.size(); ++f) next[f] = t.failures[f].positions.size();
  std::vector<std::vector<const risk::PositionNode*>> added(t.failures.size());
  for (const risk::Proposal::NewPosition& n : p.positions) {
    const auto f = static_cast<std::size_t>(n.failure);
    positions.push_back(to_row(t.failures[f].type, static_cast<int>(next[f]++), n.node));
    added[f].push_back(&n.node);
  }
  insert_failure_positions(db, campaign_id, positions);

  std::vector<RunCaseRow> cases;
  for (std::size_t i = 0; i < p.cases.size(); ++i) {
    const risk::RefineCase& x = p.cases[i];
    RunCaseRow r;
    r.case_key = keys[i];
    const auto cell = static_cast<std::size_t>(x.cell);
    r.cell_id = cell < t.cells.size() ? t.cells[cell].cell_id : ids.at(cell - t.cells.size());
    r.round = round;
    if (x.failure >= 0) {
      const risk::RefineFailure& f = t.failures[static_cast<std::size_t>(x.failure)];
      const auto k = static_cast<std::size_t>(x.position);
      r.failure = f.type;
      r.position_index = x.position;
      r.at_distance_m = k < f.positions.size() ? f.positions[k].at_distance_m
                                               : added[static_cast<std::size_t>(x.failure)].at(k - f.positions.size())->at_distance_m;
    }
    cases.push_back(r);
  }
  insert_run_cases(db, campaign_id, cases);
  RoundRow row;
  row.round = round;
  row.cases_added = static_cast<std::int64_t>(p.cases.size());
  insert_round(db, campaign_id, row);
  tx.commit();
  return ids;
}

std::vector<risk::RoundRecord> read_rounds(Database& db, std::int64_t campaign_id) {
  Statement st(db,
               "SELECT round, cases_added, probability_per_approach, unassessed_probability, stop_rule FROM round "
               "WHERE campaign_id = ?1 ORDER BY round");
  st.bind(1, campaign_id);
  std::vector<risk::RoundRecord> rounds;
  while (st.step()) {
    risk::RoundRecord r;
    r.round = static_cast<int>(st.column_int64(0));
    r.cases_added = st.column_int64(1);
    r.probability_per_approach = st.column_optional_double(2);
    r.unassessed_probability = st.column_optional_double(3);
    r.stop_rule = optional_text(st, 4);
    rounds.push_back(r);
  }
  risk::fill_relative_changes(rounds);
  return rounds;
}

}  // namespace offrisk::db
