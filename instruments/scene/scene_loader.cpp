// The TOML scene file (docs/scenes.md) to a SceneDef. Every value is checked at load, so a
// scene that loads can be played; units are converted to model units once, at load. This
// file reads [scene] and [model] and checks polyphony; the readers of scene_load_context.h
// read the rest, in order: the structure, the bindings, the expressions, the OSC stream.
#include <algorithm>
#include <filesystem>
#include <string_view>
#include <utility>

#include "engine/integrator_names.h"
#include "engine/limits.h"
#include "engine/tick_threads.h"
#include "instruments/scene/scene.h"
#include "instruments/scene/scene_load_context.h"

namespace msd {

namespace {

namespace fs = std::filesystem;
using scene_load::LoadContext;
using scene_load::Relative;

class Loader {
 public:
  Loader(const toml::table& root, std::string file, double sampleRate)
      : c_(root, std::move(file), sampleRate) {}

  SceneDef Load() {
    TomlFields top(c_.root, c_.file, "");
    top.Only({"scene", "model", "mass", "link", "generate", "walls", "voice", "map", "note", "cc",
              "gesture", "render", "listen", "osc", "expression", "mpe"});
    def_.file = c_.file;
    ReadScene();
    ReadModel();
    ReadRender();
    c_.masses.mirror.emplace(def_.dims);
    c_.masses.scene = &def_.masses;
    scene_load::ReadStructure(c_);
    scene_load::ReadBindings(c_);
    scene_load::ReadExpressions(c_);
    scene_load::ReadOsc(c_);
    std::stable_sort(def_.gestures.begin(), def_.gestures.end(),
                     [](const GestureDef& a, const GestureDef& b) { return a.tick < b.tick; });
    CheckPolyphony();
    return std::move(def_);
  }

 private:
  // Polyphony copies an audio-rate model heard through its mics, one copy per note.
  void CheckPolyphony() const {
    if (def_.polyphony == 0) return;
    auto fail = [&](const std::string& what) {
      throw ScriptError(file_ + ":" + std::to_string(c_.polyphonyLine) +
                        ": scene.polyphony: " + what);
    };
    if (!def_.clock.Audio()) fail("needs [model] tick_rate = \"audio\"");
    if (!def_.voices.empty() || !def_.mappings.empty())
      fail("a polyphonic scene is heard through [[listen]] only (no [[voice]] or [[map]])");
    if (def_.listens.empty()) fail("needs at least one [[listen]]");
    if (def_.notes.empty()) fail("needs at least one [[note]]");
    // The 1 GiB bound counts the copies: each is a live model of the scene.
    const long long masses = static_cast<long long>(def_.masses.size() + def_.hammerMasses.size());
    const long long links = static_cast<long long>(def_.links.size() + def_.hammerLinks.size());
    const long long each = SceneBytesEstimate(masses, links, def_.dims, def_.integrator);
    if (each * (def_.polyphony + 1LL) > kMaxSceneBytes)
      fail(std::to_string(def_.polyphony) + " copies of " + std::to_string(masses) +
           " masses and " + std::to_string(links) + " links need more than 1 GiB");
    long long dofs = 0;
    for (const MassDef& m : def_.masses) dofs += m.mobile ? def_.dims : 0;
    const bool retunes = std::any_of(def_.notes.begin(), def_.notes.end(),
                                     [](const NoteBinding& b) { return b.retune; });
    if (retunes && dofs > kMaxModalDofs)
      fail("retuning analyses the modes of " + std::to_string(dofs) +
           " degrees of freedom (mobile masses x dims); at most " + std::to_string(kMaxModalDofs) +
           " (retune = false in [[note]] plays the copies as loaded)");
  }

  void ReadScene() {
    const toml::table* s = c_.Sub("scene");
    if (!s) return;
    TomlFields f(*s, file_, "scene");
    f.Only({"name", "description", "channels", "gain", "polyphony"});
    def_.name = f.String("name", "");
    def_.description = f.String("description", "");
    def_.channels = static_cast<int>(f.Integer("channels", 1, 1, kMaxChannels));
    def_.gain = static_cast<float>(f.Number("gain", 0.5, 0, 10));
    def_.polyphony = static_cast<int>(f.Integer("polyphony", 0, 1, kMaxPolyphony));
    c_.polyphonyLine = f.Line("polyphony");
  }

