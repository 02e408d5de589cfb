// The Bogacki–Shampine 3(2) embedded Runge–Kutta pair, generic and inline, for the
// adaptive integration of an approach (docs/physics.md §1; the fixed-step reference is
// rk4.hpp).
//
// Bogacki & Shampine (1989), "A 3(2) pair of Runge–Kutta formulas", Appl Math Lett 2(4):
// 321–325 (MATLAB's ode23). For x_dot = f(t, x), one step of size h from (t, x) with
// k1 = f(t, x) given (first same as last: the previous step's k4):
//     k2 = f(t + h/2,  x + h/2 k1)
//     k3 = f(t + 3h/4, x + 3h/4 k2)
//     x1 = x + h (2/9 k1 + 1/3 k2 + 4/9 k3)                      third order, kept
//     k4 = f(t + h, x1)
//     e  = h (−5/72 k1 + 1/12 k2 + 1/9 k3 − 1/8 k4)              x1 − the second-order z1
// The dense output on the step is the cubic Hermite interpolant of x, x1, k1, k4, which is
// third order like x1 (Bogacki & Shampine 1989, §3). Three evaluations a step, four with k1.
// Contract: f callable as f(double t, const State&) -> State; no allocation when State is
// a fixed-size Eigen type.
#pragma once

namespace offrisk::engine {

/// One step of the pair: the third-order solution, its error estimate, and k4 = f(t+h, x1).
template <class State>
struct Bs32Step {
  State x1;   ///< the solution at t + h (third order)
  State err;  ///< x1 minus the embedded second-order solution
  State k4;   ///< f(t + h, x1): the next step's k1 when f is continuous there
};

/// One Bogacki–Shampine 3(2) step of size h [s] from (t, x) with k1 = f(t, x).
template <class State, class F>
Bs32Step<State> bs32_step(const F& f, double t, const State& x, const State& k1, double h) {
  const State k2 = f(t + 0.5 * h, State(x + (0.5 * h) * k1));
  const State k3 = f(t + 0.75 * h, State(x + (0.75 * h) * k2));
  Bs32Step<State> s;
  s.x1 = State(x + h * ((2.0 / 9.0) * k1 + (1.0 / 3.0) * k2 + (4.0 / 9.0) * k3));
  s.k4 = f(t + h, s.x1);
  s.err = State(h * ((-5.0 / 72.0) * k1 + (1.0 / 12.0) * k2 + (1.0 / 9.0) * k3 - (1.0 / 8.0) * s.k4));
  return s;
}

/// The dense output at t + theta h, theta in [0, 1]: the cubic Hermite interpolant of
/// x (slope k1) at theta = 0 and x1 (slope k4) at theta = 1.
template <class State>
State bs32_dense(const State& x, const State& k1, const State& x1, const State& k4, double h, double theta) {
  const double t2 = theta * theta, t3 = t2 * theta;
  const double h00 = 2.0 * t3 - 3.0 * t2 + 1.0, h10 = t3 - 2.0 * t2 + theta;
  const double h01 = -2.0 * t3 + 3.0 * t2, h11 = t3 - t2;
  return State(h00 * x + (h10 * h) * k1 + h01 * x1 + (h11 * h) * k4);
}

}  // namespace offrisk::engine
