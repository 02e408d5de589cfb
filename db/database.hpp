// RAII wrappers of the SQLite C API used by the store (docs/store.md §4): a connection
// (Database), a prepared statement (Statement) following SQLite's
// prepare -> bind -> step -> reset -> finalize lifecycle, and a write transaction
// (Transaction). Every failure throws DbError carrying SQLite's message and the SQL text
// or the file path (docs/architecture.md §6).
//
// Threading: one Database per thread. Connections are opened with SQLITE_OPEN_NOMUTEX
// (SQLite's multi-thread mode): a connection, and its statements and transactions, must
// never be used by two threads at once. The store has one writer thread owning one
// connection; TBB workers never touch SQLite. Separate connections (in this process or
// others) may read while one writes (WAL).
//
// Lifetimes: a Statement and a Transaction keep a reference to their Database, which must
// outlive them. The connection is closed with sqlite3_close_v2, so a statement left over
// by mistake delays the close instead of failing it.
#pragma once
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>

struct sqlite3;
struct sqlite3_stmt;

namespace offrisk::db {

/// A failure of SQLite: opening a file, preparing or running SQL, a constraint violation
/// (CHECK, UNIQUE, PRIMARY KEY, FOREIGN KEY), a busy database after the busy timeout, or a
/// schema newer than this program. what() is "<sqlite3_errmsg> -- in: <SQL text or path>"
/// (for example "no such column: nope -- in: SELECT nope FROM outcome").
class DbError : public std::runtime_error {
 public:
  explicit DbError(const std::string& what) : std::runtime_error(what) {}
};

/// A store whose content breaks offrisk's rules: an index out of range, a probability
/// that is not one (non-finite, negative, above 1), sums that do not hold, a reference to
/// a row that is not there, an unknown name. Bad input, not a failure of the program:
/// `offrisk` exits with status 2. what() is "<path>: not a valid offrisk store:
/// <table.column>: <what is wrong> (got X, expected Y)".
class DamagedStore : public DbError {
 public:
  explicit DamagedStore(const std::string& what) : DbError(what) {}
};

/// How a connection opens its file.
enum class OpenMode {
  kReadWriteCreate,  ///< read-write, the file created if absent, set up for writing (WAL)
  kReadOnly,         ///< read-only, the file must exist; nothing is written or created
};

/// One connection to a database file.
///
/// On construction the file is opened read-write (created if absent) and set up:
///   PRAGMA foreign_keys = ON        (checked: SQLite reports it as on afterwards)
///   PRAGMA journal_mode = WAL       (checked: the file must end up in WAL mode, so
///                                    readers never block the writer and vice versa)
///   PRAGMA synchronous = NORMAL     (set explicitly: with WAL, a commit is durable
///                                    against a crash of the process; a power cut may
///                                    lose the last commits but never corrupts the file)
///   sqlite3_busy_timeout(busy_timeout_ms)
/// The schema is not touched: call migrate() (schema.hpp) for that.
/// Throws DbError (message: SQLite's message and the path) when the file cannot be opened
/// or set up, e.g. when its directory does not exist, or the path is ":memory:" (an
/// in-memory database cannot be in WAL mode). Not copyable, not movable.
class Database {
 public:
  /// Opens (or creates) the database file at path. busy_timeout_ms: how long a statement
  /// waits for a lock held by another connection before failing with "database is
  /// locked" [ms], >= 0.
  explicit Database(const std::string& path, int busy_timeout_ms = 5000);
  /// Opens the file in the given mode. kReadWriteCreate is the constructor above. kReadOnly
  /// opens an existing file without creating it (SQLITE_OPEN_READONLY: a missing file is
  /// a DbError "unable to open database file") and sets only foreign_keys, the busy
  /// timeout and PRAGMA mmap_size = 1 GiB (pages read through a memory map, not copied):
  /// the journal mode is the file's own (a store is in WAL, so reading never blocks a
  /// writer). A file that is not SQLite throws DbError "file is not a database" here or
  /// at the first read.
  Database(const std::string& path, OpenMode mode, int busy_timeout_ms = 5000);
  /// Closes the connection (sqlite3_close_v2). Never throws.
  ~Database();
  Database(const Database&) = delete;
  Database& operator=(const Database&) = delete;

  /// Runs one or more SQL statements separated by ';' that return no rows one needs
  /// (sqlite3_exec). Throws DbError with the message and the SQL text.
  void exec(std::string_view sql);

  /// The rowid of the last row inserted on this connection (sqlite3_last_insert_rowid).
  std::int64_t last_insert_rowid() const noexcept;
  /// Rows changed by the last INSERT, UPDATE or DELETE (sqlite3_changes64).
  std::int64_t changes() const noexcept;

