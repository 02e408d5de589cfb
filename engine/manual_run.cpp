// The manually controlled run (manual_run.hpp). The step calls the engine's public models
// in the order of simulate_approach() (approach.cpp): the look, the failure, the
// environment, the phase ends, the conduct, tugs and hawser, the trace, the ship's RK4
// step, the facility's swing, the contact detection. The glue between the models (the
// run's start, tug and hawser forces, the trace, the ship's step, the contact bookkeeping,
// the outcome) is approach.cpp's own (detail::, approach_phases.hpp), called here.
#include "engine/manual_run.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string_view>

#include "engine/approach_phases.hpp"
#include "engine/units.hpp"

namespace offrisk::engine {

const char* order_name(OrderKind k) noexcept {
  switch (k) {
    case OrderKind::kTelegraph: return "telegraph";
    case OrderKind::kRudder: return "rudder";
    case OrderKind::kTug: return "tug";
    case OrderKind::kConnect: return "connect";
    case OrderKind::kLetGo: return "let_go";
    case OrderKind::kAbort: return "abort";
    case OrderKind::kFail: return "fail";
    case OrderKind::kEnd: return "end";
    case OrderKind::kAutopilotOn: return "autopilot_on";
    case OrderKind::kAutopilotOff: return "autopilot_off";
    case OrderKind::kEnvironment: return "environment";
    case OrderKind::kWinch: return "winch";
  }
  return "unknown";
}

std::optional<OrderKind> order_from_name(std::string_view name) noexcept {
  for (OrderKind k : {OrderKind::kTelegraph, OrderKind::kRudder, OrderKind::kTug, OrderKind::kConnect,
                      OrderKind::kLetGo, OrderKind::kAbort, OrderKind::kFail, OrderKind::kEnd, OrderKind::kAutopilotOn,
                      OrderKind::kAutopilotOff, OrderKind::kEnvironment, OrderKind::kWinch}) {
    if (name == order_name(k)) return k;
  }
  return std::nullopt;
}

namespace {

using detail::Look;
using detail::Phase;
using detail::Run;

const char* phase_name(Phase p) noexcept {
  switch (p) {
    case Phase::kApproach: return "approach";
    case Phase::kHold: return "hold";
    case Phase::kDeparture: return "departure";
    case Phase::kEmergency: return "emergency";
  }
  return "unknown";
}


Eigen::Vector2d bow_of(const ApproachModel& m, const State& x) {
  return Eigen::Vector2d(x[kX], x[kY]) + rotate_by(x[kPsi], m.bow_chock_b);
}

}  // namespace

struct ManualRun::Impl {
  const ApproachModel& m;
  ApproachCase c;          // its failure: the scenario's, replaced by an injected one
  Run run;
  Outcome out;
  bool done = false;
  bool autopilot = false;  // the bridge handed to the autopilot
  FailureSpec change;      // the instructor's environment change (a squall or tide rip), from t_change
  std::optional<double> t_change;
  long steps = 0;
  Environment env;         // of the last step
  double tension = 0.0;    // hawser tension of the last step [N]
  std::vector<ManualOrder> orders;
  std::vector<TraceSample> trace;
  mutable ContactWorkspace ws_view;

  Impl(const ApproachModel& model, const ApproachCase& kase) : m(model), c(kase) {}

  // the start of the run, as simulate_approach()'s
  void start() {
    detail::start_run(m, c, run, out);
    prepare(ws_view, m.outline_b);
    env = environment_now();
  }

  // the environment now: the case's, turned by the failure, then by the instructor's
  // change, with the gust and the wave groups of the moment (gust.hpp, slow_drift.hpp) as
  // simulate_approach() adds them
  Environment environment_now() const {
    const Environment e = environment_at(c.env, c.failure, run.t_fail, run.tr.heading, run.s.time);
    Environment out_env = t_change ? environment_at(e, change, t_change, run.tr.heading, run.s.time) : e;
    if (!run.gusts.u.empty()) out_env.wind_speed = std::max(0.0, out_env.wind_speed + run.gusts.at(run.s.time));
    if (run.wave_groups.n > 0)
      out_env.drift_factor = slow_drift_factor(run.wave_groups, run.s.time, run.s.x.head<2>(), out_env.tp,
                                               out_env.waves_from);
    return out_env;
  }

