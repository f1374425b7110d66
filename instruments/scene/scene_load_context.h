// What the readers of a TOML scene file share (internal to instruments/scene/): the file, the
// SceneDef they fill, the masses read so far, and the field helpers. The loader
// (scene_loader.cpp) reads [scene] and [model], then hands the context to the readers in
// the order of docs/scenes.md: the structure (scene_structure.cpp), the bindings
// (scene_bindings.cpp), the expressions (scene_expression.cpp) and the OSC stream
// (scene_osc.cpp). Everything here runs at load, on the control thread, and throws
// ScriptError naming the file, line and field.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "engine/model.h"
#include "instruments/scene/scene.h"
#include "instruments/scene/toml_fields.h"

namespace msd::scene_load {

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
  void Check(const TomlFields& f, const char* key, const MassDef& m) const;
  Model<double>& Mirror() const;
  void Add(const TomlFields& f, const char* key, const MassDef& m);
  double Mass(int id) const;
  // The creation numbers that f[key] names (a number, a name, or an array of them).
  std::vector<int> Resolve(const TomlFields& f, const std::string& key) const;
  int ResolveOne(const TomlFields& f, const std::string& key) const;
};

// An axis: "x", "y", "z" or a number from 1 (as msd's DIM); fallback when absent.
int Axis(const TomlFields& f, const std::string& key, int dims, int fallback);
// A vector of at most dims values, padded with 0.
std::vector<double> Vector(const TomlFields& f, const std::string& key, int dims);
// path relative to the scene file's folder (absolute and empty paths as they are).
std::string Relative(const std::string& sceneFile, const std::string& path);

// Calls fn(fields, table) for each table of the array of tables root[key] ([[key]]).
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

// A file a [model] field names, and the line that names it.
struct NamedFile {
  std::string path;  // relative to the scene's folder already; empty: none
  int line = 0;
};

struct LoadContext {
  LoadContext(const toml::table& r, std::string f, double rate)
      : root(r), file(std::move(f)), sampleRate(rate) {}

  const toml::table& root;
  const std::string file;
  const double sampleRate;
  SceneDef def;
  MassTable masses;
  NamedFile mdl, script;  // [model] mdl and script
  int polyphonyLine = 0;  // of [scene] polyphony

  // The table root[key] ([key]), or null when absent.
  const toml::table* Sub(const char* key) const;
  // Refuses, naming key, a scene that would pass the limits of engine/defs.h with `masses`
  // more masses and `links` more links.
  void CheckRoom(const TomlFields& f, const char* key, long long masses, long long links) const;
  std::string FuzzBoundExcess(long long masses, long long links, long long copies) const;
};

// The readers, called in this order by the loader.
void ReadStructure(LoadContext& c);  // [[mass]], [[generate]], [[link]], mdl, script, [walls]
void ReadBindings(LoadContext& c);  // [[voice]], [[map]], [[note]], [[cc]], [[listen]], [[gesture]]
void ReadExpressions(LoadContext& c);  // [[expression]], [mpe]
void ReadOsc(LoadContext& c);          // [osc] or [[osc]]

}  // namespace msd::scene_load
