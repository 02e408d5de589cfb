// Wageningen B4-70 P/D 0.8 four-quadrant thrust series; see propeller_series.hpp.
#include "engine/propeller_series.hpp"

#include <array>
#include <cmath>

namespace offrisk::engine {
namespace {

// 100 C_T* Fourier coefficients A_k, B_k, k = 0..30 (Roddy, Hess & Faller 2006)
constexpr std::array<double, 31> kA = {
    2.8757,   13.007,   0.62869,   2.8104,    -1.6832,  -4.4894,  0.37703,  3.1647,
    -0.13492, -1.9905,  0.17576,   1.975,     -0.11063, -0.069828, 0.25665, 0.80681,
    -0.18781, 0.29821,  0.48643,   0.33893,   -0.26851, 0.096098, 0.2145,   0.06644,
    -0.1321,  0.016378, 0.012367,  -0.16113,  -0.10536, -0.041139, -0.0089569};
constexpr std::array<double, 31> kB = {
    0.0,      -77.762,  -1.3032,   10.58,     -1.0413,  4.5769,   1.4296,   -0.39612,
    -0.9917,  2.0759,   0.90153,   -0.029877, -0.56354, 0.94773,  0.23681,  -0.53204,
    -0.071537, 0.52768, 0.0174,    -0.68105,  -0.204,   0.14086,  -0.057914, -0.44898,
    -0.11454, -0.012005, -0.11932, -0.24427,  0.049882, 0.063587, -0.073611};

}  // namespace

double b4_70_thrust_coefficient(double beta) noexcept {
  // cos kβ and sin kβ by the angle-addition recurrence: two trig calls instead of sixty.
  // Unrolled (the same operations in the same order: the same bits), a third fewer
  // instructions than the counted loop with its loads.
  const double c1 = std::cos(beta);
  const double s1 = std::sin(beta);
  double ck = 1.0, sk = 0.0, sum = 0.0;
#pragma GCC unroll 31
  for (std::size_t k = 0; k < kA.size(); ++k) {
    sum += kA[k] * ck + kB[k] * sk;
    const double c_next = ck * c1 - sk * s1;
    sk = sk * c1 + ck * s1;
    ck = c_next;
  }
  return sum / 100.0;
}

}  // namespace offrisk::engine
