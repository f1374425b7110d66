// The TOML scene file (docs/scenes.md) to a SceneDef. Every value is checked here, so a
// scene that loads can be played; units are converted to model units once, here.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <string_view>
#include <utility>

#include "engine/huge_pages.h"
#include "engine/integrator_names.h"
#include "engine/limits.h"
#include "engine/msd_program.h"
#include "engine/tick_threads.h"
#include "engine/tuning.h"
#include "instruments/scene/generators.h"
#include "instruments/scene/mdl_scene.h"
#include "instruments/scene/mesh_generators.h"
#include "instruments/scene/scene.h"
#include "instruments/scene/toml_fields.h"

namespace msd {

namespace {

namespace fs = std::filesystem;

// Masses created so far, mirrored in a scratch model, so that references resolve through the
// one resolver of the msd messages (engine/msd_program.h): a creation number, or a name that
// stands for every mass carrying it. The scene's own masses ([[mass]], [[generate]]) are
// checked as they are read and mirrored when a reference first needs them (a scene of a
// million generated masses and nothing that refers to them builds no mirror); they all come
// before anything else the mirror takes (a script's masses, the hammers).
struct MassTable {
  mutable std::optional<Model<double>> mirror;  // made once dims is known
  const std::vector<MassDef>* scene = nullptr;
  mutable std::size_t mirrored = 0;  // of *scene

  // Throws, naming key, for a mass the model would refuse.
  void Check(const TomlFields& f, const char* key, const MassDef& m) const {
    try {
      mirror->CheckMass(m);
    } catch (const std::invalid_argument& e) {
      f.Fail(key, e.what());
    }
  }
  Model<double>& Mirror() const {
    if (mirrored < scene->size()) {
      mirror->Reserve(static_cast<int>(scene->size()), 0);
      for (; mirrored < scene->size(); ++mirrored) mirror->AddMass((*scene)[mirrored]);
    }
    return *mirror;
  }
  void Add(const TomlFields& f, const char* key, const MassDef& m) {
    Check(f, key, m);
    Mirror().AddMass(m);
  }
  double Mass(int id) const {
    return Mirror().Masses().Mass(Mirror().Directory().MassIndexOfId(id));
  }

  std::vector<int> Resolve(const TomlFields& f, const std::string& key) const {
    const toml::node* n = f.Node(key);
    if (!n) f.Fail(key, "is required");
    std::vector<int> out;
    auto one = [&](const toml::node& e) {
      MsdRef ref;
      if (e.is_integer()) {
        const long long id = e.value<long long>().value();
        if (id < 0 || id > INT32_MAX)
          f.Fail(key, "no mass has creation number " + std::to_string(id));
        ref.id = static_cast<int>(id);
      } else if (e.is_string()) {
        ref.name = e.value<std::string>().value();
        f.CheckName(key, ref.name);
      } else {
        f.Fail(key, "must be a creation number or a name");
      }
      try {
        ResolveIds(Mirror(), ref, false, key.c_str(), out);
      } catch (const ScriptError& err) {
        f.Fail(key, std::string(err.what()).substr(key.size() + 2));  // less "KEY: "
      }
    };
    if (const toml::array* a = n->as_array())
      for (const toml::node& e : *a) one(e);
    else
      one(*n);
    if (out.empty()) f.Fail(key, "names no mass");
    return out;
  }
  int ResolveOne(const TomlFields& f, const std::string& key) const {
    auto all = Resolve(f, key);
    if (all.size() != 1)
      f.Fail(key, "names " + std::to_string(all.size()) + " masses; use a creation number");
    return all[0];
  }
};

int Axis(const TomlFields& f, const std::string& key, int dims, int fallback) {
  const toml::node* n = f.Node(key);
  if (!n) return fallback;
  if (n->is_string()) {
    const std::string s = n->as_string()->get();
    if (s == "x" && dims >= 1) return 0;
    if (s == "y" && dims >= 2) return 1;
    if (s == "z" && dims >= 3) return 2;
    f.Fail(key,
           "\'" + EchoToken(s) + "\' is not an axis of this " + std::to_string(dims) + "-D space");
  }
  // Axes count from 1, as msd's DIM does.
  return static_cast<int>(f.Integer(key, 1, 1, dims)) - 1;
}

std::vector<double> Vector(const TomlFields& f, const std::string& key, int dims) {
  std::vector<double> v = f.Numbers(key);
  if (static_cast<int>(v.size()) > dims)
    f.Fail(key, "has " + std::to_string(v.size()) + " values for a " + std::to_string(dims) +
                    "-D space");
  v.resize(dims, 0.0);
  return v;
}

std::string Relative(const std::string& sceneFile, const std::string& path) {
  if (path.empty() || fs::path(path).is_absolute()) return path;
  return (fs::path(sceneFile).parent_path() / path).lexically_normal().string();
}

// Link parameters shared by inline links and generators. Physical units convert here:
// frequency_hz (and decay_s) for a mass M to ground at the scene's tick rate.
void ReadLinkParams(const TomlFields& f, LinkDef& def, double mass, double tickRate,
                    bool perAxis = false) {
  def.name = f.Name("name", def.name);
  // Arrays (one value per axis) are read by per_axis links, and refused elsewhere.
  auto isArray = [&](const char* key) { return f.Has(key) && f.Node(key)->is_array(); };
  for (const char* key : {"stiffness", "damping"})
    if (!perAxis && isArray(key)) f.Fail(key, "a list of values needs per_axis = true");
  if (!isArray("stiffness")) def.stiffness = f.Number("stiffness", def.stiffness);
  if (!isArray("damping")) def.damping = f.Number("damping", def.damping);
  if (f.Has("frequency_hz"))
    def.stiffness =
        tuning::StiffnessForFrequency(f.Number("frequency_hz", 1, 0, tickRate / 2), mass, tickRate);
  if (f.Has("decay_s"))
    def.damping = tuning::DampingForDecayTime(f.Number("decay_s", 1, 1e-6, 1e9), mass, tickRate);
  def.groundDamping = f.Number("ground_damping", def.groundDamping);
  def.power = f.Number("power", def.power);
  def.minLength = f.Number("min_length", def.minLength);
  if (f.Has("max_length")) def.maxLength = f.Number("max_length", def.maxLength);
  if (def.minLength > def.maxLength)  // H22: the link would never act
    f.Fail(f.Has("max_length") ? "max_length" : "min_length",
           "min_length " + std::to_string(def.minLength) + " is above max_length " +
               std::to_string(def.maxLength));
  if (f.Has("rest_length")) {
    def.hasRestLength = true;
    def.restLength = f.Number("rest_length", 0.0);
  }
}

const char* const kLinkKeys[] = {"name",        "stiffness",     "damping",    "frequency_hz",
                                 "decay_s",     "power",         "min_length", "max_length",
                                 "rest_length", "ground_damping"};

bool IsLinkKey(const std::string& k) {
  for (const char* s : kLinkKeys)
    if (k == s) return true;
  return false;
}

void OnlyLinkKeysAnd(const TomlFields& f, const toml::table& t,
                     std::initializer_list<const char*> extra) {
  for (const auto& [k, v] : t) {
    const std::string key(k.str());
    if (IsLinkKey(key)) continue;
    bool ok = false;
    for (const char* s : extra) ok |= key == s;
    if (!ok) f.Fail(key, "unknown field");
  }
}

template <typename F>
void ForEachTable(const toml::table& root, const std::string& file, const char* key, F&& fn) {
  const toml::node* n = root.get(key);
  if (!n) return;
  const toml::array* a = n->as_array();
  if (!a)
    throw ScriptError(file + ":" + std::to_string(n->source().begin.line) + ": " + key +
                      ": must be an array of tables ([[" + key + "]])");
  int i = 0;
  for (const toml::node& e : *a) {
    const toml::table* t = e.as_table();
    if (!t)
      throw ScriptError(file + ":" + std::to_string(e.source().begin.line) + ": " + key +
                        ": must be a table");
    fn(TomlFields(*t, file, std::string(key) + "[" + std::to_string(i++) + "]"), *t);
  }
}

// [[link]] kind: the link's force law (docs/scenes.md).
LinkKind ReadLinkKind(const TomlFields& f) {
  static constexpr std::pair<std::string_view, LinkKind> kKinds[] = {
      {"plain", LinkKind::kPlain},
      {"tangential", LinkKind::kTangential},
      {"normal", LinkKind::kNormal},
      {"table", LinkKind::kTable},
      {"series", LinkKind::kSeries},
      {"signed", LinkKind::kSigned},
      {"quadratic", LinkKind::kSignedQuadratic},
      {"cubic", LinkKind::kSignedCubic},
      {"pluck", LinkKind::kSignedPluck},
      {"bow", LinkKind::kSignedBow},
      {"constant", LinkKind::kSignedConstant},
      {"clipped", LinkKind::kSignedClipped},
      {"smooth_bow", LinkKind::kSignedBowSmooth},
  };
  const std::string kind = f.String("kind", "plain");
  for (const auto& [name, k] : kKinds)
    if (kind == name) return k;
  f.Fail("kind", "\'" + EchoToken(kind) +
                     "\' is not plain, tangential, normal, table, series, signed, quadratic, "
                     "cubic, pluck, bow, constant, clipped or smooth_bow");
}

class Loader {
 public:
  Loader(const toml::table& root, std::string file, double sampleRate)
      : root_(root), file_(std::move(file)), sampleRate_(sampleRate) {}

