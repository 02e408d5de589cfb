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

// ∫_p^q x^n (v + r x)² dx for n = 0, 1, 2, expanded in powers of x: v² P_n + 2 v r P_{n+1}
// + r² P_{n+2} with P_k = (q^{k+1} - p^{k+1}) / (k + 1). No division by r, so r -> 0 needs
// no series: the terms in r vanish with it; on the whole hull (p = -q) the odd P_k are
// exactly 0 and the even ones have no cancellation.
SquareMoments square_moments(double v, double r, double p, double q) noexcept {
  double P[5];
  double pk = p, qk = q;
  for (int k = 0; k < 5; ++k) {
    P[k] = (qk - pk) / (k + 1);
    pk *= p;
    qk *= q;
  }
  const double vv = v * v, vr2 = 2.0 * v * r, rr = r * r;
  return {vv * P[0] + vr2 * P[1] + rr * P[2], vv * P[1] + vr2 * P[2] + rr * P[3],
          vv * P[2] + vr2 * P[3] + rr * P[4]};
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

  // sway and yaw: strip-theory cross-flow drag, the strip integral taken exactly
  // (cross_flow_moments); T(x)/d = 1 - (trim/d) x/L is the local draught of the trimmed
  // hull relative to the mean, so Y ∝ ∫ (1 - a x) g and N ∝ ∫ x (1 - a x) g
  const double trim_slope = s.trim / (s.draught * s.length);
  const SquareMoments m = cross_flow_moments(v, r, 0.5 * s.length);
  const double k = -0.5 * s.rho * s.draught * c.cd_lateral;
  const double Y = k * (m.m0 - trim_slope * m.m1);
  double N = k * (m.m1 - trim_slope * m.m2);

  // Munk moment of ideal flow (Newman 1977 §4.13): turns the hull broadside to the flow
  N -= (s.m_y - s.m_x) * u * v;
  return Eigen::Vector3d(X, Y, N) + inertia_coupling(s, u, v, r);
}

SquareMoments cross_flow_moments(double v, double r, double half_length) noexcept {
  const double h = half_length;
  // w = v + x r keeps the sign of v over the hull unless its root x0 = -v/r lies inside
  // (|v| < |r| h, which needs r != 0): there |w| w = sign(r) w² changes sign, and each side
  // is integrated on its own, so the kink is taken exactly too
  if (std::abs(v) >= std::abs(r) * h) {
    const SquareMoments all = square_moments(v, r, -h, h);
    const double sign = v > 0.0 ? 1.0 : (v < 0.0 ? -1.0 : 0.0);
    return {sign * all.m0, sign * all.m1, sign * all.m2};
  }
  const double x0 = -v / r;
  const SquareMoments aft = square_moments(v, r, -h, x0);
  const SquareMoments fwd = square_moments(v, r, x0, h);
  const double sign = r > 0.0 ? 1.0 : -1.0;  // the sign of w forward of the root
  return {sign * (fwd.m0 - aft.m0), sign * (fwd.m1 - aft.m1), sign * (fwd.m2 - aft.m2)};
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
