// The store's names of engine enums, read back (internal to db/; store.cpp defines them).
#pragma once
#include <string>

#include "engine/approach.hpp"
#include "engine/failure.hpp"

namespace offrisk::db {

/// The status of an outcome.status name. Throws DbError for a name this program does not know.
engine::RunStatus status_from_name(const std::string& name);

/// The failure of a run_case.failure name ('none' included). Throws DbError likewise.
engine::FailureType failure_from_column(const std::string& name);

}  // namespace offrisk::db
