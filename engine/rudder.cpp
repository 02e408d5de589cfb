// MMG rudder force in every quadrant; see rudder.hpp.
#include "engine/rudder.hpp"

#include <algorithm>
#include <cmath>

#include "engine/units.hpp"

namespace offrisk::engine {

Eigen::Vector2d rudder_inflow(const Rudder& rd, const Propeller& p, double rho, double length,
                              const RelativeFlow& f, double u_p, double thrust) noexcept {
  // slipstream of a propeller pushing ahead, then the momentum-weighted inflow
  const double D = p.diameter;
  double u_s = u_p;
  if (thrust > 0.0) {
    u_s = u_p + rd.kappa * (std::sqrt(u_p * u_p + 8.0 * thrust / (kPi * rho * D * D)) - std::abs(u_p));
  }
  const double eta = D / rd.height;
  const double S = eta * u_s * std::abs(u_s) + (1.0 - eta) * u_p * std::abs(u_p);
  const double u_R = rd.epsilon * std::copysign(std::sqrt(std::abs(S)), S);

  // flow straightening: lateral inflow at the rudder from drift and yaw
  const double U_beta = f.U > kMinSpeed ? f.U * f.beta : -f.v;
  const double U_beta_R = U_beta - rd.l_R_prime * length * f.r;  // U β_R of the paper
  const double gamma = U_beta_R < 0.0 ? rd.gamma_neg : rd.gamma_pos;
  const double v_R = gamma * U_beta_R;

  return {u_R, v_R};
}

Eigen::Vector3d rudder_force(const Rudder& rd, const Propeller& p, double rho, double length,
                             const RelativeFlow& f, double u_p, double thrust, double delta) noexcept {
  return rudder_force(rd, p, rho, length, f, u_p, thrust, delta, std::sin(delta), std::cos(delta));
}

Eigen::Vector3d rudder_force(const Rudder& rd, const Propeller& p, double rho, double length,
                             const RelativeFlow& f, double u_p, double thrust, double delta,
                             double sin_delta, double cos_delta) noexcept {
  const Eigen::Vector2d in = rudder_inflow(rd, p, rho, length, f, u_p, thrust);
  const double u_R = in.x(), v_R = in.y();
  const double alpha = delta - std::atan2(v_R, u_R);
  const double F_N = 0.5 * rho * rd.area * (u_R * u_R + v_R * v_R) * rd.f_alpha * std::sin(alpha);
  const double x_R = rd.x_R_prime * length;
  const double x_H = rd.x_H_prime * length;
  return {-(1.0 - rd.t_R) * F_N * sin_delta, -(1.0 + rd.a_H) * F_N * cos_delta,
          -(x_R + rd.a_H * x_H) * F_N * cos_delta};
}

double advance_rudder(const Rudder& rd, double delta, double delta_cmd, double dt) noexcept {
  const double target = std::clamp(delta_cmd, -rd.max_angle, rd.max_angle);
  const double step = rd.rate * dt;
  return delta + std::clamp(target - delta, -step, step);
}

}  // namespace offrisk::engine