  void ReadModel() {
    const toml::table* m = c_.Sub("model");
    if (!m) throw ScriptError(file_ + ":1: model: a scene needs a [model] table");
    TomlFields f(*m, file_, "model");
    f.Only({"dims", "tick_rate", "ticks_every", "integrator", "substeps", "precision", "script",
            "mdl", "reserve_masses", "reserve_links", "threads"});
    def_.dims = static_cast<int>(f.Integer("dims", 2, 1, kMaxDims));
    ReadTickRate(f);
    // Room for live creations (edit, OSC) beyond what the scene and its schedule need.
    def_.reserveMasses =
        static_cast<int>(f.Integer("reserve_masses", def_.reserveMasses, 0, 1 << 24));
    def_.reserveLinks = static_cast<int>(f.Integer("reserve_links", def_.reserveLinks, 0, 1 << 24));
    def_.clock.everySamples = static_cast<int>(f.Integer("ticks_every", 0, 0, 1 << 20));
    if (def_.clock.everySamples > 0 && def_.clock.kind != Clock::Kind::kRate)
      f.Fail("ticks_every", std::string("has no meaning with tick_rate = \"") +
                                (def_.clock.Audio() ? "audio\" (a tick every sample)"
                                                    : "external\" (a tick on each bang)"));
    ReadIntegration(f);
    c_.mdl.path = Relative(file_, f.String("mdl", ""));
    c_.mdl.line = f.Line("mdl");
    c_.script.path = Relative(file_, f.String("script", ""));
    c_.script.line = f.Line("script");
  }

  // "external": the model ticks on `bang` only (msd's clock, §4.5.2); "audio": once a
  // sample, at the rate the scene is loaded for (SceneAtRate loads it again for another).
  void ReadTickRate(const TomlFields& f) {
    if (!f.Has("tick_rate") || !f.Node("tick_rate")->is_string()) {
      def_.clock.hz = f.Number("tick_rate", 200.0, 1.0, 192000.0);
      return;
    }
    const std::string rate = f.String("tick_rate");
    if (rate == "audio") {
      def_.clock.kind = Clock::Kind::kAudio;
      def_.clock.hz = c_.sampleRate;
    } else if (rate == "external") {
      def_.clock.kind = Clock::Kind::kExternal;
    } else {
      f.Fail("tick_rate",
             "\'" + EchoToken(rate) + "\' is not a number of Hz, \"audio\" or \"external\"");
    }
  }

  // How a tick is computed: the integrator, its substeps, threads and precision.
  void ReadIntegration(const TomlFields& f) {
    const std::string integ = f.String("integrator", "msd");
    const auto kind = ParseIntegrator(integ);
    if (!kind)
      f.Fail("integrator",
             "\'" + EchoToken(integ) + "\' is not msd, centred, symplectic-euler, verlet or rk4");
    def_.integrator = *kind;
    def_.substeps = static_cast<int>(f.Integer("substeps", 1, 1, 1024));
    def_.threads = static_cast<int>(f.Integer("threads", 1, 1, TickThreads::kMaxThreads));
    const std::string precision = f.String("precision", "double");
    if (precision != "double" && precision != "float")
      f.Fail("precision", "\'" + EchoToken(precision) + "\' is not float or double");
    def_.doublePrecision = precision == "double";
  }

  void ReadRender() {
    const toml::table* r = c_.Sub("render");
    if (!r) return;
    TomlFields rf(*r, file_, "render");
    rf.Only({"seconds", "midi"});
    def_.defaultSeconds = rf.Number("seconds", 10.0, 0.01, 3600.0);
    def_.demoMidi = Relative(file_, rf.String("midi", ""));
  }

  LoadContext c_;
  const std::string& file_ = c_.file;
  SceneDef& def_ = c_.def;
};

}  // namespace

SceneDef LoadSceneText(std::string_view text, const std::string& path, double sampleRate) {
  const toml::table root = ParseTomlText(text, path);
  SceneDef def = Loader(root, path, sampleRate).Load();
  if (def.clock.Audio()) def.sourceText = text;
  return def;
}

SceneDef LoadSceneFile(const std::string& path, double sampleRate) {
  const toml::table root = ParseTomlFile(path);
  return Loader(root, path, sampleRate).Load();
}

SceneDef SceneFromMsdScript(const std::string& path) {
  SceneDef def;
  def.file = path;
  def.script = LoadMsdScript(path);
  def.dims = def.script->dims;
  def.name = fs::path(path).stem().string();
  return def;
}

}  // namespace msd
