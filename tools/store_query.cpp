// The query of one store; see store_query.hpp.
#include "tools/store_query.hpp"

#include <fmt/format.h>

#include "db/refinement.hpp"
#include "db/risk_reader.hpp"
#include "db/schema.hpp"
#include "tools/commands.hpp"

namespace offrisk::tools {

std::vector<risk::Override> parse_sets(const std::vector<std::string>& sets) {
  std::vector<risk::Override> overrides;
  try {
    for (const std::string& s : sets) overrides.push_back(risk::parse_override(s));
  } catch (const risk::OverrideError& e) {
    throw UsageError(fmt::format("--set {}", e.what()));
  }
  return overrides;
}

StoreQuery read_store_query(const std::string& path, std::optional<std::int64_t> campaign_id) {
  StoreQuery s;
  try {
    s.store = db::open_store_read_only(path);
  } catch (const db::NotAStore& e) {
    throw UsageError(e.what());
  }
  reading_store(path, [&] {
    s.table = campaign_id ? db::read_risk_table(*s.store, *campaign_id) : db::read_risk_table(*s.store);
    s.rounds = db::read_rounds(*s.store, campaign_id ? *campaign_id : db::campaign_ids(*s.store).front());
  });
  return s;
}

risk::RiskResult answer_query(StoreQuery& s, const std::vector<risk::Override>& overrides,
                              const risk::QueryOptions& q, const risk::OverrideOptions& what_if) {
  risk::apply_overrides(s.table, overrides, what_if);
  return risk::evaluate(s.table, q);
}

}  // namespace offrisk::tools
