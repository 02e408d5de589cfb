// Readers and writers of the store for refinement rounds (docs/store.md §6, schema v2):
// the refinement tree (cells with their boxes,
// position trees, every Case with its status) as risk::RefineTable, a round's proposal,
// and the `round` table as risk::RoundRecord (P by round, for query and the report).
//
// Same rules as store.hpp: each writer is one transaction (a SAVEPOINT inside the
// caller's), DbError on any SQLite failure or constraint; the file must be migrated.
#pragma once
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "db/database.hpp"
#include "db/store.hpp"
#include "risk/refine.hpp"
#include "risk/rounds.hpp"

namespace offrisk::db {

/// A campaign's refinement tree and the key of each of its Cases (parallel to table.cases).
struct StoredRefinement {
  risk::RefineTable table;
  std::vector<std::string> case_keys;
};

/// Reads the tree: cells in cell_id order (parent indices resolved, leaves marked),
/// failures in the order written with their positions by position_index, Cases in the
/// order written with their outcome's status (nullopt: not run). A box or position
/// interval the store does not hold (a store written before schema v2) is taken from
/// round_one (risk::initial_table of the campaign): the cell with the same sector
/// indices, the failure of the same type at the same position_index. Throws DbError when
/// the store and round_one disagree, or a failure's positions are not 0, 1, 2, ...
StoredRefinement read_refinement(Database& db, std::int64_t campaign_id, const risk::RefineTable& round_one);

/// The rows of round-1 cells and positions of t (cmd_run writes them): everything of
/// EnvironmentCellRow / FailurePositionRow including the v2 boxes and intervals.
std::vector<EnvironmentCellRow> cell_rows(const risk::RefineTable& t);
std::vector<FailurePositionRow> position_rows(const risk::RefineTable& t);

/// Writes one round in one transaction: the proposal's cells (parents: the stored ids of
/// t's cells), positions and Cases (keys[i] for p.cases[i]) and the row of `round`
/// (cases_added = p.cases.size(), P not yet known). Returns the new cells' ids in order.
std::vector<std::int64_t> insert_round_proposal(Database& db, std::int64_t campaign_id, int round,
                                                const risk::RefineTable& t, const risk::Proposal& p,
                                                const std::vector<std::string>& keys);

/// The campaign's rounds in order, relative changes filled (risk::fill_relative_changes).
std::vector<risk::RoundRecord> read_rounds(Database& db, std::int64_t campaign_id);

}  // namespace offrisk::db
