// tests/: what the campaign tests share (tools_campaign_test.cpp, the grid, and
// tools_campaign_sampled_test.cpp, the sampled Cases): offrisk started as a child process
// (posix_spawn, its output to temporary files, so that the tests stay silent), the
// bundled small campaigns, a connection to a store as a user's `sqlite3` would open it, and
// the checks of a complete store.
#pragma once

#include <doctest/doctest.h>

#include <sqlite3.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>
#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include "tests/support.hpp"
#include "tests/temp_file.hpp"

extern char** environ;

namespace offrisk::testing::campaign {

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

inline bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

inline std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

struct Run {
  int status;  // the exit status; -1 when the child did not exit (killed by a signal)
  std::string out, err;
};

// offrisk started in the background, its stdout and stderr going to temporary files
// (TempFile: a unique path under /tmp, removed with the Child)
struct Child {
  pid_t pid = -1;
  TempFile out{"stdout"}, err{"stderr"};

  explicit Child(const std::vector<std::string>& args) : Child(OFFRISK_BINARY, args) {}
  // own_group: the child leads a process group of its own (kill(-pid, ...) reaches the
  // whole MPI job: mpirun and its ranks)
  Child(const std::string& program, const std::vector<std::string>& args, bool own_group = false) {
    std::vector<std::string> argv_text{program};
    argv_text.insert(argv_text.end(), args.begin(), args.end());
    std::vector<char*> argv;
    for (std::string& a : argv_text) argv.push_back(a.data());
    argv.push_back(nullptr);
    posix_spawn_file_actions_t files;
    posix_spawn_file_actions_init(&files);
    posix_spawn_file_actions_addopen(&files, 1, out.path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_addopen(&files, 2, err.path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawnattr_t attr;
    posix_spawnattr_init(&attr);
    if (own_group) {
      posix_spawnattr_setpgroup(&attr, 0);
      posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETPGROUP);
    }
    const int rc = posix_spawn(&pid, argv[0], &files, &attr, argv.data(), environ);
    posix_spawnattr_destroy(&attr);
    posix_spawn_file_actions_destroy(&files);
    REQUIRE(rc == 0);
  }
  // true once the child has ended (then raw holds its wait status)
  bool ended(int& raw) const { return waitpid(pid, &raw, WNOHANG) == pid; }
  Run wait(int raw = -1) const {
    if (raw == -1) REQUIRE(waitpid(pid, &raw, 0) == pid);
    return {WIFEXITED(raw) ? WEXITSTATUS(raw) : -1, slurp(out.path), slurp(err.path)};
  }
};

inline Run run_offrisk(const std::vector<std::string>& args) { return Child(args).wait(); }

// A connection of our own, as `sqlite3` would open the store; read-only unless told.
struct Connection {
  sqlite3* db = nullptr;
  explicit Connection(const std::string& path, int flags = SQLITE_OPEN_READONLY) {
    if (sqlite3_open_v2(path.c_str(), &db, flags, nullptr) != SQLITE_OK) {
      sqlite3_close(db);
      db = nullptr;
    } else {
      sqlite3_busy_timeout(db, 2000);
    }
  }
  ~Connection() { sqlite3_close(db); }
  Connection(const Connection&) = delete;
  Connection& operator=(const Connection&) = delete;

  // every row of sql, each column as text: REALs as the hex of their 64 bits, so that two
  // dumps compare bit for bit; "?" when the query fails (no store yet, no tables yet)
  std::vector<std::string> rows(const std::string& sql) const {
    sqlite3_stmt* st = nullptr;
    if (!db || sqlite3_prepare_v2(db, sql.c_str(), -1, &st, nullptr) != SQLITE_OK) {
      sqlite3_finalize(st);
      return {"?"};
    }
    std::vector<std::string> out;
    int rc;
    while ((rc = sqlite3_step(st)) == SQLITE_ROW) {
      std::string row;
      for (int i = 0; i < sqlite3_column_count(st); ++i) {
        switch (sqlite3_column_type(st, i)) {
          case SQLITE_NULL: row += "NULL"; break;
          case SQLITE_INTEGER: row += std::to_string(sqlite3_column_int64(st, i)); break;
          case SQLITE_FLOAT: {
            const double x = sqlite3_column_double(st, i);
            std::uint64_t bits;
            std::memcpy(&bits, &x, sizeof bits);
            char hex[24];
            std::snprintf(hex, sizeof hex, "r%016llx", static_cast<unsigned long long>(bits));
            row += hex;
            break;
          }
          default: row += reinterpret_cast<const char*>(sqlite3_column_text(st, i)); break;
        }
        row += '|';
      }
      out.push_back(row);
    }
    sqlite3_finalize(st);
    if (rc != SQLITE_DONE) return {"?"};
    return out;
  }
  // the one integer sql returns; -1 when the query fails
  std::int64_t number(const std::string& sql) const {
    const std::vector<std::string> r = rows(sql);
    if (r.size() != 1 || r[0] == "?") return -1;
    return std::stoll(r[0]);
  }
};

inline std::int64_t count(const std::string& store, const std::string& sql) { return Connection(store).number(sql); }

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
