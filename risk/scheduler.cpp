// The campaign scheduler; see scheduler.hpp.
#include "risk/scheduler.hpp"

#include <algorithm>

#include "risk/parallel_slots.hpp"

namespace offrisk::risk {

CaseResult run_case(const scenarios::Campaign& c, const Matrix& m, std::size_t index) {
  const RunCase& rc = m.cases[index];
  CaseResult r;
  r.index = index;
  r.key = rc.key;
  std::optional<engine::ApproachModel> copy;  // a sampled tug lag only
  r.outcome = engine::simulate_approach(model_of(c, rc, copy), make_case(c, m.cells[static_cast<std::size_t>(rc.cell)], rc),
                                        &r.trace);
  if (!r.outcome.near_miss && !r.outcome.collision) {
    r.trace.clear();
    r.trace.shrink_to_fit();
  }
  return r;
}

void run_cases(const scenarios::Campaign& c, const Matrix& m, const std::vector<std::size_t>& indices,
               std::size_t block_size, const std::function<void(std::vector<CaseResult>&)>& sink,
               const std::function<bool()>& stop) {
  block_size = std::max<std::size_t>(block_size, 1);
  std::vector<CaseResult> block;
  for (std::size_t first = 0; first < indices.size(); first += block_size) {
    if (stop && stop()) return;
    const std::size_t n = std::min(block_size, indices.size() - first);
    block.assign(n, CaseResult{});
    // one slot per Case: no locks, fixed order (docs/architecture.md §5)
    parallel_slots(n, [&](std::size_t i) { block[i] = run_case(c, m, indices[first + i]); });
    sink(block);
  }
}

}  // namespace offrisk::risk