  const std::string& path() const noexcept { return path_; }
  /// The raw handle, for the wrappers in this folder. Never null.
  sqlite3* handle() const noexcept { return db_; }

 private:
  sqlite3* db_ = nullptr;
  std::string path_;
};

/// A prepared statement, reused across rows: bind -> step -> (read columns) -> reset.
///
/// Prepared with sqlite3_prepare_v3(SQLITE_PREPARE_PERSISTENT): it is meant to live for a
/// whole batch. Parameter and column indices follow SQLite: parameters are 1-based (?1,
/// ?2, ...), columns 0-based. Exactly one statement per SQL text (trailing whitespace is
/// allowed, a second statement is a DbError). Not copyable, not movable.
class Statement {
 public:
  /// Throws DbError (message and SQL text) when sql does not compile.
  Statement(Database& db, std::string_view sql);
  /// sqlite3_finalize. Never throws.
  ~Statement();
  Statement(const Statement&) = delete;
  Statement& operator=(const Statement&) = delete;

  /// Binds parameter index (1-based). Each returns *this, so binds chain. Throws DbError
  /// on an index out of range. A NaN double is stored by SQLite as NULL.
  Statement& bind(int index, double value);
  Statement& bind(int index, std::int64_t value);
  /// Forwards to the int64 overload (so that bind(1, 3) and bind(1, flag) are not ambiguous).
  Statement& bind(int index, int value);
  /// The text is copied by SQLite (SQLITE_TRANSIENT): value may die after the call.
  Statement& bind(int index, std::string_view value);
  Statement& bind(int index, std::nullopt_t);
  /// NULL when value is empty, else the value.
  Statement& bind(int index, const std::optional<double>& value);
  Statement& bind(int index, const std::optional<std::int64_t>& value);

  /// Runs the statement one step. Returns true when a row is available (read it with the
  /// column_* functions), false when the statement has finished. Throws DbError on any
  /// error, including constraint violations (the message names the constraint).
  bool step();
  /// Runs a statement expected to return no row (INSERT, UPDATE, DELETE) to completion,
  /// then reset(). Throws DbError on error.
  void run();
  /// sqlite3_reset + sqlite3_clear_bindings: ready for the next row. Never throws (an
  /// error of the last step was already thrown by step()).
  void reset() noexcept;

  /// Columns of the current row (0-based), valid after step() returned true. A NULL reads
  /// as 0.0, 0 or "" respectively; test with column_is_null first when NULL is allowed.
  double column_double(int column) const noexcept;
  std::int64_t column_int64(int column) const noexcept;
  /// A copy of the column's text.
  std::string column_text(int column) const;
  /// The column's text without a copy: valid until the next step(), reset() or column
  /// read of this column as another type. Empty for NULL.
  std::string_view column_text_view(int column) const noexcept;
  bool column_is_null(int column) const noexcept;
  /// nullopt for NULL, else the value.
  std::optional<double> column_optional_double(int column) const noexcept;

  /// The storage class of a column of the current row (sqlite3_column_type).
  enum class ColumnType { kInteger, kReal, kText, kBlob, kNull };
  ColumnType column_type(int column) const noexcept;
  /// Columns of the result (valid once prepared) and their names as SQLite reports them.
  int column_count() const noexcept;
  std::string column_name(int column) const;

  const std::string& sql() const noexcept { return sql_; }

 private:
  [[noreturn]] void fail(int rc) const;  // message: sqlite3_errmsg + errstr + the SQL text
  void check_bind(int rc) const;

  sqlite3* db_;
  sqlite3_stmt* stmt_ = nullptr;
  std::string sql_;
};

/// A write transaction: BEGIN IMMEDIATE on construction (takes the write lock at once,
/// waiting up to the busy timeout; throws DbError "database is locked" after that);
/// ROLLBACK on destruction unless commit() succeeded. The destructor never throws, so an
/// exception anywhere in the scope undoes everything written in it. Opened inside another
/// transaction it is a SAVEPOINT of it (released by commit(), rolled back to otherwise), so
/// writers that make their own transactions can be grouped into one. Not copyable, not
/// movable.
class Transaction {
 public:
  explicit Transaction(Database& db);
  ~Transaction();
  Transaction(const Transaction&) = delete;
  Transaction& operator=(const Transaction&) = delete;

  /// COMMIT. Throws DbError when the commit fails (the destructor then rolls back).
  /// Precondition: not committed yet.
  void commit();

 private:
  Database& db_;
  bool nested_ = false;
  bool committed_ = false;
};

}  // namespace offrisk::db
