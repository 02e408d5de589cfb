// The run matrix of a campaign (docs/store.md §2): environment cells (wind x wave x current
// sectors, uncorrelated), and for each cell one reference run without a failure plus one
// run per failure type and position. Each Case has a stable key, a hash of its canonical
// physical inputs and the engine model version, so that a resumed or refined campaign
// never runs a key twice and the same key always means the same result.
// Computation only: no files, no database (docs/architecture.md §3).
#pragma once
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "engine/approach.hpp"
#include "scenarios/campaign_file.hpp"

namespace offrisk::risk {

/// The version of the engine's models that keys carry: bump it whenever a change to the
/// physics can change an Outcome, so that stored results of the old models are not reused.
constexpr const char* kEngineModelVersion = "offrisk-engine/9";

/// One environment cell: one sector of each component and the product of their
/// probabilities (uncorrelated components, docs/store.md §2); or, for a campaign in the
/// joint form ([[climate.cell]]), its i-th cell with the sector indices i, i, i, so that
/// the store, resume, refinement and query see the same identity scheme.
struct EnvironmentCell {
  int wind = 0, waves = 0, current = 0;  ///< sector indices
  double probability = 0.0;              ///< p_e [-]
  engine::Environment env;
};

/// One Case of the matrix.
struct RunCase {
  std::uint64_t key = 0;
  int cell = 0;                          ///< index into the cells
  engine::FailureType failure = engine::FailureType::kNone;  ///< kNone: the reference run
  int position = -1;                     ///< index into the failure's positions; -1 for the reference
  double at_distance = 0.0;              ///< [m]
  double weight = 0.0;                   ///< p_e p_f p_k|f (reference: p_e (1 − Σ p_f), as risk/query.hpp weighs it) [-]
  /// A sampled Case's delays (risk/sampled_matrix.hpp) [s]; < 0: the campaign's
  /// [failure_parameters] (every grid Case).
  double human_delay = -1.0, detection_delay = -1.0;
  /// A sampled Case's factor on every tug's force time constant T (engine/tug.hpp's lag)
  /// [-]; 1: the tug files' T (every grid Case). The engine case has no place for it: it
  /// changes the model (model_of), and the key (case_key with it).
  double tug_time_constant_scale = 1.0;
  /// A sampled Case's loading condition (risk/sampled_matrix.hpp u_11): mean draught and
  /// trim [m]; draught 0: the scenario's vessel (every grid Case). Like the tug lag it
  /// changes the model (model_of) and the key (sampled_matrix.cpp adds "loading=d,τ;").
  double loading_draught = 0.0, loading_trim = 0.0;
  /// A sampled Case's realisation seed of the gusts (engine/gust.hpp, [sampling]
  /// realisations; risk/sampled_matrix.hpp u_10); none: the base scenario's gust_seed
  /// (every grid Case). make_case puts it in the engine case, so case_key has it.
  std::optional<std::uint64_t> realisation_seed;
};

struct Matrix {
  std::vector<EnvironmentCell> cells;
  std::vector<RunCase> cases;   ///< cell by cell: the reference run, then failures x positions
  int failure_runs = 0, reference_runs = 0, failure_types = 0, positions = 0;
};

/// Expands a loaded campaign into its matrix (deterministic order).
Matrix expand_matrix(const scenarios::Campaign& c);

/// The fully specified engine case of one matrix entry.
engine::ApproachCase make_case(const scenarios::Campaign& c, const EnvironmentCell& cell, const RunCase& rc);

/// The model a Case runs with: the campaign's, or a copy with every tug's time constant
/// multiplied by rc.tug_time_constant_scale when that is not 1 (the mooring master's design
/// stays the campaign's: he plans with the tugs he expects, assumption), and with the ship
/// at rc's loading condition when rc.loading_draught > 0 (engine::vessel_at_loading between
/// the campaign's [sampling] loaded_vessel and the scenario's vessel), the mooring master's
/// LQ design redone for that ship (engine::design_autopilot: a master knows his ship's
/// condition; the campaign file is refused when no design stabilises the ship at the
/// interval's ends and three points between, and should one still fail between them the
/// campaign's design is kept). `copy` holds the copy; the result points at it or at c.base.model.
const engine::ApproachModel& model_of(const scenarios::Campaign& c, const RunCase& rc,
                                      std::optional<engine::ApproachModel>& copy);

/// FNV-1a, 64 bit (Fowler, Noll & Vo): h after the bytes of s. Simple, stable, and enough
/// to tell cases apart; the case keys and the weather-window job keys (risk/limits.hpp).
std::uint64_t fnv1a(std::uint64_t h, std::string_view s) noexcept;
constexpr std::uint64_t kFnvOffset = 0xcbf29ce484222325ull;  ///< its offset basis

/// The key of a case: FNV-1a 64 over the canonical text of the campaign's physical inputs
/// (every input file's content, the simulation settings), the cell's environment, the
/// failure, its position and parameters, the gusts' spectrum and seed when there are gusts
/// (engine/gust.hpp; none: nothing added), and kEngineModelVersion. Doubles are written with
/// 17 significant digits, so equal inputs give equal keys on every machine. A departure's
/// failure at a distance (while leaving, engine/failure.hpp) also carries a marker: the
/// engine before that rule ignored such a position, and its stored results must not be
/// taken for these.
std::uint64_t case_key(const scenarios::Campaign& c, const engine::ApproachCase& run);

/// The part of every case key that only the campaign decides (kEngineModelVersion and the
/// input files' contents), for case_key(inputs, c, run): hashing every input file once
/// per Case took minutes for a 10^7-run campaign (issue 18).
std::uint64_t inputs_key(const scenarios::Campaign& c);
/// case_key(c, run), with inputs = inputs_key(c) computed once for all the Cases.
std::uint64_t case_key(std::uint64_t inputs, const scenarios::Campaign& c, const engine::ApproachCase& run);

/// case_key(inputs, c, run) with a tug time-constant factor other than 1 added to the text
/// hashed ("tug_T_scale=...;"); a factor of 1 leaves the key as it was.
std::uint64_t case_key(std::uint64_t inputs, const scenarios::Campaign& c, const engine::ApproachCase& run,
                       double tug_time_constant_scale);

/// The key as 16 lowercase hex digits (the store's text form).
std::string key_text(std::uint64_t key);

}  // namespace offrisk::risk
