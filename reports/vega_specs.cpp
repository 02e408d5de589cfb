// The Vega-Lite specs of the charts of the risk numbers (histogram, contributions, tornado,
// exceedance, rounds); see vega_specs.hpp. Each spec is a constant text with @TOKENS@
// replaced by JSON values made here. The run-based charts are in vega_plan.cpp.
#include "reports/vega_specs.hpp"

#include <algorithm>
#include <cmath>

#include "engine/failure.hpp"
#include "reports/json.hpp"
#include "reports/vega_common.hpp"

namespace offrisk::reports {

using vega::fill;
using vega::kSchema;
using vega::rows;

ChartSpec histogram_chart(const risk::RiskResult& r) {
  std::vector<JsonObject> data;
  const auto add = [&](const std::vector<risk::HistogramBin>& bins, const char* component) {
    for (const risk::HistogramBin& b : bins)
      data.push_back(JsonObject()
                         .add("component", component)
                         .add("lower_mps", b.lower_mps)
                         .add("upper_mps", b.upper_mps)
                         .add("probability", b.probability));
  };
  add(r.normal_speed_histogram, "normal component");
  add(r.total_speed_histogram, "total speed");
  const std::string spec = std::string("{") + kSchema + R"json(,
  "datasets": {"bins": @BINS@}, "data": {"name": "bins"},
  "facet": {"row": {"field": "component", "type": "nominal", "title": null,
                    "sort": ["normal component", "total speed"], "header": {"labelFontSize": 13}}},
  "spec": {
    "width": 640, "height": 170,
    "mark": {"type": "bar", "tooltip": true},
    "encoding": {
      "x": {"field": "lower_mps", "type": "quantitative", "bin": {"binned": true, "step": 0.1},
            "scale": {"domain": [0, 3]}, "title": "Speed at impact or domain entry [m/s]"},
      "x2": {"field": "upper_mps"},
      "y": {"field": "probability", "type": "quantitative", "title": "Probability per approach [-]",
            "axis": {"labelExpr": "datum.value === 0 ? '0' : format(datum.value, '.2~e')"}},
      "color": {"field": "component", "type": "nominal", "legend": null,
                "scale": {"domain": ["normal component", "total speed"], "range": ["#c0392b", "#2c6fbb"]}}
    }
  }
})json";
  return {"chart-histogram", fill(spec, {{"@BINS@", rows(data)}})};
}

ChartSpec monte_carlo_histogram_chart(const risk::SampledResult& m) {
  std::vector<JsonObject> data;
  for (const risk::SampledBin& b : m.normal_speed_histogram)
    if (b.estimate.mean > 0.0)
      data.push_back(JsonObject()
                         .add("lower_mps", b.lower_mps)
                         .add("upper_mps", b.upper_mps)
                         .add("middle_mps", 0.5 * (b.lower_mps + b.upper_mps))
                         .add("probability", b.estimate.mean)
                         .add("standard_error", b.estimate.standard_error)
                         .add("lower95", b.estimate.lower95)
                         .add("upper95", b.estimate.upper95));
  const std::string spec = std::string("{") + kSchema + R"json(,
  "datasets": {"bins": @BINS@}, "data": {"name": "bins"},
  "width": 640, "height": 200,
  "layer": [
    {"mark": {"type": "bar", "color": "#c0392b", "opacity": 0.75},
     "encoding": {
       "x": {"field": "lower_mps", "type": "quantitative", "bin": {"binned": true, "step": 0.1},
             "scale": {"domain": [0, 3]}, "title": "Normal speed at impact or domain entry [m/s]"},
       "x2": {"field": "upper_mps"},
       "y": {"field": "probability", "type": "quantitative", "title": "Probability per approach [-]",
             "axis": {"labelExpr": "datum.value === 0 ? '0' : format(datum.value, '.2~e')"}},
       "tooltip": [{"field": "lower_mps", "title": "from [m/s]"}, {"field": "upper_mps", "title": "to [m/s]"},
                   {"field": "probability", "title": "estimate per approach [-]", "format": ".3~e"},
                   {"field": "standard_error", "title": "standard error [-]", "format": ".3~e"},
                   {"field": "lower95", "title": "95 % interval from [-]", "format": ".3~e"},
                   {"field": "upper95", "title": "95 % interval to [-]", "format": ".3~e"}]}},
    {"mark": {"type": "rule", "color": "#222222", "strokeWidth": 1.5},
     "encoding": {
       "x": {"field": "middle_mps", "type": "quantitative"},
       "y": {"field": "lower95", "type": "quantitative"},
       "y2": {"field": "upper95"}}},
    {"mark": {"type": "tick", "color": "#222222", "orient": "horizontal", "size": 10},
     "encoding": {
       "x": {"field": "middle_mps", "type": "quantitative"},
       "y": {"field": "upper95", "type": "quantitative"}}},
    {"mark": {"type": "tick", "color": "#222222", "orient": "horizontal", "size": 10},
     "encoding": {
       "x": {"field": "middle_mps", "type": "quantitative"},
       "y": {"field": "lower95", "type": "quantitative"}}}
  ]
})json";
  return {kMonteCarloHistogramId, fill(spec, {{"@BINS@", rows(data)}})};
}

