// The Monte Carlo estimate of a sampled campaign from its stored sampled Cases alone
// (docs/store.md §10): P per approach, the unassessed probability, each failure's
// contribution and each collision-velocity histogram bin, every one with its standard
// error and 95 % interval (risk/estimator.hpp). Computation only: db/ reads the Cases.
//
// Only whole replicates enter: the longest run of replicates 0, 1, … whose every Case has
// an outcome (a campaign stopped by `run --cov`, or interrupted, has Cases of the next
// replicate stored as well; they wait for it to be finished). The Case value y is the
// indicator I (collision; near miss too when near_miss_counts, as risk/query.hpp) times
// the restriction of the quantity: the Case's failure for a contribution, its speed's bin
// for a histogram (risk/query.hpp's bins of 0.1 m/s), `diverged`/`timeout` for the
// unassessed probability; importance sampling multiplies by the Case's likelihood ratio.
// When nothing is seen, the upper end is the rule of three over the strata the quantity
// can come from (a failure's contribution: that failure's strata; risk/estimator.hpp).
#pragma once
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "engine/approach.hpp"
#include "engine/failure.hpp"
#include "risk/estimator.hpp"
#include "risk/query.hpp"
#include "risk/sampling.hpp"

namespace offrisk::risk {

/// One stored sampled Case.
struct SampledRiskCase {
  std::int32_t replicate = 0, stratum = 0;
  std::int32_t failure = -1;       ///< index into SampledTable::failures; -1: reference run
  double stratum_weight = 0.0;     ///< W_s [-]
  double likelihood_ratio = 1.0;   ///< [-]
  engine::RunStatus status = engine::RunStatus::kTimeout;
  bool has_outcome = false;
  double normal_speed_mps = std::numeric_limits<double>::quiet_NaN();  ///< of a collision or near miss
  /// The atom it fell in, for what-ifs on cells and positions (reweight_sampled): its grid
  /// cell as an index into the grid RiskTable's cells, and its failure's campaign position
  /// interval (index into RiskFailure's positions); -1: not read, or the reference run.
  std::int32_t cell = -1, position = -1;
};

struct SampledTable {
  SamplingMethod method = SamplingMethod::kPlain;
  std::vector<engine::FailureType> failures;  ///< in the campaign's order
  /// p_f of each failure [-] (empty: unknown): a contribution can be no more than its
  /// failure's probability (the reference runs': 1 − Σ p_f), which caps its interval.
  std::vector<double> failure_probability;
  std::vector<SampledRiskCase> cases;
};

struct SampledContribution {
  std::string label;  ///< "engine", ..., "none" (the reference runs)
  Estimate estimate;
};

struct SampledBin {
  double lower_mps = 0.0, upper_mps = 0.0;
  Estimate estimate;
};

struct SampledResult {
  SamplingMethod method = SamplingMethod::kPlain;
  bool near_miss_counts = true;
  int replicates_complete = 0, replicates_stored = 0;  ///< whole replicates used; replicates with any Case
  std::int64_t cases = 0, cases_used = 0;              ///< sampled Cases stored; in the estimate
  Estimate probability;                                ///< P per approach (under near_miss_counts)
  /// P under either near-miss rule, side by side: collisions only, and collisions with the
  /// near misses (the source paper's rule); probability is one of them.
  Estimate collisions_only, with_near_misses;
  Estimate unassessed;                                 ///< the diverged and timed-out mass
  std::vector<SampledContribution> by_failure;         ///< the failures in order, then "none"
  std::vector<SampledBin> normal_speed_histogram;      ///< risk::kHistogramBins bins
};

/// The estimate of t (see the file comment). Pure.
SampledResult evaluate_sampled(const SampledTable& t, bool near_miss_counts = true);

/// What-if on the failure probabilities (docs/store.md §8), exactly: a stratum's weight
/// W_s = p_e p_f (reference: p_e (1 − Σ p_f)) and an importance-sampled Case's nominal
/// probability π scale by p_f' / p_f (reference: (1 − Σ p_f') / (1 − Σ p_f)), the samples
/// being the same; so every Case's stratum_weight (importance: likelihood_ratio) is scaled
/// by its failure's factor and t.failure_probability becomes p'. Returns false, and leaves
/// t as it was, when a factor has a zero denominator (a failure or the reference of
/// probability 0 has no weight to scale: its strata were sampled with W = 0 and their p_e
/// is not known from t) or p' has the wrong size.
bool reweight_failures(SampledTable& t, const std::vector<double>& probability);

/// What-if on any probability of the grid's tables (docs/store.md §8 and §10): `before` is
/// the grid's RiskTable as stored, `after` the same table with the overrides applied
/// (risk::apply_overrides, renormalisation included), so every --set path works. A Case of
/// cell e, failure f and position interval k has nominal probability density
/// p_e p_f p_k|f / |box| (reference: p_e (1 − Σ p_f) / |box|), and the within-atom law is
/// uniform under both tables (the boxes and intervals are unchanged), so the density ratio
/// of the new law to the old one is exactly
///     λ = (p'_e / p_e) (p'_f / p_f) (p'_k|f / p_k|f)     (reference: (1 − Σ p'_f)/(1 − Σ p_f))
/// and E'[I] = E[λ I] (a change of measure). Stratified designs: the cell and failure
/// factors are constant over a stratum, so W_s scales by them exactly (as reweight_failures);
/// the position factor varies within the stratum (its intervals share one stratum) and
/// multiplies the Case's likelihood_ratio, which every estimator multiplies y by: the
/// estimate stays unbiased and its standard error is that of the re-weighted values.
/// Importance sampling: λ multiplies L = π/q (π' = λ π). A factor 1 is applied as nothing, so
/// an override that changes nothing changes no bit. Needs every Case's cell (and, for a
/// position override, position) read (db::read_sampled_atoms): returns false, and leaves t
/// as it was, when one is missing where a factor is not 1, when a factor has a zero
/// denominator (a cell, failure, position or the reference run of probability 0 set
/// above 0: its samples carry no weight to scale), or when the tables do not match t.
bool reweight_sampled(SampledTable& t, const RiskTable& before, const RiskTable& after);

}  // namespace offrisk::risk
