// Long runs: energy over 10^7 ticks, denormal-range decay, float against double
// (docs/accuracy.md "Stability at the extremes").
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#if defined(__SSE2__)
#include <xmmintrin.h>
#endif

#include "engine/analysis/accuracy.h"
#include "extremes_util.h"

namespace msd::test {
namespace {

// An undamped 1-D chain of unequal masses and springs between two fixed ends. For the
// report's scheme E_n = ½ Σ M (x[n]-x[n-1])² + ½ Σ_links K e[n] e[n-1], with e = L - L0, is
// conserved exactly (the multi-mass form of the Störmer invariant, engine/analysis/accuracy.h).
template <typename S>
struct Chain {
  Model<S> model{1};
  explicit Chain(int mobile) {
    double x = 0;
    for (int i = 0; i < mobile + 2; ++i) {
      model.AddMass(MassAt({x}, 1 + 0.3 * std::sin(1.1 * i), i > 0 && i <= mobile));
      x += 1;
    }
    for (int i = 0; i <= mobile; ++i)
      model.AddLink(LinkOf(i, i + 1, 0.2 + 0.1 * std::cos(i), 0, 1.0));
    for (int i = 1; i <= mobile; ++i) model.SetPosition(i, 0, S(i + 0.05 * std::sin(2.0 * i)));
  }
  double Energy() const {
    const Model<S>& m = model;
    double e = 0;
    auto prev = [&](int i) { return double(m.Position(i, 0)) - double(m.Speed(i, 0)); };
    for (int i = 0; i < m.MassCount(); ++i) e += 0.5 * m.Mass(i) * std::pow(m.Speed(i, 0), 2);
    for (int l = 0; l < m.LinkCount(); ++l) {
      const int a = m.LinkMass1(l), b = m.LinkMass2(l);
      const double en = std::abs(double(m.Position(b, 0)) - m.Position(a, 0)) - m.RestLength(l);
      const double ep = std::abs(prev(b) - prev(a)) - m.RestLength(l);
      e += 0.5 * m.Stiffness(l) * en * ep;
    }
    return e;
  }
};

template <typename S>
double MaxEnergyDrift(std::int64_t ticks, std::int64_t every) {
  Chain<S> c(6);
  const double e0 = c.Energy();
  double drift = 0;
  for (std::int64_t t = 0; t < ticks; t += every) {
    c.model.Run(every);
    drift = std::max(drift, std::abs(c.Energy() - e0) / e0);
  }
  EXPECT_EQ(c.model.GuardEvents(), 0u);
  return drift;
}

// 10^7 ticks of the report's scheme: the invariant stays within rounding; there is no
// secular growth (the scheme is symplectic, and the rounding walk is ~sqrt(n) ulps).
TEST(LongRuns, EnergyBoundedOverTenMillionTicks) {
  const double d = MaxEnergyDrift<double>(10000000, 1000);
  const double f = MaxEnergyDrift<float>(10000000, 1000);
  std::printf("10^7 ticks, 6-mass chain: max energy drift %.3g (double), %.3g (float)\n", d, f);
  EXPECT_LT(d, 1e-9);
  EXPECT_LT(f, 5e-2);  // measured 1.9e-2: float rounding walks the invariant
}

// The soak: 10^8 ticks (about a minute); `ctest -L soak`.
TEST(Soak, EnergyBoundedOverAHundredMillionTicks) {
  EXPECT_LT(MaxEnergyDrift<double>(100000000, 10000), 1e-8);
  EXPECT_LT(MaxEnergyDrift<float>(100000000, 10000), 5e-2);
}

// Masses tied by damped springs of rest length 0 to one fixed anchor at the origin: x, L,
// the forces and the speeds all decay together, through the subnormal range and on to 0. (A
// scene meets this whenever a coordinate rests at exactly 0, e.g. a string's transverse y.)
// Time per tick at the start against after the decay (printed), and no subnormal coordinate,
// whether or not the host flushes denormals (this test process does not: MXCSR is at its default).
// Also counts, into *subnormals, the subnormal coordinates met at the end of the decay and after
// each run of the late window: none is the deterministic proof (the time ratio, printed, is
// what a loaded machine can blur: 4.9x once at load 11; bench/ holds the speed figures).
// Without the flush the count cannot be 0: the decay loop ends when the largest |x| is below
// the smallest normal, and a run of 200 ticks shrinks x by e^-10, less than the width of the
// subnormal range (2^-23 in float, 2^-52 in double), so that |x| is itself subnormal.
template <typename S>
int CountSubnormal(const Model<S>& m) {
  int n = 0;
  for (S x : m.Positions()) n += std::fpclassify(x) == FP_SUBNORMAL;
  return n;
}

template <typename S>
double DenormalSlowdown(double* maxAbs, int* subnormals) {
  using Clock = std::chrono::steady_clock;
  constexpr int kMasses = 2000;
  Model<S> m(1);
  m.AddMass(MassAt({0.0}, 1, false, "anchor"));
  for (int i = 1; i <= kMasses; ++i) {
    m.AddMass(MassAt({1e-3 * (i % 2 ? 1 : -1) * (1 + 0.5 * std::sin(0.1 * i))}));
    m.AddLink(LinkOf(0, i, 0.2 + 0.1 * std::sin(0.3 * i), 0.1, 0.0));
  }
  auto timeWindow = [&]() {
    std::vector<double> t;
    for (int r = 0; r < 9; ++r) {
      const auto t0 = Clock::now();
      m.Run(100);
      *subnormals += CountSubnormal(m);
      t.push_back(std::chrono::duration<double>(Clock::now() - t0).count());
    }
    std::nth_element(t.begin(), t.begin() + 4, t.end());
    return t[4];
  };
  const double early = timeWindow();
  // D/M = 0.1: x decays by ~e^-0.05 per tick, so 1e-3 reaches the subnormals (1e-38 float,
  // 1e-308 double) in ~1700 / ~14000 ticks.
  const double normalMin = double(std::numeric_limits<S>::min());
  int guard = 0;
  double maxY = 1;
  while (maxY >= normalMin && guard++ < 200) {
    m.Run(200);
    maxY = 0;
    for (S x : m.Positions()) maxY = std::max(maxY, std::abs(double(x)));
  }
  *maxAbs = maxY;
  *subnormals = CountSubnormal(m);
  const double late = timeWindow();
  return late / early;
}

// The engine alone, the caller's MXCSR at the CPU's default (no FTZ/DAZ): Model::Step flushes
// for the length of the tick (engine/denormals.h). Before it did, this measured 8x (float)
// and 2.4x (double) on the development host (docs/accuracy.md "Denormals").
TEST(LongRuns, DenormalRangeDecayDoesNotSlowDownWithoutHostFlush) {
  double yf = 0, yd = 0;
  int nf = 0, nd = 0;
  const double sf = DenormalSlowdown<float>(&yf, &nf);
  const double sd = DenormalSlowdown<double>(&yd, &nd);
  std::printf("subnormal decay, no FTZ: float %.2fx (max |x| %.3g), double %.2fx (%.3g)\n", sf, yf,
              sd, yd);
  EXPECT_EQ(nf, 0);
  EXPECT_EQ(nd, 0);
  // Flushed, the motion comes down to within 1000 of the smallest normal number (measured
  // 3.9e-37 in float, 7.2e-307 in double, from 1e-3) and stays there: once the change of
  // length is itself subnormal, the damping term flushes to 0 and that last normal-range
  // residue rings undamped, an inaudible limit cycle with no subnormal arithmetic in it.
  EXPECT_LT(yf, 1e3 * double(std::numeric_limits<float>::min()));
  EXPECT_LT(yd, 1e3 * std::numeric_limits<double>::min());
}

// As the host runs it: the audio thread sets FTZ and DAZ (docs/design.md, "Threads and real
// time").
TEST(LongRuns, DenormalRangeDecayDoesNotSlowDownWithHostFlush) {
#if defined(__SSE2__)
  const unsigned saved = _mm_getcsr();
  _mm_setcsr(saved | 0x8040);  // FTZ (bit 15) | DAZ (bit 6)
  double yf = 0, yd = 0;
  int nf = 0, nd = 0;
  const double sf = DenormalSlowdown<float>(&yf, &nf);
  const double sd = DenormalSlowdown<double>(&yd, &nd);
  _mm_setcsr(saved);
  std::printf("subnormal decay, FTZ+DAZ: float %.2fx, double %.2fx\n", sf, sd);
  EXPECT_EQ(nf, 0);
  EXPECT_EQ(nd, 0);
#else
  GTEST_SKIP() << "x86 only";
#endif
}

// Float against double from the same float-representable start: the difference grows as a
// phase drift (each precision's rounded K gives a slightly different frequency), so after
// ~10^5 ticks the two are uncorrelated, while each stays bounded.
TEST(LongRuns, FloatAgainstDoubleDiverges) {
  Model<double> d = analysis::ModalChain<double>(IntegratorKind::kMsd, 1, 8, 1.0);
  Model<float> f = analysis::ModalChain<float>(IntegratorKind::kMsd, 1, 8, 1.0);
  std::vector<double> eq;
  for (int i = 0; i < d.MassCount(); ++i) eq.push_back(d.Position(i, 1));
  for (int i = 1; i + 1 < d.MassCount(); ++i) {
    const float y = float(0.01 * std::sin(0.7 * i));
    d.SetPosition(i, 1, y);
    f.SetPosition(i, 1, y);
  }
  auto rel = [&]() {
    double diff = 0, norm = 0;
    for (int i = 0; i < d.MassCount(); ++i) {
      diff += std::pow(d.Position(i, 1) - double(f.Position(i, 1)), 2);
      norm += std::pow(d.Position(i, 1), 2);
    }
    return std::sqrt(diff / norm);
  };
  d.Run(1000), f.Run(1000);
  const double at1e3 = rel();
  d.Run(99000), f.Run(99000);
  const double at1e5 = rel();
  std::printf("float vs double, rms relative difference: %.3g at 10^3 ticks, %.3g at 10^5\n", at1e3,
              at1e5);
  EXPECT_LT(at1e3, 1e-3);
  EXPECT_GT(at1e5, 10 * at1e3);
  EXPECT_EQ(f.GuardEvents(), 0u);
  for (int i = 0; i < f.MassCount(); ++i) EXPECT_LT(std::abs(f.Position(i, 1)), 0.05f);
}

}  // namespace
}  // namespace msd::test