  void set_failure_flags() {
    const FailureType t = c.failure.type;
    run.engine_fails = t == FailureType::kEngine || t == FailureType::kBlackout;
    run.rudder_fails = t == FailureType::kRudder || t == FailureType::kBlackout || t == FailureType::kRudderHardOver;
  }

  // the failure strikes now (the scenario's at its distance or time, or an injected one)
  void strike() {
    const FailureSpec& fail = c.failure;
    run.t_fail = run.s.time;
    out.failure_time = run.s.time;
    out.failure = fail.type;
    run.stuck_rudder = fail.type == FailureType::kRudderHardOver
                           ? std::copysign(m.vessel.rudder.max_angle, run.s.rudder == 0.0 ? 1.0 : run.s.rudder)
                           : run.s.rudder;
    if (fail.type == FailureType::kTug && fail.p.tug >= 0 && fail.p.tug < run.n_tugs) {
      fail_tug(run.tugs[static_cast<std::size_t>(fail.p.tug)]);
    }
  }

  void scenario_failure(const Look& k) {
    const FailureSpec& fail = c.failure;
    if (run.t_fail || fail.type == FailureType::kNone) return;
    if ((fail.at_distance && run.phase == Phase::kApproach && k.d <= *fail.at_distance) ||
        (fail.at_distance && run.phase == Phase::kDeparture && k.d >= *fail.at_distance) ||
        (fail.at_time && run.s.time >= *fail.at_time)) {
      strike();
    }
  }

  void emergency(const char* why) {
    if (!out.abort_time) out.abort_time = run.s.time;
    run.phase = Phase::kEmergency;
    run.hawser.connected = false;
    run.called_off = why;
  }

  // the run's ends that a step's start decides (approach_phases.cpp: hold ended, departed
  // clear, timed out, clear after an emergency)
  bool ended(const Look& k) {
    const ApproachScenario& sc = m.scenario;
    if (run.phase == Phase::kHold && (run.s.time - run.hold_start >= sc.hold_duration || run.hawser.broken)) {
      out.status = RunStatus::kConnected;
      out.reason = run.hawser.broken ? "connected; the hawser broke during the hold" : "connected and held";
      return true;
    }
    if (run.phase == Phase::kDeparture && k.d >= sc.depart_distance) {
      out.status = RunStatus::kAbortedClear;
      out.reason = "departed clear of the facility";
      return true;
    }
    if (run.s.time >= sc.max_duration) {
      out.status = RunStatus::kTimeout;
      out.reason = "the scenario did not finish within its maximum duration";
      return true;
    }
    if (run.phase == Phase::kEmergency) {
      const State& x = run.s.x;
      const Eigen::Vector2d r_n = Eigen::Vector2d(x[kX], x[kY]) - m.facility.position_n;
      const Eigen::Vector2d v_n(x[kU] * std::cos(x[kPsi]) - x[kV] * std::sin(x[kPsi]),
                                x[kU] * std::sin(x[kPsi]) + x[kV] * std::cos(x[kPsi]));
      const bool clear =
          run.last_distance - run.moved > run.domain_reach && (k.u_track <= 0.01 || r_n.dot(v_n) > 0.0);
      if (!clear) run.clear_since = -1.0;
      else if (run.clear_since < 0.0) run.clear_since = run.s.time;
      if (run.clear_since >= 0.0 && run.s.time - run.clear_since >= c.failure.p.clear_time) {
        out.status = RunStatus::kAbortedClear;
        out.reason = run.called_off ? run.called_off : "aborted and stayed clear of the facility";
        return true;
      }
    }
    return false;
  }

  void finish() {
    detail::finish_run(run, out);
    if (!std::isfinite(out.min_distance)) out.min_distance = 0.0;
    done = true;
  }

