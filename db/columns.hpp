// The store's names of engine enums and its NULL conventions, read back (internal to db/;
// store.cpp defines them).
#pragma once
#include <optional>
#include <string>
#include <string_view>

#include "db/database.hpp"
#include "engine/approach.hpp"
#include "engine/failure.hpp"

namespace offrisk::db {

/// The status of an outcome.status name. Throws DbError for a name this program does not know.
engine::RunStatus status_from_name(std::string_view name);

/// The failure of a run_case.failure name ('none' included). Throws DbError likewise.
engine::FailureType failure_from_column(const std::string& name);

/// A REAL that is not optional in the engine: NULL is how SQLite stored a NaN.
double real_or_nan(const Statement& st, int column);

/// The six impact columns (time, x, y, speed, normal speed, energy) from column first on;
/// nullopt for a NULL time (no such impact).
std::optional<engine::Impact> read_impact(const Statement& st, int first);

}  // namespace offrisk::db
