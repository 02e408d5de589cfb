// Helpers of the hydro tests: the bundled databases with their stated constants, the
// FPSO's mass, a one-mode copy of a database, and temporary text files.
#pragma once
#include <Eigen/Core>

#include <cstdio>
#include <fstream>
#include <string>
#include <utility>
#include <vector>

#include <unistd.h>

#include "hydro/cummins.hpp"
#include "hydro/wamit.hpp"

namespace offrisk::testing {

/// Path of a bundled database stem, e.g. hydro_data("mss-fpso/fpso").
inline std::string hydro_data(const std::string& stem) { return std::string(OFFRISK_SOURCE_DIR) + "/hydro/data/" + stem; }

/// ρ = 1025 kg/m³ for all three runs; g is each run's (its .out file), ULEN = 1 m for all.
inline hydro::WamitUnits fpso_units() { return {1025.0, 9.81, 1.0}; }
inline hydro::WamitUnits tanker_units() { return {1025.0, 9.80665, 1.0}; }
inline hydro::WamitUnits rm3_units() { return {1025.0, 9.81, 1.0}; }

/// The RM3 run's horizontal body-to-body added masses are 15 % non-reciprocal at ω = ∞
/// (wamit.hpp): it loads with a stated 20 % symmetry tolerance.
inline hydro::WamitReadOptions rm3_read_options() {
  hydro::WamitReadOptions o;
  o.symmetry_tolerance = 0.2;
  return o;
}

inline hydro::WamitDatabase fpso() { return hydro::read_wamit(hydro_data("mss-fpso/fpso"), fpso_units()); }
inline hydro::WamitDatabase tanker() { return hydro::read_wamit(hydro_data("mss-tanker/tanker"), tanker_units()); }
inline hydro::WamitDatabase rm3() { return hydro::read_wamit(hydro_data("wecsim-rm3/rm3"), rm3_units(), rm3_read_options()); }

/// The FPSO's rigid-body mass as given to WAMIT (IALTFRC = 1): m = ρ∇ with ∇ = 97 961 m³,
/// CG (0, 0, -1) m from the origin, radii of gyration 16.3 / 54.0 / 54.0 m about the CG.
inline Eigen::MatrixXd fpso_mass(double rho = 1025.0) {
  const double m = rho * 97961.0;
  const Eigen::Matrix3d ig = Eigen::Vector3d(m * 16.3 * 16.3, m * 54.0 * 54.0, m * 54.0 * 54.0).asDiagonal();
  return hydro::rigid_body_mass(m, Eigen::Vector3d(0.0, 0.0, -1.0), ig);
}

/// A copy of the radiation data with every pair but (d, d) removed: one uncoupled mode.
inline hydro::RadiationData single_mode(hydro::RadiationData r, int d) {
  const auto keep = [d](Eigen::MatrixXd& m) {
    const double x = m(d, d);
    m.setZero();
    m(d, d) = x;
  };
  for (auto& m : r.added_mass) keep(m);
  for (auto& m : r.damping) keep(m);
  if (r.added_mass_zero) keep(*r.added_mass_zero);
  if (r.added_mass_infinite) keep(*r.added_mass_infinite);
  r.present.setConstant(r.dofs, r.dofs, false);
  r.present(d, d) = true;
  return r;
}

/// A text file under /tmp, unique per process and call, removed when the test ends.
struct TempText {
  std::string path;
  TempText(const std::string& name, const std::string& text) {
    static int counter = 0;
    path = "/tmp/offrisk_hydro_test_" + std::to_string(::getpid()) + "_" + std::to_string(counter++) + "_" + name;
    std::ofstream(path, std::ios::binary) << text;
  }
  /// At an exact path (for files that must share a stem), removed the same way.
  struct Exact {};
  TempText(Exact, std::string exact_path, const std::string& text) : path(std::move(exact_path)) {
    std::ofstream(path, std::ios::binary) << text;
  }
  ~TempText() { std::remove(path.c_str()); }
  TempText(const TempText&) = delete;
  TempText& operator=(const TempText&) = delete;
};

}  // namespace offrisk::testing
