// P by refinement round (docs/store.md §6): what each round added and the P it gave, as the
// store's `round` table holds it, for `offrisk query`, the report and `offrisk refine`.
// Computation only.
//
// The relative change of round r is |P_r − P_{r−1}| / P_r: 0 when both are 0, +∞ when only
// P_r is 0, and absent for round 1 or when either P is not known.
//
// Convergence (the stop rule of docs/store.md §6) asks the relative change to stay below the
// tolerance for `consecutive` refinement rounds in a row (2 by default): one bisection
// round can move P by nothing by chance (both children of every split cell keep their
// parent's outcome when the change lies in the outer quarters), and a single quiet round
// would then stop refinement far from the answer.
#pragma once
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace offrisk::risk {

/// One refinement round.
struct RoundRecord {
  int round = 1;                                   ///< 1: the coarse matrix
  std::int64_t cases_added = 0;                    ///< Cases the round added
  std::optional<double> probability_per_approach;  ///< P after the round [-]; nullopt: its runs are not all done
  std::optional<double> unassessed_probability;    ///< weight of its diverged / timed-out / missing runs [-]
  std::optional<double> relative_change;           ///< |ΔP| / P against the round before [-]
  std::optional<std::string> stop_rule;            ///< the rule that ended refinement here; nullopt: it went on
};

/// |current − previous| / current (see the file comment).
std::optional<double> relative_change(const std::optional<double>& previous, const std::optional<double>& current);

/// Fills every round's relative_change from the round before it (rounds in order).
void fill_relative_changes(std::vector<RoundRecord>& rounds);

/// Whether the last `consecutive` rounds (rounds in order, relative changes filled) are
/// refinement rounds (round >= 2) whose relative change is below tolerance.
bool converged(const std::vector<RoundRecord>& rounds, double tolerance, int consecutive = 2);

}  // namespace offrisk::risk
