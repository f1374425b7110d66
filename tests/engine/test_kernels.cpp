// The compiled kernels (stride-1 link runs, gathers, mobile-mass runs) against the general
// path (Model::SetSpecialisedKernels(false): every link through the general kernel, every mass
// through the per-mass loop). Both add each link's force to its masses in link order with the
// same operations, so they agree bit for bit; a build that may contract into FMA (-march=native)
// is held to 1e-12 of the motion's scale in double and 1e-4 in float. Over 400 ticks of scenes
// that use every kind of segment, at every compiled width and a general one.
// And the kernels compiled for AVX2 and AVX-512 against the baseline's: the same bits
// (engine/kernel_isa.h).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "engine/model.h"
#include "engine/model_debug.h"
#include "test_util.h"

namespace msd::test {
namespace {

// Which links come first: they decide which leading runs write their force rows fresh
// (Model::EvalForces).
enum class Layout {
  kChainFirst,  // one chain through every mass: one fresh run over all rows
  kRowsFirst,   // rows 0, 1, 3, 4 of the grid first (four fresh runs, row 2 zeroed between)
};

// Links between consecutive masses (a chain, or the grid's rows), a grid's columns (a run
// with offset `width`), a few random links (gathers), two fixed masses, a non-plain link
// (general), walls on axis 0, and a random start so every axis moves.
template <typename S>
Model<S> MixedScene(int dims, IntegratorKind kind, Layout layout = Layout::kChainFirst) {
  constexpr int kWidth = 6, kRows = 5, kMasses = kWidth * kRows;
  Model<S> model(dims, kind);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> jitter(-0.3, 0.3);
  for (int i = 0; i < kMasses; ++i) {
    std::vector<double> x(dims);
    for (int c = 0; c < dims; ++c) x[c] = jitter(rng);
    x[0] += i % kWidth;
    if (dims > 1) x[1] += i / kWidth;
    model.AddMass(Mass(1.0 + 0.1 * (i % 3), i != 0 && i != 17, x));
  }
  auto row = [&](int r) {
    for (int i = r * kWidth; i + 1 < (r + 1) * kWidth; ++i)
      model.AddLink(WithRest(Link(i, i + 1, 0.05, 0.01), 1.0));
  };
  if (layout == Layout::kChainFirst) {
    for (int i = 0; i + 1 < kMasses; ++i) model.AddLink(WithRest(Link(i, i + 1, 0.05, 0.01), 1.0));
  } else {
    for (int r : {0, 1, 3, 4}) row(r);
  }
  for (int i = 0; i + kWidth < kMasses; ++i)
    model.AddLink(WithRest(Link(i, i + kWidth, 0.04, 0.02), 1.0));
  if (layout == Layout::kRowsFirst) row(2);  // a run after other segments: not fresh
  std::uniform_int_distribution<int> pick(0, kMasses - 1);
  for (int n = 0; n < 8; ++n) {
    const int a = pick(rng), b = pick(rng);
    if (a != b) model.AddLink(Link(a, b, 0.01, 0.005));
  }
  const int powered = model.AddLink(WithRest(Link(3, 20, 0.02, 0.01), 2.0));
  model.SetPower(model.Directory().LinkIndexOfId(powered), S(1.5));
  model.SetWallMin(0, S(-0.2));
  model.SetWallMax(0, S(5.1));
  for (int i = 0; i < kMasses; i += 4) model.SetSpeed(i, dims - 1, S(0.05));
  return model;
}

template <typename S>
void ExpectPathsAgree(int dims, IntegratorKind kind, double fmaTolerance, Layout layout) {
  const double tolerance = kMayContract ? fmaTolerance : 0.0;
  Model<S> specialised = MixedScene<S>(dims, kind, layout);
  Model<S> general = MixedScene<S>(dims, kind, layout);
  ModelDebug::SetSpecialisedKernels(general, false);
  double worst = 0, scale = 0;
  for (int t = 0; t < 400; ++t) {
    specialised.Step();
    general.Step();
    const auto a = specialised.Masses().Positions();
    const auto b = general.Masses().Positions();
    for (size_t r = 0; r < a.size(); ++r) {
      worst = std::max(worst, std::abs(static_cast<double>(a[r]) - static_cast<double>(b[r])));
      scale = std::max(scale, std::abs(static_cast<double>(b[r])));
    }
  }
  EXPECT_LE(worst, tolerance * scale) << dims << "-D, worst difference " << worst;
  // The scene moves: a check on equal positions that could not tell a frozen model.
  const Model<S> start = MixedScene<S>(dims, kind, layout);
  double moved = 0;
  for (size_t r = 0; r < start.Masses().Positions().size(); ++r)
    moved = std::max(moved, std::abs(static_cast<double>(start.Masses().Positions()[r]) -
                                     static_cast<double>(general.Masses().Positions()[r])));
  EXPECT_GT(moved, 0.01);
  EXPECT_EQ(specialised.GuardEvents(), 0u);
}

template <typename S>
void ExpectPathsAgree(int dims, IntegratorKind kind, double fmaTolerance) {
  for (Layout layout : {Layout::kChainFirst, Layout::kRowsFirst})
    ExpectPathsAgree<S>(dims, kind, fmaTolerance, layout);
}

class KernelPaths : public ::testing::TestWithParam<int> {};

TEST_P(KernelPaths, SpecialisedAgreesWithGeneralInDouble) {
  for (IntegratorKind kind :
       {IntegratorKind::kMsd, IntegratorKind::kCentredDamping, IntegratorKind::kSymplecticEuler,
        IntegratorKind::kVelocityVerlet, IntegratorKind::kRk4})
    ExpectPathsAgree<double>(GetParam(), kind, 1e-12);
}

TEST_P(KernelPaths, SpecialisedAgreesWithGeneralInFloat) {
  ExpectPathsAgree<float>(GetParam(), IntegratorKind::kMsd, 1e-4);
}

template <typename S>
void ExpectIsasGiveTheSameBits(int dims, IntegratorKind kind, KernelIsa isa) {
  for (Layout layout : {Layout::kChainFirst, Layout::kRowsFirst}) {
    Model<S> baseline = MixedScene<S>(dims, kind, layout);
    Model<S> wide = MixedScene<S>(dims, kind, layout);
    ASSERT_TRUE(ModelDebug::SetKernelIsa(baseline, KernelIsa::kBaseline));
    ASSERT_TRUE(ModelDebug::SetKernelIsa(wide, isa));
    for (int t = 0; t < 400; ++t) {
      baseline.Step();
      wide.Step();
      ASSERT_EQ(HashPositions(baseline), HashPositions(wide))
          << KernelIsaName(isa) << ", " << dims << "-D, tick " << t;
    }
    EXPECT_NE(HashPositions(baseline), HashPositions(MixedScene<S>(dims, kind, layout)));
  }
}

void ExpectIsaGivesTheBaselinesBits(int dims, KernelIsa isa) {
  for (IntegratorKind kind :
       {IntegratorKind::kMsd, IntegratorKind::kCentredDamping, IntegratorKind::kSymplecticEuler,
        IntegratorKind::kVelocityVerlet, IntegratorKind::kRk4})
    ExpectIsasGiveTheSameBits<double>(dims, kind, isa);
  ExpectIsasGiveTheSameBits<float>(dims, IntegratorKind::kMsd, isa);
  ExpectIsasGiveTheSameBits<float>(dims, IntegratorKind::kRk4, isa);
}

TEST_P(KernelPaths, Avx2GivesTheBaselinesBits) {
  if (!KernelIsaAvailable(KernelIsa::kAvx2))
    GTEST_SKIP() << "this build or CPU has no AVX2 kernels";
  ExpectIsaGivesTheBaselinesBits(GetParam(), KernelIsa::kAvx2);
}

TEST_P(KernelPaths, Avx512GivesTheBaselinesBits) {
  if (!KernelIsaAvailable(KernelIsa::kAvx512))
    GTEST_SKIP() << "this build or CPU has no AVX-512 kernels";
  ExpectIsaGivesTheBaselinesBits(GetParam(), KernelIsa::kAvx512);
}

TEST(KernelIsa, ModelsStartWithTheBestAvailable) {
  const Model<double> model(13);
  EXPECT_EQ(ModelDebug::GetKernelIsa(model), BestKernelIsa());
  EXPECT_TRUE(KernelIsaAvailable(ModelDebug::GetKernelIsa(model)));
  Model<double> copy = model;
  EXPECT_TRUE(ModelDebug::SetKernelIsa(copy, KernelIsa::kBaseline));
  EXPECT_EQ(ModelDebug::GetKernelIsa(copy), KernelIsa::kBaseline);
}

// A 1-D chain through every mass (ModelKernels::ChainMsd, the fused step): longer than its
// tile of 256 links, fixed at both ends and at mass 140, walls that catch the masses pushed
// past them, a random start, and forces (messages) on some ticks.
template <typename S>
Model<S> ChainScene() {
  constexpr int kMasses = 300;
  Model<S> model(1);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> jitter(-0.3, 0.3);
  for (int i = 0; i < kMasses; ++i) {
    const bool mobile = i != 0 && i != 140 && i != kMasses - 1;
    model.AddMass(Mass(1.0 + 0.1 * (i % 3), mobile, {i + (mobile ? jitter(rng) : 0.0)}));
  }
  for (int i = 0; i + 1 < kMasses; ++i)
    model.AddLink(WithRest(Link(i, i + 1, 0.05 + 0.001 * (i % 7), 0.01), 1.0));
  model.SetWallMin(0, S(0.2));
  model.SetWallMax(0, S(kMasses - 1.3));
  return model;
}

template <typename S>
void ExpectChainKernelGivesTheGeneralBits(KernelIsa isa) {
  Model<S> chain = ChainScene<S>();
  Model<S> general = ChainScene<S>();
  ASSERT_TRUE(ModelDebug::SetKernelIsa(chain, isa));
  ModelDebug::SetSpecialisedKernels(general, false);
  ASSERT_TRUE(ModelDebug::UsesChainKernel(chain));
  ASSERT_FALSE(ModelDebug::UsesChainKernel(general));
  for (int t = 0; t < 400; ++t) {
    if (t % 50 == 3)
      for (Model<S>* m : {&chain, &general}) m->AddForce(7 + t % 200, 0, S(0.02));
    chain.Step();
    general.Step();
    ASSERT_EQ(HashPositions(chain), HashPositions(general)) << KernelIsaName(isa) << ", tick " << t;
    for (int i = 0; i < 300; i += 37)
      ASSERT_EQ(chain.Masses().Force(i, 0), general.Masses().Force(i, 0)) << i;
  }
  EXPECT_NE(HashPositions(chain), HashPositions(ChainScene<S>()));  // it moved
  EXPECT_EQ(chain.GuardEvents(), 0u);
}

TEST(ChainKernel, GivesTheGeneralPathsBits) {
  if (kMayContract) GTEST_SKIP() << "this build may contract into FMA";
  for (KernelIsa isa : {KernelIsa::kBaseline, KernelIsa::kAvx2, KernelIsa::kAvx512}) {
    if (!KernelIsaAvailable(isa)) continue;
    ExpectChainKernelGivesTheGeneralBits<double>(isa);
    ExpectChainKernelGivesTheGeneralBits<float>(isa);
  }
}

TEST(ChainKernel, OnlyForAOneDimensionalChainThroughEveryMass) {
  EXPECT_TRUE(ModelDebug::UsesChainKernel(ChainScene<double>()));
  Model<double> branched = ChainScene<double>();
  branched.AddLink(Link(3, 9, 0.01, 0.0));  // a second segment
  EXPECT_FALSE(ModelDebug::UsesChainKernel(branched));
  Model<double> extra = ChainScene<double>();
  extra.AddMass(Mass(1.0, true, {0.5}));  // a mass the chain does not reach
  EXPECT_FALSE(ModelDebug::UsesChainKernel(extra));
  EXPECT_FALSE(ModelDebug::UsesChainKernel(MixedScene<double>(1, IntegratorKind::kMsd)));
  EXPECT_FALSE(ModelDebug::UsesChainKernel(MixedScene<double>(2, IntegratorKind::kMsd)));
}

// 1, 2, 3 and 13 have compiled widths; 5 and 16 take the loop over dims.
INSTANTIATE_TEST_SUITE_P(Widths, KernelPaths, ::testing::Values(1, 2, 3, 5, 13, 16));

}  // namespace
}  // namespace msd::test
