// The editor's last contract items (issue 19): a table link made from the panel's kind through
// the msd vocabulary (`tabLink`), saved both ways; a deletion undone exactly (`undelete`: the
// same numbers, the same order, the same motion, the same saved bytes); and a saved scene
// whose references still name the same elements, or are refused: the mass and link keys of
// [[map]], [[listen]], [[note]], [[gesture]], and an included script's `at` lines, which a
// TOML save keeps in a script beside the scene.
#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "engine/msd_program.h"
#include "instruments/edit/model_editor.h"
#include "instruments/play/scene_player.h"
#include "instruments/scene/scene_model.h"
#include "instruments/scene/scene_writer.h"

namespace msd {
namespace {

namespace fs = std::filesystem;

fs::path RefsDir() {
  const fs::path d = fs::temp_directory_path() / ("msd-editor-refs-" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d;
}

std::string Read(const fs::path& p) {
  std::ifstream in(p);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

const LinkKindChoice& Kind(const std::string& label) {
  for (const LinkKindChoice& k : kEditorLinkKinds)
    if (label == k.label) return k;
  ADD_FAILURE() << "no editor link kind " << label;
  return kEditorLinkKinds[0];
}

// The structure, creation numbers and order included, then 300 ticks of motion, exactly.
std::string Exact(Model<double> m) {
  std::string out;
  char buf[300];
  for (int i = 0; i < m.MassCount(); ++i) {
    std::snprintf(buf, sizeof buf, "m%d %s %.17g %d %.17g %.17g\n", m.Masses().Id(i),
                  m.Directory().MassName(i).c_str(), m.Masses().Mass(i), m.Masses().IsMobile(i),
                  m.Masses().Position(i, 0), m.Masses().Position(i, 1));
    out += buf;
  }
  for (int l = 0; l < m.LinkCount(); ++l) {
    std::snprintf(buf, sizeof buf, "l%d %d %d-%d %.17g %.17g %.17g %.17g %.17g %.17g %.17g %p\n",
                  m.Links().Id(l), static_cast<int>(m.Links().Kind(l)), m.Links().Mass1(l),
                  m.Links().Mass2(l), m.Links().Stiffness(l), m.Links().Damping(l),
                  m.Links().RestLength(l), m.Links().Power(l), m.Links().MinLength(l),
                  m.Links().MaxLength(l), m.Links().GroundDamping(l),
                  static_cast<const void*>(m.Links().Table(l)));
    out += buf;
  }
  for (int t = 0; t < 300; ++t) {
    m.Step();
    for (int i = 0; i < m.MassCount(); ++i) {
      std::snprintf(buf, sizeof buf, "%.17g %.17g ", m.Masses().Position(i, 0),
                    m.Masses().Position(i, 1));
      out += buf;
    }
    out += "\n";
  }
  return out;
}

// What `simulate` writes (app/simulate.cpp's loop): every mass's position at ticks 0..N, the
// schedule's `at t` messages applied before step t.
std::string Simulate(const fs::path& scene, int ticks) {
  const auto s = LoadScene(scene.string());
  const SceneDef& def = s->Def();
  static const MsdScript kNoScript;
  Model<double> model = BuildSceneModel<double>(def, def.integrator, def.substeps);
  MsdSchedule schedule(def.script ? *def.script : kNoScript, model);
  const Model<double> atLoad = model;
  MsdCounters counters;
  std::string out;
  char buf[64];
  for (int t = 0;; ++t) {
    for (int i = 0; i < model.MassCount(); ++i) {
      out += std::to_string(t) + "," + std::to_string(i);
      for (int a = 0; a < model.Dims(); ++a) {
        std::snprintf(buf, sizeof buf, ",%.17g", model.Masses().Position(i, a));
        out += buf;
      }
      out += "\n";
    }
    if (t == ticks) break;
    schedule.RunBefore(model, t, counters, nullptr, [&] { model = atLoad; });
    model.Step();
  }
  EXPECT_EQ(counters.missing + counters.noRoom + counters.refused, 0u) << scene;
  return out;
}

ModelEditor RefSquare() {
  ModelEditor e{Model<double>(2)};
  const double corners[4][2] = {{0, 0}, {0.5, 0}, {0.5, 0.5}, {0, 0.5}};
  for (const auto& c : corners) e.AddMass(std::vector<double>{c[0], c[1]}, 1, true);
  for (int i = 0; i < 4; ++i) e.AddLink(i, (i + 1) % 4, kEditorLinkKinds[0], 0.01, 0.001);
  e.Set({{}, {0}}, EditParam::kL0, 0.53);  // it moves
  return e;
}

fs::path WriteTable(const fs::path& dir, const std::string& name, double outer) {
  const fs::path p = dir / name;
  std::ofstream(p) << "-1 " << -outer << "\n-0.05 -0.001\n0 0\n0.05 0.001\n1 " << outer << "\n";
  return p;
}

TEST(EditorTableLink, MadeFromThePanelKindUndoneDeletedSavedAndReloaded) {
  const fs::path dir = RefsDir();
  const fs::path table = WriteTable(dir, "stiff.txt", 0.4);
  ModelEditor e = RefSquare();
  EXPECT_THROW(e.AddLink(0, 2, Kind("table"), 0, 0.001), ScriptError);  // no file
  const std::string square = Exact(e.Document());
  const auto made = e.AddLink(0, 2, Kind("table"), 0, 0.001, table.string());
  ASSERT_EQ(made.size(), 2u);  // tabLink, then its L0
  EXPECT_EQ(made[0].verb, MsdVerb::kLink);
  EXPECT_EQ(made[0].link.kind, LinkKind::kTable);
  EXPECT_EQ(made[0].table, table.string());
  const Model<double>& doc = e.Document();
  const int l = doc.LinkCount() - 1;
  ASSERT_EQ(doc.Links().Kind(l), LinkKind::kTable);
  e.Set({{}, {doc.Links().Id(l)}}, EditParam::kL0, 0.6);  // the diagonal is 0.707: stretched
  const std::string edited = Exact(doc);
  ASSERT_NE(edited, square);
  // The messages the editor sent, run on another model (as the live one runs them), give it.
  e.Undo();
  e.Undo();
  EXPECT_EQ(Exact(doc), square);
  e.Redo();
  e.Redo();
  EXPECT_EQ(Exact(doc), edited);
  // Deleted (alone, and with mass 2) and undone: the same model, the table link in its place.
  e.Delete({{}, {doc.Links().Id(l)}});
  e.Undo();
  EXPECT_EQ(Exact(doc), edited);
  e.Delete({{2}, {}});
  e.Undo();
  EXPECT_EQ(Exact(doc), edited);

  // Saved as a script (tabLink, its file named from the script's place) and as TOML.
  const SceneDef def = EmptyScene(2);
  const fs::path msd = dir / "t.msd", toml = dir / "t.toml";
  SaveEditedScene(def, doc, msd.string());
  SaveEditedScene(def, doc, toml.string());
  EXPECT_NE(Read(msd).find("tabLink link 0 2 0 0.001 stiff.txt 1 0 inf\nsetL 4 0.6\n"),
            std::string::npos)
      << Read(msd);
  EXPECT_NE(Read(toml).find("kind = \"table\"\ntable = \"stiff.txt\"\n"), std::string::npos)
      << Read(toml);
  const std::string expected = Simulate(msd, 400);
  EXPECT_EQ(Simulate(toml, 400), expected);
  // simulate of the saved file is the edited model's motion.
  {
    Model<double> m = doc;
    std::string rows;
    char buf[64];
    for (int t = 0;; ++t) {
      for (int i = 0; i < m.MassCount(); ++i) {
        rows += std::to_string(t) + "," + std::to_string(i);
        for (int a = 0; a < 2; ++a) {
          std::snprintf(buf, sizeof buf, ",%.17g", m.Masses().Position(i, a));
          rows += buf;
        }
        rows += "\n";
      }
      if (t == 400) break;
      m.Step();
    }
    EXPECT_EQ(expected, rows);
  }
  // The comparison sees the table: the same script with a softer table moves otherwise.
  WriteTable(dir, "soft.txt", 0.01);
  std::string other = Read(msd);
  other.replace(other.find("stiff.txt"), 9, "soft.txt");
  std::ofstream(dir / "soft.msd") << other;
  EXPECT_NE(Simulate(dir / "soft.msd", 400), expected);
  fs::remove_all(dir);
}

// Deleting a mass (and its three links) then undoing: the model exactly as it was, so the
// saved file is the same bytes and `simulate` the same rows; the live model, given the same
// messages, is the document.
TEST(EditorUndo, ADeletionUndoneLeavesTheModelExactlyAsItWas) {
  ModelEditor e = RefSquare();
  e.AddLink(0, 2, Kind("tangential"), 0.02, 0.001);
  e.AddLink(1, 3, Kind("series"), 0.02, 0.5);
  Model<double> live = e.Document();  // the live model as the editor found it
  const std::string before = Exact(e.Document());
  const fs::path dir = RefsDir();
  const SceneDef def = EmptyScene(2);
  SaveEditedScene(def, e.Document(), (dir / "before.msd").string());
  std::vector<MsdMessage> sent;
  for (auto& m : e.Delete({{1}, {}})) sent.push_back(m);
  EXPECT_EQ(e.Document().MassCount(), 3);
  EXPECT_EQ(e.Document().LinkCount(), 3);
  EXPECT_NE(Exact(e.Document()), before);
  for (auto& m : e.Undo()) sent.push_back(m);
  EXPECT_EQ(Exact(e.Document()), before);
  SaveEditedScene(def, e.Document(), (dir / "after.msd").string());
  EXPECT_EQ(Read(dir / "after.msd"), Read(dir / "before.msd"));
  EXPECT_EQ(Simulate(dir / "after.msd", 300), Simulate(dir / "before.msd", 300));
  for (const MsdMessage& m : sent) RunMsdMessage(live, m);
  EXPECT_EQ(Exact(live), before);
  // Redo deletes the same numbers again, and undo restores them again, any number of times.
  for (int round = 0; round < 3; ++round) {
    e.Redo();
    EXPECT_EQ(e.Document().Directory().MassIndexOfId(1), -1);
    e.Undo();
    EXPECT_EQ(Exact(e.Document()), before);
  }
  // A mass added, undone and redone comes back with its number too.
  e.AddMass(std::vector<double>{0.25, 0.25}, 1, true);
  const int id = e.NewMass();
  e.Undo();
  e.Redo();
  EXPECT_EQ(e.NewMass(), id);
  fs::remove_all(dir);
}

const char* kRefsScene = R"(# references by creation number, and one by name
[scene]
name = "refs"

[model]
dims = 2

[[mass]]
mass = 1
position = [0.0, 0.0]
mobile = false

[[mass]]
mass = 1
position = [0.3, 0.0]

[[mass]]
name = "tip"
mass = 1
position = [0.6, 0.0]

[[mass]]
mass = 2
position = [0.6, 0.3]

[[link]]
mass1 = 0
mass2 = 1
stiffness = 0.05

[[link]]
mass1 = 1
mass2 = 2
stiffness = 0.05

[[link]]
mass1 = 2
mass2 = 3
stiffness = 0.05

[[voice]]
type = "additive"
name = "s"
frequencies = [220, 330]

[[map]]
from = "position"
mass = 3
axis = 2
index = 0
in = [-1.0, 1.0]
to = "amplitude"
out = [0.0, 1.0]

[[map]]
from = "length"
link = 2
index = 1
in = [0.0, 1.0]
to = "amplitude"
out = [0.0, 1.0]

[[listen]]
mass = 2
axis = 1

[[note]]
low = 60
high = 72
mass = [0, "tip", 3]
axis = 2
force = 0.5

[[gesture]]
at = 0.1
type = "force"
mass = 3
axis = 1
value = 0.2
)";

TEST(SceneWriter, ReferencesAreRenumberedForTheSavedOrderOrRefused) {
  const fs::path dir = RefsDir();
  const fs::path scene = dir / "refs.toml";
  std::ofstream(scene) << kRefsScene;
  const auto loaded = LoadScene(scene.string());
  const SceneDef& def = loaded->Def();
  ModelEditor e{BuildSceneModel<double>(def, def.integrator, def.substeps)};
  e.Delete({{}, {0}});  // link 0: links 1, 2 become 0, 1
  e.Delete({{1}, {}});  // mass 1 (and link 1): masses 2, 3 become 1, 2; link 2 becomes 0
  const fs::path saved = dir / "saved.toml";
  SaveEditedScene(def, e.Document(), saved.string());
  const auto r = LoadScene(saved.string());
  const SceneDef& d = r->Def();
  ASSERT_EQ(d.masses.size(), 3u);
  ASSERT_EQ(d.mappings.size(), 2u);
  // Each reference names the element it named: the same mass (by its place), the same link.
  const auto at = [&](int id) {
    const Coordinates& x = d.masses[static_cast<size_t>(id)].position;
    return std::vector<double>(x.begin(), x.end());
  };
  EXPECT_EQ(at(d.mappings[0].mass), (std::vector<double>{0.6, 0.3}));
  EXPECT_EQ(d.mappings[1].link, 0);
  EXPECT_EQ(d.links[0].mass1, 1);  // link 2 of the source: masses 2 and 3, now 1 and 2
  ASSERT_EQ(d.listens.size(), 1u);
  EXPECT_EQ(at(d.listens[0].mass), (std::vector<double>{0.6, 0.0}));
  ASSERT_EQ(d.notes.size(), 1u);
  EXPECT_EQ(d.notes[0].masses, (std::vector<int>{0, 1, 2}));  // 0, "tip" (now 1), 3 -> 2
  ASSERT_EQ(d.gestures.size(), 1u);
  EXPECT_EQ(at(d.gestures[0].mass), (std::vector<double>{0.6, 0.3}));
  const std::string text = Read(saved);
  EXPECT_NE(text.find("mass = [0, \"tip\", 2]"), std::string::npos) << text;
  EXPECT_NE(text.find("# references by creation number"), std::string::npos);  // kept

  // A reference to a deleted mass is refused, naming where it is; nothing is written.
  ModelEditor f{BuildSceneModel<double>(def, def.integrator, def.substeps)};
  f.Delete({{3}, {}});
  const fs::path refused = dir / "refused.toml";
  try {
    SaveEditedScene(def, f.Document(), refused.string());
    ADD_FAILURE() << "saved a mapping of a deleted mass";
  } catch (const ScriptError& err) {
    // The line of the first [[map]]'s `mass = 3`.
    const std::string source = kRefsScene;
    const std::size_t key = source.find("mass = 3", source.find("[[map]]"));
    const long line = 1 + std::count(source.begin(), source.begin() + static_cast<long>(key), '\n');
    EXPECT_NE(
        std::string(err.what())
            .find(scene.string() + ":" + std::to_string(line) + ": map.mass: mass 3 was deleted"),
        std::string::npos)
        << err.what();
  }
  EXPECT_FALSE(fs::exists(refused));
  fs::remove_all(dir);
}

// A scene including a script with scheduled lines: saved as TOML, the model and the lines,
// renumbered, go to a script beside it that the scene includes, and `simulate` of the saved
// scene is `simulate` of a script written by hand for the edited model (the numbers worked
// out below).
TEST(SceneWriter, TomlKeepsTheIncludedScriptsScheduledLines) {
  const fs::path dir = RefsDir();
  // The script makes the whole model (a script is checked alone, so its numbers are its own).
  std::ofstream(dir / "net.msd") << "dims 2\n"
                                    "mass a fixed 1 0 0\n"              // 0
                                    "mass b mobile 1 0.3 0\n"           // 1
                                    "mass c mobile 1 0.6 0\n"           // 2
                                    "mass d mobile 1 0.9 0\n"           // 3
                                    "link first 0 1 0.05 0\n"           // link 0
                                    "link ab 1 2 0.05 0.001\n"          // link 1
                                    "link cd 2 3 0.05 0.001\n"          // link 2
                                    "at 5 forceX 3 0.02\n"              // mass d
                                    "at 20 setK 2 0.08\n"               // link cd
                                    "at 40 mass late mobile 1 1.2 0\n"  // mass 4 (after load)
                                    "at 41 link cl 3 4 0.05 0.001\n"    // link 3: d to late
                                    "at 60 forceY 4 0.01\n"             // mass late
                                    "at 80 forceY c 0.01\n";            // by name
  std::ofstream(dir / "net.toml") << "[scene]\nname = \"net\"\n\n[model]\ndims = 2\n"
                                     "script = \"net.msd\"\n";
  const auto loaded = LoadScene((dir / "net.toml").string());
  const SceneDef& def = loaded->Def();
  ModelEditor e{BuildSceneModel<double>(def, def.integrator, def.substeps)};
  ASSERT_EQ(e.Document().MassCount(), 4);
  e.Delete({{}, {0}});                                // link 0: ab and cd are now links 0 and 1
  e.AddMass(std::vector<double>{0.9, 0.3}, 1, true);  // mass 4 of the document, saved as 4
  e.AddLink(3, e.NewMass(), kEditorLinkKinds[0], 0.03, 0.001);  // link 2 of the saved file
  const fs::path saved = dir / "saved.toml";
  SaveEditedScene(def, e.Document(), saved.string());
  const fs::path script = dir / "saved.model.msd";
  ASSERT_TRUE(fs::exists(script));
  EXPECT_NE(Read(saved).find("script = \"saved.model.msd\""), std::string::npos) << Read(saved);
  EXPECT_EQ(Read(saved).find("[[mass]]"), std::string::npos) << Read(saved);
  // By hand: masses 0..3 keep their numbers and the new one is 4, so the schedule's own mass
  // (4 at load) is 5 once saved; links ab, cd are 0, 1, the new one 2, the scheduled cl 3.
  std::ofstream(dir / "expected.msd") << "dims 2\n"
                                         "mass a fixed 1 0 0\n"
                                         "mass b mobile 1 0.3 0\n"
                                         "mass c mobile 1 0.6 0\n"
                                         "mass d mobile 1 0.9 0\n"
                                         "mass mass mobile 1 0.9 0.3\n"
                                         "link ab 1 2 0.05 0.001\n"
                                         "link cd 2 3 0.05 0.001\n"
                                         "link link 3 4 0.03 0.001\n"
                                         "at 5 forceX 3 0.02\n"
                                         "at 20 setK 1 0.08\n"
                                         "at 40 mass late mobile 1 1.2 0\n"
                                         "at 41 link cl 3 5 0.05 0.001\n"
                                         "at 60 forceY 5 0.01\n"
                                         "at 80 forceY c 0.01\n";
  const std::string expected = Simulate(dir / "expected.msd", 200);
  EXPECT_EQ(Simulate(saved, 200), expected);
  // It fails when the scheduled lines are lost: the saved model without them moves otherwise.
  std::istringstream lines(Read(script));
  std::string kept;
  for (std::string l; std::getline(lines, l);)
    if (l.rfind("at ", 0) != 0) kept += l + "\n";
  std::ofstream(dir / "lost.msd") << kept;
  EXPECT_NE(Simulate(dir / "lost.msd", 200), expected);
  // A scheduled line naming a deleted mass refuses the save, with the script's line.
  ModelEditor f{BuildSceneModel<double>(def, def.integrator, def.substeps)};
  f.Delete({{3}, {}});
  try {
    SaveEditedScene(def, f.Document(), (dir / "refused.toml").string());
    ADD_FAILURE() << "saved a scheduled line of a deleted mass";
  } catch (const ScriptError& err) {
    EXPECT_NE(std::string(err.what()).find("net.msd:9: mass 3 was deleted"), std::string::npos)
        << err.what();
  }
  EXPECT_FALSE(fs::exists(dir / "refused.toml"));
  EXPECT_FALSE(fs::exists(dir / "refused.model.msd"));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace msd
