// Descriptors (§4.5.3, §5.2) against hand computation, and the tuning helpers (tuning.h)
// against what the scheme then does.
#include <cmath>

#include "engine/descriptors.h"
#include "engine/tuning.h"
#include "tests/engine/test_util.h"

namespace msd::test {
namespace {

TEST(Descriptors, MeanAndStdOfPositionsSpeedsForcesAndLengths) {
  Model<double> m(2);
  m.AddMass(Mass(1, true, {1, 0}));
  m.AddMass(Mass(1, true, {2, 3}));
  m.AddMass(Mass(1, true, {6, 0}));
  m.AddLink(Link(0, 1, 0, 0));  // length √10
  m.AddLink(Link(1, 2, 0, 0));  // length 5
  // Positions on x: 1, 2, 6: mean 3, population std sqrt((4 + 1 + 9) / 3).
  Statistic s = MassStatistic(m, MassQuantity::kPosition, 0);
  EXPECT_DOUBLE_EQ(s.mean, 3.0);
  EXPECT_DOUBLE_EQ(s.stddev, std::sqrt(14.0 / 3));
  const int sub[] = {0, 2};
  s = MassStatistic(m, MassQuantity::kPosition, 0, sub);
  EXPECT_DOUBLE_EQ(s.mean, 3.5);
  EXPECT_DOUBLE_EQ(s.stddev, 2.5);
  s = LengthStatistic(m);
  EXPECT_DOUBLE_EQ(s.mean, (std::sqrt(10.0) + 5) / 2);
  EXPECT_DOUBLE_EQ(s.stddev, (5 - std::sqrt(10.0)) / 2);
  // Speeds -1, 0, 2 on y; forces 4, -2, 1 on x (free masses: the force is the message).
  m.SetSpeed(0, 1, -1);
  m.SetSpeed(2, 1, 2);
  m.AddForce(0, 0, 4);
  m.AddForce(1, 0, -2);
  m.AddForce(2, 0, 1);
  m.Step();
  s = MassStatistic(m, MassQuantity::kSpeed, 1);
  EXPECT_NEAR(s.mean, 1.0 / 3, 1e-12);
  EXPECT_NEAR(s.stddev, std::sqrt((16.0 / 9 + 1.0 / 9 + 25.0 / 9) / 3), 1e-12);
  s = MassStatistic(m, MassQuantity::kForce, 0);
  EXPECT_NEAR(s.mean, 1.0, 1e-12);
  EXPECT_NEAR(s.stddev, std::sqrt((9.0 + 9 + 0) / 3), 1e-12);
  // Speed on x after the forces: F/M.
  s = MassStatistic(m, MassQuantity::kSpeed, 0, sub);
  EXPECT_NEAR(s.mean, 2.5, 1e-12);
}

TEST(Descriptors, OrientedLinkLengthsAreProjected) {
  Model<double> m(3);
  m.AddMass(Mass(1, true, {3, 4, 12}));
  m.AddMass(Mass(1, false, {0, 0, 0}));
  m.AddLink(Link(0, 1, 0, 0, LinkKind::kTangential, {0, 0, 1}));  // 12
  m.AddLink(Link(0, 1, 0, 0, LinkKind::kNormal, {0, 0, 1}));      // 5
  m.AddLink(Link(0, 1, 0, 0));                                    // 13
  EXPECT_DOUBLE_EQ(LengthStatistic(m).mean, 10.0);
  EXPECT_DOUBLE_EQ(m.Links().Length(0), 12.0);
  EXPECT_DOUBLE_EQ(m.Links().Length(1), 5.0);
  EXPECT_DOUBLE_EQ(m.Links().Length(2), 13.0);
}

TEST(Tuning, StiffnessForFrequencyIsExactForTheScheme) {
  const double rate = 1000, mass = 3;
  for (double hz : {5.0, 50.0, 220.0, 400.0}) {
    const double k = tuning::StiffnessForFrequency(hz, mass, rate);
    Model<double> m = Oscillator<double>(k, 0, mass);
    const DiscreteFit fit = FitRecurrence(Trace(m, 1, 0, 4000));
    EXPECT_NEAR(fit.Pulsation() * rate / (2 * M_PI), hz, 1e-8 * hz) << hz;
    EXPECT_NEAR(tuning::FrequencyForStiffness(k, mass, rate), hz, 1e-9 * hz);
    // The continuous ω² M would be off by (ωTe)²/12 at first order: measurably so at 400 Hz.
    if (hz == 400.0) {
      EXPECT_GT(std::abs(k - std::pow(2 * M_PI * hz / rate, 2) * mass), 0.1 * k);
    }
  }
}

TEST(Tuning, DampingForDecayTimeGivesThatDecayTime) {
  const double rate = 250, mass = 2;
  for (double tau : {0.05, 0.5, 4.0}) {
    const double d = tuning::DampingForDecayTime(tau, mass, rate);
    const double k = tuning::StiffnessForFrequency(10, mass, rate);
    Model<double> m = Oscillator<double>(k, d, mass);
    const DiscreteFit fit = FitRecurrence(Trace(m, 1, 0, 2000));
    EXPECT_NEAR(1 / (fit.DecayRate() * rate), tau, 1e-7 * tau) << tau;
  }
}

TEST(Tuning, DampingForRatioIsTheContinuousOne) {
  // ζ = μ / (2 sqrt(k m)) (eq. 3.15-3.16): at ζ = 1 the continuous system is critical.
  const double k = 0.01, m = 4;
  const double d = tuning::DampingForRatio(1.0, k, m);
  EXPECT_DOUBLE_EQ(d, 2 * std::sqrt(k * m));
  const double alpha = d / (2 * m);
  EXPECT_NEAR(alpha * alpha, k / m, 1e-15);  // ωd = 0
}

}  // namespace
}  // namespace msd::test
