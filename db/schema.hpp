// The store's schema and its forward migrations (docs/store.md §4).
//
// db/schema.cpp holds THE only definition of the schema: an append-only list of
// migrations {version, summary, sql}, versions 1, 2, 3, ... in order. The version a file is
// at is SQLite's `PRAGMA user_version` (the 32-bit counter at offset 60 of the file
// header; 0 in a new file). A released migration is never edited: a change of the schema
// is a new migration at the end of the list. db/README.md documents the tables for users.
#pragma once
#include <memory>
#include <string>
#include <vector>

#include "db/database.hpp"

namespace offrisk::db {

/// One step of the schema.
struct Migration {
  int version;          ///< the user_version the file is at after this step; 1, 2, ... in order
  const char* summary;  ///< one line: what the step adds or changes
  const char* sql;      ///< the statements, run in one transaction
};

/// Every migration, in version order. Static storage; never empty.
const std::vector<Migration>& migrations();

/// The version of the newest migration: what migrate() brings a file to.
int schema_version() noexcept;

/// The file's current version (PRAGMA user_version): 0 for a new file.
int user_version(Database& db);

/// Brings the file to schema_version(): applies each migration newer than the file's
/// user_version, each in its own write transaction (BEGIN IMMEDIATE; sql; PRAGMA
/// user_version = version; COMMIT), so a failure leaves the file at the last complete
/// version. The version is re-read inside the transaction, so two processes migrating the
/// same file at once apply each step once. A file at the current version is left
/// untouched (no write). Returns the number of migrations applied.
/// Throws DbError when a migration fails (message: SQLite's, the migration's version and
/// summary) or when the file is newer than this program (user_version > schema_version()).
int migrate(Database& db);

/// A file that is not a store this program can read: missing, not an SQLite file, without
/// the offrisk schema, or at another schema version. what() is one line starting with the
/// path, e.g. "runs.db: not an offrisk store (no schema: PRAGMA user_version is 0)".
class NotAStore : public DbError {
 public:
  using DbError::DbError;
};

/// Checks that db is an offrisk store at schema_version(): user_version equals it and the
/// table `campaign` exists. Reads only. Throws NotAStore otherwise (also when the file is
/// not SQLite at all).
void check_store(Database& db);

/// Before a file is opened for writing as a store (offrisk run, refine): path is an offrisk
/// store (at any schema version migrate() takes), an empty file, or no file yet in an
/// existing directory. Reads only, and opens nothing for writing, so that a wrong path
/// changes no file: opening it read-write would already switch it to WAL mode. Throws
/// NotAStore otherwise: a directory, a missing directory, a file that is not SQLite, an
/// SQLite database of another program (tables, no offrisk schema).
void check_store_for_writing(const std::string& path);

/// Opens an existing store read-only (OpenMode::kReadOnly: nothing is created or written,
/// a running campaign may go on writing) and check_store()s it. Throws NotAStore when the
/// file does not exist or cannot be opened as a store.
std::unique_ptr<Database> open_store_read_only(const std::string& path);

}  // namespace offrisk::db
