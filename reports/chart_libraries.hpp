// The charting libraries of the HTML report — Vega, Vega-Lite and vega-embed, their
// minified browser builds — built into the program so that a report is one file that
// works offline. They come from the npm registry at the exact versions of
// reports/web/package-lock.json (`npm ci --prefix reports/web`, run by
// tools/setup-debian.sh; node_modules is never committed) and are copied into a generated
// source file at every build (reports/web/embed_chart_libraries.cmake). A build made
// without them still builds, warns, and has no libraries: `offrisk report` then refuses
// to write a report rather than write one whose charts cannot render.
#pragma once
#include <optional>
#include <string_view>

namespace offrisk::reports {

/// JavaScript source text of the three libraries, to be inlined in this order (vega-lite
/// needs vega, vega-embed needs both), and what they are, for the report's footer.
struct ChartLibraries {
  std::string_view vega, vega_lite, vega_embed;
  std::string_view versions;  ///< e.g. "vega 6.4.0, vega-lite 6.4.1, vega-embed 7.3.0"
};

/// The libraries built into this program, or nullopt when they were missing at build time.
std::optional<ChartLibraries> bundled_chart_libraries();

/// The folder the build took them from (reports/web/node_modules of the source tree), for
/// the message that says how to install them.
std::string_view chart_libraries_folder();

}  // namespace offrisk::reports
