// The WAMIT readers: the bundled runs read to the numbers in their files, dimensionalised
// by hand here (ρ = 1025 kg/m³, the run's g, ULEN = 1 m unless said), and damaged files
// fail with file:line and "(got X, expected Y)".
#include <doctest/doctest.h>

#include <cmath>
#include <string>

#include "hydro/error.hpp"
#include "hydro/wamit.hpp"
#include "tests/hydro_support.hpp"

using namespace offrisk::hydro;
using offrisk::testing::TempText;

namespace {
constexpr double kPi = 3.14159265358979323846;
constexpr double kRho = 1025.0;

bool close(double a, double b, double rel = 1e-12) { return std::abs(a - b) <= rel * std::max(std::abs(a), std::abs(b)); }

/// The message a reader throws for this file, or "" when it reads.
template <class Read>
std::string error_of(const Read& read) {
  try {
    read();
  } catch (const FileError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST_SUITE("hydro/wamit") {
  TEST_CASE("the FPSO's added mass and damping read to the numbers of fpso.1 times rho L^k and rho omega L^k") {
    const WamitDatabase db = offrisk::testing::fpso();
    const RadiationData& r = db.radiation;
    CHECK(r.dofs == 6);
    CHECK(r.bodies() == 1);
    REQUIRE(r.omega.size() == 58);
    // ascending frequency: the last is PER = 1.05 s, the first PER = 163.88 s
    CHECK(close(r.omega(57), 2.0 * kPi / 1.05));
    CHECK(close(r.omega(0), 2.0 * kPi / 163.88));
    // line 19: "0.000000E+00 1 1 2.970640E+03" (A(∞), surge, k = 3)
    REQUIRE(r.added_mass_infinite);
    CHECK(close((*r.added_mass_infinite)(0, 0), kRho * 2.970640e3));
    // line 21: "0.000000E+00 1 5 3.235171E+05" (mixed, k = 4: L = 1 leaves only ρ)
    CHECK(close((*r.added_mass_infinite)(0, 4), kRho * 3.235171e5));
    // line 1: "-0.100000E+01 1 1 7.748953E+03" (A(0))
    REQUIRE(r.added_mass_zero);
    CHECK(close((*r.added_mass_zero)(0, 0), kRho * 7.748953e3));
    // line 37: "0.105000E+01 1 1 2.858045E+03 7.900662E+00"
    const double w = 2.0 * kPi / 1.05;
    CHECK(close(r.added_mass[57](0, 0), kRho * 2.858045e3));
    CHECK(close(r.damping[57](0, 0), kRho * w * 7.900662));
    // 18 pairs per period (the 1-3-5 / 2-4-6 pattern); the rest are zero by symmetry
    CHECK(r.present.count() == 18);
    CHECK(!r.present(0, 1));
    CHECK(r.added_mass[10](0, 1) == 0.0);
  }

  TEST_CASE("ULEN scales translations by L^3, mixed pairs by L^4 and rotations by L^5") {
    const WamitUnits u{kRho, 9.81, 2.0};
    const RadiationData r = read_wamit_1(offrisk::testing::hydro_data("mss-fpso/fpso.1"), u);
    CHECK(close((*r.added_mass_infinite)(0, 0), kRho * 8.0 * 2.970640e3));
    CHECK(close((*r.added_mass_infinite)(0, 4), kRho * 16.0 * 3.235171e5));
    const Eigen::MatrixXd c = read_wamit_hst(offrisk::testing::hydro_data("mss-fpso/fpso.hst"), u);
    CHECK(close(c(2, 2), kRho * 9.81 * 4.0 * 8.316730e3));
    CHECK(close(c(4, 4), kRho * 9.81 * 16.0 * 2.462964e7));
  }

  TEST_CASE("the FPSO's and tanker's hydrostatics read as rho g C with each run's own g") {
    const WamitDatabase f = offrisk::testing::fpso();
    CHECK(close(f.hydrostatics(2, 2), kRho * 9.81 * 8.316730e3));
    CHECK(close(f.hydrostatics(2, 4), kRho * 9.81 * 7.762554e3));
    CHECK(close(f.hydrostatics(3, 3), kRho * 9.81 * 7.791748e5));
    CHECK(f.hydrostatics(0, 0) == 0.0);
    const WamitDatabase t = offrisk::testing::tanker();
    CHECK(close(t.hydrostatics(2, 2), kRho * 9.80665 * 1.022150e4));
  }

  TEST_CASE("the FPSO's exciting forces read as rho g X per metre of amplitude, by frequency and heading") {
    const WamitDatabase db = offrisk::testing::fpso();
    REQUIRE(db.excitation);
    const WaveTransferData& x = *db.excitation;
    CHECK(x.dofs == 6);
    REQUIRE(x.omega.size() == 58);
    REQUIRE(x.heading.size() == 19);
    CHECK(close(x.heading(18), kPi));
    // line 1: "0.105000E+01 0.000000E+00 1 ... 1.071893E+01 1.140451E+01" (surge force)
    const std::complex<double> surge = x.at(57, 0)(0);
    CHECK(close(surge.real(), kRho * 9.81 * 10.71893));
    CHECK(close(surge.imag(), kRho * 9.81 * 11.40451));
    // line 5: "0.105000E+01 0.000000E+00 5 ... -6.946156E+01 -6.530297E+01" (pitch moment, L^3 = 1)
    CHECK(close(x.at(57, 0)(4).real(), kRho * 9.81 * -69.46156));
    CHECK(close(x.at(57, 0)(4).imag(), kRho * 9.81 * -65.30297));
  }

  TEST_CASE("the RM3 run reads as two bodies with the 12 x 12 body-to-body terms") {
    const WamitDatabase db = offrisk::testing::rm3();
    const RadiationData& r = db.radiation;
    CHECK(r.dofs == 12);
    CHECK(r.bodies() == 2);
    CHECK(r.omega.size() == 260);
    CHECK(r.present.count() == 144);
    // line 178: "0.000000E+00 3 9 -1.421456E+02": float heave - spar heave at ω = ∞
    CHECK(close((*r.added_mass_infinite)(2, 8), kRho * -1.421456e2));
    CHECK(close((*r.added_mass_infinite)(8, 2), kRho * -1.420557e2));
    // line 610: "1.047198E+02 3 9 -3.607578E+02 1.294214E+00" (T = 104.7 s is ω = 0.06, the 3rd)
    const double w = 2.0 * kPi / 104.7198;
    CHECK(close(r.omega(2), w, 1e-6));
    CHECK(close(r.added_mass[2](2, 8), kRho * -3.607578e2));
    CHECK(close(r.damping[2](2, 8), kRho * r.omega(2) * 1.294214));
    // the hydrostatics are block diagonal: no restoring between bodies
    CHECK(close(db.hydrostatics(8, 8), kRho * 9.81 * 2.823846e1));
    CHECK(db.hydrostatics(2, 8) == 0.0);
    // line 10 of rm3.3: the spar's heave force at T = 314.16 s, the lowest frequency
    REQUIRE(db.excitation);
    CHECK(close(db.excitation->at(0, 0)(8).real(), kRho * 9.81 * 2.782192e1));
  }

  TEST_CASE("the RM3 run's non-reciprocal A(inf) is refused at the default tolerance, with its line") {
    const std::string path = offrisk::testing::hydro_data("wecsim-rm3/rm3.1");
    const std::string e = error_of([&] { read_wamit_1(path, offrisk::testing::rm3_units()); });
    // the first pair found, (1, 5): line 150 has Ā(1,5) = 674.021, line 194 Ā(5,1) = 468.6916; the
    // later line is reported, the values times ρ = 1025
    CHECK(e == path + ":194: A(inf) is not symmetric: A(1,5) = 690872 but A(5,1) = 480409 (got |A(1,5) - A(5,1)| / "
                      "sqrt(A(1,1) A(5,5)) = 0.151, expected <= 0.02)");
  }

  TEST_CASE("a .4 RAO file scales translations by 1 and rotations by 1/ULEN") {
    const TempText f("rao.4",
                     "  0.100000E+02  0.900000E+02     2  1.0E+00  0.0E+00  1.0E+00  0.0E+00\r\n"
                     "  0.100000E+02  0.900000E+02     4  4.0E-01  9.0E+01  0.0E+00  4.0E-01\r\n"
                     "  0.100000E+02  0.900000E+02     1  0.0E+00  0.0E+00  0.0E+00  0.0E+00\r\n"
                     "  0.100000E+02  0.900000E+02     3  0.0E+00  0.0E+00  0.0E+00  0.0E+00\r\n"
                     "  0.100000E+02  0.900000E+02     5  0.0E+00  0.0E+00  0.0E+00  0.0E+00\r\n"
                     "  0.100000E+02  0.900000E+02     6  0.0E+00  0.0E+00  0.0E+00  0.0E+00\r\n");
    const WaveTransferData r = read_wamit_4(f.path, {kRho, 9.81, 2.0});
    CHECK(close(r.heading(0), kPi / 2.0));
    CHECK(r.at(0, 0)(1).real() == 1.0);
    CHECK(close(r.at(0, 0)(3).imag(), 0.2));
  }

  TEST_CASE("a .9 mean drift file scales forces by rho g L and moments by rho g L^2, and skips the I < 0 rows") {
    std::string text;
    for (int m : {1, 2, 3, 4, 5, 6, -4, -5, -6})
      text += "  0.100000E+02  0.180000E+03  0.180000E+03  " + std::to_string(m) + "  2.0E+00  0.0E+00  " +
              (m == 5 ? "-3.0E+00" : "2.0E+00") + "  1.0E-09\r\n";
    const TempText f("drift.9", text);
    const WaveTransferData d = read_wamit_9(f.path, {kRho, 9.81, 2.0});
    CHECK(d.dofs == 6);
    CHECK(close(d.heading(0), kPi));
    CHECK(close(d.at(0, 0)(0).real(), kRho * 9.81 * 2.0 * 2.0));
    CHECK(close(d.at(0, 0)(4).real(), kRho * 9.81 * 4.0 * -3.0));
    const TempText bad("bidirectional.9", "  0.1E+02  0.0E+00  0.9E+02  1  1.0  0.0  1.0  0.0\n");
    CHECK(error_of([&] { read_wamit_9(bad.path, {}); }) ==
          bad.path + ":1: bidirectional mean drift is not supported (got beta1 = 0, beta2 = 90 deg, expected beta1 = beta2)");
  }

  TEST_CASE("damaged files fail with the file, the line, and what was got and expected") {
    // lines 1-6: a valid one-body file with the pairs (1, 1) and (6, 6) at three periods
    const std::string good = "  -0.1E+01  1  1  1.0E+03\n"
                             "  -0.1E+01  6  6  1.0E+00\n"
                             "  0.0E+00  1  1  2.0E+03\n"
                             "  0.0E+00  6  6  1.0E+00\n"
                             "  0.1E+02  1  1  1.5E+03  2.0E+01\n"
                             "  0.1E+02  6  6  1.0E+00  1.0E+00\n";
    const auto one = [](const std::string& text) {
      const TempText f("bad.1", text);
      const std::string e = error_of([&] { read_wamit_1(f.path, {}); });
      return e.empty() ? e : e.substr(f.path.size());
    };
    const std::string last_66 = "  0.9E+01  6  6  1.0E+00  1.0E+00\n";
    CHECK(one(good + "  0.9E+01  1  1  1.4E+03  2.1E+01\n" + last_66).empty());
    CHECK(one(good + "  0.1E+02  1  1  1.5E+03  2.0E+01\n") ==
          ":7: the pair (I, J) = (1, 1) is given twice for PER = 10 s (got 2 rows, expected 1)");
    CHECK(one(good + "  0.9E+01  1  1  1.4E+03  2.1E+01\n" + last_66 + "  0.1E+02  1  1  1.5E+03  2.0E+01\n") ==
          ":9: PER = 10 s appears again after other rows (got a second block, expected one block, the first at line 5)");
    CHECK(one(good + "  0.9E+01  1  1  nan  2.1E+01\n" + last_66) ==
          ":7: column 4 (A) is not finite (got 'nan', expected a finite number)");
    CHECK(one(good + "  0.9E+01  1  1  1.4E+03\n" + last_66) ==
          ":7: wrong number of columns (got 4, expected 5: PER I J A B)");
    CHECK(one(good + "  0.9E+01  1  x  1.4E+03  2.1E+01\n" + last_66) ==
          ":7: column 3 (J) is not a mode number (got 'x', expected an integer 1…6000)");
    // the last period lacks the (6, 6) row the others have
    CHECK(one(good + "  0.9E+01  1  1  1.4E+03  2.1E+01\n") ==
          ":7: the block of PER = 9 s starting here has no row for (I, J) = (6, 6), which other periods have (got 1 "
          "rows, expected 2)");
    // five modes is no whole body
    CHECK(one("  0.1E+02  1  1  1.5E+03  2.0E+01\n  0.1E+02  5  5  1.5E+03  2.0E+01\n") ==
          ":2: the largest mode number is 5 (got 5, expected a multiple of 6: six modes per body)");
    // an asymmetric A(∞): 5 % off where the default tolerance is 2 %
    CHECK(one("  0.0E+00  1  1  1.0E+03\n  0.0E+00  1  5  1.0E+02\n  0.0E+00  5  1  1.5E+02\n  0.0E+00  5  5  1.0E+03\n"
              "  0.0E+00  6  6  1.0E+00\n  0.1E+02  1  1  1.5E+03  2.0E+01\n  0.1E+02  1  5  1.0E+02  2.0E+01\n"
              "  0.1E+02  5  1  1.0E+02  2.0E+01\n  0.1E+02  5  5  1.5E+03  2.0E+01\n  0.1E+02  6  6  1.0E+00  1.0E+00\n") ==
          ":3: A(inf) is not symmetric: A(1,5) = 102500 but A(5,1) = 153750 (got |A(1,5) - A(5,1)| / sqrt(A(1,1) "
          "A(5,5)) = 0.05, expected <= 0.02)");
    CHECK(error_of([] { read_wamit_1("/nonexistent/x.1", {}); }) ==
          "/nonexistent/x.1:0: cannot open the file (expected a readable WAMIT output file)");
  }

  TEST_CASE("a database whose .hst has another mode count than its .1 is refused") {
    const TempText one("db.1", "  0.0E+00  1  1  1.0E+03\n  0.0E+00  6  6  1.0E+00\n  0.1E+02  1  1  1.0E+03  1.0E+00\n"
                               "  0.1E+02  6  6  1.0E+00  1.0E+00\n");
    const std::string stem = one.path.substr(0, one.path.size() - 2);
    const TempText hst(TempText::Exact{}, stem + ".hst", "  1  1  0.0E+00\n  12  12  1.0E+00\n");
    CHECK(error_of([&] { read_wamit(stem, {}); }) == stem + ".hst:0: the mode count differs from the .1 file's (got 12, expected 6)");
  }

  TEST_CASE("damaged .3 and .hst files fail with file and line") {
    {
      const TempText f("bad.hst", "  1  1  0.0E+00\n  6  6  1.0E+00  2.0\n");
      CHECK(error_of([&] { read_wamit_hst(f.path, {}); }) ==
            f.path + ":2: wrong number of columns (got 4, expected 3: I J C)");
    }
    {
      // heading 90° is missing at PER = 9 s
      std::string text;
      for (const char* per : {"10.0", "9.0"})
        for (const char* beta : {"0.0", "90.0"}) {
          if (std::string(per) == "9.0" && std::string(beta) == "90.0") continue;
          for (int m = 1; m <= 6; ++m)
            text += std::string(per) + " " + beta + " " + std::to_string(m) + " 1.0 0.0 1.0 0.0\n";
        }
      const TempText f("bad.3", text);
      CHECK(error_of([&] { read_wamit_3(f.path, {}); }) ==
            f.path + ":18: some (period, heading) pair has no rows (got 3 blocks, expected 2 periods x 2 headings = 4)");
    }
  }
}
