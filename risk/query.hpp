// The risk numbers of a campaign from its stored outcomes alone (docs/store.md §5): no ship
// is re-run to answer a probability question. Computation only: the tables arrive in
// memory (db/ reads them from a store, a test builds them by hand).
//
// With p_e the probability of environment cell e (per approach; the leaves of the
// refinement tree only), p_f the probability of failure f per approach, p_k|f that it
// happens at position k, and I ∈ {0, 1} the outcome indicator (collision; near miss too
// when QueryOptions::near_miss_counts, the source paper's rule):
//
//   P = Σ_e p_e · [ (1 − Σ_f p_f) · I_e,ref + Σ_f Σ_k p_f · p_k|f · I_efk ]
//
// The reference run (no failure) of a cell carries the probability that no failure
// happens, 1 − Σ_f p_f, so the weights of a cell sum to p_e and the weights of all Cases to
// 1. Consequences used by the tests:
//   - sensitivity, exact: ∂P/∂p_f = Σ_e p_e · (Σ_k p_k|f I_efk − I_e,ref);
//   - elasticity: (p_f / P) · ∂P/∂p_f (0 when P = 0);
//   - P is affine in each p_f: changing p_f by Δ changes P by exactly Δ · ∂P/∂p_f;
//   - every p_f = 0 leaves only the reference term Σ_e p_e I_e,ref.
// Cases whose outcome is `diverged` or `timeout`, or that have no outcome yet, are never
// dropped: their weight is the *unassessed* probability, reported beside P (and not in it).
//
// Annual frequency = P × approaches per year. Contributions (dominance): the part of P
// from each failure type (the reference term is its own entry, "none"), from each failure
// position, and from each sector of each climate component; fractions of P (0 when P = 0).
// Every breakdown lists all its entries (also those that contribute 0) and sums to P: the
// failure types in RiskTable order, then "none"; the positions of each failure type in
// that order ("engine@1000m"), then "none"; the sectors of each component by sector index
// ("wind from 305deg", "waves from 305deg", "current to 125deg": the direction of the
// first cell of RiskTable::cells in that sector, in [0, 360) deg, 6 significant digits). A failure Case without a position
// (position -1) weighs p_e · p_f: the failure type then has no positions.
//
// Collision-velocity histograms (the source paper's Figure 13): the weight of the counted
// Cases binned by impact speed, normal component and total, bins of 0.1 m/s from 0 to
// 3 m/s (bin k holds k/10 <= v < (k+1)/10, with the edges exactly as reported); a speed
// ≥ 3 m/s goes into the last bin, a negative one into the first; a NaN speed, or a Case
// without a RiskContact, is not binned (so the bins sum to P when every counted Case has
// its speeds). A counted near miss
// enters with the speed of its first entry into the domain. Impact-energy exceedance:
// P(E ≥ e) at every distinct stored (finite) energy of the counted Cases, energies
// increasing, probabilities decreasing.
//
// Sums run over the Cases in RiskTable order, so a table gives bit-identical numbers on
// every run. Cost: one pass over the Cases plus a sort of the counted Cases' energies.
#pragma once
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "engine/approach.hpp"
#include "engine/failure.hpp"

