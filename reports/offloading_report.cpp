// The offloading query's text and JSON; see offloading_report.hpp.
#include "reports/offloading_report.hpp"

#include <fmt/format.h>

#include "reports/json.hpp"

namespace offrisk::reports {

std::string offloading_text(const risk::OffloadingRisk& r, const OffloadingSources& s) {
  std::string out = "P per offloading = 1 - (1 - P_approach)(1 - P_departure)\n";
  out += fmt::format("{:<11} {:<13} {:<13} {:<13} {}\n", "operation", "P", "per year", "unassessed", "store (campaign)");
  out += fmt::format("{:<11} {:<13.6e} {:<13.6e} {:<13.6e} {} ({})\n", "approach", r.approach_probability,
                     r.approach_probability * r.offloadings_per_year, r.approach_unassessed, s.approach_store,
                     s.approach_campaign);
  out += fmt::format("{:<11} {:<13.6e} {:<13.6e} {:<13.6e} {} ({})\n", "departure", r.departure_probability,
                     r.departure_probability * s.departures_per_year, r.departure_unassessed, s.departure_store,
                     s.departure_campaign);
  out += fmt::format("{:<11} {:<13.6e} {:<13.6e} {:.6e}\n", "offloading", r.probability_per_offloading,
                     r.frequency_per_year, r.unassessed_probability);
  out += fmt::format("offloadings per year: {:g} (the approach campaign's approaches_per_year)\n", r.offloadings_per_year);
  if (s.departures_per_year != r.offloadings_per_year)
    out += fmt::format("note: the departure campaign says {:g} a year; the offloading counts the approaches\n",
                       s.departures_per_year);
  out += "unassessed (offloading): what P per offloading could still grow by if every unassessed Case collided\n";
  return out;
}

std::string offloading_json(const risk::OffloadingRisk& r, const OffloadingSources& s) {
  JsonObject a, d, o, j;
  a.add("store", s.approach_store).add("campaign", s.approach_campaign)
      .add("probability_per_approach", r.approach_probability)
      .add("frequency_per_year", r.approach_probability * r.offloadings_per_year)
      .add("unassessed_probability", r.approach_unassessed);
  d.add("store", s.departure_store).add("campaign", s.departure_campaign)
      .add("probability_per_departure", r.departure_probability)
      .add("frequency_per_year", r.departure_probability * s.departures_per_year)
      .add("departures_per_year", s.departures_per_year)
      .add("unassessed_probability", r.departure_unassessed);
  o.add("probability_per_offloading", r.probability_per_offloading).add("frequency_per_year", r.frequency_per_year)
      .add("offloadings_per_year", r.offloadings_per_year).add("unassessed_probability", r.unassessed_probability);
  j.add_raw("approach", a.str()).add_raw("departure", d.str()).add_raw("offloading", o.str());
  return j.str();
}

}  // namespace offrisk::reports