  bool advance() {
    if (done) return false;
    const ApproachScenario& sc = m.scenario;
    const Look k = detail::look_at(m, run);
    scenario_failure(k);
    env = environment_now();
    // the autopilot connects when the fast-time run would (approach_phases.cpp)
    if (autopilot && run.phase == Phase::kApproach && !connect_refusal(k)) connect();
    if (ended(k)) {
      finish();
      return false;
    }
    run.tugs_made_fast = run.tugs_made_fast || run.phase != Phase::kApproach || k.d <= sc.tug_fast_distance;
    if (autopilot) {
      // the fast-time mooring master's orders for the phase (decide(), or after an abort
      // the back-off or the emergency procedure), with no human slip: he is not the one
      // who slips on this bridge
      FailureSpec no_slip;
      no_slip.p = c.failure.p;
      detail::give_orders(m, no_slip, k, env, detail::reference_for(m, run.phase, k, env, run.tr), run);
    }
    if ((run.phase == Phase::kApproach || run.phase == Phase::kDeparture) && !out.abort_time) {
      const detail::Reference ref = detail::reference_for(m, run.phase, k, env, run.tr);
      run.conduct.observe(run.s.time, sc.dt, run.ap, run.tugs_made_fast ? run.n_tugs : 0, m.vessel.rudder.max_angle,
                          k.across, k.u_track - ref.u_ref);
    }
    const detail::ExternalForces ext = detail::tugs_and_hawser(m, k, env, sc.dt, 1, run, out);
    tension = ext.hawser_tension;
    detail::sample_trace(m, k, env, tension, run.ap.telegraph, run, out, trace);
    const Pose from = pose_of(run.s.x);
    const State x_prev = run.s.x;
    ++out.steps;
    ++steps;
    double substep = sc.dt;  // (unused by RK4)
    if (!detail::step_ship(m, env, ext, run.ap.telegraph, sc.dt, Integrator::kRk4, substep, run, out)) {
      out.status = RunStatus::kDiverged;
      out.reason = "the state became non-finite";
      finish();
      return false;
    }
    detail::swing_facility(m, sc.dt, run);
    if (detail::detect_contact(m, from, x_prev, sc.dt, run, out)) {
      finish();
      return false;
    }
    return true;
  }

  // why the hawser cannot be made fast now (approach_phases.cpp connect_when_ready), or none
  std::optional<std::string> connect_refusal(const Look& k) const {
    const ApproachScenario& sc = m.scenario;
    if (run.phase != Phase::kApproach) return std::string("connect: only on the approach");
    const double off = (k.bow - run.tr.point).norm();
    if (off > sc.connect_tolerance)
      return "connect: the bow is " + std::to_string(std::lround(off)) + " m from the connection point (within " +
             std::to_string(std::lround(sc.connect_tolerance)) + " m needed)";
    if (k.speed_over_ground > sc.connect_speed) return std::string("connect: too fast over the ground");
    if (m.hawser && hawser_tension(*m.hawser, chock_distance(run.s.x, m.bow_chock_b, run.placed.hawser_point_n)) >
                        sc.connect_max_tension)
      return std::string("connect: the hawser would be stretched beyond what the winch heaves in");
    return std::nullopt;
  }

  void connect() {
    run.phase = Phase::kHold;
    run.hawser.connected = m.hawser.has_value();
    run.hold_start = run.s.time;
    out.time_to_connect = run.s.time;
  }

