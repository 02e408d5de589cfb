// Helpers shared by the files that write Vega-Lite specs (vega_specs.cpp, vega_plan.cpp);
// internal to offrisk_reports.
#pragma once
#include <string>
#include <utility>
#include <vector>

#include "reports/json.hpp"

namespace offrisk::reports::vega {

/// The first member of every spec: the Vega-Lite version its keys follow (a name only;
/// vega-embed reads it to pick the Vega-Lite compiler, nothing is fetched).
inline constexpr const char* kSchema = "\"$schema\": \"https://vega.github.io/schema/vega-lite/v6.json\"";

/// text with every token (e.g. "@BINS@") replaced by its JSON value.
inline std::string fill(std::string text, const std::vector<std::pair<std::string, std::string>>& values) {
  for (const auto& [token, value] : values) {
    for (std::size_t at = text.find(token); at != std::string::npos; at = text.find(token, at + value.size()))
      text.replace(at, token.size(), value);
  }
  return text;
}

/// A JSON array of the objects.
inline std::string rows(const std::vector<JsonObject>& objects) {
  std::vector<std::string> out;
  out.reserve(objects.size());
  for (const JsonObject& o : objects) out.push_back(o.str());
  return json_array(out);
}

}  // namespace offrisk::reports::vega
