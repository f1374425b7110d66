// `[[generate]] type = "delaunay"` and `type = "mesh"` in scene files (docs/scenes.md):
// counts from Euler's formula, determinism by seed, containment in a polygon (checked by an
// independent test), Hz converted as for every link (engine/tuning.h), the modes of an
// imported tetrahedron against their closed form, and one error line for each bad table.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>
#include <unistd.h>

#include "engine/analysis/modal.h"
#include "engine/tuning.h"
#include "instruments/scene/scene.h"
#include "instruments/scene/scene_model.h"
#include "tests/instruments/instrument_render.h"

namespace msd::test {
namespace {

namespace fs = std::filesystem;

// Scenes "written" beside the bundled meshes, so that file = "meshes/..." resolves.
SceneDef Load(const std::string& text) {
  return LoadSceneText(text, SourcePath("presets/examples/scene.toml"));
}

std::string Error(const std::string& text, const std::string& path = "") {
  try {
    if (path.empty())
      Load(text);
    else
      LoadSceneText(text, path);
  } catch (const std::exception& e) {
    return e.what();
  }
  return "(accepted)";
}

const char* const kBox = R"(
[model]
dims = 2
tick_rate = 1000
[[generate]]
type = "delaunay"
name = "m"
count = 60
box_min = [-1, -1]
box_max = [1, 1]
seed = SEED
fixed_hull = true
link = { stiffness = 0.1, damping = 0.001 }
)";

std::string WithSeed(int seed) {
  std::string s = kBox;
  s.replace(s.find("SEED"), 4, std::to_string(seed));
  return s;
}

TEST(DelaunayScene, RandomBoxHasEulersLinkCountAndItsHullFixed) {
  const SceneDef d = Load(WithSeed(3));
  ASSERT_EQ(d.masses.size(), 60u);
  const long long h =
      std::count_if(d.masses.begin(), d.masses.end(), [](const MassDef& m) { return !m.mobile; });
  EXPECT_GE(h, 3);
  EXPECT_EQ(static_cast<long long>(d.links.size()), 3 * 60 - 3 - h);
  for (const MassDef& m : d.masses)
    for (double x : m.position) EXPECT_TRUE(x >= -1 && x < 1);
  for (const LinkDef& l : d.links) {
    EXPECT_EQ(l.stiffness, 0.1);
    EXPECT_LT(l.mass1, l.mass2);
  }
}

TEST(DelaunayScene, TheSeedFixesThePoints) {
  const SceneDef a = Load(WithSeed(3)), b = Load(WithSeed(3)), c = Load(WithSeed(4));
  int same = 0;
  for (std::size_t i = 0; i < a.masses.size(); ++i) {
    EXPECT_EQ(a.masses[i].position, b.masses[i].position);
    same += a.masses[i].position == c.masses[i].position;
  }
  EXPECT_EQ(same, 0);
  ASSERT_EQ(a.links.size(), b.links.size());
  for (std::size_t i = 0; i < a.links.size(); ++i)
    EXPECT_TRUE(a.links[i].mass1 == b.links[i].mass1 && a.links[i].mass2 == b.links[i].mass2);
}

TEST(DelaunayScene, RandomPointsStayInAConcavePolygon) {
  // An L: the union of [0,2]x[0,1] and [0,1]x[1,2], checked as that union, not by the
  // generator's crossing test.
  const SceneDef d = Load(R"(
[model]
dims = 3
[[generate]]
type = "delaunay"
count = 500
polygon = [[0, 0], [2, 0], [2, 1], [1, 1], [1, 2], [0, 2]]
seed = 9
link = { stiffness = 0.1 }
)");
  ASSERT_EQ(d.masses.size(), 500u);
  int upper = 0;
  for (const MassDef& m : d.masses) {
    const double x = m.position[0], y = m.position[1];
    const bool in =
        (x >= 0 && x <= 2 && y >= 0 && y <= 1) || (x >= 0 && x <= 1 && y >= 1 && y <= 2);
    EXPECT_TRUE(in) << x << ", " << y;
    EXPECT_EQ(m.position[2], 0.0);  // a 2-D triangulation in the x-y plane
    upper += y > 1;
  }
  // A third of the L's area is above y = 1: the points are spread over all of it.
  EXPECT_NEAR(upper / 500.0, 1.0 / 3.0, 0.06);
}

TEST(DelaunayScene, GivenPointsAndHzTuning) {
  const SceneDef d = Load(R"(
[model]
dims = 2
tick_rate = 2000
[[generate]]
type = "delaunay"
mass = 2
points = [[0, 0], [1, 0], [0, 1], [1, 1.1]]
link = { frequency_hz = 50, decay_s = 0.5 }
)");
  ASSERT_EQ(d.masses.size(), 4u);
  EXPECT_EQ(d.masses[3].position, (Coordinates{1, 1.1}));
  // 4 points, all on the hull: 2n - 3 = 5 links; the Delaunay diagonal of this quad is 1-2
  // (the circle through 0, 1, 2 has centre (0.5, 0.5) and holds (1, 1.1) outside it).
  ASSERT_EQ(d.links.size(), 5u);
  EXPECT_TRUE(std::any_of(d.links.begin(), d.links.end(),
                          [](const LinkDef& l) { return l.mass1 == 1 && l.mass2 == 2; }));
  EXPECT_DOUBLE_EQ(d.links[0].stiffness, tuning::StiffnessForFrequency(50, 2, 2000));
  EXPECT_DOUBLE_EQ(d.links[0].damping, tuning::DampingForDecayTime(0.5, 2, 2000));
}

TEST(DelaunayScene, ThreeDimensionalTriangulation) {
  const SceneDef d = Load(R"(
[model]
dims = 3
[[generate]]
type = "delaunay"
triangulation = "3d"
points = [[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1], [0.2, 0.2, 0.2]]
link = { stiffness = 0.1 }
)");
  EXPECT_EQ(d.masses.size(), 5u);
  EXPECT_EQ(d.links.size(), 10u);  // 4 tetrahedra around the inner point: every pair
}

TEST(DelaunayScene, ThePresetsHeadHasEulersCount) {
  // 24 rim points in convex position around the 110 inner ones: h = 24, n = 134, so
  // 3n - 3 - h = 375 links, and the rim (fixed_hull) is exactly the 24 given points.
  const SceneDef d = LoadPresetDef("delaunay");
  int rim = 0, head = 0;
  for (std::size_t i = 0; i < d.masses.size(); ++i) {
    if (d.masses[i].name != "head") continue;
    ++head;
    rim += !d.masses[i].mobile;
    EXPECT_EQ(!d.masses[i].mobile, i < 24) << "mass " << i;
  }
  EXPECT_EQ(head, 134);
  EXPECT_EQ(rim, 24);
  EXPECT_EQ(d.links.size(), 375u);
}

TEST(MeshScene, BundledSolidsGiveTheirMassesAndEdges) {
  const SceneDef cube = Load(R"(
[model]
dims = 3
[[generate]]
type = "mesh"
file = "meshes/cube.obj"
scale = 2
origin = [10, 0, 0]
fixed = [0]
link = { stiffness = 0.1 }
)");
  ASSERT_EQ(cube.masses.size(), 8u);
  EXPECT_EQ(cube.links.size(), 12u);
  EXPECT_EQ(cube.masses[7].position, (Coordinates{12, 2, 2}));
  EXPECT_FALSE(cube.masses[0].mobile);
  EXPECT_TRUE(cube.masses[1].mobile);
  const SceneDef ico = Load(R"(
[model]
dims = 3
[[generate]]
type = "mesh"
file = "meshes/icosahedron.off"
link = { stiffness = 0.1 }
)");
  EXPECT_EQ(ico.masses.size(), 12u);
  EXPECT_EQ(ico.links.size(), 30u);
}

TEST(MeshScene, TheIcosahedronExampleSounds) {
  const SceneDef d = LoadSceneFile(SourcePath("presets/examples/icosahedron.toml"), kRate);
  EXPECT_EQ(d.links.size(), 30u);
  RenderSpec spec;
  spec.seconds = 0.5;
  const std::vector<float> out = RenderMono(d, spec);
  float peak = 0;
  for (float x : out) {
    ASSERT_TRUE(std::isfinite(x));
    peak = std::max(peak, std::abs(x));
  }
  EXPECT_GT(peak, 0.01f);  // the strike at 0.05 s is heard
  EXPECT_LT(peak, 1.0f);
}

// A scratch folder for mesh files of one test.
struct Scratch {
  fs::path dir = fs::temp_directory_path() / ("msd_mesh_" + std::to_string(::getpid()));
  Scratch() { fs::create_directories(dir); }
  ~Scratch() { fs::remove_all(dir); }
  std::string Write(const std::string& name, const std::string& text) const {
    std::ofstream(dir / name) << text;
    return (dir / "scene.toml").string();
  }
};

TEST(MeshScene, TetrahedronModesMatchTheirClosedForm) {
  // A regular tetrahedron of unit masses and links K at rest, free: 6 rigid modes at 0, then
  // ω² = K (twice: the E pair), 2K (three times: T2) and 4K (the breathing mode, where every
  // link stretches by ε a for a radial ε R, a² = 8R²/3: ω² = 6 K a² / (4 R²) = 4K). The trace,
  // 2K per link, checks the sum: 2 + 6 + 4 = 12 = 6 × 2.
  Scratch s;
  const double r = std::sqrt(1.0 / 3.0);
  const std::string scene =
      s.Write("tetra.off",
              "OFF\n4 4 6\n" + std::to_string(r) + " " + std::to_string(r) + " " +
                  std::to_string(r) + "\n" + std::to_string(r) + " -" + std::to_string(r) + " -" +
                  std::to_string(r) + "\n-" + std::to_string(r) + " " + std::to_string(r) + " -" +
                  std::to_string(r) + "\n-" + std::to_string(r) + " -" + std::to_string(r) + " " +
                  std::to_string(r) + "\n3 0 1 2\n3 0 3 1\n3 0 2 3\n3 1 3 2\n");
  const SceneDef d = LoadSceneText(R"(
[model]
dims = 3
[[generate]]
type = "mesh"
file = "tetra.off"
link = { stiffness = 0.01 }
)",
                                   scene);
  ASSERT_EQ(d.masses.size(), 4u);
  ASSERT_EQ(d.links.size(), 6u);
  const Model<double> model = BuildSceneModel<double>(d, IntegratorKind::kMsd, 1);
  const analysis::Modes modes = analysis::LinearisedModes(model);
  ASSERT_EQ(modes.omega2.size(), 12);
  const double expect[12] = {0, 0, 0, 0, 0, 0, 0.01, 0.01, 0.02, 0.02, 0.02, 0.04};
  for (int k = 0; k < 12; ++k) EXPECT_NEAR(modes.omega2[k], expect[k], 1e-6) << "mode " << k;
}

