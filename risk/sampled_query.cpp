// The Monte Carlo estimate from stored Cases; see sampled_query.hpp.
#include "risk/sampled_query.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "engine/failure.hpp"
#include "risk/query.hpp"

namespace offrisk::risk {
namespace {

bool counted(const SampledRiskCase& c, bool near_miss_counts) {
  return c.has_outcome && (c.status == engine::RunStatus::kCollision ||
                           (near_miss_counts && c.status == engine::RunStatus::kNearMiss));
}

// risk/query.cpp's bin of v: k/10 <= v < (k+1)/10 with the edges as reported, v·10
// corrected where it rounds across an edge
int histogram_bin(double v) {
  if (!(v > 0.0)) return 0;
  const double scaled = std::floor(v * 10.0);
  if (scaled >= kHistogramBins) return kHistogramBins - 1;
  auto k = static_cast<int>(scaled);
  if (v < k / 10.0) --k;
  else if (k + 1 < kHistogramBins && v >= (k + 1) / 10.0) ++k;
  return k;
}

// the estimate of the quantity y over the used Cases, by the method's estimator. y is 0
// outside `scope` by construction (another failure's Cases for a contribution): strata
// out of scope are left out, which changes no mean and no variance but keeps them out of
// the zero-event bound (the rule of three of a failure seen nowhere is its own strata's)
template <class Y, class Scope>
Estimate estimate_of(const SampledTable& t, const std::vector<const SampledRiskCase*>& used, int replicates,
                     int strata, const Y& y, const Scope& scope) {
  if (t.method == SamplingMethod::kImportance) {
    // every draw counts in n: the atom was drawn from the whole space. The zero-event
    // bound takes the largest ratio of all draws, not of the scope's: the unflagged atoms'
    // ratios π/(α d) are known only where one was drawn, and the largest seen stands for
    // them (assumption); a contribution's bound is capped by its p_f below
    StratumSums s;
    s.weight = 1.0;
    double max_ratio = 0.0;
    for (const SampledRiskCase* c : used) {
      s.add(y(*c) * c->likelihood_ratio);
      max_ratio = std::max(max_ratio, c->likelihood_ratio);
    }
    (void)scope;
    return estimate_independent({s}, max_ratio);
  }
  const auto S = static_cast<std::size_t>(strata);
  // y times the Case's likelihood ratio: 1 as sampled (so nothing changes, bit for bit),
  // the position factor of a what-if (reweight_sampled); the zero-event bound takes the
  // largest ratio in scope, as importance sampling's does
  double max_ratio = 1.0;
  if (t.method == SamplingMethod::kPlain) {
    std::vector<StratumSums> s(S);
    for (const SampledRiskCase* c : used) {
      if (!scope(*c)) continue;
      StratumSums& x = s[static_cast<std::size_t>(c->stratum)];
      x.weight = c->stratum_weight;
      x.add(y(*c) * c->likelihood_ratio);
      max_ratio = std::max(max_ratio, c->likelihood_ratio);
    }
    return estimate_independent(s, max_ratio);
  }
  // replicates: per replicate, Σ_s W_s ȳ_{s,r}
  std::vector<double> sum(static_cast<std::size_t>(replicates) * S, 0.0), weight(S, 0.0);
  std::vector<std::int64_t> n(sum.size(), 0), n_stratum(S, 0);
  for (const SampledRiskCase* c : used) {
    if (!scope(*c)) continue;
    const std::size_t k = static_cast<std::size_t>(c->replicate) * S + static_cast<std::size_t>(c->stratum);
    sum[k] += y(*c) * c->likelihood_ratio;
    max_ratio = std::max(max_ratio, c->likelihood_ratio);
    ++n[k];
    ++n_stratum[static_cast<std::size_t>(c->stratum)];
    weight[static_cast<std::size_t>(c->stratum)] = c->stratum_weight;
  }
  std::vector<double> means(static_cast<std::size_t>(replicates), 0.0);
  for (std::size_t r = 0; r < means.size(); ++r)
    for (std::size_t s = 0; s < S; ++s)
      if (n[r * S + s] > 0) means[r] += weight[s] * sum[r * S + s] / static_cast<double>(n[r * S + s]);
  double zero_bound = 0.0;
  for (std::size_t s = 0; s < S; ++s)
    if (n_stratum[s] > 0) zero_bound += weight[s] * 3.0 / static_cast<double>(n_stratum[s]) * max_ratio;
  return estimate_replicates(means, static_cast<std::int64_t>(used.size()), zero_bound);
}

}  // namespace

SampledResult evaluate_sampled(const SampledTable& t, bool near_miss_counts) {
  SampledResult out;
  out.method = t.method;
  out.near_miss_counts = near_miss_counts;
  out.cases = static_cast<std::int64_t>(t.cases.size());
  int replicates = 0, strata = 0;
  for (const SampledRiskCase& c : t.cases) {
    replicates = std::max(replicates, c.replicate + 1);
    strata = std::max(strata, c.stratum + 1);
  }
  out.replicates_stored = replicates;
  // the whole replicates: 0 .. k-1 with every Case done
  std::vector<char> incomplete(static_cast<std::size_t>(replicates), 0);
  for (const SampledRiskCase& c : t.cases)
    if (!c.has_outcome) incomplete[static_cast<std::size_t>(c.replicate)] = 1;
  int k = 0;
  while (k < replicates && !incomplete[static_cast<std::size_t>(k)]) ++k;
  out.replicates_complete = k;
  std::vector<const SampledRiskCase*> used;
  for (const SampledRiskCase& c : t.cases)
    if (c.replicate < k) used.push_back(&c);
  out.cases_used = static_cast<std::int64_t>(used.size());

  const auto all = [](const SampledRiskCase&) { return true; };
  out.collisions_only = estimate_of(
      t, used, k, strata, [&](const SampledRiskCase& c) { return counted(c, false) ? 1.0 : 0.0; }, all);
  out.with_near_misses = estimate_of(
      t, used, k, strata, [&](const SampledRiskCase& c) { return counted(c, true) ? 1.0 : 0.0; }, all);
  out.probability = near_miss_counts ? out.with_near_misses : out.collisions_only;
  out.unassessed = estimate_of(
      t, used, k, strata,
      [](const SampledRiskCase& c) {
        return c.status == engine::RunStatus::kDiverged || c.status == engine::RunStatus::kTimeout ? 1.0 : 0.0;
      },
      all);
  for (std::size_t f = 0; f <= t.failures.size(); ++f) {
    const int index = f < t.failures.size() ? static_cast<int>(f) : -1;  // the failures, then "none"
    SampledContribution x;
    x.label = index >= 0 ? engine::failure_name(t.failures[f]) : "none";
    x.estimate = estimate_of(
        t, used, k, strata,
        [&](const SampledRiskCase& c) { return c.failure == index && counted(c, near_miss_counts) ? 1.0 : 0.0; },
        [&](const SampledRiskCase& c) { return c.failure == index; });
    if (t.failure_probability.size() == t.failures.size()) {
      double cap = 1.0;
      for (const double p : t.failure_probability) cap -= p;
      if (index >= 0) cap = t.failure_probability[f];
      x.estimate.upper95 = std::min(x.estimate.upper95, std::max(cap, x.estimate.mean));
    }
    out.by_failure.push_back(x);
  }
  for (int b = 0; b < kHistogramBins; ++b) {
    SampledBin bin;
    bin.lower_mps = b / 10.0;
    bin.upper_mps = (b + 1) / 10.0;
    bin.estimate = estimate_of(t, used, k, strata, [&](const SampledRiskCase& c) {
      if (!counted(c, near_miss_counts) || std::isnan(c.normal_speed_mps)) return 0.0;
      return histogram_bin(c.normal_speed_mps) == b ? 1.0 : 0.0;
    }, all);
    out.normal_speed_histogram.push_back(bin);
  }
  return out;
}

bool reweight_failures(SampledTable& t, const std::vector<double>& probability) {
  if (probability.size() != t.failures.size() || t.failure_probability.size() != t.failures.size()) return false;
  double old_none = 1.0, new_none = 1.0;
  for (std::size_t f = 0; f < probability.size(); ++f) {
    old_none -= t.failure_probability[f];
    new_none -= probability[f];
  }
  std::vector<double> factor;  // the failures in order, then the reference runs
  for (std::size_t f = 0; f < probability.size(); ++f) {
    if (t.failure_probability[f] == probability[f]) {
      factor.push_back(1.0);
      continue;
    }
    if (!(t.failure_probability[f] > 0.0)) return false;
    factor.push_back(probability[f] / t.failure_probability[f]);
  }
  if (old_none == new_none) {
    factor.push_back(1.0);
  } else {
    if (!(old_none > 0.0)) return false;
    factor.push_back(new_none / old_none);
  }
  for (SampledRiskCase& c : t.cases) {
    const double k = factor[c.failure >= 0 ? static_cast<std::size_t>(c.failure) : probability.size()];
    if (t.method == SamplingMethod::kImportance) c.likelihood_ratio *= k;
    else c.stratum_weight *= k;
  }
  t.failure_probability = probability;
  return true;
}

namespace {

// new / old, 1 when equal (so an untouched probability changes no bit); NaN when old is 0
// and new is not: nothing was sampled with a weight to scale
double factor(double after, double before) {
  if (after == before) return 1.0;
  return before > 0.0 ? after / before : std::numeric_limits<double>::quiet_NaN();
}

}  // namespace

bool reweight_sampled(SampledTable& t, const RiskTable& before, const RiskTable& after) {
  if (before.cells.size() != after.cells.size() || before.failures.size() != after.failures.size()) return false;
  // the grid failure of each of t's failures, by type
  std::vector<std::size_t> grid_failure;
  for (const engine::FailureType f : t.failures) {
    std::size_t g = 0;
    while (g < before.failures.size() && before.failures[g].type != f) ++g;
    if (g == before.failures.size() || after.failures[g].type != f ||
        before.failures[g].position_probability.size() != after.failures[g].position_probability.size())
      return false;
    grid_failure.push_back(g);
  }
  double old_none = 1.0, new_none = 1.0;
  for (std::size_t g = 0; g < before.failures.size(); ++g) {
    old_none -= before.failures[g].probability;
    new_none -= after.failures[g].probability;
  }
  const double none_factor = factor(new_none, old_none);
  // every Case's two factors first: t is changed only when all are defined
  std::vector<double> stratum_factor(t.cases.size()), position_factor(t.cases.size());
  for (std::size_t i = 0; i < t.cases.size(); ++i) {
    const SampledRiskCase& c = t.cases[i];
    double cell = 1.0, failure = none_factor, position = 1.0;
    if (c.cell >= 0 && static_cast<std::size_t>(c.cell) < before.cells.size()) {
      cell = factor(after.cells[static_cast<std::size_t>(c.cell)].probability,
                    before.cells[static_cast<std::size_t>(c.cell)].probability);
    } else {
      for (std::size_t e = 0; e < before.cells.size(); ++e)
        if (before.cells[e].probability != after.cells[e].probability) return false;  // a cell changed: c's is needed
    }
    if (c.failure >= 0) {
      if (static_cast<std::size_t>(c.failure) >= grid_failure.size()) return false;
      const RiskFailure& b = before.failures[grid_failure[static_cast<std::size_t>(c.failure)]];
      const RiskFailure& a = after.failures[grid_failure[static_cast<std::size_t>(c.failure)]];
      failure = factor(a.probability, b.probability);
      if (c.position >= 0 && static_cast<std::size_t>(c.position) < b.position_probability.size()) {
        position = factor(a.position_probability[static_cast<std::size_t>(c.position)],
                          b.position_probability[static_cast<std::size_t>(c.position)]);
      } else if (a.position_probability != b.position_probability) {
        return false;  // a position changed: c's is needed
      }
    }
    if (std::isnan(cell) || std::isnan(failure) || std::isnan(position)) return false;
    stratum_factor[i] = cell * failure;
    position_factor[i] = position;
  }
  for (std::size_t i = 0; i < t.cases.size(); ++i) {
    SampledRiskCase& c = t.cases[i];
    if (t.method == SamplingMethod::kImportance) {
      if (stratum_factor[i] != 1.0) c.likelihood_ratio *= stratum_factor[i];
    } else if (stratum_factor[i] != 1.0) {
      c.stratum_weight *= stratum_factor[i];
    }
    if (position_factor[i] != 1.0) c.likelihood_ratio *= position_factor[i];
  }
  if (t.failure_probability.size() == t.failures.size())
    for (std::size_t f = 0; f < t.failures.size(); ++f) t.failure_probability[f] = after.failures[grid_failure[f]].probability;
  return true;
}

}  // namespace offrisk::risk
