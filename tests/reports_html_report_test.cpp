// The HTML report as text: escaping in its three contexts, the structure of the page
// (one container per chart, one spec per container, the scripts it is meant to have and
// no other), the choice of the run shown, and the weights of the runs. That the charts
// render is checked in a real browser by tests/report_browser_test.sh.
#include <doctest/doctest.h>

#include <string>

#include "reports/html_escape.hpp"
#include "reports/html_report.hpp"
#include "reports/json.hpp"

namespace {

using namespace offrisk;
using reports::ReportData;
using reports::ReportRun;

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + what.size())) ++n;
  return n;
}

const reports::ChartLibraries kFakeLibraries{"/*vega*/", "/*vega-lite*/", "/*vega-embed*/", "fake 0.0"};

engine::Impact impact(double time, double speed, double normal, double energy) {
  return engine::Impact{time, {100.0, 50.0}, speed, normal, energy};
}

ReportRun run(const char* key, engine::RunStatus status, double energy) {
  ReportRun r;
  r.case_key = key;
  r.status = status;
  r.failure = engine::FailureType::kEngine;
  r.at_distance_m = 300.0;
  r.cell_probability = 0.5;
  r.failure_probability = 1e-3;
  r.position_probability = 0.5;
  r.failure_time_s = 100.0;
  if (status == engine::RunStatus::kCollision) r.collision = impact(400.0, 1.0, 0.5, energy);
  r.near_miss = impact(350.0, 1.2, 0.6, energy);
  for (int i = 0; i < 5; ++i) {
    engine::TraceSample s{};
    s.t = 100.0 * i;
    s.x = 1000.0 - 200.0 * i;
    s.y = 300.0 - 50.0 * i;
    s.rps = 0.5;
    s.telegraph = s.telegraph_intended = 5;
    s.tug_force[0] = 2e5;
    r.trace.push_back(s);
  }
  return r;
}

ReportData data() {
  ReportData d;
  d.store = "runs.db";
  d.campaign_name = "<script>alert(1)</script>";
  d.vessel_name = "Ship \"A\" & <b>B</b>\u2028";
  d.facility_name = "FPSO";
  d.result.probability_per_approach = 7.5e-4;
  d.result.frequency_per_year = 7.5e-4 * 77.0;
  for (int k = 0; k < 30; ++k) {
    d.result.normal_speed_histogram.push_back({0.1 * k, 0.1 * (k + 1), k == 5 ? 7.5e-4 : 0.0});
    d.result.total_speed_histogram.push_back({0.1 * k, 0.1 * (k + 1), k == 9 ? 7.5e-4 : 0.0});
  }
  d.result.by_failure = {{"engine", 7.5e-4, 1.0}, {"none", 0.0, 0.0}};
  d.result.sensitivities = {{engine::FailureType::kEngine, 1e-3, 0.75, 1.0}, {engine::FailureType::kTug, 2e-3, 0.0, 0.0}};
  d.result.energy_exceedance = {{1e7, 7.5e-4}, {2e7, 2.5e-4}};
  d.rounds = {{1, 8, std::nullopt, std::nullopt}};
  d.outline_n.vertices = {{0, 0}, {10, 0}, {10, 10}, {0, 10}};
  d.domain_n.vertices = {{-5, -5}, {15, -5}, {15, 15}, {-5, 15}};
  d.runs = {run("00000000000000c0", engine::RunStatus::kCollision, 2e7),
            run("00000000000000d1", engine::RunStatus::kNearMiss, 9e7)};
  d.selected_run = 0;
  return d;
}

}  // namespace

