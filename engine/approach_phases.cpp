// The procedure of one approach or departure run: the failure and the aborts, the phase
// transitions and the mooring master's orders in each phase (approach_phases.hpp lists
// where each decision lives; approach.hpp states the scenario and its events).
#include "engine/approach_phases.hpp"

#include <algorithm>
#include <cmath>

#include "engine/units.hpp"
#include "engine/waves.hpp"
#include "engine/wind.hpp"

namespace offrisk::engine::detail {

namespace {

// crab angle limits (assumption): beyond 45 deg the tanker would lie across the FPSO's
// stern; the floor keeps the angle defined when the speed asked for is zero
constexpr double kCrabSpeedFloor = 0.25;  // [m/s]
// the way a master keeps on in a cross set: enough for a crab of at most kCrabHold
// (assumption: 20 deg, well inside kMaxCrab, so that the set is held with a margin), but
// at most kCrabSpeedCap of the connection speed (assumption: a margin under it for the
// speed's own wander), so that he can still connect
constexpr double kCrabHold = 20.0 * kDeg;
constexpr double kCrabSpeedCap = 0.8;
// backing away from an approach called off (assumption: about 1 kn astern through the
// water is a controlled retreat for a VLCC, and half the tugs' pull leaves them a reserve)
constexpr double kBackOffSpeed = 0.5;       // [m/s]
constexpr double kBackOffTugFraction = 0.5; // [-]
// ... unless it is closing faster than it could connect within this of the point
// (assumption, no source: where the bundled speed profile is already below 0.8 kn)
constexpr double kCrashStopRange = 300.0;   // [m]

// the bow chock in n, with c, s = cos and sin of x's heading given: rotate_by's expression,
// so the same bit for bit, for look_at, which needs them for u_track too
Eigen::Vector2d bow_of(const ApproachModel& m, const State& x, double c, double s) {
  const Eigen::Vector2d& p = m.bow_chock_b;
  return Eigen::Vector2d(x[kX], x[kY]) + Eigen::Vector2d(c * p.x() - s * p.y(), s * p.x() + c * p.y());
}

// the leeway the wind and the waves give the tanker lying at the track heading: the speed
// through the water at which the hull's cross-flow drag ½ ρ C_D L d v|v| (the low-speed
// hull of hull.hpp, whose lateral drag is the only one left at a creep) balances their
// lateral load at rest, v_l = sgn(Y) sqrt(|Y| / (½ ρ C_D L d)); its component across the
// track [m/s]. The mooring master's internal model (docs/physics.md §4): he knows how far
// the wind sets a ballast tanker, he does not measure it. Pure, no allocation.
double leeway_across(const Vessel& v, const Environment& env, const Track& tr) noexcept {
  // tr.t is (cos, sin) of the track's heading (track_in_n): no sincos of it every step
  const double psi = tr.heading, c = tr.t.x(), s = tr.t.y();
  double y = 0.0;
  if (env.wind_speed > 0.0) {
    const double wn = -env.wind_speed * std::cos(env.wind_from), we = -env.wind_speed * std::sin(env.wind_from);
    const double u_aw = c * wn + s * we, v_aw = -s * wn + c * we;
    y += wind_force(v.wind, env.rho_air, v.length, std::atan2(-v_aw, -u_aw), std::hypot(u_aw, v_aw)).y();
  }
  if (env.hs > 0.0) y += wave_drift_force(v.drift, v.rho, v.length, wrap_pi(env.waves_from - psi), env.hs).y();
  const double drag = 0.5 * v.rho * v.crossflow.cd_lateral * v.scale.length * v.scale.draught;
  if (!(drag > 0.0) || y == 0.0) return 0.0;
  const double v_l = std::copysign(std::sqrt(std::abs(y) / drag), y);  // to starboard of the ship, b
  return v_l * Eigen::Vector2d(-s, c).dot(tr.k);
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
// manoeuvre under the FPSO's stern), or the point missed abeam, or no connection after
// abort_after; and held on the hawser, the crew let go at its working limit. Each names
// itself in the outcome's reason.
void call_off(const ApproachModel& m, const Look& k, Run& run, Outcome& out) noexcept {
  const ApproachScenario& sc = m.scenario;
  if (out.abort_time) return;
  // held on the hawser: let go when the hawser's tension has passed its working limit,
  // as a crew watching the load cell does, rather than ride the snatches to a parting
  if (run.phase == Phase::kHold && m.hawser && m.hawser->working_limit > 0.0 && run.hawser.connected &&
      !run.hawser.broken && run.hawser.peak_tension > m.hawser->working_limit) {
    out.abort_time = run.s.time;
    run.phase = Phase::kEmergency;
    run.hawser.connected = false;
    run.called_off = "let go in the hold, the hawser past its working limit, and stayed clear of the facility";
    return;
  }
  if (run.phase != Phase::kApproach) return;
  const char* why = nullptr;
  if (sc.abort_cross_track > 0.0 &&
      std::abs(k.across) > sc.abort_cross_track + std::max(k.d, 0.0) * std::tan(sc.abort_corridor)) {
    why = "the approach was called off, the bow outside the funnel about the track, and stayed clear of the facility";
  } else if (sc.abort_cross_track > 0.0 && k.d < -sc.connect_tolerance) {
    why = "the approach was called off, past the connection point without connecting, and stayed clear of the facility";
  } else if (sc.abort_missed_by > 0.0 && k.d <= sc.connect_tolerance && std::abs(k.across) > sc.abort_missed_by) {
    why = "the approach was called off, the connection point missed abeam, and stayed clear of the facility";
  } else if (sc.abort_after > 0.0 && run.s.time >= sc.abort_after) {
    why = "the approach was called off, not connected within abort_after, and stayed clear of the facility";
  }
  if (why) {
    out.abort_time = run.s.time;
    run.phase = Phase::kEmergency;
    run.called_off = why;
  }
}

// ---------------------------------------------------------------------------------------
// the phase transitions

// approach -> hold: connect with the bow near the point, slow, and the hawser not
// stretched beyond what the pick-up winch heaves in
void connect_when_ready(const ApproachModel& m, const Look& k, Run& run, Outcome& out) noexcept {
  const ApproachScenario& sc = m.scenario;
  // the crew heave the hawser in with the pick-up winch: slack, or only a little stretched.
  // Asked last, and so only with the bow at the point: the tension is a table look-up and
  // the chock distance a sincos, every step of the approach otherwise (pure: no result changes)
  const auto heaved_in = [&] {
    return !m.hawser || hawser_tension(*m.hawser, chock_distance(run.s.x, m.bow_chock_b, run.placed.hawser_point_n)) <=
                            sc.connect_max_tension;
  };
  if (run.phase == Phase::kApproach && (k.bow - run.tr.point).norm() <= sc.connect_tolerance &&
      k.speed_over_ground <= sc.connect_speed && heaved_in()) {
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
    out.reason = run.called_off ? run.called_off : "aborted after the failure and stayed clear of the facility";
    return true;
  }
  return false;
}

// ---------------------------------------------------------------------------------------
// the mooring master's orders

// every tug ordered to pull away from the facility at fraction of its bollard pull, a stern
// tug straight astern
void tugs_pull_away(const ApproachModel& m, Run& run, double fraction) noexcept {
  const State& x = run.s.x;
  const Eigen::Vector2d away_n = Eigen::Vector2d(x[kX], x[kY]) - m.facility.position_n;
  const double away_b = std::atan2(away_n.y(), away_n.x()) - x[kPsi];
  for (int i = 0; i < run.n_tugs; ++i) {
    const Tug& t = m.tugs[static_cast<std::size_t>(i)];
    const bool aft = t.attachment == TugAttachment::kStern || t.attachment == TugAttachment::kCentreLeadAft;
    run.ap.tug[static_cast<std::size_t>(i)] = {fraction * t.bollard_pull, aft ? kPi : wrap_pi(away_b)};
  }
}

// the emergency procedure (failure.hpp): full astern, hard over to the roomier side,
// every tug its hardest away from the facility
void emergency_procedure(const ApproachModel& m, const Look& k, Run& run) noexcept {
  AutopilotState& ap = run.ap;
  ap.telegraph = telegraph_index(Telegraph::kFullAstern);
  ap.rudder = k.across >= 0.0 ? m.vessel.rudder.max_angle : -m.vessel.rudder.max_angle;
  tugs_pull_away(m, run, 1.0);
}

// the operational call-off (no failure): the mooring master backs away under control, as
// from any approach he gives up, not with a crash stop: slow astern until the tanker makes
// kBackOffSpeed astern along the track, then stop (and slow astern again when it falls
// below half that); the rudder amidships (going astern it steers little); each tug pulls
// away at kBackOffTugFraction of its bollard pull, a stern tug straight astern
void back_off(const ApproachModel& m, const Look& k, Run& run) noexcept {
  AutopilotState& ap = run.ap;
  const int stop = telegraph_index(Telegraph::kStop), slow_astern = telegraph_index(Telegraph::kSlowAstern);
  if (k.u_track > -0.5 * kBackOffSpeed) ap.telegraph = slow_astern;
  else if (k.u_track < -kBackOffSpeed) ap.telegraph = stop;
  ap.rudder = 0.0;
  tugs_pull_away(m, run, kBackOffTugFraction);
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
  const double c = std::cos(x[kPsi]), s = std::sin(x[kPsi]);  // once, for the bow and u_track
  k.bow = bow_of(m, x, c, s);
  k.d = (tr.point - k.bow).dot(tr.t);
  k.across = (k.bow - tr.point).dot(tr.k);
  k.speed_over_ground = std::hypot(x[kU], x[kV]);
  const double ct = tr.t.x(), st = tr.t.y();  // cos and sin of tr.heading (track_in_n)
  k.u_track = ct * (x[kU] * c - x[kV] * s) + st * (x[kU] * s + x[kV] * c);
  k.psi = x[kPsi];
  k.cos_psi = c;
  k.sin_psi = s;
  return k;
}

void failure_and_aborts(const ApproachModel& m, const FailureSpec& fail, const Look& k, Run& run,
                        Outcome& out) noexcept {
  failure_event(m, fail, k, run, out);
  abort_after_detection(fail, run, out);
  call_off(m, k, run, out);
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

Reference reference_for(const ApproachModel& m, Phase phase, const Look& k, const Environment& env,
                        const Track& tr) noexcept {
  const ApproachScenario& sc = m.scenario;
  const double d = k.d;
  double u_ref = 0.0, along = 0.0;
  const double c_across = env.current_n.dot(tr.k), c_along = env.current_n.dot(tr.t);
  if (phase == Phase::kApproach) {
    // the speed profile up to the connection point; past it, hold the point
    u_ref = d > 0.0 ? sc.speed_by_distance(d) : 0.0;
    along = d > 0.0 ? 0.0 : -d;
    if (d > 0.0) {
      // in a cross set (the current's and the leeway) the mooring master keeps the way on
      // that lets the crab hold the track, |set| / tan kCrabHold through the water (a head
      // current gives that way by itself; a following one he does not chase towards the
      // FPSO), never more than kCrabSpeedCap of the connection speed, so that he can
      // connect; a larger set he takes as it comes, on the drift allowance (assumptions)
      const double set = std::abs(c_across + leeway_across(m.vessel, env, tr));
      const double keep_way = set / std::tan(kCrabHold) + std::min(c_along, 0.0);
      u_ref = std::max(u_ref, std::min(keep_way, kCrabSpeedCap * sc.connect_speed));
    }
  } else if (phase == Phase::kHold) {
    // no position along the track: the tanker lies where the tug's hold-back and the
    // hawser balance, as in offloading; the autopilot keeps it still and in line
    along = d < 0.0 ? -d : 0.0;  // but never closer than the connection point
  } else {
    u_ref = -sc.depart_speed;
  }
  // the heading asked for crabs into the cross-track current (the mooring master's
  // allowance; the leeway is left to the drift allowance, docs/physics.md §4): the hull is
  // laid along the water's flow past it, w = u_ref t - c, from ahead when the ship outruns
  // the current and from astern in a following current (turning across a following current
  // would bare the whole side to it); within ±kCrabSpeedFloor of w_t = 0 the allowance
  // fades through zero so that it is continuous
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
    // a call-off backs away under control, unless the tanker is still closing near the
    // point faster than it could connect: that overshoot is stopped with everything, as
    // after a failure
    const bool overshooting = k.u_track > m.scenario.connect_speed && k.d < kCrashStopRange;
    if (run.called_off && !overshooting) back_off(m, k, run);
    else emergency_procedure(m, k, run);
  } else if (!slip.late) {
    decide(m.autopilot, m.design, in, run.ap);
  }
  // the human slip: the first orders after the late ones put the telegraph the wrong way
  return telegraph_carried_out(run.ap.telegraph, slip.wrong);
}

}  // namespace offrisk::engine::detail
