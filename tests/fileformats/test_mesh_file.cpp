// The .off and .obj readers (fileformats/mesh_file.h): exact vertex and edge counts of known
// solids (edges from Euler's V - E + F = 2 for a closed polyhedron), and one error line naming
// file, line and field for each kind of bad file.
#include <chrono>
#include <string>

#include <gtest/gtest.h>

#include "fileformats/mesh_file.h"
#include "tests/fileformats/test_util.h"

namespace msd::meshfile {
namespace {

const char* const kTetraOff =
    "OFF\n"
    "# a tetrahedron\n"
    "4 4 6\n"
    "0 0 0\n1 0 0\n0 1 0\n0 0 1\n"
    "3 0 1 2\n3 0 1 3\n3 0 2 3\n3 1 2 3 0.5 0.5 0.5\n";

TEST(MeshFile, TetrahedronOffHasFourVerticesAndSixEdges) {
  const Mesh m = ParseOff(kTetraOff, "t.off");
  ASSERT_EQ(m.vertices.size(), 4u);
  EXPECT_EQ(m.faces, 4);
  // V - E + F = 2: E = 4 + 4 - 2, every pair of the four vertices.
  const std::vector<std::array<int, 2>> all{{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}};
  EXPECT_EQ(m.edges, all);
  EXPECT_EQ(m.vertices[3], (std::array<double, 3>{0, 0, 1}));
}

TEST(MeshFile, CountsOnTheHeaderLineAreRead) {
  const Mesh m = ParseOff("OFF 3 1 3\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n", "t.off");
  EXPECT_EQ(m.vertices.size(), 3u);
  EXPECT_EQ(m.edges.size(), 3u);
}

TEST(MeshFile, BundledSolidsHaveEulersEdgeCounts) {
  const std::string dir = std::string(MSD_SOURCE_DIR) + "/presets/examples/meshes/";
  const Mesh ico = ReadMeshFile(dir + "icosahedron.off");
  EXPECT_EQ(ico.vertices.size(), 12u);
  EXPECT_EQ(ico.faces, 20);
  EXPECT_EQ(ico.edges.size(), 12u + 20u - 2u);  // 30
  for (const auto& v : ico.vertices)            // circumradius 1
    EXPECT_NEAR(v[0] * v[0] + v[1] * v[1] + v[2] * v[2], 1.0, 1e-12);
  const Mesh cube = ReadMeshFile(dir + "cube.obj");
  EXPECT_EQ(cube.vertices.size(), 8u);
  EXPECT_EQ(cube.faces, 6);
  EXPECT_EQ(cube.edges.size(), 8u + 6u - 2u);  // 12, no diagonal
  // Every edge of the unit cube has length 1 (its vertices differ in one coordinate).
  for (const auto& [a, b] : cube.edges) {
    double d2 = 0;
    for (int k = 0; k < 3; ++k)
      d2 +=
          (cube.vertices[a][k] - cube.vertices[b][k]) * (cube.vertices[a][k] - cube.vertices[b][k]);
    EXPECT_EQ(d2, 1.0) << a << "-" << b;
  }
}

TEST(MeshFile, ObjLinesAndNegativeIndicesAndTwoCoordinates) {
  const Mesh m = ParseObj("v 0 0\nv 1 0\nv 2 0\nl 1 2 -1\nv 0 1 0 1\nf -4 -3 -1\n", "s.obj");
  ASSERT_EQ(m.vertices.size(), 4u);
  // The polyline 1-2-3 (open) and the triangle 1-2-4.
  const std::vector<std::array<int, 2>> e{{0, 1}, {0, 3}, {1, 2}, {1, 3}};
  EXPECT_EQ(m.edges, e);
}

// Each bad file gives one line "FILE:LINE: FIELD: what".
struct Bad {
  const char* name;
  bool off;
  const char* text;
  const char* expect;  // a part of the message: the line and the field
};

const Bad kBad[] = {
    {"NoHeader", true, "4 4 6\n", "t.off:1: header: "},
    {"TruncatedVertices", true, "OFF\n4 1 0\n0 0 0\n1 0 0\n", "t.off:4: vertex 2: missing"},
    {"TruncatedFaces", true, "OFF\n3 2 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n",
     "t.off:6: face 1: missing"},
    {"IndexPastTheVertices", true, "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 3\n",
     "t.off:6: face 0.index 2: 3 is not a vertex (0 to 2)"},
    {"NegativeIndex", true, "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 -1 2\n",
     "t.off:6: face 0.index 1: -1 is not a vertex"},
    {"HugeVertexCount", true, "OFF\n99999999999 1 0\n", "t.off:2: counts.vertices: "},
    {"CountPastTheLimit", true, "OFF\n4194305 0 0\n", "t.off:2: counts.vertices: 4194305 is not"},
    {"HugeFaceCount", true, "OFF\n3 9223372036854775807 0\n", "t.off:2: counts.faces: "},
    {"CountOverflow", true, "OFF\n99999999999999999999 1 0\n",
     "t.off:2: counts.vertices: '99999999999999999999' is out of range"},
    {"NanCoordinate", true, "OFF\n3 0 0\n0 0 0\nnan 0 0\n0 1 0\n",
     "t.off:4: vertex 1.x: 'nan' is not a finite number"},
    {"InfCoordinate", true, "OFF\n1 0 0\n0 1e999 0\n",
     "t.off:3: vertex 0.y: '1e999' is not a finite"},
    {"TwoCornerFace", true, "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n2 0 1\n",
     "t.off:6: face 0.count: 2 corners; a face needs at least 3"},
    {"HugeCornerCount", true, "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n999999999999 0 1 2\n",
     "t.off:6: face 0: has 3 values after its count 999999999999"},
    {"RepeatedCorner", true, "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 0 1\n",
     "t.off:6: face 0: vertex 0 follows itself"},
    {"TrailingLines", true, "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n3 0 1 2\n",
     "t.off:7: end: "},
    {"HexNumber", true, "OFF\n1 0 0\n0x10 0 0\n", "t.off:3: vertex 0.x: '0x10' is not a number"},
    {"ObjForwardIndex", false, "v 0 0 0\nv 1 0 0\nf 1 2 3\n",
     "s.obj:3: f.index 2: 3 is not a vertex read so far"},
    {"ObjZeroIndex", false, "v 0 0 0\nv 1 0 0\nv 1 1 0\nf 0 1 2\n", "s.obj:4: f.index 0: 0 is not"},
    {"ObjTwoCornerFace", false, "v 0 0 0\nv 1 0 0\nf 1 2\n", "s.obj:3: f: 2 corners; a face"},
    {"ObjNanVertex", false, "v 0 NaN 0\n", "s.obj:1: v.y: 'NaN' is not a finite number"},
    {"ObjUnknownStatement", false, "v 0 0 0\ncurv 1 2\n", "s.obj:2: statement: 'curv' is not"},
    {"ObjOneCoordinate", false, "v 1\n", "s.obj:1: v: needs 2 to 4 coordinates"},
};

class BadMesh : public ::testing::TestWithParam<Bad> {};

TEST_P(BadMesh, GivesOneLineNamingFileLineAndField) {
  const Bad& b = GetParam();
  try {
    if (b.off)
      ParseOff(b.text, "t.off");
    else
      ParseObj(b.text, "s.obj");
    FAIL() << "accepted";
  } catch (const MeshError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(b.expect), std::string::npos) << what;
    EXPECT_EQ(what.find('\n'), std::string::npos) << what;
  }
}

INSTANTIATE_TEST_SUITE_P(Files, BadMesh, ::testing::ValuesIn(kBad),
                         [](const auto& info) { return std::string(info.param.name); });

TEST(MeshFile, LimitsAreCheckedBeforeTheyAreReached) {
  Limits small;
  small.maxVertices = 3;
  small.maxEdges = 2;
  EXPECT_THROW(ParseObj("v 0 0\nv 1 0\nv 2 0\nv 3 0\n", "s.obj", small), MeshError);
  try {
    ParseOff(kTetraOff, "t.off", small);
    FAIL();
  } catch (const MeshError& e) {
    EXPECT_NE(std::string(e.what()).find("counts.vertices: 4 is not from 0 to 3"),
              std::string::npos)
        << e.what();
  }
  small.maxVertices = 4;
  try {
    ParseOff(kTetraOff, "t.off", small);
    FAIL();
  } catch (const MeshError& e) {
    EXPECT_NE(std::string(e.what()).find("edges: 6 edges; at most 2"), std::string::npos)
        << e.what();
  }
}

TEST(MeshFile, ReadMeshFileRefusesOtherExtensionsAndMissingFiles) {
  render::test::ScratchDir dir;
  EXPECT_THROW(ReadMeshFile(dir.Path("m.stl")), MeshError);
  try {
    ReadMeshFile(dir.Path("none.off"));
    FAIL();
  } catch (const MeshError& e) {
    EXPECT_NE(std::string(e.what()).find("none.off:0: file: cannot open"), std::string::npos);
  }
}

}  // namespace
}  // namespace msd::meshfile