TEST_SUITE("reports/html_escape") {
  TEST_CASE("html text escapes the five characters that HTML reads as markup") {
    CHECK(reports::html_escape("<script>alert(1)</script>") == "&lt;script&gt;alert(1)&lt;/script&gt;");
    CHECK(reports::html_escape("a & \"b\" 'c'") == "a &amp; &quot;b&quot; &#39;c&#39;");
    CHECK(reports::html_escape("plain 1.5 m/s") == "plain 1.5 m/s");
  }

  TEST_CASE("html text shows a bidirectional control by name, so it cannot reorder the text") {
    CHECK(reports::html_escape("evil\u202Etxt.exe") == "evil[U+202E]txt.exe");
    CHECK(reports::html_escape("\u2066a\u2069 \u200F") == "[U+2066]a[U+2069] [U+200F]");
    CHECK(reports::html_escape("\u2030 \u00e9 \u2028") == "\u2030 \u00e9 \u2028");  // other text is left alone
  }

  TEST_CASE("json inside a script writes <, >, & and the line separators as escapes") {
    CHECK(reports::script_safe_json(R"({"name": "</script><!-- & \u2028"})") ==
          R"({"name": "\u003c/script\u003e\u003c!-- \u0026 \u2028"})");
    // the raw characters U+2028 and U+2029 (UTF-8 E2 80 A8, E2 80 A9)
    CHECK(reports::script_safe_json("\"a\u2028b\u2029c\"") == "\"a\\u2028b\\u2029c\"");
    CHECK(reports::script_safe_json("\"\u00e9\u2030\"") == "\"\u00e9\u2030\"");  // other text is left alone
  }

  TEST_CASE("a json string keeps well-formed UTF-8 and writes every byte that is not UTF-8 as U+FFFD") {
    CHECK(reports::json_string("\u00e9 \u2030 \U0001F6A2") == "\"\u00e9 \u2030 \U0001F6A2\"");
    CHECK(reports::json_string("caf\xe9.toml") == "\"caf\\ufffd.toml\"");     // Latin-1 é
    CHECK(reports::json_string("\xc3") == "\"\\ufffd\"");                     // truncated at the end
    CHECK(reports::json_string("\xc0\xaf") == "\"\\ufffd\\ufffd\"");          // overlong '/'
    CHECK(reports::json_string("\xed\xa0\x80") == "\"\\ufffd\\ufffd\\ufffd\"");  // a surrogate, U+D800
    CHECK(reports::json_string("\xf4\x90\x80\x80") == "\"\\ufffd\\ufffd\\ufffd\\ufffd\"");  // above U+10FFFF
    CHECK(reports::json_string("a\"b\\c\n\x01") == "\"a\\\"b\\\\c\\n\\u0001\"");
  }

  TEST_CASE("inlined javascript cannot close its script element or open a comment") {
    CHECK(reports::script_safe_js("s='</script>';t='</SCRIPT >';u='<!--'") == "s='<\\/script>';t='<\\/SCRIPT >';u='<\\!--'");
    CHECK(reports::script_safe_js("a<b&&c</d") == "a<b&&c</d");
  }
}