  SceneDef Load() {
    TomlFields top(root_, file_, "");
    top.Only({"scene", "model", "mass", "link", "generate", "walls", "voice", "map", "note", "cc",
              "gesture", "render", "listen", "osc", "expression", "mpe"});
    def_.file = file_;
    ReadSceneAndModel();
    masses_.mirror.emplace(def_.dims);
    masses_.scene = &def_.masses;
    ForEachTable(root_, file_, "mass",
                 [&](const TomlFields& f, const toml::table&) { ReadMass(f); });
    ForEachTable(root_, file_, "generate",
                 [&](const TomlFields& f, const toml::table& t) { ReadGenerator(f, t); });
    ForEachTable(root_, file_, "link",
                 [&](const TomlFields& f, const toml::table& t) { ReadLink(f, t); });
    ReadMdl();
    ReadScript();
    ReadWalls();
    ForEachTable(root_, file_, "voice",
                 [&](const TomlFields& f, const toml::table&) { ReadVoice(f); });
    ForEachTable(root_, file_, "map",
                 [&](const TomlFields& f, const toml::table&) { ReadMapping(f); });
    ForEachTable(root_, file_, "note",
                 [&](const TomlFields& f, const toml::table&) { ReadNote(f); });
    ForEachTable(root_, file_, "cc", [&](const TomlFields& f, const toml::table&) { ReadCc(f); });
    ForEachTable(root_, file_, "listen",
                 [&](const TomlFields& f, const toml::table&) { ReadListen(f); });
    ForEachTable(root_, file_, "gesture",
                 [&](const TomlFields& f, const toml::table&) { ReadGesture(f); });
    ForEachTable(root_, file_, "expression",
                 [&](const TomlFields& f, const toml::table&) { ReadExpression(f); });
    ReadMpe();
    ReadOsc();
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
      throw ScriptError(file_ + ":" + std::to_string(polyphonyLine_) +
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

  const toml::table* Sub(const char* key) const {
    const toml::node* n = root_.get(key);
    if (!n) return nullptr;
    if (!n->is_table())
      throw ScriptError(file_ + ":" + std::to_string(n->source().begin.line) + ": " + key +
                        ": must be a table ([" + key + "])");
    return n->as_table();
  }

  void ReadSceneAndModel() {
    if (const toml::table* s = Sub("scene")) {
      TomlFields f(*s, file_, "scene");
      f.Only({"name", "description", "channels", "gain", "polyphony"});
      def_.name = f.String("name", "");
      def_.description = f.String("description", "");
      def_.channels = static_cast<int>(f.Integer("channels", 1, 1, kMaxChannels));
      def_.gain = static_cast<float>(f.Number("gain", 0.5, 0, 10));
      def_.polyphony = static_cast<int>(f.Integer("polyphony", 0, 1, kMaxPolyphony));
      polyphonyLine_ = f.Line("polyphony");
    }
    const toml::table* m = Sub("model");
    if (!m) throw ScriptError(file_ + ":1: model: a scene needs a [model] table");
    TomlFields f(*m, file_, "model");
    f.Only({"dims", "tick_rate", "ticks_every", "integrator", "substeps", "precision", "script",
            "mdl", "reserve_masses", "reserve_links", "threads"});
    def_.dims = static_cast<int>(f.Integer("dims", 2, 1, kMaxDims));
    // "external": the model ticks on `bang` only (msd's clock, §4.5.2); "audio": once a
    // sample, at the rate the scene is loaded for (SceneAtRate loads it again for another).
    if (f.Has("tick_rate") && f.Node("tick_rate")->is_string()) {
      const std::string rate = f.String("tick_rate");
      if (rate == "audio") {
        def_.clock.kind = Clock::Kind::kAudio;
        def_.clock.hz = sampleRate_;
      } else if (rate == "external") {
        def_.clock.kind = Clock::Kind::kExternal;
      } else {
        f.Fail("tick_rate",
               "\'" + EchoToken(rate) + "\' is not a number of Hz, \"audio\" or \"external\"");
      }
    } else {
      def_.clock.hz = f.Number("tick_rate", 200.0, 1.0, 192000.0);
    }
    // Room for live creations (edit, OSC) beyond what the scene and its schedule need.
    def_.reserveMasses =
        static_cast<int>(f.Integer("reserve_masses", def_.reserveMasses, 0, 1 << 24));
    def_.reserveLinks = static_cast<int>(f.Integer("reserve_links", def_.reserveLinks, 0, 1 << 24));
    def_.clock.everySamples = static_cast<int>(f.Integer("ticks_every", 0, 0, 1 << 20));
    if (def_.clock.everySamples > 0 && def_.clock.kind != Clock::Kind::kRate)
      f.Fail("ticks_every", std::string("has no meaning with tick_rate = \"") +
                                (def_.clock.Audio() ? "audio\" (a tick every sample)"
                                                    : "external\" (a tick on each bang)"));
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
    mdlPath_ = Relative(file_, f.String("mdl", ""));
    mdlLine_ = f.Line("mdl");
    scriptPath_ = Relative(file_, f.String("script", ""));
    scriptLine_ = f.Line("script");
    if (const toml::table* r = Sub("render")) {
      TomlFields rf(*r, file_, "render");
      rf.Only({"seconds", "midi"});
      def_.defaultSeconds = rf.Number("seconds", 10.0, 0.01, 3600.0);
      def_.demoMidi = Relative(file_, rf.String("midi", ""));
    }
  }

  // Refuses, naming key, a scene that would pass the limits of engine/defs.h with `masses` more
  // masses and `links` more links.
  void CheckRoom(const TomlFields& f, const char* key, long long masses, long long links) const {
    const long long m = static_cast<long long>(def_.masses.size()) + masses;
    const long long l = static_cast<long long>(def_.links.size()) + links;
    if (m > kMaxMasses)
      f.Fail(key, "makes " + std::to_string(m) + " masses; at most " + std::to_string(kMaxMasses));
    if (l > kMaxLinks)
      f.Fail(key, "makes " + std::to_string(l) + " links; at most " + std::to_string(kMaxLinks));
    // [scene] polyphony: the scene and its copies, counted before anything is generated.
    const long long copies = def_.polyphony > 0 ? def_.polyphony + 1LL : 1;
    if (const std::string e = FuzzBoundExcess(m, l, copies); !e.empty()) f.Fail(key, e);
    if (SceneBytesEstimate(m, l, def_.dims, def_.integrator) * copies > kMaxSceneBytes)
      f.Fail(key, "needs more than 1 GiB for " + std::to_string(m) + " masses and " +
                      std::to_string(l) + " links in " + std::to_string(def_.dims) + "-D" +
                      (copies > 1 ? " (the scene and its " + std::to_string(def_.polyphony) +
                                        " copies of [scene] polyphony)"
                                  : std::string()));
  }

  // The fuzz build's bound (engine/limits.h; no other build has it): "" when `masses` and
  // `links` in all, in `copies` models, are within it; else why not, for a one-line error.
  std::string FuzzBoundExcess(long long masses, long long links, long long copies) const {
    const long long work = (masses + links) * def_.dims * def_.substeps * copies;
    if (!kFuzzBuild || work <= kMaxFuzzSceneElements) return "";
    std::string times = " x " + std::to_string(def_.dims) + " dims";
    if (def_.substeps > 1) times += " x " + std::to_string(def_.substeps) + " substeps";
    if (copies > 1) times += " x " + std::to_string(copies) + " models ([scene] polyphony)";
    return "makes " + std::to_string(masses) + " masses and " + std::to_string(links) + " links" +
           times + " = " + std::to_string(work) + "; the fuzz build takes at most " +
           std::to_string(kMaxFuzzSceneElements) + " (engine/limits.h)";
  }

  int AddMass(const TomlFields& f, const char* key, MassDef m) {
    CheckRoom(f, key, 1, 0);
    masses_.Check(f, key, m);
    def_.masses.push_back(std::move(m));
    return static_cast<int>(def_.masses.size()) - 1;
  }

  void ReadMass(const TomlFields& f) {
    f.Only({"name", "mass", "mobile", "position", "speed"});
    MassDef m;
    m.name = f.Name("name", "");
    m.mass = f.Number("mass", 1.0);
    if (!(m.mass > 0)) f.Fail("mass", "must be > 0");
    m.mobile = f.Bool("mobile", true);
    const std::vector<double> position = Vector(f, "position", def_.dims);
    m.position.assign(position.begin(), position.end());
    if (f.Has("speed")) m.speed = Vector(f, "speed", def_.dims);  // model units per tick
    AddMass(f, "position", std::move(m));
  }

  void ReadGenerator(const TomlFields& f, const toml::table& t) {
    if (f.String("type", "") == "flock") return ReadFlock(f);
    if (f.Has("type") && IsMeshGenerator(f.String("type"))) return ReadMeshGenerator(f, t);
    f.Only({"type", "name", "count", "rows", "cols", "mass", "layout", "box_min", "box_max", "seed",
            "start", "step", "spacing", "origin", "fixed_ends", "fixed_border", "fixed_corners",
            "link"});
    GeneratorDef g;
    const std::string type = f.String("type");
    if (type == "chain")
      g.type = GeneratorDef::Type::kChain;
    else if (type == "grid")
      g.type = GeneratorDef::Type::kGrid;
    else
      f.Fail("type", "\'" + EchoToken(type) + "\' is not chain, grid, delaunay, mesh or flock");
    g.name = f.Name("name", "");
    g.count = static_cast<int>(f.Integer("count", 10, 1, 10'000'000));
    g.rows = static_cast<int>(f.Integer("rows", 5, 1, 100000));
    g.cols = static_cast<int>(f.Integer("cols", 5, 1, 100000));
    g.mass = f.Number("mass", 1.0);
    if (!(g.mass > 0)) f.Fail("mass", "must be > 0");
    const std::string layout = f.String("layout", "line");
    if (layout != "line" && layout != "random")
      f.Fail("layout", "\'" + EchoToken(layout) + "\' is not line or random");
    g.random = layout == "random";
    g.boxMin = Vector(f, "box_min", def_.dims);
    g.boxMax =
        f.Has("box_max") ? Vector(f, "box_max", def_.dims) : std::vector<double>(def_.dims, 1.0);
    g.seed = static_cast<std::uint64_t>(f.Integer("seed", 1, 0, INT64_MAX));
    g.start = Vector(f, "start", def_.dims);
    g.step = f.Has("step") ? Vector(f, "step", def_.dims) : std::vector<double>();
    // A plain number is the spacing on every axis (docs/scenes.md); an array, one a axis.
    g.spacing = !f.Has("spacing") ? std::vector<double>()
                : f.Node("spacing")->is_array()
                    ? Vector(f, "spacing", def_.dims)
                    : std::vector<double>(def_.dims, f.Number("spacing"));
    g.origin = Vector(f, "origin", def_.dims);
    g.fixedEnds = f.Bool("fixed_ends", false);
    g.fixedBorder = f.Bool("fixed_border", false);
    g.fixedCorners = f.Bool("fixed_corners", false);
    if (g.type == GeneratorDef::Type::kGrid && def_.dims < 2)
      f.Fail("type", "a grid needs dims >= 2");
    if (const toml::node* ln = t.get("link")) {
      const toml::table* lt = ln->as_table();
      if (!lt) f.Fail("link", "must be a table");
      TomlFields lf(*lt, file_, f.FieldName("link"));
      OnlyLinkKeysAnd(lf, *lt, {});
      g.hasLinks = true;
      ReadLinkParams(lf, g.link, g.mass, def_.clock.hz);
    }
    // Each factor is bounded above; their product (and the links it makes) is checked here,
    // before Generate allocates anything.
    const long long made = g.type == GeneratorDef::Type::kGrid
                               ? static_cast<long long>(g.rows) * g.cols
                               : static_cast<long long>(g.count);
    CheckRoom(f, g.type == GeneratorDef::Type::kGrid ? "rows" : "count", made, GeneratedLinks(g));
    // Made in place at the end of the scene's tables, each reserved once (CheckRoom has
    // counted them), then checked one by one as AddMass does.
    const std::size_t first = def_.masses.size();
    def_.masses.reserve(first + static_cast<std::size_t>(made));
    def_.links.reserve(def_.links.size() + static_cast<std::size_t>(GeneratedLinks(g)));
    AdviseHugePages(def_.masses);
    AdviseHugePages(def_.links);
    Generate(g, def_.dims, static_cast<int>(first), def_.masses, def_.links);
    for (std::size_t i = first; i < def_.masses.size(); ++i)
      masses_.Check(f, "type", def_.masses[i]);
  }

  void ReadFlock(const TomlFields& f) {  // instruments/scene/flock_generator.h
    if (def_.flock) f.Fail("type", "a scene has at most one flock");
    const int first = static_cast<int>(def_.masses.size());
    CheckRoom(
        f, "count", f.Integer("count", 100, 2, 1'000'000),
        f.Integer("count", 100, 2, 1'000'000) * f.Integer("neighbours", 3, 1, kMaxFlockNeighbours));
    GeneratedFlock g = ReadFlockGenerator(f, def_.dims, def_.clock.hz, first);
    for (auto& m : g.masses) AddMass(f, "count", std::move(m));
    def_.flock = std::move(g.flock);
  }

  // type = "delaunay" or "mesh" (instruments/scene/mesh_generators.h).
  void ReadMeshGenerator(const TomlFields& f, const toml::table& t) {
    MeshGeneratorContext ctx;
    ctx.dims = def_.dims;
    ctx.tickRate = def_.clock.hz;
    ctx.sceneFile = file_;
    ctx.firstId = static_cast<int>(def_.masses.size());
    ctx.checkRoom = [&](const char* key, long long m, long long l) { CheckRoom(f, key, m, l); };
    ctx.readLink = [&](const TomlFields& lf, LinkDef& l, double mass) {
      OnlyLinkKeysAnd(lf, t.get("link")->ref<toml::table>(), {});
      ReadLinkParams(lf, l, mass, def_.clock.hz);
    };
    GeneratedStructure s = GenerateMesh(f, t, ctx);
    if (!s.file.empty()) def_.meshFiles.push_back(s.file);
    def_.masses.reserve(def_.masses.size() + s.masses.size());
    def_.links.reserve(def_.links.size() + s.links.size());
    for (auto& m : s.masses) AddMass(f, "type", std::move(m));
    for (auto& l : s.links) def_.links.push_back(std::move(l));
  }

  void ReadLink(const TomlFields& f, const toml::table& t) {
    OnlyLinkKeysAnd(f, t,
                    {"mass1", "mass2", "kind", "direction", "per_axis", "table", "relaxation_s"});
    LinkDef def;
    const std::vector<int> a = masses_.Resolve(f, "mass1");
    const std::vector<int> b = masses_.Resolve(f, "mass2");
    def.kind = ReadLinkKind(f);
    if (IsSignedKind(def.kind) && def_.dims != 1)
      f.Fail("kind", "a signed (.mdl) link needs dims = 1");
    // A signed link's difference may be negative: no lower bound unless one is given.
    if (IsSignedKind(def.kind)) def.minLength = std::numeric_limits<double>::lowest();
    const bool perAxis = f.Bool("per_axis", false);
    if (perAxis && def.kind != LinkKind::kTangential && def.kind != LinkKind::kNormal)
      f.Fail("per_axis", "needs kind = \"tangential\" or \"normal\"");
    ReadLinkParams(f, def, masses_.Mass(b[0]), def_.clock.hz, perAxis);
    if (f.Has("relaxation_s")) {  // a series link's tau = D / K, in seconds
      if (def.kind != LinkKind::kSeries) f.Fail("relaxation_s", "needs kind = \"series\"");
      def.damping = def.stiffness * f.Number("relaxation_s", 1, 0, 1e9) * def_.clock.hz;
    }
    if (def.kind == LinkKind::kTable) {
      const std::string path = Relative(file_, f.String("table"));
      try {
        def.table = std::make_shared<ForceTable>(ForceTable::Load(path));
      } catch (const std::exception& e) {
        f.Fail("table", e.what());
      }
    }
    LinkAxes axes{{}, {def.stiffness}, {def.damping}};
    ReadLinkAxes(f, def.kind, perAxis, axes);
    CheckLinksByName(f, a.size(), b.size(), axes.directions.size());
    for (int i : a)
      for (int j : b)
        if (i != j) AddLinks(def, i, j, axes, perAxis);
  }

  // A link's directions, and its stiffness and damping for each (one value for all, or one a
  // direction).
  struct LinkAxes {
    std::vector<std::vector<double>> directions;
    std::vector<double> ks, ds;
  };

  // per_axis: one link a dimension along e_i, with stiffness/damping given per axis (the 13
  // damping links of the evolving scale, §5.3.2); an oriented link: its direction; else none.
  void ReadLinkAxes(const TomlFields& f, LinkKind kind, bool perAxis, LinkAxes& axes) const {
    if (perAxis) {
      if (f.Has("stiffness") && f.Node("stiffness")->is_array()) axes.ks = f.Numbers("stiffness");
      if (f.Has("damping") && f.Node("damping")->is_array()) axes.ds = f.Numbers("damping");
      for (auto* v : {&axes.ks, &axes.ds})
        if (v->size() != 1 && static_cast<int>(v->size()) != def_.dims)
          f.Fail(v == &axes.ks ? "stiffness" : "damping", "needs 1 or dims values");
      for (int i = 0; i < def_.dims; ++i) {
        std::vector<double> e(def_.dims, 0.0);
        e[i] = 1.0;
        axes.directions.push_back(e);
      }
    } else if (kind == LinkKind::kTangential || kind == LinkKind::kNormal) {
      axes.directions.push_back(Vector(f, "direction", def_.dims));
      if (!IsUsableDirection(axes.directions[0].data(), def_.dims))
        f.Fail("direction", "an oriented link needs a finite, non-zero vector");
    } else {
      if (f.Has("direction"))  // H22: a plain, series or table link has no direction
        f.Fail("direction", "needs kind = \"tangential\" or \"normal\"");
      axes.directions.push_back({});
    }
  }

  // Names stand for every mass carrying them: bound the product before making the links.
  void CheckLinksByName(const TomlFields& f, std::size_t a, std::size_t b, std::size_t axes) {
    const long long pairs = static_cast<long long>(a) * static_cast<long long>(b);
    CheckRoom(f, "mass1", 0, pairs * static_cast<long long>(axes));
    if (pairs <= 1) return;
    linkedByName_ += pairs * static_cast<long long>(axes);
    if (linkedByName_ > kMaxLinksByName)
      f.Fail("mass1", "names " + std::to_string(a) + " x " + std::to_string(b) +
                          " masses: the links made through names add up to " +
                          std::to_string(linkedByName_) + "; at most " +
                          std::to_string(kMaxLinksByName));
  }

  // The links of `def` between masses i and j: one an axis.
  void AddLinks(const LinkDef& def, int i, int j, const LinkAxes& axes, bool perAxis) {
    for (std::size_t k = 0; k < axes.directions.size(); ++k) {
      LinkDef l = def;
      l.mass1 = i;
      l.mass2 = j;
      l.direction = axes.directions[k];
      l.stiffness = axes.ks[axes.ks.size() == 1 ? 0 : k];
      l.damping = axes.ds[axes.ds.size() == 1 ? 0 : k];
      if (perAxis && !def.name.empty()) l.name = def.name;
      def_.links.push_back(std::move(l));
    }
  }

  // [model] mdl = "F.mdl": its masses and links follow the scene's own, named by their
  // labels; the scene's [[listen]], [[note]] and [[cc]] say how it is played (docs/mdl.md).
  void ReadMdl() {
    if (mdlPath_.empty()) return;
    const std::string where = file_ + ":" + std::to_string(mdlLine_) + ": model.mdl: ";
    if (def_.dims != 1)
      throw ScriptError(where + "a .mdl model is 1-D but the scene is " +
                        std::to_string(def_.dims) + "-D");
    mdl::MdlModel model;
    try {
      model = mdl::LoadMdlFile(mdlPath_);
    } catch (const mdl::MdlError& e) {
      throw ScriptError(e.what());  // names the .mdl's own line
    }
    const long long masses = static_cast<long long>(def_.masses.size() + model.masses.size() * 2);
    const long long links =
        static_cast<long long>(def_.links.size() + model.links.size() + model.masses.size());
    if (masses > kMaxMasses || links > kMaxLinks || !FuzzBoundExcess(masses, links, 1).empty() ||
        SceneBytesEstimate(masses, links, 1, def_.integrator) > kMaxSceneBytes)
      throw ScriptError(where + "'" + mdlPath_ + "' passes the scene limits (docs/scenes.md)");
    AppendMdlModel(model, def_);
  }

  void ReadScript() {
    if (scriptPath_.empty()) return;
    MsdScript script = LoadMsdScript(scriptPath_);
    if (script.dims != def_.dims)
      throw ScriptError(file_ + ":" + std::to_string(scriptLine_) + ": model.script: '" +
                        scriptPath_ + "' is " + std::to_string(script.dims) +
                        "-D but the scene is " + std::to_string(def_.dims) + "-D");
    // The script's masses come after the scene's own; the mirror takes them for references.
    ApplyAtLoad(masses_.Mirror(), script);
    // The mirror holds the scene's masses and the script's masses and links.
    const Model<double>& all = masses_.Mirror();
    if (const std::string e = FuzzBoundExcess(
            all.MassCount(), all.LinkCount() + static_cast<long long>(def_.links.size()), 1);
        !e.empty())
      throw ScriptError(file_ + ":" + std::to_string(scriptLine_) + ": model.script: " + e);
    def_.script = std::move(script);
  }

  void ReadWalls() {
    const toml::table* w = Sub("walls");
    if (!w) return;
    TomlFields f(*w, file_, "walls");
    f.Only({"min", "max"});
    def_.wallMin =
        f.Has("min") ? Vector(f, "min", def_.dims) : std::vector<double>(def_.dims, -1e10);
    def_.wallMax =
        f.Has("max") ? Vector(f, "max", def_.dims) : std::vector<double>(def_.dims, 1e10);
    for (int a = 0; a < def_.dims; ++a)
      if (!(def_.wallMin[a] < def_.wallMax[a])) f.Fail("min", "each min must be below its max");
  }

  void ReadVoice(const TomlFields& f) {
    f.Only({"type", "name", "gain", "frequencies", "pans", "source", "heads", "grain_ms", "density",
            "pitch", "jitter", "tonic", "polyphony", "attack", "decay", "sustain", "release",
            "notes", "glide_ms"});
    VoiceDef v;
    const std::string type = f.String("type");
    v.name = f.String("name", type);
    v.gain = static_cast<float>(f.Number("gain", 1.0, 0.0, 100.0));
    v.glideSeconds = static_cast<float>(f.Number("glide_ms", 0.0, 0.0, 10000.0) / 1000.0);
    if (type == "additive") {
      v.kind = VoiceKind::kAdditive;
      for (double hz : f.Numbers("frequencies")) {
        if (!(hz > 0 && hz < 20000)) f.Fail("frequencies", "each must be from 0 to 20000 Hz");
        v.frequencies.push_back(static_cast<float>(hz));
      }
      if (v.frequencies.empty()) f.Fail("frequencies", "an additive voice needs partials");
      for (double p : f.Numbers("pans"))
        v.pans.push_back(static_cast<float>(std::clamp(p, -1.0, 1.0)));
      if (!v.pans.empty() && v.pans.size() != v.frequencies.size())
        f.Fail("pans", "needs one pan per frequency");
    } else if (type == "granular") {
      v.kind = VoiceKind::kGranular;
      v.source = Relative(file_, f.String("source"));
      if (!fs::exists(v.source))
        f.Fail("source", "\'" + EchoToken(v.source) + "\': no such sound file");
      v.heads = static_cast<int>(f.Integer("heads", 8, 1, 64));
      v.grainSeconds = static_cast<float>(f.Number("grain_ms", 80, 1, 2000) / 1000.0);
      v.density = static_cast<float>(f.Number("density", 40, 0.1, 2000));
      v.pitch = static_cast<float>(f.Number("pitch", 1, 0.0625, 16));
      v.positionJitter = static_cast<float>(f.Number("jitter", 0, 0, 1));
    } else if (type == "scale") {
      v.kind = VoiceKind::kScale;
      v.tonic = static_cast<float>(f.Number("tonic", 60, 0, 127));
    } else if (type == "sine") {
      v.kind = VoiceKind::kSine;
      v.polyphony = static_cast<int>(f.Integer("polyphony", 16, 1, 256));
      v.attack = static_cast<float>(f.Number("attack", 0.005, 0, 10));
      v.decay = static_cast<float>(f.Number("decay", 0.1, 0, 10));
      v.sustain = static_cast<float>(f.Number("sustain", 0.7, 0, 1));
      v.release = static_cast<float>(f.Number("release", 0.3, 0, 30));
      v.playsNotes = f.Bool("notes", true);
    } else {
      f.Fail("type", "\'" + EchoToken(type) + "\' is not additive, granular, scale or sine");
    }
    def_.voices.push_back(std::move(v));
  }

  int VoiceIndex(const TomlFields& f, const std::string& key) const {
    const toml::node* n = f.Node(key);
    if (!n) {
      if (def_.voices.size() == 1) return 0;
      f.Fail(key, "is required when the scene has several voices");
    }
    const std::string name = f.String(key);
    for (size_t i = 0; i < def_.voices.size(); ++i)
      if (def_.voices[i].name == name) return static_cast<int>(i);
    f.Fail(key, "no voice is named '" + name + "'");
  }

  void ReadMapping(const TomlFields& f) {
    f.Only({"from", "mass", "link", "axis", "abs", "in", "curve", "out", "to", "voice", "index"});
    static const std::map<std::string, SourceKind> kSources = {
        {"position", SourceKind::kPosition},
        {"speed", SourceKind::kSpeed},
        {"force", SourceKind::kForce},
        {"length", SourceKind::kLength},
        {"mean_position", SourceKind::kMeanPosition},
        {"std_position", SourceKind::kStdPosition},
        {"mean_speed", SourceKind::kMeanSpeed},
        {"std_speed", SourceKind::kStdSpeed},
        {"mean_force", SourceKind::kMeanForce},
        {"std_force", SourceKind::kStdForce},
        {"mean_length", SourceKind::kMeanLength},
        {"std_length", SourceKind::kStdLength}};
    static const std::map<std::string, TargetKind> kTargets = {
        {"amplitude", TargetKind::kPartialAmplitude},
        {"frequency", TargetKind::kPartialFrequency},
        {"head_position", TargetKind::kHeadPosition},
        {"head_gain", TargetKind::kHeadGain},
        {"scale_amplitude", TargetKind::kScaleAmplitude}};
    MappingDef m;
    m.line = f.Line();
    const std::string from = f.String("from");
    auto s = kSources.find(from);
    if (s == kSources.end()) f.Fail("from", "\'" + EchoToken(from) + "\' is not a model attribute");
    m.source = s->second;
    const std::string to = f.String("to");
    auto t = kTargets.find(to);
    if (t == kTargets.end()) f.Fail("to", "\'" + EchoToken(to) + "\' is not a voice parameter");
    m.target = t->second;
    m.voice = VoiceIndex(f, "voice");
    const VoiceDef& v = def_.voices[m.voice];
    const bool wantsAdditive =
        m.target == TargetKind::kPartialAmplitude || m.target == TargetKind::kPartialFrequency;
    const bool wantsGranular =
        m.target == TargetKind::kHeadPosition || m.target == TargetKind::kHeadGain;
    if ((wantsAdditive && v.kind != VoiceKind::kAdditive) ||
        (wantsGranular && v.kind != VoiceKind::kGranular) ||
        (m.target == TargetKind::kScaleAmplitude && v.kind != VoiceKind::kScale))
      f.Fail("to", "\'" + EchoToken(to) + "\' is not a parameter of voice '" + v.name + "'");
    // axis may be an array too (1-based numbers), paired like index.
    std::vector<int> axes;
    if (!f.Has("axis") || !f.Node("axis")->is_array()) {
      axes.push_back(Axis(f, "axis", def_.dims, 0));
    } else {
      for (double a : f.Numbers("axis")) {
        if (a != std::floor(a) || a < 1 || a > def_.dims)
          f.Fail("axis", "must hold axis numbers from 1 to " + std::to_string(def_.dims));
        axes.push_back(static_cast<int>(a) - 1);
      }
    }
    m.absolute = f.Bool("abs", false);
    const std::vector<double> in = f.Has("in") ? f.Numbers("in") : std::vector<double>{0, 1};
    const std::vector<double> out = f.Has("out") ? f.Numbers("out") : std::vector<double>{0, 1};
    if (in.size() != 2 || !(in[0] != in[1])) f.Fail("in", "must be [min, max] with min != max");
    if (out.size() != 2) f.Fail("out", "must be [min, max]");
    m.inMin = in[0], m.inMax = in[1], m.outMin = out[0], m.outMax = out[1];
    m.curve = f.Number("curve", 1.0, 0.01, 100.0);
    const int capacity = v.kind == VoiceKind::kAdditive   ? static_cast<int>(v.frequencies.size())
                         : v.kind == VoiceKind::kGranular ? v.heads
                         : v.kind == VoiceKind::kScale    ? 13
                                                          : 0;
    // mass and index may be arrays of the same length: one mapping per pair.
    std::vector<int> masses{-1};
    const bool massSource = m.source == SourceKind::kPosition || m.source == SourceKind::kSpeed ||
                            m.source == SourceKind::kForce;
    if (massSource) masses = masses_.Resolve(f, "mass");
    std::vector<double> indices = f.Has("index") ? f.Numbers("index") : std::vector<double>{0};
    const size_t n = std::max({indices.size(), masses.size(), axes.size()});
    if ((indices.size() != n && indices.size() != 1) ||
        (masses.size() != n && masses.size() != 1) || (axes.size() != n && axes.size() != 1))
      f.Fail("index", "mass, axis and index lists must have the same length (or one value)");
    for (size_t i = 0; i < n; ++i) {
      MappingDef e = m;
      e.axis = axes[axes.size() == 1 ? 0 : i];
      e.mass = masses[masses.size() == 1 ? 0 : i];
      const double idx = indices[indices.size() == 1 ? 0 : i];
      if (idx != std::floor(idx) || idx < 0 || idx >= capacity)
        f.Fail("index", "must be a whole number from 0 to " + std::to_string(capacity - 1));
      e.index = static_cast<int>(idx);
      if (m.source == SourceKind::kLength) {
        e.link = static_cast<int>(
            f.Integer("link", 0, 0, static_cast<long long>(def_.links.size()) + 1000000));
      }
      def_.mappings.push_back(e);
    }
  }

  // [osc] (one table: every, and optionally one entry) or [[osc]] (entries, each of which may
  // give every; those that do must agree). TOML cannot hold both in one file.
  void ReadOsc() {
    const toml::node* n = root_.get("osc");
    if (!n) return;
    if (const toml::table* t = n->as_table()) {
      TomlFields f(*t, file_, "osc");
      ReadOscEntry(f, true);
      return;
    }
    ForEachTable(root_, file_, "osc",
                 [&](const TomlFields& f, const toml::table&) { ReadOscEntry(f, false); });
  }

  void ReadOscEntry(const TomlFields& f, bool single) {
    f.Only({"every", "what", "mass", "link", "address"});
    if (f.Has("every")) {
      const int every = static_cast<int>(f.Integer("every", 0, 1, 1 << 30));
      if (def_.oscEvery != 0 && def_.oscEvery != every)
        f.Fail("every", "is " + std::to_string(def_.oscEvery) + " in an earlier [[osc]] entry");
      def_.oscEvery = every;
    }
    if (single && !f.Has("what")) {
      if (f.Has("mass") || f.Has("link") || f.Has("address")) f.Fail("what", "is required");
      return;  // the default entry: massesPos of every mass
    }
    static const std::map<std::string, SourceKind> kDescriptors = {
        {"mean_position", SourceKind::kMeanPosition}, {"std_position", SourceKind::kStdPosition},
        {"mean_speed", SourceKind::kMeanSpeed},       {"std_speed", SourceKind::kStdSpeed},
        {"mean_force", SourceKind::kMeanForce},       {"std_force", SourceKind::kStdForce},
        {"mean_length", SourceKind::kMeanLength},     {"std_length", SourceKind::kStdLength}};
    static const std::map<std::string, MsdSelector> kSelectors = {
        {"massesPos", MsdSelector::kMassesPos},       {"massesSpeeds", MsdSelector::kMassesSpeeds},
        {"massesForces", MsdSelector::kMassesForces}, {"linksLengths", MsdSelector::kLinksLengths},
        {"linksLenghts", MsdSelector::kLinksLengths},  // msd's spelling (issue 26)
        {"linksPos", MsdSelector::kLinksPos}};
    OscEntryDef e;
    e.what = f.String("what");
    std::string sel = e.what;
    if (sel.size() > 1 && sel.back() == 'L' && kSelectors.count(sel.substr(0, sel.size() - 1))) {
      e.byName = true;
      sel.pop_back();
    }
    if (auto d = kDescriptors.find(e.what); d != kDescriptors.end()) {
      e.descriptor = true;
      e.source = d->second;
      if (f.Has("mass") || f.Has("link"))
        f.Fail(f.Has("mass") ? "mass" : "link",
               "a descriptor is of the whole object (as in [[map]]): no selection");
    } else if (auto k = kSelectors.find(sel); k != kSelectors.end()) {
      e.selector = k->second;
      const bool links =
          e.selector == MsdSelector::kLinksLengths || e.selector == MsdSelector::kLinksPos;
      if (f.Has(links ? "mass" : "link"))
        f.Fail(links ? "mass" : "link", std::string("'") + e.what + "' selects " +
                                            (links ? "links (link)" : "masses (mass)"));
      if (!links && f.Has("mass")) e.ids = masses_.Resolve(f, "mass");
      if (links && f.Has("link")) {
        const toml::node* l = f.Node("link");
        auto one = [&](const toml::node& x) {
          const auto v = x.value<long long>();
          if (!x.is_integer() || !v || *v < 0 || *v >= static_cast<long long>(def_.links.size()))
            f.Fail("link", "must be creation numbers of the scene's links (0 to " +
                               std::to_string(static_cast<long long>(def_.links.size()) - 1) + ")");
          e.ids.push_back(static_cast<int>(*v));
        };
        if (const toml::array* a = l->as_array())
          for (const toml::node& x : *a) one(x);
        else
          one(*l);
      }
    } else {
      f.Fail("what", "'" + EchoToken(e.what) +
                         "' is not a get selector (massesPos, massesSpeeds, massesForces, "
                         "linksLengths or linksLenghts, linksPos, or an L form) or a descriptor "
                         "(mean_position, "
                         "std_position, mean_speed, std_speed, mean_force, std_force, "
                         "mean_length, std_length)");
    }
    e.address = f.String("address", "");
    if (!e.address.empty() && (e.address[0] != '/' || e.address.size() > 120 ||
                               e.address.find_first_of(" #*,?[]{}") != std::string::npos))
      f.Fail("address",
             "must be an OSC address: '/' then up to 119 characters, no spaces or "
             "# * , ? [ ] { }");
    def_.osc.push_back(std::move(e));
  }

  void ReadNote(const TomlFields& f) {
    f.Only({"low", "high", "mass", "axis", "force", "type", "hammer_mass", "stiffness", "speed",
            "contact", "amount", "retune", "release_s", "hold"});
    NoteBinding b;
    const std::string type = f.String("type", "force");
    if (type == "force")
      b.type = ExciterKind::kForce;
    else if (type == "strike")
      b.type = ExciterKind::kStrike;
    else if (type == "pluck")
      b.type = ExciterKind::kPluck;
    else
      f.Fail("type", "\'" + EchoToken(type) + "\' is not force, strike or pluck");
    auto onlyFor = [&](ExciterKind kind, std::initializer_list<const char*> keys, const char* t) {
      for (const char* k : keys)
        if (b.type != kind && f.Has(k)) f.Fail(k, std::string("belongs to type = \"") + t + "\"");
    };
    onlyFor(ExciterKind::kStrike, {"hammer_mass", "stiffness", "speed", "contact"}, "strike");
    onlyFor(ExciterKind::kPluck, {"amount"}, "pluck");
    if (b.type != ExciterKind::kForce && f.Has("force"))
      f.Fail("force", "belongs to type = \"force\"");
    b.line = f.Line();
    b.low = static_cast<int>(f.Integer("low", 0, 0, 127));
    b.high = static_cast<int>(f.Integer("high", 127, b.low, 127));
    b.masses = masses_.Resolve(f, "mass");
    const toml::node* ax = f.Node("axis");
    if (ax && ax->is_string() && ax->value<std::string>().value() == "note") {
      b.axisFromNote = true;
      if (b.high - b.low >= def_.dims)
        f.Fail("axis", "'note' needs high - low < dims (" + std::to_string(def_.dims) + ")");
    } else {
      b.axis = Axis(f, "axis", def_.dims, 0);
    }
    b.force = f.Number("force", 1.0);
    if (b.type != ExciterKind::kForce && b.axisFromNote)
      f.Fail("axis", "'note' needs type = \"force\"");
    if (b.type == ExciterKind::kPluck) b.amount = f.Number("amount", 0.1, -1e6, 1e6);
    if (b.type == ExciterKind::kStrike) AddHammers(f, b);
    b.retune = f.Bool("retune", true);
    b.releaseTicks = f.Number("release_s", 0.5, 1e-3, 1e3) * def_.clock.hz;
    b.hold = f.Bool("hold", false);
    if (b.hold && b.type != ExciterKind::kForce) f.Fail("hold", "belongs to type = \"force\"");
    if (b.hold && def_.polyphony == 0)
      f.Fail("hold", "needs [scene] polyphony (a held force drives the note's copy)");
    def_.notes.push_back(std::move(b));
  }

  // A hammer per target: a mass `hammer_mass` resting beyond the contact distance on the
  // negative side of `axis`, and a contact link to the target whose rest length equals its
  // Lmax (eq. 4.18), so it pushes while closer than `contact` and never pulls. `speed` is in
  // model units per second at velocity 127, per tick here.
  void AddHammers(const TomlFields& f, NoteBinding& b) {
    const double hammerMass = f.Number("hammer_mass", 1.0, 1e-12, 1e12);
    const double k = f.Number("stiffness", 0.1, 0.0, 1e12);
    b.hammerSpeed = f.Number("speed", 100.0, 0.0, 1e9) / def_.clock.hz;
    b.contact = f.Number("contact", 1.0, 1e-9, 1e9);
    CheckRoom(f, "mass", static_cast<long long>(b.masses.size()),
              static_cast<long long>(b.masses.size()));
    for (int target : b.masses) {
      const Model<double>& mirror = masses_.Mirror();
      const int t = mirror.Directory().MassIndexOfId(target);
      MassDef h;
      h.name = "hammer";
      h.mass = hammerMass;
      h.position.assign(mirror.Masses().Position(t), mirror.Masses().Position(t) + def_.dims);
      h.position[b.axis] -= 2.0 * b.contact;  // at rest, out of contact
      masses_.Add(f, "mass", h);
      const int id = mirror.Masses().Id(mirror.MassCount() - 1);
      LinkDef l;
      l.name = "hammer_contact";
      l.mass1 = id;
      l.mass2 = target;
      l.stiffness = k;
      l.hasRestLength = true;
      l.restLength = b.contact;
      l.maxLength = b.contact;
      def_.hammerMasses.push_back(std::move(h));
      def_.hammerLinks.push_back(std::move(l));
      b.hammers.push_back(id);
    }
  }

  void ReadListen(const TomlFields& f) {
    f.Only({"mass", "axis", "what", "gain", "channel", "dc_block"});
    ListenDef l;
    l.line = f.Line();
    l.mass = masses_.ResolveOne(f, "mass");
    l.axis = Axis(f, "axis", def_.dims, 0);
    const std::string what = f.String("what", "position");
    if (what == "position")
      l.what = ListenWhat::kPosition;
    else if (what == "speed")
      l.what = ListenWhat::kSpeed;
    else if (what == "force")
      l.what = ListenWhat::kForce;
    else
      f.Fail("what", "\'" + EchoToken(what) + "\' is not position, speed or force");
    l.gain = f.Number("gain", 1.0, -1e12, 1e12);
    l.channel = static_cast<int>(f.Integer("channel", -1, 0, def_.channels - 1));
    if (f.Has("dc_block"))
      l.dcBlockHz = f.Number("dc_block", 0.0, 1e-3, std::min(20000.0, def_.clock.hz / 4));
    def_.listens.push_back(l);
  }

  // [[expression]] (docs/mpe.md): after [[note]] and [[listen]], which it may name.
  void ReadExpression(const TomlFields& f) {
    f.Only({"source", "param", "links", "mic", "out", "curve"});
    if (def_.polyphony == 0)
      f.Fail("source", "[[expression]] needs [scene] polyphony (it drives a note's copy)");
    if (static_cast<int>(def_.expressions.size()) >= kMaxExpressions)
      f.Fail("source", "at most " + std::to_string(kMaxExpressions) + " [[expression]] tables");
    ExpressionDef e;
    e.line = f.Line();
    const std::string source = f.String("source");
    if (source == "bend")
      e.source = ExpressionSource::kBend;
    else if (source == "pressure")
      e.source = ExpressionSource::kPressure;
    else if (source == "slide")
      e.source = ExpressionSource::kSlide;
    else if (source == "release_velocity")
      e.source = ExpressionSource::kReleaseVelocity;
    else
      f.Fail("source", "\'" + EchoToken(source) +
                           "\' is not bend, pressure, slide (CC 74) or release_velocity");
    const std::string p = f.String("param");
    static constexpr std::pair<const char*, ExpressionParam> kParams[] = {
        {"pitch", ExpressionParam::kPitch}, {"K", ExpressionParam::kStiffness},
        {"D", ExpressionParam::kDamping},   {"L0", ExpressionParam::kRestLength},
        {"force", ExpressionParam::kForce}, {"amount", ExpressionParam::kAmount},
        {"speed", ExpressionParam::kSpeed}, {"gain", ExpressionParam::kGain}};
    bool known = false;
    for (const auto& [name, param] : kParams)
      if (p == name) e.param = param, known = true;
    if (!known)
      f.Fail("param",
             "\'" + EchoToken(p) + "\' is not pitch, K, D, L0, force, amount, speed or gain");
    ReadExpressionTarget(f, e);
    ReadExpressionOut(f, e);
    def_.expressions.push_back(std::move(e));
  }

  // What an [[expression]]'s param names: links, a mic, or a [[note]] of the exciter's type.
  void ReadExpressionTarget(const TomlFields& f, ExpressionDef& e) {
    const bool onLinks = e.param == ExpressionParam::kStiffness ||
                         e.param == ExpressionParam::kDamping ||
                         e.param == ExpressionParam::kRestLength;
    if (onLinks) {
      const std::string group = f.String("links");
      for (size_t i = 0; i < def_.links.size(); ++i)
        if (def_.links[i].name == group) e.links.push_back(static_cast<int>(i));
      if (e.links.empty()) f.Fail("links", "no link is named \'" + EchoToken(group) + "\'");
    } else if (f.Has("links")) {
      f.Fail("links", "belongs to param = K, D or L0");
    }
    if (e.param == ExpressionParam::kGain) {
      if (def_.listens.empty()) f.Fail("param", "gain needs a [[listen]]");
      if (f.Has("mic"))
        e.mic = static_cast<int>(
            f.Integer("mic", 0, 0, static_cast<long long>(def_.listens.size()) - 1));
    } else if (f.Has("mic")) {
      f.Fail("mic", "belongs to param = gain");
    }
    const auto needs = [&](ExciterKind kind, const char* type) {
      for (const NoteBinding& b : def_.notes)
        if (b.type == kind) return;
      f.Fail("param", std::string("no [[note]] has type = \"") + type + "\"");
    };
    if (e.param == ExpressionParam::kForce) needs(ExciterKind::kForce, "force");
    if (e.param == ExpressionParam::kAmount) needs(ExciterKind::kPluck, "pluck");
    if (e.param == ExpressionParam::kSpeed) needs(ExciterKind::kStrike, "strike");
  }

  void ReadExpressionOut(const TomlFields& f, ExpressionDef& e) {
    const std::string curve = f.String("curve", "linear");
    if (curve != "linear" && curve != "exp")
      f.Fail("curve", "\'" + EchoToken(curve) + "\' is not linear or exp");
    e.exponential = curve == "exp";
    if (!f.Has("out")) {
      if (e.param != ExpressionParam::kPitch || e.source != ExpressionSource::kBend)
        f.Fail("out", "must be [min, max] (only a bend on pitch may leave it: its bend range)");
      if (e.exponential) f.Fail("curve", "a bend on pitch without out is linear in semitones");
      e.followsBendRange = true;
      return;
    }
    const std::vector<double> out = f.Numbers("out");
    if (out.size() != 2) f.Fail("out", "must be [min, max]");
    e.outMin = out[0], e.outMax = out[1];
    if (e.exponential && !(e.outMin * e.outMax > 0))
      f.Fail("out", "curve = \"exp\" needs min and max of one sign, neither 0");
    if (e.param == ExpressionParam::kPitch &&
        (std::abs(e.outMin) > kMaxBendRange || std::abs(e.outMax) > kMaxBendRange))
      f.Fail("out", "pitch is in semitones, within -96..96");
    if (e.param == ExpressionParam::kSpeed) {  // per second, as [[note]] speed; per tick here
      e.outMin /= def_.clock.hz;
      e.outMax /= def_.clock.hz;
    }
  }

  // [mpe] (docs/mpe.md): a zone as RPN 6 would set it, and the member channels' bend range.
  void ReadMpe() {
    const toml::table* m = Sub("mpe");
    if (!m) return;
    TomlFields f(*m, file_, "mpe");
    f.Only({"zone", "members", "bend_range"});
    if (def_.polyphony == 0)
      f.Fail(f.Has("zone") ? "zone" : "members", "[mpe] needs [scene] polyphony");
    if (f.Has("zone")) {
      const std::string zone = f.String("zone");
      if (zone != "lower" && zone != "upper")
        f.Fail("zone", "\'" + EchoToken(zone) + "\' is not lower or upper");
      def_.mpe.zone = true;
      def_.mpe.upper = zone == "upper";
    } else if (f.Has("members")) {
      f.Fail("members", "needs zone = \"lower\" or \"upper\"");
    }
    def_.mpe.members = static_cast<int>(f.Integer("members", 15, 1, 15));
    def_.mpe.bendRange = f.Number("bend_range", 48.0, 0.0, kMaxBendRange);
  }

  void ReadCc(const TomlFields& f) {
    f.Only({"cc", "param", "links", "voice", "out"});
    CcBinding b;
    b.line = f.Line();
    const toml::node* ccNode = f.Node("cc");
    if (ccNode && ccNode->is_string()) {
      const std::string which = f.String("cc");
      if (which == "bend")
        b.cc = kPitchBendCc;
      else if (which == "aftertouch")
        b.cc = kAftertouchCc;
      else
        f.Fail("cc", "\'" + EchoToken(which) + "\' is not a CC number, \"bend\" or \"aftertouch\"");
    } else {
      b.cc = static_cast<int>(f.Integer("cc", 1, 0, 127));
    }
    const std::string p = f.String("param");
    if (p == "K")
      b.param = CcParam::kStiffness;
    else if (p == "D")
      b.param = CcParam::kDamping;
    else if (p == "L0")
      b.param = CcParam::kRestLength;
    else if (p == "tonic")
      b.param = CcParam::kTonic;
    else
      f.Fail("param", "\'" + EchoToken(p) + "\' is not K, D, L0 or tonic");
    const std::vector<double> out = f.Numbers("out");
    if (out.size() != 2) f.Fail("out", "must be [min, max]");
    b.outMin = out[0], b.outMax = out[1];
    if (b.param == CcParam::kTonic) {
      b.voice = VoiceIndex(f, "voice");
      if (def_.voices[b.voice].kind != VoiceKind::kScale) f.Fail("voice", "must be a scale voice");
    } else {
      const std::string group = f.String("links");
      for (size_t i = 0; i < def_.links.size(); ++i)
        if (def_.links[i].name == group) b.links.push_back(static_cast<int>(i));
      if (b.links.empty()) f.Fail("links", "no link is named '" + group + "'");
    }
    def_.ccs.push_back(std::move(b));
  }

  void ReadGesture(const TomlFields& f) {
    f.Only({"at", "type", "mass", "to", "duration", "axis", "value", "cc", "note", "velocity"});
    GestureDef g;
    g.line = f.Line();
    const double at = f.Number("at", 0.0, 0.0, 1e6);
    g.tick = static_cast<std::int64_t>(std::llround(at * def_.clock.hz));
    const std::string type = f.String("type");
    if (type == "grab") {
      g.kind = GestureDef::Kind::kGrab;
      g.mass = masses_.ResolveOne(f, "mass");
      g.to = Vector(f, "to", def_.dims);
      g.durationTicks = std::max<std::int64_t>(
          1, std::llround(f.Number("duration", 0.1, 0.0, 1e6) * def_.clock.hz));
    } else if (type == "force") {
      g.kind = GestureDef::Kind::kForce;
      g.mass = masses_.ResolveOne(f, "mass");
      g.axis = Axis(f, "axis", def_.dims, 0);
      g.value = f.Number("value");
    } else if (type == "cc") {
      g.kind = GestureDef::Kind::kControlChange;
      g.number = static_cast<int>(f.Integer("cc", 1, 0, 127));
      g.value = f.Number("value", 0, 0, 127);
    } else if (type == "note") {
      g.kind = GestureDef::Kind::kNote;
      g.number = static_cast<int>(f.Integer("note", 60, 0, 127));
      g.value = f.Number("velocity", 100, 0, 127);
    } else {
      f.Fail("type", "\'" + EchoToken(type) + "\' is not grab, force, cc or note");
    }
    def_.gestures.push_back(std::move(g));
  }

  const toml::table& root_;
  std::string file_;
  double sampleRate_;
  SceneDef def_;
  MassTable masses_;
  std::string scriptPath_;
  std::string mdlPath_;
  int mdlLine_ = 0;
  int polyphonyLine_ = 0;
  int scriptLine_ = 0;
  long long linkedByName_ = 0;  // links made by [[link]] tables that name several masses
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
