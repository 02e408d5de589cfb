// tools/: `offrisk run` on a small campaign (issue 5, "Must hold"; docs/store.md §3-4):
// 1 thread and 4 threads store bit-identical Outcomes; a run killed with kill -9 or
// stopped with Ctrl-C part way and run again stores what an uninterrupted run stores, each
// key once; the store opens read-only while a campaign writes to it, and is intact after a
// kill; a diverging Case is stored with its status and reason; a bad campaign file creates
// or touches no store. Runs the built binary (posix_spawn, output to temporary files, so
// the test stays silent) and reads the stores with the SQLite C API, as a user would.
#include <doctest/doctest.h>

#include <csignal>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "tests/campaign_child.hpp"
#include "tests/temp_file.hpp"

using namespace offrisk::testing::campaign;
using offrisk::testing::TempFile;

TEST_SUITE("tools/campaign") {
  TEST_CASE("one thread and four threads store bit-identical outcomes and traces") {
    const TempFile one("one_thread"), four("four_threads");
    const Run r1 = run_offrisk({"run", kSmall, "--db", one.path, "--threads", "1", "--json"});
    const Run r4 = run_offrisk({"run", kSmall, "--db", four.path, "--threads", "4", "--batch", "5", "--json"});
    REQUIRE(r1.status == 0);
    REQUIRE(r4.status == 0);
    CHECK(contains(r1.out, "\"runs_this_time\": 56"));
    check_complete(one.path);
    const std::vector<std::string> a = results(one.path), b = results(four.path);
    CHECK(a.size() > static_cast<std::size_t>(kCases));  // some Case left a trace: traces are compared too
    CHECK(a == b);
    // the campaign is not trivial: its Outcomes differ in status
    CHECK(count(one.path, "SELECT count(DISTINCT status) FROM outcome") > 1);
  }

#ifdef OFFRISK_MPIRUN
  TEST_CASE("two MPI ranks store the outcomes and traces of a one-thread run, bit for bit") {
    // as CI runs it (issue 5): rank 0 writes, rank 1 computes blocks of 5 with 2 threads
    const TempFile one("one_thread"), mpi("mpi_ranks");
    const Run r1 = run_offrisk({"run", kSmall, "--db", one.path, "--threads", "1", "--json"});
    setenv("ASAN_OPTIONS", "detect_leaks=0", 1);  // OpenMPI keeps its allocations to exit
    const Run rm = Child(OFFRISK_MPIRUN, {"--allow-run-as-root", "--oversubscribe", "--bind-to", "none", "-np", "2",
                                         OFFRISK_BINARY, "run", kSmall, "--db", mpi.path, "--threads", "2", "--batch", "5",
                                         "--json"}).wait();
    REQUIRE(r1.status == 0);
    INFO(rm.err);
    REQUIRE(rm.status == 0);
    CHECK(contains(rm.out, "\"ranks\": 2"));
    check_complete(mpi.path);
    const std::vector<std::string> a = results(one.path), b = results(mpi.path);
    CHECK(a.size() > static_cast<std::size_t>(kCases));
    CHECK(a == b);
  }
#endif

  TEST_CASE("a run killed with kill -9 part way and run again stores the outcomes of an uninterrupted run, each key once") {
    const std::vector<std::string> reference = uninterrupted_results();
    bool part_way = false;
    for (int attempt = 0; attempt < 5 && !part_way; ++attempt) {
      const TempFile store("killed");
      const Interrupted k = interrupt_part_way(store.path, SIGKILL);
      if (!k.part_way) continue;  // it finished before the kill landed: try a fresh store
      part_way = true;
      CHECK(k.run.status == -1);  // killed, not exited
      const std::int64_t kept = count(store.path, "SELECT count(*) FROM outcome");
      CHECK(Connection(store.path, SQLITE_OPEN_READWRITE).rows("PRAGMA integrity_check") ==  // as `sqlite3 runs.db` opens it
            std::vector<std::string>{"ok|"});
      CHECK(kept > 0);
      CHECK(kept % 4 == 0);  // whole batches of 4: the kill lost at most the batch in flight
      const Run again = run_offrisk({"run", kSmall, "--db", store.path, "--threads", "2", "--json"});
      CHECK(again.status == 0);
      CHECK(contains(again.out, "\"runs_this_time\": " + std::to_string(kCases - kept) + ","));
      check_complete(store.path);
      CHECK(results(store.path) == reference);
    }
    CHECK(part_way);
  }

  TEST_CASE("Ctrl-C part way exits with status 3 after committing whole batches, and a rerun completes with the same outcomes") {
    const std::vector<std::string> reference = uninterrupted_results();
    bool part_way = false;
    for (int attempt = 0; attempt < 5 && !part_way; ++attempt) {
      const TempFile store("interrupted");
      const Interrupted k = interrupt_part_way(store.path, SIGINT);
      if (!k.part_way) continue;  // the last batch was already under way: try a fresh store
      part_way = true;
      CHECK(k.run.status == 3);
      CHECK(contains(k.run.out, "\"complete\": false"));
      CHECK(contains(k.run.err, "incomplete"));
      CHECK(Connection(store.path, SQLITE_OPEN_READWRITE).rows("PRAGMA integrity_check") == std::vector<std::string>{"ok|"});
      const std::int64_t kept = count(store.path, "SELECT count(*) FROM outcome");
      CHECK(kept % 4 == 0);
      CHECK(contains(k.run.out, "\"runs_this_time\": " + std::to_string(kept) + ","));
      const Run again = run_offrisk({"run", kSmall, "--db", store.path, "--json"});
      CHECK(again.status == 0);
      CHECK(contains(again.out, "\"complete\": true"));
      check_complete(store.path);
      CHECK(results(store.path) == reference);
    }
    CHECK(part_way);
  }

  TEST_CASE("a bad campaign file exits with status 2 and a file:line:col message, and creates or touches no store") {
    const TempFile good("good");
    REQUIRE(run_offrisk({"run", kDiverging, "--db", good.path}).status == 0);  // the cheaper campaign: half its Cases end at once
    const std::string before = slurp(good.path);
    REQUIRE(!before.empty());
    struct Bad {
      const char* file;
      std::string says;
    };
    for (const Bad& b : {Bad{"bad_campaign_negative_probability.toml",
                             data_file("bad_campaign_negative_probability.toml") +
                                 ":50:28: failure[0].probability_per_approach: out of range (got -0.001, expected in [0, 1])"},
                         Bad{"bad_campaign_sectors_sum.toml", data_file("bad_campaign_sectors_sum.toml") +
                                                                  ":35:15: climate.wind.probability: probabilities do not sum to 1"},
                         Bad{"bad_campaign_unknown_failure.toml",
                             data_file("bad_campaign_unknown_failure.toml") + ":55:8: failure[1].type: not a valid choice"},
                         Bad{"bad_campaign_missing_scenario.toml", data_file("no_such_scenario.toml") + ":0:0: cannot open"},
                         Bad{"bad_campaign_unknown_vessel.toml", "no_such_vessel.toml:0:0: cannot open"},
                         Bad{"bad_campaign_sampling.toml", data_file("bad_campaign_sampling.toml") +
                                                               ":49:23: sampling.samples_per_stratum: not a power of two (got 6"},
                         Bad{"bad_campaign_sampling_realisations.toml",
                             data_file("bad_campaign_sampling_realisations.toml") +
                                 ":53:16: sampling.realisations: nothing to realise"}}) {
      CAPTURE(b.file);
      const TempFile fresh("never_created");
      const Run r = run_offrisk({"run", data_file(b.file), "--db", fresh.path});
      CHECK(r.status == 2);
      CHECK(contains(r.err, b.says));
      CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
      for (const char* suffix : {"", "-wal", "-shm", "-journal"}) CHECK_FALSE(std::filesystem::exists(fresh.path + suffix));
      const Run on_good = run_offrisk({"run", data_file(b.file), "--db", good.path});
      CHECK(on_good.status == 2);
      CHECK(slurp(good.path) == before);
      CHECK_FALSE(std::filesystem::exists(good.path + "-wal"));
    }
  }

  TEST_CASE("a --db or refine store that is not an offrisk store exits with status 2 and changes no file") {
    const TempFile text("text_file"), foreign("foreign_sqlite"), empty("empty_file");
    { std::ofstream(text.path) << "name,value\nwind,25\n"; }
    {
      const Connection c(foreign.path, SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE);  // another program's database
      CHECK(c.rows("CREATE TABLE readings (t REAL, v REAL)").empty());
      CHECK(c.rows("INSERT INTO readings VALUES (1.0, 2.0)").empty());
    }
    { std::ofstream{empty.path}; }
    struct Bad {
      std::string path, says;
    };
    for (const Bad& b : {Bad{text.path, "not an offrisk store (got a file SQLite cannot read as a database"},
                         Bad{foreign.path, "not an offrisk store (got an SQLite database with 1 tables and no offrisk schema"},
                         Bad{"/nonexistent_offrisk_dir/x.db", "no such directory (got '/nonexistent_offrisk_dir'"},
                         Bad{std::filesystem::temp_directory_path().string(), "not a regular file"}}) {
      CAPTURE(b.path);
      const bool existed = std::filesystem::exists(b.path);
      const std::string before = existed && std::filesystem::is_regular_file(b.path) ? slurp(b.path) : "";
      const Run r = run_offrisk({"run", kDiverging, "--db", b.path});
      CHECK(r.status == 2);
      CHECK(contains(r.err, "--db " + b.path + ": " + b.says));
      CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
      const Run refine = run_offrisk({"refine", b.path});
      CHECK(refine.status == 2);
      CHECK(std::count(refine.err.begin(), refine.err.end(), '\n') == 1);
      CHECK(std::filesystem::exists(b.path) == existed);
      if (existed && std::filesystem::is_regular_file(b.path)) CHECK(slurp(b.path) == before);
      for (const char* suffix : {"-wal", "-shm", "-journal"}) CHECK_FALSE(std::filesystem::exists(b.path + suffix));
    }
    // an empty file is a new store to run into, and no store to refine
    const Run refine_empty = run_offrisk({"refine", empty.path});
    CHECK(refine_empty.status == 2);
    CHECK(contains(refine_empty.err, empty.path + ": the store holds no campaign"));
    CHECK(std::filesystem::file_size(empty.path) == 0);
  }

  TEST_CASE("a diverging Case is stored with its status and reason, and the campaign completes") {
    const TempFile store("diverging");
    const Run r = run_offrisk({"run", kDiverging, "--db", store.path, "--json"});
    CAPTURE(r.err);
    REQUIRE(r.status == 0);
    CHECK(contains(r.out, "\"complete\": true"));
    check_complete(store.path);
    const std::int64_t diverged = count(store.path, "SELECT count(*) FROM outcome WHERE status = 'diverged'");
    CHECK(diverged == kCases / 2);  // the absurd wind sector's Cases, all of them
    CHECK(count(store.path, "SELECT count(*) FROM outcome WHERE status = 'diverged' AND reason <> ''") == diverged);
    CHECK(count(store.path, "SELECT count(*) FROM outcome o JOIN run_case USING (case_key) JOIN environment_cell e "
                            "USING (cell_id) WHERE o.status = 'diverged' AND e.wind_sector <> 1") == 0);
    CHECK(count(store.path, "SELECT count(DISTINCT status) FROM outcome WHERE status <> 'diverged'") >= 1);
  }

  TEST_CASE("running again on a complete store runs nothing, and a store of another campaign is refused untouched") {
    const TempFile store("complete");
    REQUIRE(run_offrisk({"run", kDiverging, "--db", store.path}).status == 0);
    const std::vector<std::string> first = results(store.path);
    const Run again = run_offrisk({"run", kDiverging, "--db", store.path, "--json"});
    CHECK(again.status == 0);
    CHECK(contains(again.out, "\"runs_this_time\": 0,"));
    CHECK(contains(again.out, "\"complete\": true"));
    CHECK(results(store.path) == first);

    const std::string before = slurp(store.path);
    const Run other = run_offrisk({"run", kSmall, "--db", store.path, "--json"});
    CHECK(other.status == 2);
    CHECK(contains(other.err, "--db " + store.path + ": the store holds another campaign"));
    CHECK(std::count(other.err.begin(), other.err.end(), '\n') == 1);
    CHECK(slurp(store.path) == before);
    CHECK(results(store.path) == first);
  }

  TEST_CASE("an incomplete store made by another engine version is refused untouched, so two engines' Outcomes never mix") {
    const TempFile store("other_engine");
    REQUIRE(run_offrisk({"run", kDiverging, "--db", store.path}).status == 0);
    {
      const Connection c(store.path, SQLITE_OPEN_READWRITE);  // an older engine's store, half done
      CHECK(c.rows("UPDATE campaign SET engine_version = 'offrisk-engine/0'").empty());
      CHECK(c.rows("DELETE FROM outcome WHERE case_key NOT IN (SELECT case_key FROM trace_sample) AND rowid % 2 = 0").empty());
    }
    const std::int64_t kept = count(store.path, "SELECT count(*) FROM outcome");
    REQUIRE(kept < kCases);
    const std::string before = slurp(store.path);
    const Run r = run_offrisk({"run", kDiverging, "--db", store.path, "--json"});
    CHECK(r.status == 2);
    CHECK(contains(r.err, "--db " + store.path + ": the store was made by another engine (got offrisk-engine/0, expected "));
    CHECK(slurp(store.path) == before);
    CHECK(count(store.path, "SELECT count(*) FROM outcome") == kept);
  }
}
