// msd scripts (docs/design.md "msd scripts"): every message parsed and applied, and
// every kind of bad script refused with the file and line.
#include <string>

#include "instruments/scene/msd_script.h"
#include "tests/engine/test_util.h"

namespace msd::test {
namespace {

Model<double> Build(const std::string& text) {
  return BuildModel<double>(ParseMsdScript(text, "t.msd"));
}

int MassNamed(const Model<double>& m, const std::string& name) {
  std::vector<int> out;
  m.Directory().MassesNamed(name, out);
  return out.size() == 1 ? out[0] : -1;
}

TEST(MsdScript, MassesAndLinksOfEveryKind) {
  const auto m = Build(
      "dims 3\n"
      "mass c fixed 1 0 0 0\n"
      "mass a mobile 2 3 4 0   # a comment\n"
      "mass b 1 0.5 0 0 7 ; mass z 0 1 1 1 1\n"  // 1/0 for mobile/fixed; ';' separates
      "link l a c 0.1 0.01\n"
      "link p a c 0.2 0.02 2 0.5 9\n"  // Pow Lmin Lmax
      "tLink t b c 0.3 0.03 0 0 2\n"
      "nLink n b c 0.4 0.04 0 0 1 -2 1 inf\n");
  ASSERT_EQ(m.MassCount(), 4);
  EXPECT_FALSE(m.Masses().IsMobile(MassNamed(m, "c")));
  EXPECT_TRUE(m.Masses().IsMobile(MassNamed(m, "a")));
  EXPECT_TRUE(m.Masses().IsMobile(MassNamed(m, "b")));
  EXPECT_FALSE(m.Masses().IsMobile(MassNamed(m, "z")));
  EXPECT_EQ(m.Masses().Mass(MassNamed(m, "a")), 2.0);
  EXPECT_EQ(m.Masses().Position(MassNamed(m, "a"), 1), 4.0);
  EXPECT_EQ(m.Masses().Position(MassNamed(m, "b"), 2), 7.0);
  ASSERT_EQ(m.LinkCount(), 4);
  EXPECT_EQ(m.Links().Kind(0), LinkKind::kPlain);
  EXPECT_EQ(m.Links().RestLength(0), 5.0);  // the distance at creation, as msd
  EXPECT_EQ(m.Links().Stiffness(1), 0.2);
  EXPECT_EQ(m.Links().Damping(1), 0.02);
  EXPECT_EQ(m.Links().Power(1), 2.0);
  EXPECT_EQ(m.Links().MinLength(1), 0.5);
  EXPECT_EQ(m.Links().MaxLength(1), 9.0);
  EXPECT_EQ(m.Links().Kind(2), LinkKind::kTangential);
  EXPECT_EQ(m.Links().RestLength(2), 7.0);    // the component along z
  EXPECT_EQ(m.Links().Direction(2)[2], 1.0);  // normalised
  EXPECT_EQ(m.Links().Kind(3), LinkKind::kNormal);
  EXPECT_EQ(m.Links().RestLength(3), 0.0);  // b - c = (0, 0, 7) has nothing in the xy plane
  EXPECT_EQ(m.Masses().Mass(MassNamed(m, "b")), 0.5);
  EXPECT_EQ(m.Links().Power(3), -2.0);
  EXPECT_EQ(m.Links().MinLength(3), 1.0);
  EXPECT_EQ(m.Links().MaxLength(3), INFINITY);
  EXPECT_EQ(m.Directory().LinkName(2), "t");
  EXPECT_EQ(m.Directory().MassName(m.Links().Mass1(2)), "b");
}

TEST(MsdScript, NamesAddressEveryElementThatCarriesThem) {
  const auto m = Build(
      "dims 1\n"
      "mass g fixed 1 0\n"
      "mass s mobile 1 1\nmass s mobile 1 2\nmass s mobile 1 3\n"
      "link k g s 0.1 0\n"  // one link per mass named s
      "setK k 0.3\n"
      "forceX s 2\n"
      "setM 2 4\n");  // by creation number
  ASSERT_EQ(m.LinkCount(), 3);
  for (int l = 0; l < 3; ++l) EXPECT_EQ(m.Links().Stiffness(l), 0.3);
  EXPECT_EQ(m.Masses().Mass(2), 4.0);
  Model<double> run = m;
  run.Step();
  for (int i = 1; i <= 3; ++i) EXPECT_EQ(run.Masses().Force(i, 0), 2.0);
}

TEST(MsdScript, ForcesPositionsWallsAndParameters) {
  auto m = Build(
      "dims 3\n"
      "mass f fixed 1 0 0 0\n"
      "mass a mobile 1 1 0 0\n"
      "link l f a 0 0\n"
      "forceX a 1; forceY a 2; forceZ a 3; forceN 1 a 0.5\n"
      "posY a 5\n"
      "posN 3 a -1\n"
      "Xmin -2; Xmax 2; Ymin -3; Ymax 6; Zmin -4; Zmax 4\n"
      "Nmin 2 -3.5\nNmax 3 4.5\n"
      "setK l 0.1; setD l 0.01; setD2 l 0.001; setL l 1.5\n"
      "setLMin l 0.25; setLMax l 8\n"
      "setM a 2\n");
  const int a = MassNamed(m, "a");
  EXPECT_EQ(m.Masses().Position(a, 1), 5.0);
  EXPECT_EQ(m.Masses().Position(a, 2), -1.0);
  EXPECT_EQ(m.WallMin(0), -2.0);
  EXPECT_EQ(m.WallMax(0), 2.0);
  EXPECT_EQ(m.WallMin(1), -3.5);  // Nmin 2 after Ymin
  EXPECT_EQ(m.WallMax(1), 6.0);
  EXPECT_EQ(m.WallMin(2), -4.0);
  EXPECT_EQ(m.WallMax(2), 4.5);
  EXPECT_EQ(m.Links().Stiffness(0), 0.1);
  EXPECT_EQ(m.Links().Damping(0), 0.01);
  EXPECT_EQ(m.Links().GroundDamping(0), 0.001);
  EXPECT_EQ(m.Links().RestLength(0), 1.5);
  EXPECT_EQ(m.Links().MinLength(0), 0.25);
  EXPECT_EQ(m.Links().MaxLength(0), 8.0);
  EXPECT_EQ(m.Masses().Mass(a), 2.0);
  // Position messages zero the speed, as msd: after one tick the mass moved by the forces
  // (1.5, 2, 3) plus the link's pull, over M = 2.
  m.SetStiffness(0, 0);
  m.SetDamping(0, 0);
  m.SetGroundDamping(0, 0);
  m.Step();
  EXPECT_EQ(m.Masses().Force(a, 0), 1.5);  // forceX and forceN 1 add up
  EXPECT_EQ(m.Masses().Force(a, 1), 2.0);
  EXPECT_EQ(m.Masses().Force(a, 2), 3.0);
  EXPECT_DOUBLE_EQ(m.Masses().Position(a, 0), 1.75);
  EXPECT_DOUBLE_EQ(m.Masses().Position(a, 1), 6.0);  // 5 + 1, clamped at Ymax 6
  EXPECT_DOUBLE_EQ(m.Masses().Position(a, 2), 0.5);
}

TEST(MsdScript, FixedMobileAndDeletion) {
  auto m = Build(
      "dims 2\n"
      "mass a mobile 1 0 0\nmass b mobile 1 1 0\nmass c mobile 1 2 0\n"
      "link ab a b 0.1 0\nlink bc b c 0.1 0\nlink ca c a 0.1 0\n"
      "setFixed a\nsetFixed c\nsetMobile c\n"
      "deleteLink bc\n"
      "deleteMass 1\n");  // b: takes ab with it
  ASSERT_EQ(m.MassCount(), 2);
  EXPECT_FALSE(m.Masses().IsMobile(0));
  EXPECT_TRUE(m.Masses().IsMobile(1));
  ASSERT_EQ(m.LinkCount(), 1);
  EXPECT_EQ(m.Directory().LinkName(0), "ca");
  EXPECT_EQ(m.Links().Id(0), 2);
  EXPECT_EQ(m.Masses().Id(1), 2);
}

TEST(MsdScript, AtTickAppliesBeforeThatStep) {
  const MsdScript script = ParseMsdScript(
      "dims 1\nmass a mobile 1 0\n"
      "at 5 forceX a 1\n"
      "at 2 posX a 10\n"
      "at 5 forceX a 1 ; at 7 setM a 4\n",
      "t.msd");
  ASSERT_EQ(script.scheduled.size(), 4u);
  EXPECT_EQ(script.scheduled[0].atTick, 2);  // sorted by tick, file order within a tick
  EXPECT_EQ(script.scheduled[1].line, 3);
  EXPECT_EQ(script.scheduled[2].line, 5);
  Model<double> m = BuildModel<double>(script);
  MsdSchedule schedule(script, m);
  MsdCounters counters;
  std::vector<double> x;
  for (int t = 0; t < 9; ++t) {
    schedule.RunBefore(m, t, counters, nullptr, [] {});
    m.Step();
    x.push_back(m.Masses().Position(0, 0));
  }
  // Ticks 1, 2: at rest at 0; posX before step 2; both forces before step 5 move it by 2.
  EXPECT_EQ(x[1], 0.0);
  EXPECT_EQ(x[2], 10.0);  // state after step 2
  EXPECT_EQ(x[4], 10.0);
  EXPECT_EQ(x[5], 12.0);  // after step 5: F/M = 2
  EXPECT_EQ(x[6], 14.0);
  EXPECT_EQ(m.Masses().Mass(0), 4.0);
}

// Each bad script: the message must name the file and the line.
void ExpectRefused(const std::string& text, int line, const std::string& words) {
  try {
    ParseMsdScript(text, "bad.msd");
    ADD_FAILURE() << "accepted:\n" << text;
  } catch (const ScriptError& e) {
    const std::string what = e.what();
    EXPECT_EQ(what.rfind("bad.msd:" + std::to_string(line) + ":", 0), 0u) << what;
    EXPECT_NE(what.find(words), std::string::npos) << what;
    EXPECT_EQ(what.find('\n'), std::string::npos) << "one line: " << what;
  }
}

TEST(MsdScript, BadScriptsAreRefusedWithFileAndLine) {
  const std::string head = "dims 2\nmass a mobile 1 0 0\nmass b fixed 1 1 0\n";  // lines 1-3
  ExpectRefused(head + "jump a 1\n", 4, "unknown message");
  ExpectRefused(head + "forceX a\n", 4, "argument");
  ExpectRefused(head + "link l a b 1\n", 4, "argument");
  ExpectRefused(head + "link l a b 1 0 1 0 9 4\n", 4, "argument");  // 9: more than 8
  ExpectRefused(head + "mass c mobile 1 0\n", 4, "argument");       // one position in 2-D
  ExpectRefused(head + "forceX nobody 1\n", 4, "nobody");
  ExpectRefused(head + "forceX 7 1\n", 4, "creation number 7");
  ExpectRefused(head + "setK nolink 1\n", 4, "nolink");
  ExpectRefused(head + "forceX a nan\n", 4, "not finite");
  ExpectRefused(head + "posY a inf\n", 4, "not finite");
  ExpectRefused(head + "link l a b 1 -inf\n", 4, "not finite");
  ExpectRefused(head + "forceX a 1x\n", 4, "not a number");
  ExpectRefused("mass a mobile 1 0\n", 1, "dims");       // missing dims
  ExpectRefused("# nothing\n\n", 1, "dims");             // empty
  ExpectRefused(head + "dims 2\n", 4, "first message");  // dims not first
  ExpectRefused("dims 0\n", 1, "dimension");
  ExpectRefused("dims x\n", 1, "dimension");
  ExpectRefused(head + "forceN 3 a 1\n", 4, "DIM");  // bad DIM in 2-D
  ExpectRefused(head + "posN 0 a 1\n", 4, "DIM");
  ExpectRefused(head + "Nmin 9 1\n", 4, "DIM");
  ExpectRefused(head + "forceZ a 1\n", 4, "axis Z");
  ExpectRefused(head + "mass c mobile 0 1 1\n", 4, "M");  // M <= 0
  ExpectRefused(head + "mass c mobile -1 1 1\n", 4, "M");
  ExpectRefused(head + "setM a 0\n", 4, "mass must be > 0");
  ExpectRefused(head + "mass c sometimes 1 1 1\n", 4, "mobile");
  ExpectRefused(head + "tLink t a b 1 0 0 0\n", 4, "vector is zero");  // zero vector
  ExpectRefused(head + "nLink t a b 1 0 0 0 1 0 9\n", 4, "vector is zero");
  ExpectRefused(head + "at -1 forceX a 1\n", 4, "TICK");
  ExpectRefused(head + "at 3\n", 4, "at");
  ExpectRefused(head + "at 3 forceX ghost 1\n", 4, "ghost");       // scheduled ones are checked too
  ExpectRefused(head + "forceX a 1 ; forceY a\n", 4, "argument");  // after a ';'
  ExpectRefused(head + "deleteMass a\nforceX a 1\n", 5, "'a'");    // gone by then
}

TEST(MsdScript, LinkTailsTakeAnyPrefixOfPowLminLmax) {
  // As msd does: `link field sun probe 0.5 0 -2` gives Pow -2 with the default limits.
  const auto m = Build(
      "dims 2\nmass sun fixed 1 0 0\nmass probe mobile 1 3 4\n"
      "link field sun probe 0.5 0 -2\n"
      "link two sun probe 0.5 0 2 0.25\n"
      "tLink t sun probe 0.5 0 1 0 3\n"
      "nLink n sun probe 0.5 0 0 1 1 0.5 7\n");
  ASSERT_EQ(m.LinkCount(), 4);
  EXPECT_EQ(m.Links().Power(0), -2.0);
  EXPECT_EQ(m.Links().MinLength(0), 0.0);
  EXPECT_EQ(m.Links().MaxLength(0), INFINITY);
  EXPECT_EQ(m.Links().Power(1), 2.0);
  EXPECT_EQ(m.Links().MinLength(1), 0.25);
  EXPECT_EQ(m.Links().MaxLength(1), INFINITY);
  EXPECT_EQ(m.Links().Power(2), 3.0);
  EXPECT_EQ(m.Links().Power(3), 1.0);
  EXPECT_EQ(m.Links().MinLength(3), 0.5);
  EXPECT_EQ(m.Links().MaxLength(3), 7.0);
}

TEST(MsdScript, BangStepsTheModelAndResetRestoresIt) {
  // bang computes the next state (§4.5.2): two bangs at load are two steps.
  const std::string head =
      "dims 1\nmass a fixed 1 0\nmass m mobile 1 1\nlink s a m 0.1 0\nposX m 2\n";
  Model<double> stepped = Build(head);
  stepped.Run(2);
  const Model<double> banged = Build(head + "bang\nbang\n");
  EXPECT_EQ(banged.Masses().Position(1, 0), stepped.Masses().Position(1, 0));
  EXPECT_NE(banged.Masses().Position(1, 0), 2.0);
  // A scheduled reset puts the model back to its state at load: structure and values.
  const MsdScript script =
      ParseMsdScript(head + "at 5 deleteLink s\nat 5 setM m 3\nat 10 restore\n", "t.msd");
  Model<double> m = BuildModel<double>(script);
  const Model<double> atLoad = m;
  MsdSchedule schedule(script, m);
  MsdCounters counters;
  for (int t = 0; t < 11; ++t) {
    schedule.RunBefore(m, t, counters, nullptr, [&] { m = atLoad; });
    if (t == 9) {
      EXPECT_EQ(m.LinkCount(), 0);
      EXPECT_EQ(m.Masses().Mass(1), 3.0);
    }
    if (t < 10) m.Step();
  }
  EXPECT_EQ(m.LinkCount(), 1);
  EXPECT_EQ(m.Masses().Mass(1), 1.0);
  EXPECT_EQ(m.Masses().Position(1, 0), 2.0);
  EXPECT_EQ(counters.applied, 3u);
}

TEST(MsdScript, GetAndTheVocabularysOwnMessagesAreChecked) {
  const std::string head = "dims 2\nmass a mobile 1 0 0\nmass b fixed 1 1 0\nlink l a b 1 0\n";
  EXPECT_NO_THROW(
      Build(head + "get massesPos\nget massesSpeeds 0 1\nget linksLengthsL l\n"
                   "get massesForcesL a\nbang\nrestore\nsetLinkKind l tangential 1 0\nreset\n"));
  ExpectRefused(head + "get massesColours\n", 5, "SELECTOR");
  ExpectRefused(head + "get massesPosL\n", 5, "NAME");
  ExpectRefused(head + "get massesPos 1 7\n", 5, "creation number 7");  // msd: each element
  ExpectRefused(head + "get massesPosL nobody\n", 5, "nobody");
  ExpectRefused(head + "bang 3\n", 5, "argument");
  ExpectRefused(head + "setLinkKind l sideways\n", 5, "kind");
  ExpectRefused(head + "setLinkKind l normal 0 0\n", 5, "vector is zero");
}

TEST(MsdScript, MissingFileNamesIt) {
  try {
    LoadMsdScript("/nonexistent/x.msd");
    ADD_FAILURE();
  } catch (const ScriptError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/x.msd"), std::string::npos);
  }
}

// Issue 11: a 10 MB token was echoed whole in the error line; it is cut at 80 characters.
TEST(MsdScript, LongTokensAreCutInErrorLines) {
  const std::string big(200000, '9'), verb(200000, 'z');
  for (const std::string& text :
       {"dims 1\nmass a mobile 1 " + big + "x\n", "dims 1\nfoo" + verb + "\n"}) {
    try {
      ParseMsdScript(text, "bad.msd");
      ADD_FAILURE() << "accepted";
    } catch (const ScriptError& e) {
      const std::string what = e.what();
      EXPECT_LT(what.size(), 200u) << what.substr(0, 300);
      EXPECT_NE(what.find("\u2026"), std::string::npos) << what.substr(0, 300);
    }
  }
  EXPECT_EQ(EchoToken(std::string(80, 'a')), std::string(80, 'a'));
  EXPECT_EQ(EchoToken(std::string(81, 'a')), std::string(80, 'a') + "\u2026");
}

}  // namespace
}  // namespace msd::test
