// Near misses resolved; see near_miss.hpp.
#include "risk/near_miss.hpp"

#include <algorithm>
#include <limits>

namespace offrisk::risk {

NearMissResolution resolve_near_misses(double with_rule, double without_rule, const std::vector<NearMissAtom>& atoms) {
  NearMissResolution r;
  r.with_rule = with_rule;
  r.without_rule = without_rule;
  r.near_misses = static_cast<int>(atoms.size());
  std::vector<StratumSums> strata;
  for (const NearMissAtom& a : atoms) {
    if (a.samples <= 0) {
      r.unresolved_probability += a.weight;
      continue;
    }
    ++r.resolved_atoms;
    StratumSums s;
    s.weight = a.weight;
    s.n = a.samples;
    s.sum = s.sum_squares = static_cast<double>(a.collisions);  // y ∈ {0, 1}: Σy² = Σy
    s.max_value = a.collisions > 0 ? 1.0 : 0.0;
    strata.push_back(s);
  }
  const Estimate e = estimate_independent(strata);
  const double base = without_rule + r.unresolved_probability;
  r.resolved = e;
  r.resolved.mean = base + e.mean;
  r.resolved.lower95 = std::min(1.0, base + e.lower95);
  // no atom resolved: nothing sampled, the interval is the point
  r.resolved.upper95 = std::min(1.0, base + (strata.empty() ? 0.0 : e.upper95));
  return r;
}

double weight_under(const NearMissAtom& a, const RiskTable& t) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  if (a.cell < 0 || static_cast<std::size_t>(a.cell) >= t.cells.size() || a.failure < -1 ||
      a.failure >= static_cast<std::int32_t>(t.failures.size()))
    return nan;
  const double pe = t.cells[static_cast<std::size_t>(a.cell)].probability;
  // associated as leaf_case's SQL is (db/schema.cpp), so that the same probabilities give
  // the same weight to within the summation's rounding
  if (a.failure < 0) {
    double sum = 0.0;
    for (const RiskFailure& f : t.failures) sum += f.probability;
    return pe * (1.0 - sum);
  }
  const RiskFailure& f = t.failures[static_cast<std::size_t>(a.failure)];
  if (a.position < 0) return pe * f.probability;
  if (static_cast<std::size_t>(a.position) >= f.position_probability.size()) return nan;
  return pe * (f.probability * f.position_probability[static_cast<std::size_t>(a.position)]);
}

}  // namespace offrisk::risk
