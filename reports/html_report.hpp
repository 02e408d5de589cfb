// The self-contained HTML report of a campaign (docs/store.md §7, `offrisk report`): one file
// that works offline, with its charts drawn in the browser by Vega-Lite from specs written
// here (the libraries inlined, reports/chart_libraries.hpp), and tables with units.
//
// Plain data in, one HTML string out: ReportData is filled by the caller (tools/cmd_report
// reads it from a store), render_html_report() formats it. No SQL, no files.
//
// The page. Sections in order: summary (P per approach and per year, a sampled campaign's
// Monte Carlo P with its interval beside the grid's, unassessed mass,
// reference term, counts), collision-velocity histogram (normal component and total speed,
// the source paper's Figure 13), plan view (facility outline and domain in the earth
// frame, tracks of the colliding and near-miss runs), time traces of the selected run
// (shaft speed and telegraph, rudder angle and order, tug forces and directions, hawser
// tension, distance to the facility: the source paper's Figures 12 and 15), contributions,
// sensitivity tornado (elasticities), impact-energy exceedance, P by refinement round, the
// Monte Carlo estimate of a sampled campaign (tables, and its normal-speed histogram with
// the 95 % interval of each bin as an error bar), the table of colliding and
// near-miss runs, the input files. Every chart is a <div
// class="chart" id="chart-..."> (kChartIds) that vega-embed fills with an <svg>.
//
// Safety. Every string from the inputs or the store goes through html_escape (text) or
// script_safe_json (chart specs inside <script>), see html_escape.hpp. The page
// (html_page.hpp) carries a Content-Security-Policy that allows no network request at
// all, so that it is seen to work offline, and its self-check: every uncaught error,
// console.error, console.warn and CSP violation is listed in <ul id="report-problems">,
// each chart's container gets data-rendered="true" once drawn, and <body> gets
// data-charts-done="true" when all are (tests/report_browser_test.sh reads these).
#pragma once
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "engine/approach.hpp"
#include "engine/failure.hpp"
#include "engine/geometry.hpp"
#include "reports/chart_libraries.hpp"
#include "risk/near_miss.hpp"
#include "risk/query.hpp"
#include "risk/sampled_query.hpp"

namespace offrisk::reports {

/// One input file of the campaign, as stored.
struct ReportInput {
  std::string path;          ///< as referenced
  std::string kind;          ///< "vessel", "facility", ...; empty when unknown
  std::string name;          ///< the file's `name`; empty when it has none
  std::string content_hash;  ///< hex digest of the stored text
};

/// One refinement round (table `round`).
struct ReportRound {
  int round = 1;
  std::int64_t cases_added = 0;
  std::optional<double> probability_per_approach;  ///< nullopt: not stored (see render)
  std::optional<std::string> stop_rule;
};

/// One run that ended in a collision or a near miss.
struct ReportRun {
  std::string case_key;
  engine::RunStatus status = engine::RunStatus::kCollision;  ///< kCollision or kNearMiss
  engine::FailureType failure = engine::FailureType::kNone;  ///< kNone: the reference run
  std::optional<double> at_distance_m;                       ///< failure position [m]
  double wind_speed_mps = 0.0, wind_from_deg = 0.0;          ///< coming FROM
  double hs_m = 0.0, waves_from_deg = 0.0;                   ///< coming FROM
  double current_speed_mps = 0.0, current_towards_deg = 0.0; ///< GOING TO
  double cell_probability = 0.0;                             ///< p_e [-]
  std::optional<double> failure_probability;                 ///< p_f [-]; nullopt: reference run
  std::optional<double> position_probability;                ///< p_k|f [-]; nullopt: none
  std::optional<double> failure_time_s;                      ///< [s]
  std::optional<engine::Impact> collision, near_miss;        ///< SI, point in n
  std::vector<engine::TraceSample> trace;                    ///< may be empty: no track drawn
};

/// Everything the report shows. Quantities in SI as the engine and the store keep them;
/// positions in the earth frame n (x north, y east) [m].
struct ReportData {
  std::string store;                  ///< the store's path, as given
  std::string campaign_name, engine_version, created_utc, input_hash;
  std::int64_t seed = 0;
  double approaches_per_year = 0.0;   ///< [1/year]
  std::string vessel_name, facility_name;
  std::string operation = "approach";  ///< what P is per: "approach" or "departure" (the stored scenario's kind)
  std::vector<ReportInput> inputs;
  risk::RiskResult result;            ///< risk::evaluate() of the store
  bool near_miss_counts = true;       ///< the rule result was computed with
  std::vector<ReportRound> rounds;    ///< by round
  engine::Polygon outline_n, domain_n;  ///< the facility placed in n [m]
  engine::Point connection_point_n{0.0, 0.0};
  std::vector<ReportRun> runs;        ///< every collision and near miss that enters P
  int selected_run = -1;              ///< index into runs of the run whose traces are drawn; -1: none
  /// A sampled campaign's Monte Carlo estimate and its grid's near misses three ways
  /// (docs/store.md §10): the section "Monte Carlo inside the cells", tables of every
  /// estimate with its standard error and 95 % interval (the histogram's bins that hold
  /// probability among them); nullopt: a grid campaign, no section.
  std::optional<risk::SampledResult> monte_carlo;
  std::optional<risk::NearMissResolution> near_misses;
};

/// The ids of the chart containers, in page order. The trace charts are left out of a
/// report with no selected run (the tug charts too when no tug pulls), and the exceedance
/// chart of one with no exceedance point.
inline constexpr std::array<const char*, 14> kChartIds{
    "chart-histogram",       "chart-plan",            "chart-plan-zoom",    "chart-trace-engine",
    "chart-trace-telegraph", "chart-trace-rudder",    "chart-trace-tug-force", "chart-trace-tug-direction",
    "chart-trace-hawser",    "chart-trace-distance",  "chart-contributions", "chart-tornado",
    "chart-exceedance",      "chart-rounds"};

/// The container of the Monte Carlo histogram with its error bars (a sampled campaign's page
/// only, in its section "Monte Carlo inside the cells").
inline constexpr const char* kMonteCarloHistogramId = "chart-monte-carlo-histogram";

/// The run whose traces the report shows by default: the collision with the greatest
/// impact energy, or, without collisions, the near miss with the greatest energy at its
/// entry of the domain; -1 when runs is empty. Ties go to the first.
int worst_run(const std::vector<ReportRun>& runs);

/// The probability per approach of the run's Case [-]: p_e p_f p_k|f for a failure run
/// (p_k|f = 1 without a position), p_e (1 − Σ p_f) for the reference run, with Σ p_f the
/// sum over result.sensitivities (one per failure type).
double run_weight(const ReportRun& run, const risk::RiskResult& result);

/// A short label: "engine at 1000 m; wind from 305°, waves from 305°, current to 125°".
std::string run_label(const ReportRun& run);

/// The report as one HTML document, the libraries inlined (script_safe_js). Deterministic:
/// the same data and libraries give the same text.
std::string render_html_report(const ReportData& data, const ChartLibraries& libraries);

}  // namespace offrisk::reports
