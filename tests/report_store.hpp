// A small store written by hand with the db/ writers, for the tests of `offrisk report`
// (tests/report_browser_test.sh through tests/make_report_store.cpp, and the db reader
// tests). Its answer is worked out on paper:
//
//   2 environment cells, p_e = 0.5 each (wind from 305° / 335°, waves from 305°, current
//   to 125°); failures: engine p = 1e-3 at 1000 m or 300 m (p_k|f = 0.5 each), tug
//   p = 1e-3 at 300 m (p_k|f = 1). Cases: per cell the reference run, engine@1000,
//   engine@300 and tug@300 (8 Cases).
//   Outcomes: cell 0 engine@300 collides (trace), cell 1 tug@300 ends in a near miss
//   (trace), cell 1 engine@1000 times out (unassessed), the others connect.
//
//   P (near misses counted) = 0.5·1e-3·0.5 + 0.5·1e-3·1 = 7.5e-4 per approach;
//   unassessed = 0.5·1e-3·0.5 = 2.5e-4.
//
// The input files stored are the bundled default campaign's (read from the source tree),
// with the vessel's and the campaign's names replaced when hostile is set by strings that
// would run script if they reached the page unescaped (kHostileCampaignName,
// kHostileVesselName).
#pragma once
#include <string>

namespace offrisk::testing {

/// Executes alert(): a campaign name that must show as text.
inline constexpr const char* kHostileCampaignName = "<script>alert(1)</script>";
/// Leaves a mark on <html> if any of it runs: a vessel name that must show as text.
inline constexpr const char* kHostileVesselName =
    "</script><script>document.documentElement.setAttribute('data-pwned','script')</script>"
    "<img src=x onerror=\"document.documentElement.setAttribute('data-pwned','img')\">\u2028&amp;";

/// The case keys of the two runs with traces.
inline constexpr const char* kCollisionKey = "00000000000000c0";
inline constexpr const char* kNearMissKey = "00000000000000d1";

/// Writes the store to path (which must not exist yet); source_dir is the source tree.
void write_report_store(const std::string& path, const std::string& source_dir, bool hostile);

}  // namespace offrisk::testing
