// The wire form of Case results, for handing them between processes (MPI ranks,
// docs/store.md §3): a flat byte string written and read by the same program. Every field of
// engine::Outcome and engine::TraceSample is copied exactly (doubles bit for bit, NaN and
// -0.0 included), so a result that crossed the wire equals the one computed.
// Layout: native byte order and sizes — all ranks of a job must run the same offrisk binary
// on the same architecture (the usual case on a cluster; stated in README.md, "MPI").
#pragma once
#include <cstddef>
#include <vector>

#include "risk/scheduler.hpp"

namespace offrisk::risk {

/// Appends results to out.
void pack_results(const std::vector<CaseResult>& results, std::vector<char>& out);

/// The results packed in [data, data + size). Outcome::reason points to a process-lifetime
/// copy of the sentence (one per distinct sentence; thread-safe). Throws std::runtime_error
/// on a truncated or malformed buffer.
std::vector<CaseResult> unpack_results(const char* data, std::size_t size);

}  // namespace offrisk::risk
