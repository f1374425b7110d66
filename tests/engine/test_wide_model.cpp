// WideModel (engine/wide_model.h) against Model: N copies of a model, each given its own K and
// D scale, start, forces and moves, ticked as N Models and as one wide model, agree bit for
// bit in every position, force and speed after 600 ticks (a build that may contract into FMA
// is held to 1e-12 of the motion in double, 1e-4 in float, as test_kernels does). The model
// uses the wide layout's every case: a grid's runs, random gathers, fixed masses, walls, a
// contact link with Lmax (a strike's hammer) that opens and closes, and the guard. Every
// compiled instruction set gives the same bits; groups left out of a tick do not move.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "engine/wide_model.h"
#include "test_util.h"

namespace msd::test {
namespace {

template <typename S>
Model<S> Plate(int dims) {
  constexpr int kCols = 5, kRows = 4;
  Model<S> model(dims);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> jitter(-0.05, 0.05);
  for (int i = 0; i < kCols * kRows; ++i) {
    std::vector<double> x(dims);
    for (int c = 0; c < dims; ++c) x[c] = jitter(rng);
    x[0] += i % kCols;
    if (dims > 1) x[1] += i / kCols;
    const bool border = i % kCols == 0 || i < kCols;
    model.AddMass(Mass(1.0 + 0.25 * (i % 3), !border, x));
  }
  for (int i = 0; i < kCols * kRows; ++i) {
    if (i % kCols + 1 < kCols) model.AddLink(WithRest(Link(i, i + 1, 0.05, 0.002), 0.7));
    if (i + kCols < kCols * kRows) model.AddLink(WithRest(Link(i, i + kCols, 0.04, 0.003), 0.8));
  }
  std::uniform_int_distribution<int> pick(0, kCols * kRows - 1);
  for (int n = 0; n < 6; ++n) {
    const int a = pick(rng), b = pick(rng);
    if (a != b) model.AddLink(Link(a, b, 0.01, 0.001));
  }
  // A hammer: a contact link at Lmax = L0 (pushes only while closer than 0.5).
  std::vector<double> h(dims, 0.0);
  h[0] = 2.0 + 0.6;
  if (dims > 1) h[1] = 2.0;
  const int hammer = model.AddMass(Mass(2.0, true, h));
  LinkDef contact = WithRest(Link(hammer, 12, 0.2, 0.0), 0.5);
  contact.maxLength = 0.5;
  model.AddLink(contact);
  model.SetWallMax(0, static_cast<S>(3.5));
  model.PreparePlan();
  return model;
}

// Gives copy `lane` of both layouts the same changes: retuned K and D, a struck hammer, a
// pushed mass, a mass moved.
template <typename S>
void Excite(Model<S>& m, WideModel<S>& w, int lane) {
  const S scale = static_cast<S>(0.5 + 0.1 * lane);
  for (int l = 0; l < m.LinkCount(); ++l) {
    const S k = m.Links().Stiffness(l) * scale, d = m.Links().Damping(l) + static_cast<S>(0.01) * k;
    m.SetStiffness(l, k);
    w.SetStiffness(lane, l, k);
    m.SetDamping(l, d);
    w.SetDamping(lane, l, d);
  }
  const int hammer = m.MassCount() - 1;
  m.SetSpeed(hammer, 0, static_cast<S>(-0.02 * (1 + lane % 3)));
  w.SetSpeed(lane, hammer, 0, static_cast<S>(-0.02 * (1 + lane % 3)));
  const int axis = m.Dims() - 1;
  m.AddForce(7, axis, static_cast<S>(0.01 * lane));
  w.AddForce(lane, 7, axis, static_cast<S>(0.01 * lane));
  const S x = m.Masses().Position(9, axis) + static_cast<S>(0.1);
  m.SetPosition(9, axis, x);
  w.SetPosition(lane, 9, axis, x);
}

template <typename S>
void ExpectSame(int dims, WideIsa isa, double fmaTolerance) {
  if (!WideIsaAvailable(isa)) GTEST_SKIP() << WideIsaName(isa) << " not available";
  const Model<S> proto = Plate<S>(dims);
  const int lanes = WideModel<S>::kGroup + 3;  // two groups, the second partly used
  std::vector<Model<S>> loop(lanes, proto);
  WideModel<S> wide(proto, lanes);
  ASSERT_TRUE(wide.SetIsa(isa));
  for (int lane = 0; lane < lanes; ++lane) Excite(loop[lane], wide, lane);
  for (int t = 0; t < 600; ++t) {
    for (Model<S>& m : loop) m.Step();
    wide.Step(~std::uint64_t{0});
    if (t == 300) {  // a second strike, mid-flight, on one copy of each group
      for (int lane : {1, lanes - 1}) {
        const int hammer = proto.MassCount() - 1;
        loop[lane].SetSpeed(hammer, 0, S(-0.05));
        wide.SetSpeed(lane, hammer, 0, S(-0.05));
      }
    }
  }
  double worst = 0, scale = 0;
  for (int lane = 0; lane < lanes; ++lane)
    for (int i = 0; i < proto.MassCount(); ++i)
      for (int c = 0; c < dims; ++c) {
        const double x = loop[lane].Masses().Position(i, c);
        scale = std::max(scale, std::abs(x - proto.Masses().Position(i, c)));
        worst = std::max(worst, std::abs(x - wide.Position(lane, i, c)));
        worst = std::max(
            worst, std::abs(double(loop[lane].Masses().Speed(i, c)) - wide.Speed(lane, i, c)));
        if (proto.Masses().IsMobile(i))
          worst = std::max(
              worst, std::abs(double(loop[lane].Masses().Force(i, c)) - wide.Force(lane, i, c)));
        if (!kMayContract) {
          ASSERT_EQ(loop[lane].Masses().Position(i, c), wide.Position(lane, i, c))
              << WideIsaName(isa) << " lane " << lane << " mass " << i << " axis " << c;
          if (proto.Masses().IsMobile(i)) {  // (a fixed mass's force row is the plan's business)
            ASSERT_EQ(loop[lane].Masses().Force(i, c), wide.Force(lane, i, c)) << i;
          }
        }
      }
  EXPECT_GT(scale, 1e-3);  // the copies moved
  EXPECT_LE(worst, (kMayContract ? fmaTolerance : 0.0) * scale) << WideIsaName(isa);
}

TEST(WideModel, SameBitsAsModelDouble) {
  for (int dims : {1, 2, 3})
    for (WideIsa isa : {WideIsa::kBaseline, WideIsa::kAvx2, WideIsa::kAvx512})
      ExpectSame<double>(dims, isa, 1e-12);
}

TEST(WideModel, SameBitsAsModelFloat) {
  for (int dims : {1, 2, 3})
    for (WideIsa isa : {WideIsa::kBaseline, WideIsa::kAvx2, WideIsa::kAvx512})
      ExpectSame<float>(dims, isa, 1e-4);
}

TEST(WideModel, GroupsLeftOutDoNotMove) {
  const Model<double> proto = Plate<double>(3);
  WideModel<double> wide(proto, 2 * WideModel<double>::kGroup);
  const int far = WideModel<double>::kGroup;  // the second group's first lane
  wide.SetSpeed(0, proto.MassCount() - 1, 0, -0.05);
  wide.SetSpeed(far, proto.MassCount() - 1, 0, -0.05);
  const double before = wide.Position(far, proto.MassCount() - 1, 0);
  for (int t = 0; t < 50; ++t) wide.Step(1);  // group 0 only
  EXPECT_EQ(wide.Position(far, proto.MassCount() - 1, 0), before);
  EXPECT_NE(wide.Position(0, proto.MassCount() - 1, 0), before);
  wide.ResetLane(0);
  EXPECT_EQ(wide.Position(0, proto.MassCount() - 1, 0),
            proto.Masses().Position(proto.MassCount() - 1, 0));
}

TEST(WideModel, GuardResetsADivergedCopyAsTheModelDoes) {
  Model<double> proto = Plate<double>(2);
  proto.SetGuardLimit(50.0);
  Model<double> one = proto;
  WideModel<double> wide(proto, 2);
  one.SetSpeed(8, 1, 80.0);  // out past the guard's limit in one tick
  wide.SetSpeed(1, 8, 1, 80.0);
  for (int t = 0; t < 20; ++t) {
    one.Step();
    wide.Step(1);
    for (int i = 0; i < proto.MassCount(); ++i)
      for (int c = 0; c < 2; ++c)
        ASSERT_EQ(wide.Position(1, i, c), one.Masses().Position(i, c))
            << "tick " << t << " mass " << i;
  }
  EXPECT_EQ(one.GuardEvents(), 1u);
  EXPECT_EQ(wide.GuardEvents(1), one.GuardEvents());
  EXPECT_EQ(wide.GuardEvents(0), 0u);
  for (int i = 0; i < proto.MassCount(); ++i)
    for (int c = 0; c < 2; ++c) EXPECT_EQ(wide.Position(1, i, c), one.Masses().Position(i, c));
}

TEST(WideModel, RefusesWhatItDoesNotCover) {
  Model<double> model = Plate<double>(2);
  EXPECT_TRUE(WideModel<double>::Supports(model));
  Model<double> rk4 = model;
  rk4.SetIntegrator(IntegratorKind::kRk4);
  std::string why;
  EXPECT_FALSE(WideModel<double>::Supports(rk4, &why));
  EXPECT_NE(why.find("scheme"), std::string::npos);
  model.SetPower(0, 1.5);
  EXPECT_FALSE(WideModel<double>::Supports(model, &why));
  EXPECT_THROW(WideModel<double>(model, 4), std::invalid_argument);
}

}  // namespace
}  // namespace msd::test
