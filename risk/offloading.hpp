// The risk of one offloading: the approach to the facility and the departure from it, two
// campaigns run into two stores (issue 12, item 4). A collision on either ends the
// offloading badly; the two operations' failures and environments are taken independent
// (assumption: the campaign files give no joint distribution), so
//   P_offloading = 1 − (1 − P_approach)(1 − P_departure).
// The unassessed mass of each operation is kept apart, never folded into P: an unassessed
// Case could be a collision or not, so the offloading's P could be higher by at most
// 1 − (1 − P_a − U_a)(1 − P_d − U_d) − P_offloading (reported as its unassessed mass).
// Computation only.
#pragma once
#include "risk/query.hpp"

namespace offrisk::risk {

struct OffloadingRisk {
  double approach_probability = 0.0;       ///< P per approach [-]
  double departure_probability = 0.0;      ///< P per departure [-]
  double approach_unassessed = 0.0;        ///< [-]
  double departure_unassessed = 0.0;       ///< [-]
  double probability_per_offloading = 0.0; ///< 1 − (1 − P_a)(1 − P_d), computed as P_a + P_d − P_a P_d [-]
  double unassessed_probability = 0.0;     ///< what P_offloading could still grow by [-]
  double offloadings_per_year = 0.0;       ///< the approach campaign's approaches_per_year [1/year]
  double frequency_per_year = 0.0;         ///< P_offloading × offloadings_per_year [1/year]
};

/// The offloading risk of an approach result and a departure result (each from its store).
OffloadingRisk combine_offloading(const RiskResult& approach, const RiskResult& departure) noexcept;

}  // namespace offrisk::risk
