// The Vega-Lite specs of the charts of single runs: the plan views with the tracks, and the
// time traces of one run (the source paper's Figures 12 and 15); see vega_specs.hpp.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "engine/units.hpp"
#include "reports/json.hpp"
#include "reports/vega_common.hpp"
#include "reports/vega_specs.hpp"

namespace offrisk::reports {

using vega::fill;
using vega::kSchema;
using vega::rows;

namespace {

using engine::kDeg;

// --- the plan view -----------------------------------------------------------------------

struct Extent {
  double e0 = INFINITY, e1 = -INFINITY, n0 = INFINITY, n1 = -INFINITY;  // east, north [m]
  void add(double north, double east) {
    if (!std::isfinite(north) || !std::isfinite(east)) return;
    e0 = std::min(e0, east), e1 = std::max(e1, east), n0 = std::min(n0, north), n1 = std::max(n1, north);
  }
  bool empty() const { return !(e0 <= e1); }
};

/// Domains and size with one scale for both axes: the longer side gets kSide pixels, the
/// shorter at least kMinSide (its extent widened about its centre to match).
struct MapFrame {
  double e0, e1, n0, n1;
  int width, height;
};
MapFrame map_frame(Extent x, double pad_m) {
  constexpr double kSide = 640.0, kMinSide = 360.0;
  if (x.empty()) x.add(0.0, 0.0);
  x.e0 -= pad_m, x.e1 += pad_m, x.n0 -= pad_m, x.n1 += pad_m;
  const double span_e = x.e1 - x.e0, span_n = x.n1 - x.n0;
  const double scale = kSide / std::max(span_e, span_n);  // [px/m]
  const auto widen = [&](double& lo, double& hi, double span) {
    const double need = kMinSide / scale;
    if (span >= need) return;
    const double mid = 0.5 * (lo + hi);
    lo = mid - 0.5 * need, hi = mid + 0.5 * need;
  };
  widen(x.e0, x.e1, span_e);
  widen(x.n0, x.n1, span_n);
  return {x.e0, x.e1, x.n0, x.n1, static_cast<int>(std::lround((x.e1 - x.e0) * scale)),
          static_cast<int>(std::lround((x.n1 - x.n0) * scale))};
}

/// At most this many points per track in the plan view: a trace sample every 10 s over a
/// few hours is far finer than a 640-pixel map shows, and keeps the report small.
constexpr std::size_t kMaxTrackPoints = 400;


const char* status_label(engine::RunStatus s) {
  return s == engine::RunStatus::kCollision ? "collision" : "near miss";
}



// --- the time traces ---------------------------------------------------------------------

/// One long-format row of a trace chart; an order (what was asked for) is drawn dashed,
/// what the ship or tug did solid.
JsonObject point(double t, const char* series, double value, bool order = false) {
  return JsonObject().add("time_s", t).add("series", series).add("value", value).add("order", order);
}

/// A chart of series against time, with the run's events as dashed rules. y_extra: more
/// members of the y encoding (e.g. `, "scale": {...}`); interpolate: Vega's line mode.
ChartSpec panel(const char* id, const std::string& title, const char* y_title, const std::vector<JsonObject>& data,
                const std::string& events, double t0, double t1, const char* interpolate = "linear",
                const char* y_extra = R"(, "axis": {"minExtent": 110, "format": ",.4~r"})") {
  const std::string spec = std::string("{") + kSchema + R"json(,
  "title": {"text": @TITLE@, "anchor": "start", "fontSize": 13},
  "width": 760, "height": 140,
  "datasets": {"trace": @ROWS@, "events": @EVENTS@},
  "layer": [
    {"data": {"name": "trace"},
     "mark": {"type": "line", "interpolate": @INTERPOLATE@, "tooltip": true, "strokeWidth": 1.5},
     "encoding": {
       "x": {"field": "time_s", "type": "quantitative", "title": "Time [s]",
             "scale": {"domain": [@T0@, @T1@], "nice": false}},
       "y": {"field": "value", "type": "quantitative", "title": @YTITLE@ @YEXTRA@},
       "color": {"field": "series", "type": "nominal", "title": null, "sort": null,
                 "legend": {"orient": "top", "direction": "horizontal", "labelLimit": 300}},
       "strokeDash": {"field": "order", "type": "nominal", "legend": null,
                      "scale": {"domain": [false, true], "range": [[1, 0], [6, 3]]}}}},
    {"data": {"name": "events"},
     "mark": {"type": "rule", "color": "#555", "strokeDash": [4, 3]},
     "encoding": {"x": {"field": "time_s", "type": "quantitative"},
                  "tooltip": [{"field": "event"}, {"field": "time_s", "title": "time [s]", "format": ".1f"}]}},
    {"data": {"name": "events"},
     "mark": {"type": "text", "align": "left", "baseline": "top", "dx": 3, "color": "#555"},
     "encoding": {"x": {"field": "time_s", "type": "quantitative"},
                  "y": {"field": "label_y_px", "type": "quantitative", "scale": null}, "text": {"field": "event"}}}
  ]
})json";
  return {id, fill(spec, {{"@TITLE@", json_string(title)},
                          {"@ROWS@", rows(data)},
                          {"@EVENTS@", events},
                          {"@INTERPOLATE@", json_string(interpolate)},
                          {"@T0@", json_number(t0)},
                          {"@T1@", json_number(t1)},
                          {"@YTITLE@", json_string(y_title)},
                          {"@YEXTRA@", y_extra}})};
}

