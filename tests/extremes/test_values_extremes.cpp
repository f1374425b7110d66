// Huge and tiny values, injected NaN and Inf, and a model of 10^6 masses
// (docs/accuracy.md "Stability at the extremes").
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "engine/stability.h"
#include "extremes_util.h"

namespace msd::test {
namespace {

template <typename S>
Model<S> Pendulum(double mass, double k, double d = 0) {
  Model<S> m(1);
  m.AddMass(MassAt({0.0}, 1, false, "anchor"));
  m.AddMass(MassAt({1.5}, mass, true, "bob"));
  m.AddLink(LinkOf(0, 1, k, d, 1.0, "spring"));
  return m;
}

// M and K from 1e-30 to 1e30 in both precisions: only K/M and D/M matter. Under the limit
// the motion is bounded and finite; over it CheckStability warns at load and the guard
// contains the divergence. Never a NaN.
template <typename S>
void HugeAndTiny() {
  for (double mass : {1e-30, 1e-10, 1.0, 1e10, 1e30})
    for (double k : {1e-30, 1e-10, 1.0, 1e10, 1e30}) {
      Model<S> m = Pendulum<S>(mass, k);
      const bool stable = k / mass < 4;
      EXPECT_EQ(CheckStability(m).empty(), stable) << "M=" << mass << " K=" << k;
      StepFinite(m, 500);
      EXPECT_EQ(m.GuardEvents() == 0, stable) << "M=" << mass << " K=" << k;
      if (stable) {
        EXPECT_LE(std::abs(double(m.Masses().Position(1, 0))), 2.0);
      }
    }
}

TEST(ValuesExtremes, HugeAndTinyMassAndStiffness) {
  HugeAndTiny<double>();
  HugeAndTiny<float>();
}

TEST(ValuesExtremes, NonPositiveOrNonFiniteMassIsRefused) {
  Model<double> m(1);
  for (double bad : {0.0, -1.0, -1e-300, std::nan(""), HUGE_VAL})
    EXPECT_THROW(m.AddMass(MassAt({0.0}, bad)), std::invalid_argument);
  m.AddMass(MassAt({0.0}));
  for (double bad : {0.0, -1.0, std::nan(""), HUGE_VAL}) m.SetMass(0, bad);
  EXPECT_EQ(m.Masses().Mass(0), 1.0);
}

// Model<float> checks a definition in float: M = 1e-50 (0 in float), M = 1e50 (inf in
// float) and a position of 1e50 (beyond the guard's limit, inf in float) are refused.
TEST(ValuesExtremes, FloatOutOfRangeDefinitionsAreRefused) {
  Model<float> m(1);
  EXPECT_THROW(m.AddMass(MassAt({0.0}, 1e-50)), std::invalid_argument);
  EXPECT_THROW(m.AddMass(MassAt({0.0}, 1e50)), std::invalid_argument);
  EXPECT_THROW(m.AddMass(MassAt({1e50})), std::invalid_argument);
  EXPECT_EQ(m.MassCount(), 0);
  Model<double> d(1);  // the same values are within double's range
  EXPECT_NO_THROW(d.AddMass(MassAt({0.0}, 1e-50)));
  EXPECT_NO_THROW(d.AddMass(MassAt({0.0}, 1e50)));
}

// A value that is not finite never enters the model: each one is refused and counted.
TEST(ValuesExtremes, InjectedNonFiniteMessagesAreRefusedAndCounted) {
  for (double bad : {std::nan(""), HUGE_VAL, -HUGE_VAL}) {
    Model<double> m = Pendulum<double>(1, 0.1, 0.01);
    m.SetPosition(1, 0, bad);
    m.SetSpeed(1, 0, bad);
    m.AddForce(1, 0, bad);
    m.SetMass(1, bad);
    m.SetStiffness(0, bad);
    m.SetDamping(0, bad);
    m.SetGroundDamping(0, bad);
    m.SetRestLength(0, bad);
    m.SetMinLength(0, bad);
    m.SetPower(0, bad);
    EXPECT_GE(m.RejectedValues(), 10u);
    StepFinite(m, 100);
    EXPECT_EQ(m.GuardEvents(), 0u);
  }
}

// Overflow inside the tick (K·x beyond the type's range) makes an Inf or NaN the guard must
// catch. It resets the mass to rest, counts it, names it, and does the same on every run.
template <typename S>
void OverflowContained() {
  auto run = [](std::vector<double>& trace) {
    Model<S> m(1);
    m.AddMass(MassAt({0.0}, 1, false, "anchor"));
    m.AddMass(MassAt({1.0}, 1, true, "quiet"));
    m.AddMass(MassAt({2.5}, 1, true, "loud"));
    m.AddLink(LinkOf(0, 1, 0.1, 0.01, 1.0, "a"));
    m.AddLink(LinkOf(1, 2, 0.1, 0.01, 1.0, "b"));
    m.Run(10);
    // A parameter that overflows at once: K = max * 0.5, stretch 0.5 -> finite force, then
    // a position of ~1e308 (double) / 1e38 (float): beyond the guard, not finite next tick.
    m.SetStiffness(1, std::numeric_limits<S>::max());
    for (int t = 0; t < 50; ++t) {
      m.Step();
      EXPECT_TRUE(AllFinite(m)) << "tick " << t;
      trace.push_back(double(m.Masses().Position(1, 0)));
      trace.push_back(double(m.Masses().Position(2, 0)));
    }
    trace.push_back(double(m.GuardEvents()));
    EXPECT_GT(m.GuardEvents(), 0u);
    EXPECT_EQ(m.Directory().MassName(m.LastGuardMass()), "loud");
  };
  std::vector<double> a, b;
  run(a);
  run(b);
  EXPECT_EQ(a, b);
}

TEST(ValuesExtremes, OverflowInsideTheTickIsContainedDeterministically) {
  OverflowContained<double>();
  OverflowContained<float>();
}

// 10^6 masses in a 1-D chain: builds, ticks, stays within a stated memory budget.
TEST(ValuesExtremes, MillionMasses) {
  using Clock = std::chrono::steady_clock;
  constexpr int kMasses = 1000000;
  const auto t0 = Clock::now();
  Model<float> m(1);
  m.Reserve(kMasses, kMasses - 1);
  for (int i = 0; i < kMasses; ++i) m.AddMass(MassAt({double(i)}, 1, i > 0 && i + 1 < kMasses));
  for (int i = 0; i + 1 < kMasses; ++i) m.AddLink(LinkOf(i, i + 1, 0.1, 0.01));
  m.SetPosition(kMasses / 2, 0, kMasses / 2 + 0.5f);
  const double build = std::chrono::duration<double>(Clock::now() - t0).count();
  const auto t1 = Clock::now();
  StepFinite(m, 5);
  const double tick = std::chrono::duration<double>(Clock::now() - t1).count() / 5;
  const double bytesPerMass = double(m.MemoryBytes()) / kMasses;
  std::printf("10^6 masses: build %.2f s, %.2f ms per tick, %.0f bytes per mass+link\n", build,
              tick * 1e3, bytesPerMass);
  EXPECT_LT(bytesPerMass, 400.0);
  EXPECT_NE(m.Masses().Position(kMasses / 2 + 1, 0), float(kMasses / 2 + 1));  // the pulse moved it
}

}  // namespace
}  // namespace msd::test
