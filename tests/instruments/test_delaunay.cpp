// The Delaunay triangulation behind `[[generate]] type = "delaunay"`
// (instruments/scene/delaunay.h), checked against what is known of it, not against CGAL's own
// answer:
// - Euler: a triangulation of n points, h of them on the hull, has E = 3n - 3 - h edges and
//   2n - 2 - h triangles (any triangulation, Delaunay or not); in 3-D, V - E + F - T = 1 with
//   F = 2T + h - 2 gives E = n + T + h - 3;
// - Delaunay: no point lies inside a triangle's circumcircle, checked by brute force.
#include <algorithm>
#include <cmath>
#include <numbers>
#include <set>
#include <vector>

#include <gtest/gtest.h>

#include "instruments/scene/delaunay.h"
#include "instruments/scene/split_mix64.h"

namespace msd {
namespace {

std::vector<double> RandomPoints(int n, int dims, std::uint64_t seed) {
  SplitMix64 rng{seed};
  std::vector<double> p(static_cast<std::size_t>(n) * dims);
  for (double& x : p) x = rng.Uniform();
  return p;
}

TEST(Delaunay, GridHasEulersEdgeCount) {
  // A grid has four cocircular points in every square: any diagonal is Delaunay, and the count
  // holds for either. Its hull holds every border point (2r + 2c - 4).
  const int rows = 7, cols = 9;
  std::vector<double> p;
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < cols; ++c) p.insert(p.end(), {double(c), double(r)});
  const DelaunayEdges d = TriangulateDelaunay(p, 2, 0);
  const int n = rows * cols, h = 2 * rows + 2 * cols - 4;
  EXPECT_EQ(static_cast<int>(d.hull.size()), h);
  EXPECT_EQ(static_cast<int>(d.edges.size()), 3 * n - 3 - h);  // 154
  EXPECT_EQ(d.cells, 2 * n - 2 - h);
}

TEST(Delaunay, ConvexPositionHasTwoNMinusThreeEdges) {
  // n points on a circle (all on the hull): h = n, E = 2n - 3, every side of the polygon.
  const int n = 17;
  std::vector<double> p;
  for (int i = 0; i < n; ++i) {
    const double a = 2 * std::numbers::pi * i / n;
    p.insert(p.end(), {std::cos(a), std::sin(a)});
  }
  const DelaunayEdges d = TriangulateDelaunay(p, 2, 0);
  EXPECT_EQ(static_cast<int>(d.hull.size()), n);
  EXPECT_EQ(static_cast<int>(d.edges.size()), 2 * n - 3);
  for (int i = 0; i < n; ++i)
    EXPECT_TRUE(
        std::binary_search(d.edges.begin(), d.edges.end(),
                           std::array<int, 2>{std::min(i, (i + 1) % n), std::max(i, (i + 1) % n)}))
        << "side " << i;
}

// The triangles of a planar straight-line triangulation: the 3-cycles of its edges with no
// point inside (a 3-cycle with points inside is a separating triangle, not a face).
std::vector<std::array<int, 3>> Faces(const std::vector<double>& p, const DelaunayEdges& d) {
  const int n = static_cast<int>(p.size() / 2);
  std::vector<std::set<int>> adj(n);
  for (const auto& [a, b] : d.edges) adj[a].insert(b), adj[b].insert(a);
  auto cross = [&](int o, int a, int b) {
    return (p[2 * a] - p[2 * o]) * (p[2 * b + 1] - p[2 * o + 1]) -
           (p[2 * a + 1] - p[2 * o + 1]) * (p[2 * b] - p[2 * o]);
  };
  std::vector<std::array<int, 3>> out;
  for (const auto& [a, b] : d.edges)
    for (int c : adj[a]) {
      if (c <= b || !adj[b].count(c)) continue;
      const double s = cross(a, b, c) > 0 ? 1 : -1;
      bool empty = true;
      for (int q = 0; q < n && empty; ++q)
        if (q != a && q != b && q != c)
          empty = !(s * cross(a, b, q) > 0 && s * cross(b, c, q) > 0 && s * cross(c, a, q) > 0);
      if (empty) out.push_back({a, b, c});
    }
  return out;
}

TEST(Delaunay, RandomPointsHaveEmptyCircumcircles) {
  for (std::uint64_t seed : {1, 2, 3}) {
    const int n = 300;
    const std::vector<double> p = RandomPoints(n, 2, seed);
    const DelaunayEdges d = TriangulateDelaunay(p, 2, 0);
    const int h = static_cast<int>(d.hull.size());
    EXPECT_EQ(static_cast<int>(d.edges.size()), 3 * n - 3 - h) << "seed " << seed;
    const auto faces = Faces(p, d);
    ASSERT_EQ(static_cast<long long>(faces.size()), 2LL * n - 2 - h) << "seed " << seed;
    EXPECT_EQ(static_cast<long long>(faces.size()), d.cells);
    int violations = 0;
    for (const auto& [a, b, c] : faces) {
      // The circumcentre and radius, in doubles: a point counts as inside only past a
      // relative margin of 1e-9 (random points are in general position far beyond it).
      const double ax = p[2 * a], ay = p[2 * a + 1], bx = p[2 * b], by = p[2 * b + 1];
      const double cx = p[2 * c], cy = p[2 * c + 1];
      const double dd = 2 * (ax * (by - cy) + bx * (cy - ay) + cx * (ay - by));
      const double ux = ((ax * ax + ay * ay) * (by - cy) + (bx * bx + by * by) * (cy - ay) +
                         (cx * cx + cy * cy) * (ay - by)) /
                        dd;
      const double uy = ((ax * ax + ay * ay) * (cx - bx) + (bx * bx + by * by) * (ax - cx) +
                         (cx * cx + cy * cy) * (bx - ax)) /
                        dd;
      const double r2 = (ax - ux) * (ax - ux) + (ay - uy) * (ay - uy);
      for (int q = 0; q < n; ++q) {
        const double d2 =
            (p[2 * q] - ux) * (p[2 * q] - ux) + (p[2 * q + 1] - uy) * (p[2 * q + 1] - uy);
        if (q != a && q != b && q != c && d2 < r2 * (1 - 1e-9)) ++violations;
      }
    }
    EXPECT_EQ(violations, 0) << "seed " << seed;
  }
}

TEST(Delaunay, ThreeDimensionsHaveEulersEdgeCount) {
  // A tetrahedron with one point inside: 4 tetrahedra, every pair of the 5 points an edge.
  const std::vector<double> five{0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 0.2, 0.2, 0.2};
  const DelaunayEdges t = TriangulateDelaunay(five, 3, 1000);
  EXPECT_EQ(t.cells, 4);
  EXPECT_EQ(t.edges.size(), 10u);
  EXPECT_EQ(t.hull, (std::vector<int>{0, 1, 2, 3}));
  const int n = 400;
  const DelaunayEdges d = TriangulateDelaunay(RandomPoints(n, 3, 5), 3, 1 << 20);
  EXPECT_EQ(static_cast<long long>(d.edges.size()),
            n + d.cells + static_cast<long long>(d.hull.size()) - 3);
}

TEST(Delaunay, BoundsThe3DCells) {
  EXPECT_THROW(TriangulateDelaunay(RandomPoints(400, 3, 5), 3, 100), DelaunayError);
}

TEST(Delaunay, CoincidentPointsAreNamed) {
  const std::vector<double> p{0, 0, 1, 0, 0, 1, 1, 0, 1, 1};
  try {
    TriangulateDelaunay(p, 2, 0);
    FAIL();
  } catch (const DelaunayError& e) {
    EXPECT_STREQ(e.what(), "points 1 and 3 are at the same place");
  }
}

TEST(Delaunay, CollinearPointsGiveTheirSegments) {
  const std::vector<double> p{0, 0, 2, 0, 1, 0, 3, 0};
  const DelaunayEdges d = TriangulateDelaunay(p, 2, 0);
  EXPECT_EQ(d.edges, (std::vector<std::array<int, 2>>{{0, 2}, {1, 2}, {1, 3}}));
}

}  // namespace
}  // namespace msd
