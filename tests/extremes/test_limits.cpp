// The stability limits of every integrator: derived (engine/analysis/limits.h), checked
// against the closed forms, against the model's measured roots, and just under and just
// over the limit on the engine itself (docs/accuracy.md "Stability limits").
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <complex>

#include "engine/analysis/accuracy.h"
#include "engine/analysis/fit.h"
#include "engine/analysis/limits.h"
#include "engine/stability.h"
#include "extremes_util.h"

namespace msd::analysis {
namespace {

constexpr IntegratorKind kAll[] = {IntegratorKind::kMsd, IntegratorKind::kCentredDamping,
                                   IntegratorKind::kSymplecticEuler,
                                   IntegratorKind::kVelocityVerlet, IntegratorKind::kRk4};

TEST(Limits, BisectionMatchesClosedForms) {
  for (IntegratorKind kind : kAll)
    for (int s : {1, 2, 4, 8})
      for (double c : {0.0, 0.1, 0.5, 1.0, 1.5}) {
        const double closed = StiffnessLimitClosedForm(kind, s, c * s);
        if (std::isnan(closed)) continue;  // damped RK4: numerical only
        EXPECT_NEAR(StiffnessLimit(kind, s, c * s), closed, 1e-7 * closed)
            << IntegratorName(kind) << " S=" << s << " hD/M=" << c;
      }
  // The report's scheme: K/M + 2D/M < 4 (stability.h), and RK4's 2√2 on the imaginary axis.
  EXPECT_NEAR(StiffnessLimit(IntegratorKind::kMsd, 1, 0.3), 3.4, 1e-9);
  EXPECT_NEAR(StiffnessLimit(IntegratorKind::kRk4, 1, 0.0), 8.0, 1e-9);
  EXPECT_NEAR(StiffnessLimit(IntegratorKind::kMsd, 4, 0.0), 64.0, 1e-9);
  // Damped RK4 grows more tolerant, then less: a value to document, not a closed form.
  EXPECT_GT(StiffnessLimit(IntegratorKind::kRk4, 1, 0.2), 7.5);
}

// The roots of the model's own trajectory equal those of the derived map: the derivations
// describe this code's schemes exactly, not textbook ones.
TEST(Limits, MeasuredRootsMatchTheDerivedMap) {
  for (IntegratorKind kind : kAll)
    for (int s : {1, 2, 4})
      for (auto [k, d] : {std::pair{0.01, 0.0}, {0.5, 0.05}, {2.0, 0.2}, {3.5, 0.1}}) {
        if (StiffnessLimit(kind, s, d) <= k) continue;
        Model<double> m = OscillatorBank<double>(kind, s, {{k, d}}, 0.01);
        std::vector<double> x(4000);
        for (double& v : x) v = m.Masses().Position(1, 0), m.Step();
        const OscillationFit fit =
            FitOscillation(std::span<const double>(x.data(), UsefulLength(x, 1e-9 * 0.01)));
        const double h = 1.0 / s;
        Eigen::Matrix2d tick = Eigen::Matrix2d::Identity();
        for (int i = 0; i < s; ++i) tick = SubstepMap(kind, h * h * k, h * d) * tick;
        const std::complex<double> z = Eigen::EigenSolver<Eigen::Matrix2d>(tick).eigenvalues()(0);
        ASSERT_TRUE(fit.oscillates) << IntegratorName(kind);
        EXPECT_NEAR(fit.omega, std::abs(std::arg(z)), 1e-8)
            << IntegratorName(kind) << " S=" << s << " K=" << k << " D=" << d;
        EXPECT_NEAR(fit.radius, std::abs(z), 1e-9)
            << IntegratorName(kind) << " S=" << s << " K=" << k << " D=" << d;
      }
}

// An oscillator started at rest at 1e-4 from its anchor 1 away: the peak over the last
// quarter of the run against the peak over the first (bounded: <= 1), and the peak over the
// whole run against the start (growing: past 1e3 before the mass reaches its anchor, where
// the 1-D length |x + 1| folds and would bound it).
template <typename S>
double Growth(IntegratorKind kind, int s, double k, double d, int ticks, bool* guarded,
              double* peak) {
  Model<S> m = OscillatorBank<S>(kind, s, {{k, d}}, 1e-4);
  double first = 0, last = 0;
  *peak = 0;
  for (int t = 0; t < ticks; ++t) {
    const double x = std::abs(double(m.Masses().Position(1, 0)));
    if (t < ticks / 4) first = std::max(first, x);
    if (t >= 3 * ticks / 4) last = std::max(last, x);
    *peak = std::max(*peak, x / 1e-4);
    m.Step();
  }
  *guarded = m.GuardEvents() > 0;
  return last / first;
}

TEST(Limits, JustUnderIsBoundedJustOverGrows) {
  for (IntegratorKind kind : kAll)
    for (int s : {1, 2, 8})
      for (double d : {0.0, 0.05, 0.3}) {
        const double limit = StiffnessLimit(kind, s, d);
        bool guarded = false;
        double peak = 0;
        const std::string what = std::string(IntegratorName(kind)) + " S=" + std::to_string(s) +
                                 " D/M=" + std::to_string(d) + " limit " + std::to_string(limit);
        EXPECT_LE(Growth<double>(kind, s, limit * (1 - 1e-3), d, 20000, &guarded, &peak),
                  1.0 + 1e-3)
            << what;
        EXPECT_FALSE(guarded) << what;
        EXPECT_LT(peak, 1e3) << what;
        Growth<double>(kind, s, limit * (1 + 1e-2), d, 20000, &guarded, &peak);
        EXPECT_TRUE(guarded || peak > 1e3) << what << ": peak " << peak;
      }
}

// The load-time check of stability.h agrees with the derived limit of the report's scheme.
TEST(Limits, CheckStabilityWarnsExactlyOverTheLimit) {
  for (double d : {0.0, 0.5, 1.0}) {
    const double limit = StiffnessLimit(IntegratorKind::kMsd, 1, d);
    Model<double> under =
        OscillatorBank<double>(IntegratorKind::kMsd, 1, {{limit * 0.999, d}}, 0.01);
    Model<double> over =
        OscillatorBank<double>(IntegratorKind::kMsd, 1, {{limit * 1.001, d}}, 0.01);
    EXPECT_TRUE(CheckStability(under).empty());
    ASSERT_EQ(CheckStability(over).size(), 1u);
    EXPECT_GE(CheckStability(over)[0].margin, 4.0);
  }
}

}  // namespace
}  // namespace msd::analysis
