// The editor's model without a display (instruments/edit/model_editor.h, scene_writer.h): undo and
// redo return the document to each earlier state exactly, and a saved scene reloads to the
// edited model, masses, links and motion alike, as an msd script and as a TOML scene that
// keeps its voices and mappings.
#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "instruments/edit/model_editor.h"
#include "instruments/play/scene_player.h"
#include "instruments/scene/scene_model.h"
#include "instruments/scene/scene_writer.h"

namespace msd {
namespace {

// Every attribute the editor can change, and the state after 300 ticks.
std::string Describe(Model<double> m) {
  std::string out;
  char buf[200];
  for (int i = 0; i < m.MassCount(); ++i) {
    std::snprintf(buf, sizeof buf, "m %d %.17g %d %.17g %.17g\n", m.MassId(i), m.Mass(i),
                  m.IsMobile(i), m.Position(i, 0), m.Position(i, 1));
    out += buf;
  }
  for (int l = 0; l < m.LinkCount(); ++l) {
    std::snprintf(buf, sizeof buf, "l %d %d %d %.17g %.17g %.17g %.17g %.17g %.17g\n",
                  static_cast<int>(m.Kind(l)), m.LinkMass1(l), m.LinkMass2(l), m.Stiffness(l),
                  m.Damping(l), m.RestLength(l), m.Power(l), m.MinLength(l), m.MaxLength(l));
    out += buf;
  }
  for (int t = 0; t < 300; ++t) m.Step();
  for (int i = 0; i < m.MassCount(); ++i) {
    std::snprintf(buf, sizeof buf, "x %.17g %.17g\n", m.Position(i, 0), m.Position(i, 1));
    out += buf;
  }
  return out;
}

// The same, numbered from 0 in order (a saved file renumbers what deletions left).
std::string Shape(const Model<double>& m) {
  std::string s = Describe(m), out;
  // Drop the creation numbers of the mass lines: the saved file numbers 0, 1, 2...
  std::size_t at = 0;
  while (at < s.size()) {
    std::size_t end = s.find('\n', at);
    std::string line = s.substr(at, end - at);
    if (line.rfind("m ", 0) == 0) line = "m" + line.substr(line.find(' ', 2));
    out += line + "\n";
    at = end + 1;
  }
  return out;
}

// The model as a set, independent of order and creation numbers: masses and links between
// the same places.
std::string Canonical(const Model<double>& m) {
  std::vector<std::string> lines;
  char buf[300];
  for (int i = 0; i < m.MassCount(); ++i) {
    std::snprintf(buf, sizeof buf, "m %.17g %d %.17g %.17g", m.Mass(i), m.IsMobile(i),
                  m.Position(i, 0), m.Position(i, 1));
    lines.push_back(buf);
  }
  for (int l = 0; l < m.LinkCount(); ++l) {
    const int a = m.LinkMass1(l), b = m.LinkMass2(l);
    std::snprintf(buf, sizeof buf,
                  "l %d (%.17g %.17g)-(%.17g %.17g) %.17g %.17g %.17g %.17g %.17g %.17g",
                  static_cast<int>(m.Kind(l)), m.Position(a, 0), m.Position(a, 1), m.Position(b, 0),
                  m.Position(b, 1), m.Stiffness(l), m.Damping(l), m.RestLength(l), m.Power(l),
                  m.MinLength(l), m.MaxLength(l));
    lines.push_back(buf);
  }
  std::sort(lines.begin(), lines.end());
  std::string out;
  for (const auto& line : lines) out += line + "\n";
  return out;
}

// The largest position gap over 300 ticks of two models with the same masses in order.
double MotionGap(Model<double> a, Model<double> b) {
  double gap = 0;
  for (int t = 0; t < 300; ++t) {
    a.Step();
    b.Step();
    for (int i = 0; i < a.MassCount(); ++i)
      for (int k = 0; k < a.Dims(); ++k)
        gap = std::max(gap, std::abs(a.Position(i, k) - b.Position(i, k)));
  }
  return gap;
}

ModelEditor Square(int dims = 2) {
  ModelEditor e{Model<double>(dims)};
  const double corners[4][2] = {{0, 0}, {0.5, 0}, {0.5, 0.5}, {0, 0.5}};
  for (const auto& c : corners) e.AddMass(std::vector<double>{c[0], c[1]}, 1, true);
  for (int i = 0; i < 4; ++i) e.AddLink(i, (i + 1) % 4, kEditorLinkKinds[0], 0.01, 0.001);
  return e;
}

TEST(ModelEditor, UndoRedoWalkBackAndForthThroughEveryState) {
  ModelEditor e = Square();
  std::vector<std::string> states = {Describe(e.Document())};
  EditSelection link0{{}, {0}};
  e.Set(link0, EditParam::kK, 0.06);
  states.push_back(Describe(e.Document()));
  e.Set(link0, EditParam::kL0, 0.53);
  states.push_back(Describe(e.Document()));
  e.SetFixed({{2}, {}}, true);
  states.push_back(Describe(e.Document()));
  e.AddLink(0, 2, kEditorLinkKinds[1], 0.02, 0);  // tangential, along 0 -> 2
  states.push_back(Describe(e.Document()));
  e.Delete({{1}, {}});  // mass 1 and its two links
  states.push_back(Describe(e.Document()));
  EXPECT_EQ(e.Document().MassCount(), 3);
  EXPECT_EQ(e.Document().LinkCount(), 3);
  ASSERT_EQ(e.UndoSteps(), 13u);  // 4 masses, 4 links, then five edits
  for (std::size_t i = states.size() - 1; i > 0; --i) ASSERT_NE(states[i], states[i - 1]);
  // Each state again, exactly (creation numbers, order, motion: a deletion is undone with
  // `undelete`), on the way back and forward again.
  for (int round = 0; round < 3; ++round) {  // unlimited: back and forth, again and again
    for (std::size_t i = states.size() - 1; i > 0; --i) {
      e.Undo();
      EXPECT_EQ(Describe(e.Document()), states[i - 1]) << "undo to state " << i - 1;
    }
    for (std::size_t i = 1; i < states.size(); ++i) {
      e.Redo();
      EXPECT_EQ(Describe(e.Document()), states[i]) << "redo to state " << i;
    }
  }
  // A new edit after an undo drops the redo steps.
  e.Undo();
  e.Set({{0}, {}}, EditParam::kM, 2);
  EXPECT_EQ(e.RedoSteps(), 0u);
  EXPECT_TRUE(e.Redo().empty());
}

TEST(ModelEditor, EditsAreTypedMsdMessagesAndBadValuesChangeNothing) {
  ModelEditor e = Square();
  const auto msgs = e.Set({{}, {0, 1}}, EditParam::kK, 0.5);
  ASSERT_EQ(msgs.size(), 2u);
  EXPECT_EQ(msgs[0].verb, MsdVerb::kSetStiffness);
  EXPECT_EQ(msgs[1].target.id, 1);
  const std::string before = Describe(e.Document());
  EXPECT_THROW(e.Set({{0}, {}}, EditParam::kM, 0), ScriptError);
  EXPECT_THROW(e.AddLink(0, 0, kEditorLinkKinds[0], 1, 0), ScriptError);
  EXPECT_EQ(Describe(e.Document()), before);
}

std::filesystem::path Temp(const std::string& name) {
  return std::filesystem::temp_directory_path() /
         ("msd-editor-" + std::to_string(::getpid()) + "-" + name);
}

const LinkKindChoice& KindChoice(const std::string& label) {
  for (const LinkKindChoice& k : kEditorLinkKinds)
    if (label == k.label) return k;
  ADD_FAILURE() << "no editor link kind " << label;
  return kEditorLinkKinds[0];
}

Model<double> Reload(const std::filesystem::path& path) {
  const auto scene = LoadScene(path.string());
  return BuildSceneModel<double>(scene->Def(), IntegratorKind::kMsd, 1);
}

std::string ReadText(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// Issue 18's series link (engine/series_link.h) through the editor: made, undone and redone,
// deleted and made again by undo, saved as a script (`sLink`, no vector) and as TOML
// (kind = "series", no direction), each reloading to the same model and the same motion.
TEST(ModelEditor, SeriesLinkSurvivesUndoDeleteAndBothSaves) {
  ModelEditor e = Square();
  e.Set({{}, {0}}, EditParam::kL0, 0.53);  // the square moves
  const std::string before = Describe(e.Document());
  const auto made = e.AddLink(0, 2, KindChoice("series"), 0.02, 0.5);  // tau = D / K = 25 ticks
  ASSERT_EQ(made.size(), 2u);                                          // the link, then its L0
  EXPECT_EQ(made[0].verb, MsdVerb::kLink);
  EXPECT_EQ(made[0].link.kind, LinkKind::kSeries);
  EXPECT_EQ(made[0].vectorSize, 0);
  const int series = e.Document().LinkCount() - 1;
  ASSERT_EQ(e.Document().Kind(series), LinkKind::kSeries);
  const int seriesId = e.Document().LinkId(series);
  e.Set({{}, {seriesId}}, EditParam::kL0, 0.6);  // diagonal 0.707: the damper has work to do
  e.Set({{}, {seriesId}}, EditParam::kPow, 1.5);
  e.Set({{}, {seriesId}}, EditParam::kLmax, 0.9);
  const std::string edited = Describe(e.Document());
  ASSERT_NE(edited, before);
  // Undo the four steps back to the square, redo them to the series link again.
  for (int i = 0; i < 4; ++i) e.Undo();
  EXPECT_EQ(Describe(e.Document()), before);
  for (int i = 0; i < 4; ++i) e.Redo();
  EXPECT_EQ(Describe(e.Document()), edited);
  EXPECT_EQ(e.Document().Kind(e.Document().LinkCount() - 1), LinkKind::kSeries);
  // Deleting it and undoing makes a series link again, with every parameter (it was the last
  // link, so it comes back in its place: the same model line by line and the same motion).
  e.Delete({{}, {e.Document().LinkId(e.Document().LinkCount() - 1)}});
  EXPECT_EQ(e.Document().LinkCount(), 4);
  EXPECT_NE(Describe(e.Document()), edited);
  const auto remade = e.Undo();
  ASSERT_FALSE(remade.empty());
  EXPECT_EQ(remade[0].verb, MsdVerb::kLink);
  EXPECT_EQ(remade[0].link.kind, LinkKind::kSeries);
  EXPECT_EQ(Describe(e.Document()), edited);
  // Deleting mass 2 takes the series link and two plain ones; undo makes all three again, in
  // their places.
  e.Delete({{2}, {}});
  EXPECT_EQ(e.Document().LinkCount(), 2);
  e.Undo();
  EXPECT_EQ(Describe(e.Document()), edited);
  const Model<double>& doc = e.Document();
  int seriesLinks = 0;
  for (int l = 0; l < doc.LinkCount(); ++l) seriesLinks += doc.Kind(l) == LinkKind::kSeries;
  EXPECT_EQ(seriesLinks, 1);

  // Saved both ways, reloaded: kinds and parameters, and the motion tick by tick, exactly.
  const SceneDef def = EmptyScene(2);
  const auto msd = Temp("series.msd"), toml = Temp("series.toml");
  SaveEditedScene(def, doc, msd.string());
  SaveEditedScene(def, doc, toml.string());
  const std::string script = ReadText(msd), tomlText = ReadText(toml);
  // Mass 2 came back in its place: the series link joins masses 0 and 2, with no vector.
  EXPECT_NE(script.find("sLink link 0 2 0.02 0.5 1.5 0 0.9\n"), std::string::npos) << script;
  EXPECT_NE(tomlText.find("kind = \"series\"\nstiffness"), std::string::npos) << tomlText;
  EXPECT_EQ(tomlText.find("direction"), std::string::npos) << tomlText;
  for (const auto& path : {msd, toml}) {
    const Model<double> m = Reload(path);
    EXPECT_EQ(Shape(m), Shape(doc)) << path;
    EXPECT_EQ(MotionGap(m, doc), 0.0) << path;
  }
  // The comparison sees the kind: the same script with `link` for `sLink` moves otherwise.
  std::string plain = script;
  const std::size_t verb = plain.find("sLink");
  ASSERT_NE(verb, std::string::npos);
  plain.replace(verb, 5, "link");
  const auto plainPath = Temp("series-as-plain.msd");
  std::ofstream(plainPath) << plain;
  const Model<double> asPlain = Reload(plainPath);
  EXPECT_NE(Shape(asPlain), Shape(doc));
  EXPECT_GT(MotionGap(asPlain, doc), 1e-6);
  for (const auto& path : {msd, toml, plainPath}) std::filesystem::remove(path);
}

TEST(SceneWriter, SavedScriptReloadsToTheEditedModel) {
  ModelEditor e = Square();
  e.Set({{}, {0}}, EditParam::kL0, 0.53);
  e.Set({{}, {1}}, EditParam::kPow, 1.5);
  e.Set({{}, {2}}, EditParam::kLmax, 0.8);
  e.AddLink(0, 2, kEditorLinkKinds[1], 0.02, 0.001);  // tangential
  e.Delete({{3}, {}});                                // leaves a gap in the numbers
  e.SetFixed({{0}, {}}, true);
  SceneDef def = EmptyScene(2);
  const auto path = Temp("saved.msd");
  SaveEditedScene(def, e.Document(), path.string());
  const auto reloaded = LoadScene(path.string());
  const Model<double> m = BuildSceneModel<double>(reloaded->Def(), IntegratorKind::kMsd, 1);
  // The structure exactly; the motion to rounding: the tangential link's unit vector is
  // normalised again at load, an ulp away (plain-link models match bit for bit: the Xvfb test).
  EXPECT_EQ(Canonical(m), Canonical(e.Document()));
  EXPECT_LT(MotionGap(m, e.Document()), 1e-11);
  // And it fails when the model differs: one K off.
  e.Set({{}, {0}}, EditParam::kK, 0.011);
  EXPECT_NE(Canonical(m), Canonical(e.Document()));
  EXPECT_GT(MotionGap(m, e.Document()), 1e-6);
  std::filesystem::remove(path);
}

TEST(SceneWriter, SavedTomlKeepsVoicesAndMappingsAndReloadsToTheEditedModel) {
  const std::string preset = FindPreset("additive");
  ASSERT_FALSE(preset.empty());
  const auto scene = LoadScene(preset);
  const SceneDef& def = scene->Def();
  ModelEditor e{BuildSceneModel<double>(def, def.integrator, def.substeps)};
  e.Set({{}, {0, 1}}, EditParam::kK, 0.123);
  const int n = e.Document().MassCount();
  e.AddMass(std::vector<double>(static_cast<std::size_t>(def.dims), 0.25), 2, true);
  e.AddLink(e.Document().MassId(0), e.NewMass(), kEditorLinkKinds[0], 0.05, 0.001);
  const auto path = Temp("saved.toml");
  SaveEditedScene(def, e.Document(), path.string());
  const auto reloaded = LoadScene(path.string());
  const SceneDef& r = reloaded->Def();
  const Model<double> m = BuildSceneModel<double>(r, r.integrator, r.substeps);
  EXPECT_EQ(m.MassCount(), n + 1);
  ASSERT_EQ(m.Dims(), 2);  // Shape reads two axes
  EXPECT_EQ(Shape(m), Shape(e.Document()));
  EXPECT_EQ(r.voices.size(), def.voices.size());
  EXPECT_EQ(r.mappings.size(), def.mappings.size());
  EXPECT_EQ(r.ccs.size(), def.ccs.size());
  EXPECT_EQ(r.notes.size(), def.notes.size());
  EXPECT_EQ(r.gestures.size(), def.gestures.size());
  EXPECT_EQ(r.clock.hz, def.clock.hz);
  EXPECT_EQ(r.clock.kind, def.clock.kind);
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace msd
