// The campaign scheduler (docs/store.md §3): TBB tasks, one Case each, over read-only shared
// model data; the results of each block go, in matrix order, to a sink on the calling
// thread (the single writer). Deterministic by construction: a Case's Outcome depends only
// on the Case (the engine is pure), results fill fixed slots, and blocks are handed on in
// order — so 1 thread, N threads and any split of the work give bit-identical Outcomes.
#pragma once
#include <cstddef>
#include <cstdint>
#include <functional>
#include <vector>

#include "engine/approach.hpp"
#include "risk/matrix.hpp"
#include "scenarios/campaign_file.hpp"

namespace offrisk::risk {

/// The result of one Case, with its decimated trace when it ended near or on the facility.
struct CaseResult {
  std::size_t index = 0;      ///< into Matrix::cases
  std::uint64_t key = 0;
  engine::Outcome outcome;
  std::vector<engine::TraceSample> trace;  ///< kept for near misses and collisions only
};

/// Runs the Cases of m at the given indices (in that order) in blocks of block_size: each
/// block in parallel on TBB's current arena, then sink(block results, in order) on the
/// calling thread. Before each block stop() is asked; when it says true the run ends after
/// the blocks already handed on (Ctrl-C: in-flight runs finish, nothing is lost).
/// Never throws for a Case that diverges: its status says so.
void run_cases(const scenarios::Campaign& c, const Matrix& m, const std::vector<std::size_t>& indices,
               std::size_t block_size, const std::function<void(std::vector<CaseResult>&)>& sink,
               const std::function<bool()>& stop);

/// One Case alone, exactly as run_cases() runs it (replay).
CaseResult run_case(const scenarios::Campaign& c, const Matrix& m, std::size_t index);

}  // namespace offrisk::risk
