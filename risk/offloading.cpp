// The risk of one offloading; see offloading.hpp.
#include "risk/offloading.hpp"

#include <algorithm>

namespace offrisk::risk {

OffloadingRisk combine_offloading(const RiskResult& a, const RiskResult& d) noexcept {
  OffloadingRisk r;
  r.approach_probability = a.probability_per_approach;
  r.departure_probability = d.probability_per_approach;
  r.approach_unassessed = a.unassessed_probability;
  r.departure_unassessed = d.unassessed_probability;
  // = 1 − (1 − P_a)(1 − P_d), written without the cancellation of 1 − (1 − small)
  r.probability_per_offloading =
      r.approach_probability + r.departure_probability - r.approach_probability * r.departure_probability;
  const double a_worst = std::min(1.0, r.approach_probability + r.approach_unassessed);
  const double d_worst = std::min(1.0, r.departure_probability + r.departure_unassessed);
  const double worst = a_worst + d_worst - a_worst * d_worst;
  r.unassessed_probability = std::max(0.0, worst - r.probability_per_offloading);
  r.offloadings_per_year = a.approaches_per_year;
  r.frequency_per_year = r.probability_per_offloading * r.offloadings_per_year;
  return r;
}

}  // namespace offrisk::risk