TEST_SUITE("reports/html_report") {
  TEST_CASE("every chart of a full report has one container and one spec") {
    const std::string html = reports::render_html_report(data(), kFakeLibraries);
    CHECK(html.rfind("<!DOCTYPE html>", 0) == 0);
    for (const char* id : reports::kChartIds) {
      CAPTURE(id);
      CHECK(count(html, std::string("<div class=\"chart\" id=\"") + id + "\">") == 1);
      CHECK(count(html, std::string("\"") + id + "\": {") == 1);  // its spec in #report-specs
    }
  }

  TEST_CASE("the page has its six scripts and no other") {
    const std::string html = reports::render_html_report(data(), kFakeLibraries);
    CHECK(count(html, "<script") == 6);  // self-check, three libraries, the specs, the drawing
    CHECK(count(html, "</script>") == 6);
    CHECK(count(html, "/*vega-lite*/") == 1);
    CHECK(html.find("Content-Security-Policy") != std::string::npos);
  }

  TEST_CASE("a hostile name reaches the page only as text") {
    const std::string html = reports::render_html_report(data(), kFakeLibraries);
    CHECK(html.find("<script>alert(1)</script>") == std::string::npos);
    CHECK(count(html, "&lt;script&gt;alert(1)&lt;/script&gt;") == 3);  // <title>, <h1>, the summary table
    CHECK(html.find("<b>B</b>") == std::string::npos);
    CHECK(html.find("Ship &quot;A&quot; &amp; &lt;b&gt;B&lt;/b&gt;") != std::string::npos);  // the summary table
    CHECK(html.find(R"(Ship \"A\" \u0026 \u003cb\u003eB\u003c/b\u003e\u2028)") != std::string::npos);  // a chart title
  }

  TEST_CASE("a library that contains </script> is inlined whole") {
    const reports::ChartLibraries libs{"var s = '</script><script>x()';", "", "", ""};
    const std::string html = reports::render_html_report(data(), libs);
    CHECK(html.find("var s = '<\\/script><script>x()';") != std::string::npos);
    CHECK(count(html, "</script>") == 6);
  }

  TEST_CASE("tables carry their units") {
    const std::string html = reports::render_html_report(data(), kFakeLibraries);
    for (const char* head : {"<th>Speed bin [m/s]</th>", "<th>Probability per approach [-]</th>",
                             "<th>Energy [MJ]</th>", "<th>Failure at distance to go [m]</th>", "<th>∂P/∂p [-]</th>"}) {
      CAPTURE(head);
      CHECK(html.find(head) != std::string::npos);
    }
  }

  TEST_CASE("a sampled campaign's page shows its Monte Carlo estimates with their intervals, a grid campaign's none") {
    CHECK(reports::render_html_report(data(), kFakeLibraries).find("id=\"monte-carlo\"") == std::string::npos);
    ReportData d = data();
    risk::SampledResult m;
    m.method = risk::SamplingMethod::kSobol;
    m.probability = {3.4e-7, 0.7e-7, 2.1e-7, 5.0e-7, 100, 8};
    m.by_failure.push_back({"engine", {3.0e-7, 0.6e-7, 1.8e-7, 4.2e-7, 50, 8}});
    d.monte_carlo = m;
    d.near_misses = risk::resolve_near_misses(4e-7, 3e-7, {{1e-7, 10, 4}});
    const std::string html = reports::render_html_report(d, kFakeLibraries);
    CHECK(html.find("<h2 id=\"monte-carlo\">Monte Carlo inside the cells</h2>") != std::string::npos);
    CHECK(html.find("sobol sampling") != std::string::npos);
    CHECK(html.find("<th>95 % interval [-]</th>") != std::string::npos);
    CHECK(html.find("2.1e-07 – 5e-07") != std::string::npos);
    CHECK(html.find("P, near misses resolved") != std::string::npos);
    // the summary gives the estimate with its interval beside the grid's P
    CHECK(html.find("<td>Collision probability P, Monte Carlo inside the cells</td><td class=\"num\">3.4e-07</td><td>per "
                    "approach, 95 % interval 2.1e-07 – 5e-07 (sobol sampling, 100 runs;") != std::string::npos);
    CHECK(html.find("<td>Collision probability P, grid</td>") != std::string::npos);
  }

  TEST_CASE("a sampled campaign's page draws each histogram bin's estimate with its 95 % interval as an error bar") {
    ReportData d = data();
    risk::SampledResult m;
    for (int b = 0; b < risk::kHistogramBins; ++b) m.normal_speed_histogram.push_back({b / 10.0, (b + 1) / 10.0, {}});
    d.monte_carlo = m;  // nothing seen: no chart, and the page says why
    std::string html = reports::render_html_report(d, kFakeLibraries);
    CHECK(html.find(std::string("id=\"") + reports::kMonteCarloHistogramId) == std::string::npos);
    CHECK(html.find("no histogram bin to draw") != std::string::npos);
    d.monte_carlo->normal_speed_histogram[3].estimate = {2.5e-5, 1e-5, 0.54e-5, 4.46e-5, 400, 0};
    html = reports::render_html_report(d, kFakeLibraries);
    CHECK(count(html, std::string("<div class=\"chart\" id=\"") + reports::kMonteCarloHistogramId + "\">") == 1);
    CHECK(count(html, std::string("\"") + reports::kMonteCarloHistogramId + "\": {") == 1);
    // its data: the bin with its interval, the error bar a rule from lower95 to upper95
    CHECK(html.find("\"lower95\": 5.4e-06, \"upper95\": 4.46e-05") != std::string::npos);
    CHECK(html.find("\"y\": {\"field\": \"lower95\", \"type\": \"quantitative\"},\n       \"y2\": {\"field\": \"upper95\"}") !=
          std::string::npos);
  }

  TEST_CASE("a departure campaign's page gives its probabilities per departure, never per approach") {
    ReportData d = data();
    d.operation = "departure";
    const std::string html = reports::render_html_report(d, kFakeLibraries);
    CHECK(html.find("<th>Probability per departure [-]</th>") != std::string::npos);
    CHECK(html.find("departures per year") != std::string::npos);
    CHECK(html.find("per approach") == std::string::npos);
    CHECK(html.find("Probability per approach") == std::string::npos);
  }

  TEST_CASE("without a run to show the trace charts are left out and the page says why") {
    ReportData d = data();
    d.runs.clear();
    d.selected_run = -1;
    d.result.energy_exceedance.clear();
    const std::string html = reports::render_html_report(d, kFakeLibraries);
    CHECK(html.find("id=\"chart-trace-engine\"") == std::string::npos);
    CHECK(html.find("id=\"chart-exceedance\"") == std::string::npos);
    CHECK(html.find("there is no run to show") != std::string::npos);
    CHECK(html.find("id=\"chart-plan\"") != std::string::npos);
  }

  TEST_CASE("the same data give the same page") {
    CHECK(reports::render_html_report(data(), kFakeLibraries) == reports::render_html_report(data(), kFakeLibraries));
  }
}

