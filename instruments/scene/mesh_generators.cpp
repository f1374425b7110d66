#include "instruments/scene/mesh_generators.h"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "engine/defs.h"
#include "fileformats/mesh_file.h"
#include "instruments/scene/delaunay.h"
#include "instruments/scene/scene_load_context.h"
#include "instruments/scene/split_mix64.h"

namespace msd {

namespace {

// The scene's own reading of a vector (scene_load_context.h), `fallback` on every axis when absent.
std::vector<double> Vector(const TomlFields& f, const std::string& key, int dims, double fallback) {
  if (!f.Has(key)) return std::vector<double>(dims, fallback);
  return scene_load::Vector(f, key, dims);
}

// An array of points, each an array of at most `width` numbers (zeros after), or of exactly
// `width` when `exact`.
std::vector<std::vector<double>> Points(const TomlFields& f, const std::string& key, int width,
                                        bool exact) {
  std::vector<std::vector<double>> out;
  const toml::node* n = f.Node(key);
  if (!n) return out;
  const toml::array* a = n->as_array();
  if (!a) f.Fail(key, "must be an array of points ([[x, y], ...])");
  if (static_cast<long long>(a->size()) > kMaxDelaunayPoints)
    f.Fail(key, "has " + std::to_string(a->size()) + " points; at most " +
                    std::to_string(kMaxDelaunayPoints));
  for (std::size_t i = 0; i < a->size(); ++i) {
    const std::string what = "point " + std::to_string(i) + ": ";
    const toml::array* p = (*a)[i].as_array();
    if (!p) f.Fail(key, what + "must be an array of numbers");
    if (static_cast<int>(p->size()) > width || (exact && static_cast<int>(p->size()) != width))
      f.Fail(key, what + "has " + std::to_string(p->size()) + " values; " +
                      (exact ? "needs " : "at most ") + std::to_string(width));
    std::vector<double> v(width, 0.0);
    for (std::size_t j = 0; j < p->size(); ++j) {
      const auto d = (*p)[j].value<double>();
      if (!d || !(*p)[j].is_number()) f.Fail(key, what + "must be an array of numbers");
      if (!std::isfinite(*d)) f.Fail(key, what + "is not finite");
      v[j] = *d;
    }
    out.push_back(std::move(v));
  }
  return out;
}

// Even-odd rule: a horizontal ray from (x, y) crosses the polygon's sides an odd number of
// times when the point is inside.
bool InPolygon(const std::vector<std::vector<double>>& poly, double x, double y) {
  bool in = false;
  for (std::size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) {
    const double xi = poly[i][0], yi = poly[i][1], xj = poly[j][0], yj = poly[j][1];
    if ((yi > y) != (yj > y) && x < xi + (y - yi) * (xj - xi) / (yj - yi)) in = !in;
  }
  return in;
}

struct Common {
  std::string name;
  double mass = 1;
  bool hasLink = false;
  LinkDef link;
};

Common ReadCommon(const TomlFields& f, const toml::table& t, const MeshGeneratorContext& ctx) {
  Common c;
  c.name = f.Name("name", "");
  c.mass = f.Number("mass", 1.0);
  if (!(c.mass > 0) || !std::isfinite(c.mass)) f.Fail("mass", "must be > 0");
  if (const toml::node* ln = t.get("link")) {
    const toml::table* lt = ln->as_table();
    if (!lt) f.Fail("link", "must be a table");
    c.hasLink = true;
    ctx.readLink(TomlFields(*lt, f.File(), f.FieldName("link")), c.link, c.mass);
  }
  return c;
}

MassDef Mass(const Common& c, std::vector<double> position, bool mobile) {
  MassDef m;
  m.name = c.name;
  m.mass = c.mass;
  m.mobile = mobile;
  m.position.assign(position.begin(), position.end());
  return m;
}

void AddLinks(GeneratedStructure& out, const Common& c, const std::vector<std::array<int, 2>>& e,
              int firstId) {
  if (!c.hasLink) return;
  out.links.reserve(e.size());
  for (const auto& [a, b] : e) {
    LinkDef l = c.link;
    l.mass1 = firstId + a;
    l.mass2 = firstId + b;
    out.links.push_back(std::move(l));
  }
}

GeneratedStructure Delaunay(const TomlFields& f, const toml::table& t,
                            const MeshGeneratorContext& ctx) {
  f.Only({"type", "name", "mass", "points", "count", "box_min", "box_max", "polygon", "seed",
          "triangulation", "fixed_hull", "link"});
  const std::string tri = f.String("triangulation", "2d");
  if (tri != "2d" && tri != "3d") f.Fail("triangulation", "must be \"2d\" or \"3d\"");
  const int k = tri == "2d" ? 2 : 3;  // the axes triangulated: x, y (and z)
  if (ctx.dims < k)
    f.Fail("triangulation", "a " + tri + " triangulation needs dims >= " + std::to_string(k));
  const Common c = ReadCommon(f, t, ctx);
  std::vector<std::vector<double>> pts = Points(f, "points", ctx.dims, false);
  const long long count = f.Integer("count", 0, 0, kMaxDelaunayPoints);
  if (static_cast<long long>(pts.size()) + count > kMaxDelaunayPoints)
    f.Fail("count", "makes " + std::to_string(pts.size() + count) + " points; at most " +
                        std::to_string(kMaxDelaunayPoints));
  if (pts.size() + count < static_cast<std::size_t>(k) + 1)
    f.Fail(f.Has("points") ? "points" : "count",
           "a " + tri + " triangulation needs at least " + std::to_string(k + 1) + " points");
  const long long n = static_cast<long long>(pts.size()) + count;
  ctx.checkRoom(f.Has("count") ? "count" : "points", n, c.hasLink ? (k == 2 ? 3 * n : 0) : 0);

  // Random points: uniform in the box, or in the polygon's bounding box until inside it.
  SplitMix64 rng{static_cast<std::uint64_t>(f.Integer("seed", 1, 0, INT64_MAX))};
  const std::vector<double> lo = Vector(f, "box_min", ctx.dims, 0.0);
  const std::vector<double> hi = Vector(f, "box_max", ctx.dims, 1.0);
  for (int a = 0; a < ctx.dims; ++a)
    if (!(hi[a] >= lo[a]))  // H22: it was accepted, the points drawn in the reversed box
      f.Fail("box_max", "must be at least box_min on every axis");
  const auto poly = Points(f, "polygon", 2, true);
  if (f.Has("polygon")) {
    if (k != 2) f.Fail("polygon", "needs triangulation = \"2d\"");
    if (f.Has("box_min") || f.Has("box_max")) f.Fail("polygon", "is instead of box_min/box_max");
    if (poly.size() < 3 || poly.size() > 1024)
      f.Fail("polygon", "needs 3 to 1024 corners, not " + std::to_string(poly.size()));
  }
  std::vector<double> plo = lo, phi = hi;  // where candidates are drawn
  if (!poly.empty())
    for (int a = 0; a < 2; ++a) {
      plo[a] = phi[a] = poly[0][a];
      for (const auto& p : poly) plo[a] = std::min(plo[a], p[a]), phi[a] = std::max(phi[a], p[a]);
    }
  // Rejection sampling is bounded: a polygon that keeps fewer than 1 in 16 of its bounding
  // box's candidates is refused, not looped on.
  long long tries = poly.empty() ? count : 16 * count + 1024;
  for (long long i = 0; i < count; ++i) {
    std::vector<double> p(lo);
    do {
      if (tries-- == 0)
        f.Fail("polygon", "keeps too few random points (fewer than 1 in 16 of its bounding box)");
      for (int a = 0; a < k; ++a) p[a] = plo[a] + (phi[a] - plo[a]) * rng.Uniform();
    } while (!poly.empty() && !InPolygon(poly, p[0], p[1]));
    pts.push_back(std::move(p));
  }

  std::vector<double> flat;
  flat.reserve(static_cast<std::size_t>(n) * k);
  for (const auto& p : pts) flat.insert(flat.end(), p.begin(), p.begin() + k);
  DelaunayEdges d;
  try {
    d = TriangulateDelaunay(flat, k, kMaxDelaunayCells);
  } catch (const DelaunayError& e) {
    f.Fail(f.Has("points") ? "points" : "count", e.what());
  }
  ctx.checkRoom("type", n, c.hasLink ? static_cast<long long>(d.edges.size()) : 0);
  const bool fixedHull = f.Bool("fixed_hull", false);
  GeneratedStructure out;
  out.masses.reserve(pts.size());
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const bool onHull = std::binary_search(d.hull.begin(), d.hull.end(), static_cast<int>(i));
    out.masses.push_back(Mass(c, std::move(pts[i]), !(fixedHull && onHull)));
  }
  AddLinks(out, c, d.edges, ctx.firstId);
  return out;
}

GeneratedStructure MeshFile(const TomlFields& f, const toml::table& t,
                            const MeshGeneratorContext& ctx) {
  f.Only({"type", "name", "mass", "file", "scale", "origin", "fixed", "link"});
  if (ctx.dims < 2) f.Fail("type", "a mesh needs dims >= 2");
  const Common c = ReadCommon(f, t, ctx);
  std::string path = f.String("file");
  if (path.empty()) f.Fail("file", "is empty");
  if (!std::filesystem::path(path).is_absolute())
    path = (std::filesystem::path(ctx.sceneFile).parent_path() / path).lexically_normal().string();
  const double scale = f.Number("scale", 1.0);
  if (!std::isfinite(scale) || scale == 0) f.Fail("scale", "must be finite and not 0");
  const std::vector<double> origin = Vector(f, "origin", ctx.dims, 0.0);
  meshfile::Limits limits;
  limits.maxVertices = kMaxMasses;
  limits.maxEdges = kMaxLinks;
  meshfile::Mesh mesh;
  try {
    mesh = meshfile::ReadMeshFile(path, limits);
  } catch (const meshfile::MeshError& e) {
    f.Fail("file", e.what());
  }
  const long long n = static_cast<long long>(mesh.vertices.size());
  if (n == 0) f.Fail("file", path + " has no vertices");
  ctx.checkRoom("file", n, c.hasLink ? static_cast<long long>(mesh.edges.size()) : 0);
  std::vector<bool> fixed(static_cast<std::size_t>(n), false);
  if (f.Has("fixed")) {
    const toml::array* a = f.Node("fixed")->as_array();
    if (!a) f.Fail("fixed", "must be an array of vertex numbers (from 0, in the file's order)");
    for (const toml::node& e : *a) {
      const auto v = e.value<long long>();
      if (!e.is_integer() || *v < 0 || *v >= n)
        f.Fail("fixed", "each must be a vertex number from 0 to " + std::to_string(n - 1));
      fixed[static_cast<std::size_t>(*v)] = true;
    }
  }
  GeneratedStructure out;
  out.file = path;
  out.masses.reserve(mesh.vertices.size());
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
    const auto& v = mesh.vertices[i];
    if (ctx.dims == 2 && v[2] != 0)
      f.Fail("file", path + ": vertex " + std::to_string(i) +
                         ": z is not 0, and the scene is 2-D (dims = 2)");
    std::vector<double> p(origin);
    for (int a = 0; a < 3 && a < ctx.dims; ++a) p[a] += scale * v[a];
    for (double x : p)
      if (!std::isfinite(x)) f.Fail("scale", "makes vertex " + std::to_string(i) + " infinite");
    out.masses.push_back(Mass(c, std::move(p), !fixed[i]));
  }
  AddLinks(out, c, mesh.edges, ctx.firstId);
  return out;
}

}  // namespace

bool IsMeshGenerator(const std::string& type) {
  return type == "delaunay" || type == "mesh";
}

GeneratedStructure GenerateMesh(const TomlFields& f, const toml::table& t,
                                const MeshGeneratorContext& ctx) {
  return f.String("type") == "delaunay" ? Delaunay(f, t, ctx) : MeshFile(f, t, ctx);
}

}  // namespace msd
