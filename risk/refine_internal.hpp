// Angle arithmetic shared by refine.cpp and refine_grid.cpp (not part of the manual).
#pragma once
#include <cmath>

#include "risk/refine.hpp"

namespace offrisk::risk::detail {

/// Two directions closer than this are the same; spans abut within it [deg].
constexpr double kEpsDeg = 1e-9;

/// d wrapped to (-180, 180] [deg].
inline double wrap180(double d) {
  d = std::fmod(d, 360.0);
  if (d > 180.0) d -= 360.0;
  if (d <= -180.0) d += 360.0;
  return d;
}

/// The clockwise angle from a to b, in [0, 360) [deg].
inline double clockwise_gap(double a, double b) {
  const double g = std::fmod(b - a, 360.0);
  return g < 0.0 ? g + 360.0 : g;
}

/// s shifted by a whole number of turns so that it contains value (or is nearest to it).
inline Span aligned(Span s, double value) {
  const double turns = std::round((value - 0.5 * (s.lower + s.upper)) / 360.0);
  s.lower += 360.0 * turns;
  s.upper += 360.0 * turns;
  return s;
}

}  // namespace offrisk::risk::detail
