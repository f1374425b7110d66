// Dynamic structure (§4.5): deletion keeps creation numbers and names consistent; and
// determinism: the same scene gives the same bits, checked by a hash of the state.
#include <cmath>
#include <random>

#include "tests/engine/test_util.h"

namespace msd::test {
namespace {

// A chain a - b - c - d (creation numbers 0..3), links ab, bc, cd (0..2).
Model<double> Chain(IntegratorKind kind = IntegratorKind::kMsd) {
  Model<double> m(2, kind);
  const char* names[] = {"a", "b", "c", "d"};
  for (int i = 0; i < 4; ++i) m.AddMass(Mass(1, i != 0, {1.0 * i, 0.1 * i}, names[i]));
  m.AddLink(Link(0, 1, 0.1, 0.01, LinkKind::kPlain, {}, "ab"));
  m.AddLink(Link(1, 2, 0.1, 0.01, LinkKind::kPlain, {}, "bc"));
  m.AddLink(Link(2, 3, 0.1, 0.01, LinkKind::kPlain, {}, "cd"));
  return m;
}

TEST(Deletion, DeletingAMassDeletesItsLinksAndKeepsNumbersAndNames) {
  Model<double> m = Chain();
  m.DeleteMass(m.Directory().MassIndexOfId(1));
  ASSERT_EQ(m.MassCount(), 3);
  ASSERT_EQ(m.LinkCount(), 1);  // ab and bc went with b
  EXPECT_EQ(m.Directory().MassIndexOfId(1), -1);
  EXPECT_EQ(m.Directory().MassIndexOfId(0), 0);
  EXPECT_EQ(m.Directory().MassIndexOfId(2), 1);
  EXPECT_EQ(m.Directory().MassIndexOfId(3), 2);
  EXPECT_EQ(m.Masses().Id(1), 2);
  EXPECT_EQ(m.Directory().MassName(1), "c");
  std::vector<int> named;
  m.Directory().MassesNamed("c", named);
  EXPECT_EQ(named, std::vector<int>{1});
  named.clear();
  m.Directory().MassesNamed("b", named);
  EXPECT_TRUE(named.empty());
  EXPECT_EQ(m.Directory().LinkIndexOfId(2), 0);
  EXPECT_EQ(m.Directory().LinkIndexOfId(0), -1);
  EXPECT_EQ(m.Directory().LinkName(0), "cd");
  EXPECT_EQ(m.Masses().Id(m.Links().Mass1(0)), 2);  // the surviving link still joins c and d
  EXPECT_EQ(m.Masses().Id(m.Links().Mass2(0)), 3);
  EXPECT_DOUBLE_EQ(m.Masses().Position(m.Directory().MassIndexOfId(3), 0), 3.0);
  // Numbers are never reused.
  EXPECT_EQ(m.AddMass(Mass(1, true, {9, 9}, "e")), 4);
  EXPECT_EQ(m.AddLink(Link(4, 3, 0.1, 0)), 3);
  m.DeleteLink(m.Directory().LinkIndexOfId(2));
  EXPECT_EQ(m.LinkCount(), 1);
  EXPECT_EQ(m.Links().Id(0), 3);
}

TEST(Deletion, TheRestSimulatesAsIfBuiltWithoutIt) {
  // Two separate chains; deleting a mass of the first mid-run leaves the second bit for bit
  // where it would have been, in every scheme.
  for (auto kind : {IntegratorKind::kMsd, IntegratorKind::kRk4, IntegratorKind::kVelocityVerlet}) {
    auto build = [&] {
      Model<double> m(1, kind);
      for (int i = 0; i < 6; ++i) m.AddMass(Mass(1, i % 3 != 0, {1.0 * i}));
      for (int i : {0, 1, 3, 4}) m.AddLink(Link(i, i + 1, 0.2, 0.01));
      m.AddForce(2, 0, 0.1);
      m.AddForce(5, 0, -0.1);
      return m;
    };
    Model<double> cut = build(), whole = build();
    cut.Run(50);
    whole.Run(50);
    cut.DeleteMass(1);
    for (int t = 0; t < 200; ++t) {
      cut.Step();
      whole.Step();
      for (int i = 3; i < 6; ++i)
        ASSERT_EQ(cut.Masses().Position(i - 1, 0), whole.Masses().Position(i, 0))
            << "scheme " << static_cast<int>(kind) << " tick " << t;
    }
    // The first chain's mass 2 lost its link to mass 1 and coasts.
    const double v = cut.Masses().Speed(1, 0);
    cut.Run(10);
    EXPECT_NEAR(cut.Masses().Speed(1, 0), v, 1e-12);
  }
}

TEST(Deletion, GrabFollowsTheIndexShift) {
  Model<double> m = Chain();
  m.GrabMass(m.Directory().MassIndexOfId(3));
  m.DeleteMass(m.Directory().MassIndexOfId(1));
  EXPECT_EQ(m.Grabbed(), m.Directory().MassIndexOfId(3));
  m.DeleteMass(m.Directory().MassIndexOfId(3));
  EXPECT_EQ(m.Grabbed(), -1);
  m.Run(10);  // still runs
}

// A 2-D 6x6 net with random links, pushed at random: a scene with every kind of link.
template <typename S>
Model<S> Net(IntegratorKind kind = IntegratorKind::kMsd, double nudge = 0) {
  Model<S> m(2, kind);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-0.1, 0.1);
  for (int i = 0; i < 36; ++i)
    m.AddMass(Mass(1 + 0.1 * (i % 5), i % 7 != 0, {i % 6 + u(rng), i / 6 + u(rng)}));
  for (int i = 0; i < 36; ++i) {
    if (i % 6 < 5) m.AddLink(Link(i, i + 1, 0.1, 0.01));
    if (i < 30) {
      LinkDef def = Link(i, i + 6, 0.1 + nudge, 0.01);
      def.power = (i % 3 == 0) ? 1.5 : 1.0;
      m.AddLink(def);
    }
    if (i % 4 == 0 && i < 29) m.AddLink(Link(i, i + 7, 0.05, 0.02, LinkKind::kTangential, {1, 2}));
    if (i % 5 == 0 && i < 29) m.AddLink(Link(i, i + 7, 0.05, 0.02, LinkKind::kNormal, {1, 0}));
  }
  for (int i = 0; i < 36; ++i) m.AddForce(i, i % 2, static_cast<S>(u(rng)));
  return m;
}

TEST(Determinism, SameSceneSameBits) {
  for (auto kind :
       {IntegratorKind::kMsd, IntegratorKind::kCentredDamping, IntegratorKind::kSymplecticEuler,
        IntegratorKind::kVelocityVerlet, IntegratorKind::kRk4}) {
    Model<double> a = Net<double>(kind), b = Net<double>(kind);
    a.Run(2000);
    b.Run(2000);
    EXPECT_EQ(HashPositions(a), HashPositions(b));
    // The hash sees a change of one part in 1e15 of one stiffness.
    Model<double> c = Net<double>(kind, 1e-16);
    c.Run(2000);
    EXPECT_NE(HashPositions(a), HashPositions(c));
  }
}

TEST(Determinism, FloatAndDoubleDifferButStayClose) {
  Model<double> d = Net<double>();
  Model<float> f = Net<float>();
  d.Run(200);
  f.Run(200);
  Model<float> f2 = Net<float>();
  f2.Run(200);
  EXPECT_EQ(HashPositions(f), HashPositions(f2));  // float is deterministic too
  double worst = 0;
  bool differ = false;
  for (int i = 0; i < d.MassCount(); ++i)
    for (int a = 0; a < 2; ++a) {
      worst = std::max(worst, std::abs(d.Masses().Position(i, a) - f.Masses().Position(i, a)));
      differ |= d.Masses().Position(i, a) != static_cast<double>(f.Masses().Position(i, a));
    }
  EXPECT_TRUE(differ);
  EXPECT_LT(worst, 1e-4);  // float rounding, 200 ticks on positions of order 5
}

}  // namespace
}  // namespace msd::test
