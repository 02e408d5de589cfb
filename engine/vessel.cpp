// Vessel loads, equations of motion and the fixed-step integrator; see vessel.hpp.
#include "engine/vessel.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "engine/embedded_rk.hpp"
#include "engine/rk4.hpp"
#include "engine/units.hpp"

namespace offrisk::engine {
namespace {

// wraps an angle to [-pi, pi); floor is several times cheaper than std::remainder
double wrap_pi(double a) noexcept {
  return a - 2.0 * kPi * std::floor((a + kPi) / (2.0 * kPi));
}

}  // namespace

void finalize_vessel(Vessel& v) {
  HullScale& s = v.scale;
  s.rho = v.rho;
  s.length = v.length;
  s.draught = v.draught;
  s.trim = v.trim;
  const double L = v.length;
  if (v.family == HullFamily::kMmg) {
    // Yasukawa & Yoshimura (2015) eq. (4): M at midship, CG at x_G
    const double q = 0.5 * v.rho * L * L * v.draught;
    s.mass = v.rho * v.displacement;
    s.x_g = v.x_g;
    s.m_x = v.mx_prime * q;
    s.m_y = v.my_prime * q;
    const double J_z = v.jz_prime * q * L * L;
    const double I_zG = s.mass * v.yaw_gyradius * v.yaw_gyradius;
    v.mass_matrix << s.mass + s.m_x, 0.0, 0.0,
                     0.0, s.mass + s.m_y, s.x_g * s.mass,
                     0.0, s.x_g * s.mass, I_zG + s.x_g * s.x_g * s.mass + J_z;
  } else {
    // Fossen/MSS mariner.m: m11 = m' - X'_udot, m22 = m' - Y'_vdot, m23 = m'x'_G - Y'_rdot,
    // m32 = m'x'_G - N'_vdot, m33 = I'_z - N'_rdot, in the prime system
    const AbkowitzInertia& a = v.abkowitz_inertia;
    const double q = 0.5 * v.rho * L * L * L;
    s.mass = a.m * q;
    s.x_g = a.xG * L;
    s.m_x = -a.Xudot * q;
    s.m_y = -a.Yvdot * q;
    v.mass_matrix << (a.m - a.Xudot) * q, 0.0, 0.0,
                     0.0, (a.m - a.Yvdot) * q, (a.m * a.xG - a.Yrdot) * q * L,
                     0.0, (a.m * a.xG - a.Nvdot) * q * L, (a.Iz - a.Nrdot) * q * L * L;
  }
  v.mass_inverse = v.mass_matrix.inverse();
}

namespace {

// sin and cos of the rudder angle last asked for: an integrator's stages within one step
// share the angle (the midpoint stages always, all of them while the rudder rests), and
// libm gives the same bits for the same angle every time
class RudderTrig {
 public:
  void at(double delta) noexcept {
    if (known_ && std::memcmp(&delta, &delta_, sizeof delta) == 0) return;
    delta_ = delta;
    sin_ = std::sin(delta);
    cos_ = std::cos(delta);
    known_ = true;
  }
  double sin() const noexcept { return sin_; }
  double cos() const noexcept { return cos_; }

