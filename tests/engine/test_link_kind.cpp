// A link's kind changed while the model runs (Model::SetLinkKind, issue 6) and the side table
// of the oriented links kept in link order through kind changes and deletions.
#include <gtest/gtest.h>

#include <cstring>
#include <stdexcept>
#include <vector>

#include "engine/model.h"
#include "test_util.h"

namespace msd::test {
namespace {

// Three masses in 2-D and three links: 0 tangential along y, 1 plain, 2 normal to x.
Model<double> ThreeLinks() {
  Model<double> m(2);
  m.AddMass(Mass(1, false, {0, 0}));
  m.AddMass(Mass(1, true, {3, 4}));
  m.AddMass(Mass(1, true, {6, 1}));
  m.AddLink(WithRest(Link(0, 1, 1, 0, LinkKind::kTangential, {0, 1}), 1));
  m.AddLink(WithRest(Link(1, 2, 1, 0), 1));
  m.AddLink(WithRest(Link(0, 2, 1, 0, LinkKind::kNormal, {1, 0}), 1));
  return m;
}

TEST(LinkKind, PlainBecomesTangentialThenNormalThenPlain) {
  Model<double> m = ThreeLinks();
  const double y[] = {0, 1}, x[] = {2, 0};  // not unit: normalised
  // Link 1 joins (3, 4) and (6, 1): d = (-3, 3). Tangential to y: L = 3 along y.
  m.SetLinkKind(1, LinkKind::kTangential, y);
  EXPECT_EQ(m.Links().Kind(1), LinkKind::kTangential);
  EXPECT_EQ(m.Links().Direction(1)[0], 0.0);
  EXPECT_EQ(m.Links().Direction(1)[1], 1.0);
  EXPECT_DOUBLE_EQ(m.Links().Length(1), 3.0);
  // The rows of the other two stay theirs: inserted in link order.
  EXPECT_EQ(m.Links().Direction(0)[1], 1.0);
  EXPECT_EQ(m.Links().Direction(2)[0], 1.0);
  m.SetLinkKind(1, LinkKind::kNormal, x);  // normal to x: L = |d_y| = 3
  EXPECT_EQ(m.Links().Kind(1), LinkKind::kNormal);
  EXPECT_EQ(m.Links().Direction(1)[0], 1.0);
  EXPECT_DOUBLE_EQ(m.Links().Length(1), 3.0);
  m.SetLinkKind(1, LinkKind::kPlain, {});
  EXPECT_EQ(m.Links().Kind(1), LinkKind::kPlain);
  EXPECT_DOUBLE_EQ(m.Links().Length(1), std::sqrt(18.0));
  EXPECT_EQ(m.Links().Direction(2)[0], 1.0);  // its row moved down one place with the erase
  EXPECT_EQ(m.Links().Direction(0)[1], 1.0);
}

TEST(LinkKind, ForceAfterTheChangeIsTheNewKinds) {
  // Mass 0 at (3, 4), fixed mass 1 at (6, 1): d = x0 - x1 = (-3, 3). Turned tangential along
  // y with L0 = 1 (eq. 4.21-4.23): d projected is (0, 3), L = 3, F = K (L - L0) / L = 2/3, and
  // mass 0 gets -F d = (0, -2), pulled down towards mass 1; nothing along x.
  Model<double> m(2);
  m.AddMass(Mass(1, true, {3, 4}));
  m.AddMass(Mass(1, false, {6, 1}));
  m.AddLink(WithRest(Link(0, 1, 1, 0), 1));
  const double y[] = {0, 1};
  m.SetLinkKind(0, LinkKind::kTangential, y);
  m.Step();
  EXPECT_NEAR(m.Masses().Force(0, 0), 0.0, 1e-12);
  EXPECT_NEAR(m.Masses().Force(0, 1), -2.0, 1e-12);
}

TEST(LinkKind, ChangedAtCreationTicksAsIfCreatedSo) {
  // With the rest length given, a plain link turned tangential before the first tick runs bit
  // for bit as the same link created tangential: L[n-1] restarts at the new kind's length.
  auto chain = [](LinkKind kind) {
    Model<double> m(2);
    for (int i = 0; i < 8; ++i) m.AddMass(Mass(1, i > 0, {double(i), 0.1 * (i % 3)}));
    for (int i = 0; i + 1 < 8; ++i)
      m.AddLink(WithRest(Link(i, i + 1, 0.05, 0.02, i == 3 ? kind : LinkKind::kPlain,
                              i == 3 && kind != LinkKind::kPlain ? std::vector<double>{1, 1}
                                                                 : std::vector<double>{}),
                         0.9));
    m.SetSpeed(7, 1, 0.05);
    return m;
  };
  Model<double> created = chain(LinkKind::kTangential);
  Model<double> changed = chain(LinkKind::kPlain);
  const double v[] = {1, 1};
  const std::uint64_t before = changed.StructureVersion();
  changed.SetLinkKind(3, LinkKind::kTangential, v);
  EXPECT_NE(changed.StructureVersion(), before);  // it left the linear group: a new plan
  created.Run(500);
  changed.Run(500);
  EXPECT_EQ(HashPositions(created), HashPositions(changed));
  EXPECT_NE(HashPositions(created), HashPositions(chain(LinkKind::kPlain)));
}

TEST(LinkKind, InReservedRoomEqualsTheDirectChangeAndWithoutRoomIsRefused) {
  // The audio thread's path (TrySetLinkKind: a side-table row inserted within reserved room)
  // gives the bits of the direct change; with no room it refuses and changes nothing.
  Model<double> direct = ThreeLinks();
  Model<double> live = ThreeLinks();
  const double v[] = {1, -2};
  direct.SetLinkKind(1, LinkKind::kTangential, v);
  Model<double> tight = live;  // a copy has only the room it uses
  Model<double>::Capacity room = live.Capacities();
  room.sideRows += 1;
  live.ReserveCapacity(room);
  ASSERT_TRUE(live.TrySetLinkKind(1, LinkKind::kTangential, v));
  EXPECT_EQ(live.StructureVersion(), direct.StructureVersion());
  EXPECT_FALSE(tight.TrySetLinkKind(1, LinkKind::kTangential, v));
  EXPECT_EQ(tight.Links().Kind(1), LinkKind::kPlain);
  direct.Run(200);
  live.Run(200);
  EXPECT_EQ(HashPositions(direct), HashPositions(live));
}

TEST(LinkKind, BadChangesAreRefused) {
  Model<double> m = ThreeLinks();
  const double zero[] = {0, 0}, three[] = {1, 0, 0}, inf[] = {HUGE_VAL, 0};
  EXPECT_THROW(m.SetLinkKind(1, LinkKind::kTangential, zero), std::invalid_argument);
  EXPECT_THROW(m.SetLinkKind(1, LinkKind::kTangential, three), std::invalid_argument);
  EXPECT_THROW(m.SetLinkKind(1, LinkKind::kNormal, inf), std::invalid_argument);
  EXPECT_THROW(m.SetLinkKind(1, LinkKind::kTable, {}), std::invalid_argument);
  EXPECT_EQ(m.Links().Kind(1), LinkKind::kPlain);  // unchanged
}

TEST(SideTable, DeletingAPlainLinkBeforeAnOrientedOneKeepsItsVector) {
  // A plain link deleted just before a tangential one: the tangential link keeps its vector
  // and its row (the side table was once erased by the wrong link's kind).
  Model<double> m = ThreeLinks();
  m.DeleteLink(1);  // plain; link 2 (normal to x) becomes link 1
  ASSERT_EQ(m.LinkCount(), 2);
  EXPECT_EQ(m.Links().Kind(1), LinkKind::kNormal);
  EXPECT_EQ(m.Links().Direction(1)[0], 1.0);
  EXPECT_EQ(m.Links().Direction(0)[1], 1.0);
  // (0,0)-(6,1) normal to x: L = 1.
  EXPECT_DOUBLE_EQ(m.Links().Length(1), 1.0);
  m.DeleteLink(0);  // tangential; the normal link keeps its row
  EXPECT_EQ(m.Links().Kind(0), LinkKind::kNormal);
  EXPECT_EQ(m.Links().Direction(0)[0], 1.0);
  EXPECT_DOUBLE_EQ(m.Links().Length(0), 1.0);
}

}  // namespace
}  // namespace msd::test
