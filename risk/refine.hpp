// Refinement rounds (docs/store.md §6): more Cases only where the outcome changes between
// neighbours, with probability bookkeeping that stays exact. Computation only: the table
// arrives in memory (db/ reads it from a store, a test builds it by hand).
//
// The model. A cell stands for a box of the environment: along each of six axes (wind
// FROM, waves FROM, current TOWARDS directions [deg], circular; wind speed [m/s], Hs [m],
// current speed [m/s], linear) it spans an interval and carries the point that is run. A
// failure position stands for an interval of distance to go [m] and carries the distance
// that is run. Within a box and within a position interval the climate's distribution is
// taken as uniform: the campaign file gives one probability per sector and per position
// and says nothing finer, so that is all the climate says.
//
// Round 1 (initial_table) is the campaign's grid. A direction sector spans half the gap
// to each neighbouring sector, going clockwise round the circle from the far end of the
// widest gap (the side no sector faces); an end sector is mirrored (half of its one gap
// outwards), but the two ends never reach past each other: on a full circle of equal
// sectors they meet, and the component wraps.
// Magnitudes listed for the same direction are bins of one axis the same way (clipped at
// 0); a single direction or a single magnitude is a point, never split. Positions of a
// failure likewise, clipped to [0, the scenario's start distance] (a departure: [0, its
// depart distance]).
// A campaign in the joint form ([[climate.cell]]) gives one probability per whole
// environment and nothing about the climate between its cells, so each of its cells is a
// point on every axis: its cells are never bisected, only its failure positions are.
//
// A round (propose):
//   - Two leaf cells are neighbours along an axis when their intervals abut on it
//     (modulo 360 deg for a direction) and overlap on every other axis. They differ when
//     the reference runs differ, or for some failure the outcome indicators differ on a
//     common position interval (where one cell resolved an interval into finer positions
//     with mixed outcomes and the other did not, that is resolution, not a difference).
//     Both cells of a differing pair are bisected along that axis (one axis per cell and
//     round: the one whose differences weigh most among those where the children would be
//     no narrower than RefineOptions::min_width; a cell at that width along every axis
//     it differs on is at its resolution, and left); children sit at ± a quarter of the
//     parent's width and take half of its probability each (uniform within the box).
//   - Within a leaf cell, two adjacent positions of one failure with different
//     indicators are both bisected (unless the children would be narrower than
//     RefineOptions::min_position_interval): children at ± a quarter of the position's width with
//     half of its p_k|f each. Position nodes are global per failure (a tree whose roots
//     are the campaign's positions); which of them a cell runs is its *cut*: the nodes it
//     has Cases at that no finer node of the same cell supersedes. A cell's children
//     inherit its cut (after this round's position splits in it).
//   - A split's priority is the probability it can move: p_e × the differing classes'
//     probability for a cell, p_e p_f p_k|f for a position. Splits whose priorities add up
//     to no more than RefineOptions::negligible_probability are left out, smallest first
//     (offrisk refine sets it to a tenth of the tolerance times P: deep position splits of
//     a rare failure in a narrow sector then stop costing runs that cannot move P); with a
//     budget, the rest are taken by priority until it is spent.
// Exactness: children probabilities are exact halves (a power of two), so after any
// number of rounds the leaf cells' p_e sum to what round 1 summed to, and per leaf cell
// and failure the cut's p_k|f sum to 1, bit for bit up to the order of summation.
//
// The indicator of a Case: collision; near miss too when near_miss_counts; `diverged`,
// `timeout` or no outcome yet: unknown, never compared.
#pragma once
#include <array>
#include <cstdint>
#include <optional>
#include <vector>

#include "engine/approach.hpp"
#include "risk/matrix.hpp"
#include "scenarios/campaign_file.hpp"

