// The procedure of one approach or departure run: the failure and the aborts, the phase
// transitions and the mooring master's orders in each phase (approach_phases.hpp lists
// where each decision lives; approach.hpp states the scenario and its events).
#include "engine/approach_phases.hpp"

#include <algorithm>
#include <cmath>

#include "engine/units.hpp"

namespace offrisk::engine::detail {

namespace {

// crab angle limits (assumption): beyond 45 deg the tanker would lie across the FPSO's
// stern; the floor keeps the angle defined when the speed asked for is zero
constexpr double kCrabSpeedFloor = 0.25;  // [m/s]

Eigen::Vector2d bow_of(const ApproachModel& m, const State& x) {
  return Eigen::Vector2d(x[kX], x[kY]) + rotate_by(x[kPsi], m.bow_chock_b);
}

// ---------------------------------------------------------------------------------------
// the failure and the aborts

// the failure, at its position or time: on an approach when the bow has come within
// at_distance of the connection point, on a departure when it has backed away that far
void failure_event(const ApproachModel& m, const FailureSpec& fail, const Look& k, Run& run,
                   Outcome& out) noexcept {
  const VesselState& s = run.s;
  if (!run.t_fail && fail.type != FailureType::kNone &&
      ((fail.at_distance && run.phase == Phase::kApproach && k.d <= *fail.at_distance) ||
       (fail.at_distance && run.phase == Phase::kDeparture && k.d >= *fail.at_distance) ||
       (fail.at_time && s.time >= *fail.at_time))) {
    run.t_fail = s.time;
    out.failure_time = s.time;
    run.stuck_rudder = fail.type == FailureType::kRudderHardOver
                           ? std::copysign(m.vessel.rudder.max_angle, s.rudder == 0.0 ? 1.0 : s.rudder)
                           : s.rudder;
    if (fail.type == FailureType::kTug && fail.p.tug >= 0 && fail.p.tug < run.n_tugs) {
      fail_tug(run.tugs[static_cast<std::size_t>(fail.p.tug)]);
    }
  }
}

// the mooring master aborts after the detection delay (a human slip is corrected instead:
// no abort)
void abort_after_detection(const FailureSpec& fail, Run& run, Outcome& out) noexcept {
  if (run.t_fail && !out.abort_time && fail.type != FailureType::kHuman &&
      run.s.time >= *run.t_fail + fail.p.detection_delay) {
    out.abort_time = run.s.time;
    run.phase = Phase::kEmergency;
    run.hawser.connected = false;  // let go
  }
}

// the approach is called off (operational abort): the bow outside the funnel about the
// track, or past the connection point by more than the connection tolerance without being
// connected (the funnel ends there: a master who has overshot backs off rather than
// manoeuvre under the FPSO's stern), or no connection after abort_after
void call_off(const ApproachScenario& sc, const Look& k, Run& run, Outcome& out) noexcept {
  const bool off_track =
      (sc.abort_cross_track > 0.0 &&
       (std::abs(k.across) > sc.abort_cross_track + std::max(k.d, 0.0) * std::tan(sc.abort_corridor) ||
        k.d < -sc.connect_tolerance)) ||
      (sc.abort_missed_by > 0.0 && k.d <= sc.connect_tolerance && std::abs(k.across) > sc.abort_missed_by);
  if (run.phase == Phase::kApproach && !out.abort_time &&
      (off_track || (sc.abort_after > 0.0 && run.s.time >= sc.abort_after))) {
    out.abort_time = run.s.time;
    run.phase = Phase::kEmergency;
    run.called_off = true;
  }
}

// ---------------------------------------------------------------------------------------
// the phase transitions

// approach -> hold: connect with the bow near the point, slow, and the hawser not
// stretched beyond what the pick-up winch heaves in
void connect_when_ready(const ApproachModel& m, const Look& k, Run& run, Outcome& out) noexcept {
  const ApproachScenario& sc = m.scenario;
  // the crew heave the hawser in with the pick-up winch: slack, or only a little stretched
  const bool heaved_in =
      !m.hawser || hawser_tension(*m.hawser, chock_distance(run.s.x, m.bow_chock_b, run.placed.hawser_point_n)) <=
                       sc.connect_max_tension;
  if (run.phase == Phase::kApproach && (k.bow - run.tr.point).norm() <= sc.connect_tolerance &&
      k.speed_over_ground <= sc.connect_speed && heaved_in) {
    run.phase = Phase::kHold;
    run.hawser.connected = m.hawser.has_value();
    run.hold_start = run.s.time;
    out.time_to_connect = run.s.time;
  }
}

bool hold_ended(const ApproachScenario& sc, const Run& run, Outcome& out) noexcept {
  if (run.phase == Phase::kHold && (run.s.time - run.hold_start >= sc.hold_duration || run.hawser.broken)) {
    out.status = RunStatus::kConnected;
    out.reason = run.hawser.broken ? "connected; the hawser broke during the hold" : "connected and held";
    return true;
  }
  return false;
}

bool departed_clear(const ApproachScenario& sc, const Look& k, const Run& run, Outcome& out) noexcept {
  if (run.phase == Phase::kDeparture && k.d >= sc.depart_distance) {
    out.status = RunStatus::kAbortedClear;
    out.reason = "departed clear of the facility";
    return true;
  }
  return false;
}

bool timed_out(const ApproachScenario& sc, const Run& run, Outcome& out) noexcept {
  if (run.s.time >= sc.max_duration) {
    out.status = RunStatus::kTimeout;
    out.reason = "the scenario did not finish within its maximum duration";
    return true;
  }
  return false;
}

bool emergency_clear(const ApproachModel& m, const FailureSpec& fail, const Look& k, Run& run,
                     Outcome& out) noexcept {
  if (run.phase != Phase::kEmergency) return false;
  // out of the domain and not closing on the facility for clear_time: clear. Not
  // closing: stopped along the track, or the range to the facility opening (a tanker
  // set past the facility and drifting on is clear too)
  const State& x = run.s.x;
  const Eigen::Vector2d r_n = Eigen::Vector2d(x[kX], x[kY]) - m.facility.position_n;
  const Eigen::Vector2d v_n(x[kU] * std::cos(x[kPsi]) - x[kV] * std::sin(x[kPsi]),
                            x[kU] * std::sin(x[kPsi]) + x[kV] * std::cos(x[kPsi]));
  const bool clear =
      run.last_distance - run.moved > run.domain_reach && (k.u_track <= 0.01 || r_n.dot(v_n) > 0.0);
  if (!clear) run.clear_since = -1.0;
  else if (run.clear_since < 0.0) run.clear_since = run.s.time;
  if (run.clear_since >= 0.0 && run.s.time - run.clear_since >= fail.p.clear_time) {
    out.status = RunStatus::kAbortedClear;
    out.reason = run.called_off
                     ? "the approach was called off (off its track or too slow) and stayed clear of the facility"
                     : "aborted after the failure and stayed clear of the facility";
    return true;
  }
  return false;
}

// ---------------------------------------------------------------------------------------
// the mooring master's orders

// the emergency procedure (failure.hpp): full astern, hard over to the roomier side,
// every tug its hardest away from the facility
void emergency_procedure(const ApproachModel& m, const Look& k, Run& run) noexcept {
  const State& x = run.s.x;
  AutopilotState& ap = run.ap;
  ap.telegraph = telegraph_index(Telegraph::kFullAstern);
  ap.rudder = k.across >= 0.0 ? m.vessel.rudder.max_angle : -m.vessel.rudder.max_angle;
  const Eigen::Vector2d away_n = Eigen::Vector2d(x[kX], x[kY]) - m.facility.position_n;
  const double away_b = std::atan2(away_n.y(), away_n.x()) - x[kPsi];
  for (int i = 0; i < run.n_tugs; ++i) {
    const Tug& t = m.tugs[static_cast<std::size_t>(i)];
    const bool aft = t.attachment == TugAttachment::kStern || t.attachment == TugAttachment::kCentreLeadAft;
    ap.tug[static_cast<std::size_t>(i)] = {t.bollard_pull, aft ? kPi : wrap_pi(away_b)};
  }
}

// the human slip (failure.hpp): his orders stop for human_delay (late), then the first
// orders put the telegraph the wrong way until he corrects them after another human_delay
struct HumanSlip {
  bool late, wrong;
};

HumanSlip human_slip(const FailureSpec& fail, const std::optional<double>& t_fail, double time) noexcept {
  const bool late = fail.type == FailureType::kHuman && t_fail && time < *t_fail + fail.p.human_delay;
  const bool wrong = fail.type == FailureType::kHuman && t_fail && !late && time < *t_fail + 2.0 * fail.p.human_delay;
  return {late, wrong};
}

int telegraph_carried_out(int ordered, bool wrong) noexcept {
  if (!wrong) return ordered;
  const int stop = telegraph_index(Telegraph::kStop);
  return ordered == stop ? telegraph_index(Telegraph::kDeadSlowAhead) : kTelegraphSteps - 1 - ordered;
}

}  // namespace

Track track_in_n(const ApproachModel& m, const FacilityState& fs) noexcept {
  const Facility& f = m.facility;
  Track tr;
  tr.heading = wrap_pi(fs.heading + m.scenario.track_angle_f);
  tr.point = to_n(f.connection_point_f, f.position_n, fs.heading);
  tr.t = {std::cos(tr.heading), std::sin(tr.heading)};
  tr.k = {-tr.t.y(), tr.t.x()};
  return tr;
}

Look look_at(const ApproachModel& m, const Run& run) noexcept {
  const State& x = run.s.x;
  const Track& tr = run.tr;
  Look k;
  k.bow = bow_of(m, x);
  k.d = (tr.point - k.bow).dot(tr.t);
  k.across = (k.bow - tr.point).dot(tr.k);
  k.speed_over_ground = std::hypot(x[kU], x[kV]);
  const double ct = std::cos(tr.heading), st = std::sin(tr.heading);
  k.u_track = ct * (x[kU] * std::cos(x[kPsi]) - x[kV] * std::sin(x[kPsi])) +
              st * (x[kU] * std::sin(x[kPsi]) + x[kV] * std::cos(x[kPsi]));
  return k;
}

void failure_and_aborts(const ApproachModel& m, const FailureSpec& fail, const Look& k, Run& run,
                        Outcome& out) noexcept {
  failure_event(m, fail, k, run, out);
  abort_after_detection(fail, run, out);
  call_off(m.scenario, k, run, out);
}

bool end_or_advance_phase(const ApproachModel& m, const FailureSpec& fail, const Look& k, Run& run,
                          Outcome& out) noexcept {
  const ApproachScenario& sc = m.scenario;
  connect_when_ready(m, k, run, out);
  if (hold_ended(sc, run, out) || departed_clear(sc, k, run, out) || timed_out(sc, run, out) ||
      emergency_clear(m, fail, k, run, out)) {
    return true;
  }
  // the tugs are made fast on the approach at tug_fast_distance, and are fast in every
  // other phase
  run.tugs_made_fast = run.tugs_made_fast || run.phase != Phase::kApproach || k.d <= sc.tug_fast_distance;
  return false;
}

Reference reference_for(const ApproachScenario& sc, Phase phase, const Look& k, const Environment& env,
                        const Track& tr) noexcept {
  const double d = k.d;
  double u_ref = 0.0, along = 0.0;
  if (phase == Phase::kApproach) {
    // the speed profile up to the connection point; past it, hold the point
    u_ref = d > 0.0 ? sc.speed_by_distance(d) : 0.0;
    along = d > 0.0 ? 0.0 : -d;
  } else if (phase == Phase::kHold) {
    // no position along the track: the tanker lies where the tug's hold-back and the
    // hawser balance, as in offloading; the autopilot keeps it still and in line
    along = d < 0.0 ? -d : 0.0;  // but never closer than the connection point
  } else {
    u_ref = -sc.depart_speed;
  }
  // the heading asked for crabs into the cross-track current (the mooring master's
  // allowance): the hull is laid along the water's flow past it, w = u_ref t - c, from
  // ahead when the ship outruns the current and from astern in a following current
  // (turning across a following current would bare the whole side to it); within
  // ±kCrabSpeedFloor of w_t = 0 the allowance fades through zero so that it is continuous
  const double c_across = env.current_n.dot(tr.k), c_along = env.current_n.dot(tr.t);
  const double w_t = u_ref - c_along;
  const double crab = std::clamp(std::abs(w_t) >= kCrabSpeedFloor
                                     ? std::atan(-c_across / w_t)
                                     : std::atan(-c_across / kCrabSpeedFloor) * w_t / kCrabSpeedFloor,
                                 -kMaxCrab, kMaxCrab);
  return {u_ref, along, crab};
}

int give_orders(const ApproachModel& m, const FailureSpec& fail, const Look& k, const Environment& env,
                const Reference& ref, Run& run) noexcept {
  // the mooring master looks ...
  const State& x = run.s.x;
  AutopilotInput in;
  in.vessel = &m.vessel;
  in.tugs = m.tugs.data();
  in.tug_states = run.tugs.data();
  in.n_tugs = run.n_tugs;
  in.tugs_fast = run.tugs_made_fast;
  in.holding = run.phase == Phase::kHold;
  in.x = x;
  in.env = env;
  in.time = run.s.time;
  in.speed_ref = ref.u_ref;
  in.heading_off_track = wrap_pi(x[kPsi] - run.tr.heading);
  in.error << ref.along, k.across, wrap_pi(x[kPsi] - run.tr.heading - ref.crab), k.u_track - ref.u_ref, x[kV],
      x[kR];
  // ... and orders: the emergency procedure once aborted, else his decision (none while
  // he is late in a human slip)
  const HumanSlip slip = human_slip(fail, run.t_fail, run.s.time);
  if (run.phase == Phase::kEmergency) {
    emergency_procedure(m, k, run);
  } else if (!slip.late) {
    decide(m.autopilot, m.design, in, run.ap);
  }
  // the human slip: the first orders after the late ones put the telegraph the wrong way
  return telegraph_carried_out(run.ap.telegraph, slip.wrong);
}

}  // namespace offrisk::engine::detail
