// Near misses resolved (issue 15, docs/store.md §10): the source paper counts a grid run
// that entered the facility's domain as a collision ("variations in the environment or in
// the loading condition might result in a somewhat different path"); a sampled campaign
// measures instead how often its neighbourhood collides. Computation only.
//
// The neighbourhood of a grid Case is its atom: its cell with its failure at the position
// interval it stands for (risk/importance.hpp), whose sampled Cases are uniform over it
// under every design (the variables the campaign samples: the environment over the cell's
// box, the position over the interval, the delays). With w_a the grid Case's weight
// (leaf_case), n_a the sampled Cases of whole replicates in its atom and c_a their
// collisions,
//
//   P_resolved = P_collisions + Σ_{a near miss, n_a > 0} w_a c_a / n_a + Σ_{a near miss, n_a = 0} w_a,
//
// P_collisions the grid's P without the near-miss rule; a near miss with no sample is kept
// by the paper's rule and reported as unresolved. The error treats each atom's c_a / n_a
// as a binomial proportion, Var = Σ w_a² p̂_a (1 − p̂_a) / n_a (risk/estimator.hpp's
// stratified estimator with the atoms as strata, its 95 % interval, and its rule of three
// when no sample collided): exact for plain and importance sampling, conservative for Latin
// hypercube and Sobol' points, whose counts in an atom vary less (assumption).
#pragma once
#include <cstdint>
#include <vector>

#include "risk/estimator.hpp"
#include "risk/query.hpp"

namespace offrisk::risk {

/// One grid Case that ended in a near miss, with the sampled Cases of its atom.
struct NearMissAtom {
  double weight = 0.0;          ///< w_a [-]
  std::int64_t samples = 0;     ///< n_a, with an outcome, of whole replicates
  std::int64_t collisions = 0;  ///< c_a
  /// Its grid Case's cell, failure and position as indices into the grid RiskTable, for
  /// what-ifs (weight_under): cell -1 not read; failure -1 the reference run, -2 not one of
  /// the table's; position -1 none.
  std::int32_t cell = -1, failure = -1, position = -1;
};

/// w_a under the probabilities of t (a what-if: risk::apply_overrides): p_e p_f p_k|f, or
/// p_e (1 − Σ p_f) for a reference run, p_k|f = 1 without a position; the weight leaf_case
/// gives it with t's probabilities. NaN when a's indices are not in t (not read).
double weight_under(const NearMissAtom& a, const RiskTable& t);

struct NearMissResolution {
  double with_rule = 0.0;     ///< the grid's P, near misses counted (the paper's rule) [-]
  double without_rule = 0.0;  ///< the grid's P, collisions only [-]
  Estimate resolved;          ///< P_resolved with its interval
  int near_misses = 0, resolved_atoms = 0;  ///< grid near misses; those with samples
  double unresolved_probability = 0.0;      ///< Σ w_a of near misses without samples, kept by the rule [-]
};

/// P_resolved of the file comment, from the grid's two P and its near misses' atoms.
NearMissResolution resolve_near_misses(double with_rule, double without_rule, const std::vector<NearMissAtom>& atoms);

}  // namespace offrisk::risk
