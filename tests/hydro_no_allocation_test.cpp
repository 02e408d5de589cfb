// The Cummins step allocates nothing (style.md §3.8 item 6), with either convolution, on
// the two-body RM3 model with every body-to-body term: a counting global operator new
// sees the same count before and after 1000 steps. Its own executable, single-threaded.
#include <doctest/doctest.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "hydro/cummins.hpp"
#include "hydro/retardation.hpp"
#include "hydro/state_space.hpp"
#include "tests/hydro_support.hpp"

namespace {
std::atomic<long> g_allocations{0};
}

void* operator new(std::size_t n) {
  ++g_allocations;
  if (void* p = std::malloc(n == 0 ? 1 : n)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
// the nothrow forms too (std::stable_sort's temporary buffer uses them): otherwise the
// library's nothrow new would pair with the free() above (ASan: alloc-dealloc-mismatch)
void* operator new(std::size_t n, const std::nothrow_t&) noexcept {
  ++g_allocations;
  return std::malloc(n == 0 ? 1 : n);
}
void operator delete(void* p, const std::nothrow_t&) noexcept { std::free(p); }

using namespace offrisk::hydro;

TEST_SUITE("hydro/no_allocation") {
  TEST_CASE("a thousand two-body Cummins steps allocate nothing, direct or state-space, with a force callback") {
    const WamitDatabase db = offrisk::testing::rm3();
    Eigen::MatrixXd mass = Eigen::MatrixXd::Identity(12, 12) * 1e6;
    const RetardationKernel k = retardation_kernel(db.radiation);
    CumminsModel direct = make_cummins_model(mass, *db.radiation.added_mass_infinite, db.hydrostatics);
    CumminsModel ss = direct;
    set_direct_convolution(direct, k);
    set_state_space_convolution(ss, fit_state_space(k));
    const auto force = [](double t, const Eigen::VectorXd& x, const Eigen::VectorXd& v, Eigen::VectorXd& f) {
      f(2) = 1e4 * std::sin(0.8 * t) - 1e3 * x(0) - 1e2 * v(8);
    };
    for (const CumminsModel* m : {&direct, &ss}) {
      CumminsWorkspace w = make_workspace(*m);
      w.position(2) = 0.3;
      const long before = g_allocations.load();
      bool ok = true;
      for (int n = 0; n < 1000; ++n) ok = step(*m, w, force) == CumminsStatus::kOk && ok;
      const long after = g_allocations.load();
      CHECK(ok);
      CHECK(after == before);
    }
  }
}
