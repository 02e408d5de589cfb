// Readers for `offrisk report` (docs/store.md §7): the campaign row, its input files
// verbatim, the refinement rounds, and the Cases that ended in a collision or a near miss,
// each with the probabilities of its cell, failure and position. Plain structs out; the
// SQL stays here. The risk numbers themselves come from the risk reader and risk::evaluate.
//
// Precondition of every function: the Database has been migrated (schema.hpp). Each throws
// DbError on any SQLite failure and on a status or failure name this program does not
// know. Thread safety: that of the Database.
#pragma once
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "db/database.hpp"
#include "db/store.hpp"
#include "engine/approach.hpp"
#include "engine/failure.hpp"

namespace offrisk::db {

/// A Case whose run ended in a collision or a near miss, with what is needed to label it,
/// weigh it and draw it. Directions in degrees as stored in environment_cell.
struct EventCaseRow {
  std::string case_key;
  engine::RunStatus status = engine::RunStatus::kCollision;  ///< kCollision or kNearMiss
  engine::FailureType failure = engine::FailureType::kNone;  ///< kNone: the reference run
  std::optional<int> position_index;                         ///< nullopt: the reference run
  std::optional<double> at_distance_m;                       ///< the failure position [m]
  int round = 1;                                             ///< the round that added the Case
  double wind_speed_mps = 0.0, wind_from_deg = 0.0;          ///< [m/s], coming FROM [deg]
  double hs_m = 0.0, waves_from_deg = 0.0;                   ///< [m], coming FROM [deg]
  double current_speed_mps = 0.0, current_towards_deg = 0.0; ///< [m/s], GOING TO [deg]
  double cell_probability = 0.0;                             ///< p_e [-]
  std::optional<double> failure_probability;                 ///< p_f [-]; nullopt: the reference run
  std::optional<double> position_probability;                ///< p_k|f [-]; nullopt: no position
  std::optional<double> failure_time_s;                      ///< when the failure happened [s]
  double end_time_s = 0.0;                                   ///< [s]
  std::optional<engine::Impact> collision;                   ///< first contact with the facility
  std::optional<engine::Impact> near_miss;                   ///< first entry of the domain
};

/// The collisions and near misses of the Cases that enter P (the view leaf_case: neither
/// in a cell refined into children nor at a position its cell refines), ordered by
/// case_key.
std::vector<EventCaseRow> read_event_cases(Database& db, std::int64_t campaign_id);

}  // namespace offrisk::db