TEST(MeshScene, TwoDimensionalMeshesNeedZAtZero) {
  Scratch s;
  const std::string flat = "v 0 0\nv 1 0\nv 1 1 0\nv 0 1\nf 1 2 3 4\n";
  const std::string scene = s.Write("sq.obj", flat);
  const char* text = R"(
[model]
dims = 2
[[generate]]
type = "mesh"
file = "sq.obj"
link = { stiffness = 0.1 }
)";
  const SceneDef d = LoadSceneText(text, scene);
  EXPECT_EQ(d.masses.size(), 4u);
  EXPECT_EQ(d.links.size(), 4u);
  s.Write("sq.obj", "v 0 0\nv 1 0\nv 1 1 0.5\nf 1 2 3\n");
  const std::string e = Error(text, scene);
  EXPECT_NE(e.find("generate[0].file: "), std::string::npos) << e;
  EXPECT_NE(e.find("vertex 2: z is not 0"), std::string::npos) << e;
}

TEST(MeshScene, ABadFileIsOneLineNamingBothFiles) {
  Scratch s;
  const std::string scene = s.Write("bad.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n");
  const std::string e =
      Error("[model]\ndims = 3\n[[generate]]\ntype = \"mesh\"\nfile = \"bad.off\"\n", scene);
  EXPECT_NE(e.find("scene.toml:5: generate[0].file: "), std::string::npos) << e;
  EXPECT_NE(e.find("bad.off:6: face 0.index 2: 7 is not a vertex"), std::string::npos) << e;
  EXPECT_EQ(e.find('\n'), std::string::npos) << e;
}