  std::optional<std::string> apply(ManualOrder& o) {
    if (done) return std::string("the run has finished");
    o.step = steps;
    switch (o.kind) {
      case OrderKind::kTelegraph:
        if (o.telegraph < 0 || o.telegraph >= kTelegraphSteps) return std::string("telegraph: no such step (expected 0 full astern .. 8 full ahead)");
        run.ap.telegraph = o.telegraph;
        break;
      case OrderKind::kRudder:
        if (!std::isfinite(o.rudder)) return std::string("rudder: not a finite angle");
        o.rudder = std::clamp(o.rudder, -m.vessel.rudder.max_angle, m.vessel.rudder.max_angle);
        run.ap.rudder = o.rudder;
        break;
      case OrderKind::kTug: {
        if (o.tug < 0 || o.tug >= run.n_tugs) return std::string("tug: no such tug");
        const Tug& t = m.tugs[static_cast<std::size_t>(o.tug)];
        if (!std::isfinite(o.force) || o.force < 0.0 || o.force > t.bollard_pull * (1.0 + 1e-9))
          return std::string("tug: force outside 0 .. the bollard pull");
        if (!std::isfinite(o.direction)) return std::string("tug: not a finite direction");
        o.direction = wrap_pi(o.direction);
        // the winch runs on as it was told (a force order is the tug's engine, not its winch)
        run.ap.tug[static_cast<std::size_t>(o.tug)].force = o.force;
        run.ap.tug[static_cast<std::size_t>(o.tug)].direction = o.direction;
        break;
      }
      case OrderKind::kWinch: {
        if (o.tug < 0 || o.tug >= run.n_tugs) return std::string("winch: no such tug");
        const Tug& t = m.tugs[static_cast<std::size_t>(o.tug)];
        if (!(t.towline_length > 0.0) || !on_towline(t.attachment))
          return std::string("winch: the tug has no towline with a winch (its file has no [towline])");
        if (o.winch < -1 || o.winch > 1) return std::string("winch: pay out, heave or stop");
        run.ap.tug[static_cast<std::size_t>(o.tug)].winch = o.winch;
        break;
      }
      case OrderKind::kConnect:
        if (auto why = connect_refusal(detail::look_at(m, run))) return why;
        connect();
        break;
      case OrderKind::kEnvironment: {
        if (t_change) return std::string("environment: changed already (one change a run)");
        if (o.failure != FailureType::kSquall && o.failure != FailureType::kTideRip)
          return std::string("environment: a squall or a tide_rip");
        if (run.t_fail && c.failure.type == o.failure)
          return std::string("environment: the run's failure is that change already");
        change.type = o.failure;
        change.p = c.failure.p;
        t_change = run.s.time;
        break;
      }
      case OrderKind::kAutopilotOn:
        if (autopilot) return std::string("autopilot: on already");
        autopilot = true;
        break;
      case OrderKind::kAutopilotOff:
        if (!autopilot) return std::string("autopilot: off already");
        autopilot = false;
        break;
      case OrderKind::kLetGo:
        if (run.phase != Phase::kHold) return std::string("let go: not connected");
        emergency("let go by the bridge in the hold, and stayed clear of the facility");
        break;
      case OrderKind::kAbort:
        if (run.phase == Phase::kEmergency) return std::string("abort: already aborted");
        emergency("aborted by the bridge, and stayed clear of the facility");
        break;
      case OrderKind::kFail:
        if (run.t_fail) return std::string("fail: a failure has happened already (one a run)");
        if (o.failure == FailureType::kNone || o.failure == FailureType::kHuman)
          return std::string("fail: not a failure a bridge run can be given (none, human)");
        if (o.failure == FailureType::kTug && (o.tug < 0 || o.tug >= run.n_tugs)) return std::string("fail: no such tug");
        if (t_change && change.type == o.failure) return std::string("fail: the environment has changed so already");
        c.failure.type = o.failure;
        c.failure.at_distance.reset();
        c.failure.at_time = run.s.time;
        if (o.failure == FailureType::kTug) c.failure.p.tug = o.tug;
        set_failure_flags();
        strike();
        break;
      case OrderKind::kEnd:
        out.status = RunStatus::kTimeout;
        out.reason = "the session was ended before the run finished";
        orders.push_back(o);
        finish();
        return std::nullopt;
    }
    orders.push_back(o);
    return std::nullopt;
  }
};

ManualRun::ManualRun(const ApproachModel& m, const ApproachCase& c) : p_(std::make_unique<Impl>(m, c)) { p_->start(); }
ManualRun::~ManualRun() = default;
std::optional<std::string> ManualRun::order(ManualOrder o) { return p_->apply(o); }
bool ManualRun::step() { return p_->advance(); }
bool ManualRun::finished() const noexcept { return p_->done; }
long ManualRun::step_index() const noexcept { return p_->steps; }
double ManualRun::time() const noexcept { return p_->run.s.time; }
double ManualRun::dt() const noexcept { return p_->m.scenario.dt; }
const Outcome& ManualRun::outcome() const noexcept { return p_->out; }
const std::vector<ManualOrder>& ManualRun::orders() const noexcept { return p_->orders; }
const std::vector<TraceSample>& ManualRun::trace() const noexcept { return p_->trace; }

ManualView ManualRun::view() const {
  const Impl& p = *p_;
  const Run& run = p.run;
  const ApproachModel& m = p.m;
  const State& x = run.s.x;
  ManualView w;
  w.step = p.steps;
  w.time = run.s.time;
  w.phase = phase_name(run.phase);
  w.x = x[kX]; w.y = x[kY]; w.psi = x[kPsi]; w.u = x[kU]; w.v = x[kV]; w.r = x[kR];
  // a point on the centreline at x_b moves sideways at v + r x_b (rigid body, b)
  const double x_bow = m.bow_chock_b.x();
  double x_stern = 0.0;
  for (const Point& q : m.outline_b.vertices) x_stern = std::min(x_stern, q.x());
  w.v_bow = x[kV] + x[kR] * x_bow;
  w.v_stern = x[kV] + x[kR] * x_stern;
  w.bow_n = bow_of(m, x);
  const Eigen::Vector2d chock_b_vel(x[kU] - x[kR] * m.bow_chock_b.y(), x[kV] + x[kR] * m.bow_chock_b.x());
  w.bow_velocity_n = rotate_by(x[kPsi], chock_b_vel);
  const Eigen::Vector2d to_point = run.tr.point - w.bow_n;
  w.distance_to_point = to_point.norm();
  w.closing_speed = w.distance_to_point > 0.0 ? w.bow_velocity_n.dot(to_point) / w.distance_to_point : 0.0;
  const Look k = detail::look_at(m, run);
  w.distance_to_go = k.d;
  w.cross_track = k.across;
  w.facility_distance = outline_distance(m.outline_b, pose_of(x), run.placed.outline_n, p.ws_view);
  w.rps = run.s.engine.n;
  w.rudder = run.s.rudder;
  w.telegraph = run.ap.telegraph;
  w.rudder_order = run.ap.rudder;
  w.n_tugs = run.n_tugs;
  w.tugs_fast = run.tugs_made_fast;
  for (int i = 0; i < run.n_tugs; ++i) {
    const auto j = static_cast<std::size_t>(i);
    w.tug_force[j] = run.tugs[j].force;
    w.tug_direction[j] = run.tugs[j].direction;
    w.tug_order_force[j] = run.ap.tug[j].force;
    w.tug_order_direction[j] = run.ap.tug[j].direction;
    w.tug_failed[j] = run.tugs[j].failed;
    w.tug_towline[j] = run.tugs[j].towline;
    w.tug_winch[j] = run.ap.tug[j].winch;
  }
  w.hawser_connected = run.hawser.connected;
  w.hawser_broken = run.hawser.broken;
  w.hawser_tension = p.tension;
  w.wind_speed = p.env.wind_speed;
  w.wind_from = p.env.wind_from;
  w.current_speed = p.env.current_n.norm();
  w.current_towards = std::atan2(p.env.current_n.y(), p.env.current_n.x());
  w.failure = run.t_fail ? p.c.failure.type : FailureType::kNone;
  w.failure_time = run.t_fail;
  w.track_heading = run.tr.heading;
  w.connection_point_n = run.tr.point;
  w.facility_heading = run.fs.heading;
  w.finished = p.done;
  w.autopilot = p.autopilot;
  return w;
}

Outcome replay_manual_run(const ApproachModel& m, const ApproachCase& c, const std::vector<ManualOrder>& orders,
                          std::vector<TraceSample>* trace) {
  ManualRun run(m, c);
  std::size_t next = 0;
  while (!run.finished()) {
    while (next < orders.size() && orders[next].step <= run.step_index()) {
      if (orders[next].step < run.step_index())
        throw std::invalid_argument("order " + std::to_string(next + 1) + ": step " + std::to_string(orders[next].step) +
                                    " comes after step " + std::to_string(run.step_index()) + " (steps must not decrease)");
      if (auto why = run.order(orders[next]))
        throw std::invalid_argument("order " + std::to_string(next + 1) + " at step " +
                                    std::to_string(orders[next].step) + " was refused: " + *why);
      ++next;
    }
    if (run.finished()) break;
    run.step();
  }
  if (next < orders.size())
    throw std::invalid_argument("order " + std::to_string(next + 1) + " at step " + std::to_string(orders[next].step) +
                                " comes after the run finished at step " + std::to_string(run.step_index()));
  if (trace) *trace = run.trace();
  return run.outcome();
}

}  // namespace offrisk::engine
