// CGAL behind instruments/scene/delaunay.h. Exact predicates, inexact constructions: the
// triangulation is the exact Delaunay triangulation of the double coordinates given; no
// new point is constructed, so nothing is rounded.
#include <CGAL/Delaunay_triangulation_2.h>
#include <CGAL/Delaunay_triangulation_3.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_3.h>
#include <CGAL/spatial_sort.h>

#include <algorithm>
#include <string>

#include "instruments/scene/delaunay.h"

namespace msd {

namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;

using Vb2 = CGAL::Triangulation_vertex_base_with_info_2<int, Kernel>;
using Tds2 = CGAL::Triangulation_data_structure_2<Vb2>;
using Delaunay2 = CGAL::Delaunay_triangulation_2<Kernel, Tds2>;

using Vb3 = CGAL::Triangulation_vertex_base_with_info_3<int, Kernel>;
using Tds3 = CGAL::Triangulation_data_structure_3<Vb3>;
using Delaunay3 = CGAL::Delaunay_triangulation_3<Kernel, Tds3>;

[[noreturn]] void Coincide(int a, int b) {
  throw DelaunayError("points " + std::to_string(std::min(a, b)) + " and " +
                      std::to_string(std::max(a, b)) + " are at the same place");
}

void Add(std::vector<std::array<int, 2>>& out, int a, int b) {
  out.push_back({std::min(a, b), std::max(a, b)});
}

// Each triangulation inserts point after point, in CGAL's spatial order and from the last
// as a hint, so that a duplicate is caught with both its indices and a 3-D triangulation can
// stop at its bound on cells.
DelaunayEdges Triangulate2(const std::vector<double>& p) {
  const int n = static_cast<int>(p.size() / 2);
  std::vector<std::pair<Kernel::Point_2, int>> pts;
  pts.reserve(n);
  for (int i = 0; i < n; ++i) pts.emplace_back(Kernel::Point_2(p[2 * i], p[2 * i + 1]), i);
  CGAL::spatial_sort(
      pts.begin(), pts.end(),
      CGAL::Spatial_sort_traits_adapter_2<
          Kernel, CGAL::First_of_pair_property_map<std::pair<Kernel::Point_2, int>>>());
  Delaunay2 t;
  Delaunay2::Vertex_handle hint;
  for (const auto& [point, index] : pts) {
    const std::size_t before = t.number_of_vertices();
    hint = hint == Delaunay2::Vertex_handle() ? t.insert(point) : t.insert(point, hint->face());
    if (t.number_of_vertices() == before) Coincide(hint->info(), index);
    hint->info() = index;
  }
  DelaunayEdges out;
  out.edges.reserve(3 * static_cast<std::size_t>(n));
  for (auto e = t.finite_edges_begin(); e != t.finite_edges_end(); ++e) {
    const auto f = e->first;
    const int i = e->second;
    Add(out.edges, f->vertex(Delaunay2::cw(i))->info(), f->vertex(Delaunay2::ccw(i))->info());
  }
  if (t.dimension() == 2) {
    out.cells = static_cast<long long>(t.number_of_faces());
    auto c = t.incident_vertices(t.infinite_vertex()), done = c;
    do out.hull.push_back(c->info());
    while (++c != done);
  } else {  // every point of a segment or a line is on its hull
    for (auto v = t.finite_vertices_begin(); v != t.finite_vertices_end(); ++v)
      out.hull.push_back(v->info());
  }
  std::sort(out.hull.begin(), out.hull.end());
  std::sort(out.edges.begin(), out.edges.end());
  return out;
}

DelaunayEdges Triangulate3(const std::vector<double>& p, long long maxCells) {
  const int n = static_cast<int>(p.size() / 3);
  std::vector<std::pair<Kernel::Point_3, int>> pts;
  pts.reserve(n);
  for (int i = 0; i < n; ++i)
    pts.emplace_back(Kernel::Point_3(p[3 * i], p[3 * i + 1], p[3 * i + 2]), i);
  CGAL::spatial_sort(
      pts.begin(), pts.end(),
      CGAL::Spatial_sort_traits_adapter_3<
          Kernel, CGAL::First_of_pair_property_map<std::pair<Kernel::Point_3, int>>>());
  Delaunay3 t;
  Delaunay3::Vertex_handle hint;
  for (const auto& [point, index] : pts) {
    const std::size_t before = t.number_of_vertices();
    hint = hint == Delaunay3::Vertex_handle() ? t.insert(point) : t.insert(point, hint);
    if (t.number_of_vertices() == before) Coincide(hint->info(), index);
    hint->info() = index;
    if (static_cast<long long>(t.number_of_cells()) > maxCells)
      throw DelaunayError("the 3-D triangulation passes " + std::to_string(maxCells) +
                          " tetrahedra at point " + std::to_string(index));
  }
  DelaunayEdges out;
  out.edges.reserve(7 * static_cast<std::size_t>(n));
  for (auto e = t.finite_edges_begin(); e != t.finite_edges_end(); ++e)
    Add(out.edges, e->first->vertex(e->second)->info(), e->first->vertex(e->third)->info());
  out.cells = static_cast<long long>(t.number_of_finite_cells());
  if (t.dimension() == 3) {
    std::vector<Delaunay3::Vertex_handle> hull;
    t.adjacent_vertices(t.infinite_vertex(), std::back_inserter(hull));
    for (auto v : hull) out.hull.push_back(v->info());
  } else {
    for (auto v = t.finite_vertices_begin(); v != t.finite_vertices_end(); ++v)
      out.hull.push_back(v->info());
  }
  std::sort(out.hull.begin(), out.hull.end());
  std::sort(out.edges.begin(), out.edges.end());
  return out;
}

}  // namespace

DelaunayEdges TriangulateDelaunay(const std::vector<double>& points, int dims, long long maxCells) {
  if (dims != 2 && dims != 3) throw DelaunayError("a Delaunay mesh is 2-D or 3-D");
  if (points.size() % static_cast<std::size_t>(dims) != 0)
    throw DelaunayError("the coordinates are not whole points");
  return dims == 2 ? Triangulate2(points) : Triangulate3(points, maxCells);
}

}  // namespace msd
