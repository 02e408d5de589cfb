// The campaign's run loop, shared by `offrisk run` and `offrisk refine` (docs/store.md §3):
// Cases run on TBB in blocks, each block's outcomes committed in one transaction (a kill
// loses at most that batch; running again skips stored keys), progress on stderr, Ctrl-C
// finishes the runs in flight, commits them and stops.
#pragma once
#include <cstddef>
#include <functional>
#include <vector>

#include "db/database.hpp"
#include "risk/matrix.hpp"
#include "scenarios/campaign_file.hpp"

namespace offrisk::tools {

struct RunStats {
  std::size_t ran = 0, failed = 0, collisions = 0, near_misses = 0;  ///< this time; failed: diverged or timed out
  double wall_s = 0.0;
  unsigned threads = 1;
  bool interrupted = false;  ///< Ctrl-C stopped it before every Case of todo ran
  bool target_reached = false;  ///< enough() stopped it
};

/// Runs the Cases of m at todo (indices into m.cases) into store, batch Cases per
/// committed transaction, on threads worker threads (0: all cores). Progress lines count
/// the Cases of m done (those not in todo, then this time's runs) out of all of m's. todo
/// holds distinct indices. Installs the SIGINT handler.
/// enough, when given, is asked after each committed batch with the Cases run so far this
/// time: true stops the run there, as Ctrl-C does (`offrisk run --cov`: the estimate has
/// reached its target; under MPI, where rank 0 cannot stop the other ranks' blocks, `run`
/// asks between replicates instead and passes none).
RunStats run_into_store(db::Database& store, const scenarios::Campaign& c, const risk::Matrix& m,
                        const std::vector<std::size_t>& todo, unsigned threads, std::size_t batch,
                        const std::function<bool(std::size_t ran)>& enough = {});

}  // namespace offrisk::tools
