// Propeller thrust in four quadrants and the engine that turns it (docs/physics.md §1).
//
// Propeller (MMG, Yasukawa & Yoshimura 2015 eq. (11)-(13)): T = ρ n² D⁴ K_T(J_P),
// J_P = u_P / (n D), u_P = u (1 - w_P), K_T = k0 + k1 J + k2 J², X_P = (1 - t_P) T, with the
// wake in manoeuvring (1 - w_P) = (1 - w_P0) [1 + (1 - exp(-C1 |β_P|)) (C2 - 1)],
// β_P = β - x'_P r'. Written in dimensional form the first quadrant is
//      T = ρ D² (k0 n² D² + k1 n D u_P + k2 u_P²),
// finite at n = 0 (k2 < 0 gives the drag of a locked propeller) and at u_P = 0 (bollard).
// Four quadrants: the first quadrant (n >= 0, u_P >= 0) is the vessel's own K_T(J) above.
// The other three come from the Wageningen B4-70 four-quadrant series, P/D = 0.8
// (van Lammeren, van Manen & Oosterveld 1969, Trans SNAME 77; Fourier coefficients of
// Roddy, Hess & Faller 2006, NSWCCD-50-TR-2006/004), see propeller_series.hpp:
//      β = atan2(u_P, 0.7 π n D),  T = C_T*(β) ½ρ (u_P² + (0.7 π n D)²) π D²/4,
// scaled by K_T0(vessel)/K_T0(series) so that the bollard thrust matches the first
// quadrant at β = 0, plus a correction over the second quadrant (90° < β < 180°),
// linear in β and zero at 180°, that matches the first quadrant's locked-propeller drag at
// n = 0 (β = 90°) (assumption). T is continuous in (n, u_P) everywhere. The wake fraction
// applies to ahead motion only (u > 0; assumption).
//
// Engine: telegraph orders map to rpm; rpm follows its order at a rate limit; a change of
// direction brings the shaft to rest, waits the reversal delay (slow-speed diesel: cam
// shift and air start), then accelerates the other way.
#pragma once
#include <array>
#include <cmath>

#include "engine/hull.hpp"

namespace offrisk::engine {

/// Fixed-pitch propeller (MMG form). All fields SI or non-dimensional.
struct Propeller {
  double diameter = 0.0;        ///< D_P [m], > 0
  double k0 = 0.0, k1 = 0.0, k2 = 0.0;  ///< K_T(J) = k0 + k1 J + k2 J² [-]; k0 > 0, k2 <= 0
  double thrust_deduction = 0.0;  ///< t_P [-], in [0, 1)
  double wake_fraction = 0.0;     ///< w_P0, straight ahead [-], in [0, 1)
  double x_p_prime = 0.0;         ///< x'_P, propeller position / L [-] (aft negative)
  double wake_c1 = 0.0;           ///< C1 [-], >= 0
  double wake_c2_pos = 1.0;       ///< C2 for β_P > 0 [-]
  double wake_c2_neg = 1.0;       ///< C2 for β_P <= 0 [-]
};

/// Effective advance speed u_P = u (1 - w_P) [m/s] in the flow f relative to the water,
/// ship length L [m].
double propeller_inflow(const Propeller& p, double length, const RelativeFlow& f) noexcept;

/// Propeller thrust T [N] (positive pushes ahead) at shaft speed n [rev/s] (negative is
/// astern) and advance speed u_P [m/s]; rho [kg/m^3].
double propeller_thrust(const Propeller& p, double rho, double u_p, double n) noexcept;

/// Surge force of the propeller on the hull, X_P [N]: (1 - t_P) T.
inline double propeller_surge_force(const Propeller& p, double thrust) noexcept {
  return (1.0 - p.thrust_deduction) * thrust;
}

/// Telegraph orders, from full astern to full ahead (the engine-room telegraph).
enum class Telegraph : int {
  kFullAstern = -4, kHalfAstern, kSlowAstern, kDeadSlowAstern, kStop,
  kDeadSlowAhead, kSlowAhead, kHalfAhead, kFullAhead
};
constexpr int kTelegraphSteps = 9;
constexpr int telegraph_index(Telegraph t) noexcept { return static_cast<int>(t) + 4; }

/// Slow-speed diesel driving a fixed-pitch propeller.
struct Engine {
  std::array<double, kTelegraphSteps> telegraph_rps{};  ///< shaft speed per order, full astern..full ahead [rev/s]
  double rate = 0.0;            ///< |dn/dt| limit [rev/s^2], > 0
  double reversal_delay = 0.0;  ///< time at rest before running the other way [s], >= 0
};

/// Engine state carried between steps.
struct EngineState {
  double n = 0.0;          ///< shaft speed [rev/s], signed
  int direction = 0;       ///< +1 last ran ahead, -1 astern, 0 never ran
  double rest_time = 0.0;  ///< time the shaft has been at rest [s]
};

/// Advances the engine by dt [s] towards the commanded shaft speed n_cmd [rev/s].
/// Pure; reversal waits engine.reversal_delay at rest before turning the other way.
EngineState advance_engine(const Engine& e, const EngineState& s, double n_cmd, double dt) noexcept;

/// Shaft speed [rev/s] of a telegraph order.
inline double telegraph_rps(const Engine& e, Telegraph t) noexcept {
  return e.telegraph_rps[static_cast<std::size_t>(telegraph_index(t))];
}

/// Index of the telegraph order whose shaft speed is nearest rps [rev/s] (the first of
/// equals), for engine_rps(t) = telegraph_rps[index].
inline int nearest_telegraph(const Engine& e, double rps) noexcept {
  int best = 0;
  for (int k = 1; k < kTelegraphSteps; ++k) {
    if (std::abs(e.telegraph_rps[static_cast<std::size_t>(k)] - rps) <
        std::abs(e.telegraph_rps[static_cast<std::size_t>(best)] - rps)) {
      best = k;
    }
  }
  return best;
}

}  // namespace offrisk::engine
