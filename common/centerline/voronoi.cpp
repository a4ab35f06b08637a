#include "centerline/voronoi.hpp"

#include <CGAL/Delaunay_triangulation_3.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Side_of_triangle_mesh.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Triangulation_cell_base_with_info_3.h>

#include <cmath>

#include "core/error.hpp"

namespace tunica::centerline {
namespace {
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using Vb = CGAL::Triangulation_vertex_base_3<Kernel>;
using Cb = CGAL::Triangulation_cell_base_with_info_3<int, Kernel>;  // info: Voronoi vertex id or -1
using Delaunay = CGAL::Delaunay_triangulation_3<Kernel, CGAL::Triangulation_data_structure_3<Vb, Cb>>;
using Mesh = CGAL::Surface_mesh<Point>;
}  // namespace

VoronoiDiagram internal_voronoi(const data::PolyData& surface) {
  Mesh mesh;
  std::vector<Point> points;
  for (const auto& p : surface.points) points.emplace_back(p.x(), p.y(), p.z()), mesh.add_vertex(points.back());
  for (const auto& t : surface.triangles)
    if (mesh.add_face(Mesh::Vertex_index(t[0]), Mesh::Vertex_index(t[1]), Mesh::Vertex_index(t[2])) ==
        Mesh::null_face())
      throw NumericalError("voronoi", NAN, "the surface is not an oriented 2-manifold");
  // Parity of ray crossings: independent of the orientation of the triangles.
  const CGAL::Side_of_triangle_mesh<Mesh, Kernel> side(mesh);

  Delaunay dt(points.begin(), points.end());
  VoronoiDiagram v;
  for (auto c = dt.finite_cells_begin(); c != dt.finite_cells_end(); ++c) {
    c->info() = -1;
    const Point& a = c->vertex(0)->point();
    const Point& b = c->vertex(1)->point();
    const Point& d = c->vertex(2)->point();
    const Point& e = c->vertex(3)->point();
    // A flat tetrahedron (four cocircular points, e.g. on a planar cap) has no
    // meaningful circumcentre; relative volume test against its longest edge.
    const double l = std::sqrt(std::max({CGAL::squared_distance(a, b), CGAL::squared_distance(a, d),
                                         CGAL::squared_distance(a, e), CGAL::squared_distance(b, d),
                                         CGAL::squared_distance(b, e), CGAL::squared_distance(d, e)}));
    if (std::abs(CGAL::volume(a, b, d, e)) < 1e-12 * l * l * l) continue;
    const Point o = CGAL::circumcenter(a, b, d, e);
    if (!std::isfinite(o.x()) || !std::isfinite(o.y()) || !std::isfinite(o.z())) continue;
    if (side(o) != CGAL::ON_BOUNDED_SIDE) continue;
    c->info() = int(v.vertices.size());
    v.vertices.emplace_back(o.x(), o.y(), o.z());
    v.radii.push_back(std::sqrt(CGAL::squared_distance(o, a)));
  }
  for (auto c = dt.finite_cells_begin(); c != dt.finite_cells_end(); ++c) {
    if (c->info() < 0) continue;
    for (int i = 0; i < 4; ++i) {
      const auto n = c->neighbor(i);
      if (dt.is_infinite(n) || n->info() < 0 || n->info() < c->info()) continue;  // each edge once
      v.edges.push_back({c->info(), n->info()});
    }
  }
  return v;
}

}  // namespace tunica::centerline
