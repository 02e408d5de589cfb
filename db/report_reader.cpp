// The readers of report_reader.hpp.
#include "db/report_reader.hpp"

#include "db/columns.hpp"

namespace offrisk::db {
namespace {

std::optional<int> optional_int(const Statement& st, int column) {
  if (st.column_is_null(column)) return std::nullopt;
  return static_cast<int>(st.column_int64(column));
}

}  // namespace

std::vector<EventCaseRow> read_event_cases(Database& db, std::int64_t campaign_id) {
  Statement st(db,
               "SELECT c.case_key, o.status, c.failure, c.position_index, c.at_distance_m, c.round, "
               "       e.wind_speed_mps, e.wind_from_deg, e.hs_m, e.waves_from_deg, e.current_speed_mps, "
               "       e.current_towards_deg, e.probability, f.probability_per_approach, p.probability, "
               "       o.failure_time_s, o.end_time_s, "
               "       o.impact_time_s, o.impact_x_m, o.impact_y_m, o.impact_speed_mps, "
               "       o.impact_normal_speed_mps, o.impact_energy_J, "
               "       o.near_miss_time_s, o.near_miss_x_m, o.near_miss_y_m, o.near_miss_speed_mps, "
               "       o.near_miss_normal_speed_mps, o.near_miss_energy_J "
               "FROM outcome o JOIN leaf_case c USING (case_key) "
               "JOIN environment_cell e ON e.cell_id = c.cell_id "
               "LEFT JOIN failure_type f ON f.campaign_id = c.campaign_id AND f.name = c.failure "
               "LEFT JOIN failure_position p ON p.campaign_id = c.campaign_id AND p.failure = c.failure "
               "                            AND p.position_index = c.position_index "
               "WHERE c.campaign_id = ?1 AND o.status IN ('collision', 'near_miss') "
               "ORDER BY c.case_key");
  st.bind(1, campaign_id);
  std::vector<EventCaseRow> rows;
  while (st.step()) {
    EventCaseRow r;
    r.case_key = st.column_text(0);
    r.status = status_from_name(st.column_text_view(1));
    r.failure = failure_from_column(st.column_text(2));
    r.position_index = optional_int(st, 3);
    r.at_distance_m = st.column_optional_double(4);
    r.round = static_cast<int>(st.column_int64(5));
    r.wind_speed_mps = st.column_double(6);
    r.wind_from_deg = st.column_double(7);
    r.hs_m = st.column_double(8);
    r.waves_from_deg = st.column_double(9);
    r.current_speed_mps = st.column_double(10);
    r.current_towards_deg = st.column_double(11);
    r.cell_probability = st.column_double(12);
    if (r.failure != engine::FailureType::kNone) r.failure_probability = st.column_optional_double(13);
    r.position_probability = st.column_optional_double(14);
    r.failure_time_s = st.column_optional_double(15);
    r.end_time_s = real_or_nan(st, 16);
    r.collision = read_impact(st, 17);
    r.near_miss = read_impact(st, 23);
    rows.push_back(std::move(r));
  }
  return rows;
}

}  // namespace offrisk::db