constexpr const char* kTugNames[] = {"tug 1", "tug 2", "tug 3", "tug 4"};
static_assert(sizeof kTugNames / sizeof kTugNames[0] == engine::kMaxTugs, "one name per tug slot");

}  // namespace

ChartSpec plan_chart(const ReportData& d, bool zoom) {
  std::vector<JsonObject> shapes, tracks, events;
  Extent all, near;
  const auto add_polygon = [&](const engine::Polygon& p, const char* shape) {
    for (std::size_t k = 0; k <= p.vertices.size() && !p.vertices.empty(); ++k) {
      const engine::Point& v = p.vertices[k % p.vertices.size()];  // closed: the first vertex again
      shapes.push_back(JsonObject().add("shape", shape).add("order", static_cast<long long>(k))
                           .add("north_m", v.x()).add("east_m", v.y()));
      all.add(v.x(), v.y());
      near.add(v.x(), v.y());
    }
  };
  add_polygon(d.domain_n, "domain");
  add_polygon(d.outline_n, "facility");
  for (const ReportRun& run : d.runs) {
    const std::size_t n = run.trace.size();
    const std::size_t step = std::max<std::size_t>(1, (n + kMaxTrackPoints - 1) / kMaxTrackPoints);
    const std::string label = run_label(run);
    for (std::size_t i = 0; i < n; i += step) {
      // the last sample is kept whatever the step: it is where the run ended
      const engine::TraceSample& s = run.trace[i + step >= n ? n - 1 : i];
      tracks.push_back(JsonObject().add("run", run.case_key).add("label", label)
                           .add("status", status_label(run.status)).add("time_s", s.t)
                           .add("north_m", s.x).add("east_m", s.y));
      all.add(s.x, s.y);
      if (i + step >= n) break;
    }
    const auto& impact = run.status == engine::RunStatus::kCollision ? run.collision : run.near_miss;
    if (impact) {
      events.push_back(JsonObject().add("run", run.case_key).add("label", label)
                           .add("status", status_label(run.status)).add("time_s", impact->time)
                           .add("speed_mps", impact->speed).add("normal_speed_mps", impact->normal_speed)
                           .add("north_m", impact->point_n.x()).add("east_m", impact->point_n.y()));
    }
  }
  const engine::Point& c = d.connection_point_n;
  near.add(c.x(), c.y());
  all.add(c.x(), c.y());
  const Extent& box = zoom ? near : all;
  const double pad = zoom ? std::max(150.0, 0.6 * std::max(box.e1 - box.e0, box.n1 - box.n0)) : 100.0;
  const MapFrame f = map_frame(box, pad);

  const std::string spec = std::string("{") + kSchema + R"json(,
  "title": @TITLE@,
  "width": @WIDTH@, "height": @HEIGHT@,
  "datasets": {"shapes": @SHAPES@, "tracks": @TRACKS@, "events": @EVENTS@,
               "connection": [{"north_m": @CN@, "east_m": @CE@, "label": "connection point"}]},
  "encoding": {
    "x": {"field": "east_m", "type": "quantitative", "title": "East [m]",
          "scale": {"domain": [@E0@, @E1@], "nice": false, "zero": false}},
    "y": {"field": "north_m", "type": "quantitative", "title": "North [m]",
          "scale": {"domain": [@N0@, @N1@], "nice": false, "zero": false}}
  },
  "layer": [
    {"data": {"name": "shapes"}, "transform": [{"filter": "datum.shape === 'domain'"}],
     "mark": {"type": "line", "clip": true, "color": "#7f8c8d", "strokeDash": [6, 4], "strokeWidth": 1.5},
     "encoding": {"order": {"field": "order", "type": "quantitative"}}},
    {"data": {"name": "shapes"}, "transform": [{"filter": "datum.shape === 'facility'"}],
     "mark": {"type": "line", "clip": true, "color": "#34495e", "fill": "#95a5a6", "fillOpacity": 0.6,
              "strokeWidth": 1.5},
     "encoding": {"order": {"field": "order", "type": "quantitative"}}},
    {"data": {"name": "tracks"},
     "mark": {"type": "line", "clip": true, "strokeWidth": 1.2, "opacity": 0.8},
     "encoding": {
       "order": {"field": "time_s", "type": "quantitative"},
       "detail": {"field": "run", "type": "nominal"},
       "color": {"field": "status", "type": "nominal", "title": "Run ended in",
                 "scale": {"domain": ["collision", "near miss"], "range": ["#c0392b", "#e67e22"]}},
       "tooltip": [{"field": "label", "title": "run"}, {"field": "run", "title": "case key"}]}},
    {"data": {"name": "events"},
     "mark": {"type": "point", "clip": true, "shape": "cross", "size": 90, "filled": true},
     "encoding": {
       "color": {"field": "status", "type": "nominal",
                 "scale": {"domain": ["collision", "near miss"], "range": ["#c0392b", "#e67e22"]}},
       "tooltip": [{"field": "label", "title": "run"}, {"field": "time_s", "title": "time [s]"},
                   {"field": "speed_mps", "title": "speed [m/s]", "format": ".2f"},
                   {"field": "normal_speed_mps", "title": "normal speed [m/s]", "format": ".2f"}]}},
    {"data": {"name": "connection"},
     "mark": {"type": "point", "shape": "diamond", "size": 60, "filled": true, "color": "#27ae60"},
     "encoding": {"tooltip": {"field": "label"}}}
  ]
})json";
  const std::string title = zoom ? "Near the facility: outline, domain (dashed), first contact or domain entry (crosses)"
                                 : "Plan view: the tracks of the colliding and near-miss runs";
  return {zoom ? "chart-plan-zoom" : "chart-plan",
          fill(spec, {{"@TITLE@", json_string(title)},
                      {"@WIDTH@", fmt::format("{}", f.width)},
                      {"@HEIGHT@", fmt::format("{}", f.height)},
                      {"@SHAPES@", rows(shapes)},
                      {"@TRACKS@", rows(tracks)},
                      {"@EVENTS@", rows(events)},
                      {"@CN@", json_number(c.x())},
                      {"@CE@", json_number(c.y())},
                      {"@E0@", json_number(f.e0)},
                      {"@E1@", json_number(f.e1)},
                      {"@N0@", json_number(f.n0)},
                      {"@N1@", json_number(f.n1)}})};
}