ChartSpec contributions_chart(const risk::RiskResult& r) {
  std::vector<JsonObject> data;
  const auto add = [&](const std::vector<risk::Contribution>& list, const char* group) {
    for (const risk::Contribution& c : list)
      data.push_back(JsonObject().add("group", group).add("label", c.label)
                         .add("probability", c.probability).add("fraction", c.fraction));
  };
  add(r.by_failure, "failure type");
  add(r.by_position, "failure position");
  add(r.by_wind_sector, "wind sector");
  add(r.by_wave_sector, "wave sector");
  add(r.by_current_sector, "current sector");
  const std::string spec = std::string("{") + kSchema + R"json(,
  "datasets": {"contributions": @ROWS@}, "data": {"name": "contributions"},
  "facet": {"row": {"field": "group", "type": "nominal", "title": null,
                    "sort": ["failure type", "failure position", "wind sector", "wave sector", "current sector"],
                    "header": {"labelAngle": 0, "labelAlign": "left", "labelFontSize": 12}}},
  "resolve": {"scale": {"y": "independent"}},
  "spec": {
    "width": 480, "height": {"step": 16},
    "mark": {"type": "bar", "tooltip": true, "color": "#2c6fbb"},
    "encoding": {
      "y": {"field": "label", "type": "nominal", "sort": null, "title": null},
      "x": {"field": "fraction", "type": "quantitative", "title": "Share of P [%]",
            "axis": {"format": ".0%"}, "scale": {"domain": [0, 1]}},
      "tooltip": [{"field": "label"}, {"field": "probability", "title": "probability per approach [-]", "format": ".3~g"},
                  {"field": "fraction", "title": "share of P", "format": ".1%"}]
    }
  }
})json";
  return {"chart-contributions", fill(spec, {{"@ROWS@", rows(data)}})};
}

