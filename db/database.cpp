// The RAII wrappers of database.hpp over the SQLite C API.
#include "db/database.hpp"

#include <sqlite3.h>
#include <sys/stat.h>

#include <fmt/format.h>

#include "engine/assert.hpp"

namespace offrisk::db {

namespace {

// "<errmsg> -- in: <context>", the one format of every DbError (docs/architecture.md §6).
std::string error_text(sqlite3* db, std::string_view context) {
  const char* msg = db != nullptr ? sqlite3_errmsg(db) : "out of memory";
  return fmt::format("{} -- in: {}", msg, context);
}

// The single text value a PRAGMA returns, e.g. "wal" for journal_mode.
std::string pragma_value(Database& db, std::string_view pragma) {
  Statement st(db, pragma);
  if (!st.step()) throw DbError(fmt::format("no value returned -- in: {}", pragma));
  return st.column_text(0);
}

}  // namespace

// --- Database ---------------------------------------------------------------------------

Database::Database(const std::string& path, int busy_timeout_ms)
    : Database(path, OpenMode::kReadWriteCreate, busy_timeout_ms) {}

namespace {

// path as an SQLite URI filename (https://sqlite.org/uri.html): every byte but the
// unreserved ones and '/' percent-encoded, so '?', '#' and '%' in a name stay the name's
std::string uri_path(const std::string& path) {
  std::string out;
  for (const unsigned char c : path) {
    if ((c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '-' || c == '.' ||
        c == '_' || c == '~' || c == '/') {
      out += static_cast<char>(c);
    } else {
      out += fmt::format("%{:02X}", c);
    }
  }
  return out;
}

bool exists(const std::string& path) {
  struct stat info {};
  return ::stat(path.c_str(), &info) == 0;
}

}  // namespace

// A reader opens `file:PATH?mode=ro`, and adds `immutable=1` when no PATH-wal lies beside
// the store (issue 18, db/README.md "The file"). A WAL-mode file read through an ordinary
// read-only connection makes SQLite create PATH-wal and PATH-shm, which a reader cannot
// remove when it closes, and fails outright in a folder the user cannot write. Without a
// -wal file the store was closed cleanly (every offrisk connection keeps one while open), so
// the file alone holds every commit and may be read as immutable: no lock, no side file.
// With a -wal file a writer is (or was) at work: the ordinary read-only connection then
// shares its -wal and -shm and reads one commit of it. The one risk is a writer that starts
// on the store during an immutable read: SQLite cannot see it, so such a read may fail or
// be inconsistent (never the store: the reader writes nothing); read again then.
Database::Database(const std::string& path, OpenMode mode, int busy_timeout_ms) : path_(path) {
  const bool read_only = mode == OpenMode::kReadOnly;
  const int access = read_only ? SQLITE_OPEN_READONLY | SQLITE_OPEN_URI : SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE;
  const std::string name =
      read_only ? "file:" + uri_path(path) + (exists(path + "-wal") ? "?mode=ro" : "?mode=ro&immutable=1") : path;
  const int rc = sqlite3_open_v2(name.c_str(), &db_, access | SQLITE_OPEN_NOMUTEX | SQLITE_OPEN_EXRESCODE, nullptr);
  if (rc != SQLITE_OK) {
    // sqlite3_open_v2 hands back a handle even on failure (except out of memory)
    const std::string text = error_text(db_, path);
    sqlite3_close_v2(db_);
    db_ = nullptr;
    throw DbError(text);
  }
  try {
    sqlite3_busy_timeout(db_, busy_timeout_ms);
    // foreign keys are off by default in SQLite; a build without them would ignore the
    // pragma silently, hence the check
    exec("PRAGMA foreign_keys = ON");
    if (pragma_value(*this, "PRAGMA foreign_keys") != "1")
      throw DbError(fmt::format("foreign keys could not be enabled -- in: {}", path));
    // a reader keeps the file's journal mode: changing it would write
    if (read_only) {
      // a reader maps the file instead of copying its pages: a whole store read for a
      // query takes about half the CPU time (measured on a 3240-Case store)
      exec("PRAGMA mmap_size = 1073741824");
      return;
    }
    // journal_mode answers with the mode in force: anything but "wal" (":memory:" gives
    // "memory") means readers would block the writer
    const std::string journal = pragma_value(*this, "PRAGMA journal_mode = WAL");
    if (journal != "wal")
      throw DbError(fmt::format("journal_mode is '{}', expected 'wal' -- in: {}", journal, path));
    exec("PRAGMA synchronous = NORMAL");
  } catch (...) {
    sqlite3_close_v2(db_);
    db_ = nullptr;
    throw;
  }
}

Database::~Database() { sqlite3_close_v2(db_); }

void Database::exec(std::string_view sql) {
  const std::string text(sql);
  char* err = nullptr;
  const int rc = sqlite3_exec(db_, text.c_str(), nullptr, nullptr, &err);
  if (rc != SQLITE_OK) {
    const std::string msg = fmt::format("{} -- in: {}", err != nullptr ? err : sqlite3_errmsg(db_), text);
    sqlite3_free(err);
    throw DbError(msg);
  }
}

std::int64_t Database::last_insert_rowid() const noexcept { return sqlite3_last_insert_rowid(db_); }

std::int64_t Database::changes() const noexcept { return sqlite3_changes64(db_); }

// --- Statement --------------------------------------------------------------------------

Statement::Statement(Database& db, std::string_view sql) : db_(db.handle()), sql_(sql) {
  const char* tail = nullptr;
  const int rc = sqlite3_prepare_v3(db_, sql_.data(), static_cast<int>(sql_.size()),
                                    SQLITE_PREPARE_PERSISTENT, &stmt_, &tail);
  if (rc != SQLITE_OK) fail(rc);
  if (stmt_ == nullptr) throw DbError(fmt::format("no SQL statement -- in: {}", sql_));
  // a second statement after the first would be silently ignored by step()
  for (const char* p = tail; p != nullptr && p < sql_.data() + sql_.size(); ++p) {
    if (*p != ' ' && *p != '\n' && *p != '\t' && *p != '\r' && *p != ';') {
      sqlite3_finalize(stmt_);
      stmt_ = nullptr;
      throw DbError(fmt::format("more than one SQL statement -- in: {}", sql_));
    }
  }
}

Statement::~Statement() { sqlite3_finalize(stmt_); }

void Statement::fail(int rc) const {
  throw DbError(fmt::format("{} ({}) -- in: {}", sqlite3_errmsg(db_), sqlite3_errstr(rc), sql_));
}

void Statement::check_bind(int rc) const {
  if (rc != SQLITE_OK) fail(rc);
}

Statement& Statement::bind(int index, double value) {
  check_bind(sqlite3_bind_double(stmt_, index, value));
  return *this;
}

Statement& Statement::bind(int index, std::int64_t value) {
  check_bind(sqlite3_bind_int64(stmt_, index, static_cast<sqlite3_int64>(value)));
  return *this;
}

Statement& Statement::bind(int index, int value) { return bind(index, static_cast<std::int64_t>(value)); }

Statement& Statement::bind(int index, std::string_view value) {
  check_bind(sqlite3_bind_text64(stmt_, index, value.data(), value.size(), SQLITE_TRANSIENT, SQLITE_UTF8));
  return *this;
}

Statement& Statement::bind(int index, std::nullopt_t) {
  check_bind(sqlite3_bind_null(stmt_, index));
  return *this;
}

Statement& Statement::bind(int index, const std::optional<double>& value) {
  return value ? bind(index, *value) : bind(index, std::nullopt);
}

Statement& Statement::bind(int index, const std::optional<std::int64_t>& value) {
  return value ? bind(index, *value) : bind(index, std::nullopt);
}

bool Statement::step() {
  const int rc = sqlite3_step(stmt_);
  if (rc == SQLITE_ROW) return true;
  if (rc == SQLITE_DONE) return false;
  fail(rc);
}

void Statement::run() {
  while (step()) {
  }
  reset();
}

void Statement::reset() noexcept {
  sqlite3_reset(stmt_);
  sqlite3_clear_bindings(stmt_);
}

double Statement::column_double(int column) const noexcept { return sqlite3_column_double(stmt_, column); }

std::int64_t Statement::column_int64(int column) const noexcept {
  return static_cast<std::int64_t>(sqlite3_column_int64(stmt_, column));
}

std::string Statement::column_text(int column) const {
  const unsigned char* text = sqlite3_column_text(stmt_, column);
  if (text == nullptr) return {};
  const int bytes = sqlite3_column_bytes(stmt_, column);
  return std::string(reinterpret_cast<const char*>(text), static_cast<std::size_t>(bytes));
}

std::string_view Statement::column_text_view(int column) const noexcept {
  const unsigned char* text = sqlite3_column_text(stmt_, column);
  if (text == nullptr) return {};
  return {reinterpret_cast<const char*>(text), static_cast<std::size_t>(sqlite3_column_bytes(stmt_, column))};
}

bool Statement::column_is_null(int column) const noexcept {
  return sqlite3_column_type(stmt_, column) == SQLITE_NULL;
}

std::optional<double> Statement::column_optional_double(int column) const noexcept {
  if (column_is_null(column)) return std::nullopt;
  return column_double(column);
}

Statement::ColumnType Statement::column_type(int column) const noexcept {
  switch (sqlite3_column_type(stmt_, column)) {
    case SQLITE_INTEGER: return ColumnType::kInteger;
    case SQLITE_FLOAT: return ColumnType::kReal;
    case SQLITE_TEXT: return ColumnType::kText;
    case SQLITE_BLOB: return ColumnType::kBlob;
    default: return ColumnType::kNull;
  }
}

int Statement::column_count() const noexcept { return sqlite3_column_count(stmt_); }

std::string Statement::column_name(int column) const {
  const char* name = sqlite3_column_name(stmt_, column);
  return name != nullptr ? name : "";
}

// --- Transaction ------------------------------------------------------------------------

Transaction::Transaction(Database& db) : db_(db), nested_(sqlite3_get_autocommit(db.handle()) == 0) {
  // inside another transaction: a savepoint, so that a writer can group several (the
  // campaign's set-up is one transaction made of the table writers' own)
  db_.exec(nested_ ? "SAVEPOINT offrisk_nested" : "BEGIN IMMEDIATE");
}

Transaction::~Transaction() {
  if (committed_) return;
  // errors ignored on purpose: a destructor must not throw, and a failed ROLLBACK leaves
  // SQLite to roll back when the connection closes
  if (nested_) {
    sqlite3_exec(db_.handle(), "ROLLBACK TO offrisk_nested; RELEASE offrisk_nested", nullptr, nullptr, nullptr);
  } else {
    sqlite3_exec(db_.handle(), "ROLLBACK", nullptr, nullptr, nullptr);
  }
}

void Transaction::commit() {
  OFFRISK_DEMAND(!committed_);
  db_.exec(nested_ ? "RELEASE offrisk_nested" : "COMMIT");
  committed_ = true;
}

}  // namespace offrisk::db
