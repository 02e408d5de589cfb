// tools/: `offrisk query` and `offrisk export` on a store built by hand (the paper campaign
// of tests/paper_store.hpp): the docs/cli.md keys, --set equal to editing the store, sweeps,
// exit status 2 for bad input without creating files, and the CSV of every table. Runs
// the built binary; its output goes to temporary files, so the test stays silent.
#include <doctest/doctest.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <unistd.h>

#include "db/database.hpp"
#include "db/schema.hpp"
#include "tests/near_equal.hpp"
#include "tests/paper_store.hpp"
#include "tests/cli_run.hpp"
#include "tests/temp_file.hpp"

using namespace offrisk::testing;

namespace {

// the paper campaign as a store file (the connection closed again)
struct PaperStoreFile {
  TempFile file;
  explicit PaperStoreFile(const char* stem) : file(stem) {
    offrisk::db::Database db(file.path);
    offrisk::db::migrate(db);
    offrisk::testing::write_paper_store(db);
  }
  void exec(const std::string& sql) const {
    offrisk::db::Database db(file.path);
    db.exec(sql);
  }
};

}  // namespace

TEST_SUITE("tools/query") {
  TEST_CASE("--help of query and export succeeds and names the flags") {
    const Run q = run_offrisk("query --help");
    CHECK(q.status == 0);
    for (const char* flag : {"--set", "--sweep", "--renormalise", "--near-miss-counts", "--json"}) {
      CAPTURE(flag);
      CHECK(contains(q.out, flag));
    }
    const Run e = run_offrisk("export --help");
    CHECK(e.status == 0);
    CHECK(contains(e.out, "--dir"));
    CHECK(run_offrisk("export").status == 2);
  }

  TEST_CASE("query prints the documented keys as one JSON object with the paper's numbers") {
    const PaperStoreFile s("cli_query_json");
    const Run r = run_offrisk("query " + s.file.path + " --json");
    REQUIRE(r.status == 0);
    CHECK(r.err.empty());
    for (const char* key : {"\"probability_per_approach\"", "\"frequency_per_year\"", "\"unassessed_probability\"",
                            "\"contributions\"", "\"by_failure\"", "\"by_position\"", "\"by_wind_sector\"",
                            "\"sensitivities\"", "\"engine\": {\"p\": 0.01, \"dP_dp\"", "\"elasticity\"",
                            "\"histogram\"", "\"normal_speed\"", "\"total_speed\"", "\"lower_mps\"", "\"upper_mps\"",
                            "\"energy_exceedance\"", "\"energy_J\""}) {
      CAPTURE(key);
      CHECK(contains(r.out, key));
    }
    CHECK(near_equal(json_value(r.out, "probability_per_approach"), 0.401));
    CHECK(near_equal(json_value(r.out, "unassessed_probability"), 0.011));
    CHECK(near_equal(json_value(r.out, "frequency_per_year"), 100.25));
    CHECK(std::count(r.out.begin(), r.out.end(), '\n') == 1);
  }

  TEST_CASE("query with near misses not counted gives the collisions alone") {
    const PaperStoreFile s("cli_query_nm");
    const Run r = run_offrisk("query " + s.file.path + " --json --near-miss-counts no");
    REQUIRE(r.status == 0);
    CHECK(near_equal(json_value(r.out, "probability_per_approach"), 0.0115));
    CHECK(contains(r.out, "\"near_miss_counts\": false"));
    CHECK(run_offrisk("query " + s.file.path + " --near-miss-counts maybe").status == 2);
  }

  TEST_CASE("--set gives exactly the answer of the store with its table edited") {
    const PaperStoreFile set("cli_query_set"), edited("cli_query_edited");
    edited.exec("UPDATE failure_type SET probability_per_approach = 0.02 WHERE name = 'engine'");
    edited.exec("UPDATE failure_position SET probability = 0.5 WHERE failure = 'tug'");  // as stored: no change
    const Run a = run_offrisk("query " + set.file.path + " --json --set failure.engine=0.02");
    const Run b = run_offrisk("query " + edited.file.path + " --json");
    REQUIRE(a.status == 0);
    REQUIRE(b.status == 0);
    CHECK(a.out == b.out);
    CHECK(near_equal(json_value(a.out, "probability_per_approach"), 0.406));
    const Run unchanged = run_offrisk("query " + set.file.path + " --json");
    CHECK(unchanged.out != a.out);
  }

  TEST_CASE("a bad --set exits with status 2 and one line naming it") {
    const PaperStoreFile s("cli_query_bad");
    for (const char* bad : {"failure.nope=0.1", "failure.engine=1.5", "failure.human=0.1",
                            "failure.engine.position[0]=0.5", "climate.wind[0]=0.9", "failure.engine"}) {
      CAPTURE(bad);
      const Run r = run_offrisk("query " + s.file.path + " --set " + bad);
      CHECK(r.status == 2);
      CHECK(contains(r.err, std::string("--set ")));
      CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
      CHECK(r.out.empty());
    }
    // the same sums are accepted when renormalisation is asked for
    CHECK(run_offrisk("query " + s.file.path + " --set failure.engine.position[0]=0.5 --renormalise").status == 0);
    CHECK(run_offrisk("query " + s.file.path + " --sweep failure.engine=0:2:3").status == 2);
  }

  TEST_CASE("a missing store or a file that is not one exits with status 2 and creates nothing") {
    const TempFile missing("cli_query_missing"), out_dir("cli_query_missing_csv");
    for (const char* cmd : {"query ", "export "}) {
      CAPTURE(cmd);
      const Run r = run_offrisk(std::string(cmd) + missing.path + (cmd[0] == 'e' ? " --dir " + out_dir.path : ""));
      CHECK(r.status == 2);
      CHECK(contains(r.err, "no such file"));
      CHECK_FALSE(std::filesystem::exists(missing.path));
      CHECK_FALSE(std::filesystem::exists(missing.path + "-wal"));
      CHECK_FALSE(std::filesystem::exists(out_dir.path));  // no CSV directory either
    }
    const TempFile text("cli_query_text");
    std::ofstream(text.path) << "not a store\n";
    const Run r = run_offrisk("query " + text.path);
    CHECK(r.status == 2);
    CHECK(contains(r.err, "not an offrisk store"));
  }

  TEST_CASE("a sweep prints P against the assumption, as a table or as JSON") {
    const PaperStoreFile s("cli_query_sweep");
    const Run j = run_offrisk("query " + s.file.path + " --json --sweep failure.engine=0:0.02:3");
    REQUIRE(j.status == 0);
    CHECK(contains(j.out, "\"sweep\": \"failure.engine\""));
    CHECK(contains(j.out, "{\"value\": 0.01, \"probability_per_approach\": "));
    CHECK(near_equal(json_value(j.out.substr(j.out.find("\"value\": 0.01")), "probability_per_approach"), 0.401));
    const Run t = run_offrisk("query " + s.file.path + " --sweep failure.engine=0:0.02:3");
    REQUIRE(t.status == 0);
    CHECK(contains(t.out, "failure.engine [-]"));
    CHECK(std::count(t.out.begin(), t.out.end(), '\n') == 4);
  }

  TEST_CASE("the text summary shows P, the unassessed mass, the tables and the histogram bars") {
    const PaperStoreFile s("cli_query_text_out");
    const Run r = run_offrisk("query " + s.file.path);
    REQUIRE(r.status == 0);
    for (const char* part : {"collision probability per approach         0.401", "unassessed probability",
                             "contributions by failure", "engine@1000m", "wind from 330deg", "sensitivities",
                             "impact normal speed histogram", "0.1-0.2", "########################################",
                             ">= 2.9", "impact energy exceedance"}) {
      CAPTURE(part);
      CHECK(contains(r.out, part));
    }
  }
}

