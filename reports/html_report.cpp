// The HTML report; see html_report.hpp. The sections with their tables and chart
// containers are written here, top to bottom, into the page of html_page.hpp (head,
// libraries, specs and the script that draws them).
#include "reports/html_report.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include <fmt/format.h>

#include "engine/geometry.hpp"
#include "reports/html_escape.hpp"
#include "reports/html_page.hpp"
#include "reports/vega_specs.hpp"

namespace offrisk::reports {
namespace {

using html::chart_div;
using html::num;
using html::opt_num;
using html::table;

// "approaches", "departures"
std::string plural(const std::string& operation) { return operation == "approach" ? "approaches" : operation + "s"; }

std::string summary_section(const ReportData& d) {
  const risk::RiskResult& r = d.result;
  const auto count = [&](engine::RunStatus s) {
    return std::count_if(d.runs.begin(), d.runs.end(), [&](const ReportRun& x) { return x.status == s; });
  };
  std::vector<std::vector<std::string>> rows = {
      {d.monte_carlo ? "Collision probability P, grid" : "Collision probability P", "#" + num(r.probability_per_approach),
       "per " + d.operation + (d.monte_carlo ? ": the grid's one point per cell" : "")},
      {"Annual frequency", "#" + num(r.frequency_per_year), "per year (P × " + num(d.approaches_per_year) +
                                                                  " " + plural(d.operation) + " per year)"},
      {"Unassessed probability", "#" + num(r.unassessed_probability),
       "per " + d.operation + ": Cases that diverged, timed out or have not run; not in P"},
      {"Reference term", "#" + num(r.reference_probability), "per " + d.operation + ": runs without a failure"},
      {"Near misses", d.near_miss_counts ? "counted as collisions" : "not counted", "the source paper counts them"},
      {"Cases", "#" + fmt::format("{}", r.cases), fmt::format("{} counted, {} unassessed", r.cases_counted,
                                                             r.cases_unassessed)},
      {"Collisions, near misses", "#" + fmt::format("{}, {}", count(engine::RunStatus::kCollision),
                                                   count(engine::RunStatus::kNearMiss)),
       "runs of the cells that enter P (leaf cells)"},
  };
  if (d.monte_carlo) {  // a sampled campaign's headline number: its estimate with its interval (§10)
    const risk::Estimate& e = d.monte_carlo->probability;
    rows.insert(rows.begin() + 1,
                {"Collision probability P, Monte Carlo inside the cells", "#" + num(e.mean),
                 "per " + d.operation + ", 95 % interval " + num(e.lower95) + " – " + num(e.upper95) + " (" +
                     risk::method_name(d.monte_carlo->method) + " sampling, " + fmt::format("{}", e.samples) +
                     " runs; <a href=\"#monte-carlo\">below</a>)"});
  }
  std::string out = "<h2 id=\"summary\">Summary</h2>\n";
  out += table({"Quantity", "Value", "Unit, meaning"}, rows);
  out += table({"Campaign", "Vessel", "Facility", "Store", "Created (UTC)", "Engine version", "Seed", "Input hash"},
               {{html_escape(d.campaign_name), html_escape(d.vessel_name), html_escape(d.facility_name),
                 html_escape(d.store), html_escape(d.created_utc), html_escape(d.engine_version),
                 "#" + fmt::format("{}", d.seed), html_escape(d.input_hash)}});
  return out;
}

std::string histogram_section(const risk::RiskResult& r, const std::string& op) {
  std::string out = "<h2 id=\"histogram\">Collision velocity</h2>\n";
  out += "<p class=\"note\">Probability per " + op + " of the counted runs by the speed of the tanker's point of "
         "first contact (a near miss: of its first entry into the domain), in bins of 0.1 m/s; a speed of 3 m/s or "
         "more is in the last bin. Normal component: the part into the facility (source paper, Figure 13).</p>\n";
  out += chart_div("chart-histogram");
  std::vector<std::vector<std::string>> rows;
  for (std::size_t i = 0; i < r.normal_speed_histogram.size(); ++i) {
    const risk::HistogramBin& b = r.normal_speed_histogram[i];
    const double total = i < r.total_speed_histogram.size() ? r.total_speed_histogram[i].probability : NAN;
    if (b.probability == 0.0 && total == 0.0) continue;
    rows.push_back({"#" + num(b.lower_mps, "{:.1f}") + " – " + num(b.upper_mps, "{:.1f}"), "#" + num(b.probability),
                    "#" + num(total)});
  }
  if (rows.empty()) return out + "<p class=\"note\">No counted collision or near miss: every bin is empty.</p>\n";
  return out + table({"Speed bin [m/s]", "P, normal component [-]", "P, total speed [-]"}, rows) +
         "<p class=\"note\">Bins that are empty in both are left out of the table.</p>\n";
}

std::string runs_section(const ReportData& d) {
  std::string out = "<h2 id=\"runs\">Colliding and near-miss runs</h2>\n";
  if (d.runs.empty()) return out + "<p class=\"note\">No run ended in a collision or a near miss.</p>\n";
  std::vector<std::vector<std::string>> rows;
  for (const ReportRun& run : d.runs) {
    const auto& impact = run.status == engine::RunStatus::kCollision ? run.collision : run.near_miss;
    rows.push_back({html_escape(run.case_key), run.status == engine::RunStatus::kCollision ? "collision" : "near miss",
                    engine::failure_name(run.failure), "#" + opt_num(run.at_distance_m, "{:.0f}"),
                    "#" + num(engine::wrap_360_deg(run.wind_from_deg), "{:.0f}"),
                    "#" + num(engine::wrap_360_deg(run.waves_from_deg), "{:.0f}"),
                    "#" + num(engine::wrap_360_deg(run.current_towards_deg), "{:.0f}"),
                    "#" + num(run_weight(run, d.result), "{:.3g}"),
                    "#" + (impact ? num(impact->time, "{:.0f}") : "—"),
                    "#" + (impact ? num(impact->speed, "{:.2f}") : "—"),
                    "#" + (impact ? num(impact->normal_speed, "{:.2f}") : "—"),
                    "#" + (impact ? num(impact->energy / 1e6, "{:.3g}") : "—")});
  }
  out += "<p class=\"note\">Impact values are those of the first contact (collision) or of the first entry into "
         "the domain (near miss). Wind and waves: direction they come from; current: direction it goes to; "
         "clockwise from north.</p>\n";
  return out + table({"Case key", "Ended in", "Failure", "Failure at distance to go [m]", "Wind from [deg]",
                      "Waves from [deg]", "Current to [deg]", "Probability per " + d.operation + " [-]", "Time [s]",
                      "Speed [m/s]", "Normal speed [m/s]", "Energy [MJ]"},
                     rows);
}

std::string contributions_section(const risk::RiskResult& r, const std::string& op) {
  std::string out = "<h2 id=\"contributions\">Contributions and sensitivities</h2>\n";
  out += "<p class=\"note\">Share of P from each failure type (\"none\": the runs without a failure), each failure "
         "position and each sector of each climate component.</p>\n";
  out += chart_div("chart-contributions");
  std::vector<std::vector<std::string>> rows;
  const auto add = [&](const std::vector<risk::Contribution>& list, const char* group) {
    for (const risk::Contribution& c : list)
      rows.push_back({group, html_escape(c.label), "#" + num(c.probability), "#" + num(100.0 * c.fraction, "{:.1f}")});
  };
  add(r.by_failure, "failure type");
  add(r.by_position, "failure position");
  add(r.by_wind_sector, "wind sector");
  add(r.by_wave_sector, "wave sector");
  add(r.by_current_sector, "current sector");
  out += table({"By", "Entry", "Probability per " + op + " [-]", "Share of P [%]"}, rows);
  out += "<p class=\"note\">Sensitivity tornado: the elasticity (p/P)·∂P/∂p is the relative change of P for a "
         "relative change of one failure probability p (P is linear in each p: ∂P/∂p is exact).</p>\n";
  out += chart_div("chart-tornado");
  std::vector<std::vector<std::string>> srows;
  for (const risk::Sensitivity& s : r.sensitivities)
    srows.push_back({engine::failure_name(s.failure), "#" + num(s.p), "#" + num(s.dP_dp), "#" + num(s.elasticity)});
  return out + table({"Failure type", "p per " + op + " [-]", "∂P/∂p [-]", "Elasticity [-]"}, srows);
}

std::string rounds_section(const ReportData& d) {
  std::string out = "<h2 id=\"rounds\">Refinement rounds</h2>\n" + chart_div("chart-rounds");
  std::vector<std::vector<std::string>> rows;
  for (std::size_t i = 0; i < d.rounds.size(); ++i) {
    const ReportRound& x = d.rounds[i];
    std::string p = opt_num(x.probability_per_approach);
    if (!x.probability_per_approach && i + 1 == d.rounds.size())
      p = num(d.result.probability_per_approach) + " (computed for this report)";
    rows.push_back({"#" + fmt::format("{}", x.round), "#" + fmt::format("{}", x.cases_added), "#" + p,
                    x.stop_rule ? html_escape(*x.stop_rule) : "—"});
  }
  return out + table({"Round", "Cases added", "P per " + d.operation + " [-]", "Stop rule"}, rows);
}

// whether the estimate's normal-speed histogram has a bin to draw (an empty chart would
// have no y extent, which Vega warns about)
bool has_sampled_bins(const risk::SampledResult& m) {
  return std::any_of(m.normal_speed_histogram.begin(), m.normal_speed_histogram.end(),
                     [](const risk::SampledBin& b) { return b.estimate.mean > 0.0; });
}

// the Monte Carlo estimate (docs/store.md §10): every number with its interval
std::string monte_carlo_section(const ReportData& d) {
  if (!d.monte_carlo) return "";
  const risk::SampledResult& m = *d.monte_carlo;
  const auto row = [](const std::string& label, const risk::Estimate& e) {
    return std::vector<std::string>{html_escape(label), "#" + num(e.mean), "#" + num(e.standard_error),
                                    "#" + num(e.lower95) + " – " + num(e.upper95), "#" + num(e.cov(), "{:.3f}")};
  };
  const std::vector<std::string> head = {"Quantity", "Estimate [-]", "Standard error [-]", "95 % interval [-]", "CoV [-]"};
  std::string out = "<h2 id=\"monte-carlo\">Monte Carlo inside the cells</h2>\n";
  out += fmt::format("<p class=\"note\">{} sampling, {} of {} sampled runs in {} whole replicates of {}; near misses "
                     "{}; per {}.</p>\n",
                     risk::method_name(m.method), m.cases_used, m.cases, m.replicates_complete, m.replicates_stored,
                     m.near_miss_counts ? "counted" : "not counted", d.operation);
  out += table(head, {row("P", m.probability), row("P, collisions only", m.collisions_only),
                      row("P, near misses counted", m.with_near_misses), row("Unassessed", m.unassessed)});
  std::vector<std::vector<std::string>> failures;
  for (const risk::SampledContribution& c : m.by_failure) failures.push_back(row(c.label, c.estimate));
  out += table(head, failures);
  if (has_sampled_bins(m)) {
    out += "<p class=\"note\">Normal-speed histogram of the estimate: each bin with a seen event, its 95 % interval "
           "as an error bar (a bin with none has only the upper bound of the rule of three, not drawn).</p>\n";
    out += chart_div(kMonteCarloHistogramId);
  } else {
    out += "<p class=\"note\">No counted event among the sampled runs: no histogram bin to draw.</p>\n";
  }
  std::vector<std::vector<std::string>> bins;
  for (const risk::SampledBin& b : m.normal_speed_histogram)
    if (b.estimate.mean > 0.0) bins.push_back(row(fmt::format("v_n in [{:.1f}, {:.1f}) m/s", b.lower_mps, b.upper_mps), b.estimate));
  if (!bins.empty()) out += table(head, bins);
  if (d.near_misses) {
    const risk::NearMissResolution& n = *d.near_misses;
    out += fmt::format("<p class=\"note\">The grid's {} near misses, {} of them resolved by the collisions of their "
                       "sampled neighbourhoods{}.</p>\n",
                       n.near_misses, n.resolved_atoms,
                       n.unresolved_probability > 0.0 ? "; the others kept by the rule (" + num(n.unresolved_probability) + ")" : "");
    out += table(head, {{"P, near misses counted (the paper's rule)", "#" + num(n.with_rule), "", "", ""},
                        {"P, collisions only", "#" + num(n.without_rule), "", "", ""},
                        row("P, near misses resolved", n.resolved)});
  }
  return out;
}

std::string inputs_section(const ReportData& d) {
  std::vector<std::vector<std::string>> rows;
  for (const ReportInput& f : d.inputs)
    rows.push_back({html_escape(f.path), f.kind.empty() ? "—" : html_escape(f.kind),
                    f.name.empty() ? "—" : html_escape(f.name), html_escape(f.content_hash)});
  return "<h2 id=\"inputs\">Input files</h2>\n<p class=\"note\">As stored verbatim in the store (table "
         "input_file).</p>\n" +
         table({"Path", "Kind", "Name", "Content hash"}, rows);
}

}  // namespace

int worst_run(const std::vector<ReportRun>& runs) {
  for (const engine::RunStatus wanted : {engine::RunStatus::kCollision, engine::RunStatus::kNearMiss}) {
    int best = -1;
    double best_energy = -INFINITY;
    for (std::size_t i = 0; i < runs.size(); ++i) {
      const ReportRun& r = runs[i];
      const auto& impact = wanted == engine::RunStatus::kCollision ? r.collision : r.near_miss;
      if (r.status != wanted || !impact) continue;
      if (best < 0 || impact->energy > best_energy) best = static_cast<int>(i), best_energy = impact->energy;
    }
    if (best >= 0) return best;
  }
  return runs.empty() ? -1 : 0;
}

double run_weight(const ReportRun& run, const risk::RiskResult& result) {
  if (!run.failure_probability) {
    const double sum = std::accumulate(result.sensitivities.begin(), result.sensitivities.end(), 0.0,
                                       [](double s, const risk::Sensitivity& x) { return s + x.p; });
    return run.cell_probability * (1.0 - sum);
  }
  return run.cell_probability * *run.failure_probability * run.position_probability.value_or(1.0);
}

std::string run_label(const ReportRun& run) {
  std::string failure = run.failure == engine::FailureType::kNone ? "no failure" : engine::failure_name(run.failure);
  if (run.at_distance_m) failure += fmt::format(" at {:.0f} m", *run.at_distance_m);
  return fmt::format("{}; wind from {:.0f}°, waves from {:.0f}°, current to {:.0f}°", failure,
                     engine::wrap_360_deg(run.wind_from_deg), engine::wrap_360_deg(run.waves_from_deg),
                     engine::wrap_360_deg(run.current_towards_deg));
}

std::string render_html_report(const ReportData& d, const ChartLibraries& lib) {
  std::vector<ChartSpec> charts;
  charts.push_back(histogram_chart(d.result));
  charts.push_back(plan_chart(d, false));
  charts.push_back(plan_chart(d, true));
  const ReportRun* selected =
      d.selected_run >= 0 && d.selected_run < static_cast<int>(d.runs.size()) ? &d.runs[d.selected_run] : nullptr;
  std::vector<ChartSpec> traces = selected ? trace_charts(*selected, d.vessel_name) : std::vector<ChartSpec>();
  charts.insert(charts.end(), traces.begin(), traces.end());
  charts.push_back(contributions_chart(d.result));
  charts.push_back(tornado_chart(d.result));
  const std::optional<ChartSpec> exceedance = exceedance_chart(d.result);
  if (exceedance) charts.push_back(*exceedance);
  charts.push_back(rounds_chart(d.rounds, d.result));
  if (d.monte_carlo && has_sampled_bins(*d.monte_carlo)) charts.push_back(monte_carlo_histogram_chart(*d.monte_carlo));
  // the charts' axis and tooltip titles say "per approach"; a departure's are per departure
  // (the specs carry no user text that could contain the phrase: numbers, fixed names)
  if (d.operation != "approach") {
    for (ChartSpec& c : charts) {
      for (std::size_t at = c.json.find("per approach"); at != std::string::npos; at = c.json.find("per approach", at))
        c.json.replace(at, 12, "per " + d.operation);
    }
  }

  std::string h = summary_section(d) + histogram_section(d.result, d.operation);

  h += "<h2 id=\"plan\">Plan view</h2>\n<p class=\"note\">Earth frame, north up, the same scale on both axes; the "
       "facility as placed at the start of a run, its domain (outline + margin, dashed: entering it is a near miss), "
       "the connection point (green) and the midship tracks of the colliding and near-miss runs.</p>\n";
  h += chart_div("chart-plan") + chart_div("chart-plan-zoom");

  h += "<h2 id=\"traces\">Time traces of one run</h2>\n";
  if (selected) {
    h += "<p class=\"note\">Run " + html_escape(selected->case_key) + ": " + html_escape(run_label(*selected)) +
         ". Engine, rudder and tugs as in the source paper's Figures 12 and 15; dashed: the failure and the first "
         "contact or domain entry. Another run: <code>offrisk report STORE --html OUT --case KEY</code>.</p>\n";
    for (const ChartSpec& c : traces) h += chart_div(c.id);
  } else {
    h += "<p class=\"note\">No run ended in a collision or a near miss: there is no run to show.</p>\n";
  }

  h += contributions_section(d.result, d.operation);
  h += "<h2 id=\"exceedance\">Impact energy</h2>\n";
  h += exceedance ? "<p class=\"note\">Probability per " + d.operation + " that the impact energy ½(m + a)v<sub>n</sub>² is e "
                    "or more (counted runs).</p>\n" + chart_div("chart-exceedance")
                  : "<p class=\"note\">No counted run has an impact energy.</p>\n";
  h += rounds_section(d) + monte_carlo_section(d) + runs_section(d) + inputs_section(d);
  return html::document("offrisk report: " + d.campaign_name, h, charts, lib);
}

}  // namespace offrisk::reports
