// Polygon meshes from outside: the vertices and the edges of a Wavefront .obj or an .off
// (Object File Format) file, for `[[generate]] type = "mesh"` (docs/scenes.md). Small, strict
// parsers: every count and index in the file is checked against the limits given before it is
// used, nothing is allocated from a count, and an error is one line "FILE:LINE: FIELD: what".
#pragma once

#include <array>
#include <cstddef>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace msd::meshfile {

struct Limits {
  long long maxVertices = 1LL << 22;  // the scene's limits (engine/defs.h, kMaxMasses)
  long long maxEdges = 1LL << 22;     // kMaxLinks, after duplicates are merged
  long long maxCorners = 1LL << 24;   // face and line corners, before they are merged
  long long maxFileBytes = 256LL << 20;
};

struct Mesh {
  std::vector<std::array<double, 3>> vertices;
  std::vector<std::array<int, 2>> edges;  // each once, a < b, sorted
  int faces = 0;                          // faces (and .obj polylines) read
};

class MeshError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// By the extension: .off or .obj (case-insensitive).
Mesh ReadMeshFile(const std::string& path, const Limits& limits = {});
// `path` only names the file in errors.
Mesh ParseOff(std::string_view text, const std::string& path, const Limits& limits = {});
Mesh ParseObj(std::string_view text, const std::string& path, const Limits& limits = {});

}  // namespace msd::meshfile