std::vector<ChartSpec> trace_charts(const ReportRun& run, const std::string& vessel_name) {
  const std::vector<engine::TraceSample>& tr = run.trace;
  if (tr.empty()) return {};
  const double t0 = tr.front().t, t1 = std::max(tr.back().t, t0 + 1.0);

  // the events of the run: the failure, and the first contact or domain entry
  // (labels one under the other: a domain entry is often seconds before the collision)
  std::vector<JsonObject> ev;
  const auto add_event = [&](double t, const char* what) {
    ev.push_back(JsonObject().add("time_s", t).add("event", what).add("label_y_px", 2.0 + 12.0 * static_cast<double>(ev.size())));
  };
  if (run.failure_time_s) add_event(*run.failure_time_s, "failure");
  if (run.near_miss) add_event(run.near_miss->time, "domain entry");
  if (run.collision) add_event(run.collision->time, "collision");
  const std::string events = rows(ev);

  // tug slots in use: any force or direction other than zero
  std::vector<std::size_t> tugs;
  for (std::size_t k = 0; k < engine::kMaxTugs; ++k)
    if (std::any_of(tr.begin(), tr.end(),
                    [&](const engine::TraceSample& s) { return s.tug_force[k] != 0.0 || s.tug_direction[k] != 0.0; }))
      tugs.push_back(k);

  std::vector<JsonObject> engine_rows, telegraph, rudder, force, direction, hawser, distance;
  for (const engine::TraceSample& s : tr) {
    engine_rows.push_back(point(s.t, "shaft speed", s.rps * 60.0));
    telegraph.push_back(point(s.t, "carried out", s.telegraph));
    telegraph.push_back(point(s.t, "intended by the mooring master", s.telegraph_intended, true));
    rudder.push_back(point(s.t, "rudder angle", s.rudder / kDeg));
    rudder.push_back(point(s.t, "rudder order", s.rudder_order / kDeg, true));
    for (const std::size_t k : tugs) {
      force.push_back(point(s.t, kTugNames[k], s.tug_force[k] / 1e3));
      direction.push_back(point(s.t, kTugNames[k], s.tug_direction[k] / kDeg));
    }
    hawser.push_back(point(s.t, "hawser tension", s.hawser_tension / 1e3));
    distance.push_back(point(s.t, "tanker to facility outline", s.facility_distance));
  }

  std::vector<ChartSpec> out;
  const std::string vessel = vessel_name.empty() ? std::string() : fmt::format(" ({})", vessel_name);
  out.push_back(panel("chart-trace-engine", fmt::format("Engine{}: shaft speed", vessel), "Shaft speed [rpm]",
                      engine_rows, events, t0, t1));
  out.push_back(panel("chart-trace-telegraph", "Engine telegraph orders", "Telegraph order", telegraph, events, t0,
                      t1, "step-after",
                      R"(, "scale": {"domain": [0, 8]}, "axis": {"minExtent": 110, "values": [0, 1, 2, 3, 4, 5, 6, 7, 8],
                         "labelExpr": "['full astern', 'half astern', 'slow astern', 'dead slow astern', 'stop', 'dead slow ahead', 'slow ahead', 'half ahead', 'full ahead'][datum.value]"})"));
  out.push_back(panel("chart-trace-rudder", "Rudder: angle and order (positive turns the ship to starboard)", "Rudder [deg]",
                      rudder, events, t0, t1));
  if (!tugs.empty()) {
    out.push_back(panel("chart-trace-tug-force", "Tugs: force delivered", "Tug force [kN]", force, events, t0, t1));
    out.push_back(panel("chart-trace-tug-direction", "Tugs: direction of the force on the ship (body frame, from ahead, clockwise)",
                        "Direction [deg]", direction, events, t0, t1));
  }
  out.push_back(panel("chart-trace-hawser", "Hawser tension", "Tension [kN]", hawser, events, t0, t1));
  out.push_back(panel("chart-trace-distance", "Least distance between the tanker and the facility",
                      "Distance [m]", distance, events, t0, t1));
  return out;
}

}  // namespace offrisk::reports
