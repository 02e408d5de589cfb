// The risk query of one store as `offrisk query` makes it, for every command that answers
// from stores (query, compare): the --set flags parsed, the store opened read-only (a
// missing file is not created, a file that is no store is left as it was), its tables and
// rounds read, the overrides applied and the numbers evaluated. Sharing these steps is
// what makes `compare`'s P of a store that of `query` bit for bit.
#pragma once
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "db/database.hpp"
#include "risk/query.hpp"
#include "risk/rounds.hpp"
#include "risk/what_if.hpp"

namespace offrisk::tools {

/// Runs read (reads of a store at path) and turns an SQLite error of its content (a
/// missing table or column, a malformed page: the store was damaged or cut short) into
/// db::DamagedStore "<path>: not a valid offrisk store: <SQLite's message>" (exit 2), and
/// puts the path in front of a DamagedStore's message that lacks it. A
/// busy or locked store stays a db::DbError (a runtime failure: try again).
template <class Read>
auto reading_store(const std::string& path, Read&& read) -> decltype(read()) {
  try {
    return read();
  } catch (const db::DamagedStore& e) {
    const std::string what = e.what();
    if (what.rfind(path + ": ", 0) == 0) throw;
    throw db::DamagedStore(path + ": " + what);  // a reader that does not know the path
  } catch (const db::DbError& e) {
    const std::string what = e.what();
    if (what.find("locked") != std::string::npos || what.find("busy") != std::string::npos) throw;
    throw db::DamagedStore(path + ": not a valid offrisk store: " + what);
  }
}

/// The --set flags as overrides. Throws UsageError "--set <what is wrong>" (exit 2).
std::vector<risk::Override> parse_sets(const std::vector<std::string>& sets);

/// A store opened for a query, with what the query reads from it.
struct StoreQuery {
  std::unique_ptr<db::Database> store;  ///< open read-only
  risk::RiskTable table;                ///< db::read_risk_table
  std::vector<risk::RoundRecord> rounds;  ///< db::read_rounds of the same campaign
};

/// Opens path read-only and reads the risk table and rounds of campaign_id, or of the
/// store's only campaign when nullopt. Throws UsageError (exit 2) when path is missing or
/// no offrisk store (db::NotAStore's message); db::DbError when the campaign is not there
/// or the store holds several and none is named.
StoreQuery read_store_query(const std::string& path, std::optional<std::int64_t> campaign_id = std::nullopt);

/// The query's answer: the overrides applied to s.table (in place), then risk::evaluate.
/// Throws risk::OverrideError as risk::apply_overrides does.
risk::RiskResult answer_query(StoreQuery& s, const std::vector<risk::Override>& overrides,
                              const risk::QueryOptions& q, const risk::OverrideOptions& what_if);

}  // namespace offrisk::tools
