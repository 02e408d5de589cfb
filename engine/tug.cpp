// Tug capability diagram, force build-up, repositioning and failure (engine/tug.hpp).
#include "engine/tug.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>

#include "engine/geometry.hpp"

namespace offrisk::engine {
namespace {

constexpr std::size_t kScanNodes = 16;  // axes up to this many nodes are scanned, longer ones bisected

/// Lower node index and weight t in [0, 1] of `at` on an increasing axis, ends held.
struct Bracket {
  std::size_t lo;
  double t;
};
Bracket bracket(const std::vector<double>& axis, double at) noexcept {
  const std::size_t n = axis.size();
  // NaN (a diverging ship) is taken as the first node: never an index past the table
  if (n < 2 || !(at > axis.front())) return {0, 0.0};
  if (at >= axis.back()) return {n - 2, 1.0};
  // the first node above `at`, upper_bound's: a diagram's axes have a handful of nodes, for
  // which a forward scan is cheaper than bisection (it stops before the last node, which
  // is above `at`)
  std::size_t hi = 1;
  if (n <= kScanNodes) {
    while (!(at < axis[hi])) ++hi;
  } else {
    hi = static_cast<std::size_t>(std::upper_bound(axis.begin(), axis.end(), at) - axis.begin());
  }
  const std::size_t lo = hi - 1;
  return {lo, (at - axis[lo]) / (axis[hi] - axis[lo])};
}

bool increasing_finite(const std::vector<double>& axis) noexcept {
  if (axis.empty()) return false;
  for (std::size_t i = 0; i < axis.size(); ++i) {
    if (!std::isfinite(axis[i])) return false;
    if (i > 0 && !(axis[i] > axis[i - 1])) return false;
  }
  return true;
}

/// F after time t [s] of dF/dt = clamp((target − F)/T, −R, R), solved exactly: a ramp at
/// the rate limit while |target − F| > R T, then the exponential approach.
double lagged(double force, double target, double time_constant, double rate, double t) noexcept {
  double gap = std::abs(target - force);
  if (gap == 0.0) return force;
  const double sign = target > force ? 1.0 : -1.0;
  if (!(time_constant > 0.0)) return force + sign * std::min(gap, rate * t);  // rate limit only
  const double ramp_gap = rate * time_constant;  // below this gap the lag, not the rate, binds
  if (gap > ramp_gap) {
    const double ramp_time = (gap - ramp_gap) / rate;
    if (t <= ramp_time) return force + sign * rate * t;
    gap = ramp_gap;
    t -= ramp_time;
  }
  return target - sign * gap * std::exp(-t / time_constant);
}

}  // namespace

double TugCapability::operator()(double speed_through_water, double direction_b,
                                 double hs_m) const noexcept {
  const Bracket bs = bracket(speed, std::abs(speed_through_water));
  const Bracket bd = bracket(direction, std::abs(wrap_pi(direction_b)));
  const Bracket bh = bracket(hs, hs_m);
  const std::size_t nd = direction.size();
  const std::size_t nh = hs.size();
  // step to the upper node of each axis; 0 on a one-node axis (its weight is 0 there)
  const std::size_t ds = speed.size() > 1 ? 1 : 0;
  const std::size_t dd = nd > 1 ? 1 : 0;
  const std::size_t dh = nh > 1 ? 1 : 0;

  // trilinear: interpolate in hs on the four (speed, direction) edges, then direction, then speed
  double edge[2][2];
  for (std::size_t i = 0; i < 2; ++i) {
    for (std::size_t j = 0; j < 2; ++j) {
      const std::size_t base = ((bs.lo + i * ds) * nd + (bd.lo + j * dd)) * nh + bh.lo;
      edge[i][j] = fraction[base] + bh.t * (fraction[base + dh] - fraction[base]);
    }
  }
  const double at_lo_speed = edge[0][0] + bd.t * (edge[0][1] - edge[0][0]);
  const double at_hi_speed = edge[1][0] + bd.t * (edge[1][1] - edge[1][0]);
  return at_lo_speed + bs.t * (at_hi_speed - at_lo_speed);
}

bool TugCapability::valid() const noexcept {
  if (!increasing_finite(speed) || !increasing_finite(direction) || !increasing_finite(hs)) return false;
  if (speed.front() < 0.0 || hs.front() < 0.0) return false;
  if (direction.front() < 0.0 || direction.back() > kPi + 1e-12) return false;
  if (fraction.size() != speed.size() * direction.size() * hs.size()) return false;
  return std::all_of(fraction.begin(), fraction.end(),
                     [](double f) { return std::isfinite(f) && f >= 0.0; });
}

int tug_side(double direction_b) noexcept {
  const double a = wrap_pi(direction_b);
  if (std::abs(a) <= kTugSideDeadBand || std::abs(a) >= kPi - kTugSideDeadBand) return 0;
  return a > 0.0 ? 1 : -1;
}

double tug_available_force(const Tug& tug, double direction_b, double speed_through_water,
                           double hs) noexcept {
  return tug.bollard_pull * tug.capability(speed_through_water, direction_b, hs);
}

TugState advance_tug(const Tug& tug, const TugState& s, const TugOrder& o,
                     double speed_through_water, double hs, double dt) noexcept {
  TugState next = s;
  next.direction = wrap_pi(s.direction);

  // a failed tug gives nothing, for ever
  if (s.failed) {
    next.force = 0.0;
    next.reposition_left = 0.0;
    return next;
  }

  // the winch, and the towline's length on the swing and the run round
  const bool towline = tug.towline_length > 0.0 && next.towline > 0.0;
  if (towline && o.winch != 0)
    next.towline = std::clamp(next.towline + (o.winch > 0 ? dt : -dt) * tug.winch_speed, tug.towline_min,
                              tug.towline_max);
  const bool off_reference = towline && next.towline != tug.towline_length;
  const double turn_rate = off_reference ? tug.turn_rate * tug.towline_length / next.towline : tug.turn_rate;
  const double reposition_time =
      off_reference ? tug.reposition_time * next.towline / tug.towline_length : tug.reposition_time;

  // an order of no force leaves the tug where it is; otherwise it heads for the ordered direction
  const double ordered_force = std::max(o.force, 0.0);
  const bool wants_force = ordered_force > 0.0;
  const double ordered_direction = wants_force ? wrap_pi(o.direction) : next.direction;

  // an order to the other side (or from push to pull) starts a repositioning
  if (wants_force && next.reposition_left <= 0.0 &&
      tug_side(next.direction) * tug_side(ordered_direction) < 0) {
    next.reposition_left = reposition_time;
  }

  // repositioning: no force; the tug arrives at the latest ordered direction
  double t = dt;  // time of the step left for turning and building up force [s]
  if (next.reposition_left > 0.0) {
    next.force = 0.0;
    next.direction = ordered_direction;
    if (next.reposition_left >= t) {
      next.reposition_left -= t;
      return next;
    }
    t -= next.reposition_left;
    next.reposition_left = 0.0;
  }

  // the line swings towards the ordered direction the short way, at the turn rate
  const double turn = wrap_pi(ordered_direction - next.direction);
  const double max_turn = turn_rate * t;
  next.direction = wrap_pi(next.direction + std::clamp(turn, -max_turn, max_turn));

  // force: lag and rate limit towards min(order, available), and never above available
  const double available = tug_available_force(tug, next.direction, speed_through_water, hs);
  const double target = std::min(ordered_force, available);
  next.force = lagged(next.force, target, tug.time_constant, tug.rate, t);
  next.force = std::clamp(next.force, 0.0, available);
  return next;
}

void fail_tug(TugState& s) noexcept {
  s.failed = true;
  s.force = 0.0;
  s.reposition_left = 0.0;
}

Eigen::Vector3d tug_force_b(const Tug& tug, const TugState& s) noexcept {
  const double f = s.failed ? 0.0 : s.force;
  const double fx = f * std::cos(s.direction);
  const double fy = f * std::sin(s.direction);
  return {fx, fy, tug.attach_b.x() * fy - tug.attach_b.y() * fx};
}

}  // namespace offrisk::engine
