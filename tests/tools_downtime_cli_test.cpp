// tools/: the weather-downtime campaign through the built binary (issue 14, item 5):
// `offrisk run DOWNTIME.toml --db F` stores bit-identical results on one thread and on two
// and after an interrupted run is run again (kill -9, or results lost); `offrisk query F`
// gives the operability of the stored extremes and what-if limits without a run; bad
// inputs exit 2 with file:line:col and create or change no store; a stale store is
// refused untouched. Runs the binary (posix_spawn, output to temporary files: silent) and
// reads the stores with the SQLite C API, as a user would.
#include <doctest/doctest.h>

#include <sqlite3.h>

#include <chrono>
#include <csignal>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

#include "tests/child_process.hpp"
#include "tests/cli_run.hpp"
#include "tests/support.hpp"
#include "tests/temp_file.hpp"

using offrisk::testing::contains;
using offrisk::testing::Run;
using offrisk::testing::child::Child;
using offrisk::testing::child::Connection;
using offrisk::testing::child::count;
using offrisk::testing::child::run_offrisk;
using offrisk::testing::json_value;
using offrisk::testing::slurp;
using offrisk::testing::source_path;
using offrisk::testing::TempFile;

namespace {

std::string data(const std::string& name) { return source_path("tests/data/downtime/" + name); }
const std::string kSmall = data("small.toml");  // 8 sea states of 600 s
const std::string kSlow = data("slow.toml");    // the same 8 of 3600 s: long enough to be killed part way
constexpr std::int64_t kStates = 8;

// what two stores must share bit for bit: the sea states and every result
std::vector<std::string> results(const std::string& store) {
  const Connection c(store);
  std::vector<std::string> r = c.rows("SELECT * FROM sea_state ORDER BY case_key");
  for (std::string& row : c.rows("SELECT * FROM sea_state_result ORDER BY case_key")) r.push_back(std::move(row));
  return r;
}

std::vector<std::string> uninterrupted(const std::string& file) {
  const TempFile store("dt_reference");
  const Run r = run_offrisk({"run", file, "--db", store.path, "--threads", "2", "--json"});
  REQUIRE(r.status == 0);
  REQUIRE(count(store.path, "SELECT count(*) FROM sea_state_result") == kStates);
  return results(store.path);
}

// the downtime file at path with its offloading case named by absolute path, written to out
void rewritten(const std::string& from, const std::string& out, const std::string& old_text, const std::string& new_text) {
  std::string s = slurp(from);
  const std::string rel = "\"../../../scenarios/offloading/";
  s.replace(s.find(rel), rel.size(), "\"" + source_path("scenarios/offloading/"));
  if (!old_text.empty()) s.replace(s.find(old_text), old_text.size(), new_text);
  std::ofstream(out) << s;
}

}  // namespace

