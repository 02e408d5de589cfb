// offrisk run beyond one machine (docs/store.md §3, issue 5): the same binary under MPI.
// Optional at build time (OFFRISK_HAVE_MPI, on when CMake finds MPI); at run time MPI is
// started only when the process was launched by an MPI launcher (mpirun, or srun with
// PMIx/PMI), so a plain `offrisk ...` never touches MPI.
//
// The layout of a distributed run: every rank reads and checks the campaign itself (so a
// bad file fails the same way everywhere, before anything is sent); rank 0 alone opens
// the store, finds the Cases not yet stored and broadcasts them; ranks 1..N-1 compute the
// blocks of `batch` Cases dealt to them round-robin (block b to rank 1 + b mod (N-1)), each
// block with TBB on that rank's cores, and send the results to rank 0, the only writer,
// which commits each block in one transaction as it arrives. A Case's Outcome depends on
// the Case alone, so the store is bit-identical to a one-thread run whatever the layout.
#pragma once
#include <cstddef>
#include <functional>
#include <vector>

#include "risk/matrix.hpp"
#include "risk/scheduler.hpp"
#include "scenarios/campaign_file.hpp"

namespace offrisk::tools::mpi {

/// Starts MPI when the process was launched by an MPI launcher and finalizes it on
/// destruction; otherwise does nothing. One per process, in main().
class Session {
 public:
  Session(int& argc, char**& argv);
  ~Session();
  Session(const Session&) = delete;
  Session& operator=(const Session&) = delete;
};

/// True when MPI was started and there is more than one rank.
bool distributed();
int rank();  ///< 0 without MPI
int size();  ///< 1 without MPI

/// Rank 0 sends its value to every rank; the others return it.
long long broadcast(long long value);
/// Rank 0 sends v to every rank (the others' v is replaced).
void broadcast(std::vector<std::size_t>& v);

/// Runs the Cases at the indices `todo` (rank 0's list; the others pass theirs from
/// broadcast()) across ranks 1..N-1 in blocks of `batch`, and calls sink on rank 0 with each
/// block received (blocks arrive in any order). Returns on every rank when all is done.
/// Precondition: distributed().
void run_distributed(const scenarios::Campaign& c, const risk::Matrix& m, const std::vector<std::size_t>& todo,
                     std::size_t batch, const std::function<void(std::vector<risk::CaseResult>&)>& sink);

/// Ends the whole job at once with this exit status (a rank that cannot go on).
[[noreturn]] void abort_job(int status);

}  // namespace offrisk::tools::mpi
