// Unit conversions and physical constants, the only place they are defined.
// Inside the program everything is SI (m, s, kg, N, N m, rad); degrees, knots and
// tonnes exist only at the user boundary (scenario files, CLI flags, reports) and are
// converted once with these constants (docs/architecture.md §4).
#pragma once
#include <cmath>

namespace offrisk::engine {

constexpr double kPi = 3.14159265358979323846;
constexpr double kKnot = 1852.0 / 3600.0;   ///< m/s per knot (international nautical mile)
constexpr double kDeg = kPi / 180.0;        ///< rad per degree
constexpr double kGravity = 9.80665;        ///< g [m/s^2], standard gravity (CGPM 1901)
constexpr double kTonneForce = 1000.0 * kGravity;  ///< N per tonne-force (bollard pull)
constexpr double kKiloNewton = 1000.0;       ///< N per kN
constexpr double kRpm = 1.0 / 60.0;         ///< rev/s per rev/min

constexpr double kRhoSeaWater = 1025.0;  ///< [kg/m^3], docs/physics.md §2 default
constexpr double kRhoAir = 1.225;        ///< [kg/m^3], ISA sea level, docs/physics.md §2 default

/// Speeds below this are treated as zero where a speed divides (MuJoCo's mjMINVAL idea):
/// 1 mm/s is far below any manoeuvring speed and far above round-off.
constexpr double kMinSpeed = 1e-3;  ///< [m/s]

/// Magnitude of a 2-D velocity. std::hypot guards against overflow and underflow far
/// outside any ship's speeds at several times the cost; the step calls this ~20 times.
inline double speed_of(double a, double b) noexcept { return std::sqrt(a * a + b * b); }

}  // namespace offrisk::engine
