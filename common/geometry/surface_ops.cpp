#include "geometry/surface_ops.hpp"

#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/connected_components.h>
#include <CGAL/Polygon_mesh_processing/distance.h>
#include <CGAL/Polygon_mesh_processing/intersection.h>
#include <CGAL/Polygon_mesh_processing/manifoldness.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/orientation.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Polygon_mesh_processing/smooth_shape.h>
#include <CGAL/Side_of_triangle_mesh.h>
#include <CGAL/Surface_mesh.h>
#include <nanoflann.hpp>
#include <CGAL/boost/graph/helpers.h>

#include <sstream>

#include "core/error.hpp"

namespace tunica::geometry {
namespace PMP = CGAL::Polygon_mesh_processing;
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using Mesh = CGAL::Surface_mesh<Point>;

namespace {

Mesh to_mesh(const data::PolyData& s) {
  std::vector<Point> points;
  for (const auto& p : s.points) points.emplace_back(p.x(), p.y(), p.z());
  std::vector<std::vector<std::size_t>> polygons;
  for (const auto& t : s.triangles) polygons.push_back({size_t(t[0]), size_t(t[1]), size_t(t[2])});
  Mesh mesh;
  // Keep vertex indices equal to point indices: add all points first.
  for (const auto& p : points) mesh.add_vertex(p);
  for (const auto& poly : polygons) {
    const auto f = mesh.add_face(Mesh::Vertex_index(poly[0]), Mesh::Vertex_index(poly[1]),
                                 Mesh::Vertex_index(poly[2]));
    if (f == Mesh::null_face())
      throw NumericalError("surface", NAN, "the triangulation is not an oriented 2-manifold");
  }
  return mesh;
}

Eigen::Vector3d to_eigen(const Point& p) { return {p.x(), p.y(), p.z()}; }

}  // namespace

void orient_outward(data::PolyData& surface) {
  std::vector<Point> points;
  for (const auto& p : surface.points) points.emplace_back(p.x(), p.y(), p.z());
  std::vector<std::vector<std::size_t>> polygons;
  for (const auto& t : surface.triangles)
    polygons.push_back({size_t(t[0]), size_t(t[1]), size_t(t[2])});
  // Consistent orientation; polygons keep their order (cell data stays valid).
  if (!PMP::orient_polygon_soup(points, polygons))
    throw NumericalError("surface orientation", NAN,
                         "the tessellation has non-manifold edges or vertices");
  Mesh mesh;
  PMP::polygon_soup_to_polygon_mesh(points, polygons, mesh);
  const bool flip = CGAL::is_closed(mesh) && !PMP::is_outward_oriented(mesh);
  surface.points.clear();
  for (const auto& p : points) surface.points.push_back(to_eigen(p));
  for (size_t i = 0; i < polygons.size(); ++i) {
    auto& q = polygons[i];
    if (flip) std::swap(q[1], q[2]);
    surface.triangles[i] = {int(q[0]), int(q[1]), int(q[2])};
  }
}

std::string SurfaceReport::problems() const {
  std::ostringstream m;
  if (!closed) m << "not closed; ";
  if (!manifold) m << "not manifold; ";
  if (closed && !outward) m << "not outward-oriented; ";
  if (components != 1) m << components << " connected components; ";
  if (self_intersects) m << "self-intersecting; ";
  return m.str();
}

SurfaceReport check_surface(const data::PolyData& surface) {
  SurfaceReport r;
  Mesh mesh;
  try {
    mesh = to_mesh(surface);
  } catch (const NumericalError&) {
    return r;  // not even an oriented manifold
  }
  r.closed = CGAL::is_closed(mesh);
  // One pass over the mesh (is_non_manifold_vertex per vertex is not local).
  std::vector<Mesh::Halfedge_index> pinched;
  PMP::non_manifold_vertices(mesh, std::back_inserter(pinched));
  r.manifold = pinched.empty();
  for (auto v : mesh.vertices())
    if (mesh.is_isolated(v)) r.manifold = false;
  auto fcc = mesh.add_property_map<Mesh::Face_index, std::size_t>("f:cc").first;
  r.components = int(PMP::connected_components(mesh, fcc));
  r.outward = r.closed && PMP::is_outward_oriented(mesh);
  r.self_intersects = PMP::does_self_intersect(mesh);
  r.area = PMP::area(mesh);
  if (r.closed) r.volume = PMP::volume(mesh);
  return r;
}

void smooth_vertices(data::PolyData& surface, const std::vector<bool>& movable,
                     const SmoothingOptions& o) {
  if (o.method == "none" || o.iterations <= 0) return;
  if (o.method == "laplacian") {
    Mesh mesh = to_mesh(surface);
    auto fixed = mesh.add_property_map<Mesh::Vertex_index, bool>("v:fixed", false).first;
    for (auto v : mesh.vertices()) fixed[v] = !movable[v.idx()];
    PMP::smooth_shape(mesh, 1e-4, PMP::parameters::number_of_iterations(o.iterations)
                                      .vertex_is_constrained_map(fixed));
    for (auto v : mesh.vertices()) surface.points[v.idx()] = to_eigen(mesh.point(v));
    return;
  }
  if (o.method != "taubin")
    throw InputError("", "lumen.smoothing.method", "unknown method '" + o.method + "'");
  // Taubin's lambda|mu smoothing with the umbrella operator: a low-pass filter
  // that removes the crease at a junction without the shrinkage of plain Laplacian.
  const size_t n = surface.points.size();
  std::vector<std::vector<int>> ring(n);
  for (const auto& t : surface.triangles)
    for (int a = 0; a < 3; ++a) {
      ring[size_t(t[a])].push_back(t[(a + 1) % 3]);
      ring[size_t(t[a])].push_back(t[(a + 2) % 3]);
    }
  for (auto& r : ring) {
    std::sort(r.begin(), r.end());
    r.erase(std::unique(r.begin(), r.end()), r.end());
  }
  std::vector<Eigen::Vector3d> next = surface.points;
  for (int it = 0; it < 2 * o.iterations; ++it) {
    const double f = (it % 2 == 0) ? o.lambda : o.mu;
    for (size_t v = 0; v < n; ++v) {
      if (!movable[v] || ring[v].empty()) continue;
      Eigen::Vector3d mean = Eigen::Vector3d::Zero();
      for (int w : ring[v]) mean += surface.points[size_t(w)];
      mean /= double(ring[v].size());
      next[v] = surface.points[v] + f * (mean - surface.points[v]);
    }
    surface.points = next;
  }
}

std::vector<double> distances_to_surface(const data::PolyData& surface,
                                         const std::vector<Eigen::Vector3d>& queries) {
  Mesh mesh = to_mesh(surface);
  using Primitive = CGAL::AABB_face_graph_triangle_primitive<Mesh>;
  using Tree = CGAL::AABB_tree<CGAL::AABB_traits<Kernel, Primitive>>;
  Tree tree(faces(mesh).first, faces(mesh).second, mesh);
  tree.accelerate_distance_queries();
  std::vector<double> d;
  d.reserve(queries.size());
  for (const auto& q : queries) d.push_back(std::sqrt(tree.squared_distance(Point(q.x(), q.y(), q.z()))));
  return d;
}

struct SurfaceProjector::Tree {
  using Primitive = CGAL::AABB_face_graph_triangle_primitive<Mesh>;
  using Aabb = CGAL::AABB_tree<CGAL::AABB_traits<Kernel, Primitive>>;
  explicit Tree(const data::PolyData& surface) : mesh(to_mesh(surface)), aabb(faces(mesh).first, faces(mesh).second, mesh) {
    aabb.accelerate_distance_queries();
  }
  Mesh mesh;
  Aabb aabb;
};

SurfaceProjector::SurfaceProjector(const data::PolyData& surface) : tree_(std::make_unique<Tree>(surface)) {}
SurfaceProjector::~SurfaceProjector() = default;
SurfaceProjector::SurfaceProjector(SurfaceProjector&&) noexcept = default;

Eigen::Vector3d SurfaceProjector::closest(const Eigen::Vector3d& x) const {
  return to_eigen(tree_->aabb.closest_point(Point(x.x(), x.y(), x.z())));
}

std::vector<Eigen::Vector3d> closest_points(const data::PolyData& surface, const std::vector<Eigen::Vector3d>& queries) {
  const SurfaceProjector projector(surface);
  std::vector<Eigen::Vector3d> out;
  out.reserve(queries.size());
  for (const auto& q : queries) out.push_back(projector.closest(q));
  return out;
}

data::PolyData face_subset(const data::PolyData& surface, int id) {
  data::PolyData out;
  std::vector<int> index(surface.points.size(), -1);  // compacted: only the face's points
  const auto& ids = surface.cell_data.at("ModelFaceID").values;
  for (size_t t = 0; t < ids.size(); ++t) {
    if (int(ids[t]) != id) continue;
    std::array<int, 3> tri;
    for (int a = 0; a < 3; ++a) {
      int& i = index[size_t(surface.triangles[t][a])];
      if (i < 0) i = int(out.points.size()), out.points.push_back(surface.points[size_t(surface.triangles[t][a])]);
      tri[a] = i;
    }
    out.triangles.push_back(tri);
  }
  // Point data travel with their points (a LocalRadius the mesher sizes by).
  for (const auto& [name, a] : surface.point_data) {
    if (a.values.size() != surface.points.size() * size_t(a.components)) continue;
    auto& b = out.point_data[name];
    b.components = a.components, b.integer = a.integer;
    b.values.resize(out.points.size() * size_t(a.components));
    for (size_t v = 0; v < index.size(); ++v)
      if (index[v] >= 0)
        for (int c = 0; c < a.components; ++c)
          b.values[size_t(index[v]) * size_t(a.components) + size_t(c)] = a.values[v * size_t(a.components) + size_t(c)];
  }
  return out;
}

bool surfaces_intersect(const data::PolyData& a, const data::PolyData& b) {
  Mesh ma = to_mesh(a), mb = to_mesh(b);
  // Surfaces only: the lumen lies inside the exterior, which is no intersection.
  return PMP::do_intersect(ma, mb, PMP::parameters::do_overlap_test_of_bounded_sides(false),
                           PMP::parameters::do_overlap_test_of_bounded_sides(false));
}

double hausdorff_distance(const data::PolyData& a, const data::PolyData& b) {
  Mesh ma = to_mesh(a), mb = to_mesh(b);
  return PMP::approximate_symmetric_Hausdorff_distance<CGAL::Sequential_tag>(
      ma, mb, PMP::parameters::number_of_points_per_area_unit(4000),
      PMP::parameters::number_of_points_per_area_unit(4000));
}

// nanoflann's static kd-tree (libnanoflann-dev): a query allocates nothing,
// unlike CGAL's Orthogonal_k_neighbor_search, which builds a queue per query
// (measured on the t-junction's wall nodes: 1.1 us per query with CGAL, 0.23
// to 0.74 us with nanoflann on the shared machine); the fibre generator makes
// several queries per wall quadrature point.
struct PointLocator::Impl {
  struct Cloud {
    std::vector<Eigen::Vector3d> p;
    size_t kdtree_get_point_count() const { return p.size(); }
    double kdtree_get_pt(size_t i, size_t d) const { return p[i][Eigen::Index(d)]; }
    template <class Box>
    bool kdtree_get_bbox(Box&) const { return false; }
  };
  using Tree = nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<double, Cloud>, Cloud, 3, std::size_t>;
  Cloud cloud;
  std::unique_ptr<Tree> tree;
};

PointLocator::PointLocator(const std::vector<Eigen::Vector3d>& points) : impl_(std::make_unique<Impl>()) {
  if (points.empty()) throw std::invalid_argument("PointLocator: no points");
  impl_->cloud.p = points;
  impl_->tree = std::make_unique<Impl::Tree>(3, impl_->cloud, nanoflann::KDTreeSingleIndexAdaptorParams(10));
  impl_->tree->buildIndex();  // build now: queries are then const and may run concurrently
}

PointLocator::~PointLocator() = default;

int PointLocator::nearest(const Eigen::Vector3d& q, double* distance) const {
  std::size_t index = 0;
  double d2 = 0;
  impl_->tree->knnSearch(q.data(), 1, &index, &d2);
  if (distance) *distance = std::sqrt(d2);
  return int(index);
}

double SurfaceProjector::ray_hit(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction, double skip) const {
  const Eigen::Vector3d start = origin + skip * direction;
  const Kernel::Ray_3 ray(Point(start.x(), start.y(), start.z()), Kernel::Vector_3(direction.x(), direction.y(), direction.z()));
  const auto hit = tree_->aabb.first_intersection(ray);
  if (!hit) return INFINITY;
  const Point* p = boost::get<Point>(&hit->first);
  return p ? skip + (to_eigen(*p) - start).norm() : INFINITY;
}

std::vector<double> ray_hit_distances(const data::PolyData& surface, const std::vector<Eigen::Vector3d>& origins,
                                      const std::vector<Eigen::Vector3d>& directions, double skip) {
  const SurfaceProjector tree(surface);
  std::vector<double> out(origins.size());
  for (size_t i = 0; i < origins.size(); ++i) out[i] = tree.ray_hit(origins[i], directions[i], skip);
  return out;
}

std::vector<size_t> points_outside(const data::PolyData& closed, const std::vector<Eigen::Vector3d>& points) {
  const Mesh mesh = to_mesh(closed);
  const CGAL::Side_of_triangle_mesh<Mesh, Kernel> side(mesh);
  std::vector<size_t> out;
  for (size_t i = 0; i < points.size(); ++i)
    if (side(Point(points[i].x(), points[i].y(), points[i].z())) == CGAL::ON_UNBOUNDED_SIDE) out.push_back(i);
  return out;
}

std::vector<double> nearest_distances(const std::vector<Eigen::Vector3d>& targets,
                                      const std::vector<Eigen::Vector3d>& points,
                                      std::vector<int>* nearest_index) {
  const PointLocator locator(targets);
  std::vector<double> out;
  if (nearest_index) nearest_index->clear();
  for (const auto& p : points) {
    double d = 0;
    const int k = locator.nearest(p, &d);
    out.push_back(d);
    if (nearest_index) nearest_index->push_back(k);
  }
  return out;
}

}  // namespace tunica::geometry
