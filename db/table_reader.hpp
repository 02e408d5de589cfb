// Generic reading of whole tables, for exports (`offrisk export`): the user tables of a
// file and every row of one, with the values as SQLite stores them. No formatting here
// (reports/ does that); the column names are the schema's, so they carry the units
// (db/README.md).
#pragma once
#include <cstdint>
#include <functional>
#include <string>
#include <variant>
#include <vector>

#include "db/database.hpp"

namespace offrisk::db {

/// One stored value: NULL, INTEGER, REAL or TEXT (a BLOB reads as TEXT of its bytes; the
/// store has none).
using SqlValue = std::variant<std::monostate, std::int64_t, double, std::string>;

/// The user tables of the file (not sqlite_*), in the order the schema created them.
std::vector<std::string> table_names(Database& db);

/// Calls on_columns once with the table's column names (generated columns included), then
/// on_row for every row: rowid order for an ordinary table, primary-key order for a
/// WITHOUT ROWID one. The row vector is reused between calls. All in one read transaction
/// (unless the caller has one open). Throws DbError (also for a table that does not exist).
void read_table(Database& db, const std::string& table,
                const std::function<void(const std::vector<std::string>&)>& on_columns,
                const std::function<void(const std::vector<SqlValue>&)>& on_row);

}  // namespace offrisk::db
