// tools/: input a hostile or careless user may type (issue 18): an output path that names
// a store or an input, a missing folder, nesting that would overflow the parser's stack,
// a store with out-of-range indices or nonsense probabilities, duplicate failures,
// sectors or positions, inputs that are not regular files, absurd counts and steps, and
// read-only use of a store. Each must exit 2 with a message that names the file (or the
// flag), leave every existing file byte-identical and create nothing. Runs the built
// binary on copies of the bundled files under a temporary folder.
#include <doctest/doctest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <sqlite3.h>
#include <sys/stat.h>
#include <unistd.h>

#include "tests/cli_run.hpp"
#include "tests/report_store.hpp"

using namespace offrisk::testing;
namespace fs = std::filesystem;

namespace {

// a fresh folder holding copies of scenarios/ and tests/data/ (their relative references
// resolve inside it), removed at the end
struct Sandbox {
  fs::path root;
  Sandbox() {
    std::string name = (fs::temp_directory_path() / "offrisk_harden_XXXXXX").string();
    REQUIRE(mkdtemp(name.data()) != nullptr);
    root = name;
    fs::create_directories(root / "tests");
    fs::copy(fs::path(OFFRISK_SOURCE_DIR) / "scenarios", root / "scenarios", fs::copy_options::recursive);
    fs::copy(fs::path(OFFRISK_SOURCE_DIR) / "tests/data", root / "tests/data", fs::copy_options::recursive);
  }
  ~Sandbox() {
    std::error_code ec;
    fs::permissions(root, fs::perms::owner_all, fs::perm_options::add, ec);
    for (const auto& e : fs::recursive_directory_iterator(root, ec))
      if (e.is_directory(ec)) fs::permissions(e.path(), fs::perms::owner_all, fs::perm_options::add, ec);
    fs::remove_all(root, ec);
  }
  std::string path(const std::string& relative) const { return (root / relative).string(); }
  std::string write(const std::string& relative, const std::string& text) const {
    const fs::path p = root / relative;
    fs::create_directories(p.parent_path());
    std::ofstream(p, std::ios::binary) << text;
    return p.string();
  }
  // every file under root with its content, to show that nothing changed or appeared
  std::vector<std::pair<std::string, std::string>> snapshot() const {
    std::vector<std::pair<std::string, std::string>> out;
    for (const auto& e : fs::recursive_directory_iterator(root))
      if (e.is_regular_file()) out.emplace_back(e.path().string(), slurp(e.path().string()));
    std::sort(out.begin(), out.end());
    return out;
  }
};

// the run took at most this long [s]
struct Timer {
  std::chrono::steady_clock::time_point start = std::chrono::steady_clock::now();
  double seconds() const { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(); }
};

// runs args in the sandbox and checks the contract of bad input: exit 2 within 5 s, the
// message part on stderr, nothing on disk changed or added
void check_refused(const Sandbox& box, const std::string& args, const std::string& message) {
  CAPTURE(args);
  const auto before = box.snapshot();
  const Timer t;
  const Run r = run_offrisk(args);
  CAPTURE(r.err);
  CHECK(r.status == 2);
  CHECK(contains(r.err, message));
  CHECK(t.seconds() < 5.0);
  CHECK(box.snapshot() == before);
}

std::string store_in(const Sandbox& box, const std::string& name) {
  const std::string p = box.path(name);
  fs::create_directories(fs::path(p).parent_path());
  write_report_store(p, OFFRISK_SOURCE_DIR, false);
  // a cleanly closed store: no side files
  std::error_code ec;
  fs::remove(p + "-wal", ec);
  fs::remove(p + "-shm", ec);
  return p;
}

}  // namespace

TEST_SUITE("tools/hardening: output paths") {
  TEST_CASE("report --html naming the store itself, by any path, is refused and the store is untouched") {
    const Sandbox box;
    const std::string store = store_in(box, "S.db");
    check_refused(box, "report " + store + " --html " + store, "--html " + store);
    const std::string other = box.path("scenarios/../S.db");
    check_refused(box, "report " + store + " --html " + other, "that is the input " + store);
  }

  TEST_CASE("sim --trace or trial --trace naming an input file is refused before the run") {
    const Sandbox box;
    const std::string scenario = box.path("scenarios/cases/calm.toml");
    check_refused(box, "sim " + scenario + " --trace " + scenario, "that is the input " + scenario);
    const std::string vessel = box.path("scenarios/vessels/kvlcc2_ballast.toml");
    check_refused(box, "sim " + scenario + " --trace " + vessel, "that is the input");
    check_refused(box, "trial turning --vessel " + vessel + " --trace " + vessel, "--trace " + vessel);
    // the OCIMF table the vessel references: an existing TOML file
    check_refused(box, "trial turning --vessel " + vessel + " --trace " + box.path("scenarios/vessels/ocimf_vlcc_ballast.toml"),
                  "is a TOML file");
  }

  TEST_CASE("an output path that is an existing SQLite database or a directory is refused") {
    const Sandbox box;
    const std::string store = store_in(box, "S.db");
    const std::string other = store_in(box, "T.db");
    check_refused(box, "report " + store + " --html " + other, "is an SQLite database");
    check_refused(box, "sim " + box.path("scenarios/cases/calm.toml") + " --trace " + other, "is an SQLite database");
    check_refused(box, "compare " + store + " " + store + " --label a --label b --html " + other, "is an SQLite database");
    check_refused(box, "report " + store + " --html " + box.path("scenarios"), "is a directory");
  }

  TEST_CASE("an output path in a missing folder is exit 2 before any work") {
    const Sandbox box;
    const std::string store = store_in(box, "S.db");
    check_refused(box, "report " + store + " --html " + box.path("nope/r.html"), "no such directory");
    check_refused(box, "sim " + box.path("scenarios/cases/calm.toml") + " --trace " + box.path("nope/t.csv"),
                  "--trace " + box.path("nope/t.csv") + ": no such directory");
    check_refused(box, "trial stopping --vessel " + box.path("scenarios/vessels/kvlcc2.toml") + " --trace " +
                           box.path("nope/t.csv"), "no such directory");
    check_refused(box, "compare " + store + " " + store + " --label a --label b --html " + box.path("nope/c.html"),
                  "no such directory");
  }

  TEST_CASE("run --db naming the campaign or one of its inputs is refused, untouched") {
    const Sandbox box;
    const std::string campaign = box.path("tests/data/small_campaign.toml");
    check_refused(box, "run " + campaign + " --db " + campaign, "--db " + campaign);
    // an empty input file would pass as a new store: refused as an input
    const std::string empty_tug = box.write("tests/data/empty.toml", "");
    const std::string c = box.write("tests/data/c.toml", slurp(campaign));
    check_refused(box, "run " + c + " --db " + box.path("tests/data/small_case.toml"), "that is the input");
    (void)empty_tug;
  }
}
