// The reader of the risk query: a store's probability tables, Cases and outcomes into a
// risk::RiskTable (risk/query.hpp), so that risk::evaluate() answers from the store alone
// (docs/store.md §5). The probabilities come from the store's own tables (environment_cell,
// failure_type, failure_position) every time: an UPDATE of those tables changes the next
// answer.
//
// What is read, per campaign:
//   - campaign.approaches_per_year;
//   - every environment_cell, in cell_id order, with leaf = "no cell has it as its
//     parent_cell_id" (the cells of P are the leaves, docs/store.md §6);
//   - the failure types in the order they were stored (rowid), with their positions in
//     position_index order (a gap in the indices is a position of probability 0 at NaN m);
//   - every run_case in the order it was stored (rowid), with its outcome (matched by
//     case_key): a Case without an outcome row is has_outcome = false (unassessed). Left out: a Case at
//     a position its cell refines (schema v2: the cell also has Cases at that position's
//     children, failure_position.parent_position_index), whose probability its children
//     carry (risk/refine.hpp) — the Cases read are those of the view leaf_case, plus the
//     Cases of non-leaf cells. Of the outcome only the status is read and, as the Case's
//     RiskContact, of a collision its impact_* speeds and energy, of a near miss its
//     near_miss_* ones (NaN where the store has NULL).
// One pass over run_case and one over outcome, each in rowid order and joined here (no
// per-Case query, no SQLite join: see read_outcomes in the .cpp for the figures).
//
// Errors: DbError on any SQLite failure, on a name the program does not know (failure
// type, status), and on a Case that refers to a cell, failure type or position the tables
// lack. Precondition: the file is a store at the current schema (check_store()).
#pragma once
#include <cstdint>
#include <vector>

#include "db/database.hpp"
#include "risk/query.hpp"

namespace offrisk::db {

/// The campaign_id of every campaign in the file, increasing.
std::vector<std::int64_t> campaign_ids(Database& db);

/// The risk table of campaign campaign_id. Throws DbError when there is no such campaign.
risk::RiskTable read_risk_table(Database& db, std::int64_t campaign_id);

/// The risk table of the file's only campaign. Throws DbError when the file holds no
/// campaign or more than one.
risk::RiskTable read_risk_table(Database& db);

}  // namespace offrisk::db
