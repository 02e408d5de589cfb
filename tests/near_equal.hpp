// Relative closeness for the risk tests: sums of a handful of probability terms agree with
// the same sum worked out on paper to a few ulps, hence 1e-15 by default.
#pragma once
#include <algorithm>
#include <cmath>

#include <doctest/doctest.h>

namespace offrisk::testing {

inline bool near_equal(double a, double b, double rel = 1e-15) {
  return a == b || std::abs(a - b) <= rel * std::max(std::abs(a), std::abs(b));
}

}  // namespace offrisk::testing

/// CHECK that a and b are near_equal, showing both when they are not.
#define CHECK_CLOSE(a, b)                                 \
  do {                                                    \
    CAPTURE(a);                                           \
    CAPTURE(b);                                           \
    CHECK(::offrisk::testing::near_equal((a), (b)));      \
  } while (false)
