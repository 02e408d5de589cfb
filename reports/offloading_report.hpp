// `offrisk query APPROACH.db DEPARTURE.db`: the risk of one offloading (risk/offloading.hpp)
// as text and as one JSON object. Pure formatting.
#pragma once
#include <string>

#include "risk/offloading.hpp"

namespace offrisk::reports {

/// Where each operation's numbers came from, for the labels.
struct OffloadingSources {
  std::string approach_store, departure_store;    ///< the paths as given
  std::string approach_campaign, departure_campaign;  ///< the campaigns' names
  double departures_per_year = 0.0;               ///< the departure campaign's approaches_per_year [1/year]
};

/// A table: P, per year and unassessed for the approach, the departure and the offloading.
std::string offloading_text(const risk::OffloadingRisk& r, const OffloadingSources& s);

/// {"approach": {...}, "departure": {...}, "offloading": {...}} with units in the keys.
std::string offloading_json(const risk::OffloadingRisk& r, const OffloadingSources& s);

}  // namespace offrisk::reports
