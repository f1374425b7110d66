#include "engine/analysis/limits.h"

#include <Eigen/Dense>
#include <cmath>
#include <limits>

namespace msd::analysis {

Eigen::Matrix2d SubstepMap(IntegratorKind kind, double k, double c) {
  Eigen::Matrix2d a;
  switch (kind) {
    case IntegratorKind::kMsd:
    case IntegratorKind::kSymplecticEuler:
      a << 2 - k - c, -(1 - c), 1, 0;
      break;
    case IntegratorKind::kCentredDamping:
      // Predictor x~ by the report's scheme, then damping on (x~ - x[n-1]) / 2.
      a << 2 - k - c * (2 - k - c) / 2, -(1 - c + c * c / 2), 1, 0;
      break;
    case IntegratorKind::kVelocityVerlet:
      a << 1 - k / 2, 1 - c / 2, -k + k * k / 4 + c * k / 2, 1 - c - k / 2 + k * c / 4 + c * c / 2;
      break;
    case IntegratorKind::kRk4: {
      Eigen::Matrix2d z;
      z << 0, 1, -k, -c;
      const Eigen::Matrix2d z2 = z * z;
      a = Eigen::Matrix2d::Identity() + z + z2 / 2 + z2 * z / 6 + z2 * z2 / 24;
      break;
    }
  }
  return a;
}

double SpectralRadius(IntegratorKind kind, double k, double c) {
  const Eigen::Matrix2d a = SubstepMap(kind, k, c);
  const double t = a.trace(), det = a.determinant();
  const double disc = t * t - 4 * det;
  if (disc < 0) return std::sqrt(det);
  const double s = std::sqrt(disc);
  return std::max(std::abs(t + s), std::abs(t - s)) / 2;
}

double StiffnessLimit(IntegratorKind kind, int substeps, double dOverM) {
  const double h = 1.0 / substeps;
  const double c = h * dOverM;
  auto stable = [&](double kOverM) { return SpectralRadius(kind, h * h * kOverM, c) <= 1 + 1e-12; };
  const double step = 1e-3 / (h * h);
  double lo = 0;
  if (!stable(step * 1e-3)) return 0;
  double hi = step;
  while (stable(hi)) {
    lo = hi;
    hi += step;
    if (hi > 64 / (h * h)) return std::numeric_limits<double>::infinity();
  }
  for (int i = 0; i < 60; ++i) {
    const double mid = (lo + hi) / 2;
    (stable(mid) ? lo : hi) = mid;
  }
  return lo;
}

double StiffnessLimitClosedForm(IntegratorKind kind, int substeps, double dOverM) {
  const double s = substeps, c = dOverM / s;
  if (c >= 2) return 0;
  switch (kind) {
    case IntegratorKind::kMsd:
    case IntegratorKind::kSymplecticEuler:
      return (4 - 2 * c) * s * s;
    case IntegratorKind::kCentredDamping:
      return (4 - 2 * c + c * c) / (1 - c / 2) * s * s;
    case IntegratorKind::kVelocityVerlet:
      return (4 - 2 * c + c * c) * s * s;
    case IntegratorKind::kRk4:
      return c == 0 ? 8 * s * s : std::numeric_limits<double>::quiet_NaN();
  }
  return std::numeric_limits<double>::quiet_NaN();
}

}  // namespace msd::analysis
