// Meshes from outside (annex .2): `[[generate]] type = "delaunay"`, masses at given or seeded
// random points (in a box or a polygon) linked along their Delaunay triangulation (CGAL,
// instruments/scene/delaunay.h), and `type = "mesh"`, the vertices and edges of an .obj or .off
// file (fileformats/mesh_file.h). docs/scenes.md has the keys.
#pragma once

#include <toml++/toml.h>

#include <functional>
#include <string>

#include "instruments/scene/generators.h"
#include "instruments/scene/toml_fields.h"

namespace msd {

// What the scene loader lends these generators: the scene's space and clock, its checks on
// room (CheckRoom: refuses, naming the key, more masses or links than the limits), and its
// reading of a `link` table (the link keys, Hz and seconds at `mass`).
struct MeshGeneratorContext {
  int dims = 2;
  double tickRate = 200;
  std::string sceneFile;
  int firstId = 0;  // the creation number of the first mass made
  std::function<void(const char* key, long long masses, long long links)> checkRoom;
  std::function<void(const TomlFields& link, LinkDef& def, double mass)> readLink;
};

bool IsMeshGenerator(const std::string& type);  // "delaunay" or "mesh"

// Reads the table `f` (a [[generate]] of one of those types) and makes its masses and links.
GeneratedStructure GenerateMesh(const TomlFields& f, const toml::table& t,
                                const MeshGeneratorContext& ctx);

// The most points one Delaunay generator triangulates (docs/scenes.md, "Limits"), and the most
// tetrahedra its 3-D triangulation may hold: CGAL's memory for either stays under 1 GiB.
inline constexpr long long kMaxDelaunayPoints = 1LL << 20;
inline constexpr long long kMaxDelaunayCells = 1LL << 22;

}  // namespace msd
