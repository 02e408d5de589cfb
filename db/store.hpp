// Writers and readers of the store (docs/store.md §3, §4): plain structs in, plain structs
// out; the SQL stays in db/. The tables and their columns are defined in db/schema.cpp and
// documented for users in db/README.md; the structs below map 1:1 onto their rows, so
// their fields carry the columns' unit suffixes (docs/architecture.md §4).
//
// Every writer runs in one transaction of its own (BEGIN IMMEDIATE ... COMMIT): it stores
// all of its rows or, when it throws, none of them. Each throws DbError on any SQLite
// failure, including a constraint of the schema (a key stored twice, a probability
// outside [0, 1], a reference to a row that does not exist). Writers must not be called
// inside a Transaction of the caller (SQLite has no nested transactions).
//
// Order of writing, as the foreign keys require: campaign -> input files, failure types
// -> failure positions, environment cells -> run cases -> outcomes (with their traces).
//
// Precondition of every function: the Database has been migrated (schema.hpp). Thread
// safety: that of the Database (one thread per connection).
#pragma once
#include <cstdint>
#include <optional>
#include <string>
#include <unordered_set>
#include <vector>

#include "db/database.hpp"
#include "engine/approach.hpp"
#include "engine/failure.hpp"

namespace offrisk::db {

/// A row of `campaign`.
struct CampaignRow {
  std::string name;                  ///< the campaign's name
  std::string engine_version;        ///< the engine's model version
  std::int64_t seed = 0;             ///< the campaign seed
  double approaches_per_year = 0.0;  ///< [1/year], >= 0
  std::string input_hash;            ///< hex digest of all input files
  std::string created_utc;           ///< ISO 8601 UTC, "YYYY-MM-DDTHH:MM:SSZ"
};

/// A row of `input_file` (without its campaign_id): one input file verbatim.
struct InputFileRow {
  std::string path;          ///< as the campaign file referenced it
  std::string content_hash;  ///< hex digest of content
  std::string content;       ///< the file's text
};

/// A row of `environment_cell` (without its campaign_id). Directions in degrees as in the
/// scenario files: wind and waves coming FROM, current GOING TO, clockwise from north.
struct EnvironmentCellRow {
  std::optional<std::int64_t> cell_id;         ///< nullopt: SQLite assigns one
  int round = 1;                               ///< the round that adds the cell, >= 1
  std::optional<std::int64_t> parent_cell_id;  ///< the cell this one refines; nullopt in round 1
  int wind_sector = 0;                         ///< sector indices, from 0
  int wave_sector = 0;
  int current_sector = 0;
  double wind_speed_mps = 0.0;       ///< [m/s], >= 0
  double wind_from_deg = 0.0;        ///< [deg]
  double hs_m = 0.0;                 ///< significant wave height [m], >= 0
  double tp_s = 0.0;                 ///< peak period [s], >= 0
  double waves_from_deg = 0.0;       ///< [deg]
  double current_speed_mps = 0.0;    ///< [m/s], >= 0
  double current_towards_deg = 0.0;  ///< [deg]
  double probability = 0.0;          ///< p_e per approach [-], in [0, 1]
  // schema v2: the box the cell stands for (lower <= the value run <= upper, directions
  // unwrapped around it); nullopt: a point, or a cell written before v2, whose box
  // follows from the campaign's sectors (risk/refine.hpp)
  std::optional<double> wind_from_lower_deg, wind_from_upper_deg;              ///< [deg]
  std::optional<double> waves_from_lower_deg, waves_from_upper_deg;            ///< [deg]
  std::optional<double> current_towards_lower_deg, current_towards_upper_deg;  ///< [deg]
  std::optional<double> wind_speed_lower_mps, wind_speed_upper_mps;            ///< [m/s]
  std::optional<double> hs_lower_m, hs_upper_m;                                ///< [m]
  std::optional<double> current_speed_lower_mps, current_speed_upper_mps;      ///< [m/s]
  std::optional<std::string> split_axis;  ///< the axis the parent was bisected along (risk::axis_name); nullopt in round 1
};

/// A row of `failure_type` (without its campaign_id).
struct FailureTypeRow {
  engine::FailureType failure = engine::FailureType::kNone;  ///< stored as failure_name()
  double probability_per_approach = 0.0;                     ///< p_f [-], in [0, 1]
};

/// A row of `failure_position` (without its campaign_id). Its failure must have a
/// FailureTypeRow already.
struct FailurePositionRow {
  engine::FailureType failure = engine::FailureType::kNone;  ///< stored as failure_name()
  int position_index = 0;                                    ///< k, >= 0
  double at_distance_m = 0.0;                                ///< fails at distance to go <= this [m]
  double probability = 0.0;                                  ///< p_k|f [-], in [0, 1]
  // schema v2: the position tree of a failure (risk/refine.hpp)
  std::optional<int> parent_position_index{};  ///< the position this one bisects; nullopt: a campaign position
  int round = 1;                             ///< the round that added it, >= 1
  std::optional<double> lower_m{}, upper_m{};  ///< the interval of distance to go it stands for [m]; nullopt: from the campaign
};

/// A row of `run_case` (without its campaign_id): one Case of the run matrix.
struct RunCaseRow {
  std::string case_key;                                      ///< 16 lower-case hex digits
  std::int64_t cell_id = 0;                                  ///< an environment_cell of the campaign
  engine::FailureType failure = engine::FailureType::kNone;  ///< kNone: the reference run
  std::optional<int> position_index;                         ///< a failure_position of this failure; nullopt: none
  std::optional<double> at_distance_m;                       ///< [m]; nullopt with position_index
  int round = 1;                                             ///< the round that adds the case, >= 1
};

/// A row of `round` (without its campaign_id).
struct RoundRow {
  int round = 1;                                    ///< >= 1
  std::int64_t cases_added = 0;                     ///< >= 0
  std::optional<double> probability_per_approach;   ///< P after the round [-]; nullopt: not yet computed
  std::optional<std::string> stop_rule;             ///< the rule that ended refinement; nullopt: none
  std::optional<double> unassessed_probability{};   ///< schema v2: weight of diverged, timed-out, missing runs [-]
};

/// One finished Case: its key, the engine's Outcome and (for collisions and near misses;
/// may be empty) the trace simulate_approach() filled.
struct StoredOutcome {
  std::string case_key;
  engine::Outcome outcome;
  std::vector<engine::TraceSample> trace;
};

/// The campaign of a store with its id.
struct StoredCampaign {
  std::int64_t campaign_id = 0;
  CampaignRow row;
};

/// The store's campaign (the first one: a file normally holds one); nullopt: none (an
/// empty store).
std::optional<StoredCampaign> read_campaign(Database& db);

/// The campaign's input files in the order they were written (the campaign file first).
std::vector<InputFileRow> read_input_files(Database& db, std::int64_t campaign_id);

/// Inserts a campaign and returns its campaign_id.
std::int64_t insert_campaign(Database& db, const CampaignRow& row);

/// Inserts the campaign's input files. A path stored twice is an error.
void insert_input_files(Database& db, std::int64_t campaign_id, const std::vector<InputFileRow>& rows);

/// Inserts environment cells and returns their cell_ids, in the order of rows (given ids
/// are kept; SQLite assigns the others). A parent must be stored before, or earlier in
/// rows.
std::vector<std::int64_t> insert_cells(Database& db, std::int64_t campaign_id,
                                       const std::vector<EnvironmentCellRow>& rows);

/// Inserts failure types. A name stored twice for the campaign is an error.
void insert_failure_types(Database& db, std::int64_t campaign_id, const std::vector<FailureTypeRow>& rows);

/// Inserts failure positions.
void insert_failure_positions(Database& db, std::int64_t campaign_id,
                              const std::vector<FailurePositionRow>& rows);

/// Inserts run cases. A case_key stored twice (in any campaign of the file) is an error:
/// keys are unique in a file.
void insert_run_cases(Database& db, std::int64_t campaign_id, const std::vector<RunCaseRow>& rows);

/// Inserts a round. Storing a round twice is an error.
void insert_round(Database& db, std::int64_t campaign_id, const RoundRow& row);

/// Sets the P, the stop rule and the unassessed probability of a stored round. Throws
/// DbError when there is no such round.
void finish_round(Database& db, std::int64_t campaign_id, int round, double probability_per_approach,
                  const std::optional<std::string>& stop_rule,
                  const std::optional<double>& unassessed_probability = std::nullopt);

/// Writes one batch of finished Cases in ONE transaction: each Case's outcome row (its
/// presence marks the Case done) and its trace rows. All or nothing: when any row fails
/// (a key stored before or twice in the batch, a key with no run_case, an Outcome whose
/// failure differs from its run_case's, a status outside the list) nothing of the batch
/// is stored and DbError is thrown. An empty batch writes nothing.
/// Stored as is: every double exactly, except that -0.0 reads back as +0.0 (SQLite keeps
/// integral REALs as integers) and NaN as a NULL (read back as NaN, see read_outcome);
/// Outcome::failure is not stored in outcome (it is run_case.failure).
void write_outcomes(Database& db, const std::vector<StoredOutcome>& batch);

/// The keys of every Case with a stored outcome (of every campaign in the file): the
/// Cases a resumed or refined campaign skips.
std::unordered_set<std::string> stored_keys(Database& db);

/// The outcome stored for key, or nullopt when there is none. Outcome::failure comes from
/// run_case. A NULL in a column that is not optional in Outcome reads as NaN. reason
/// points to a process-lifetime copy of the stored sentence (one per distinct sentence,
/// shared by all readers; thread-safe). Outcome::conduct of a row written before schema
/// v5 (its conduct columns NULL: not recorded) has NaN figures and zero counts. Throws
/// DbError on a status or failure name this program does not know.
std::optional<engine::Outcome> read_outcome(Database& db, const std::string& key);

/// The trace stored for key, in time order; empty when there is none. Same NULL rule.
std::vector<engine::TraceSample> read_trace(Database& db, const std::string& key);

}  // namespace offrisk::db