TEST_SUITE("downtime/cli") {
  TEST_CASE("one thread and two store bit-identical sea-state results, and a second run runs nothing") {
    const TempFile one("dt_one"), two("dt_two");
    const Run a = run_offrisk({"run", kSmall, "--db", one.path, "--threads", "1", "--batch", "3", "--json"});
    REQUIRE(a.status == 0);
    CHECK(contains(a.out, "\"sea_states_this_time\": 8,"));
    CHECK(contains(a.out, "\"complete\": true"));
    const Run b = run_offrisk({"run", kSmall, "--db", two.path, "--threads", "2", "--json"});
    REQUIRE(b.status == 0);
    CHECK(count(one.path, "SELECT count(*) FROM sea_state") == kStates);
    CHECK(count(one.path, "SELECT count(*) FROM sea_state_result") == kStates);
    CHECK(results(one.path) == results(two.path));
    // the inputs are in the store, the downtime file first, then the case and its files
    CHECK(count(one.path, "SELECT count(*) FROM downtime_input_file") == 8);
    CHECK(Connection(one.path).rows("SELECT path FROM downtime_input_file ORDER BY rowid LIMIT 1") ==
          std::vector<std::string>{std::filesystem::path(kSmall).lexically_normal().string() + "|"});
    const std::string before = slurp(one.path);
    const Run again = run_offrisk({"run", kSmall, "--db", one.path, "--json"});
    CHECK(again.status == 0);
    CHECK(contains(again.out, "\"sea_states_this_time\": 0,"));
    CHECK(results(one.path) == results(two.path));
  }

  TEST_CASE("results lost from a store are run again and come back bit for bit") {
    const std::vector<std::string> reference = uninterrupted(kSmall);
    const TempFile store("dt_resumed");
    REQUIRE(run_offrisk({"run", kSmall, "--db", store.path, "--threads", "1"}).status == 0);
    {
      const Connection c(store.path, SQLITE_OPEN_READWRITE);
      CHECK(c.rows("DELETE FROM sea_state_result WHERE rowid % 3 != 0").empty());
    }
    const std::int64_t kept = count(store.path, "SELECT count(*) FROM sea_state_result");
    REQUIRE(kept < kStates);
    const Run r = run_offrisk({"run", kSmall, "--db", store.path, "--threads", "2", "--json"});
    CHECK(r.status == 0);
    CHECK(contains(r.out, "\"sea_states_this_time\": " + std::to_string(kStates - kept) + ","));
    CHECK(results(store.path) == reference);
  }

  TEST_CASE("a run killed with kill -9 part way loses at most its batch in flight, and run again stores what an uninterrupted run stores") {
    const std::vector<std::string> reference = uninterrupted(kSlow);
    bool part_way = false;
    for (int attempt = 0; attempt < 5 && !part_way; ++attempt) {
      const TempFile store("dt_killed");
      Child child({"run", kSlow, "--db", store.path, "--threads", "1", "--batch", "2"});
      int raw = 0;
      bool finished = false;
      for (;;) {
        if (child.ended(raw)) {
          finished = true;
          break;
        }
        const std::int64_t n = count(store.path, "SELECT count(*) FROM sea_state_result");
        if (n > 0 && n < kStates) {
          kill(child.pid, SIGKILL);
          break;
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(1));
      }
      if (finished) continue;
      const Run killed = child.wait();
      const std::int64_t kept = count(store.path, "SELECT count(*) FROM sea_state_result");
      if (kept == kStates) continue;  // the last batch landed first: try again
      part_way = true;
      CHECK(killed.status == -1);
      CHECK(kept % 2 == 0);  // whole batches
      CHECK(Connection(store.path, SQLITE_OPEN_READWRITE).rows("PRAGMA integrity_check") == std::vector<std::string>{"ok|"});
      const Run again = run_offrisk({"run", kSlow, "--db", store.path, "--threads", "2", "--json"});
      CHECK(again.status == 0);
      CHECK(contains(again.out, "\"sea_states_this_time\": " + std::to_string(kStates - kept) + ","));
      CHECK(results(store.path) == reference);
    }
    CHECK(part_way);
  }

  TEST_CASE("query gives the operability of the stored extremes against the stored limits, and what-if limits without a run") {
    const TempFile store("dt_query");
    REQUIRE(run_offrisk({"run", kSmall, "--db", store.path}).status == 0);
    const std::string before = slurp(store.path);
    // the operability by hand from the stored rows: p of the completed runs within the stored limits (950 kN, 2 deg)
    const Connection c(store.path);
    const auto sum = [&](const std::string& where) {
      const std::vector<std::string> r =
          c.rows("SELECT total(s.probability) FROM sea_state s JOIN sea_state_result r USING (case_key), downtime_campaign d "
                 "WHERE " + where);
      REQUIRE(r.size() == 1);
      double x = 0.0;
      std::uint64_t bits = std::stoull(r[0].substr(1, 16), nullptr, 16);
      std::memcpy(&x, &bits, sizeof x);
      return x;
    };
    const double within =
        sum("r.status = 'completed' AND r.max_tension_N <= d.max_tension_N AND r.yaw_amplitude_rad <= d.max_yaw_amplitude_rad");
    const double outside =
        sum("r.status = 'hawser_broken' OR r.max_tension_N > d.max_tension_N OR r.yaw_amplitude_rad > d.max_yaw_amplitude_rad");
    CHECK(within > 0.0);   // the small campaign has sea states on both sides of its limits
    CHECK(outside > 0.0);
    const Run q = run_offrisk({"query", store.path, "--json"});
    REQUIRE(q.status == 0);
    CHECK(json_value(q.out, "operability") == doctest::Approx(within).epsilon(1e-12));
    CHECK(json_value(q.out, "downtime") == doctest::Approx(outside).epsilon(1e-12));
    CHECK(json_value(q.out, "downtime_h_per_year") == doctest::Approx(outside * 8766.0).epsilon(1e-12));
    CHECK(json_value(q.out, "offloadings_affected_per_year") == doctest::Approx(outside * 50.0).epsilon(1e-12));
    const Run text = run_offrisk({"query", store.path});
    CHECK(text.status == 0);
    CHECK(contains(text.out, "operability: "));
    CHECK(contains(text.out, "exceeds"));
    // what-if: limits no sea state reaches (the hawser held in every run of this campaign), and one every one exceeds
    const Run all = run_offrisk({"query", store.path, "--max-tension-kN", "1e9", "--max-yaw-deg", "180", "--json"});
    REQUIRE(all.status == 0);
    CHECK(json_value(all.out, "operability") == doctest::Approx(1.0).epsilon(1e-12));
    CHECK(contains(all.out, "\"what_if\": true"));
    const Run none = run_offrisk({"query", store.path, "--max-tension-kN", "1", "--json"});
    REQUIRE(none.status == 0);
    CHECK(json_value(none.out, "operability") == 0.0);
    CHECK(slurp(store.path) == before);  // the query wrote nothing
    // no HTML report of a downtime store yet: refused (2; 1 in a build without the chart libraries), nothing written
    const std::string html = store.path + ".html";
    const Run report = run_offrisk({"report", store.path, "--html", html});
    CHECK(report.status != 0);
    CHECK_FALSE(std::filesystem::exists(html));
    // the risk query's flags are refused on a downtime store, and the downtime flags on a missing one
    CHECK(run_offrisk({"query", store.path, "--set", "failure.engine=0.1"}).status == 2);
    CHECK(run_offrisk({"query", "/nonexistent/x.db", "--max-yaw-deg", "5"}).status == 2);
  }

  TEST_CASE("a bad downtime file exits 2 with file:line:col, and creates or changes no store") {
    const TempFile good("dt_good");
    REQUIRE(run_offrisk({"run", kSmall, "--db", good.path}).status == 0);
    const std::string before = slurp(good.path);
    struct Bad {
      const char* file;
      std::string says;
    };
    for (const Bad& b : {Bad{"bad_sum.toml", data("bad_sum.toml") + ":23:14: scatter.sea_states: probabilities do not sum "
                                                                      "to 1 (got 1.1, expected 1 within probability_tolerance = 0.001)"},
                         Bad{"bad_negative_hs.toml", data("bad_negative_hs.toml") +
                                                         ":25:4: scatter.sea_states[1][0]: out of range (got -1, expected >= 0)"},
                         Bad{"bad_limit_key.toml", data("bad_limit_key.toml") + ":16:1: limits.max_fender_force_kN: unknown key"}}) {
      CAPTURE(b.file);
      const TempFile fresh("dt_never");
      const Run r = run_offrisk({"run", data(b.file), "--db", fresh.path});
      CHECK(r.status == 2);
      CAPTURE(r.err);
      CHECK(contains(r.err, b.says));
      for (const char* suffix : {"", "-wal", "-shm", "-journal"}) CHECK_FALSE(std::filesystem::exists(fresh.path + suffix));
      CHECK(run_offrisk({"run", data(b.file), "--db", good.path}).status == 2);
      CHECK(slurp(good.path) == before);
      const Run v = run_offrisk({"validate", data(b.file)});
      CHECK(v.status == 2);
      CHECK(contains(v.err, b.says));
    }
    const Run ok = run_offrisk({"validate", kSmall, source_path("scenarios/downtime/west_africa_tandem.toml"),
                            source_path("scenarios/downtime/turret_tandem.toml")});
    CHECK(ok.status == 0);
    CHECK(contains(ok.out, "ok: 3 file(s), no problems"));
  }

  TEST_CASE("a store of other inputs or another engine is refused with exit 2 and left as it was, and no other campaign kind is written into it") {
    const TempFile store("dt_stale");
    REQUIRE(run_offrisk({"run", kSmall, "--db", store.path}).status == 0);
    const std::string before = slurp(store.path);
    const std::string other = store.path + ".toml";
    rewritten(kSmall, other, "max_yaw_amplitude_deg = 2.0", "max_yaw_amplitude_deg = 3.0");
    const Run r = run_offrisk({"run", other, "--db", store.path});
    std::filesystem::remove(other);
    CHECK(r.status == 2);
    CHECK(contains(r.err, "the store holds another downtime campaign"));
    CHECK(slurp(store.path) == before);
    {
      const Connection c(store.path, SQLITE_OPEN_READWRITE);
      CHECK(c.rows("UPDATE downtime_campaign SET engine_version = 'offrisk-engine/0'").empty());
      CHECK(c.rows("DELETE FROM sea_state_result WHERE rowid % 2 = 0").empty());
    }
    const std::vector<std::string> kept = results(store.path);
    const Run e = run_offrisk({"run", kSmall, "--db", store.path});
    CHECK(e.status == 2);
    CHECK(contains(e.err, "the store was made by another engine"));
    CHECK(results(store.path) == kept);
    // a risk campaign or a limits study is not written into a downtime store
    CHECK(run_offrisk({"run", source_path("tests/data/small_campaign.toml"), "--db", store.path}).status == 2);
    CHECK(run_offrisk({"limits", source_path("tests/data/limits_small.toml"), "--db", store.path}).status == 2);
    CHECK(count(store.path, "SELECT count(*) FROM campaign") == 0);
    CHECK(count(store.path, "SELECT count(*) FROM limit_study") == 0);
    CHECK(results(store.path) == kept);
  }

  TEST_CASE("a sea state whose hawser parts is stored with its status and counted as downtime, never dropped") {
    const TempFile store("dt_broken");
    const Run r = run_offrisk({"run", data("broken.toml"), "--db", store.path, "--json"});
    REQUIRE(r.status == 0);
    CHECK(contains(r.out, "\"hawser_broken_this_time\": 1,"));
    CHECK(count(store.path, "SELECT count(*) FROM sea_state_result") == 2);
    CHECK(count(store.path, "SELECT count(*) FROM sea_state_result WHERE status = 'hawser_broken' AND hawser_broken = 1 "
                            "AND break_time_s IS NOT NULL") == 1);
    const Run q = run_offrisk({"query", store.path, "--json"});
    REQUIRE(q.status == 0);
    CHECK(json_value(q.out, "hawser_broken") == 0.5);
    CHECK(json_value(q.out, "operability") == 0.5);
    CHECK(contains(q.out, "\"exceeds\": [\"hawser_broken\""));
    // no limit makes a parted hawser operable
    const Run all = run_offrisk({"query", store.path, "--max-tension-kN", "1e9", "--max-yaw-deg", "180", "--json"});
    CHECK(json_value(all.out, "operability") == 0.5);
  }
}