TEST_SUITE("reports/html_report runs") {
  TEST_CASE("the run shown by default is the collision with the greatest energy, before any near miss") {
    std::vector<ReportRun> runs = {run("a", engine::RunStatus::kNearMiss, 9e9), run("b", engine::RunStatus::kCollision, 1e6),
                                   run("c", engine::RunStatus::kCollision, 3e6), run("d", engine::RunStatus::kCollision, 2e6)};
    CHECK(reports::worst_run(runs) == 2);
    runs = {run("a", engine::RunStatus::kNearMiss, 1.0), run("b", engine::RunStatus::kNearMiss, 5.0)};
    CHECK(reports::worst_run(runs) == 1);
    CHECK(reports::worst_run({}) == -1);
  }

  TEST_CASE("a run weighs p_e p_f p_k, and a reference run p_e times the chance of no failure") {
    const ReportData d = data();
    CHECK(reports::run_weight(d.runs[0], d.result) == doctest::Approx(0.5 * 1e-3 * 0.5).epsilon(1e-15));
    ReportRun reference = d.runs[0];
    reference.failure = engine::FailureType::kNone;
    reference.failure_probability.reset();
    reference.position_probability.reset();
    CHECK(reports::run_weight(reference, d.result) == doctest::Approx(0.5 * (1.0 - 3e-3)).epsilon(1e-15));
  }

  TEST_CASE("a run's label names its failure, position and climate directions on the compass") {
    ReportRun r = run("k", engine::RunStatus::kCollision, 1.0);
    r.wind_from_deg = 305.0;
    r.waves_from_deg = 335.0;
    r.current_towards_deg = -145.0;  // as stored: atan2 of the current's components
    CHECK(reports::run_label(r) == "engine at 300 m; wind from 305°, waves from 335°, current to 215°");
  }
}