ChartSpec tornado_chart(const risk::RiskResult& r) {
  std::vector<risk::Sensitivity> s = r.sensitivities;
  std::stable_sort(s.begin(), s.end(), [](const risk::Sensitivity& a, const risk::Sensitivity& b) {
    return std::fabs(a.elasticity) > std::fabs(b.elasticity);
  });
  std::vector<JsonObject> data;
  for (const risk::Sensitivity& x : s)
    data.push_back(JsonObject().add("failure", engine::failure_name(x.failure)).add("p", x.p)
                       .add("dP_dp", x.dP_dp).add("elasticity", x.elasticity)
                       .add("effect", x.elasticity < 0.0 ? "raising p lowers P" : "raising p raises P"));
  const std::string spec = std::string("{") + kSchema + R"json(,
  "datasets": {"sensitivities": @ROWS@}, "data": {"name": "sensitivities"},
  "width": 480, "height": {"step": 22},
  "layer": [
    {"mark": {"type": "bar", "tooltip": true},
     "encoding": {
       "y": {"field": "failure", "type": "nominal", "sort": null, "title": "Failure type"},
       "x": {"field": "elasticity", "type": "quantitative", "title": "Elasticity (p/P) dP/dp [-]",
             "axis": {"tickCount": 6, "format": ",.3~r"}},
       "color": {"field": "effect", "type": "nominal", "title": null,
                 "scale": {"domain": ["raising p raises P", "raising p lowers P"], "range": ["#c0392b", "#27ae60"]}},
       "tooltip": [{"field": "failure"}, {"field": "p", "title": "p per approach [-]", "format": ".3~g"},
                   {"field": "dP_dp", "title": "dP/dp [-]", "format": ".3~g"},
                   {"field": "elasticity", "title": "elasticity [-]", "format": ".3~g"}]}},
    {"mark": {"type": "rule", "color": "#333"}, "encoding": {"x": {"datum": 0}}}
  ]
})json";
  return {"chart-tornado", fill(spec, {{"@ROWS@", rows(data)}})};
}

std::optional<ChartSpec> exceedance_chart(const risk::RiskResult& r) {
  std::vector<JsonObject> data;
  for (const risk::ExceedancePoint& p : r.energy_exceedance)
    if (p.probability > 0.0 && std::isfinite(p.energy_J))  // a log axis has no place for 0
      data.push_back(JsonObject().add("energy_MJ", p.energy_J / 1e6).add("probability", p.probability));
  if (data.empty()) return std::nullopt;
  const std::string spec = std::string("{") + kSchema + R"json(,
  "datasets": {"exceedance": @ROWS@}, "data": {"name": "exceedance"},
  "width": 640, "height": 240,
  "mark": {"type": "line", "interpolate": "step-before", "point": true, "tooltip": true, "color": "#c0392b"},
  "encoding": {
    "x": {"field": "energy_MJ", "type": "quantitative", "title": "Impact energy e [MJ]"},
    "y": {"field": "probability", "type": "quantitative", "scale": {"type": "log"},
          "title": "P(E >= e) per approach [-]", "axis": {"format": ".0e"}}
  }
})json";
  return ChartSpec{"chart-exceedance", fill(spec, {{"@ROWS@", rows(data)}})};
}

ChartSpec rounds_chart(const std::vector<ReportRound>& rounds, const risk::RiskResult& r) {
  std::vector<JsonObject> data;
  for (std::size_t i = 0; i < rounds.size(); ++i) {
    const ReportRound& x = rounds[i];
    const bool last = i + 1 == rounds.size();
    if (x.probability_per_approach) {
      data.push_back(JsonObject().add("round", x.round).add("probability", *x.probability_per_approach)
                         .add("source", "stored with the round"));
    } else if (last) {
      data.push_back(JsonObject().add("round", x.round).add("probability", r.probability_per_approach)
                         .add("source", "computed for this report"));
    }
  }
  const std::string spec = std::string("{") + kSchema + R"json(,
  "datasets": {"rounds": @ROWS@}, "data": {"name": "rounds"},
  "width": 480, "height": 200,
  "mark": {"type": "line", "point": {"size": 70, "filled": true}, "tooltip": true, "color": "#2c6fbb"},
  "encoding": {
    "x": {"field": "round", "type": "ordinal", "title": "Refinement round", "axis": {"labelAngle": 0}},
    "y": {"field": "probability", "type": "quantitative", "title": "P per approach [-]",
          "scale": {"zero": false}, "axis": {"labelExpr": "format(datum.value, '.3~e')"}},
    "tooltip": [{"field": "round"}, {"field": "probability", "title": "P per approach [-]", "format": ".4~g"},
                {"field": "source"}]
  }
})json";
  return {"chart-rounds", fill(spec, {{"@ROWS@", rows(data)}})};
}
}  // namespace offrisk::reports
