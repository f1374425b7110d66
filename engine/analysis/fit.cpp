#include "engine/analysis/fit.h"

#include <Eigen/Dense>
#include <cmath>
#include <vector>

namespace msd::analysis {

OscillationFit FitOscillation(std::span<const double> x) {
  OscillationFit fit;
  const Eigen::Index n = static_cast<Eigen::Index>(x.size()) - 2;
  if (n < 6) return fit;
  // Columns x[n+1] and -x[n] are nearly collinear at low frequency (condition ~ 1/θ²), so
  // solve by QR rather than the normal equations.
  Eigen::MatrixXd a(n, 2);
  Eigen::VectorXd y(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    a(i, 0) = x[i + 1];
    a(i, 1) = -x[i];
    y(i) = x[i + 2];
  }
  const Eigen::Vector2d c = a.colPivHouseholderQr().solve(y);
  const double sum = c(0), product = c(1);  // z^2 - sum z + product
  const double rmsX = std::sqrt(y.squaredNorm() / static_cast<double>(n));
  fit.residual =
      rmsX > 0 ? std::sqrt((a * c - y).squaredNorm() / static_cast<double>(n)) / rmsX : 0.0;
  if (product <= 0 || sum * sum >= 4 * product) {
    // Real roots: report the larger one's modulus.
    const double disc = std::sqrt(std::max(0.0, sum * sum - 4 * product));
    fit.radius = std::max(std::abs((sum + disc) / 2), std::abs((sum - disc) / 2));
    return fit;
  }
  fit.oscillates = true;
  fit.radius = std::sqrt(product);
  fit.omega = std::acos(sum / (2 * fit.radius));
  return fit;
}

std::size_t UsefulLength(std::span<const double> x, double threshold) {
  std::size_t last = 0;
  for (std::size_t i = 0; i < x.size(); ++i)
    if (std::abs(x[i]) >= threshold) last = i + 1;
  return std::min(x.size(), std::max<std::size_t>(last, 8));
}

double ZeroCrossingOmega(std::span<const double> x) {
  std::vector<double> t;
  for (std::size_t i = 1; i < x.size(); ++i)
    if ((x[i - 1] < 0) != (x[i] < 0) && x[i] != x[i - 1])
      t.push_back(static_cast<double>(i - 1) + x[i - 1] / (x[i - 1] - x[i]));
  if (t.size() < 3) return 0;
  // Least squares t_j = t0 + j * halfPeriod.
  const double m = static_cast<double>(t.size());
  double sj = 0, st = 0, sjj = 0, sjt = 0;
  for (std::size_t j = 0; j < t.size(); ++j) {
    const double dj = static_cast<double>(j);
    sj += dj, st += t[j], sjj += dj * dj, sjt += dj * t[j];
  }
  const double halfPeriod = (m * sjt - sj * st) / (m * sjj - sj * sj);
  return M_PI / halfPeriod;
}

}  // namespace msd::analysis
