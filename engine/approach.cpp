// One approach or departure run; see approach.hpp for the scenario, events and outcome.
// This file runs the loop and the physics of each step (the start of the run, the tug
// and hawser forces, the trace sample, the ship's step, the contact detection, the
// outcome); the procedure — the failure and the aborts, the phase transitions and the
// mooring master's orders — is in approach_phases.cpp.
#include "engine/approach.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

#include "engine/approach_phases.hpp"
#include "engine/units.hpp"

namespace offrisk::engine {

const char* integrator_name(Integrator i) noexcept {
  switch (i) {
    case Integrator::kRk4: return "rk4";
    case Integrator::kAdaptive: return "adaptive";
  }
  return "unknown";
}

const char* status_name(RunStatus s) noexcept {
  switch (s) {
    case RunStatus::kConnected: return "connected";
    case RunStatus::kAbortedClear: return "aborted_clear";
    case RunStatus::kNearMiss: return "near_miss";
    case RunStatus::kCollision: return "collision";
    case RunStatus::kDiverged: return "diverged";
    case RunStatus::kTimeout: return "timeout";
  }
  return "unknown";
}

namespace {

using detail::Look;
using detail::Phase;
using detail::Run;

// the reported minimum distance may be this much above the true one, near the facility [m]
constexpr double kMinDistanceTolerance = 0.5;

// the adaptive integrator's step (approach.hpp, Integrator::kAdaptive); assumptions
constexpr double kGapFraction = 0.25;      // a step moves no point more than this part of the gap to the domain [-]
constexpr double kEventFraction = 0.5;     // ... nor the bow more than this part of the way to a distance event [-]
constexpr double kSpeedFloor = 0.05;       // the speed bound never taken below this [m/s]
constexpr int kMaxMultiple = 64;           // a step is at most this many dt [-]



// The length of the next step in reference steps dt: 1 for the reference integrator, and
// for the adaptive one as approach.hpp states (Integrator::kAdaptive). Every event a step's
// start decides is met on the reference's time grid (multiples of dt): a step never
// reaches past an event time, and near a distance event it shrinks to dt.
int step_multiple(const ApproachModel& m, const FailureSpec& fail, const Look& k, const Run& run, const Outcome& out,
                  bool tracing) {
  const ApproachScenario& sc = m.scenario;
  if (sc.integrator == Integrator::kRk4) return 1;
  // the approach and the hold on the hawser; after a failure or an abort, and departing,
  // the reference's step (what happens then is what the campaign is about)
  const bool holding = run.phase == Phase::kHold;
  if (!(run.phase == Phase::kApproach || holding) || run.t_fail || out.abort_time) return 1;
  if (run.phase == Phase::kApproach && k.d <= sc.connect_tolerance) return 1;  // the connection zone
  // how fast any point of the tanker (and of a swinging facility) can move in the step
  const State& x = run.s.x;
  double w = std::hypot(x[kU], x[kV]) + std::abs(x[kR]) * run.body_radius;
  if (m.facility.type == FacilityType::kTurretMoored) {
    const double error = std::abs(wrap_pi(run.fs.heading - run.target_heading));
    if (error > 0.0 && !(m.facility.weathervane_time > 0.0)) return 1;
    if (error > 0.0) w += error / m.facility.weathervane_time * facility_radius(m.facility);
  }
  w = std::max(w, kSpeedFloor);
  // at most the mooring master's decision interval: a step is one look of his. Not grown
  // with the distance to go: deciding every 8 s instead of 2 s far out held the track
  // better in 25 kn of wind, and 53 of the 3240 Cases of west_africa_sectors.toml that the
  // reference calls off a kilometre out went on to a near miss or a collision (docs/store.md §3)
  double h = m.autopilot.control_interval;
  // the domain
  h = std::min(h, kGapFraction * (run.last_distance - run.moved - run.domain_reach) / w);
  // distances to go and off the track that a step's start decides on
  const auto before = [&](double event_d) {
    if (k.d > event_d) h = std::min(h, kEventFraction * (k.d - event_d) / w);
  };
  if (fail.type != FailureType::kNone && fail.at_distance) before(*fail.at_distance);
  if (!run.tugs_made_fast) before(sc.tug_fast_distance);
  if (run.phase == Phase::kApproach) {
    before(sc.connect_tolerance);
    if (sc.abort_cross_track > 0.0)
      h = std::min(h, kEventFraction *
                          (sc.abort_cross_track + std::max(k.d, 0.0) * std::tan(sc.abort_corridor) - std::abs(k.across)) / w);
  }
  // times a step's start decides on
  const double t = run.s.time;
  const auto until = [&](double event_t) {
    if (event_t > t) h = std::min(h, event_t - t);
  };
  if (fail.type != FailureType::kNone && fail.at_time) until(*fail.at_time);
  if (run.phase == Phase::kApproach && sc.abort_after > 0.0) until(sc.abort_after);
  if (holding) until(run.hold_start + sc.hold_duration);
  until(sc.max_duration);
  if (tracing) until(run.next_trace);
  if (!(h > 0.0)) return 1;
  return std::clamp(static_cast<int>(std::floor(h / sc.dt + 1e-9)), 1, kMaxMultiple);
}

}  // namespace

namespace detail {

Impact impact_of(const ApproachModel& m, const State& x, double time, const Contact& c) {
  Impact i;
  i.time = time;
  i.point_n = c.point_n;
  const ImpactVelocity v = contact_velocity(x, c.point_n, c.normal_n);
  i.speed = v.speed;
  i.normal_speed = v.normal_speed;
  i.energy = impact_energy(m.vessel.scale.mass, v.normal_speed, added_mass_factor(x[kPsi], c.normal_n));
  return i;
}

// the start of the run: the facility, its outline and domain in n (re-placed when a
// turret FPSO swings); the tanker on the track, heading along it, at the scenario's
// distance and speed. Allocates the run's buffers (set-up only).
void start_run(const ApproachModel& m, const ApproachCase& c, Run& run, Outcome& out) {
  const ApproachScenario& sc = m.scenario;
  const Vessel& v = m.vessel;
  const FailureSpec& fail = c.failure;
  out.failure = fail.type;

  // a weathervaning facility lies into the case's weather when the tanker arrives, and the
  // track is laid from it (facility.hpp arrival_heading). Its weathervane target is that
  // same heading: a squall or tide rip is not followed (the squall comes from relative to
  // the track, which would turn with the facility)
  run.fs.heading = arrival_heading(m.facility, c.env.wind_speed, c.env.wind_from, c.env.current_n, c.env.hs,
                                   c.env.waves_from);
  run.target_heading = run.fs.heading;
  run.gusts = realise_gusts(c.gust, c.env.wind_speed, sc.max_duration);
  if (c.wave_groups.on) run.wave_groups = make_slow_drift(kApproachWaveGroupComponents, 3.3, c.wave_groups.seed);
  run.placed = make_placed_facility(m.facility);
  place_facility(m.facility, run.fs, run.placed);
  prepare(run.ws_outline, m.outline_b);
  prepare(run.ws_domain, m.outline_b);

  run.tr = detail::track_in_n(m, run.fs);
  const detail::Track& tr = run.tr;
  VesselState& s = run.s;
  run.phase = sc.kind == ScenarioKind::kApproach ? Phase::kApproach : Phase::kDeparture;
  const double d0 = sc.kind == ScenarioKind::kApproach ? sc.start_distance : 0.0;
  const Eigen::Vector2d bow0 = tr.point - d0 * tr.t;
  const Eigen::Vector2d mid0 = bow0 - rotate_by(tr.heading, m.bow_chock_b);
  s.x[kX] = mid0.x();
  s.x[kY] = mid0.y();
  s.x[kPsi] = tr.heading;
  s.x[kU] = sc.kind == ScenarioKind::kApproach ? sc.start_speed : 0.0;
  s.engine.n = sc.engine_available ? self_propulsion_rps(v, std::max(s.x[kU], 0.0)) : 0.0;
  s.engine.direction = 1;

  run.ap.telegraph = nearest_telegraph(v.engine, s.engine.n);  // start on the step of the running rpm
  {
    const int stop = telegraph_index(Telegraph::kStop);
    run.ap.last_direction = run.ap.telegraph > stop ? 1 : (run.ap.telegraph < stop ? -1 : 0);
  }
  run.n_tugs = static_cast<int>(std::min<std::size_t>(m.tugs.size(), kMaxTugs));
  // a stern tug made fast lies astern on its towline, the way it will pull: neither it nor
  // the mooring master's first order swings it round from ahead
  for (int i = 0; i < run.n_tugs; ++i) {
    const auto k = static_cast<std::size_t>(i);
    if (!on_towline(m.tugs[k].attachment)) continue;
    run.tugs[k].towline = m.tugs[k].towline_length;  // 0: not modelled
    run.tugs[k].direction = kPi;
    run.ap.tug[k].direction = kPi;
  }
  if (run.phase == Phase::kDeparture) run.hawser.connected = false;  // let go at t = 0
  out.min_distance = std::numeric_limits<double>::infinity();
  run.last_distance = -std::numeric_limits<double>::infinity();
  run.moved = 0.0;
  run.body_radius = max_radius(m.outline_b);
  run.next_trace = 0.0;
  run.full_ahead = telegraph_rps(v.engine, Telegraph::kFullAhead);
  run.domain_reach = 1.1 * m.facility.domain_margin;
  run.engine_fails = fail.type == FailureType::kEngine || fail.type == FailureType::kBlackout;
  run.rudder_fails = fail.type == FailureType::kRudder || fail.type == FailureType::kBlackout ||
                     fail.type == FailureType::kRudderHardOver;
}


ExternalForces tugs_and_hawser(const ApproachModel& m, const Look& k_look, const Environment& env, double h,
                               int multiple, Run& run, Outcome& out) {
  const State& x = run.s.x;
  Eigen::Vector3d tau = Eigen::Vector3d::Zero(), tau_start = Eigen::Vector3d::Zero();
  const bool adaptive = m.scenario.integrator != Integrator::kRk4;
  // once: one sincos, not two of each, and none when look_at took them at this heading
  const bool looked = std::memcmp(&k_look.psi, &x[kPsi], sizeof(double)) == 0;
  const double c = looked ? k_look.cos_psi : std::cos(x[kPsi]);
  const double sn = looked ? k_look.sin_psi : std::sin(x[kPsi]);
  const double stw = std::hypot(x[kU] - (c * env.current_n.x() + sn * env.current_n.y()),
                                x[kV] - (-sn * env.current_n.x() + c * env.current_n.y()));
  for (int i = 0; i < run.n_tugs; ++i) {
    const auto k = static_cast<std::size_t>(i);
    TugOrder order = run.tugs_made_fast ? run.ap.tug[k] : TugOrder{};
    // a tug on a towline stays where it is while the tanker yaws: the mooring master's
    // bearing is relative to the track, and the pull turns in b as the heading moves
    if (on_towline(m.tugs[k].attachment)) order.direction = wrap_pi(order.direction - (x[kPsi] - run.tr.heading));
    if (adaptive) tau_start += tug_force_b(m.tugs[k], run.tugs[k]);
    run.tugs[k] = advance_tug(m.tugs[k], run.tugs[k], order, stw, env.hs, h);
    tau += tug_force_b(m.tugs[k], run.tugs[k]);
    const double frac = run.tugs[k].force / m.tugs[k].bollard_pull;
    run.tug_fraction_sum[k] += frac * multiple;  // a mean over time: a step of k dt counts k times
    out.tug_max_fraction[k] = std::max(out.tug_max_fraction[k], frac);
  }
  run.tug_samples += multiple;
  double tension = 0.0;
  if (m.hawser && run.hawser.connected && !run.hawser.broken) {
    const Eigen::Vector2d point = run.placed.hawser_point_n;
    const HawserStep line = update_hawser(*m.hawser, run.hawser, chock_distance(x, m.bow_chock_b, point));
    tension = line.tension;
    out.hawser_broken = out.hawser_broken || line.broke_now;
    out.peak_hawser_tension = run.hawser.peak_tension;
  }
  // the line's load follows the ship within the step (step_ship): held over it, a stiff
  // line would be coupled explicitly and its peaks would grow with the step
  const bool hawser_acts = m.hawser && run.hawser.connected && !run.hawser.broken;
  return {tau, adaptive ? tau_start : tau, tension, hawser_acts};
}

// one trace sample every trace_interval (the trace was reserved by the caller or grows)
void sample_trace(const ApproachModel& m, const Look& k, const Environment& env, double tension, int telegraph,
                  Run& run, const Outcome& out, std::vector<TraceSample>& trace) {
  if (run.s.time < run.next_trace) return;
  const State& x = run.s.x;
  TraceSample t{};
  t.t = run.s.time;
  t.x = x[kX]; t.y = x[kY]; t.psi = x[kPsi]; t.u = x[kU]; t.v = x[kV]; t.r = x[kR];
  t.rps = run.s.engine.n; t.rudder = run.s.rudder; t.telegraph = run.ap.telegraph; t.rudder_order = run.ap.rudder;
  for (int i = 0; i < run.n_tugs; ++i) {
    t.tug_force[static_cast<std::size_t>(i)] = run.tugs[static_cast<std::size_t>(i)].force;
    t.tug_direction[static_cast<std::size_t>(i)] = run.tugs[static_cast<std::size_t>(i)].direction;
  }
  t.hawser_tension = tension;
  t.distance_to_go = k.d;
  t.cross_track = k.across;
  t.facility_distance = out.min_distance;
  t.wind_speed = env.wind_speed;
  t.wind_from = env.wind_from;
  t.current_speed = env.current_n.norm();
  t.current_towards = std::atan2(env.current_n.y(), env.current_n.x());
  t.failed = run.t_fail.has_value();
  t.aborted = out.abort_time.has_value();
  t.telegraph = telegraph;
  t.telegraph_intended = run.ap.telegraph;
  trace.push_back(t);
  run.next_trace += m.scenario.trace_interval;
}

namespace {

// the hawser of a run as a state load (vessel.hpp StateLoad)
struct HawserLoad {
  const Hawser* hawser;
  const HawserState* state;
  Eigen::Vector2d chock_b, point_n;
};
static_assert(sizeof(HawserLoad) <= AdaptiveCarry::kMaxContext, "the carry keeps the whole context");

Eigen::Vector3d hawser_load_b(const void* context, const State& x) {
  const auto& l = *static_cast<const HawserLoad*>(context);
  return hawser_force_b(*l.hawser, *l.state, x, l.chock_b, l.point_n);
}

}  // namespace

// one step of h [s] of the ship under the orders carried out (a failed engine or steering
// gear overrides them), by the scenario's integrator (substep: the adaptive one's next
// substep to try, vessel.hpp step_adaptive). Returns false when the state became non-finite.
bool step_ship(const ApproachModel& m, const Environment& env, const ExternalForces& ext, int telegraph, double h,
               Integrator integrator, double& substep, Run& run, Outcome& out) {
  const ApproachScenario& sc = m.scenario;
  const Vessel& v = m.vessel;
  const bool engine_out = !sc.engine_available || (run.t_fail && run.engine_fails);
  const Orders orders{run.t_fail && run.rudder_fails ? run.stuck_rudder : run.ap.rudder,
                      engine_out ? 0.0 : v.engine.telegraph_rps[static_cast<std::size_t>(telegraph)]};
  // the hawser's load at every stage, from the chock's distance to the facility's point
  // (fixed over the step: a turret FPSO is re-placed between steps)
  const HawserLoad line{m.hawser ? &*m.hawser : nullptr, &run.hawser, m.bow_chock_b, run.placed.hawser_point_n};
  // (what it points to: the hawser's data, fixed, and its state, connected and whole while it acts)
  const StateLoad load = ext.hawser_acts ? StateLoad{&hawser_load_b, &line, sizeof line} : StateLoad{};
  if (integrator == Integrator::kRk4) {
    out.evaluations += 4;
    if (!step(v, run.s, orders, env, ext.tau_b, sc.dt, load)) return false;
  } else {
    AdaptiveCount count;
    const bool finite = step_adaptive(v, run.s, orders, env, ext.tau_start_b, ext.tau_b, h, AdaptiveTolerance{},
                                      substep, count, &run.carry, load);
    out.evaluations += count.evaluations;
    if (!finite) return false;
  }
  const Pose to = pose_of(run.s.x);
  out.max_engine_fraction = std::max(out.max_engine_fraction, std::abs(orders.rps) / run.full_ahead);
  out.max_rudder = std::max(out.max_rudder, std::abs(run.s.rudder));
  if ((to.p_n - run.tr.point).norm() > sc.area_radius) out.stayed_in_area = false;
  return true;
}

// the facility swings (turret) and is re-placed, with the track
void swing_facility(const ApproachModel& m, double h, Run& run) {
  const FacilityState fs_next = advance_facility(m.facility, run.fs, run.target_heading, h);
  if (fs_next.heading != run.fs.heading) {
    run.moved += std::abs(wrap_pi(fs_next.heading - run.fs.heading)) * facility_radius(m.facility);
    run.fs = fs_next;
    place_facility(m.facility, run.fs, run.placed);
    run.tr = detail::track_in_n(m, run.fs);
  }
}

// continuous detection against domain and outline over the step of h [s] from x_prev
// (pose from) to run.s.x. Returns true on a collision, which ends the run.
bool detect_contact(const ApproachModel& m, const Pose& from, const State& x_prev, double h, Run& run, Outcome& out) {
  const Pose to = pose_of(run.s.x);
  // distances by a displacement bound: since the last exact distance every point of the
  // tanker has moved at most `moved` (and of a swinging facility at most its share), so
  // the distance at any instant since is at least last - moved. The exact distance is
  // computed only when that bound allows a new minimum (reported to within max(0.5 m,
  // 1 %)) or a touch of the domain (which lies within 1.1 margin of the outline: the
  // offset corners are polygons outside their arcs, geometry.hpp)
  run.moved += (to.p_n - from.p_n).norm() + std::abs(wrap_pi(to.psi - from.psi)) * run.body_radius;
  const double tolerance = std::max(kMinDistanceTolerance, 0.01 * run.last_distance);
  if (run.last_distance - run.moved < out.min_distance - tolerance || run.last_distance - run.moved <= run.domain_reach) {
    run.last_distance = outline_distance(m.outline_b, to, run.placed.outline_n, run.ws_outline);
    run.moved = 0.0;
    out.min_distance = std::min(out.min_distance, run.last_distance);
  }
  if (run.last_distance - run.moved > run.domain_reach) return false;  // nothing to touch in this step
  if (!out.near_miss) {
    if (const auto hit = first_contact(m.outline_b, from, to, run.placed.domain_n, run.ws_domain)) {
      out.near_miss = impact_of(m, interpolate_state(x_prev, run.s.x, hit->tau), run.s.time - h + hit->tau * h, *hit);
    }
  }
  if (const auto hit = first_contact(m.outline_b, from, to, run.placed.outline_n, run.ws_outline)) {
    out.collision = impact_of(m, interpolate_state(x_prev, run.s.x, hit->tau), run.s.time - h + hit->tau * h, *hit);
    out.status = RunStatus::kCollision;
    out.reason = "the tanker touched the facility";
    out.min_distance = 0.0;
    return true;
  }
  return false;
}

// the outcome once the run has ended
void finish_run(const Run& run, Outcome& out) {
  // a run that entered the domain is a near miss unless it collided
  if (out.near_miss && out.status != RunStatus::kCollision && out.status != RunStatus::kDiverged) {
    out.status = RunStatus::kNearMiss;
    out.reason = "the tanker entered the facility's domain";
  }
  out.end_time = run.s.time;
  out.conduct = run.conduct.finish();
  for (int i = 0; i < run.n_tugs; ++i) {
    const auto k = static_cast<std::size_t>(i);
    out.tug_mean_fraction[k] = run.tug_samples ? run.tug_fraction_sum[k] / static_cast<double>(run.tug_samples) : 0.0;
  }
}

}  // namespace detail

Outcome simulate_approach(const ApproachModel& m, const ApproachCase& c,
                          std::vector<TraceSample>* trace) {
  const ApproachScenario& sc = m.scenario;
  const FailureSpec& fail = c.failure;
  Outcome out;
  if (trace) trace->clear();
  Run run;
  detail::start_run(m, c, run, out);
  double substep = sc.dt;  // the adaptive integrator's next substep to try [s]

  while (true) {
    // what the mooring master sees; the failure and the aborts; the environment now
    const Look k = detail::look_at(m, run);
    detail::failure_and_aborts(m, fail, k, run, out);
    const Environment env_mean = environment_at(c.env, fail, run.t_fail, run.tr.heading, run.s.time);
    // the gust of the moment on the wind of the moment (gust.hpp), held over the step
    Environment env = env_mean;
    if (!run.gusts.u.empty()) env.wind_speed = std::max(0.0, env.wind_speed + run.gusts.at(run.s.time));
    // the wave groups at the tanker's midship, held over the step too (slow_drift.hpp)
    if (run.wave_groups.n > 0)
      env.drift_factor = slow_drift_factor(run.wave_groups, run.s.time, run.s.x.head<2>(), env.tp, env.waves_from);

    // the phase transitions: connect, or the run ends (held, departed, timed out, clear)
    const bool ended = detail::end_or_advance_phase(m, fail, k, run, out);
    // the phase that continues from the connection has its own wind model: the mean here
    if (out.time_to_connect && !out.connection)
      out.connection = Connection{run.s.time, run.s.x, run.fs.heading, env_mean};
    if (ended) break;

    // the mooring master's orders for the phase, and the telegraph carried out
    const detail::Reference ref = detail::reference_for(m, run.phase, k, env, run.tr);
    const int telegraph = detail::give_orders(m, fail, k, env, ref, run);

    // the length of this step: dt, or k dt for the adaptive integrator
    const int multiple = step_multiple(m, fail, k, run, out, trace != nullptr);
    const double h = multiple == 1 ? sc.dt : multiple * sc.dt;

    // the conduct of the manoeuvre proper: until connected, never after an abort
    if ((run.phase == Phase::kApproach || run.phase == Phase::kDeparture) && !out.abort_time) {
      run.conduct.observe(run.s.time, h, run.ap, run.tugs_made_fast ? run.n_tugs : 0, m.vessel.rudder.max_angle,
                          k.across, k.u_track - ref.u_ref);
    }

    const detail::ExternalForces ext = detail::tugs_and_hawser(m, k, env, h, multiple, run, out);
    if (trace) detail::sample_trace(m, k, env, ext.hawser_tension, telegraph, run, out, *trace);

    // one step of the ship, then the facility swings and the contact detection
    const Pose from = pose_of(run.s.x);
    const State x_prev = run.s.x;
    ++out.steps;
    if (!detail::step_ship(m, env, ext, telegraph, h, sc.integrator, substep, run, out)) {
      out.status = RunStatus::kDiverged;
      out.reason = "the state became non-finite";
      break;
    }
    detail::swing_facility(m, h, run);
    if (detail::detect_contact(m, from, x_prev, h, run, out)) break;
  }

  detail::finish_run(run, out);
  return out;
}

}  // namespace offrisk::engine
