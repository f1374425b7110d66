// The helpers the scene file's readers share (scene_load_context.h).
#include "instruments/scene/scene_load_context.h"

#include <cstdint>
#include <filesystem>

#include "engine/limits.h"
#include "engine/msd_program.h"

namespace msd::scene_load {

namespace fs = std::filesystem;

void MassTable::Check(const TomlFields& f, const char* key, const MassDef& m) const {
  try {
    mirror->CheckMass(m);
  } catch (const std::invalid_argument& e) {
    f.Fail(key, e.what());
  }
}

Model<double>& MassTable::Mirror() const {
  if (mirrored < scene->size()) {
    mirror->Reserve(static_cast<int>(scene->size()), 0);
    for (; mirrored < scene->size(); ++mirrored) mirror->AddMass((*scene)[mirrored]);
  }
  return *mirror;
}

void MassTable::Add(const TomlFields& f, const char* key, const MassDef& m) {
  Check(f, key, m);
  Mirror().AddMass(m);
}

double MassTable::Mass(int id) const {
  return Mirror().Masses().Mass(Mirror().Directory().MassIndexOfId(id));
}

std::vector<int> MassTable::Resolve(const TomlFields& f, const std::string& key) const {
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

int MassTable::ResolveOne(const TomlFields& f, const std::string& key) const {
  auto all = Resolve(f, key);
  if (all.size() != 1)
    f.Fail(key, "names " + std::to_string(all.size()) + " masses; use a creation number");
  return all[0];
}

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

const toml::table* LoadContext::Sub(const char* key) const {
  const toml::node* n = root.get(key);
  if (!n) return nullptr;
  if (!n->is_table())
    throw ScriptError(file + ":" + std::to_string(n->source().begin.line) + ": " + key +
                      ": must be a table ([" + key + "])");
  return n->as_table();
}

void LoadContext::CheckRoom(const TomlFields& f, const char* key, long long masses,
                            long long links) const {
  const long long m = static_cast<long long>(def.masses.size()) + masses;
  const long long l = static_cast<long long>(def.links.size()) + links;
  if (m > kMaxMasses)
    f.Fail(key, "makes " + std::to_string(m) + " masses; at most " + std::to_string(kMaxMasses));
  if (l > kMaxLinks)
    f.Fail(key, "makes " + std::to_string(l) + " links; at most " + std::to_string(kMaxLinks));
  // [scene] polyphony: the scene and its copies, counted before anything is generated.
  const long long copies = def.polyphony > 0 ? def.polyphony + 1LL : 1;
  if (const std::string e = FuzzBoundExcess(m, l, copies); !e.empty()) f.Fail(key, e);
  if (SceneBytesEstimate(m, l, def.dims, def.integrator) * copies > kMaxSceneBytes)
    f.Fail(key, "needs more than 1 GiB for " + std::to_string(m) + " masses and " +
                    std::to_string(l) + " links in " + std::to_string(def.dims) + "-D" +
                    (copies > 1 ? " (the scene and its " + std::to_string(def.polyphony) +
                                      " copies of [scene] polyphony)"
                                : std::string()));
}

// The fuzz build's bound (engine/limits.h; no other build has it): "" when `masses` and
// `links` in all, in `copies` models, are within it; else why not, for a one-line error.
std::string LoadContext::FuzzBoundExcess(long long masses, long long links,
                                         long long copies) const {
  const long long work = (masses + links) * def.dims * def.substeps * copies;
  if (!kFuzzBuild || work <= kMaxFuzzSceneElements) return "";
  std::string times = " x " + std::to_string(def.dims) + " dims";
  if (def.substeps > 1) times += " x " + std::to_string(def.substeps) + " substeps";
  if (copies > 1) times += " x " + std::to_string(copies) + " models ([scene] polyphony)";
  return "makes " + std::to_string(masses) + " masses and " + std::to_string(links) + " links" +
         times + " = " + std::to_string(work) + "; the fuzz build takes at most " +
         std::to_string(kMaxFuzzSceneElements) + " (engine/limits.h)";
}

}  // namespace msd::scene_load
