// offrisk run under MPI; see mpi.hpp. Without OFFRISK_HAVE_MPI every function is the
// one-process answer.
#include "tools/mpi.hpp"

#include <cstdlib>
#include <stdexcept>

#ifdef OFFRISK_HAVE_MPI
#include <mpi.h>

#include <chrono>
#include <limits>
#include <thread>

#include "risk/wire.hpp"
#endif

namespace offrisk::tools::mpi {

#ifdef OFFRISK_HAVE_MPI
namespace {
bool g_started = false;
int g_rank = 0, g_size = 1;
constexpr int kTagBlock = 1, kTagDone = 2;

bool launched_by_mpi() {
  // OpenMPI's mpirun, PMIx (OpenMPI 4/5, srun --mpi=pmix) and PMI-1/2 (srun --mpi=pmi2)
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_RANK", "PMI_SIZE"})
    if (std::getenv(v) != nullptr) return true;
  return false;
}
}  // namespace

Session::Session(int& argc, char**& argv) {
  if (!launched_by_mpi()) return;
  int provided = 0;
  MPI_Init_thread(&argc, &argv, MPI_THREAD_FUNNELED, &provided);  // only the main thread calls MPI
  g_started = true;
  MPI_Comm_rank(MPI_COMM_WORLD, &g_rank);
  MPI_Comm_size(MPI_COMM_WORLD, &g_size);
}

Session::~Session() {
  if (g_started) MPI_Finalize();
}

bool distributed() { return g_started && g_size > 1; }
int rank() { return g_rank; }
int size() { return g_size; }

long long broadcast(long long value) {
  MPI_Bcast(&value, 1, MPI_LONG_LONG, 0, MPI_COMM_WORLD);
  return value;
}

void broadcast(std::vector<std::size_t>& v) {
  unsigned long long n = v.size();
  MPI_Bcast(&n, 1, MPI_UNSIGNED_LONG_LONG, 0, MPI_COMM_WORLD);
  std::vector<unsigned long long> wire(v.begin(), v.end());
  wire.resize(static_cast<std::size_t>(n));
  MPI_Bcast(wire.data(), static_cast<int>(n), MPI_UNSIGNED_LONG_LONG, 0, MPI_COMM_WORLD);
  v.assign(wire.begin(), wire.end());
}

void run_distributed(const scenarios::Campaign& c, const risk::Matrix& m, const std::vector<std::size_t>& todo,
                     std::size_t batch, const std::function<void(std::vector<risk::CaseResult>&)>& sink) {
  const int workers = g_size - 1;
  if (g_rank == 0) {
    // the writer: poll rather than block, so that a rank sharing this node keeps its cores
    int done = 0;
    std::vector<char> bytes;
    while (done < workers) {
      int ready = 0;
      MPI_Status st;
      MPI_Iprobe(MPI_ANY_SOURCE, MPI_ANY_TAG, MPI_COMM_WORLD, &ready, &st);
      if (!ready) {
        std::this_thread::sleep_for(std::chrono::milliseconds(2));
        continue;
      }
      int n = 0;
      MPI_Get_count(&st, MPI_BYTE, &n);
      bytes.resize(static_cast<std::size_t>(n));
      MPI_Recv(bytes.data(), n, MPI_BYTE, st.MPI_SOURCE, st.MPI_TAG, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
      if (st.MPI_TAG == kTagDone) {
        ++done;
        continue;
      }
      std::vector<risk::CaseResult> block = risk::unpack_results(bytes.data(), bytes.size());
      sink(block);
    }
    return;
  }
  // a worker: the blocks dealt to this rank, computed with TBB, sent as they finish
  std::vector<std::size_t> mine;
  const std::size_t blocks = (todo.size() + batch - 1) / batch;
  for (std::size_t b = 0; b < blocks; ++b) {
    if (static_cast<int>(b % static_cast<std::size_t>(workers)) != g_rank - 1) continue;
    for (std::size_t i = b * batch; i < std::min(todo.size(), (b + 1) * batch); ++i) mine.push_back(todo[i]);
  }
  std::vector<char> bytes;
  risk::run_cases(c, m, mine, batch, [&](std::vector<risk::CaseResult>& block) {
    bytes.clear();
    risk::pack_results(block, bytes);
    if (bytes.size() > static_cast<std::size_t>(std::numeric_limits<int>::max()))
      throw std::runtime_error("a block of results is too large for one MPI message; use a smaller --batch");
    MPI_Send(bytes.data(), static_cast<int>(bytes.size()), MPI_BYTE, 0, kTagBlock, MPI_COMM_WORLD);
  }, {});
  MPI_Send(nullptr, 0, MPI_BYTE, 0, kTagDone, MPI_COMM_WORLD);
}

void abort_job(int status) {
  if (g_started) MPI_Abort(MPI_COMM_WORLD, status);
  std::exit(status);
}

#else  // one process

Session::Session(int&, char**&) {}
Session::~Session() = default;
bool distributed() { return false; }
int rank() { return 0; }
int size() { return 1; }
long long broadcast(long long value) { return value; }
void broadcast(std::vector<std::size_t>&) {}
void run_distributed(const scenarios::Campaign&, const risk::Matrix&, const std::vector<std::size_t>&, std::size_t,
                     const std::function<void(std::vector<risk::CaseResult>&)>&) {
  throw std::logic_error("run_distributed without MPI");
}
void abort_job(int status) { std::exit(status); }

#endif

}  // namespace offrisk::tools::mpi
