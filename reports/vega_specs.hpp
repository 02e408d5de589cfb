// The Vega-Lite specs of the HTML report's charts (html_report.hpp), one function per
// chart. Each returns a complete spec as JSON text with its data inline ("datasets"), in
// display units named in every field and axis title (m, s, m/s, kN, deg, rpm, MJ; SI
// converted here, once). The JSON is plain: html_report makes it script-safe.
//
// The plan views draw the earth frame as a map: east to the right, north up, with the
// same number of pixels per metre on both axes (the scale domains and the chart's size are
// chosen together), so that the facility and the tracks keep their shapes.
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "reports/compare_report.hpp"
#include "reports/html_report.hpp"

namespace offrisk::reports {

/// A chart: the id of its container and its spec.
struct ChartSpec {
  std::string id;
  std::string json;
};

/// Collision-velocity histograms, normal component and total speed, one row each.
ChartSpec histogram_chart(const risk::RiskResult& r);

/// The Monte Carlo estimate of the normal-speed histogram of a sampled campaign (docs/store.md
/// §10): a bar per bin with P̂ > 0 and its 95 % interval drawn as an error bar over it
/// (bins where nothing was seen have only a rule-of-three upper bound, left to the table).
/// Its container is kMonteCarloHistogramId.
ChartSpec monte_carlo_histogram_chart(const risk::SampledResult& m);

/// Plan view of the facility, its domain and the tracks of d.runs. zoom: only the
/// surroundings of the domain (tracks clipped), else the extent of all tracks.
ChartSpec plan_chart(const ReportData& d, bool zoom);

/// The time traces of one run (engine, telegraph, rudder, tug forces and directions,
/// hawser tension, distance to the facility), one chart each; empty without a trace.
/// Tug slots whose force and direction stay zero throughout are left out.
std::vector<ChartSpec> trace_charts(const ReportRun& run, const std::string& vessel_name);

/// Contributions to P by failure type, position and climate sector (shares of P).
ChartSpec contributions_chart(const risk::RiskResult& r);

/// Sensitivity tornado: the elasticity of P to each failure probability, largest first.
ChartSpec tornado_chart(const risk::RiskResult& r);

/// Impact-energy exceedance P(E >= e); nullopt when there is no point to draw.
std::optional<ChartSpec> exceedance_chart(const risk::RiskResult& r);

/// P by refinement round; a round without a stored P takes r's P when it is the last one
/// (the P of the store as it is now) and is left out otherwise.
ChartSpec rounds_chart(const std::vector<ReportRound>& rounds, const risk::RiskResult& r);

// The charts of the compare report (compare_report.hpp), in vega_compare.cpp: one colour
// per store, in store order, the same in every chart.

/// P per store, bars on a log scale; nullopt when no store has P > 0 (nothing to draw).
std::optional<ChartSpec> compare_probability_chart(const std::vector<CompareStore>& stores);

/// The contributions to P by failure type, a bar per store within each failure type, on a
/// log scale (contributions of 0 and missing failure types left out); nullopt when none is
/// left.
std::optional<ChartSpec> compare_contributions_chart(const std::vector<CompareStore>& stores);

/// The collision-velocity histograms of every store overlaid (translucent bars outlined in
/// the store's colour; empty bins left out), normal component and total speed one row each.
ChartSpec compare_histogram_chart(const std::vector<CompareStore>& stores);

}  // namespace offrisk::reports
