// The stability guard: the load-time check of K/M + 2D/M < 4 (stability.h derives it), and
// the per-tick containment of NaN, Inf and huge positions. A NaN never leaves the engine.
#include <cmath>

#include "engine/stability.h"
#include "tests/engine/test_util.h"

namespace msd::test {
namespace {

Model<double> Grounded(double k, double d, double m = 2.0) {
  Model<double> model(1);
  model.AddMass(Mass(1, false, {0}, "ground"));
  model.AddMass(Mass(m, true, {1}, "bob"));
  model.AddLink(Link(0, 1, k, d, LinkKind::kPlain, {}, "spring"));
  return model;
}

TEST(CheckStability, WarnsJustAboveFourNotBelowAndNamesTheMass) {
  // M = 2: K/M + 2D/M = (K + 2D)/2.
  EXPECT_TRUE(CheckStability(Grounded(8 - 2 * 0.1 - 1e-9, 0.1)).empty());
  const auto w = CheckStability(Grounded(8 - 2 * 0.1 + 1e-9, 0.1));
  ASSERT_EQ(w.size(), 1u);
  EXPECT_EQ(w[0].mass, 1);
  EXPECT_NEAR(w[0].margin, 4.0, 1e-8);
  EXPECT_NE(w[0].text.find("'bob'"), std::string::npos) << w[0].text;
  EXPECT_NE(w[0].text.find("'spring'"), std::string::npos) << w[0].text;
  EXPECT_EQ(w[0].text.find("ground"), std::string::npos) << "a fixed mass is never unstable";
}

TEST(CheckStability, SumsOverAllOfAMassesLinksIncludingGroundDamping) {
  Model<double> m = Grounded(1.5, 0.2, 1.0);  // 1.5 + 0.4: fine alone
  EXPECT_TRUE(CheckStability(m).empty());
  m.AddLink(Link(0, 1, 1.5, 0.2));  // 3 + 0.8 = 3.8: still fine
  EXPECT_TRUE(CheckStability(m).empty());
  m.SetGroundDamping(1, 0.15);  // 3 + 2 (0.4 + 0.15) = 4.1
  EXPECT_EQ(CheckStability(m).size(), 1u);
}

TEST(CheckStability, TheBoundIsTheSchemesOwn) {
  // Just below 4 the report's scheme rings without growing; just above it diverges. This
  // checks the warning's threshold against the simulation, not just the formula.
  auto grows = [](double k) {
    Model<double> m = Grounded(k, 0.0, 1.0);
    m.SetPosition(1, 0, 1.001);
    double peak = 0;
    for (int t = 0; t < 5000; ++t) {
      m.Step();
      peak = std::max(peak, std::abs(m.Masses().Position(1, 0) - 1));
    }
    return peak > 1;  // 1000 times the start; near Nyquist a stable one rings at ~20 times
  };
  EXPECT_FALSE(grows(3.99));
  EXPECT_TRUE(CheckStability(Grounded(3.99, 0, 1)).empty());
  EXPECT_TRUE(grows(4.01));
  EXPECT_FALSE(CheckStability(Grounded(4.01, 0, 1)).empty());
}

TEST(Guard, HugeSpeedIsContainedAndCounted) {
  Model<double> m(1);
  m.AddMass(Mass(1, false, {0}));
  m.AddMass(Mass(1, true, {1}));
  m.AddMass(Mass(1, true, {2}));
  m.AddLink(Link(0, 1, 0.1, 0.01));
  m.AddLink(Link(1, 2, 0.1, 0.01));
  m.SetPosition(2, 0, 2.5);  // moving, so a reset is visible
  m.Run(3);
  m.SetSpeed(1, 0, 1e300);
  m.Step();
  EXPECT_EQ(m.GuardEvents(), 1u);
  EXPECT_EQ(m.LastGuardMass(), 1);
  EXPECT_EQ(m.Masses().Position(1, 0), 1.0);  // back at its rest
  EXPECT_EQ(m.Masses().Speed(1, 0), 0.0);
  for (int t = 0; t < 100; ++t) {
    m.Step();
    for (double x : m.Masses().Positions()) ASSERT_TRUE(std::isfinite(x) && std::abs(x) < 10);
  }
  EXPECT_EQ(m.GuardEvents(), 1u);
}

TEST(Guard, HugeForceGivingInfinityIsContained) {
  for (auto kind : {IntegratorKind::kMsd, IntegratorKind::kSymplecticEuler, IntegratorKind::kRk4}) {
    Model<double> m(2, kind);
    m.AddMass(Mass(0.5, true, {3, 4}));
    m.AddMass(Mass(1, true, {0, 0}));
    m.AddLink(Link(0, 1, 0.1, 0.1));
    m.AddForce(0, 1, 1e308);
    m.AddForce(0, 1, 1e308);  // the sum is inf
    m.Step();
    EXPECT_GE(m.GuardEvents(), 1u);
    EXPECT_EQ(m.Masses().Position(0, 0), 3.0);
    EXPECT_EQ(m.Masses().Position(0, 1), 4.0);
    m.Run(50);
    for (double x : m.Masses().Positions()) EXPECT_TRUE(std::isfinite(x));
    for (double f : m.Masses().Forces()) EXPECT_TRUE(std::isfinite(f));
  }
}

TEST(Guard, UnstableSceneNeverLeaksNaN) {
  Model<float> m(1);
  m.AddMass(Mass(1, false, {0}));
  for (int i = 1; i <= 10; ++i) {
    m.AddMass(Mass(1, true, {static_cast<double>(i)}));
    m.AddLink(Link(i - 1, i, 6.0, 0.5));  // far past K/M + 2D/M = 4
  }
  m.SetPosition(5, 0, 5.1f);
  for (int t = 0; t < 2000; ++t) {
    m.Step();
    for (float x : m.Masses().Positions()) ASSERT_TRUE(std::isfinite(x)) << "tick " << t;
  }
  EXPECT_GT(m.GuardEvents(), 0u);
}

TEST(Guard, NonFiniteSetterValuesAreRefusedAndCounted) {
  Model<double> m = Grounded(0.1, 0.01);
  const std::uint64_t before = m.RejectedValues();
  m.AddForce(1, 0, NAN);
  m.SetPosition(1, 0, INFINITY);
  m.SetSpeed(1, 0, -INFINITY);
  m.SetMass(1, NAN);
  m.SetStiffness(0, NAN);
  m.SetDamping(0, INFINITY);
  m.SetGroundDamping(0, NAN);
  m.SetRestLength(0, INFINITY);
  m.SetMinLength(0, NAN);
  m.SetMaxLength(0, NAN);
  m.SetPower(0, INFINITY);
  EXPECT_EQ(m.RejectedValues(), before + 11);
  EXPECT_EQ(m.Masses().Position(1, 0), 1.0);
  EXPECT_EQ(m.Masses().Mass(1), 2.0);
  EXPECT_EQ(m.Links().Stiffness(0), 0.1);
  EXPECT_EQ(m.Links().Damping(0), 0.01);
  EXPECT_EQ(m.Links().RestLength(0), 1.0);
  m.SetMaxLength(0, INFINITY);  // an infinite Lmax is the default, not an error
  EXPECT_EQ(m.RejectedValues(), before + 11);
  m.Run(10);
  EXPECT_EQ(m.Masses().Position(1, 0), 1.0);  // nothing was applied: still at rest
}

}  // namespace
}  // namespace msd::test
