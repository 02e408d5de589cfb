// tests/: what the campaign tests share (tools_campaign_test.cpp, the grid, and
// tools_campaign_sampled_test.cpp, the sampled Cases): the bundled small campaigns, what
// two stores of them must share, the checks of a complete store, and runs stopped part way
// (offrisk as a child process and the store connection: tests/child_process.hpp).
#pragma once

#include <doctest/doctest.h>

#include <chrono>
#include <csignal>
#include <cstdint>
#include <string>
#include <thread>
#include <vector>

#include "tests/child_process.hpp"
#include "tests/cli_run.hpp"
#include "tests/support.hpp"
#include "tests/temp_file.hpp"

namespace offrisk::testing::campaign {

// (declared here, so that a test's `using namespace campaign` sees them too)
using offrisk::testing::contains;
using offrisk::testing::Run;
using offrisk::testing::slurp;
using namespace offrisk::testing::child;

constexpr std::int64_t kCases = 56;  // small_campaign.toml: 8 environments x (1 + 3 x 2)

inline std::string data_file(const std::string& name) { return source_path("tests/data/" + name); }
inline const std::string kSmall = data_file("small_campaign.toml");
inline const std::string kDiverging = data_file("small_campaign_diverging.toml");
// small_sampled_campaign.toml: the small campaign's 56 grid Cases, then 2 replicates x 32
// importance-sampled Cases (docs/store.md §10)
inline const std::string kSampled = data_file("small_sampled_campaign.toml");
constexpr std::int64_t kSampledCases = 64;
inline const std::string kAdaptive = data_file("small_adaptive_campaign.toml");
constexpr std::int64_t kAdaptiveCases = 96;  // 3 replicates of 32
// small_sampled_gust_campaign.toml: the same counts, in gusts, each sampled Case its own
// gust realisation ([sampling] realisations, risk/sampled_matrix.hpp u_10)
inline const std::string kSampledGusts = data_file("small_sampled_gust_campaign.toml");

// what the tests compare between two stores: every column of every Outcome and trace sample
inline std::vector<std::string> results(const std::string& store) {
  const Connection c(store);
  std::vector<std::string> r = c.rows("SELECT * FROM outcome ORDER BY case_key");
  for (std::string& row : c.rows("SELECT * FROM trace_sample ORDER BY case_key, time_s")) r.push_back(std::move(row));
  return r;
}

// the Outcomes of an uninterrupted run of the small campaign (2 threads, default batches)
inline std::vector<std::string> uninterrupted_results() {
  const TempFile store("uninterrupted");
  const Run r = run_offrisk({"run", kSmall, "--db", store.path, "--threads", "2", "--json"});
  REQUIRE(r.status == 0);
  return results(store.path);
}

// every key of the matrix has exactly one Outcome
inline void check_complete(const std::string& store) {
  CHECK(count(store, "SELECT count(*) FROM run_case") == kCases);
  CHECK(count(store, "SELECT count(*) FROM outcome") == kCases);
  CHECK(count(store, "SELECT count(DISTINCT case_key) FROM outcome") == kCases);
  CHECK(count(store, "SELECT count(*) FROM run_case WHERE case_key NOT IN (SELECT case_key FROM outcome)") == 0);
}

// Starts the small campaign in small batches on one thread, waits until the store holds
// some Outcomes but not all (read through a read-only connection while the child writes),
// then sends it sig. part_way is false when the child finished before the signal could
// stop it part way (the caller then tries again on a fresh store).
struct Interrupted {
  bool part_way = false;
  Run run;
};
inline Interrupted interrupt_part_way(const std::string& store, int sig) {
  Child child({"run", kSmall, "--db", store, "--threads", "1", "--batch", "4", "--json"});
  int raw = 0;
  for (;;) {
    if (child.ended(raw)) return {false, child.wait(raw)};  // done before we saw it part way
    const Connection reader(store);
    const std::int64_t n = reader.number("SELECT count(*) FROM outcome");
    if (n > 0 && n < kCases) {
      // the store opens while the campaign writes to it, and is in WAL mode
      CHECK(reader.rows("PRAGMA journal_mode") == std::vector<std::string>{"wal|"});
      kill(child.pid, sig);
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  Interrupted got{true, child.wait()};
  got.part_way = count(store, "SELECT count(*) FROM outcome") < kCases;
  return got;
}

// what a sampled store adds: every sample_case row, bit for bit
inline std::vector<std::string> sampled_results(const std::string& store) {
  std::vector<std::string> r = results(store);
  for (std::string& row : Connection(store).rows("SELECT * FROM sample_case ORDER BY case_key")) r.push_back(std::move(row));
  return r;
}

inline void check_sampled_complete(const std::string& store) {
  CHECK(count(store, "SELECT count(*) FROM run_case") == kCases + kSampledCases);
  CHECK(count(store, "SELECT count(*) FROM sample_case") == kSampledCases);
  CHECK(count(store, "SELECT count(*) FROM outcome") == kCases + kSampledCases);
  CHECK(count(store, "SELECT count(*) FROM leaf_case") == kCases);  // the grid's P leaves the sampled Cases out
}

// Runs `args` (a `run` into `store`) and kills it with kill -9 once the store holds more
// than `after` and fewer than `total` outcomes; a run that finished before it could be
// stopped there is tried again on an emptied store, up to five times. True: the store
// holds what the kill left, part way.
inline bool killed_part_way(const std::vector<std::string>& args, const TempFile& store, std::int64_t after,
                     std::int64_t total) {
  for (int attempt = 0; attempt < 5; ++attempt) {
    store.remove_all();
    Child child(args);
    int raw = 0;
    bool ended = false;
    for (;;) {
      if (child.ended(raw)) {
        ended = true;
        break;
      }
      const std::int64_t n = Connection(store.path).number("SELECT count(*) FROM outcome");
      if (n > after && n < total) {
        kill(child.pid, SIGKILL);
        break;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    if (ended) continue;
    child.wait();
    if (count(store.path, "SELECT count(*) FROM outcome") < total) return true;
  }
  return false;
}

}  // namespace offrisk::testing::campaign
