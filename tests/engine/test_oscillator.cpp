// The analytic damped oscillator (report eqs. 3.15-3.16) for each integrator: a mass M on a
// spring-damper K, D to a fixed mass. The continuous system rings at ωd = sqrt(K/M - α²) and
// decays at α = D/2M (Te = 1). Each scheme is checked twice: against its own exact discrete
// roots (tight: this is what the code must compute), and against eq. 3.16 within the
// truncation error of that scheme, derived below.
#include <array>
#include <cmath>
#include <complex>
#include <string>
#include <tuple>

#include "tests/engine/test_util.h"

namespace msd::test {
namespace {

using Mat = std::array<double, 4>;  // row major 2x2

Mat Mul(const Mat& a, const Mat& b) {
  return {a[0] * b[0] + a[1] * b[2], a[0] * b[1] + a[1] * b[3], a[2] * b[0] + a[3] * b[2],
          a[2] * b[1] + a[3] * b[3]};
}

// One substep of h of each scheme on the oscillator x'' = -w x - c v (w = K/M, c = D/M), as a
// linear map of its state, written from the scheme's definition (engine/defs.h), not the code.
// State is (x[n], x[n-1]) for the position schemes and (x, v) for the velocity schemes.
Mat SubstepMatrix(IntegratorKind kind, double w, double c, double h) {
  auto columns = [](auto f) {
    const auto [a, b] = f(1.0, 0.0);
    const auto [e, g] = f(0.0, 1.0);
    return Mat{a, e, b, g};
  };
  using P = std::pair<double, double>;
  switch (kind) {
    case IntegratorKind::kMsd:  // eq. 4.5 with Te = h, damping on (L[n] - L[n-1]) / h
      return columns([&](double x, double xp) {
        return P{(2 - h * h * w - h * c) * x - (1 - h * c) * xp, x};
      });
    case IntegratorKind::kCentredDamping:  // predictor, then damping on (x~[n+1] - x[n-1]) / 2h
      return columns([&](double x, double xp) {
        const double xt = (2 - h * h * w - h * c) * x - (1 - h * c) * xp;
        const double v0 = (xt - xp) / (2 * h);
        return P{2 * x - xp - h * h * (w * x + c * v0), x};
      });
    case IntegratorKind::kSymplecticEuler:  // v += h a(x, v); x += h v
      return columns([&](double x, double v) {
        const double v1 = v + h * (-w * x - c * v);
        return P{x + h * v1, v1};
      });
    case IntegratorKind::kVelocityVerlet:  // damping of a' on the predicted speed v + h a
      return columns([&](double x, double v) {
        const double a0 = -w * x - c * v;
        const double x1 = x + h * v + 0.5 * h * h * a0;
        const double a1 = -w * x1 - c * (v + h * a0);
        return P{x1, v + 0.5 * h * (a0 + a1)};
      });
    case IntegratorKind::kRk4:
      return columns([&](double x, double v) {
        auto f = [&](double px, double pv) { return P{pv, -w * px - c * pv}; };
        const P k1 = f(x, v);
        const P k2 = f(x + h / 2 * k1.first, v + h / 2 * k1.second);
        const P k3 = f(x + h / 2 * k2.first, v + h / 2 * k2.second);
        const P k4 = f(x + h * k3.first, v + h * k3.second);
        return P{x + h / 6 * (k1.first + 2 * k2.first + 2 * k3.first + k4.first),
                 v + h / 6 * (k1.second + 2 * k2.second + 2 * k3.second + k4.second)};
      });
  }
  return {};
}

// The exact recurrence of one tick: p = trace, q = -det of the substep matrix to the power S.
DiscreteFit ExactRecurrence(IntegratorKind kind, double w, double c, int substeps) {
  const Mat a = SubstepMatrix(kind, w, c, 1.0 / substeps);
  Mat m{1, 0, 0, 1};
  for (int s = 0; s < substeps; ++s) m = Mul(a, m);
  return {m[0] + m[3], -(m[0] * m[3] - m[1] * m[2])};
}

struct Bound {
  double frequency, decay;  // relative errors against eq. 3.16
};

// Leading truncation errors, with ε = h ω0 and a = h α per substep (series of the exact roots
// above, checked against them numerically); a 1.2-1.5 margin covers the next order.
//  - msd and symplectic Euler share z² - (2 - ε² - 2a) z + (1 - 2a): |z|² = 1 - 2a exactly,
//    so the decay is too fast by a (first order: backward-difference damping, eq. 4.10), and
//    cos θ = 1 - (ε² - a² + aε²)/2 puts the frequency high by a/2 + ε²/24.
//  - centred damping: frequency high by ε²/24, decay off by -(2/3) a² (second order).
//  - velocity Verlet: frequency high by ε²/24; the damping of a' on the predicted speed makes
//    the decay fast by ε²/4.
//  - RK4: frequency low by ε⁴/120; undamped |z|² = 1 - ε⁶/72 adds ε⁶/144 per step to the
//    decay, that is ε⁵/(144 ζ) relative, plus an O(ε⁴) term.
Bound Tolerance(IntegratorKind kind, double eps, double a, double zeta) {
  const double e2 = eps * eps, floor = 1e-7;  // floor: what the fit resolves
  switch (kind) {
    case IntegratorKind::kMsd:
    case IntegratorKind::kSymplecticEuler:
      return {1.2 * (a / 2 + e2 / 24) + floor, 1.2 * a + floor};
    case IntegratorKind::kCentredDamping:
      return {1.2 * e2 / 24 + floor, a * a + floor};
    case IntegratorKind::kVelocityVerlet:
      return {1.2 * e2 / 24 + floor, 1.2 * e2 / 4 + floor};
    case IntegratorKind::kRk4:
      return {1.5 * e2 * e2 / 120 + floor, e2 * e2 / 20 + std::pow(eps, 5) / (144 * zeta) + floor};
  }
  return {};
}

const char* Name(IntegratorKind k) {
  switch (k) {
    case IntegratorKind::kMsd:
      return "Msd";
    case IntegratorKind::kCentredDamping:
      return "Centred";
    case IntegratorKind::kSymplecticEuler:
      return "SymplecticEuler";
    case IntegratorKind::kVelocityVerlet:
      return "Verlet";
    case IntegratorKind::kRk4:
      return "Rk4";
  }
  return "?";
}

using Case = std::tuple<IntegratorKind, int, double>;  // scheme, substeps, K/M

class DampedOscillator : public ::testing::TestWithParam<Case> {};

TEST_P(DampedOscillator, FrequencyAndDecayMatchSchemeAndEq316) {
  const auto [kind, substeps, kOverM] = GetParam();
  const double m = 2.0, zeta = 0.02;
  const double omega0 = std::sqrt(kOverM), alpha = zeta * omega0;
  const double k = kOverM * m, d = 2 * alpha * m;  // α = μ/2m
  Model<double> model = Oscillator<double>(k, d, m, kind, substeps);
  const int ticks = std::min(4000, static_cast<int>(5 / alpha));
  const DiscreteFit fit = FitRecurrence(Trace(model, 1, 0, ticks));

  // The scheme, exactly.
  const DiscreteFit exact = ExactRecurrence(kind, kOverM, 2 * alpha, substeps);
  EXPECT_NEAR(fit.p, exact.p, 1e-10);  // the fit itself is good to ~1e-11 at small θ
  EXPECT_NEAR(fit.q, exact.q, 1e-10);
  EXPECT_NEAR(fit.Pulsation() / exact.Pulsation(), 1.0, 1e-9);
  EXPECT_NEAR(fit.DecayRate() / exact.DecayRate(), 1.0, 1e-7);

  // Eq. 3.16: ωd = sqrt(ω0² - α²), decay time 1/α.
  const double omegaD = std::sqrt(kOverM - alpha * alpha);
  const double h = 1.0 / substeps;
  const Bound tol = Tolerance(kind, h * omega0, h * alpha, zeta);
  EXPECT_LE(std::abs(fit.Pulsation() / omegaD - 1), tol.frequency)
      << "pulsation " << fit.Pulsation() << " vs " << omegaD;
  const double decayTime = 1 / fit.DecayRate();
  EXPECT_LE(std::abs(1 / (decayTime * alpha) - 1), tol.decay)
      << "decay time " << decayTime << " vs " << 1 / alpha;
}

std::string CaseName(const ::testing::TestParamInfo<Case>& info) {
  const auto [kind, substeps, kOverM] = info.param;
  return std::string(Name(kind)) + "_substeps" + std::to_string(substeps) + "_KM1e" +
         std::to_string(static_cast<int>(std::lround(std::log10(kOverM)))).substr(1);
}

INSTANTIATE_TEST_SUITE_P(
    AllSchemes, DampedOscillator,
    ::testing::Combine(::testing::Values(IntegratorKind::kMsd, IntegratorKind::kCentredDamping,
                                         IntegratorKind::kSymplecticEuler,
                                         IntegratorKind::kVelocityVerlet, IntegratorKind::kRk4),
                       ::testing::Values(1, 4), ::testing::Values(1e-3, 1e-2, 0.1)),
    CaseName);

// The report's scheme, sample by sample, against its exact discrete response: the roots of
// z² - (2 - K/M - D/M) z + (1 - D/M) give e[n] = A r^n cos(θ n + φ), with A and φ set by
// e[0] = e[-1] = 1 (released at rest).
TEST(DampedOscillator, MsdSchemeIsItsExactDiscreteResponse) {
  for (double kOverM : {1e-3, 1e-2, 0.1, 1.0}) {
    const double m = 3.0, k = kOverM * m, d = 0.05 * std::sqrt(kOverM) * m;
    const double b = 2 - k / m - d / m, c = 1 - d / m;
    const std::complex<double> z = b / 2 + std::sqrt(std::complex<double>(b * b / 4 - c));
    const double r = std::abs(z), theta = std::arg(z);
    const double phi = std::atan((r - std::cos(theta)) / std::sin(theta));
    const double amp = 1 / std::cos(phi);
    Model<double> model = Oscillator<double>(k, d, m);
    const auto x = Trace(model, 1, 0, 3000);
    double worst = 0;
    for (size_t n = 0; n < x.size(); ++n) {
      const double e = amp * std::pow(r, static_cast<double>(n)) *
                       std::cos(theta * static_cast<double>(n) + phi);
      worst = std::max(worst, std::abs(x[n] - e));
    }
    EXPECT_LT(worst, 1e-11) << "K/M = " << kOverM;
  }
}

// Zero crossings, independently of the fit: the undamped scheme's period is 2π/θ with
// 2 cos θ = 2 - K/M, not 2π/ω0.
TEST(DampedOscillator, MsdZeroCrossingsGiveTheDiscretePeriod) {
  const double kOverM = 0.1, theta = std::acos(1 - kOverM / 2);
  Model<double> model = Oscillator<double>(kOverM, 0.0, 1.0);
  const auto x = Trace(model, 1, 0, 5000);
  std::vector<double> crossings;
  for (size_t n = 1; n < x.size(); ++n)
    if ((x[n - 1] > 0) != (x[n] > 0))
      crossings.push_back(static_cast<double>(n - 1) + x[n - 1] / (x[n - 1] - x[n]));
  ASSERT_GT(crossings.size(), 100u);
  const double halfPeriod = (crossings.back() - crossings.front()) / (crossings.size() - 1);
  EXPECT_NEAR(2 * halfPeriod, 2 * M_PI / theta, 1e-3);
  EXPECT_GT(std::abs(2 * halfPeriod - 2 * M_PI / std::sqrt(kOverM)), 0.05);  // not continuous
}

}  // namespace
}  // namespace msd::test
