// tools/: `offrisk run` on the small campaigns with sampled Cases (docs/store.md §10): one
// thread, two threads and two MPI ranks store the same outcomes and samples bit for bit; a
// kill -9 and a rerun store what an uninterrupted run stores; --cov stops at whole
// replicates; the what-ifs of a sampled store re-weight its estimate exactly; the adaptive
// proposal, sampled loading conditions and gust realisations keep all of that. Helpers:
// tests/campaign_child.hpp.
#include <doctest/doctest.h>

#include <csignal>
#include <filesystem>
#include <string>
#include <vector>

#include "tests/campaign_child.hpp"
#include "tests/temp_file.hpp"

using namespace offrisk::testing::campaign;
using offrisk::testing::TempFile;

TEST_SUITE("tools/campaign") {
  TEST_CASE("a sampled campaign stores bit-identical outcomes and samples on one thread and on two") {
    const TempFile one("sampled_one"), two("sampled_two");
    const Run r1 = run_offrisk({"run", kSampled, "--db", one.path, "--threads", "1", "--json"});
    const Run r2 = run_offrisk({"run", kSampled, "--db", two.path, "--threads", "2", "--batch", "5", "--json"});
    REQUIRE(r1.status == 0);
    REQUIRE(r2.status == 0);
    CHECK(contains(r1.out, "\"sampled_runs_done\": 64"));
    CHECK(contains(r1.out, "\"monte_carlo\": {\"method\": \"importance\""));
    check_sampled_complete(one.path);
    const std::vector<std::string> a = sampled_results(one.path), b = sampled_results(two.path);
    CHECK(a == b);
    // importance sampling was guided: some sampled Cases carry a likelihood ratio below 1
    CHECK(count(one.path, "SELECT count(*) FROM sample_case WHERE likelihood_ratio < 1") > 0);
    // the query reads the estimate from the store alone, the same as run printed
    const Run q = run_offrisk({"query", one.path, "--json"});
    REQUIRE(q.status == 0);
    const std::size_t at = r1.out.find("\"monte_carlo\": ");
    REQUIRE(at != std::string::npos);
    const std::string mc = r1.out.substr(at, r1.out.rfind('}') - at);
    CHECK(contains(q.out, mc));
    CHECK(contains(q.out, "\"lower95\": "));
    // the grid's near misses counted, not counted and resolved, side by side
    CHECK(contains(q.out, "\"near_miss_resolution\": {\"with_rule\": "));
    const Run text = run_offrisk({"query", one.path});
    CHECK(contains(text.out, "P, near misses resolved"));
    // a sweep of p_f carries the re-weighted estimate at every value
    const Run swept = run_offrisk({"query", one.path, "--sweep", "failure.human=0:2e-4:3", "--json"});
    REQUIRE(swept.status == 0);
    CHECK(contains(swept.out, "\"monte_carlo\": [{\"value\": 0, \"estimate\": "));
  }

  TEST_CASE("a sampled campaign with the loading condition sampled stores bit-identical outcomes and samples on one thread and on two") {
    const std::string loading = data_file("small_loading_campaign.toml");  // 4 grid Cases, 16 sampled
    const TempFile one("loading_one"), two("loading_two");
    const Run r1 = run_offrisk({"run", loading, "--db", one.path, "--threads", "1", "--json"});
    const Run r2 = run_offrisk({"run", loading, "--db", two.path, "--threads", "2", "--batch", "3", "--json"});
    REQUIRE(r1.status == 0);
    REQUIRE(r2.status == 0);
    CHECK(contains(r1.out, "\"sampled_runs_done\": 16"));
    CHECK(count(one.path, "SELECT count(*) FROM outcome") == 20);
    CHECK(sampled_results(one.path) == sampled_results(two.path));
    // every sampled Case has its own ship, inside the interval, trimmed by the loading law
    // (4.2 m at 9.4 m to even keel at 20.8 m); the grid's Cases are not sampled Cases
    CHECK(count(one.path, "SELECT count(*) FROM sample_case WHERE loading_draught_m >= 9.4 AND loading_draught_m < 14.0 "
                          "AND abs(loading_trim_m - 4.2 * (20.8 - loading_draught_m) / 11.4) < 1e-9") == 16);
    CHECK(count(one.path, "SELECT count(DISTINCT loading_draught_m) FROM sample_case") == 16);
    // the loaded anchor and its OCIMF table are among the stored inputs (their text keys the Cases)
    CHECK(count(one.path, "SELECT count(*) FROM input_file WHERE path LIKE '%vessels/kvlcc2.toml'") == 1);
    CHECK(count(one.path, "SELECT count(*) FROM input_file WHERE path LIKE '%ocimf_vlcc_loaded.toml'") == 1);
  }

  TEST_CASE("a loading interval inverted or outside the ship's draughts exits with status 2 at its file:line:col and creates no store") {
    struct Bad {
      const char* file;
      std::string says;
    };
    for (const Bad& b : {Bad{"bad_campaign_loading_inverted.toml",
                             data_file("bad_campaign_loading_inverted.toml") +
                                 ":44:21: sampling.loading_draught_m: an inverted interval (got [14, 9.4], expected the lower draught first)"},
                         Bad{"bad_campaign_loading_range.toml",
                             data_file("bad_campaign_loading_range.toml") +
                                 ":44:22: sampling.loading_draught_m[0]: outside the ship's range (got 8 m, expected in [9.4, 20.8] m"}}) {
      CAPTURE(b.file);
      const TempFile fresh("never_created");
      const Run r = run_offrisk({"run", data_file(b.file), "--db", fresh.path});
      CHECK(r.status == 2);
      CAPTURE(r.err);
      CHECK(contains(r.err, b.says));
      CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
      for (const char* suffix : {"", "-wal", "-shm", "-journal"}) CHECK_FALSE(std::filesystem::exists(fresh.path + suffix));
    }
  }

  TEST_CASE("a sampled store's what-ifs on positions and sectors re-weight its estimate exactly, and export and report carry the intervals") {
    const TempFile store("sampled_what_if");
    REQUIRE(run_offrisk({"run", kSampled, "--db", store.path, "--threads", "2"}).status == 0);
    const Run base = run_offrisk({"query", store.path, "--json"});
    REQUIRE(base.status == 0);
    // the "monte_carlo" object of a query's JSON (the near misses' resolution follows it
    // only without --set)
    const auto monte_carlo = [](const std::string& json) {
      const std::size_t at = json.find("\"monte_carlo\": ");
      const std::size_t end = json.find(", \"near_miss_resolution\"");
      return at == std::string::npos ? std::string() : json.substr(at, (end == std::string::npos ? json.rfind('}') : end) - at);
    };
    // the numbers after each "estimate": in text
    const auto estimates = [](const std::string& text) {
      std::vector<double> out;
      for (std::size_t at = text.find("\"estimate\": "); at != std::string::npos; at = text.find("\"estimate\": ", at + 1))
        out.push_back(std::stod(text.substr(at + 12)));
      return out;
    };
    const std::string mc = monte_carlo(base.out);
    REQUIRE_FALSE(mc.empty());
    // a position or a sector set to the value it has changes no bit of the estimate
    for (const char* same : {"failure.engine.position[0]=0.5", "climate.wind[1]=0.5"}) {
      CAPTURE(same);
      const Run q = run_offrisk({"query", store.path, "--set", same, "--json"});
      REQUIRE(q.status == 0);
      CHECK(monte_carlo(q.out) == mc);
    }
    // P is affine in p_0|f with p_1|f = 1 − p_0|f (every Case's ratio is): the middle of a
    // sweep is the mean of its ends, and its end at 0.5 is the stored estimate
    const Run swept = run_offrisk({"query", store.path, "--sweep", "failure.engine.position[0]=0:0.5:3", "--renormalise",
                                   "--json"});
    REQUIRE(swept.status == 0);
    const std::vector<double> p = estimates(swept.out.substr(swept.out.find("\"monte_carlo\": [")));
    REQUIRE(p.size() == 3);
    CHECK(p[2] == estimates(mc).front());
    CHECK(p[1] == doctest::Approx(0.5 * (p[0] + p[2])).epsilon(1e-12));
    // the grid's near misses resolved under a --set: each weight the Case's under the new
    // probabilities (the same probabilities: the same numbers, to the rounding of SQL's sum)
    const auto resolved = [&](const std::string& json) {
      const std::size_t at = json.find("\"near_miss_resolution\": ");
      return at == std::string::npos ? std::vector<double>() : estimates(json.substr(at));
    };
    const Run unchanged = run_offrisk({"query", store.path, "--set", "failure.human=1e-4", "--json"});
    REQUIRE(unchanged.status == 0);
    REQUIRE(resolved(unchanged.out).size() == 1);
    CHECK(resolved(unchanged.out)[0] == doctest::Approx(resolved(base.out).at(0)).epsilon(1e-12));
    // a sector moved: the estimate is given, re-weighted
    const Run wind = run_offrisk({"query", store.path, "--set", "climate.wind[0]=0.9", "--renormalise", "--json"});
    REQUIRE(wind.status == 0);
    CHECK_FALSE(monte_carlo(wind.out).empty());
    CHECK(monte_carlo(wind.out) != mc);
    // export: the estimates with their intervals beside the tables, P as query gives it
    const std::string dir = store.path + ".csv.d";
    const Run exported = run_offrisk({"export", store.path, "--dir", dir});
    REQUIRE(exported.status == 0);
    const std::string csv = slurp(dir + "/monte_carlo_estimate.csv");
    CHECK(csv.rfind("near_miss_counts,quantity,label,lower_mps,upper_mps,estimate,standard_error,lower95,upper95,cov,"
                    "samples,replicates\r\n", 0) == 0);
    const std::string p_row = "\r\nyes,probability_per_approach,,,,";
    const std::size_t row = csv.find(p_row);
    REQUIRE(row != std::string::npos);
    CHECK(std::stod(csv.substr(row + p_row.size())) == doctest::Approx(estimates(mc).front()).epsilon(1e-15));
    CHECK(contains(csv, "\r\nno,collisions_only,,,,"));
    CHECK(contains(csv, "\r\nyes,normal_speed_histogram,,0.10000000000000001,0.20000000000000001,"));
    CHECK(contains(csv, "\r\n,near_misses_resolved,,,,"));
    std::filesystem::remove_all(dir);
    // the report draws the estimate's histogram with its error bars
    const std::string html = store.path + ".html";
    REQUIRE(run_offrisk({"report", store.path, "--html", html}).status == 0);
    CHECK(contains(slurp(html), "<div class=\"chart\" id=\"chart-monte-carlo-histogram\">"));
    std::filesystem::remove(html);
  }

#ifdef OFFRISK_MPIRUN
  TEST_CASE("two MPI ranks store a sampled campaign's outcomes and samples of a one-thread run, bit for bit") {
    const TempFile one("sampled_one_thread"), mpi("sampled_mpi");
    const Run r1 = run_offrisk({"run", kSampled, "--db", one.path, "--threads", "1", "--json"});
    setenv("ASAN_OPTIONS", "detect_leaks=0", 1);  // OpenMPI keeps its allocations to exit
    const Run rm = Child(OFFRISK_MPIRUN, {"--allow-run-as-root", "--oversubscribe", "--bind-to", "none", "-np", "2",
                                         OFFRISK_BINARY, "run", kSampled, "--db", mpi.path, "--threads", "1", "--batch", "5",
                                         "--json"}).wait();
    REQUIRE(r1.status == 0);
    INFO(rm.err);
    REQUIRE(rm.status == 0);
    CHECK(contains(rm.out, "\"ranks\": 2"));
    check_sampled_complete(mpi.path);
    CHECK(sampled_results(one.path) == sampled_results(mpi.path));
  }
#endif

#ifdef OFFRISK_MPIRUN
  TEST_CASE("run --cov under two MPI ranks killed with kill -9 in its sampled runs and run again reaches the estimate of an uninterrupted run") {
    const std::string sobol = data_file("small_sobol_campaign.toml");  // 4 replicates of 32 Sobol' Cases
    const TempFile one("sampled_cov_ref");
    const Run r1 = run_offrisk({"run", sobol, "--db", one.path, "--threads", "1", "--batch", "8", "--cov", "10", "--json"});
    REQUIRE(r1.status == 0);
    setenv("ASAN_OPTIONS", "detect_leaks=0", 1);  // OpenMPI keeps its allocations to exit
    const std::vector<std::string> job_args = {"--allow-run-as-root", "--oversubscribe", "--bind-to", "none", "-np", "2",
                                               OFFRISK_BINARY, "run", sobol, "--threads", "1", "--batch", "2",
                                               "--cov", "10", "--json", "--db"};
    bool part_way = false;
    for (int attempt = 0; attempt < 5 && !part_way; ++attempt) {
      const TempFile store("sampled_cov_killed");
      std::vector<std::string> args = job_args;
      args.push_back(store.path);
      Child job(OFFRISK_MPIRUN, args, true);
      int raw = 0;
      bool ended = false;
      for (;;) {
        if (job.ended(raw)) {
          ended = true;
          break;
        }
        const std::int64_t n =
            Connection(store.path).number("SELECT count(*) FROM sample_case JOIN outcome USING (case_key)");
        if (n > 0 && n < 64) {  // in the sampled runs, before the target is reached
          kill(-job.pid, SIGKILL);  // the whole job: mpirun and both ranks, as a lost node
          break;
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(1));
      }
      if (ended) continue;  // it finished first: try a fresh store
      job.wait();
      const std::int64_t kept = count(store.path, "SELECT count(*) FROM sample_case JOIN outcome USING (case_key)");
      if (kept >= 64) continue;
      part_way = true;
      const Run again = Child(OFFRISK_MPIRUN, args).wait();
      INFO(again.err);
      REQUIRE(again.status == 0);
      CHECK(contains(again.out, "\"cov_target_reached\": true"));
      CHECK(count(store.path, "SELECT count(*) FROM sample_case JOIN outcome USING (case_key)") == 64);
      const auto estimate = [](const std::string& out) { return out.substr(out.find("\"monte_carlo\": ")); };
      CHECK(estimate(again.out) == estimate(r1.out));
      CHECK(sampled_results(store.path) == sampled_results(one.path));
    }
    CHECK(part_way);
  }

  TEST_CASE("run --cov under two MPI ranks stops at whole replicates with the estimate of a one-process run") {
    const std::string sobol = data_file("small_sobol_campaign.toml");  // 4 replicates of 32 Sobol' Cases
    const TempFile one("sampled_cov_one"), mpi("sampled_cov_mpi");
    const Run r1 = run_offrisk({"run", sobol, "--db", one.path, "--threads", "1", "--batch", "8", "--cov", "10", "--json"});
    setenv("ASAN_OPTIONS", "detect_leaks=0", 1);  // OpenMPI keeps its allocations to exit
    const Run rm = Child(OFFRISK_MPIRUN, {"--allow-run-as-root", "--oversubscribe", "--bind-to", "none", "-np", "2",
                                         OFFRISK_BINARY, "run", sobol, "--db", mpi.path, "--threads", "1", "--batch", "5",
                                         "--cov", "10", "--json"}).wait();
    REQUIRE(r1.status == 0);
    INFO(rm.err);
    REQUIRE(rm.status == 0);
    CHECK(contains(rm.out, "\"ranks\": 2"));
    CHECK(contains(rm.out, "\"cov_target_reached\": true"));
    CHECK(contains(rm.out, "\"sampled_runs_done\": 64,"));  // replicates 0 and 1, nothing of 2
    CHECK(count(mpi.path, "SELECT count(*) FROM sample_case JOIN outcome USING (case_key)") == 64);
    const auto estimate = [](const std::string& out) { return out.substr(out.find("\"monte_carlo\": ")); };
    CHECK(estimate(rm.out) == estimate(r1.out));
  }
#endif

  TEST_CASE("run --cov stops the sampled runs at whole replicates once the CoV is at its target, and a rerun without it spends the budget") {
    const std::string sobol = data_file("small_sobol_campaign.toml");  // 4 replicates of 32 Sobol' Cases
    const Run matrix = run_offrisk({"matrix", sobol, "--json"});
    CHECK(contains(matrix.out, "\"sampled_runs\": 128"));
    const TempFile store("sampled_cov");
    // a CoV of at most 10 is reached by the first 2 whole replicates (the least the
    // estimate's error needs), as soon as the batch that completes them is stored
    const Run stopped = run_offrisk({"run", sobol, "--db", store.path, "--threads", "2", "--batch", "8", "--cov", "10", "--json"});
    REQUIRE(stopped.status == 0);
    CHECK(contains(stopped.out, "\"cov_target_reached\": true"));
    CHECK(contains(stopped.out, "\"sampled_runs_done\": 64,"));
    CHECK(contains(stopped.out, "\"replicates_complete\": 2"));
    CHECK(count(store.path, "SELECT count(*) FROM sample_case") == 128);  // the budget's rows, written at once
    const Run again = run_offrisk({"run", sobol, "--db", store.path, "--threads", "2", "--json"});
    REQUIRE(again.status == 0);
    CHECK(contains(again.out, "\"sampled_runs_done\": 128,"));
    const Run q = run_offrisk({"query", store.path});
    REQUIRE(q.status == 0);
    CHECK(contains(q.out, "128 of 128 sampled runs, in 4 whole replicates of 4"));
    CHECK(contains(q.out, "95 % interval"));
    // --cov on a grid campaign is a usage error that creates no store
    const TempFile fresh("cov_grid");
    const Run grid = run_offrisk({"run", kSmall, "--db", fresh.path, "--cov", "0.1"});
    CHECK(grid.status == 2);
    CHECK(contains(grid.err, "--cov"));
    CHECK_FALSE(std::filesystem::exists(fresh.path));
  }

  TEST_CASE("a sampled campaign killed with kill -9 in its sampled runs and run again stores what an uninterrupted one stores") {
    const TempFile reference_store("sampled_reference");
    REQUIRE(run_offrisk({"run", kSampled, "--db", reference_store.path, "--threads", "2"}).status == 0);
    const std::vector<std::string> reference = sampled_results(reference_store.path);
    const TempFile store("sampled_killed");
    REQUIRE(killed_part_way({"run", kSampled, "--db", store.path, "--threads", "1", "--batch", "4", "--json"}, store,
                            kCases, kCases + kSampledCases));  // in the sampled runs
    CHECK(count(store.path, "SELECT count(*) FROM outcome") > kCases);
    const Run again = run_offrisk({"run", kSampled, "--db", store.path, "--threads", "2", "--json"});
    CHECK(again.status == 0);
    CHECK(contains(again.out, "\"runs_this_time\": 0,"));
    check_sampled_complete(store.path);
    CHECK(sampled_results(store.path) == reference);
  }

  TEST_CASE("the adaptive proposal stores the same Cases and outcomes on one thread and on two, and a kill -9 and a rerun change none") {
    const TempFile one("adaptive_one"), two("adaptive_two");
    REQUIRE(run_offrisk({"run", kAdaptive, "--db", one.path, "--threads", "1"}).status == 0);
    REQUIRE(run_offrisk({"run", kAdaptive, "--db", two.path, "--threads", "2", "--batch", "5"}).status == 0);
    CHECK(count(one.path, "SELECT count(*) FROM sample_case") == kAdaptiveCases);
    const std::vector<std::string> reference = sampled_results(one.path);
    CHECK(sampled_results(two.path) == reference);
    // replicates 1 and 2 were drawn from proposals the earlier outcomes changed
    CHECK(count(one.path, "SELECT count(DISTINCT likelihood_ratio) FROM sample_case WHERE replicate = 0") <
          count(one.path, "SELECT count(DISTINCT likelihood_ratio) FROM sample_case WHERE replicate >= 1"));
    // in replicate 1 or 2: its rows written from the outcomes before it, not all run
    const TempFile store("adaptive_killed");
    REQUIRE(killed_part_way({"run", kAdaptive, "--db", store.path, "--threads", "1", "--batch", "2", "--json"}, store,
                            kCases + 40, kCases + kAdaptiveCases));
    const Run again = run_offrisk({"run", kAdaptive, "--db", store.path, "--threads", "2", "--json"});
    CHECK(again.status == 0);
    CHECK(sampled_results(store.path) == reference);
#ifdef OFFRISK_MPIRUN
    const TempFile mpi("adaptive_mpi");
    setenv("ASAN_OPTIONS", "detect_leaks=0", 1);  // OpenMPI keeps its allocations to exit
    const Run rm = Child(OFFRISK_MPIRUN, {"--allow-run-as-root", "--oversubscribe", "--bind-to", "none", "-np", "2",
                                         OFFRISK_BINARY, "run", kAdaptive, "--db", mpi.path, "--threads", "1", "--batch", "5",
                                         "--json"}).wait();
    INFO(rm.err);
    REQUIRE(rm.status == 0);
    CHECK(contains(rm.out, "\"ranks\": 2"));
    CHECK(sampled_results(mpi.path) == reference);
#endif
  }

  TEST_CASE("a campaign with sampled gust realisations stores bit-identical outcomes on one thread, on two and after a kill -9 and a rerun") {
    const TempFile one("gusts_one"), two("gusts_two");
    REQUIRE(run_offrisk({"run", kSampledGusts, "--db", one.path, "--threads", "1"}).status == 0);
    REQUIRE(run_offrisk({"run", kSampledGusts, "--db", two.path, "--threads", "2", "--batch", "5"}).status == 0);
    check_sampled_complete(one.path);
    const std::vector<std::string> reference = sampled_results(one.path);
    CHECK(sampled_results(two.path) == reference);
    // every sampled Case has its own seed, stored; the realisations changed the outcomes
    CHECK(count(one.path, "SELECT count(DISTINCT realisation_seed) FROM sample_case") == kSampledCases);
    CHECK(count(one.path, "SELECT count(*) FROM sample_case WHERE realisation_seed IS NULL") == 0);
    CHECK(count(one.path, "SELECT count(DISTINCT o.min_distance_m) FROM outcome o JOIN sample_case s USING (case_key)") > 1);
    const TempFile store("gusts_killed");
    REQUIRE(killed_part_way({"run", kSampledGusts, "--db", store.path, "--threads", "1", "--batch", "4"}, store, kCases,
                            kCases + kSampledCases));  // in the sampled runs
    const Run again = run_offrisk({"run", kSampledGusts, "--db", store.path, "--threads", "2", "--json"});
    CHECK(again.status == 0);
    check_sampled_complete(store.path);
    CHECK(sampled_results(store.path) == reference);
  }
}
