// libFuzzer harness: the mesh files of `[[generate]] type = "mesh"` (fileformats/mesh_file.h).
// The input is the text of a mesh file. It is read by both readers, .off and .obj; each that
// accepts it must give edges that are sorted, distinct and within its vertices. Then it is
// loaded as a file of a scene (dims = 3, audio rate, heard at vertex 0) and played for a few
// hundred samples, so that a mesh that loads is also run.
#include <cstddef>
#include <cstdint>
#include <string>

#include "fileformats/mesh_file.h"
#include "fuzz_util.h"

namespace {

void CheckMesh(const msd::meshfile::Mesh& m) {
  const long long n = static_cast<long long>(m.vertices.size());
  for (std::size_t i = 0; i < m.edges.size(); ++i) {
    const auto [a, b] = m.edges[i];
    if (!(0 <= a && a < b && b < n)) msd::fuzz::Bug("an edge outside its vertices");
    if (i > 0 && !(m.edges[i - 1] < m.edges[i])) msd::fuzz::Bug("edges not sorted and distinct");
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace msd;
  if (size > 64 * 1024) return 0;
  const std::string text(reinterpret_cast<const char*>(data), size);
  for (const char* ext : {"off", "obj"}) {
    try {
      const meshfile::Mesh m = ext[1] == 'f' ? meshfile::ParseOff(text, "mesh.off")
                                             : meshfile::ParseObj(text, "mesh.obj");
      CheckMesh(m);
    } catch (const meshfile::MeshError&) {
      continue;
    }
    fuzz::WriteScratch(std::string("mesh.") + ext, text);
    SceneDef def;
    try {
      def = LoadSceneText(std::string("[model]\ndims = 3\ntick_rate = \"audio\"\n"
                                      "[[generate]]\ntype = \"mesh\"\nfile = \"mesh.") +
                              ext +
                              "\"\nfixed = [0]\nlink = { frequency_hz = 300, decay_s = 0.2 }\n"
                              "[[listen]]\nmass = 0\naxis = \"x\"\nwhat = \"force\"\n",
                          (fuzz::ScratchDir() / "scene.toml").string());
    } catch (const std::exception&) {
      continue;  // the scene's own checks (positions past the guard, room)
    }
    fuzz::RunScene(std::move(def), 512);
  }
  return 0;
}
