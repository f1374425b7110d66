// Save -> load -> save of the bundled presets whose models hold elements that a binding makes
// at load (instruments/scene/saved_layout.h): a strike's hammer masses and contact links
// ([[note]] type = "strike") and a flock's birds ([[generate]] type = "flock"). The saved scene
// must reload to a model of the same masses and links, save again to the same text, and play
// the same samples through the real ScenePlayer (render/offline_render.h), saved in another
// directory than the preset's.
#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "instruments/edit/model_editor.h"
#include "instruments/play/scene_player.h"
#include "instruments/scene/scene_model.h"
#include "instruments/scene/scene_writer.h"
#include "render/offline_render.h"

namespace msd {
namespace {

namespace fs = std::filesystem;

std::string ReadText(const fs::path& p) {
  std::ifstream in(p);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// A scratch directory away from presets/: a saved scene names its files (a voice's source)
// from where it is saved, so it reads the same sound file from here.
fs::path ScratchFor(const std::string& preset) {
  const fs::path root =
      fs::temp_directory_path() / ("msd-round-trip-" + std::to_string(getpid()) + "-" + preset);
  fs::remove_all(root);
  fs::create_directories(root / preset);
  return root / preset;
}

Model<double> ModelOf(const Scene& s) {
  const SceneDef& d = s.Def();
  return BuildSceneModel<double>(d, d.integrator, d.substeps);
}

std::vector<float> Play(const std::shared_ptr<const Scene>& s, double seconds) {
  render::OfflineRenderOptions o;
  o.seconds = seconds;
  o.sampleRate = 48000;
  o.blockFrames = 64;
  return render::RenderOffline(s, o).interleaved;
}

struct RoundTrip {
  std::shared_ptr<const Scene> original, reloaded;
  std::string first, second;  // the saved text, then the reloaded scene's saved again
};

RoundTrip SaveTwice(const std::string& preset) {
  RoundTrip r;
  const fs::path dir = ScratchFor(preset);
  r.original = LoadScene(FindPreset(preset));
  SaveEditedScene(r.original->Def(), ModelOf(*r.original), (dir / "once.toml").string());
  r.first = ReadText(dir / "once.toml");
  r.reloaded = LoadScene((dir / "once.toml").string());
  SaveEditedScene(r.reloaded->Def(), ModelOf(*r.reloaded), (dir / "twice.toml").string());
  r.second = ReadText(dir / "twice.toml");
  return r;
}

void ExpectSameScene(const std::string& preset, double seconds) {
  SCOPED_TRACE(preset);
  const RoundTrip r = SaveTwice(preset);
  const Model<double> a = ModelOf(*r.original), b = ModelOf(*r.reloaded);
  EXPECT_EQ(b.MassCount(), a.MassCount());
  EXPECT_EQ(b.LinkCount(), a.LinkCount());
  EXPECT_EQ(b.HasFlock(), a.HasFlock());
  EXPECT_TRUE(r.second == r.first) << "saved again, the scene's text differs";
  const std::vector<float> x = Play(r.original, seconds), y = Play(r.reloaded, seconds);
  ASSERT_EQ(y.size(), x.size());
  float peak = 0;
  for (float v : x) peak = std::max(peak, std::abs(v));
  EXPECT_GT(peak, 1e-3f);  // not silence: the comparison compares a sound
  size_t differ = 0;
  for (size_t i = 0; i < x.size(); ++i) differ += x[i] != y[i];
  EXPECT_EQ(differ, 0u) << "of " << x.size() << " samples";
  fs::remove_all(ScratchFor(preset).parent_path());
}

// A strike's hammers are made again by its [[note]]: saved as [[mass]] too, they came back
// twice (146 masses for the membrane's 145).
TEST(SaveRoundTrip, StruckMembraneReloadsWithOneHammer) {
  ExpectSameScene("membrane", 0.3);  // its first note is at 0.05 s
}

TEST(SaveRoundTrip, StruckPolyphonicBellReloadsWithOneHammer) {
  ExpectSameScene("bell", 0.3);
}

TEST(SaveRoundTrip, StruckDelaunayHeadReloadsWithOneHammer) {
  ExpectSameScene("delaunay", 0.7);  // its first note is at 0.6 s
}

// No binding, but a granular voice's source.wav named relative to the preset: saved in another
// directory, the scene still reads it (before, it named ../granular/source.wav from there).
TEST(SaveRoundTrip, GranularSavedElsewhereReadsItsSoundFile) {
  ExpectSameScene("granular", 1.0);
}

// A flock saved as plain masses lost its relinking on reload; its generator table keeps it.
TEST(SaveRoundTrip, FlockReloadsAsAFlock) {
  ExpectSameScene("flock", 4.0);  // a push at 3 s
}

// The model as a set of masses and links between places, independent of order.
std::vector<std::string> AsSet(const Model<double>& m) {
  std::vector<std::string> out;
  char buf[400];
  for (int i = 0; i < m.MassCount(); ++i) {
    std::snprintf(buf, sizeof buf, "m %.17g %d %.17g %.17g %.17g", m.Mass(i), m.IsMobile(i),
                  m.Position(i, 0), m.Position(i, 1), m.Position(i, 2));
    out.push_back(buf);
  }
  for (int l = 0; l < m.LinkCount(); ++l) {
    const int a = m.LinkMass1(l), b = m.LinkMass2(l);
    std::snprintf(buf, sizeof buf, "l %d (%.17g %.17g %.17g)-(%.17g %.17g %.17g) %.17g %.17g %.17g",
                  static_cast<int>(m.Kind(l)), m.Position(a, 0), m.Position(a, 1), m.Position(a, 2),
                  m.Position(b, 0), m.Position(b, 1), m.Position(b, 2), m.Stiffness(l),
                  m.Damping(l), m.MaxLength(l));
    out.push_back(buf);
  }
  std::sort(out.begin(), out.end());
  return out;
}

// An edited membrane: a mass and a link added after load land after the hammer in the
// editor's model, before it in the saved file; the hammer and its link are made once, the
// [[note]] and [[listen]] still name their masses.
TEST(SaveRoundTrip, EditedStruckMembraneSavesTheNewElementsBeforeTheHammer) {
  const fs::path dir = ScratchFor("membrane");
  const auto scene = LoadScene(FindPreset("membrane"));
  const SceneDef& def = scene->Def();
  ModelEditor e{ModelOf(*scene)};
  e.AddMass(std::vector<double>{5.5, 5.5, 0.5}, 1.5, true);
  e.AddLink(e.Document().MassId(40), e.NewMass(), kEditorLinkKinds[0], 0.02, 0.001);
  SaveEditedScene(def, e.Document(), (dir / "edited.toml").string());
  const auto reloaded = LoadScene((dir / "edited.toml").string());
  const Model<double> m = ModelOf(*reloaded);
  EXPECT_EQ(m.MassCount(), e.Document().MassCount());
  EXPECT_EQ(m.LinkCount(), e.Document().LinkCount());
  EXPECT_EQ(AsSet(m), AsSet(e.Document()));
  const SceneDef& r = reloaded->Def();
  ASSERT_EQ(r.notes.size(), 1u);
  ASSERT_EQ(r.notes[0].hammers.size(), 1u);
  EXPECT_EQ(m.MassIndexOfId(r.notes[0].hammers[0]), m.MassCount() - 1);  // the hammer is last
  EXPECT_EQ(r.notes[0].masses, def.notes[0].masses);
  EXPECT_EQ(r.listens[0].mass, def.listens[0].mass);
  fs::remove_all(dir.parent_path());
}

// A binding's elements are made again as they were at load: an edit to them is refused with
// the binding's line, and nothing is written.
TEST(SaveRoundTrip, EditsToAHammerOrABirdAreRefusedNamingTheirTable) {
  const fs::path dir = ScratchFor("refused");
  const auto expectRefused = [&](const Scene& s, const ModelEditor& e, const std::string& want) {
    const fs::path out = dir / "refused.toml";
    try {
      SaveEditedScene(s.Def(), e.Document(), out.string());
      ADD_FAILURE() << "saved: " << want;
    } catch (const ScriptError& err) {
      EXPECT_NE(std::string(err.what()).find(want), std::string::npos) << err.what();
    }
    EXPECT_FALSE(fs::exists(out));
  };
  const auto membrane = LoadScene(FindPreset("membrane"));
  const int hammer = membrane->Def().notes[0].hammers[0];
  const std::string line =
      FindPreset("membrane") + ":" + std::to_string(membrane->Def().notes[0].line);
  {
    ModelEditor e{ModelOf(*membrane)};
    e.Set({{hammer}, {}}, EditParam::kM, 3.0);
    expectRefused(*membrane, e, line + ": note[0]: the edits changed its hammer");
  }
  {
    ModelEditor e{ModelOf(*membrane)};
    e.Delete({{hammer}, {}});
    expectRefused(*membrane, e, line + ": note[0]: the edits deleted its hammer");
  }
  {
    ModelEditor e{ModelOf(*membrane)};
    e.AddLink(hammer, e.Document().MassId(0), kEditorLinkKinds[0], 0.01, 0);
    expectRefused(*membrane, e, "joins a strike's hammer");
  }
  const auto flock = LoadScene(FindPreset("flock"));
  {
    ModelEditor e{ModelOf(*flock)};
    e.SetFixed({{7}, {}}, true);
    expectRefused(*flock, e,
                  FindPreset("flock") + ":" + std::to_string(flock->Def().flock->line) +
                      ": generate (flock): the edits deleted or changed bird 7");
  }
  fs::remove_all(dir.parent_path());
}

}  // namespace
}  // namespace msd
