// Rudder force behind the propeller, MMG standard method (Yasukawa & Yoshimura 2015,
// eq. (14)-(20)), extended to every quadrant:
//   F_N = ½ρ A_R U_R² f_α sin α_R,  α_R = δ - atan2(v_R, u_R),  U_R² = u_R² + v_R²
//   X_R = -(1 - t_R) F_N sin δ,  Y_R = -(1 + a_H) F_N cos δ,  N_R = -(x_R + a_H x_H) F_N cos δ
//   v_R = γ_R (U β - l_R r)   (= U γ_R β_R of the paper for small β; finite at U = 0)
// Inflow with the propeller slipstream, η = D_P / H_R, written without 1/J so that it holds
// at bollard pull and at rest:
//   u_s = u_P + κ (sqrt(u_P² + 8 T / (π ρ D_P²)) - |u_P|)     (T > 0; u_s = u_P otherwise)
//   u_R = ε sgn(S) sqrt|S|,  S = η u_s|u_s| + (1 - η) u_P|u_P|
// which equals the paper's u_R = ε u_P sqrt(η{1 + κ(sqrt(1 + 8K_T/(πJ²)) - 1)}² + 1 - η)
// for u_P > 0, T > 0, and vanishes when both the ship and the propeller are stopped: an
// approach with the engine stopped has little steering (docs/physics.md §1).
// Sign: positive δ turns the ship to starboard (r > 0). Flow from astern (u_R < 0)
// reverses the force through atan2 (assumption: same lift slope).
#pragma once
#include <Eigen/Core>

#include "engine/propulsion.hpp"

namespace offrisk::engine {

/// Rudder and hull-rudder interaction (MMG). Angles in rad, lengths in m.
struct Rudder {
  double area = 0.0;        ///< A_R [m^2], > 0
  double height = 0.0;      ///< H_R [m], > 0
  double max_angle = 0.0;   ///< |δ| limit [rad], in (0, pi/2)
  double rate = 0.0;        ///< |dδ/dt| limit [rad/s], > 0 (SOLAS: 35° to 30° in 28 s)
  double t_R = 0.0;         ///< steering resistance deduction [-]
  double a_H = 0.0;         ///< rudder force increase factor [-]
  double x_H_prime = 0.0;   ///< x'_H, position of the additional lateral force / L [-]
  double x_R_prime = 0.0;   ///< x'_R, rudder position / L [-] (aft negative)
  double f_alpha = 0.0;     ///< rudder lift gradient coefficient [-], > 0
  double epsilon = 0.0;     ///< ε, wake ratio (1 - w_R)/(1 - w_P) [-]
  double kappa = 0.0;       ///< κ, slipstream factor [-]
  double l_R_prime = 0.0;   ///< l'_R, effective longitudinal rudder position / L [-]
  double gamma_neg = 0.0;   ///< γ_R for β_R < 0 [-]
  double gamma_pos = 0.0;   ///< γ_R for β_R >= 0 [-]
};

/// Rudder forces [X_R, Y_R, N_R] in b at midship, [N, N, N m].
/// f: flow relative to the water; u_p: propeller inflow [m/s]; thrust: T [N];
/// delta: rudder angle [rad]; length: L [m]; rho [kg/m^3].
Eigen::Vector3d rudder_force(const Rudder& rd, const Propeller& p, double rho, double length,
                             const RelativeFlow& f, double u_p, double thrust, double delta) noexcept;

/// The same with sin_delta = std::sin(delta) and cos_delta = std::cos(delta) given: the
/// same bits, for the integrators, whose stages within a step share the rudder angle.
Eigen::Vector3d rudder_force(const Rudder& rd, const Propeller& p, double rho, double length,
                             const RelativeFlow& f, double u_p, double thrust, double delta,
                             double sin_delta, double cos_delta) noexcept;

/// Inflow at the rudder (u_R, v_R) [m/s] of the MMG model above, for the allocation of the
/// autopilot (which inverts F_N for a wanted yaw moment).
Eigen::Vector2d rudder_inflow(const Rudder& rd, const Propeller& p, double rho, double length,
                              const RelativeFlow& f, double u_p, double thrust) noexcept;

/// Moves the rudder from delta [rad] towards the order delta_cmd [rad] for dt [s] at the
/// rate limit, with the order clamped to the angle limit.
double advance_rudder(const Rudder& rd, double delta, double delta_cmd, double dt) noexcept;

}  // namespace offrisk::engine
