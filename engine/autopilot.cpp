// The LQ mooring master: gain, internal model, allocation and human-like orders; see
// autopilot.hpp for the method.
#include "engine/autopilot.hpp"

#include <algorithm>
#include <cmath>

#include "engine/geometry.hpp"
#include "engine/lq.hpp"
#include "engine/propulsion.hpp"
#include "engine/units.hpp"

namespace offrisk::engine {
namespace {

// a stern tug kept on its side is ordered at least this far inside the dead band about dead
// astern through which it may cross without repositioning (tug.hpp): more than a VLCC yaws
// between two orders to it (assumption)
constexpr double kTugSideMargin = 5.0 * kDeg;
constexpr double kOnCentreline = 1.0;  // [m] a towline within 1 m of it leads from the centreline (assumption: a tolerance on the attachment point, not a physical value)

// Times are sums of the time step, inexact in binary at 0.1 s (ten steps make
// 0.9999999999999999 s): every interval and dwell is measured with this tolerance, so that
// one that is a whole number of steps lasts that many steps at any step [s].
constexpr double kClock = 1e-6;

// span [s] has passed since `since` at `now`
bool lasted(double now, double since, double span) {
  return now - since >= span - kClock;
}

double round_to(double value, double step) {
  return step > 0.0 ? step * std::round(value / step) : value;
}

// A discrete order with hysteresis: the present value is kept while the wanted one is
// within (1/2 + band) of a step of it; beyond, the nearest multiple of the step.
double hysteretic(double wanted, double present, double step, double band) {
  if (step <= 0.0) return wanted;
  return std::abs(wanted - present) <= (0.5 + band) * step ? present : round_to(wanted, step);
}

// the same for an angle, the short way round (±180° are one direction)
double hysteretic_angle(double wanted, double present, double step, double band) {
  const double diff = wrap_pi(wanted - present);
  if (step > 0.0 && std::abs(diff) <= (0.5 + band) * step) return present;
  const double order = wrap_pi(round_to(wrap_pi(wanted), step));
  return std::abs(wrap_pi(order - present)) < 1e-9 ? present : order;  // ±180° (and its rounding) is one bearing
}

// The stern tugs that keep the speed by their pull astern: on a towline on the centreline.
// A tug on a quarter chock (an escort on the port quarter) does not keep the speed: a
// steady pull astern from off the centreline would yaw the ship, and the lateral pull that
// cancels it would set the ship sideways (no actuator forward to hold the bow). It shares
// the yaw work (order_tugs) with quarter_tug_standby false, or stands by (the default).
bool holds_back(const Tug& t) {
  return on_towline(t.attachment) && std::abs(t.attach_b.y()) < kOnCentreline;
}

double telegraph_rps_at(const Vessel& v, int step) {
  return v.engine.telegraph_rps[static_cast<std::size_t>(std::clamp(step, 0, kTelegraphSteps - 1))];
}

int direction_of(int step) {
  const int stop = telegraph_index(Telegraph::kStop);
  return step > stop ? 1 : (step < stop ? -1 : 0);
}

// What the mooring master knows of the ship now: its actuators at the present inflow.
struct Bridge {
  const Vessel* v;
  double u_p, locked;
  double x_prop(double n) const {
    return propeller_surge_force(v->propeller, propeller_thrust(v->propeller, v->rho, u_p, n));
  }
  // surge force of the engine at a telegraph step, over the locked propeller's drag that
  // the idle loads already hold [N]
  double engine_x(int step) const { return x_prop(telegraph_rps_at(*v, step)) - locked; }
};

// What the tugs' orders leave to the rudder and the engine.
struct TugShare {
  double delivered_n = 0.0;     // yaw moment the tugs deliver now (what the rudder need not give) [N m]
  double lateral_astern = 0.0;  // pull astern their lateral orders need within the towlines' sector [N]
};

// The tugs' share: surge pull of the stern tugs and the slow yaw moment, as orders.
TugShare order_tugs(const AutopilotParams& p, const AutopilotInput& in, const Bridge& b, double speed_water,
                    double surge_demand, AutopilotState& s) {
  const int n = in.tugs_fast ? std::min(in.n_tugs, kMaxTugs) : 0;
  const auto usable = [&](int i) {
    return !in.tug_states || !in.tug_states[i].failed;
  };
  // pull astern the stern tugs must give with the engine at its present step
  double aft_bp = 0.0;
  for (int i = 0; i < n; ++i) {
    if (usable(i) && holds_back(in.tugs[i])) aft_bp += in.tugs[i].bollard_pull;
  }
  // on the approach and held on the hawser the yaw moment is shared by every tug on a line
  // (item 4); with quarter_tug_standby, and backing away (a departure, u_ref < 0: the stern
  // tug pulls the ship astern, and a second tug sharing was not measured there), a tug on a
  // quarter line stands by instead, and takes it over when the holding-back tugs fail (or
  // when there are none)
  const bool approach = !in.holding && in.speed_ref >= 0.0;
  const bool quarter_shares = in.speed_ref >= 0.0 && !p.quarter_tug_standby;
  const auto steers = [&](const Tug& t) {
    return t.attachment != TugAttachment::kAlongside &&
           (quarter_shares || aft_bp <= 0.0 || holds_back(t) || !on_towline(t.attachment));
  };
  double lateral_weight = 0.0;
  for (int i = 0; i < n; ++i) {
    if (usable(i) && steers(in.tugs[i])) lateral_weight += in.tugs[i].bollard_pull * std::abs(in.tugs[i].attach_b.x());
  }
  // the tug follows the LQ's surge demand as it is (it is the speed loop's actuator); the
  // engine decisions use the filtered one (engine_want). A quarter tug's pull astern (the
  // price of its lateral pull within its sector) is speed the stern tugs need not take off:
  // what it delivers now is counted, as the rudder counts what the tugs deliver
  double quarter_astern = 0.0;
  for (int i = 0; i < n; ++i) {
    const Tug& t = in.tugs[i];
    if (!usable(i) || !in.tug_states || holds_back(t) || !on_towline(t.attachment) || !steers(t)) continue;
    if (in.tug_states[i].reposition_left <= 0.0) quarter_astern += std::max(-tug_force_b(t, in.tug_states[i]).x(), 0.0);
  }
  const double pull_needed = b.engine_x(s.telegraph) - surge_demand - quarter_astern;
  TugShare out;
  double& delivered_n = out.delivered_n;
  for (int i = 0; i < n; ++i) {
    const Tug& t = in.tugs[i];
    const auto k = static_cast<std::size_t>(i);
    if (!usable(i)) continue;
    if (in.tug_states && in.tug_states[i].reposition_left <= 0.0) delivered_n += tug_force_b(t, in.tug_states[i]).z();
    double fx = 0.0, fy = 0.0;
    const double holdback =
        holds_back(t) ? std::min(in.holding ? p.hold_tug_holdback : p.stern_tug_holdback, t.bollard_pull) : 0.0;
    if (on_towline(t.attachment)) {
      // held on the hawser the stern tug gives a steady pull that keeps the hawser taut;
      // the engine (astern) is then the only surge control
      const double share = aft_bp > 0.0 && holds_back(t) ? t.bollard_pull / aft_bp : 0.0;
      // within its band: the engine is eased (engine_want) rather than the tug driven to its limit
      const double top = std::max(holdback, p.stern_tug_max_fraction * t.bollard_pull);
      // during a kick ahead for speed the tug keeps its pull: the kick's impulse is the point
      const double kick_pull = s.tug[k].force * std::cos(s.tug[k].direction - in.heading_off_track);
      if (in.holding) fx = -holdback;
      else if (in.time < s.kick_until - kClock && !s.kick_for_heading) fx = std::min(kick_pull, -holdback);
      else fx = -std::clamp(pull_needed * share, holdback, top);
    }
    // the slow yaw moment, shared by bollard pull times lever: N = x_a Y - y_a X
    double yaw_share = 0.0;
    const bool shares_yaw = steers(t) && lateral_weight > 0.0 && t.attach_b.x() != 0.0;
    if (shares_yaw) {
      yaw_share = s.yaw_demand * t.bollard_pull * std::abs(t.attach_b.x()) / lateral_weight;
      fy = (yaw_share + t.attach_b.y() * fx) / t.attach_b.x();
    } else if (t.attachment == TugAttachment::kAlongside && t.attach_b.x() != 0.0) {
      fy = s.yaw_demand / t.attach_b.x();
      fy = t.attach_b.y() >= 0.0 ? std::min(fy, 0.0) : std::max(fy, 0.0);  // it only pushes
    }
    if (on_towline(t.attachment)) {
      // within the towline's sector about dead astern: more pull astern for more lateral
      const double max_angle = in.holding ? p.hold_tug_max_angle : p.stern_tug_max_angle;
      const double tan_max = std::tan(max_angle);
      if (std::abs(fy) > tan_max * -fx) {
        fx = -std::min(std::abs(fy) / tan_max, t.bollard_pull);
        // off the centreline that pull astern yaws the ship too (-y_a X): the lateral pull
        // is set again for it, once (what is left is (y_a / (x_a tan_max))^2 of its yaw share:
        // under 1 % for the ASD on the port quarter, -24 m / -150 m)
        if (shares_yaw && t.attach_b.y() != 0.0) {
          fy = (yaw_share + t.attach_b.y() * fx) / t.attach_b.x();
          if (std::abs(fy) > tan_max * -fx) fx = -std::min(std::abs(fy) / tan_max, t.bollard_pull);
        }
      }
      fy = std::clamp(fy, tan_max * fx, -tan_max * fx);
      // the pull astern this lateral pull needs whatever the speed asks of the tug: on the
      // approach a brake the engine trim covers (engine_want); backing away (a departure)
      // that pull is the way the ship is going, and held on the hawser the tug's pull is
      // fixed, so neither counts it
      if (approach) out.lateral_astern += std::min(std::abs(fy) / tan_max, t.bollard_pull);
    }
    if (t.attachment == TugAttachment::kBow) fx = std::max(fx, 0.0);
    // a towline tug's order is a bearing from the track (it stays put while the ship yaws);
    // the forces above are in b
    const double to_order = on_towline(t.attachment) ? in.heading_off_track : 0.0;
    const TugOrder& now = s.tug[k];
    double direction = fx == 0.0 && fy == 0.0 ? now.direction : wrap_pi(std::atan2(fy, fx) + to_order);
    direction = hysteretic_angle(direction, now.direction, p.tug_direction_step, p.tug_direction_dead_band);
    if (on_towline(t.attachment)) {
      // no trip round the stern for a small lateral pull: the tug is kept on the side it
      // is on now (its delivered direction, or the ordered one when it is still
      // repositioning), at most dead astern of the ship, and never ordered so near the
      // other side that the ship's yaw under an order fixed to the track would carry the
      // line across (the tug's repositioning rule, tug.hpp, counts sides in the ship's frame)
      const double on = in.tug_states && in.tug_states[i].reposition_left <= 0.0
                            ? in.tug_states[i].direction
                            : wrap_pi(now.direction - to_order);
      const double body = wrap_pi(direction - to_order);
      const int side = tug_side(on), want = tug_side(body);
      const bool across = side != 0 && want != 0 && want != side;
      const bool strong = !in.holding && std::abs(fy) >= p.tug_side_change_fraction * t.bollard_pull;
      if (!(across && strong)) s.side_change_since[k] = in.time;
      const bool goes_round = across && strong && lasted(in.time, s.side_change_since[k], p.side_change_dwell);
      // the angle off the ship's dead astern towards the tug's own side
      const auto off = [&](double bearing_b) { return side * wrap_pi(kPi - bearing_b); };
      const double limit = -(kTugSideDeadBand - kTugSideMargin);
      if (side != 0 && !goes_round && off(body) < limit) {
        const double was = off(wrap_pi(now.direction - to_order));
        direction = was >= limit && was <= -limit ? now.direction : wrap_pi(kPi + to_order);
      }
    }
    // the force that gives the pull astern along that direction (or the lateral pull)
    const double c = std::cos(direction - to_order);
    double force = std::abs(c) > 0.2 ? fx / c : std::hypot(fx, fy);
    if (t.attachment == TugAttachment::kAlongside) force = std::abs(fy);
    force = std::clamp(force, 0.0, tug_available_force(t, direction - to_order, speed_water, in.env.hs));
    force = hysteretic(force, now.force, p.tug_force_step * t.bollard_pull, p.order_dead_band);
    if (force == 0.0) direction = now.direction;  // an idle tug keeps its station
    // the take-back rule: within its dwell a force (or a bearing) moves on only the way it went
    const double force_way = force > now.force ? 1.0 : (force < now.force ? -1.0 : 0.0);
    const double turn = wrap_pi(direction - now.direction);
    const double turn_way = turn > 0.0 ? 1.0 : (turn < 0.0 ? -1.0 : 0.0);
    // (a trim taken back: at most take_back_steps; a larger change of mind is an order, not a trim)
    const double force_back = p.take_back_steps * p.tug_force_step * t.bollard_pull;
    const double turn_back = p.take_back_steps * p.tug_direction_step;
    if (force_way * s.tug_force_way[k] < 0.0 && in.time - s.tug_force_moved[k] <= p.take_back_dwell + kClock &&
        std::abs(force - now.force) <= force_back + 1e-9) {
      force = now.force;
    }
    if (turn_way * s.tug_turn_way[k] < 0.0 && in.time - s.tug_turn_moved[k] <= p.take_back_dwell + kClock &&
        std::abs(turn) <= turn_back + 1e-9) {
      direction = now.direction;
    }
    if (lasted(in.time, s.last_tug[k], p.tug_interval) && (force != now.force || direction != now.direction)) {
      if (force != now.force) {
        s.tug_force_way[k] = force_way;
        s.tug_force_moved[k] = in.time;
      }
      if (direction != now.direction) {
        s.tug_turn_way[k] = turn_way;
        s.tug_turn_moved[k] = in.time;
      }
      s.tug[k] = {force, direction};
      s.last_tug[k] = in.time;
    }
  }
  return out;
}

}  // namespace

bool design_autopilot(const Vessel& v, const AutopilotParams& p, AutopilotDesign& d) {
  const LinearModel m = linearise(v, p.design_speed);
  const std::optional<LqDesign> lq = design_lq(m, p.max_error, p.max_force);
  if (!lq) return false;
  d.K = lq->K;
  d.D = m.damping;
  d.riccati_residual = lq->residual;
  return true;
}

double rps_for_surge_force(const Vessel& v, double u_p, double x_force) noexcept {
  double lo = telegraph_rps(v.engine, Telegraph::kFullAstern);
  double hi = telegraph_rps(v.engine, Telegraph::kFullAhead);
  const auto x_of = [&](double n) {
    return propeller_surge_force(v.propeller, propeller_thrust(v.propeller, v.rho, u_p, n));
  };
  if (x_force <= x_of(lo)) return lo;
  if (x_force >= x_of(hi)) return hi;
  for (int i = 0; i < 30; ++i) {  // 2^-30 of the rpm range: far below a telegraph step
    const double mid = 0.5 * (lo + hi);
    (x_of(mid) < x_force ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

namespace {

// The speed error that justifies more engine ahead, or a reversal [m/s]: the Bryson
// maximum, and never more than half the speed asked for (at a creep a smaller error is a
// large one).
double speed_gate(const AutopilotParams& p, const AutopilotInput& in) {
  return std::min(p.max_error[3], 0.5 * std::abs(in.speed_ref));
}

// A step that reverses the shaft is only ordered when the speed is really wrong: the
// speed error beyond its Bryson maximum, the way it has to go.
bool needless_reversal(const AutopilotParams& p, const AutopilotInput& in, const AutopilotState& s, int dir) {
  const int next = direction_of(s.telegraph + dir);
  if (next == 0 || s.last_direction == 0 || next == s.last_direction) return false;
  return -dir * in.error[3] < speed_gate(p, in);
}

// The pull astern the working stern tugs give between them on the approach: their hold-back
// and the top of the band within which they keep the speed [N].
struct Band {
  double lo, hi;
};
Band stern_tug_band(const AutopilotParams& p, const AutopilotInput& in) {
  const int n = in.tugs_fast ? std::min(in.n_tugs, kMaxTugs) : 0;
  Band b{0.0, 0.0};
  for (int i = 0; i < n; ++i) {
    const Tug& t = in.tugs[i];
    if (!holds_back(t) || (in.tug_states && in.tug_states[i].failed)) continue;
    b.lo += std::min(p.stern_tug_holdback, t.bollard_pull);
    b.hi += p.stern_tug_max_fraction * t.bollard_pull;
  }
  return b;
}

// The engine as the trim: the telegraph step wanted now, one step from the present (or 0).
// lateral_astern: the pull astern the tugs' lateral orders need (order_tugs) [N].
int engine_want(const AutopilotParams& p, const AutopilotInput& in, const Bridge& b, const AutopilotState& s,
                double lateral_astern) {
  const int stop = telegraph_index(Telegraph::kStop);
  if (in.holding) {
    // held on the hawser: stop, and astern only while the tanker closes the facility
    // (overriding the hawser); the stern tug's steady pull keeps the line taut
    if (s.telegraph > stop) return -1;
    const bool closing = in.error[3] > p.hold_closing_speed;
    if (closing) return s.telegraph == stop ? -1 : 0;
    return s.telegraph < stop && in.error[3] <= 0.0 ? 1 : 0;
  }
  const int up = s.telegraph < kTelegraphSteps - 1 ? 1 : 0;
  const int down = s.telegraph > 0 ? -1 : 0;
  const Band tug_band = stern_tug_band(p, in);
  const double lo0 = tug_band.lo, hi0 = tug_band.hi;
  // the tugs' lateral work costs pull astern within their towlines' sector (item 4): the
  // engine covers it, the band laid above that pull with its own width so that the trim
  // does not hunt as the lateral work comes and goes
  const double lo = std::max(lo0, lateral_astern);
  const double hi = hi0 > lo0 ? std::max(hi0, lateral_astern + (hi0 - lo0)) : hi0;
  if (hi0 > lo0) {
    // the stern tug keeps the speed: the engine moves only when its pull leaves the band,
    // and only to a step that brings it nearer the band
    const auto miss = [&](int step) {
      const double pull = b.engine_x(step) - s.surge_demand;
      return pull < lo ? lo - pull : (pull > hi ? pull - hi : 0.0);
    };
    const double now = miss(s.telegraph);
    if (now == 0.0) return 0;
    const double pull = b.engine_x(s.telegraph) - s.surge_demand;
    const int dir = pull < lo ? up : down;
    // more ahead only when the ship is really too slow: even dead slow ahead outpulls the
    // tug's band, and a VLCC slows by itself and the tug's hold-back along the profile (the
    // tugs' lateral work is no such slowing: it is a brake the master knows of)
    if (dir > 0 && direction_of(s.telegraph + dir) > 0 && pull < lo0 && -in.error[3] < speed_gate(p, in)) return 0;
    // nor to a step ahead that outpulls the band so far that before the order can be
    // taken back (engine_interval) the ship gathers more way than the error that justified
    // it (dead slow ahead against a tug at its top): that is the kick ahead's work, for a
    // measured time
    if (dir > 0 && direction_of(s.telegraph + dir) > 0) {
      const double excess = b.engine_x(s.telegraph + dir) - s.surge_demand - hi;
      if (excess / b.v->mass_matrix(0, 0) * p.engine_interval > speed_gate(p, in)) return 0;
    }
    return dir != 0 && miss(s.telegraph + dir) < now && !needless_reversal(p, in, s, dir) ? dir : 0;
  }
  // no stern tug: the engine alone, with a dead band about its present step
  const double n_want = rps_for_surge_force(*b.v, b.u_p, s.surge_demand + b.locked);
  const double n_now = telegraph_rps_at(*b.v, s.telegraph);
  const double band = 0.5 + p.order_dead_band;
  if (up && n_want > n_now + band * (telegraph_rps_at(*b.v, s.telegraph + 1) - n_now)) {
    return needless_reversal(p, in, s, up) ? 0 : up;
  }
  if (down && n_want < n_now - band * (n_now - telegraph_rps_at(*b.v, s.telegraph - 1))) {
    return needless_reversal(p, in, s, down) ? 0 : down;
  }
  return 0;
}

// The kick ahead for speed (autopilot.hpp, item 4): its duration [s], or 0 for none now.
double speed_kick(const AutopilotParams& p, const AutopilotInput& in, const Bridge& b, const AutopilotState& s) {
  const int stop = telegraph_index(Telegraph::kStop);
  if (in.holding || p.kick_step <= 0 || s.telegraph != stop || !lasted(in.time, s.last_speed_kick, p.speed_kick_interval) ||
      !lasted(in.time, s.last_engine, p.engine_interval) || -in.error[3] < speed_gate(p, in)) {
    return 0.0;
  }
  const auto [lo, hi] = stern_tug_band(p, in);
  // only with the tug already down to its hold-back, and dead slow ahead beyond its band
  const double x_dsa = b.engine_x(stop + 1);
  if (hi <= lo || b.engine_x(stop) - s.surge_demand > lo || x_dsa - s.surge_demand <= hi) return 0.0;
  // the tug keeps its hold-back through the kick (order_tugs); the shaft runs up to dead
  // slow ahead at the engine's rate and down again after, the thrust ~ n^2: each ramp gives
  // a third of the full thrust's impulse over its time, so the kick is a third of a ramp longer
  const double momentum = b.v->mass_matrix(0, 0) * -in.error[3];
  const double ramp = b.v->engine.rate > 0.0 ? telegraph_rps_at(*b.v, stop + 1) / b.v->engine.rate : 0.0;
  return std::clamp(momentum / (x_dsa - lo) + ramp / 3.0, p.kick_duration, p.speed_kick_max);
}

}  // namespace

void decide(const AutopilotParams& p, const AutopilotDesign& d, const AutopilotInput& in,
            AutopilotState& s) noexcept {
  if (!lasted(in.time, s.last_control, p.control_interval)) return;
  const double dt = s.filters_started ? in.time - s.last_control : 0.0;
  s.last_control = in.time;
  const Vessel& v = *in.vessel;
  const State& x = in.x;

  // LQ demand, then the internal model: cancel what the ship feels now, add the design damping
  // the relative flow the hull sees now, and the loads with the actuators idle at that flow
  const double c = std::cos(x[kPsi]), sn = std::sin(x[kPsi]);
  const RelativeFlow flow = water_flow(x, in.env, c, sn);
  const Loads idle = compute_loads(v, x, {0.0, 0.0}, in.env, c, sn, flow);
  const Eigen::Vector3d nu_r(flow.u, flow.v, flow.r);
  // the drift allowance (item 6), learnt from the cross-track offset
  Eigen::Matrix<double, 6, 1> e = in.error;
  if (p.drift_time > 0.0 && !in.holding && in.speed_ref >= p.drift_min_speed &&
      std::abs(wrap_pi(e[2] - s.drift_allowance)) < p.drift_max) {
    const double rate = -e[1] / (p.drift_time * p.drift_time * in.speed_ref);
    // within drift_max, and the whole allowance (the current's crab and this) within kMaxCrab
    const double crab = in.heading_off_track - in.error[2];
    s.drift_allowance = std::clamp(s.drift_allowance + rate * dt, std::max(-p.drift_max, -kMaxCrab - crab),
                                   std::min(p.drift_max, kMaxCrab - crab));
  }
  e[2] = wrap_pi(e[2] - s.drift_allowance);
  const Eigen::Vector3d feedback = -d.K * e, idle_load = idle.total(), damping = d.D * nu_r;
  Eigen::Vector3d tau = feedback - idle_load - damping;
  if (!s.filters_started) {
    s.surge_demand = tau.x();
    s.yaw_demand = 0.0;
    s.filters_started = true;
  }
  s.surge_demand += (tau.x() - s.surge_demand) * std::min(1.0, dt / p.surge_filter_time);

  const double n_now = telegraph_rps_at(v, s.telegraph);
  const double u_p = propeller_inflow(v.propeller, v.length, flow);
  Bridge b{&v, u_p, 0.0};
  b.locked = b.x_prop(0.0);

  // the rudder's yaw moment capacity at today's inflow
  double delta = 0.0, lever = 0.0, fn_max = 0.0, q_rudder = 0.0, inflow_angle = 0.0;
  if (v.family == HullFamily::kMmg) {
    const Rudder& rd = v.rudder;
    const double thrust = propeller_thrust(v.propeller, v.rho, u_p, n_now);
    const Eigen::Vector2d inflow = rudder_inflow(rd, v.propeller, v.rho, v.length, flow, u_p, thrust);
    q_rudder = 0.5 * v.rho * rd.area * inflow.squaredNorm() * rd.f_alpha;
    // the inflow angle is undefined at rest: faded out below rudder_min_inflow
    inflow_angle = std::atan2(inflow.y(), inflow.x()) * std::min(1.0, inflow.norm() / p.rudder_min_inflow);
    lever = -(rd.x_R_prime + rd.a_H * rd.x_H_prime) * v.length;  // N per unit normal force
    fn_max = q_rudder * std::sin(rd.max_angle);
  }
  const bool useful = std::abs(lever) * fn_max >= p.rudder_min_moment_fraction * p.max_force.z();
  // with no rudder inflow the tugs alone steer, with their order interval and hysteresis
  // for a lag the gain's design does not know: the heading loop is slowed (item 7)
  if (!useful) tau.z() = p.tug_only_gain * feedback.z() - idle_load.z() - damping.z();

  // tugs: the speed by the stern tug's pull; the slow part of the yaw moment, or all of it
  // when the rudder has no inflow to steer with (a filtered demand on the only actuator
  // would make the heading loop oscillate)
  s.yaw_demand = useful ? s.yaw_demand + (tau.z() - s.yaw_demand) * std::min(1.0, dt / p.tug_yaw_filter_time)
                        : tau.z();
  // the tugs are not asked for a lateral pull for every small yaw correction: a dead zone
  // (the rudder, or the ship's own yaw damping, deals with those)
  const double dead_zone = p.tug_yaw_dead_zone * p.max_force.z();
  const double slow = s.yaw_demand;
  s.yaw_demand = std::copysign(std::max(std::abs(slow) - dead_zone, 0.0), slow);
  const TugShare tug_share = order_tugs(p, in, b, flow.U, tau.x(), s);
  const double tugs_n = tug_share.delivered_n;
  s.yaw_demand = slow;

  // rudder: the rest of the yaw moment, within what its inflow gives now
  const double n_wanted = tau.z() - tugs_n;
  if (useful) {
    const double fn = std::clamp(n_wanted / lever, -fn_max, fn_max);
    delta = std::clamp(std::asin(std::clamp(fn / q_rudder, -1.0, 1.0)) + inflow_angle, -v.rudder.max_angle,
                       v.rudder.max_angle);
  }
  const int stop = telegraph_index(Telegraph::kStop);
  const bool kicking = in.time < s.kick_until - kClock;
  // the kick ahead: the heading is going and neither the rudder (no wash) nor the tugs
  // hold it: rudder hard over, a short burst ahead, then back to the step before
  if (!kicking && !in.holding && p.kick_step > 0 && lasted(in.time, s.last_kick, p.kick_interval) &&
      s.telegraph <= stop && !useful && std::abs(e[2]) > p.kick_heading_error &&
      e[2] * e[5] >= 0.0 && v.family == HullFamily::kMmg) {
    s.kick_return = s.telegraph;
    s.telegraph = std::min(stop + p.kick_step, kTelegraphSteps - 1);
    s.kick_until = in.time + p.kick_duration;
    s.last_kick = s.last_engine = in.time;
    s.last_rudder = -1e9;
    s.kick_for_heading = true;
  }
  if (in.time < s.kick_until - kClock && s.kick_for_heading) {
    delta = std::copysign(v.rudder.max_angle, -e[2] * (lever > 0.0 ? 1.0 : -1.0));
  }
  delta = hysteretic(delta, s.rudder, p.rudder_step, p.rudder_dead_band);
  if (lasted(in.time, s.last_rudder, p.rudder_interval) && delta != s.rudder) {
    s.rudder = delta;
    s.last_rudder = in.time;
  }
  if (kicking) {
    if (in.time + p.control_interval >= s.kick_until - kClock) {  // the kick ends: back to the step before
      s.telegraph = s.kick_return;
      s.last_engine = in.time;
      s.engine_want = 0;
    }
    return;
  }

  // engine: a kick ahead for speed, or the trim moved one step when the want has lasted its dwell
  const double kick = speed_kick(p, in, b, s);
  if (kick > 0.0) {
    s.kick_return = s.telegraph;
    s.telegraph = stop + 1;
    s.kick_until = in.time + kick;
    s.last_speed_kick = s.last_engine = in.time;
    s.kick_for_heading = false;
    s.engine_want = 0;
    return;
  }
  const int want = engine_want(p, in, b, s, tug_share.lateral_astern);
  if (want != s.engine_want) {
    s.engine_want = want;
    s.engine_want_since = in.time;
  }
  if (want == 0) return;
  const int next = s.telegraph + want;
  const bool reversal = direction_of(next) != 0 && s.last_direction != 0 && direction_of(next) != s.last_direction;
  // held on the hawser a stop is given at once (nothing to wait for: it only ends a push)
  const bool forced = in.holding && direction_of(next) == 0;
  const double dwell = forced ? 0.0 : (reversal ? p.reversal_dwell : p.engine_dwell);
  if (lasted(in.time, s.engine_want_since, dwell) && (forced || lasted(in.time, s.last_engine, p.engine_interval))) {
    s.telegraph = next;
    s.last_engine = in.time;
    s.engine_want = 0;
    if (direction_of(next) != 0) s.last_direction = direction_of(next);
  }
}

}  // namespace offrisk::engine