namespace offrisk::risk {

/// One environment cell as the sums need it.
struct RiskCell {
  std::int64_t cell_id = 0;         ///< as stored
  double probability = 0.0;         ///< p_e [-]
  int wind_sector = 0, wave_sector = 0, current_sector = 0;
  double wind_from_deg = 0.0, waves_from_deg = 0.0, current_towards_deg = 0.0;  ///< for labels
  bool leaf = true;                 ///< false: refined into children; its Cases do not enter P
};

/// One failure type with its positions.
struct RiskFailure {
  engine::FailureType type = engine::FailureType::kNone;
  double probability = 0.0;                  ///< p_f per approach [-]
  std::vector<double> at_distance_m;         ///< positions [m]
  std::vector<double> position_probability;  ///< p_k|f [-]
  /// The position each one refines (risk/refine.hpp: a child carries half its parent's
  /// p_k|f); -1, or an empty vector: a campaign position. The campaign positions sum to 1.
  std::vector<std::int32_t> position_parent{};
};

/// The contact that bins a counted Case (the velocity histograms, the energy curve): of a
/// collision its first contact with the facility (outcome.impact_*), of a near miss its
/// entry into the domain (outcome.near_miss_*). NaN: not stored.
struct RiskContact {
  double speed_mps = std::numeric_limits<double>::quiet_NaN();         ///< total speed [m/s]
  double normal_speed_mps = std::numeric_limits<double>::quiet_NaN();  ///< its component into the facility [m/s]
  double energy_J = std::numeric_limits<double>::quiet_NaN();          ///< 1/2 (m + a) v_n^2 [J]
};

/// One Case with its stored outcome. 20 bytes, the contact kept apart because only
/// collisions and near misses have one: the first touch of a table's memory is a cost of
/// its own (a 1 000 000-Case table of the 72-byte layout with six doubles inline cost
/// 0.2 s of page faults to fill on this project's VM, db/risk_reader.cpp).
struct RiskCase {
  std::int32_t cell = 0;        ///< index into RiskTable::cells
  std::int32_t failure = -1;    ///< index into RiskTable::failures; -1: the reference run
  std::int32_t position = -1;   ///< index into that failure's positions; -1: the reference run, or a failure without positions
  std::int32_t contact = -1;    ///< index into RiskTable::contacts; -1: none
  engine::RunStatus status = engine::RunStatus::kTimeout;
  bool has_outcome = false;     ///< false: not run yet (unassessed)
};

/// Everything the risk numbers need, in memory.
struct RiskTable {
  double approaches_per_year = 0.0;
  std::vector<RiskCell> cells;
  std::vector<RiskFailure> failures;
  std::vector<RiskCase> cases;
  std::vector<RiskContact> contacts;  ///< of the collisions and near misses (RiskCase::contact)
};

/// Stores k in t.contacts and points c at it.
inline void set_contact(RiskTable& t, RiskCase& c, const RiskContact& k) {
  c.contact = static_cast<std::int32_t>(t.contacts.size());
  t.contacts.push_back(k);
}

struct QueryOptions {
  bool near_miss_counts = true;  ///< count near misses as collisions (the source paper's rule)
};

struct Contribution {
  std::string label;         ///< "engine", "none"; "engine@1000m"; "wind from 305deg" ...
  double probability = 0.0;  ///< its part of P [-]
  double fraction = 0.0;     ///< probability / P [-]
};

struct Sensitivity {
  engine::FailureType failure = engine::FailureType::kNone;
  double p = 0.0;            ///< p_f [-]
  double dP_dp = 0.0;        ///< ∂P/∂p_f [-]
  double elasticity = 0.0;   ///< (p_f / P) ∂P/∂p_f [-]
};

struct HistogramBin {
  double lower_mps = 0.0, upper_mps = 0.0;
  double probability = 0.0;  ///< per approach [-]
};

struct ExceedancePoint {
  double energy_J = 0.0;
  double probability = 0.0;  ///< P(E >= energy_J) per approach [-]
};

struct RiskResult {
  double probability_per_approach = 0.0;  ///< P [-]
  double frequency_per_year = 0.0;        ///< P × approaches per year [1/year]
  double unassessed_probability = 0.0;    ///< weight of the diverged, timed-out and not-run Cases [-]
  double reference_probability = 0.0;   ///< the no-failure term of P
  double collision_probability = 0.0;   ///< the part of P from collisions (status collision) [-]
  double near_miss_probability = 0.0;   ///< weight of the near misses, in P only when near_miss_counts [-]
  double approaches_per_year = 0.0;     ///< as in the table [1/year]
  bool near_miss_counts = true;         ///< the option the numbers were computed with
  std::int64_t cases = 0, cases_counted = 0, cases_unassessed = 0;  ///< Cases of leaf cells: all, in P, unassessed
  /// Cases of leaf cells that ended in a collision, in a near miss (the latter whether
  /// counted in P or not).
  std::int64_t cases_collision = 0, cases_near_miss = 0;
  std::vector<Contribution> by_failure, by_position, by_wind_sector, by_wave_sector, by_current_sector;
  std::vector<Sensitivity> sensitivities;  ///< one per failure type, in RiskTable order
  std::vector<HistogramBin> normal_speed_histogram, total_speed_histogram;  ///< 30 bins each
  std::vector<ExceedancePoint> energy_exceedance;
};

/// The histogram bins: 30 of 0.1 m/s over [0, 3) m/s (the last one also takes faster).
constexpr int kHistogramBins = 30;
constexpr double kHistogramBinWidth_mps = 0.1;

/// The risk numbers of t. Pure; allocation proportional to the table's size.
/// Preconditions (checked, abort on violation: the table's builder has a bug): every
/// RiskCase's cell, failure and position index is in range.
RiskResult evaluate(const RiskTable& t, const QueryOptions& o = {});

}  // namespace offrisk::risk
