// tools/: `offrisk refine` on a store written by `offrisk run` (docs/cli.md, docs/store.md §6): a
// store of another engine model version is refused unless forced, a round adds and runs
// only new keys, and a round left unfinished is finished by the next call. Runs the built
// binary on tests/data/refine_campaign.toml (6 Cases of a fraction of a second); output goes
// to temporary files, so the test stays silent.
#include <doctest/doctest.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <unistd.h>

#include "db/database.hpp"
#include "tests/support.hpp"
#include "tests/cli_run.hpp"
#include "tests/temp_file.hpp"

using offrisk::testing::source_path;
using namespace offrisk::testing;

namespace {

std::set<std::string> keys(const std::string& db, const std::string& where = "") {
  offrisk::db::Database store(db);
  offrisk::db::Statement st(store, "SELECT case_key FROM run_case " + where);
  std::set<std::string> out;
  while (st.step()) out.insert(st.column_text(0));
  return out;
}

std::int64_t count(const std::string& db, const std::string& sql) {
  offrisk::db::Database store(db);
  offrisk::db::Statement st(store, sql);
  REQUIRE(st.step());
  return st.column_int64(0);
}

void exec(const std::string& db, const std::string& sql) {
  offrisk::db::Database store(db);
  store.exec(sql);
}

// a store of the small campaign, every Case run
void run_small(const std::string& db) {
  const Run r = run_offrisk("run " + source_path("tests/data/refine_campaign.toml") + " --db " + db + " --threads 1");
  REQUIRE(r.status == 0);
  REQUIRE(count(db, "SELECT count(*) FROM outcome") == 6);
}

// the engine failure at 100 m in the first cell, said to collide: an outcome that differs
// from its neighbours' (the real runs are all clear)
constexpr const char* kCollide =
    "UPDATE outcome SET status = 'collision' WHERE case_key = (SELECT case_key FROM run_case "
    "WHERE failure = 'engine' AND position_index = 1 ORDER BY cell_id LIMIT 1)";

}  // namespace

TEST_SUITE("tools/refine") {
  TEST_CASE("refine refuses a store of another engine model version with status 2 unless forced") {
    const TempFile db("refine_version");
    run_small(db.path);
    exec(db.path, "UPDATE campaign SET engine_version = 'offrisk-engine/0'");
    const Run refused = run_offrisk("refine " + db.path + " --threads 1");
    CHECK(refused.status == 2);
    CHECK(contains(refused.err, "engine model version 'offrisk-engine/0'"));
    CHECK(contains(refused.err, "--force"));
    CHECK(count(db.path, "SELECT count(*) FROM round WHERE probability_per_approach IS NOT NULL") == 0);
    const Run forced = run_offrisk("refine " + db.path + " --threads 1 --force --max-runs 0 --json");
    CAPTURE(forced.err);
    CHECK(forced.status == 0);
    CHECK(json_value(forced.out, "round") == 1);
    CHECK(contains(forced.out, "\"stop_rule\": \"run budget of 0 spent\""));

    const Run missing = run_offrisk("refine /nonexistent/store.db");
    CHECK(missing.status == 2);
    CHECK(contains(missing.err, "/nonexistent/store.db"));
    const Run help = run_offrisk("refine --help");
    CHECK(help.status == 0);
    for (const char* flag : {"--tolerance", "--max-runs", "--until-converged", "--threads", "--json", "--force"}) CHECK(contains(help.out, flag));
  }

  TEST_CASE("a refine round runs only new keys, and the next call finishes a round left unfinished") {
    const TempFile db("refine_round");
    run_small(db.path);
    exec(db.path, kCollide);
    const std::set<std::string> before = keys(db.path);

    const Run r = run_offrisk("refine " + db.path + " --threads 1 --json");
    CAPTURE(r.err);
    REQUIRE(r.status == 0);
    for (const char* key : {"\"round\": 2", "\"runs_added\": ", "\"probability_per_approach\": ", "\"relative_change\": "})
      CHECK(contains(r.out, key));
    const auto added = static_cast<std::size_t>(json_value(r.out, "runs_added"));
    CHECK(added > 0);
    const std::set<std::string> after = keys(db.path);
    CHECK(after.size() == before.size() + added);
    for (const std::string& k : before) CHECK(after.count(k) == 1);
    CHECK(keys(db.path, "WHERE round = 2").size() == added);
    CHECK(count(db.path, "SELECT count(*) FROM outcome") == static_cast<std::int64_t>(after.size()));
    CHECK(count(db.path, "SELECT count(*) FROM outcome WHERE status = 'collision'") >= 1);  // not run again
    CHECK(count(db.path, "SELECT count(*) FROM outcome WHERE status = 'collision' AND case_key = (SELECT case_key "
                         "FROM run_case WHERE failure = 'engine' AND position_index = 1 AND round = 1 ORDER BY "
                         "cell_id LIMIT 1)") == 1);  // kCollide's own Case kept its stored outcome
    CHECK(count(db.path, "SELECT cases_added FROM round WHERE round = 2") == static_cast<std::int64_t>(added));
    CHECK(count(db.path, "SELECT count(*) FROM round WHERE probability_per_approach IS NULL") == 0);
    // the query shows P by round, as JSON and as a table
    const Run q = run_offrisk("query " + db.path + " --json");
    REQUIRE(q.status == 0);
    CHECK(contains(q.out, "\"rounds\": [{\"round\": 1, \"cases_added\": "));
    CHECK(contains(q.out, "{\"round\": 2, \"cases_added\": " + std::to_string(added)));
    const Run text = run_offrisk("query " + db.path);
    REQUIRE(text.status == 0);
    CHECK(contains(text.out, "P by refinement round"));

    // as if killed before the last batch of round 2 committed
    exec(db.path,
         "DELETE FROM trace_sample WHERE case_key = (SELECT max(case_key) FROM run_case WHERE round = 2);"
         "DELETE FROM outcome WHERE case_key = (SELECT max(case_key) FROM run_case WHERE round = 2);"
         "UPDATE round SET probability_per_approach = NULL WHERE round = 2");
    const Run resumed = run_offrisk("refine " + db.path + " --threads 1 --max-runs 0 --json");
    CAPTURE(resumed.err);
    CHECK(resumed.status == 0);
    CHECK(json_value(resumed.out, "round") == 2);
    CHECK(json_value(resumed.out, "runs_added") == 1);
    CHECK(count(db.path, "SELECT count(*) FROM outcome") == static_cast<std::int64_t>(after.size()));
    CHECK(count(db.path, "SELECT count(*) FROM round WHERE probability_per_approach IS NULL") == 0);
  }
}