 private:
  bool known_ = false;
  double delta_ = 0.0, sin_ = 0.0, cos_ = 0.0;
};

// the loads with cos and sin of the heading and the relative flow given, so that
// derivative() computes the trigonometry once and decide() not again; with `trig`, the
// rudder angle's sin and cos are taken from it
Loads loads_at(const Vessel& v, const State& x, double c, double s, const RelativeFlow* known_flow,
               const Actuation& a, const Environment& env, RudderTrig* trig = nullptr) noexcept {
  Loads f;
  const double u = x[kU], vv = x[kV], r = x[kR];
  // (formed here unless given: kept in registers, not passed through memory)
  const RelativeFlow flow = known_flow ? *known_flow : water_flow(x, env, c, s);
  const double ur = flow.u, vr = flow.v;

  // propeller first: the Abkowitz hull needs the thrust at its nominal rate
  const double u_p = propeller_inflow(v.propeller, v.length, flow);
  f.thrust = propeller_thrust(v.propeller, v.rho, u_p, a.rps);
  f.propeller.x() = propeller_surge_force(v.propeller, f.thrust);

  // hull: blend of the high-speed family into the all-angle low-speed model
  const double w = high_speed_weight(v.blend, v.length, flow);
  if (w < 1.0) f.hull = (1.0 - w) * crossflow_hull_force(v.crossflow, v.scale, ur, vr, r);
  if (w > 0.0) {
    Eigen::Vector3d high;
    if (v.family == HullFamily::kMmg) {
      high = mmg_hull_force(v.mmg, v.scale, ur, vr, r);
    } else {
      // the series already contains the propeller at n0: take it out, the propeller
      // model adds the thrust at the actual rate back (identical at n = n0)
      high = abkowitz_hull_force(v.abkowitz, v.scale, ur, vr, r, a.rudder);
      const double t0 = propeller_thrust(v.propeller, v.rho, u_p, v.abkowitz_inertia.nominal_rps);
      high.x() -= propeller_surge_force(v.propeller, t0);
    }
    f.hull += w * high;
  }

  // rudder (the Abkowitz series carries its own rudder terms)
  if (v.family == HullFamily::kMmg) {
    RudderTrig once;  // (no integrator's: this call's own)
    RudderTrig& t = trig ? *trig : once;
    t.at(a.rudder);
    f.rudder = rudder_force(v.rudder, v.propeller, v.rho, v.length, flow, u_p, f.thrust, a.rudder, t.sin(), t.cos());
  }

  // wind: air velocity relative to the ship's own velocity over ground, in b
  if (env.wind_speed > 0.0) {
    const double wn = -env.wind_speed * std::cos(env.wind_from);  // wind GOES TO the opposite way
    const double we = -env.wind_speed * std::sin(env.wind_from);
    const double u_aw = c * wn + s * we - u;
    const double v_aw = -s * wn + c * we - vv;
    const double gamma = std::atan2(-v_aw, -u_aw);  // apparent wind comes FROM, vs the bow
    f.wind = wind_force(v.wind, env.rho_air, v.length, gamma, speed_of(u_aw, v_aw));
  }

  // mean wave drift, from the relative direction the waves come from
  if (env.hs > 0.0) {
    f.waves = env.drift_factor * wave_drift_force(v.drift, v.rho, v.length, wrap_pi(env.waves_from - x[kPsi]), env.hs);
  }
  return f;
}

}  // namespace

RelativeFlow water_flow(const State& x, const Environment& env, double c, double s) noexcept {
  // velocity relative to the water, in b
  const double uc = c * env.current_n.x() + s * env.current_n.y();
  const double vc = -s * env.current_n.x() + c * env.current_n.y();
  return relative_flow(x[kU] - uc, x[kV] - vc, x[kR]);
}

Loads compute_loads(const Vessel& v, const State& x, const Actuation& a,
                    const Environment& env) noexcept {
  const double c = std::cos(x[kPsi]), s = std::sin(x[kPsi]);
  return loads_at(v, x, c, s, nullptr, a, env);
}

Loads compute_loads(const Vessel& v, const State& x, const Actuation& a, const Environment& env,
                    double c, double s, const RelativeFlow& flow) noexcept {
  return loads_at(v, x, c, s, &flow, a, env);
}

namespace {

State derivative_at(const Vessel& v, const State& x, const Actuation& a, const Environment& env,
                    const Eigen::Vector3d& tau_ext_b, RudderTrig* trig) noexcept {
  const double c = std::cos(x[kPsi]);
  const double s = std::sin(x[kPsi]);
  const Loads f = loads_at(v, x, c, s, nullptr, a, env, trig);
  const Eigen::Vector3d force = f.total() + tau_ext_b;
  const Eigen::Vector3d nu_r_dot = v.mass_inverse * force;

  const double vc_x = c * env.current_n.x() + s * env.current_n.y();
  const double vc_y = -s * env.current_n.x() + c * env.current_n.y();
  const double ac_x = c * env.current_rate_n.x() + s * env.current_rate_n.y();
  const double ac_y = -s * env.current_rate_n.x() + c * env.current_rate_n.y();

  State d;
  d[kX] = c * x[kU] - s * x[kV];
  d[kY] = s * x[kU] + c * x[kV];
  d[kPsi] = x[kR];
  d[kU] = nu_r_dot.x() + x[kR] * vc_y + ac_x;
  d[kV] = nu_r_dot.y() - x[kR] * vc_x + ac_y;
  d[kR] = nu_r_dot.z();
  return d;
}

}  // namespace

State derivative(const Vessel& v, const State& x, const Actuation& a, const Environment& env,
                 const Eigen::Vector3d& tau_ext_b) noexcept {
  return derivative_at(v, x, a, env, tau_ext_b, nullptr);
}

bool step(const Vessel& v, VesselState& s, const Orders& o, const Environment& env,
          const Eigen::Vector3d& tau_ext_b, double dt, const StateLoad& load) noexcept {
  // actuators move first, at their rate limits; inside the step they are linear in time
  const double delta0 = s.rudder;
  const double delta1 = advance_rudder(v.rudder, delta0, o.rudder, dt);
  const EngineState e1 = advance_engine(v.engine, s.engine, o.rps, dt);
  const double n0 = s.engine.n;
  const double n1 = e1.n;

  RudderTrig trig;
  const auto f = [&](double t, const State& x) {
    const double k = t / dt;
    const Actuation a{delta0 + k * (delta1 - delta0), n0 + k * (n1 - n0)};
    // (without a state load the same bits as before it existed: tau + 0 would turn -0 to +0)
    if (load) return derivative_at(v, x, a, env, Eigen::Vector3d(tau_ext_b + load.load_b(load.context, x)), &trig);
    return derivative_at(v, x, a, env, tau_ext_b, &trig);
  };
  State next = rk4_step(f, 0.0, s.x, dt);
  if (!next.allFinite()) return false;
  next[kPsi] = wrap_pi(next[kPsi]);
  s.x = next;
  s.rudder = delta1;
  s.engine = e1;
  s.time += dt;
  return true;
}

namespace {

// equal to the bit: -0 and +0 differ (atan2 tells them apart), a NaN is never reused
bool same_bits(double a, double b) noexcept { return std::memcmp(&a, &b, sizeof a) == 0 && a == a; }

template <class V>
bool same_bits(const V& a, const V& b) noexcept {
  for (Eigen::Index i = 0; i < a.size(); ++i)
    if (!same_bits(a[i], b[i])) return false;
  return true;
}

bool same_bits(const Environment& a, const Environment& b) noexcept {
  return same_bits(a.current_n, b.current_n) && same_bits(a.current_rate_n, b.current_rate_n) &&
         same_bits(a.wind_speed, b.wind_speed) && same_bits(a.wind_from, b.wind_from) && same_bits(a.hs, b.hs) &&
         same_bits(a.tp, b.tp) && same_bits(a.waves_from, b.waves_from) && same_bits(a.rho_air, b.rho_air) &&
         same_bits(a.drift_factor, b.drift_factor);
}

}  // namespace

bool step_adaptive(const Vessel& v, VesselState& s, const Orders& o, const Environment& env,
                   const Eigen::Vector3d& tau0_b, const Eigen::Vector3d& tau1_b, double h,
                   const AdaptiveTolerance& tol, double& substep, AdaptiveCount& count,
                   AdaptiveCarry* carry, const StateLoad& load) noexcept {
  // a state load is carried over only when its context's bytes can be compared
  if (load && carry && !(load.context_size > 0 && load.context_size <= AdaptiveCarry::kMaxContext)) {
    carry->valid = false;
    carry = nullptr;
  }
  const auto same_load = [&](const AdaptiveCarry& c) {
    if (c.load_b != load.load_b) return false;
    return !load || std::memcmp(c.load_context.data(), load.context, load.context_size) == 0;
  };
  State x = s.x;
  double delta = s.rudder;
  EngineState e = s.engine;
  State k1 = State::Zero();
  bool have_k1 = false;  // first same as last: the actuation is continuous between substeps
  if (carry && carry->valid && same_bits(carry->x, x) && same_bits(carry->a.rudder, delta) &&
      same_bits(carry->a.rps, e.n) && same_bits(carry->tau_b, tau0_b) && same_bits(carry->env, env) &&
      same_load(*carry)) {
    k1 = carry->k;
    have_k1 = true;
  }
  RudderTrig trig;  // across the substeps too: the angle rests between orders
  double t = 0.0;
  double hs = std::clamp(substep, tol.min_substep, h);
  while (t < h) {
    // the last substep ends exactly at h (no sliver left over); the controller's own
    // proposal is kept for the next call
    const double planned = hs;
    if (hs >= h - t || h - t - hs < 1e-9 * h) hs = h - t;
    const double delta1 = advance_rudder(v.rudder, delta, o.rudder, hs);
    const EngineState e1 = advance_engine(v.engine, e, o.rps, hs);
    const double delta0 = delta, n0 = e.n, n1 = e1.n, span = hs, start = t;
    const auto f = [&](double tau, const State& y) {
      const double k = tau / span;
      const Actuation a{delta0 + k * (delta1 - delta0), n0 + k * (n1 - n0)};
      const double along = (start + tau) / h;  // of the whole step, for the extra load
      const Eigen::Vector3d extra_b(tau0_b + along * (tau1_b - tau0_b));
      if (load) return derivative_at(v, y, a, env, Eigen::Vector3d(extra_b + load.load_b(load.context, y)), &trig);
      return derivative_at(v, y, a, env, extra_b, &trig);
    };
    if (!have_k1) {
      k1 = f(0.0, x);
      ++count.evaluations;
    }
    const Bs32Step<State> st = bs32_step(f, 0.0, x, k1, hs);
    count.evaluations += 3;
    double err = 0.0;
    for (int i = 0; i < 6; ++i) err = std::max(err, std::abs(st.err[i]) / tol.atol[i]);
    const bool finite = st.x1.allFinite() && std::isfinite(err);
    if (!finite && hs <= tol.min_substep) return false;
    if (finite && (err <= 1.0 || hs <= tol.min_substep)) {
      x = st.x1;
      delta = delta1;
      e = e1;
      t += hs;
      k1 = st.k4;
      have_k1 = st.k4.allFinite();
      ++count.substeps;
      hs *= err > 0.0 ? std::clamp(0.9 * std::cbrt(1.0 / err), 0.2, 4.0) : 4.0;
      substep = std::max(hs, planned);
    } else {
      ++count.rejected;
      hs = std::max(tol.min_substep, hs * (finite ? std::clamp(0.9 * std::cbrt(1.0 / err), 0.2, 0.9) : 0.2));
    }
  }
  // the last accepted substep's k4 is f at (x, delta, n, tau1_b) before psi is wrapped
  if (carry) {
    carry->valid = have_k1;
    carry->x = x;
    carry->k = k1;
    carry->a = {delta, e.n};
    carry->env = env;
    carry->tau_b = tau1_b;
    carry->load_b = load.load_b;
    if (load) std::memcpy(carry->load_context.data(), load.context, load.context_size);
  }
  x[kPsi] = wrap_pi(x[kPsi]);
  s.x = x;
  s.rudder = delta;
  s.engine = e;
  s.time += h;
  return true;
}

double self_propulsion_rps(const Vessel& v, double speed) noexcept {
  State x = State::Zero();
  x[kU] = speed;
  const Environment calm;
  const auto surge = [&](double n) { return compute_loads(v, x, {0.0, n}, calm).total().x(); };
  double lo = 0.0;
  double hi = 3.0 * telegraph_rps(v.engine, Telegraph::kFullAhead);
  if (v.family == HullFamily::kAbkowitz) hi = std::max(hi, 3.0 * v.abkowitz_inertia.nominal_rps);
  if (surge(hi) < 0.0) return hi;  // cannot reach that speed; the caller checks the result
  for (int i = 0; i < 80; ++i) {
    const double mid = 0.5 * (lo + hi);
    (surge(mid) < 0.0 ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

}  // namespace offrisk::engine
