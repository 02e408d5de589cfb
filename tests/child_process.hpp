// tests/: the built `offrisk` started in the background from a test (posix_spawn, its
// stdout and stderr to temporary files, so that the test stays silent), to be waited for,
// or signalled part way (kill -9, Ctrl-C); and a connection of the test's own to a store,
// opened as a user's `sqlite3` would open it, its rows as text with REALs as the hex of
// their bits. Used by the campaign and the weather-downtime tests, which kill runs and
// read the stores they leave. (tests/cli_run.hpp runs the binary to completion through a
// shell.)
#pragma once

#include <doctest/doctest.h>

#include <sqlite3.h>

#include <cstdint>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>
#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include "tests/cli_run.hpp"
#include "tests/temp_file.hpp"

extern char** environ;

namespace offrisk::testing::child {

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

}  // namespace offrisk::testing::child