namespace offrisk::risk {

/// The six axes of a cell. Directions (the first three) are circular, in degrees.
enum class Axis : int { kWindFrom = 0, kWavesFrom, kCurrentTowards, kWindSpeed, kWaveHeight, kCurrentSpeed };
constexpr int kAxes = 6;

/// The name of an axis as the store writes it ("wind_from", "waves_from",
/// "current_towards", "wind_speed", "hs", "current_speed").
const char* axis_name(Axis a) noexcept;

/// A closed interval of one axis, in the axis's unit; a point when lower == upper.
struct Span {
  double lower = 0.0, upper = 0.0;
  double width() const noexcept { return upper - lower; }
};

/// One environment cell of the refinement tree.
struct RefineCell {
  std::int64_t cell_id = 0;  ///< as stored; 0 for a proposed cell not stored yet
  int parent = -1;           ///< index into RefineTable::cells; -1: a cell of round 1
  int round = 1;             ///< the round that added it
  std::optional<Axis> split_axis;  ///< the axis its parent was bisected along; nullopt in round 1
  int wind_sector = 0, wave_sector = 0, current_sector = 0;  ///< of its round-1 ancestor
  /// The point run: wind_from_deg, waves_from_deg, current_towards_deg, wind_speed_mps,
  /// hs_m, current_speed_mps (indexed by Axis).
  std::array<double, kAxes> value{};
  std::array<Span, kAxes> span{};  ///< the box it stands for, containing value
  double tp_s = 0.0;               ///< peak period [s]: the parent's (the climate ties Tp to no axis)
  double probability = 0.0;        ///< p_e [-]
  bool leaf = true;                ///< false: bisected; its Cases do not enter P
};

/// One node of a failure's position tree.
struct PositionNode {
  int parent = -1;             ///< index into the failure's positions; -1: a campaign position
  int round = 1;               ///< the round that added it
  double at_distance_m = 0.0;  ///< the distance to go at which the failure happens [m]
  Span span_m;                 ///< the interval it stands for [m]
  double probability = 0.0;    ///< p_k|f [-]: a campaign position's, or half its parent's
};

/// One failure type with its position tree (index in positions = position_index).
struct RefineFailure {
  engine::FailureType type = engine::FailureType::kNone;
  double probability = 0.0;  ///< p_f per approach [-]
  std::vector<PositionNode> positions;
};

/// One Case: where it runs and what came of it.
struct RefineCase {
  int cell = 0;        ///< index into RefineTable::cells
  int failure = -1;    ///< index into RefineTable::failures; -1: the reference run
  int position = -1;   ///< index into that failure's positions; -1: the reference run
  std::optional<engine::RunStatus> status;  ///< nullopt: not run yet
};

struct RefineTable {
  std::vector<RefineCell> cells;
  std::vector<RefineFailure> failures;
  std::vector<RefineCase> cases;
};

struct RefineOptions {
  int round = 2;                          ///< the round the proposal adds, >= 2
  bool near_miss_counts = true;           ///< a near miss counts as a collision
  std::optional<std::int64_t> max_cases;  ///< budget of new Cases; nullopt: no limit
  /// Splits whose priorities (the probability each can move) add up to no more than this
  /// are left out, smallest first [-]: together they cannot move P by more. 0: none.
  double negligible_probability = 0.0;
  int max_depth = 16;                     ///< a cell or position this many splits deep is not split again
  /// A cell is not bisected along an axis where its children would be narrower than this,
  /// in the axis's unit (indexed by Axis); 0: no limit. offrisk refine takes the campaign's
  /// [refinement] (scenarios/campaign_file.hpp RefinementLimits).
  std::array<double, kAxes> min_width{};
  double min_position_interval = 0.0;     ///< ... nor a position into intervals narrower than this [m]; 0: no limit
};

/// What a round adds: new cells (their parent an index into the table's cells), new
/// position nodes, and their Cases (cell indices count the table's cells, then the new
/// ones; position indices count the failure's positions, then its new ones).
struct Proposal {
  std::vector<RefineCell> cells;
  struct NewPosition {
    int failure = 0;
    PositionNode node;
  };
  std::vector<NewPosition> positions;  ///< appended per failure in this order
  std::vector<RefineCase> cases;
  int cells_split = 0;                 ///< cells bisected
  int positions_split = 0;             ///< (cell, failure, position) bisections
  int splits_skipped = 0;              ///< splits found but left out by the budget or max_depth
  int splits_at_resolution = 0;        ///< differences left unsplit: the cell or position is at its minimum width
  int splits_neglected = 0;            ///< splits left out as negligible (RefineOptions::negligible_probability)
  double neglected_probability = 0.0;  ///< the sum of their priorities [-]
};

/// Round 1 of a campaign: the cells of m (in order) with their boxes, the failures with
/// their positions, and the Cases of m (in order, not run).
RefineTable initial_table(const scenarios::Campaign& c, const Matrix& m);

/// The splits of the next round and the Cases they add (empty when no neighbours differ).
/// Deterministic: the same table and options give the same proposal.
Proposal propose(const RefineTable& t, const RefineOptions& o);

/// Appends a proposal to t: its cells, positions and Cases (not run), and marks the
/// bisected cells as no longer leaves.
void apply(RefineTable& t, const Proposal& p);

/// The indices of the Cases that enter P: in leaf cells, at the positions of the cell's cut.
std::vector<std::size_t> leaf_cases(const RefineTable& t);

/// The weight of a Case: p_e (1 − Σ_f p_f) for the reference run, p_e p_f p_k|f otherwise.
double case_weight(const RefineTable& t, const RefineCase& rc);

/// The indicator of a status (see the file comment); nullopt: unknown.
std::optional<bool> indicator(const std::optional<engine::RunStatus>& s, bool near_miss_counts);

/// The engine environment of a cell: a round-1 cell's is round_one.cells at its sector
/// indices (as expand_matrix() made it, so stored keys stay valid); a refined cell's is the
/// campaign's base environment with its point (degrees converted once, here).
engine::Environment cell_environment(const scenarios::Campaign& c, const Matrix& round_one, const RefineCell& cell);

/// The matrix of every Case of t, runnable by run_cases(): one EnvironmentCell per cell,
/// one RunCase per Case (same order), keys by case_key() under this program's
/// kEngineModelVersion.
Matrix runnable_matrix(const scenarios::Campaign& c, const Matrix& round_one, const RefineTable& t);

/// The number of Cases of a uniform grid as fine as the finest leaf of t: every round-1
/// cell split along each axis as often as the deepest leaf was split along it, and per
/// failure every campaign position split as often as the deepest position in use; with
/// (1 reference + the positions of every failure) Cases per grid cell.
double uniform_grid_cases(const RefineTable& t);

}  // namespace offrisk::risk
