// The generic table reader of table_reader.hpp.
#include "db/table_reader.hpp"

#include <sqlite3.h>

#include <fmt/format.h>

namespace offrisk::db {

namespace {

// an SQL identifier in double quotes, inner quotes doubled
std::string quoted(const std::string& name) {
  std::string out = "\"";
  for (const char ch : name) out += ch == '"' ? std::string("\"\"") : std::string(1, ch);
  return out + "\"";
}

bool without_rowid(Database& db, const std::string& table) {
  Statement st(db, "SELECT wr FROM pragma_table_list WHERE schema = 'main' AND name = ?1");
  st.bind(1, table);
  if (!st.step()) throw DbError(fmt::format("no such table: {} -- in: {}", table, st.sql()));
  return st.column_int64(0) != 0;
}

}  // namespace

std::vector<std::string> table_names(Database& db) {
  Statement st(db,
               "SELECT name FROM sqlite_schema WHERE type = 'table' AND name NOT LIKE 'sqlite\\_%' ESCAPE '\\' "
               "ORDER BY rowid");
  std::vector<std::string> names;
  while (st.step()) names.push_back(st.column_text(0));
  return names;
}

void read_table(Database& db, const std::string& table,
                const std::function<void(const std::vector<std::string>&)>& on_columns,
                const std::function<void(const std::vector<SqlValue>&)>& on_row) {
  const bool own = sqlite3_get_autocommit(db.handle()) != 0;
  if (own) db.exec("BEGIN");
  try {
    const bool by_key = without_rowid(db, table);
    // SELECT * leaves out nothing of ours: the generated column is not hidden
    Statement st(db, fmt::format("SELECT * FROM {}{}", quoted(table), by_key ? "" : " ORDER BY rowid"));
    const int n = st.column_count();
    std::vector<std::string> columns;
    for (int i = 0; i < n; ++i) columns.push_back(st.column_name(i));
    on_columns(columns);
    std::vector<SqlValue> row(static_cast<std::size_t>(n));
    while (st.step()) {
      for (int i = 0; i < n; ++i) {
        auto& v = row[static_cast<std::size_t>(i)];
        switch (st.column_type(i)) {
          case Statement::ColumnType::kInteger: v = st.column_int64(i); break;
          case Statement::ColumnType::kReal: v = st.column_double(i); break;
          case Statement::ColumnType::kNull: v = std::monostate{}; break;
          default: v = st.column_text(i);
        }
      }
      on_row(row);
    }
  } catch (...) {
    if (own) sqlite3_exec(db.handle(), "ROLLBACK", nullptr, nullptr, nullptr);
    throw;
  }
  if (own) db.exec("COMMIT");
}

}  // namespace offrisk::db
