// State-space fit of retardation functions: ERA poles, least-squares residues, order by
// error (see state_space.hpp for the method and its sources).
#include "hydro/state_space.hpp"

#include <Eigen/Dense>
#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <complex>
#include <stdexcept>

namespace offrisk::hydro {
namespace {

/// Poles closer to the imaginary axis than this [1/s] are treated as undamped and moved
/// to it: a 1e-4 1/s decay is a 10 000 s time constant, far beyond any kernel.
constexpr double kMinDecay = 1e-4;
/// |Im λ| below this [rad/s] is a real pole.
constexpr double kRealPole = 1e-9;

struct Fit {
  std::vector<RadiationPole> poles;
  double error = 1.0;
  int states = 0;
};

/// Residues by least squares for a pole set; returns the fit and its error.
Fit fit_residues(const std::vector<std::complex<double>>& lambdas, const Eigen::VectorXd& h, double dt) {
  Fit fit;
  std::vector<std::pair<double, double>> basis;  // (σ, ω); ω = 0 for a real pole
  for (const auto& l : lambdas) {
    if (l.imag() < -kRealPole) continue;  // the conjugate of a pair already taken
    basis.emplace_back(std::min(l.real(), -kMinDecay), std::abs(l.imag()) < kRealPole ? 0.0 : l.imag());
  }
  int columns = 0;
  for (const auto& b : basis) columns += b.second == 0.0 ? 1 : 2;
  if (columns == 0) return fit;
  Eigen::MatrixXd phi(h.size(), columns);
  for (Eigen::Index m = 0; m < h.size(); ++m) {
    const double t = static_cast<double>(m) * dt;
    int c = 0;
    for (const auto& [s, w] : basis) {
      const double e = std::exp(s * t);
      if (w == 0.0) {
        phi(m, c++) = e;
      } else {
        phi(m, c++) = e * std::cos(w * t);
        phi(m, c++) = e * std::sin(w * t);
      }
    }
  }
  const Eigen::VectorXd coeff = phi.colPivHouseholderQr().solve(h);
  const double norm = h.norm();
  fit.error = norm > 0.0 ? (phi * coeff - h).norm() / norm : 0.0;
  if (!std::isfinite(fit.error)) fit.error = 1.0;
  int c = 0;
  for (const auto& [s, w] : basis) {
    RadiationPole p;
    p.sigma = s;
    p.omega = w;
    p.pair = w != 0.0;
    p.alpha = coeff(c++);
    if (p.pair) p.beta = coeff(c++);
    fit.states += p.pair ? 2 : 1;
    fit.poles.push_back(p);
  }
  return fit;
}

}  // namespace

StateSpaceRadiation fit_state_space(const RetardationKernel& kernel, const StateSpaceOptions& o) {
  if (!(o.relative_error > 0.0) || o.min_order < 1 || o.max_order < o.min_order || o.hankel_samples < 8)
    throw std::invalid_argument("state-space options: need relative_error > 0, 1 <= min_order <= max_order, "
                                "hankel_samples >= 8");
  const int n = kernel.dofs;
  StateSpaceRadiation ss;
  ss.dofs = n;
  ss.order.setZero(n, n);
  ss.error.setZero(n, n);

  // the scale each entry is judged negligible against: largest diagonal peak of its kind
  Eigen::VectorXd peak(n);
  for (int i = 0; i < n; ++i) peak(i) = kernel.values.row(i + n * i).cwiseAbs().maxCoeff();
  double kind_peak[2] = {0.0, 0.0};
  for (int i = 0; i < n; ++i) kind_peak[is_rotation(i) ? 1 : 0] = std::max(kind_peak[is_rotation(i) ? 1 : 0], peak(i));

  const int samples = kernel.samples();
  const int stride = std::max(1, samples / o.hankel_samples);
  const double delta = stride * kernel.time_step;
  const int m_hankel = (samples - 1) / stride + 1;  // decimated samples
  const int rows = (m_hankel - 1) / 2, cols = m_hankel - 1 - rows;

  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      if (!kernel.active(i, j)) continue;
      const Eigen::VectorXd h = kernel.values.row(i + n * j).transpose();
      const double scale = std::sqrt(kind_peak[is_rotation(i) ? 1 : 0] * kind_peak[is_rotation(j) ? 1 : 0]);
      if (h.cwiseAbs().maxCoeff() <= o.negligible * scale) continue;

      // Hankel matrices of the decimated samples and the SVD of the first
      Eigen::MatrixXd h0(rows, cols), h1(rows, cols);
      for (int a = 0; a < rows; ++a)
        for (int b = 0; b < cols; ++b) {
          h0(a, b) = h((a + b) * stride);
          h1(a, b) = h((a + b + 1) * stride);
        }
      const Eigen::BDCSVD<Eigen::MatrixXd> svd(h0, Eigen::ComputeThinU | Eigen::ComputeThinV);
      const Eigen::VectorXd& sv = svd.singularValues();

      Fit best;
      int best_mirrored = 0;
      for (int r = o.min_order; r <= o.max_order && r <= std::min(rows, cols); r += (r == 1 ? 1 : 2)) {
        if (sv(r - 1) <= sv(0) * 1e-14) break;  // no more information in the data
        const Eigen::VectorXd s_inv_half = sv.head(r).cwiseSqrt().cwiseInverse();
        const Eigen::MatrixXd ad = s_inv_half.asDiagonal() * svd.matrixU().leftCols(r).transpose() * h1 *
                                   svd.matrixV().leftCols(r) * s_inv_half.asDiagonal();
        const Eigen::EigenSolver<Eigen::MatrixXd> eig(ad, false);
        std::vector<std::complex<double>> lambdas;
        int mirrored = 0;
        for (Eigen::Index k = 0; k < eig.eigenvalues().size(); ++k) {
          const std::complex<double> ld = eig.eigenvalues()(k);
          if (std::abs(ld) == 0.0) continue;  // a pole at -∞: contributes nothing after t = 0
          std::complex<double> l = std::log(ld) / delta;
          if (l.real() >= 0.0) {
            l = {-std::max(std::abs(l.real()), kMinDecay), l.imag()};
            ++mirrored;
          }
          lambdas.push_back(l);
        }
        Fit fit = fit_residues(lambdas, h, kernel.time_step);
        if (fit.error < best.error) {
          best = std::move(fit);
          best_mirrored = mirrored;
        }
        if (best.error <= o.relative_error) break;
      }
      for (RadiationPole& p : best.poles) {
        p.input = j;
        p.output = i;
        ss.poles.push_back(p);
      }
      ss.order(i, j) = best.states;
      ss.error(i, j) = best.error;
      ss.states += best.states;
      ss.mirrored += best_mirrored;
    }
  std::stable_sort(ss.poles.begin(), ss.poles.end(),
                   [](const RadiationPole& a, const RadiationPole& b) { return a.input < b.input; });
  return ss;
}

Eigen::MatrixXd impulse_response(const StateSpaceRadiation& ss, double t) {
  Eigen::MatrixXd k = Eigen::MatrixXd::Zero(ss.dofs, ss.dofs);
  for (const RadiationPole& p : ss.poles) {
    const double e = std::exp(p.sigma * t);
    k(p.output, p.input) += p.pair ? e * (p.alpha * std::cos(p.omega * t) + p.beta * std::sin(p.omega * t)) : e * p.alpha;
  }
  return k;
}

}  // namespace offrisk::hydro
