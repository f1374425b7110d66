// The edges of a Delaunay triangulation, computed by CGAL (delaunay_cgal.cpp, the one
// translation unit that includes it). Annex .2: Barknecht's meshes came from Triangle; here
// CGAL's Delaunay_triangulation_2 (and _3 for tetrahedra) does the geometry, and this small
// interface is all the rest of the tree sees.
#pragma once

#include <array>
#include <stdexcept>
#include <vector>

namespace msd {

struct DelaunayEdges {
  std::vector<std::array<int, 2>> edges;  // point indices, a < b, sorted
  std::vector<int> hull;                  // the points on the convex hull, sorted
  long long cells = 0;                    // finite triangles (2-D) or tetrahedra (3-D)
};

// Thrown for input CGAL cannot triangulate as asked: two points at one place (it would
// merge them), or a 3-D triangulation past the bound on its cells. what() names the points.
class DelaunayError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// `points` holds n points of `dims` coordinates (2 or 3), point after point. Fewer than
// dims + 1 points in general position give the lower-dimensional triangulation (a segment
// or a line of points: its edges). `maxCells` bounds the memory of a 3-D triangulation (a
// hostile point set can have O(n²) tetrahedra): past it, DelaunayError.
DelaunayEdges TriangulateDelaunay(const std::vector<double>& points, int dims, long long maxCells);

}  // namespace msd
