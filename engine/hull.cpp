// Hull forces: MMG, Abkowitz (Mariner) and the low-speed cross-flow model; see hull.hpp.
#include "engine/hull.hpp"

#include <cmath>

#include "engine/table.hpp"
#include "engine/units.hpp"

namespace offrisk::engine {
namespace {

// the MMG eq. (4) terms that couple surge, sway and yaw through the inertia, written as
// forces on the right-hand side (x_G forward of midship)
Eigen::Vector3d inertia_coupling(const HullScale& s, double u, double v, double r) noexcept {
  return {(s.mass + s.m_y) * v * r + s.x_g * s.mass * r * r,
          -(s.mass + s.m_x) * u * r,
          -s.x_g * s.mass * u * r};
}

}  // namespace

Eigen::Vector3d mmg_hull_force(const MmgHull& c, const HullScale& s, double u, double v,
                               double r) noexcept {
  const double U = speed_of(u, v);
  const double vp = v / U;
  const double rp = r * s.length / U;
  const double q = 0.5 * s.rho * s.length * s.draught * U * U;

  // Yasukawa & Yoshimura (2015) eq. (10)
  const double X = -c.R0 + c.Xvv * vp * vp + c.Xvr * vp * rp + c.Xrr * rp * rp +
                   c.Xvvvv * vp * vp * vp * vp;
  const double Y = c.Yv * vp + c.Yr * rp + c.Yvvv * vp * vp * vp + c.Yvvr * vp * vp * rp +
                   c.Yvrr * vp * rp * rp + c.Yrrr * rp * rp * rp;
  const double N = c.Nv * vp + c.Nr * rp + c.Nvvv * vp * vp * vp + c.Nvvr * vp * vp * rp +
                   c.Nvrr * vp * rp * rp + c.Nrrr * rp * rp * rp;
  return Eigen::Vector3d(q * X, q * Y, q * s.length * N) + inertia_coupling(s, u, v, r);
}

Eigen::Vector3d abkowitz_hull_force(const AbkowitzHull& c, const HullScale& s, double u,
                                    double v, double r, double delta) noexcept {
  const double U = speed_of(u, v);
  // mariner.m: perturbation surge speed, made non-dimensional by the instantaneous speed
  const double up = (u - c.U0) / U;
  const double vp = v / U;
  const double rp = r * s.length / U;
  const double d = -delta;  // the series' positive rudder angle turns to port
  const double d2 = d * d;

  const double X = c.Xu * up + c.Xuu * up * up + c.Xuuu * up * up * up + c.Xvv * vp * vp +
                   c.Xrr * rp * rp + c.Xrv * rp * vp + c.Xdd * d2 + c.Xudd * up * d2 +
                   c.Xvd * vp * d + c.Xuvd * up * vp * d;
  const double Y = c.Yv * vp + c.Yr * rp + c.Yvvv * vp * vp * vp + c.Yvvr * vp * vp * rp +
                   c.Yvu * vp * up + c.Yru * rp * up + c.Yd * d + c.Yddd * d2 * d +
                   c.Yud * up * d + c.Yuud * up * up * d + c.Yvdd * vp * d2 +
                   c.Yvvd * vp * vp * d + (c.Y0 + c.Y0u * up + c.Y0uu * up * up);
  const double N = c.Nv * vp + c.Nr * rp + c.Nvvv * vp * vp * vp + c.Nvvr * vp * vp * rp +
                   c.Nvu * vp * up + c.Nru * rp * up + c.Nd * d + c.Nddd * d2 * d +
                   c.Nud * up * d + c.Nuud * up * up * d + c.Nvdd * vp * d2 +
                   c.Nvvd * vp * vp * d + (c.N0 + c.N0u * up + c.N0uu * up * up);
  const double q = 0.5 * s.rho * s.length * s.length * U * U;
  return {q * X, q * Y, q * s.length * N};
}

Eigen::Vector3d crossflow_hull_force(const CrossFlowHull& c, const HullScale& s, double u,
                                     double v, double r) noexcept {
  // surge: quadratic resistance, larger going astern
  const double astern = u < 0.0 ? c.astern_factor : 1.0;
  const double X = -0.5 * s.rho * s.length * s.draught * c.R0 * astern * std::abs(u) * u;

  // sway and yaw: strip-theory cross-flow drag, midpoint rule over kStrips strips
  // (20 strips as MSS crossFlowDrag.m; the integrand is smooth except where v + x r = 0)
  constexpr int kStrips = 20;
  const double dx = s.length / kStrips;
  double Y = 0.0, N = 0.0;
  // local draught of the trimmed hull relative to the mean, T(x)/d = 1 - (trim/d) x/L
  const double trim_slope = s.trim / (s.draught * s.length);
  for (int i = 0; i < kStrips; ++i) {
    const double x = -0.5 * s.length + (i + 0.5) * dx;
    const double w = v + x * r;
    const double f = (1.0 - trim_slope * x) * std::abs(w) * w;
    Y += f;
    N += x * f;
  }
  const double k = -0.5 * s.rho * s.draught * c.cd_lateral * dx;
  Y *= k;
  N *= k;

  // Munk moment of ideal flow (Newman 1977 §4.13): turns the hull broadside to the flow
  N -= (s.m_y - s.m_x) * u * v;
  return Eigen::Vector3d(X, Y, N) + inertia_coupling(s, u, v, r);
}

RelativeFlow relative_flow(double u, double v, double r) noexcept {
  return {u, v, r, speed_of(u, v), std::atan2(-v, std::abs(u))};
}

double high_speed_weight(const LowSpeedBlend& b, double length, const RelativeFlow& f) noexcept {
  const double U = f.U;
  if (U <= b.speed_lo || f.u <= 0.0) return 0.0;
  const double w_u = smoothstep((U - b.speed_lo) / (b.speed_hi - b.speed_lo));
  const double beta = std::abs(f.beta);
  const double w_beta = 1.0 - smoothstep((beta - b.beta_lo) / (b.beta_hi - b.beta_lo));
  const double rp = std::abs(f.r) * length / U;
  const double w_r = 1.0 - smoothstep((rp - b.rprime_lo) / (b.rprime_hi - b.rprime_lo));
  return w_u * w_beta * w_r;
}

double hoerner_cross_flow_cd(double b2t) noexcept {
  // Leite et al. (1998) digitisation of Hoerner's curve, as listed in docs/physics.md §8
  static const Table1d kHoerner{
      {0.01, 0.18, 0.35, 0.45, 0.47, 0.49, 0.56, 0.65, 0.83, 0.99, 1.31, 1.64, 1.86, 2.31,
       2.60, 3.01, 3.45, 3.74, 4.00},
      {1.97, 1.97, 1.90, 1.79, 1.58, 1.28, 1.08, 1.00, 0.88, 0.83, 0.76, 0.69, 0.66, 0.63,
       0.60, 0.59, 0.59, 0.56, 0.56}};
  return kHoerner(b2t);
}

}  // namespace offrisk::engine
