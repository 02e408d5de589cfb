// A counting global operator new for the allocation tests: link tests/counting_new.cpp
// into a test executable (and into no other) and allocations() counts every operator new
// of the process since it started. Run such an executable single-threaded, so that no
// other thread allocates between two readings.
#pragma once

namespace offrisk::testing {

/// operator new calls so far, the nothrow forms included [-].
long allocations() noexcept;

}  // namespace offrisk::testing