struct BadTable {
  const char* name;
  const char* table;   // after [model] dims = 2 and [[generate]]
  const char* expect;  // field and message
};

const BadTable kBadTables[] = {
    {"UnknownKey", "type = \"delaunay\"\ncount = 5\nrows = 3\n", "generate[0].rows: unknown field"},
    {"TooFewPoints", "type = \"delaunay\"\ncount = 2\n", "generate[0].count: a 2d triangulation"},
    {"CountPastTheLimit", "type = \"delaunay\"\ncount = 1048577\n", "generate[0].count: "},
    {"SamePoints", "type = \"delaunay\"\npoints = [[0, 0], [1, 0], [0, 0]]\n",
     "generate[0].points: points 0 and 2 are at the same place"},
    {"ThinPolygon", "type = \"delaunay\"\ncount = 10\npolygon = [[0, 0], [1, 1], [0.999999, 1]]\n",
     "generate[0].polygon: keeps too few random points"},
    {"PolygonIn3D", "type = \"delaunay\"\ncount = 10\ntriangulation = \"3d\"\n",
     "generate[0].triangulation: a 3d triangulation needs dims >= 3"},
    {"NanPoint", "type = \"delaunay\"\npoints = [[0, 0], [1, 0], [0, nan]]\n",
     "generate[0].points: point 2: is not finite"},
    {"PointTooWide", "type = \"delaunay\"\npoints = [[0, 0, 1], [1, 0], [0, 1]]\n",
     "generate[0].points: point 0: has 3 values; at most 2"},
    {"MissingFile", "type = \"mesh\"\nfile = \"none.obj\"\n", "generate[0].file: "},
    {"NotAMesh", "type = \"mesh\"\nfile = \"mass13.msd\"\n",
     "generate[0].file: /"},  // "...mass13.msd:0: file: not an .off or .obj file"
    {"FixedOutOfRange", "type = \"mesh\"\nfile = \"meshes/cube.obj\"\nfixed = [8]\n",
     "generate[0].fixed: each must be a vertex number from 0 to 7"},
};

class BadMeshTable : public ::testing::TestWithParam<BadTable> {};

TEST_P(BadMeshTable, GivesOneLine) {
  const std::string e = Error(std::string("[model]\ndims = 2\n[[generate]]\n") + GetParam().table);
  EXPECT_NE(e.find(GetParam().expect), std::string::npos) << e;
  EXPECT_NE(e.find("scene.toml:"), std::string::npos) << e;
  EXPECT_EQ(e.find('\n'), std::string::npos) << e;
}

INSTANTIATE_TEST_SUITE_P(Tables, BadMeshTable, ::testing::ValuesIn(kBadTables),
                         [](const auto& info) { return std::string(info.param.name); });

}  // namespace
}  // namespace msd::test
