// What-if without a rerun (docs/store.md §8): other assumed probabilities applied to a
// RiskTable read from a store, and sweeps of one assumption. Pure: text in, tables out;
// errors are thrown as OverrideError, which the command line reports as a usage error
// (exit status 2).
//
// An override is `PATH=P` with P a probability in [0, 1] (a decimal number, `1e-3` and
// `0.001` alike). Paths:
//   failure.TYPE              p_f, the probability per approach of failure TYPE
//                             (engine, rudder, human, tug, squall, tide_rip, blackout, ...)
//   failure.TYPE.position[K]  p_k|f, the probability that TYPE happens at its position K
//                             (from 0, the order of failure_position.position_index); a
//                             campaign position: the positions a refinement round added
//                             below it (RiskFailure::position_parent) are rescaled by the
//                             same factor, and cannot be set themselves
//   climate.wind[K]           the probability of wind sector K (environment_cell.wind_sector)
//   climate.waves[K]          the same for the wave sectors
//   climate.current[K]        the same for the current sectors
// A sector is set by rescaling every cell in it: p_e ← p_e · P / m_K with m_K = Σ p_e over
// the leaf cells of sector K. This keeps a product table a product table (p_e = a·b·c,
// only a_K changes) and scales a joint table's conditional, and it needs m_K > 0.
//
// Sums (checked after all overrides are applied, for the groups an override touched):
//   - Σ_f p_f ≤ 1 (the reference run carries 1 − Σ_f p_f);
//   - Σ_k p_k|f = 1 over the campaign positions of a failure whose position was set;
//   - Σ_K m_K = 1 for a climate component whose sector was set;
// to within kSumTolerance. A violation is an OverrideError, unless renormalisation is asked
// for (OverrideOptions::renormalise): then the entries of the group that were NOT set are
// scaled by one common factor so that the group sums to 1 (an error still when the set
// entries alone exceed 1, or the others are all 0 and the sum is short). Failure
// probabilities are never renormalised: they need not sum to 1.
// The same path set twice is an error, as is a failure type or sector the table lacks.
#pragma once
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "engine/failure.hpp"
#include "risk/query.hpp"

namespace offrisk::risk {

/// A bad override or sweep: what() is one line naming the path and saying what is wrong,
/// e.g. "failure.engine=2: the probability must be in [0, 1] (got 2)".
class OverrideError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

/// How close to 1 a group of probabilities must sum [-].
constexpr double kSumTolerance = 1e-9;

/// One assumed probability.
struct Override {
  enum class Target { kFailure, kPosition, kWindSector, kWaveSector, kCurrentSector };
  Target target = Target::kFailure;
  engine::FailureType failure = engine::FailureType::kNone;  ///< kFailure, kPosition
  int index = 0;                                             ///< K: position or sector index
  double probability = 0.0;                                  ///< [-], in [0, 1]
  std::string path;                                          ///< as written, e.g. "failure.engine"
};

struct OverrideOptions {
  bool renormalise = false;  ///< scale the entries not set so that touched groups sum to 1
};

/// Parses "PATH=P". Throws OverrideError on an unknown path or failure name, a malformed
/// index, or P that is not a number in [0, 1].
Override parse_override(std::string_view text);

/// Applies the overrides to t (in order) and checks the sums (see the file comment).
/// Throws OverrideError, leaving t partly changed: apply to a copy when that matters.
void apply_overrides(RiskTable& t, const std::vector<Override>& overrides, const OverrideOptions& o = {});

/// One assumption varied linearly: `PATH=FROM:TO:N`, N >= 2 points from FROM to TO
/// (both ends included).
struct Sweep {
  Override target;  ///< its probability is unused
  double from = 0.0, to = 0.0;
  int points = 2;
};

/// Parses "PATH=FROM:TO:N". Throws OverrideError (bad path, FROM or TO not in [0, 1], N not
/// an integer in [2, 100000]).
Sweep parse_sweep(std::string_view text);

/// The value of point i of s: from + (to − from) · i / (points − 1), exactly `to` at the end.
double sweep_value(const Sweep& s, int i) noexcept;

struct SweepPoint {
  double value = 0.0;                     ///< the assumed probability [-]
  double probability_per_approach = 0.0;  ///< P [-]
  double frequency_per_year = 0.0;        ///< [1/year]
  double unassessed_probability = 0.0;    ///< [-]
};

/// P against the swept assumption: for each point, the table with `fixed` and the swept
/// override applied, evaluated. Throws OverrideError as apply_overrides (also when the
/// swept path is among `fixed`).
std::vector<SweepPoint> sweep(const RiskTable& t, const std::vector<Override>& fixed, const Sweep& s,
                              const QueryOptions& q = {}, const OverrideOptions& o = {});

}  // namespace offrisk::risk
