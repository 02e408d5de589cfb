// tools/: `offrisk report` on the hand-made store of tests/report_store.hpp: one HTML file
// written, --case picks the run shown, and bad input exits 2 without writing the report.
// That the page renders is report_browser_test.sh's. Runs the built binary; its output
// goes to temporary files, so the test stays silent.
#include <doctest/doctest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/wait.h>

#include "tests/report_store.hpp"
#include "tests/cli_run.hpp"
#include "tests/temp_file.hpp"

using namespace offrisk::testing;

namespace {

}  // namespace

TEST_SUITE("tools/report") {
  TEST_CASE("report writes one html file of the store and names the worst collision's run") {
    const TempFile store("report_cli_store"), html("report_cli_html");
    offrisk::testing::write_report_store(store.path, OFFRISK_SOURCE_DIR, false);
    const Run r = run_offrisk("report " + store.path + " --html " + html.path);
    CHECK(r.status == 0);
    CHECK(r.err.empty());
    CHECK(contains(r.out, "P = 0.00075 per approach, 2 collisions and near misses"));
    const std::string page = slurp(html.path);
    CHECK(page.rfind("<!DOCTYPE html>", 0) == 0);
    CHECK(contains(page, std::string("<p class=\"note\">Run ") + offrisk::testing::kCollisionKey + ":"));
  }

  TEST_CASE("report --case shows the run asked for") {
    const TempFile store("report_cli_case"), html("report_cli_case_html");
    offrisk::testing::write_report_store(store.path, OFFRISK_SOURCE_DIR, false);
    const Run r = run_offrisk("report " + store.path + " --html " + html.path + " --case " +
                              offrisk::testing::kNearMissKey);
    CHECK(r.status == 0);
    CHECK(contains(slurp(html.path), std::string("<p class=\"note\">Run ") + offrisk::testing::kNearMissKey + ":"));
  }

  TEST_CASE("report of a key that is no collision or near miss exits 2 and writes nothing") {
    const TempFile store("report_cli_badcase"), html("report_cli_badcase_html");
    offrisk::testing::write_report_store(store.path, OFFRISK_SOURCE_DIR, false);
    const Run r = run_offrisk("report " + store.path + " --html " + html.path + " --case 00000000000000a0");
    CHECK(r.status == 2);
    CHECK(contains(r.err, "--case 00000000000000a0: not a collision or near miss of"));
    CHECK(!std::filesystem::exists(html.path));
  }

  TEST_CASE("report of a missing store exits 2 and creates neither the store nor the report") {
    const TempFile store("report_cli_missing"), html("report_cli_missing_html");
    const Run r = run_offrisk("report " + store.path + " --html " + html.path);
    CHECK(r.status == 2);
    CHECK(contains(r.err, store.path + ": no such file"));
    CHECK(!std::filesystem::exists(store.path));
    CHECK(!std::filesystem::exists(html.path));
  }

  TEST_CASE("report without --html is a usage error") {
    CHECK(run_offrisk("report x.db").status == 2);
  }
}
