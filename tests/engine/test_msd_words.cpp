// msd 0.09's words in msdsynth's message language (docs/pd.md): the forms of `get` and their
// answer names, the flat lists, infosL, the renaming messages, iLink, and a script whose
// scheduled deletion is followed by new elements (issue 26's script bug).
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "engine/msd_program.h"
#include "instruments/scene/msd_script.h"

namespace msd::test {
namespace {

struct Row {
  std::string answer;
  int id;
  std::string name;
  std::vector<double> values;
};

struct Recorder : MsdAnswerSink {
  std::vector<Row> rows;
  int ends = 0;
  void Answer(const MsdOp& op, int id, const std::string& name, const double* v, int n) override {
    rows.push_back({MsdAnswerName(op.selector, op.form, op.axis), id, name, {v, v + n}});
  }
  void EndOp(const MsdOp&) override { ++ends; }
};

// A 2-D model: a fixed at (0, 0), b and c (both named m) at (3, 4) and (6, 8), links l0 a-b
// (K 0.5) and l1 b-c named pair.
Model<double> Two() {
  Model<double> model(2);
  for (const char* text : {"mass a fixed 1 0 0", "mass m mobile 1 3 4", "mass m mobile 2 6 8",
                           "link l0 0 1 0.5 0.25", "link pair 1 2 0.125 0 2 1 9"})
    RunMsdMessage(model, ParseMsdText(text, 2));
  return model;
}

std::vector<Row> Ask(Model<double>& model, const std::string& text) {
  Recorder r;
  RunMsdMessage(model, ParseMsdText(text, model.Dims()), &r);
  return r.rows;
}

TEST(MsdWords, ScheduledDeletionThenNewLinkAndMassLoad) {
  // The script: refused with "message: refused by the model" before the fix.
  const std::string text =
      "dims 1\nmass a fixed 1 0\nmass b mobile 1 1\nlink l1 a b 0.1 0\nat 1 deleteLink l1\n"
      "at 2 link l9 a b 0.1 0\nat 3 deleteMass b\nat 4 mass c mobile 1 2\nat 5 link l10 a c 0.1 "
      "0\n";
  const MsdScript script = ParseMsdScript(text, "x.msd");
  Model<double> model = BuildModel<double>(script);
  MsdSchedule schedule(script, model);
  MsdCounters counters;
  for (int t = 0; t <= 5; ++t) {
    schedule.RunBefore(model, t, counters, nullptr, [] {});
    model.Step();
  }
  EXPECT_EQ(counters.applied, 5u);
  EXPECT_EQ(counters.noRoom + counters.missing + counters.refused, 0u);
  ASSERT_EQ(model.LinkCount(), 1);
  EXPECT_EQ(model.LinkName(0), "l10");
  EXPECT_EQ(model.LinkId(0), 2);  // numbers are never reused: l1 0, l9 1, l10 2
  ASSERT_EQ(model.MassCount(), 2);
  EXPECT_EQ(model.MassId(1), 2);
}

TEST(MsdWords, GetAnswersEveryElementByNumberOrName) {
  Model<double> model = Two();
  auto rows = Ask(model, "get massesPos");
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(rows[1].answer, "massesPos");
  EXPECT_EQ(rows[1].id, 1);
  EXPECT_EQ(rows[1].values, (std::vector<double>{3, 4}));
  rows = Ask(model, "get massesPosName");
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(rows[2].answer, "massesPosName");
  EXPECT_EQ(rows[2].name, "m");
  // Listed elements, each in turn: a number answers SELNo, a name SELId (every carrier).
  rows = Ask(model, "get massesSpeeds 2 m a");
  ASSERT_EQ(rows.size(), 4u);
  EXPECT_EQ(rows[0].answer, "massesSpeedsNo");
  EXPECT_EQ(rows[0].id, 2);
  EXPECT_EQ(rows[1].answer, "massesSpeedsId");
  EXPECT_EQ(rows[1].id, 1);
  EXPECT_EQ(rows[2].id, 2);
  EXPECT_EQ(rows[3].answer, "massesSpeedsId");
  EXPECT_EQ(rows[3].name, "a");
}

TEST(MsdWords, StatisticsOverEveryElement) {
  Model<double> model = Two();
  auto rows = Ask(model, "get massesPosMean");
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_EQ(rows[0].answer, "massesPosMean");
  EXPECT_EQ(rows[0].id, -1);
  EXPECT_DOUBLE_EQ(rows[0].values[0], 3.0);  // (0 + 3 + 6) / 3
  EXPECT_DOUBLE_EQ(rows[0].values[1], 4.0);  // (0 + 4 + 8) / 3
  rows = Ask(model, "get massesPosStd");
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_DOUBLE_EQ(rows[0].values[0], std::sqrt(6.0));       // ((-3)² + 0 + 3²) / 3
  EXPECT_DOUBLE_EQ(rows[0].values[1], std::sqrt(32.0 / 3));  // (16 + 0 + 16) / 3
  rows = Ask(model, "get linksLenghtsMean");                 // msd's spelling
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_EQ(rows[0].answer, "linksLenghtsMean");
  EXPECT_DOUBLE_EQ(rows[0].values[0], 5.0);  // both links are 5 long
  rows = Ask(model, "get linksLengthsStd");  // the English spelling, answered as msd names it
  EXPECT_EQ(rows[0].answer, "linksLenghtsStd");
  EXPECT_DOUBLE_EQ(rows[0].values[0], 0.0);
}

TEST(MsdWords, LinksPosAndLengths) {
  Model<double> model = Two();
  auto rows = Ask(model, "get linksPos pair");
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_EQ(rows[0].answer, "linksPosId");
  EXPECT_EQ(rows[0].values, (std::vector<double>{3, 4, 6, 8}));  // mass 1, then mass 2
  rows = Ask(model, "get linksLenghts 0");
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_EQ(rows[0].answer, "linksLenghtsNo");
  EXPECT_DOUBLE_EQ(rows[0].values[0], 5.0);
}

TEST(MsdWords, FlatListsAndInfos) {
  Model<double> model = Two();
  Recorder r;
  RunMsdMessage(model, ParseMsdText("massesPosL", 2), &r);
  ASSERT_EQ(r.rows.size(), 3u);  // one row a mass, one list: EndOp once
  EXPECT_EQ(r.ends, 1);
  EXPECT_EQ(r.rows[0].answer, "massesPosL");
  EXPECT_EQ(r.rows[2].values, (std::vector<double>{6, 8}));
  auto rows = Ask(model, "massesPosYL");
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(rows[0].answer, "massesPosYL");
  EXPECT_EQ(rows[1].values, (std::vector<double>{4}));
  EXPECT_THROW(ParseMsdText("massesPosZL", 2), ScriptError);  // no z in 2-D
  rows = Ask(model, "infosL");
  ASSERT_EQ(rows.size(), 5u);
  EXPECT_EQ(rows[0].answer, "Mass");
  EXPECT_EQ(rows[0].values, (std::vector<double>{0, 1, 0, 0}));  // fixed, M 1, at (0, 0)
  EXPECT_EQ(rows[2].values, (std::vector<double>{1, 2, 6, 8}));
  EXPECT_EQ(rows[3].answer, "Link");
  EXPECT_EQ(rows[3].values, (std::vector<double>{0, 1, 0.5, 0.25}));  // no tail: defaults
  EXPECT_EQ(rows[4].name, "pair");
  EXPECT_EQ(rows[4].values, (std::vector<double>{1, 2, 0.125, 0, 2, 1, 9}));  // P Lmin Lmax
}

TEST(MsdWords, RenamingILinkAndSetLtab) {
  Model<double> model = Two();
  RunMsdMessage(model, ParseMsdText("setMassId m tip", 2));
  EXPECT_EQ(model.MassName(1), "tip");
  EXPECT_EQ(model.MassName(2), "tip");
  RunMsdMessage(model, ParseMsdText("setLinkId 1 spring", 2));
  EXPECT_EQ(model.LinkName(1), "spring");
  RunMsdMessage(model, ParseMsdText("iLink i a tip 0.25 0", 2));  // every pair: a-1, a-2
  EXPECT_EQ(model.LinkCount(), 4);
  EXPECT_EQ(Ask(model, "get massesPos tip").size(), 2u);
  EXPECT_THROW(RunMsdMessage(model, ParseMsdText("get massesPos m", 2)), ScriptError);
  try {
    RunMsdMessage(model, ParseMsdText("setLtab 0 2", 2));
    ADD_FAILURE() << "setLtab accepted";
  } catch (const ScriptError& e) {
    EXPECT_NE(std::string(e.what()).find("setLtab"), std::string::npos) << e.what();
  }
  EXPECT_THROW(ParseMsdText("get massesPosName a", 2), ScriptError);  // Name takes no element
}

TEST(MsdWords, ResetIsMsdsClearAndRestoreIsTheStateAtLoad) {
  // msd's reset (issue 26): at tick 3 the model loses its masses and links, its numbers start
  // from 0 again (the new mass is number 0, named d), and the walls stay. restore at tick 6
  // brings back the state at load (the old meaning of reset): a, b and l1, numbers 0 and 1.
  const std::string text =
      "dims 1\nmass a fixed 1 0\nmass b mobile 1 1\nlink l1 a b 0.1 0\nXmax 4\n"
      "at 3 reset\nat 4 mass d mobile 1 7\nat 6 restore\n";
  const MsdScript script = ParseMsdScript(text, "r.msd");
  Model<double> model = BuildModel<double>(script);
  const Model<double> atLoad = model;
  MsdSchedule schedule(script, model);
  MsdCounters counters;
  for (int t = 0; t <= 6; ++t) {
    schedule.RunBefore(model, t, counters, nullptr, [&] { model = atLoad; });
    if (t == 3) {
      EXPECT_EQ(model.MassCount(), 0);
      EXPECT_EQ(model.LinkCount(), 0);
      EXPECT_EQ(model.NextMassId(), 0);
    }
    if (t == 5) {
      ASSERT_EQ(model.MassCount(), 1);
      EXPECT_EQ(model.MassId(0), 0);
      EXPECT_EQ(model.MassName(0), "d");
      EXPECT_EQ(model.Position(0, 0), 4.0);  // clamped by the wall Xmax 4, kept by reset
    }
    model.Step();
  }
  ASSERT_EQ(model.MassCount(), 2);
  EXPECT_EQ(model.MassName(0), "a");
  EXPECT_EQ(model.LinkCount(), 1);
  EXPECT_EQ(counters.applied, 3u);
  // A Pd-style script: reset first, then the model (msd patches begin so).
  Model<double> fresh = BuildModel<double>(
      ParseMsdScript("dims 1\nmass a fixed 1 0\nreset\nmass b mobile 1 1\n", "f.msd"));
  ASSERT_EQ(fresh.MassCount(), 1);
  EXPECT_EQ(fresh.MassId(0), 0);
  EXPECT_EQ(fresh.MassName(0), "b");
}

}  // namespace
}  // namespace msd::test
