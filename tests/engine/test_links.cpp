// Each link kind's force against values derived by hand from eqs. 4.11-4.26 and docs/design.md:
// F = (sgn(L-L0) K |L-L0|^P + D (L[n] - L[n-1])) / L, times the difference x1 - x2 projected
// for the kind, subtracted from mass 1 and added to mass 2. Forces are read after one tick:
// Force() is what the masses received in it.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <memory>

#include "engine/force_table.h"
#include "tests/engine/test_util.h"

namespace msd::test {
namespace {

// Mass 0 mobile at x1, mass 1 fixed at x2, one link; the forces of the first tick. Mass 0 is
// so heavy that it does not move in that tick, so Length() still reads the same state.
struct Pair {
  Model<double> model;
  explicit Pair(std::vector<double> x1, std::vector<double> x2, LinkDef link)
      : model(static_cast<int>(x1.size())) {
    model.AddMass(Mass(1e30, true, std::move(x1)));
    model.AddMass(Mass(1, false, std::move(x2)));
    link.mass1 = 0;
    link.mass2 = 1;
    model.AddLink(link);
    model.Step();
  }
  double F1(int axis) const { return model.Masses().Force(0, axis); }
  double F2(int axis) const { return model.Masses().Force(1, axis); }
};

constexpr double kTol = 1e-12;

TEST(PlainLink, OneDimensionSpringPullsBack) {
  // L = 3, L0 = 1, K = 2: spring 4 along x1 - x2 = +3, so F1 = -4, F2 = +4.
  Pair p({3}, {0}, WithRest(Link(0, 1, 2, 0), 1));
  EXPECT_NEAR(p.F1(0), -4, kTol);
  EXPECT_NEAR(p.F2(0), 4, kTol);
  // Compressed (L = 0.5 < L0 = 1): pushes mass 1 away, F1 = +1.
  Pair q({0.5}, {0}, WithRest(Link(0, 1, 2, 0), 1));
  EXPECT_NEAR(q.F1(0), 1, kTol);
  // Mass 1 on the other side: the sign follows x1 - x2.
  Pair r({-3}, {0}, WithRest(Link(0, 1, 2, 0), 1));
  EXPECT_NEAR(r.F1(0), 4, kTol);
}

TEST(PlainLink, TwoDimensionsProjectsOnTheDifference) {
  // x1 - x2 = (3, 4), L = 5, L0 = 2, K = 1: F = 3/5, F1 = -(3/5)(3, 4) (eqs. 4.15-4.16).
  Pair p({4, 6}, {1, 2}, WithRest(Link(0, 1, 1, 0), 2));
  EXPECT_NEAR(p.F1(0), -1.8, kTol);
  EXPECT_NEAR(p.F1(1), -2.4, kTol);
  EXPECT_NEAR(p.F2(0), 1.8, kTol);
  EXPECT_NEAR(p.F2(1), 2.4, kTol);
}

TEST(PlainLink, ThreeDimensionsProjectsOnTheDifference) {
  // x1 - x2 = (1, 2, 2), L = 3, L0 = 1, K = 2: F = 4/3 (eqs. 4.14, 4.17).
  Pair p({1, 2, 2}, {0, 0, 0}, WithRest(Link(0, 1, 2, 0), 1));
  EXPECT_NEAR(p.F1(0), -4.0 / 3, kTol);
  EXPECT_NEAR(p.F1(1), -8.0 / 3, kTol);
  EXPECT_NEAR(p.F1(2), -8.0 / 3, kTol);
  EXPECT_NEAR(p.F2(2), 8.0 / 3, kTol);
}

TEST(PlainLink, RestLengthDefaultsToTheLengthAtCreation) {
  Pair p({1, 2, 2}, {0, 0, 0}, Link(0, 1, 2, 0.5));
  EXPECT_DOUBLE_EQ(p.model.Links().RestLength(0), 3.0);
  for (int a = 0; a < 3; ++a) EXPECT_EQ(p.F1(a), 0.0);  // at rest: no spring, no damping
}

TEST(PlainLink, DampingActsOnTheChangeOfLength) {
  // 1-D: mass 0 at 3 moving at +1 per tick, K = 0 on the first tick so it moves freely to 4.
  // Second tick: L 3 -> 4, D = 0.5 gives 0.5 (eq. 4.10); with K = 2 and L0 = 2 the spring
  // adds 4: F1 = -4.5.
  Model<double> m(1);
  m.AddMass(Mass(1, true, {3}));
  m.AddMass(Mass(1, false, {0}));
  m.AddLink(WithRest(Link(0, 1, 0, 0.5), 2));
  m.SetSpeed(0, 0, 1);
  m.Step();
  EXPECT_EQ(m.Masses().Force(0, 0), 0.0);
  EXPECT_DOUBLE_EQ(m.Masses().Position(0, 0), 4.0);
  m.SetStiffness(0, 2);
  m.Step();
  EXPECT_NEAR(m.Masses().Force(0, 0), -4.5, kTol);
  EXPECT_NEAR(m.Masses().Force(1, 0), 4.5, kTol);
}

TEST(PlainLink, DampingIn2DUsesTheEuclideanLengthChange) {
  // (3, 4) moving at (0.6, 0.8): L 5 -> 6, D = 3, K = 0: F = 3/6, F1 = -(1/2)(3.6, 4.8).
  Model<double> m(2);
  m.AddMass(Mass(1, true, {3, 4}));
  m.AddMass(Mass(1, false, {0, 0}));
  m.AddLink(Link(0, 1, 0, 3));
  m.SetSpeed(0, 0, 0.6);
  m.SetSpeed(0, 1, 0.8);
  m.Step();
  m.Step();
  EXPECT_NEAR(m.Masses().Force(0, 0), -1.8, 1e-12);
  EXPECT_NEAR(m.Masses().Force(0, 1), -2.4, 1e-12);
}

TEST(PowerLink, PowerTwoAndMinusTwo) {
  // eq. 4.19, 1-D, L0 = 1. Stretched to L = 3 (e = 2): P = 2, K = 1.5 gives 6; P = -2, K = 8
  // gives 8/4 = 2. Both pull mass 1 back.
  auto withPower = [](double k, double p) {
    LinkDef def = WithRest(Link(0, 1, k, 0), 1);
    def.power = p;
    return def;
  };
  EXPECT_NEAR(Pair({3}, {0}, withPower(1.5, 2)).F1(0), -6, kTol);
  EXPECT_NEAR(Pair({3}, {0}, withPower(8, -2)).F1(0), -2, kTol);
  // Compressed to L = 0.5 (e = -0.5): sgn(e) K |e|^P: P = 2 gives -0.375, P = -2 gives -32;
  // both push mass 1 away (F1 > 0).
  EXPECT_NEAR(Pair({0.5}, {0}, withPower(1.5, 2)).F1(0), 0.375, kTol);
  EXPECT_NEAR(Pair({0.5}, {0}, withPower(8, -2)).F1(0), 32, kTol);
  // At L = L0 there is no force, also for P < 0 (sgn(0) = 0 rather than 0^-2 = inf).
  EXPECT_EQ(Pair({1}, {0}, withPower(8, -2)).F1(0), 0.0);
  // 2-D, P = 2: (3, 4), L0 = 3, e = 2: 4 K / L along (3, 4) with K = 0.5: F1 = -(0.4)(3, 4).
  Pair p({3, 4}, {0, 0}, [&] {
    LinkDef def = withPower(0.5, 2);
    def.restLength = 3;
    return def;
  }());
  EXPECT_NEAR(p.F1(0), -1.2, kTol);
  EXPECT_NEAR(p.F1(1), -1.6, kTol);
}

TEST(PowerLink, InverseSquareFieldWithZeroRestLength) {
  // P = -2, L0 = 0: K / L² toward mass 2 (the potential fields of fig. 4.3).
  for (double x : {0.5, 1.0, 2.0, 4.0}) {
    LinkDef def = WithRest(Link(0, 1, 3, 0), 0);
    def.power = -2;
    EXPECT_NEAR(Pair({x}, {0}, def).F1(0), -3 / (x * x), 1e-12 * 3 / (x * x));
  }
}

TEST(LengthLimits, NoForceOutsideLminLmax) {
  // eq. 4.18 as docs/design.md states it: Lmin < L < Lmax or no force at all (the damping too).
  auto limited = [](double d) {
    LinkDef def = WithRest(Link(0, 1, 2, d), 3);
    def.minLength = 2;
    def.maxLength = 5;
    return def;
  };
  EXPECT_NEAR(Pair({4}, {0}, limited(0)).F1(0), -2, kTol);   // inside: K (4 - 3)
  EXPECT_NEAR(Pair({2.5}, {0}, limited(0)).F1(0), 1, kTol);  // inside, compressed
  EXPECT_EQ(Pair({1.5}, {0}, limited(0)).F1(0), 0.0);        // below Lmin
  EXPECT_EQ(Pair({6}, {0}, limited(0)).F1(0), 0.0);          // above Lmax
  EXPECT_EQ(Pair({2}, {0}, limited(0)).F1(0), 0.0);          // the bounds are strict
  EXPECT_EQ(Pair({5}, {0}, limited(0)).F1(0), 0.0);
  // A moving mass outside the bounds gets no damping either.
  Model<double> m(1);
  m.AddMass(Mass(1, true, {6}));
  m.AddMass(Mass(1, false, {0}));
  m.AddLink(limited(10));
  m.SetSpeed(0, 0, 0.25);
  m.Step();
  m.Step();
  EXPECT_EQ(m.Masses().Force(0, 0), 0.0);
  EXPECT_DOUBLE_EQ(m.Masses().Position(0, 0), 6.5);
  // setLMax brings it back inside: the spring acts again.
  m.SetMaxLength(0, 10);
  m.Step();
  EXPECT_LT(m.Masses().Force(0, 0), -6);  // K (6.5 - 3) plus damping of the outward motion
}

TEST(GroundDamping, AddsMinusD2SpeedToEachMass) {
  // K = D = 0, D2 = 0.25: -D2 v on each end, with v = x[n] - x[n-1].
  for (auto kind : {IntegratorKind::kMsd, IntegratorKind::kSymplecticEuler}) {
    Model<double> m(2, kind);
    m.AddMass(Mass(1, true, {0, 0}));
    m.AddMass(Mass(1, true, {5, 0}));
    LinkDef def = Link(0, 1, 0, 0);
    def.groundDamping = 0.25;
    m.AddLink(def);
    m.SetSpeed(0, 0, 1);
    m.SetSpeed(1, 1, -2);
    m.Step();
    EXPECT_NEAR(m.Masses().Force(0, 0), -0.25, kTol);
    EXPECT_NEAR(m.Masses().Force(0, 1), 0, kTol);
    EXPECT_NEAR(m.Masses().Force(1, 0), 0, kTol);
    EXPECT_NEAR(m.Masses().Force(1, 1), 0.5, kTol);
  }
}

TEST(CooperMaddock, TwoLinksMakeEq420) {
  // eq. 4.20, Fk = -k (L - L0²/L), from two links: K with L0 = 0, P = 1 (gives K L), and
  // -K L0² with L0 = 0, P = -1 (gives -K L0² / L).
  const double k = 2, l0 = 1.5;
  for (double len : {0.5, 1.0, 1.5, 2.0, 3.0}) {
    Model<double> m(2);
    m.AddMass(Mass(1, true, {len * 0.6, len * 0.8}));
    m.AddMass(Mass(1, false, {0, 0}));
    m.AddLink(WithRest(Link(0, 1, k, 0), 0));
    LinkDef inverse = WithRest(Link(0, 1, -k * l0 * l0, 0), 0);
    inverse.power = -1;
    m.AddLink(inverse);
    m.Step();
    const double radial = -k * (len - l0 * l0 / len);  // along the unit vector (0.6, 0.8)
    EXPECT_NEAR(m.Masses().Force(0, 0), radial * 0.6, 1e-12) << len;
    EXPECT_NEAR(m.Masses().Force(0, 1), radial * 0.8, 1e-12) << len;
  }
}

TEST(TangentialLink, ForceAlongTheVectorOnly) {
  // eqs. 4.21-4.23: x1 - x2 = (1, 2, 3), vector (0, 0, 2): L = 3, L0 = 1, K = 2: F1 = (0, 0, -4).
  Pair p({1, 2, 3}, {0, 0, 0}, WithRest(Link(0, 1, 2, 0, LinkKind::kTangential, {0, 0, 2}), 1));
  EXPECT_EQ(p.F1(0), 0.0);
  EXPECT_EQ(p.F1(1), 0.0);
  EXPECT_NEAR(p.F1(2), -4, kTol);
  EXPECT_NEAR(p.F2(2), 4, kTol);
  EXPECT_DOUBLE_EQ(p.model.Links().Length(0), 3.0);
  // On the other side of the plane the force changes sign.
  Pair q({1, 2, -3}, {0, 0, 0}, WithRest(Link(0, 1, 2, 0, LinkKind::kTangential, {0, 0, 1}), 1));
  EXPECT_NEAR(q.F1(2), 4, kTol);
  // 2-D, oblique vector (1, 1): s = 4/√2, L0 = √2, K = 1: spring √2 over L = 2√2 along
  // s u = (2, 2): F1 = (-1, -1).
  Pair r({3, 1}, {0, 0}, WithRest(Link(0, 1, 1, 0, LinkKind::kTangential, {1, 1}), std::sqrt(2.0)));
  EXPECT_NEAR(r.F1(0), -1, kTol);
  EXPECT_NEAR(r.F1(1), -1, kTol);
}

TEST(NormalLink, ForceInTheHyperplaneOnly) {
  // eqs. 4.24-4.26: x1 - x2 = (3, 4, 7), normal to z: L = 5 in the xy plane, L0 = 2, K = 1:
  // F1 = -(3/5)(3, 4, 0).
  Pair p({3, 4, 7}, {0, 0, 0}, WithRest(Link(0, 1, 1, 0, LinkKind::kNormal, {0, 0, 1}), 2));
  EXPECT_NEAR(p.F1(0), -1.8, kTol);
  EXPECT_NEAR(p.F1(1), -2.4, kTol);
  EXPECT_EQ(p.F1(2), 0.0);
  EXPECT_DOUBLE_EQ(p.model.Links().Length(0), 5.0);
  // Oblique vector (1, 1, 0): the difference (2, 0, 1) leaves (1, -1, 1) in the plane, L = √3.
  Pair q({2, 0, 1}, {0, 0, 0}, WithRest(Link(0, 1, 1, 0, LinkKind::kNormal, {1, 1, 0}), 0));
  EXPECT_NEAR(q.F1(0), -1, kTol);  // K L / L times (1, -1, 1)
  EXPECT_NEAR(q.F1(1), 1, kTol);
  EXPECT_NEAR(q.F1(2), -1, kTol);
}

TEST(OrientedLink, ExactProjectionsIn13D) {
  // The report's eqs. are 3-D; the projections hold in every dimension (docs/design.md).
  std::vector<double> x1(13), x2(13, 0.0), u(13, 0.0);
  for (int a = 0; a < 13; ++a) x1[a] = a + 1;
  u[6] = 1;
  Pair t(x1, x2, WithRest(Link(0, 1, 1, 0, LinkKind::kTangential, u), 0));
  Pair n(x1, x2, WithRest(Link(0, 1, 1, 0, LinkKind::kNormal, u), 0));
  for (int a = 0; a < 13; ++a) {
    EXPECT_NEAR(t.F1(a), a == 6 ? -7.0 : 0.0, kTol);  // K (L - 0) along axis 7
    EXPECT_NEAR(n.F1(a), a == 6 ? 0.0 : -(a + 1.0), kTol);
  }
}

TEST(TableLink, ForceReadFromTheTable) {
  // Piecewise linear against elongation; extended beyond its ends.
  auto table = std::make_shared<const ForceTable>(ForceTable::FromPoints({-1, 0, 2}, {-3, 0, 4}));
  auto tableLink = [&](double l0) {
    LinkDef def = WithRest(Link(0, 1, 0, 0, LinkKind::kTable), l0);
    def.table = table;
    return def;
  };
  // (3, 4): L = 5, L0 = 4, e = 1: table 2, over L = 5, along (3, 4).
  Pair p({3, 4}, {0, 0}, tableLink(4));
  EXPECT_NEAR(p.F1(0), -1.2, kTol);
  EXPECT_NEAR(p.F1(1), -1.6, kTol);
  EXPECT_NEAR(Pair({5}, {0}, tableLink(2)).F1(0), -6, kTol);     // e = 3: 4 + (3 - 2) 2
  EXPECT_NEAR(Pair({1.5}, {0}, tableLink(2)).F1(0), 1.5, kTol);  // e = -0.5: -1.5
  EXPECT_NEAR(Pair({0.5}, {0}, tableLink(2.5)).F1(0), 6, kTol);  // e = -2: -3 + (-1)(3)
}

TEST(TableLink, FileIsReadAndBadLinesNameFileAndLine) {
  const auto dir = std::filesystem::temp_directory_path();
  const std::string good = (dir / "msd_test_table_good.txt").string();
  const std::string bad = (dir / "msd_test_table_bad.txt").string();
  std::ofstream(good) << "# elongation force\n-1 -2\n0 0\n\n1 5   # stiffer when stretched\n";
  std::ofstream(bad) << "0 0\n1 1\n2 x\n";
  const ForceTable t = ForceTable::Load(good);
  EXPECT_DOUBLE_EQ(t(0.5), 2.5);
  EXPECT_DOUBLE_EQ(t(-0.5), -1);
  try {
    ForceTable::Load(bad);
    ADD_FAILURE() << "a malformed table was accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(bad + ":3:"), std::string::npos) << e.what();
  }
  std::filesystem::remove(good);
  std::filesystem::remove(bad);
}

TEST(Links, RefusedDefinitions) {
  Model<double> m(2);
  m.AddMass(Mass(1, true, {0, 0}));
  m.AddMass(Mass(1, true, {1, 0}));
  EXPECT_THROW(m.AddLink(Link(0, 7, 1, 0)), std::invalid_argument);  // unknown mass
  EXPECT_THROW(m.AddLink(Link(0, 1, 1, 0, LinkKind::kTangential, {0, 0})), std::invalid_argument);
  EXPECT_THROW(m.AddLink(Link(0, 1, 1, 0, LinkKind::kNormal, {1})), std::invalid_argument);
  EXPECT_THROW(m.AddLink(Link(0, 1, NAN, 0)), std::invalid_argument);
  EXPECT_THROW(m.AddLink(Link(0, 1, 1, 0, LinkKind::kTable)), std::invalid_argument);
  EXPECT_EQ(m.LinkCount(), 0);
}

}  // namespace
}  // namespace msd::test
