// A scene file's structure (docs/scenes.md): [[mass]], [[generate]], [[link]], the [model]'s
// mdl and script, and [walls], read into the SceneDef in that order. Units convert to model
// units here, once (scene_load_context.h says what the readers share).
#include <cstdint>
#include <limits>
#include <memory>
#include <string_view>
#include <utility>

#include "engine/huge_pages.h"
#include "engine/limits.h"
#include "engine/msd_program.h"
#include "engine/tuning.h"
#include "instruments/scene/generators.h"
#include "instruments/scene/mdl_scene.h"
#include "instruments/scene/mesh_generators.h"
#include "instruments/scene/scene_load_context.h"

namespace msd::scene_load {

namespace {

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

class StructureReader {
 public:
  explicit StructureReader(LoadContext& c) : c_(c) {}

  void Read() {
    ForEachTable(c_.root, file_, "mass",
                 [&](const TomlFields& f, const toml::table&) { ReadMass(f); });
    ForEachTable(c_.root, file_, "generate",
                 [&](const TomlFields& f, const toml::table& t) { ReadGenerator(f, t); });
    ForEachTable(c_.root, file_, "link",
                 [&](const TomlFields& f, const toml::table& t) { ReadLink(f, t); });
    ReadMdl();
    ReadScript();
    ReadWalls();
  }

 private:
  int AddMass(const TomlFields& f, const char* key, MassDef m) {
    c_.CheckRoom(f, key, 1, 0);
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

  // [[generate]] type = "chain" or "grid" (instruments/scene/generators.h); flocks and meshes
  // have readers of their own.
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
    ReadGeneratorLayout(f, g);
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
    AddGenerated(f, g);
  }

  // Where a generator puts its masses: a line, a random box or a grid, and which are fixed.
  void ReadGeneratorLayout(const TomlFields& f, GeneratorDef& g) const {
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
  }

  // Each factor is bounded above; their product (and the links it makes) is checked here,
  // before Generate allocates anything.
  void AddGenerated(const TomlFields& f, const GeneratorDef& g) {
    const long long made = g.type == GeneratorDef::Type::kGrid
                               ? static_cast<long long>(g.rows) * g.cols
                               : static_cast<long long>(g.count);
    c_.CheckRoom(f, g.type == GeneratorDef::Type::kGrid ? "rows" : "count", made,
                 GeneratedLinks(g));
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
    c_.CheckRoom(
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
    ctx.checkRoom = [&](const char* key, long long m, long long l) { c_.CheckRoom(f, key, m, l); };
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
    c_.CheckRoom(f, "mass1", 0, pairs * static_cast<long long>(axes));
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
    if (c_.mdl.path.empty()) return;
    const std::string where = file_ + ":" + std::to_string(c_.mdl.line) + ": model.mdl: ";
    if (def_.dims != 1)
      throw ScriptError(where + "a .mdl model is 1-D but the scene is " +
                        std::to_string(def_.dims) + "-D");
    mdl::MdlModel model;
    try {
      model = mdl::LoadMdlFile(c_.mdl.path);
    } catch (const mdl::MdlError& e) {
      throw ScriptError(e.what());  // names the .mdl's own line
    }
    const long long masses = static_cast<long long>(def_.masses.size() + model.masses.size() * 2);
    const long long links =
        static_cast<long long>(def_.links.size() + model.links.size() + model.masses.size());
    if (masses > kMaxMasses || links > kMaxLinks || !c_.FuzzBoundExcess(masses, links, 1).empty() ||
        SceneBytesEstimate(masses, links, 1, def_.integrator) > kMaxSceneBytes)
      throw ScriptError(where + "'" + c_.mdl.path + "' passes the scene limits (docs/scenes.md)");
    AppendMdlModel(model, def_);
  }

  void ReadScript() {
    if (c_.script.path.empty()) return;
    MsdScript script = LoadMsdScript(c_.script.path);
    if (script.dims != def_.dims)
      throw ScriptError(file_ + ":" + std::to_string(c_.script.line) + ": model.script: '" +
                        c_.script.path + "' is " + std::to_string(script.dims) +
                        "-D but the scene is " + std::to_string(def_.dims) + "-D");
    // The script's masses come after the scene's own; the mirror takes them for references.
    ApplyAtLoad(masses_.Mirror(), script);
    // The mirror holds the scene's masses and the script's masses and links.
    const Model<double>& all = masses_.Mirror();
    if (const std::string e = c_.FuzzBoundExcess(
            all.MassCount(), all.LinkCount() + static_cast<long long>(def_.links.size()), 1);
        !e.empty())
      throw ScriptError(file_ + ":" + std::to_string(c_.script.line) + ": model.script: " + e);
    def_.script = std::move(script);
  }

  void ReadWalls() {
    const toml::table* w = c_.Sub("walls");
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

  LoadContext& c_;
  const std::string& file_ = c_.file;
  SceneDef& def_ = c_.def;
  MassTable& masses_ = c_.masses;
  long long linkedByName_ = 0;  // links made by [[link]] tables that name several masses
};

}  // namespace

void ReadStructure(LoadContext& c) {
  StructureReader(c).Read();
}

}  // namespace msd::scene_load
