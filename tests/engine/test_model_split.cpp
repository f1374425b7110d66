// Issue 25, finding 6: the Model split the way Box2D splits a body. One LinkParams serves the
// scene's link, the typed message and the creation call; creation numbers find their index in
// O(1) through delete, undelete and clear.
#include <random>

#include "engine/msd_program.h"
#include "tests/engine/test_util.h"

namespace msd::test {
namespace {

Model<double> Pair() {
  Model<double> m(1);
  m.AddMass(Mass(1, false, {0.0}, "a"));
  m.AddMass(Mass(1, true, {2.0}, "b"));
  m.ReserveCapacity({.masses = 8, .links = 8, .sideRows = 8, .names = 8, .tables = 1});
  return m;
}

// TryAddLink takes every LinkParams field: D2 and L0 as AddLink does (it took neither when it
// was 12 positional arguments), so a link made by a message equals one made from a LinkDef.
TEST(LinkParams, TheCreationCallMakesTheLinkALinkDefMakes) {
  LinkDef def = WithRest(Link(0, 1, 0.3, 0.02), 1.5);
  def.groundDamping = 0.01;
  def.power = 2;
  def.minLength = 0.5;
  def.maxLength = 9;
  Model<double> fromDef = Pair();
  fromDef.AddLink(def);
  Model<double> fromCall = Pair();
  const LinkParams& params = def;  // the LinkDef's own parameters
  ASSERT_EQ(fromCall.TryAddLink(params, {.nameId = 0, .mass1 = 0, .mass2 = 1}), 0);
  EXPECT_EQ(fromCall.Links().GroundDamping(0), 0.01);
  EXPECT_EQ(fromCall.Links().RestLength(0), 1.5);
  for (int t = 0; t < 50; ++t) {
    fromDef.Step();
    fromCall.Step();
  }
  EXPECT_EQ(fromCall.Masses().Position(1, 0), fromDef.Masses().Position(1, 0));
  // Without a rest length, L0 is the length at creation (msd).
  LinkParams plain;
  plain.stiffness = 0.1;
  ASSERT_EQ(fromCall.TryAddLink(plain, {.nameId = 0, .mass1 = 0, .mass2 = 1}), 1);
  EXPECT_EQ(fromCall.Links().RestLength(1), fromCall.Links().Length(1));
}

TEST(LinkParams, TheCreationCallRefusesWhatAddLinkRefuses) {
  Model<double> m = Pair();
  LinkParams bad;
  bad.groundDamping = NAN;
  EXPECT_EQ(m.TryAddLink(bad, {.mass1 = 0, .mass2 = 1}), -1);
  bad = {};
  bad.hasRestLength = true;
  bad.restLength = INFINITY;
  EXPECT_EQ(m.TryAddLink(bad, {.mass1 = 0, .mass2 = 1}), -1);
  LinkParams signedDamped;
  signedDamped.kind = LinkKind::kSigned;
  signedDamped.groundDamping = 0.1;
  EXPECT_EQ(m.TryAddLink(signedDamped, {.mass1 = 0, .mass2 = 1}), -1);
  EXPECT_THROW(m.AddLink([] {
    LinkDef d = Link(0, 1, 0.1, 0, LinkKind::kSigned);
    d.groundDamping = 0.1;
    return d;
  }()),
               std::invalid_argument);
  LinkParams oriented;
  oriented.kind = LinkKind::kTangential;  // without its vector
  EXPECT_EQ(m.TryAddLink(oriented, {.mass1 = 0, .mass2 = 1}), -1);
  EXPECT_EQ(m.LinkCount(), 0);
}

// TryAddMass takes a MassParams, as TryAddLink takes a LinkParams (it was 5 positional
// arguments): the creation call, given a MassDef's own parameters, makes the mass AddMass
// makes from the MassDef, and refuses what AddMass refuses.
TEST(MassParams, TheCreationCallMakesTheMassAMassDefMakes) {
  MassDef def;
  def.name = "m";
  def.mass = 2.5;
  def.mobile = false;
  def.position = {0.5, -1.0};
  Model<double> fromDef(2);
  fromDef.AddMass(def);
  Model<double> fromCall(2);
  fromCall.ReserveCapacity({.masses = 4, .links = 0, .sideRows = 0, .names = 4, .tables = 0});
  const std::uint32_t name = fromCall.Directory().InternName("m");
  const MassParams& params = def;  // the MassDef's own parameters
  ASSERT_EQ(fromCall.TryAddMass(params, {.nameId = name, .position = def.position.data()}), 0);
  EXPECT_EQ(fromCall.Masses().Mass(0), fromDef.Masses().Mass(0));
  EXPECT_EQ(fromCall.Masses().IsMobile(0), fromDef.Masses().IsMobile(0));
  EXPECT_FALSE(fromCall.Masses().IsMobile(0));
  EXPECT_EQ(fromCall.Masses().Position(0, 1), -1.0);
  EXPECT_EQ(fromCall.Directory().MassName(0), "m");
  const double x[] = {0.0, 0.0};
  EXPECT_EQ(fromCall.TryAddMass({.mass = 0.0}, {.nameId = name, .position = x}), -1);
  EXPECT_THROW(fromDef.AddMass([] {
    MassDef d;
    d.mass = 0.0;
    d.position = {0.0, 0.0};
    return d;
  }()),
               std::invalid_argument);
  EXPECT_EQ(fromCall.TryAddMass({.mass = NAN}, {.nameId = name, .position = x}), -1);
  EXPECT_EQ(fromCall.TryAddMass({}, {.nameId = name}), -1);  // no position
  EXPECT_EQ(fromCall.TryAddMass({}, {.nameId = name, .position = x, .restoreId = 0}),
            -1);  // in use
  EXPECT_EQ(fromCall.MassCount(), 1);
}

// The message carries the same struct: what the parser reads is what the model makes.
TEST(LinkParams, TheMessageCarriesThem) {
  const MsdMessage msg = ParseMsdText("link s 0 1 0.25 0.03 2 0.1 7", 1);
  EXPECT_EQ(msg.link.kind, LinkKind::kPlain);
  EXPECT_EQ(msg.link.stiffness, 0.25);
  EXPECT_EQ(msg.link.damping, 0.03);
  EXPECT_EQ(msg.link.power, 2);
  EXPECT_EQ(msg.link.minLength, 0.1);
  EXPECT_EQ(msg.link.maxLength, 7);
  Model<double> m = Pair();
  ASSERT_EQ(RunMsdMessage(m, msg), MsdResult::kApplied);
  EXPECT_EQ(m.Links().Stiffness(0), 0.25);
  EXPECT_EQ(m.Links().Power(0), 2);
  EXPECT_EQ(m.Links().MaxLength(0), 7);
}

// The index of every creation number, by a linear scan: what MassIndexOfId must agree with.
int ScanMass(const Model<double>& m, int id) {
  for (int i = 0; i < m.MassCount(); ++i)
    if (m.Masses().Id(i) == id) return i;
  return -1;
}
int ScanLink(const Model<double>& m, int id) {
  for (int i = 0; i < m.LinkCount(); ++i)
    if (m.Links().Id(i) == id) return i;
  return -1;
}

void ExpectIndexAgrees(const Model<double>& m, int step) {
  for (int id = -1; id <= m.Directory().NextMassId() + 1; ++id)
    ASSERT_EQ(m.Directory().MassIndexOfId(id), ScanMass(m, id))
        << "mass " << id << " at step " << step;
  for (int id = -1; id <= m.Directory().NextLinkId() + 1; ++id)
    ASSERT_EQ(m.Directory().LinkIndexOfId(id), ScanLink(m, id))
        << "link " << id << " at step " << step;
}

// Random structural edits (the messages' own paths: creation within room, delete, undelete,
// clear), and after each one every number's index is the one a scan finds.
TEST(IdIndex, StaysRightThroughDeleteUndeleteAndClear) {
  std::mt19937 rng(25);
  Model<double> m(1);
  m.ReserveCapacity({.masses = 64, .links = 128, .sideRows = 0, .names = 4, .tables = 0});
  const std::uint32_t name = m.Directory().InternName("x");
  std::vector<int> deletedMasses, deletedLinks;
  for (int step = 0; step < 3000; ++step) {
    const int op = static_cast<int>(rng() % 100);
    if (op < 30 && m.MassCount() < 60) {
      const double x[] = {static_cast<double>(rng() % 100)};
      ASSERT_GE(m.TryAddMass({}, {.nameId = name, .position = x}), 0);
    } else if (op < 55 && m.MassCount() >= 2 && m.LinkCount() < 120) {
      LinkParams p;
      p.stiffness = 0.01;
      const int a = static_cast<int>(rng() % static_cast<unsigned>(m.MassCount()));
      const int b = (a + 1) % m.MassCount();
      ASSERT_GE(m.TryAddLink(p, {.nameId = name, .mass1 = a, .mass2 = b}), 0);
    } else if (op < 68 && m.MassCount() > 0) {
      const int i = static_cast<int>(rng() % static_cast<unsigned>(m.MassCount()));
      deletedMasses.push_back(m.Masses().Id(i));
      m.DeleteMass(i);
    } else if (op < 80 && m.LinkCount() > 0) {
      const int l = static_cast<int>(rng() % static_cast<unsigned>(m.LinkCount()));
      deletedLinks.push_back(m.Links().Id(l));
      m.DeleteLink(l);
    } else if (op < 90 && !deletedMasses.empty() && m.MassCount() < 60) {  // undelete a mass
      const int id = deletedMasses.back();
      deletedMasses.pop_back();
      const double x[] = {1.0};
      if (id < m.Directory().NextMassId() && m.Directory().MassIndexOfId(id) < 0) {
        ASSERT_EQ(m.TryAddMass({}, {.nameId = name, .position = x, .restoreId = id}), id);
      }
    } else if (op < 98 && !deletedLinks.empty() && m.MassCount() >= 2 && m.LinkCount() < 120) {
      const int id = deletedLinks.back();
      deletedLinks.pop_back();
      LinkParams p;
      if (id < m.Directory().NextLinkId() && m.Directory().LinkIndexOfId(id) < 0) {
        ASSERT_EQ(m.TryAddLink(p, {.nameId = name, .mass1 = 0, .mass2 = 1, .restoreId = id}), id);
      }
    } else if (op >= 98) {
      m.Clear();
      deletedMasses.clear();
      deletedLinks.clear();
    }
    ExpectIndexAgrees(m, step);
    if (HasFatalFailure()) return;
  }
  // A copy and an assignment carry the index with them.
  Model<double> copy = m;
  ExpectIndexAgrees(copy, -1);
  Model<double> big(1);
  big.ReserveCapacity({.masses = 1000, .links = 1000, .sideRows = 0, .names = 4, .tables = 0});
  big = m;
  ExpectIndexAgrees(big, -2);
}

// Growth beyond the room (AddMass, AddLink allocate) keeps every number found.
TEST(IdIndex, FollowsTheRowsWhenTheyGrow) {
  Model<double> m(1);
  for (int i = 0; i < 5000; ++i) m.AddMass(Mass(1, true, {1.0 * i}));
  for (int i = 0; i + 1 < 5000; i += 2) m.AddLink(Link(i, i + 1, 0.1, 0));
  for (int i = 4000; i >= 0; i -= 7) m.DeleteMass(i);
  ExpectIndexAgrees(m, 0);
}

}  // namespace
}  // namespace msd::test