TEST_SUITE("tools/export") {
  TEST_CASE("export writes every table as CSV with its column names, round-trip doubles and NULL empty") {
    const PaperStoreFile s("cli_export");
    const std::string dir = s.file.path + ".csv.d/nested";
    const Run r = run_offrisk("export " + s.file.path + " --dir " + dir);
    REQUIRE(r.status == 0);
    for (const char* table : {"campaign", "input_file", "environment_cell", "failure_type", "failure_position",
                              "run_case", "outcome", "trace_sample", "round"}) {
      CAPTURE(table);
      CHECK(std::filesystem::exists(dir + "/" + table + ".csv"));
    }
    const std::string cells = slurp(dir + "/environment_cell.csv");
    CHECK(cells.rfind("cell_id,campaign_id,round,parent_cell_id,wind_sector,", 0) == 0);
    // schema v2's boxes and split axis follow, NULL (empty) for a cell written without them
    CHECK(contains(cells, "\r\n1,1,1,,0,0,0,12.5,300,2.5,10,310,0.5,120,0.59999999999999998,,,,,,,,,,,,,\r\n"));
    const std::string types = slurp(dir + "/failure_type.csv");
    CHECK(types == "campaign_id,name,probability_per_approach\r\n1,engine,0.01\r\n1,tug,0.02\r\n");
    // RFC 4180: a field with a comma, a quote or a line break is quoted, quotes doubled
    const std::string inputs = slurp(dir + "/input_file.csv");
    CHECK(contains(inputs, "\"name = \"\"paper, \"\"\"\"quoted\"\"\"\"\"\"\nline two\n\""));
    const std::string outcomes = slurp(dir + "/outcome.csv");
    CHECK(contains(outcomes, "max_tug_force_fraction"));
    // schema v4's conduct follows the columns of v1, in its order, in the header line
    CHECK(contains(outcomes.substr(0, outcomes.find("\r\n") + 2),
                   ",failure_time_s,abort_time_s,conduct_duration_s,telegraph_changes,engine_reversals,"
                   "tug_on_off_cycles,tug_order_changes,order_flip_backs,rudder_at_limit_s,cross_track_rms_m,"
                   "cross_track_max_m,speed_error_rms_mps,speed_error_max_mps\r\n"));
    CHECK(contains(outcomes, "\"a test outcome, with a comma\""));
    std::filesystem::remove_all(s.file.path + ".csv.d");
  }
}
