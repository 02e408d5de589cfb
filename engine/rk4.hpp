// Classical fourth-order Runge-Kutta step, generic and inline (docs/architecture.md §3).
#pragma once

namespace offrisk::engine {

/// One RK4 step of size h [s] for x_dot = f(t, x), starting at time t [s].
/// f must be callable as f(double t, const State&) -> State. No allocation when State is
/// a fixed-size Eigen type.
template <class State, class F>
State rk4_step(const F& f, double t, const State& x, double h) {
  const State k1 = f(t, x);
  const State k2 = f(t + 0.5 * h, State(x + (0.5 * h) * k1));
  const State k3 = f(t + 0.5 * h, State(x + (0.5 * h) * k2));
  const State k4 = f(t + h, State(x + h * k3));
  return State(x + (h / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4));
}

}  // namespace offrisk::engine
