// The hand-written store of report_store.hpp.
#include "tests/report_store.hpp"

#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "db/database.hpp"
#include "db/schema.hpp"
#include "db/store.hpp"
#include "engine/units.hpp"

namespace offrisk::testing {
namespace {

using engine::FailureType;
using engine::RunStatus;

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path + ": cannot open");
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string toml_quoted(const std::string& s) {
  std::string out = "\"";
  for (const char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

/// A straight run at 2 m/s from `from` to `to` (north, east [m]), sampled every 10 s, with
/// engine, rudder and tug orders that change on the way so that every trace chart has a
/// line to draw; the failure at failure_time [s].
std::vector<engine::TraceSample> straight_trace(engine::Point from, engine::Point to, double failure_time) {
  const engine::Point d = to - from;
  const double length = d.norm(), speed = 2.0, dt = 10.0;
  const int n = static_cast<int>(std::ceil(length / speed / dt));
  std::vector<engine::TraceSample> out;
  for (int i = 0; i <= n; ++i) {
    engine::TraceSample s{};
    s.t = i * dt;
    const double f = std::min(1.0, s.t * speed / length);
    s.x = from.x() + f * d.x();
    s.y = from.y() + f * d.y();
    s.psi = std::atan2(d.y(), d.x());
    s.u = speed;
    const bool failed = s.t >= failure_time;
    s.rps = failed ? 0.0 : (s.t < 600.0 ? 0.9 : 0.45);  // half ahead, then dead slow, then the failure
    s.telegraph = failed ? 4 : (s.t < 600.0 ? 7 : 5);
    s.telegraph_intended = s.telegraph;
    s.rudder_order = 10.0 * engine::kDeg * std::sin(s.t / 200.0);
    s.rudder = 0.8 * s.rudder_order;
    s.tug_force[0] = failed ? 0.0 : 300e3 + 100e3 * std::sin(s.t / 150.0);  // stern tug [N]
    s.tug_direction[0] = engine::kPi;                                       // holding back
    s.distance_to_go = (1.0 - f) * length;
    s.facility_distance = std::max(0.0, (1.0 - f) * length - 10.0);
    s.failed = failed;
    out.push_back(s);
  }
  return out;
}

engine::Outcome finished(RunStatus status, FailureType failure, const char* reason) {
  engine::Outcome o;
  o.status = status;
  o.failure = failure;
  o.reason = reason;
  o.end_time = 3000.0;
  o.min_distance = 50.0;
  return o;
}

}  // namespace

void write_report_store(const std::string& path, const std::string& source_dir, bool hostile) {
  db::Database store(path);
  db::migrate(store);
  db::Transaction tx(store);

  const std::int64_t id = db::insert_campaign(
      store, {hostile ? kHostileCampaignName : "report test", "test", 1, 77.0, "0123456789abcdef", "2026-01-01T00:00:00Z"});

  // the inputs: the default campaign's files, under the paths `offrisk run` stores
  std::string vessel = slurp(source_dir + "/scenarios/vessels/kvlcc2_ballast.toml");
  if (hostile) {
    const std::string old_name = "name = \"KVLCC2 ballast\"";
    vessel.replace(vessel.find(old_name), old_name.size(), "name = " + toml_quoted(kHostileVesselName));
  }
  db::insert_input_files(
      store, id,
      {{"scenarios/campaigns/west_africa_sectors.toml", "1", slurp(source_dir + "/scenarios/campaigns/west_africa_sectors.toml")},
       {"scenarios/cases/calm.toml", "2", slurp(source_dir + "/scenarios/cases/calm.toml")},
       {"scenarios/cases/../vessels/kvlcc2_ballast.toml", "3", vessel},
       {"scenarios/cases/../facilities/spread_fpso_west_africa.toml", "4",
        slurp(source_dir + "/scenarios/facilities/spread_fpso_west_africa.toml")}});

  db::EnvironmentCellRow cell;
  cell.wind_speed_mps = 12.9;
  cell.hs_m = 2.5;
  cell.tp_s = 10.0;
  cell.waves_from_deg = 305.0;
  cell.current_speed_mps = 0.51;
  cell.current_towards_deg = 125.0;
  cell.probability = 0.5;
  cell.wind_from_deg = 305.0;
  db::EnvironmentCellRow cell1 = cell;
  cell1.wind_sector = 1;
  cell1.wind_from_deg = 335.0;
  const std::vector<std::int64_t> cells = db::insert_cells(store, id, {cell, cell1});

  db::insert_failure_types(store, id, {{FailureType::kEngine, 1e-3}, {FailureType::kTug, 1e-3}});
  db::insert_failure_positions(store, id,
                               {{FailureType::kEngine, 0, 1000.0, 0.5}, {FailureType::kEngine, 1, 300.0, 0.5},
                                {FailureType::kTug, 0, 300.0, 1.0}});
  // keys: a<cell> reference, b<cell> engine@1000, c<cell> engine@300, d<cell> tug@300
  std::vector<db::RunCaseRow> cases;
  for (int c = 0; c < 2; ++c) {
    const std::int64_t cid = cells[static_cast<std::size_t>(c)];
    const std::string k = std::to_string(c);
    cases.push_back({"00000000000000a" + k, cid, FailureType::kNone, std::nullopt, std::nullopt, 1});
    cases.push_back({"00000000000000b" + k, cid, FailureType::kEngine, 0, 1000.0, 1});
    cases.push_back({"00000000000000c" + k, cid, FailureType::kEngine, 1, 300.0, 1});
    cases.push_back({"00000000000000d" + k, cid, FailureType::kTug, 0, 300.0, 1});
  }
  db::insert_run_cases(store, id, cases);
  db::insert_round(store, id, {1, 8, std::nullopt, std::nullopt});

  // the facility's stern (f: x = -150 m) and the track's start, 3000 m astern of the
  // connection point (f: x = -230 m), in n for its heading of 200°
  const double psi = 200.0 * engine::kDeg;
  const engine::Point ahead(std::cos(psi), std::sin(psi));
  const engine::Point stern = -150.0 * ahead, start = -230.0 * ahead - 3000.0 * ahead;
  const engine::Point abeam(-ahead.y(), ahead.x());  // to starboard of the FPSO

  std::vector<db::StoredOutcome> batch;
  for (const db::RunCaseRow& c : cases) {
    db::StoredOutcome s{c.case_key, finished(RunStatus::kConnected, c.failure, "connected"), {}};
    if (c.case_key == kCollisionKey) {
      s.outcome = finished(RunStatus::kCollision, c.failure, "hit the facility");
      s.trace = straight_trace(start, stern, 1200.0);
      s.outcome.failure_time = 1200.0;
      s.outcome.end_time = s.trace.back().t;
      s.outcome.near_miss = engine::Impact{s.trace.back().t - 30.0, stern - 58.0 * ahead, 1.9, 1.2, 2.1e8};
      s.outcome.collision = engine::Impact{s.trace.back().t, stern, 1.8, 1.1, 1.8e8};
      s.outcome.min_distance = 0.0;
    } else if (c.case_key == kNearMissKey) {
      s.outcome = finished(RunStatus::kNearMiss, c.failure, "entered the domain");
      const engine::Point passing = stern + 70.0 * abeam;
      s.trace = straight_trace(start, passing, 1300.0);
      s.outcome.failure_time = 1300.0;
      s.outcome.end_time = s.trace.back().t;
      s.outcome.near_miss = engine::Impact{s.trace.back().t, passing, 0.7, 0.4, 2.5e7};
      s.outcome.min_distance = 40.0;
    } else if (c.case_key == "00000000000000b1") {
      s.outcome = finished(RunStatus::kTimeout, c.failure, "timed out");
    }
    batch.push_back(std::move(s));
  }
  db::write_outcomes(store, batch);
  tx.commit();
}

}  // namespace offrisk::testing
