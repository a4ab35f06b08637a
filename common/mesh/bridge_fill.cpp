#include "mesh/bridge_fill.hpp"

#ifndef CGAL_EIGEN3_ENABLED
#define CGAL_EIGEN3_ENABLED  // Tutte's map solves its system with Eigen
#endif
#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/connected_components.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Surface_mesh_parameterization/Barycentric_mapping_parameterizer_3.h>
#include <CGAL/Surface_mesh_parameterization/Circular_border_parameterizer_3.h>
#include <CGAL/Surface_mesh_parameterization/parameterize.h>
#include <CGAL/Polygon_mesh_processing/remesh.h>
#include <CGAL/Polygon_mesh_processing/triangulate_hole.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/helpers.h>
#include <gmsh.h>

#include <cmath>
#include <map>
#include <memory>
#include <unordered_map>

#include "geometry/surface_ops.hpp"
#include "mesh/gmsh_generate.hpp"
#include "mesh/tet_primitives.hpp"

namespace tunica::mesh {
using Eigen::Vector3d;

namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;
using VertexIndex = Mesh::Vertex_index;
using FaceIndex = Mesh::Face_index;
namespace PMP = CGAL::Polygon_mesh_processing;

using Point_2 = Kernel::Point_2;
namespace SMP = CGAL::Surface_mesh_parameterization;
using AabbTree = CGAL::AABB_tree<CGAL::AABB_traits<Kernel, CGAL::AABB_face_graph_triangle_primitive<Mesh>>>;
using Cdt = CGAL::Constrained_Delaunay_triangulation_2<
    Kernel,
    CGAL::Triangulation_data_structure_2<CGAL::Triangulation_vertex_base_2<Kernel>,
                                         CGAL::Constrained_triangulation_face_base_2<Kernel>>,
    CGAL::Exact_predicates_tag>;

Vector3d to_eigen(const Kernel::Point_3& p) { return {p.x(), p.y(), p.z()}; }
Kernel::Point_3 to_cgal(const Vector3d& p) { return {p.x(), p.y(), p.z()}; }

data::PolyData tag_surface(const std::vector<std::array<long, 3>>& triangles, const std::map<size_t, Vector3d>& position) {
  data::PolyData s;
  std::unordered_map<long, int> index;
  for (const auto& t : triangles) {
    std::array<int, 3> local{};
    for (int k = 0; k < 3; ++k) {
      auto [it, fresh] = index.emplace(t[size_t(k)], int(s.points.size()));
      if (fresh) s.points.push_back(position.at(size_t(t[size_t(k)])));
      local[size_t(k)] = it->second;
    }
    s.triangles.push_back(local);
  }
  return s;
}

FaceIndex nearest_face(const Mesh& m, const Vector3d& x) {
  const AabbTree tree(faces(m).first, faces(m).second, m);
  return tree.closest_point_and_primitive(to_cgal(x)).second;
}

// Keeps the faces edge-connected to `seed`.
void keep_component(Mesh& m, FaceIndex seed) {
  std::vector<FaceIndex> component;
  PMP::connected_component(seed, m, std::back_inserter(component));
  std::vector<char> keep(m.number_of_faces() + m.number_of_removed_faces(), 0);
  for (auto f : component) keep[size_t(f)] = 1;
  std::vector<FaceIndex> drop;
  for (auto f : m.faces())
    if (!keep[size_t(f)]) drop.push_back(f);
  for (auto f : drop) CGAL::Euler::remove_face(m.halfedge(f), m);
  m.collect_garbage();
}

std::vector<Mesh::Halfedge_index> border_cycles(const Mesh& m) {
  std::vector<Mesh::Halfedge_index> cycles;
  std::vector<char> seen(m.number_of_halfedges(), 0);
  for (auto h : m.halfedges()) {
    if (!m.is_border(h) || seen[size_t(h)]) continue;
    cycles.push_back(h);
    for (auto g : CGAL::halfedges_around_face(h, m)) seen[size_t(g)] = 1;
  }
  return cycles;
}

// Closes every border cycle but the longest (covered islands inside D).
void close_small_holes(Mesh& m) {
  const auto cycles = border_cycles(m);
  if (cycles.size() < 2) return;
  const auto longest = PMP::longest_border(m).first;
  std::vector<Mesh::Halfedge_index> holes;
  for (auto h : cycles) {
    bool is_longest = false;
    for (auto g : CGAL::halfedges_around_face(h, m)) is_longest = is_longest || g == longest;
    if (!is_longest) holes.push_back(h);
  }
  for (auto h : holes) {
    std::vector<FaceIndex> added;
    PMP::triangulate_hole(m, h, std::back_inserter(added));
  }
}

bool is_disk(const Mesh& m) {
  const long chi = long(m.number_of_vertices()) - long(m.number_of_edges()) + long(m.number_of_faces());
  return m.number_of_faces() > 0 && chi == 1 && border_cycles(m).size() == 1;
}

// Barycentric coordinates of x (in the plane of the triangle) in c.
Eigen::Vector3d barycentric(const std::array<Vector3d, 3>& c, const Vector3d& x) {
  const Vector3d e1 = c[1] - c[0], e2 = c[2] - c[0], d = x - c[0];
  const double a = e1.dot(e1), b = e1.dot(e2), cc = e2.dot(e2), p = d.dot(e1), q = d.dot(e2);
  const double det = a * cc - b * b;
  if (!(std::abs(det) > 0)) return {1, 0, 0};
  const double u = (cc * p - b * q) / det, v = (a * q - b * p) / det;
  return {1 - u - v, u, v};
}

// Nesting depth of every face: 0 outside, odd inside a constraint polygon.
void mark_nesting(const Cdt& cdt, std::map<Cdt::Face_handle, int>& depth) {
  std::vector<Cdt::Edge> pending;
  auto flood = [&](Cdt::Face_handle start, int level) {
    std::vector<Cdt::Face_handle> queue = {start};
    while (!queue.empty()) {
      const auto f = queue.back();
      queue.pop_back();
      if (depth.count(f)) continue;
      depth[f] = level;
      for (int i = 0; i < 3; ++i) {
        const auto n = f->neighbor(i);
        if (depth.count(n)) continue;
        if (cdt.is_constrained(Cdt::Edge(f, i))) pending.emplace_back(f, i);
        else queue.push_back(n);
      }
    }
  };
  flood(cdt.infinite_face(), 0);
  while (!pending.empty()) {
    const auto e = pending.back();
    pending.pop_back();
    const auto n = e.first->neighbor(e.second);
    if (!depth.count(n)) flood(n, depth.at(e.first) + 1);
  }
}

// Why a fill cannot be made: fill_bridge's steps throw it, fill_bridge
// reports it (the caller then meshes the whole wall by Delaunay).
struct NoFill {
  std::string why;
};

using Rim = std::vector<Mesh::Halfedge_index>;  // a cycle of border halfedges

// The region's closed shell as it is built: the extrusion's open shell
// (vertices and faces fixed) and the exterior patches that close it.
struct Shell {
  Mesh sm;
  std::vector<long> tag_of_vertex;  // the caller's node tag of each fixed vertex
  Mesh::Property_map<VertexIndex, bool> fixed_vertex;
  Mesh::Property_map<FaceIndex, bool> fixed_face;
  std::vector<Rim> rims;  // the open rims, on the exterior
  double target = 0;  // the rims' mean edge length: the patches' size
};

// Step 1: the open shell, its rims and their mean edge length.
void open_shell(const BridgeFillInput& in, Shell& s) {
  std::unordered_map<long, VertexIndex> vertex_of;
  auto vertex = [&](long tag) {
    auto it = vertex_of.find(tag);
    if (it != vertex_of.end()) return it->second;
    const VertexIndex v = s.sm.add_vertex(to_cgal(in.position->at(size_t(tag))));
    vertex_of.emplace(tag, v);
    s.tag_of_vertex.resize(size_t(v) + 1, -1);
    s.tag_of_vertex[size_t(v)] = tag;
    return v;
  };
  for (const auto& t : in.shell)
    if (s.sm.add_face(vertex(t[0]), vertex(t[1]), vertex(t[2])) == Mesh::null_face())
      throw NoFill{"the bridge region's shell is not a manifold surface"};
  s.fixed_vertex = s.sm.add_property_map<VertexIndex, bool>("v:fixed", false).first;
  s.fixed_face = s.sm.add_property_map<FaceIndex, bool>("f:fixed", false).first;
  for (auto v : s.sm.vertices()) s.fixed_vertex[v] = true;
  for (auto f : s.sm.faces()) s.fixed_face[f] = true;
  for (auto h : border_cycles(s.sm)) {
    s.rims.emplace_back();
    for (auto g : CGAL::halfedges_around_face(h, s.sm)) s.rims.back().push_back(g);
  }
  if (s.rims.empty()) throw NoFill{"the bridge region's shell has no open rim on the exterior"};
  double rim_length = 0;
  long rim_edges = 0;
  for (const auto& rim : s.rims)
    for (auto g : rim) rim_length += PMP::edge_length(g, s.sm), ++rim_edges;
  s.target = rim_length / double(rim_edges);
}

// Step 2: the exterior the columns leave: the input exterior's triangles
// near a rim or far from every column top.
std::vector<size_t> uncovered_exterior(const BridgeFillInput& in, const Shell& s) {
  const data::PolyData& E = *in.exterior;
  std::vector<char> near_vertex(E.points.size(), 0), far_from_tops(E.points.size(), 0);
  const data::PolyData tops = tag_surface(in.tops, *in.position);
  std::vector<Vector3d> rim_points;
  for (const auto& rim : s.rims)
    for (auto g : rim) rim_points.push_back(to_eigen(s.sm.point(s.sm.source(g))));
  const geometry::PointLocator rim_locator(rim_points);
  const auto on_tops = geometry::closest_points(tops, E.points);
  for (size_t v = 0; v < E.points.size(); ++v) {
    double d = 0;
    rim_locator.nearest(E.points[v], &d);
    near_vertex[v] = d < 2 * s.target;
    far_from_tops[v] = (on_tops[v] - E.points[v]).norm() > 0.5 * s.target;
  }
  std::vector<size_t> kept;
  for (size_t i = 0; i < E.triangles.size(); ++i) {
    bool any_near = false, all_far = true;
    for (int v : E.triangles[i])
      any_near = any_near || near_vertex[size_t(v)], all_far = all_far && far_from_tops[size_t(v)];
    if (any_near || all_far) kept.push_back(i);
  }
  return kept;
}

// Step 3a: the disk D of the kept triangles connected to the one nearest
// `seed`, its inner holes closed; NoFill if it is not a disk.
Mesh exterior_disk(const data::PolyData& E, const std::vector<size_t>& kept, const Vector3d& seed) {
  Mesh disk;
  std::unordered_map<int, VertexIndex> disk_vertex;
  for (size_t i : kept) {
    std::array<VertexIndex, 3> v;
    for (int k = 0; k < 3; ++k) {
      const int e = E.triangles[i][size_t(k)];
      auto it = disk_vertex.find(e);
      if (it == disk_vertex.end()) it = disk_vertex.emplace(e, disk.add_vertex(to_cgal(E.points[size_t(e)]))).first;
      v[size_t(k)] = it->second;
    }
    disk.add_face(v[0], v[1], v[2]);  // a pinched triangle is left out; D is checked below
  }
  keep_component(disk, nearest_face(disk, seed));
  close_small_holes(disk);
  if (!is_disk(disk)) throw NoFill{"the exterior around a wall bridge is not a disk"};
  return disk;
}

// Tutte's map of a disk onto the unit circle (one-to-one), as a map of the
// points near the disk: each goes to its closest point's image.
class DiskMap {
 public:
  explicit DiskMap(Mesh& disk) : disk_(disk), uv_(disk.add_property_map<VertexIndex, Point_2>("v:uv").first) {
    using Border = SMP::Circular_border_arc_length_parameterizer_3<Mesh>;
    using Tutte = SMP::Barycentric_mapping_parameterizer_3<Mesh, Border>;
    if (SMP::parameterize(disk, Tutte(), PMP::longest_border(disk).first, uv_) != SMP::OK)
      throw NoFill{"the exterior around a wall bridge could not be mapped to a plane"};
    tree_ = std::make_unique<AabbTree>(faces(disk).first, faces(disk).second, disk);
  }
  Point_2 uv(VertexIndex v) const { return uv_[v]; }
  Point_2 operator()(const Vector3d& x) const {
    const auto [p, location] = tree_->closest_point_and_primitive(to_cgal(x));
    const FaceIndex f = location;
    std::array<Vector3d, 3> corner;
    std::array<Point_2, 3> corner_uv;
    int k = 0;
    for (auto v : CGAL::vertices_around_face(disk_.halfedge(f), disk_))
      corner[size_t(k)] = to_eigen(disk_.point(v)), corner_uv[size_t(k)] = uv_[v], ++k;
    const Eigen::Vector3d w = barycentric(corner, to_eigen(p));
    return Point_2(w[0] * corner_uv[0].x() + w[1] * corner_uv[1].x() + w[2] * corner_uv[2].x(),
                   w[0] * corner_uv[0].y() + w[1] * corner_uv[1].y() + w[2] * corner_uv[2].y());
  }

 private:
  Mesh& disk_;
  Mesh::Property_map<VertexIndex, Point_2> uv_;
  std::unique_ptr<AabbTree> tree_;
};

// Step 3b: the patch closing the rims that lie on one disk D (one rim, or
// the two of an annulus round a small branch's origin, whose covered stem
// close_small_holes capped): in D's plane, the rims as constrained polygons
// and D's own vertices more than half a rim edge from them, by constrained
// Delaunay; the triangles inside an odd number of rims, with their new
// vertices added to the shell, turned to match the shell's rims.
std::vector<std::array<VertexIndex, 3>> rim_patch(Shell& s, const std::vector<const Rim*>& rims, Mesh& disk) {
  const DiskMap to_plane(disk);
  Cdt cdt;
  std::map<Cdt::Vertex_handle, VertexIndex> vertex_in_sm;
  std::vector<Vector3d> rim_points;
  size_t rim_length = 0;
  for (const Rim* rim : rims) {
    std::vector<Cdt::Vertex_handle> handles;
    for (auto g : *rim) {
      const VertexIndex v = s.sm.source(g);
      rim_points.push_back(to_eigen(s.sm.point(v)));
      handles.push_back(cdt.insert(to_plane(rim_points.back())));
      vertex_in_sm[handles.back()] = v;
    }
    rim_length += rim->size();
    for (size_t i = 0; i < handles.size(); ++i) cdt.insert_constraint(handles[i], handles[(i + 1) % handles.size()]);
  }
  const size_t rim_vertices = vertex_in_sm.size();
  if (rim_vertices != rim_length) throw NoFill{"two rim vertices of a wall bridge map to one point"};
  const geometry::PointLocator rim_locator(rim_points);
  std::map<Cdt::Vertex_handle, Vector3d> inner_xyz;
  for (auto v : disk.vertices()) {
    const Vector3d x = to_eigen(disk.point(v));
    double d = 0;
    rim_locator.nearest(x, &d);
    if (d > 0.5 * s.target) {
      const auto h = cdt.insert(to_plane.uv(v));
      if (!vertex_in_sm.count(h)) inner_xyz[h] = x;
    }
  }
  if (cdt.number_of_vertices() != rim_vertices + inner_xyz.size())
    throw NoFill{"the rim of a wall bridge crosses itself on the exterior"};
  // The faces inside the rim polygons (odd nesting from the unbounded face).
  std::map<Cdt::Face_handle, int> depth;
  mark_nesting(cdt, depth);
  std::vector<std::array<VertexIndex, 3>> patch;
  for (auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f) {
    if (depth[f] % 2 != 1) continue;
    std::array<VertexIndex, 3> t;
    for (int k = 0; k < 3; ++k) {
      const auto h = f->vertex(k);
      auto it = vertex_in_sm.find(h);
      if (it == vertex_in_sm.end()) it = vertex_in_sm.emplace(h, s.sm.add_vertex(to_cgal(inner_xyz.at(h)))).first;
      t[size_t(k)] = it->second;
    }
    patch.push_back(t);
  }
  // Counter-clockwise in the plane; turned where that runs against the
  // shell's rims (the map keeps orientation, so every rim agrees).
  int along = 0, against = 0;
  for (const Rim* rim : rims) {
    const VertexIndex a = s.sm.source(rim->front()), b = s.sm.target(rim->front());
    bool flip = false;
    for (const auto& t : patch)
      for (int k = 0; k < 3; ++k) flip = flip || (t[size_t(k)] == b && t[size_t((k + 1) % 3)] == a);
    ++(flip ? against : along);
  }
  if (along > 0 && against > 0) throw NoFill{"the rims of a wall bridge on one exterior patch disagree in orientation"};
  if (against > 0)
    for (auto& t : patch) std::swap(t[1], t[2]);
  return patch;
}

// Step 3: every rim closed, with the other rims on its disk, by one patch.
void close_rims(const BridgeFillInput& in, Shell& s) {
  const std::vector<size_t> kept = uncovered_exterior(in, s);
  std::vector<char> closed(s.rims.size(), 0);
  for (size_t i = 0; i < s.rims.size(); ++i) {
    if (closed[i]) continue;
    Mesh disk = exterior_disk(*in.exterior, kept, to_eigen(s.sm.point(s.sm.source(s.rims[i].front()))));
    const AabbTree on_disk(faces(disk).first, faces(disk).second, disk);
    std::vector<const Rim*> group;
    for (size_t j = i; j < s.rims.size(); ++j) {
      const auto seed = s.sm.point(s.sm.source(s.rims[j].front()));
      if (closed[j] || (j > i && on_disk.squared_distance(seed) > 0.25 * s.target * s.target)) continue;
      group.push_back(&s.rims[j]);
      closed[j] = 1;
    }
    for (const auto& t : rim_patch(s, group, disk))
      if (s.sm.add_face(t[0], t[1], t[2]) == Mesh::null_face())
        throw NoFill{"the exterior patch of a wall bridge does not join its shell"};
  }
  if (!CGAL::is_closed(s.sm)) throw NoFill{"the bridge region's shell stays open after its rims were closed"};
}

// Step 4: the new faces evened out (the shell kept), projected back onto
// the exterior; NoFill if the closed shell then intersects itself.
void even_out(const data::PolyData& exterior, Shell& s) {
  Mesh& sm = s.sm;
  const geometry::SurfaceProjector projector(exterior);
  auto edge_fixed = sm.add_property_map<Mesh::Edge_index, bool>("e:fixed", false).first;
  for (auto e : sm.edges()) {
    const auto h = sm.halfedge(e);
    edge_fixed[e] = s.fixed_face[sm.face(h)] || s.fixed_face[sm.face(sm.opposite(h))];
  }
  for (int pass = 0; pass < 2; ++pass) {
    std::vector<FaceIndex> patch;
    for (auto f : sm.faces())
      if (!s.fixed_face[f]) patch.push_back(f);
    PMP::isotropic_remeshing(patch, s.target, sm,
                             PMP::parameters::number_of_iterations(3)
                                 .protect_constraints(true)
                                 .edge_is_constrained_map(edge_fixed)
                                 .vertex_is_constrained_map(s.fixed_vertex));
    for (auto v : sm.vertices())
      if (!s.fixed_vertex[v]) sm.point(v) = to_cgal(projector.closest(to_eigen(sm.point(v))));
  }
  std::vector<std::pair<FaceIndex, FaceIndex>> pairs;
  PMP::self_intersections(sm, std::back_inserter(pairs));
  if (!pairs.empty())
    throw NoFill{"the bridge region's shell intersects itself (" + std::to_string(pairs.size()) + " pairs of triangles)"};
}

// The closed shell for gmsh: node tags (the patches' new vertices numbered
// from `first_tag`, into `out`), coordinates, triangles.
struct TaggedShell {
  std::vector<size_t> node_tags, connectivity;
  std::vector<double> coords;
  long next_tag = 0;
};

// Step 5: tags for the patches' vertices, the patches' triangles into `out`.
TaggedShell tag_shell(const Shell& s, long first_tag, BridgeFill& out) {
  const Mesh& sm = s.sm;
  TaggedShell shell;
  std::vector<long> tag(sm.number_of_vertices() + sm.number_of_removed_vertices(), -1);
  shell.next_tag = first_tag;
  for (auto v : sm.vertices()) {
    if (s.fixed_vertex[v]) {
      tag[size_t(v)] = s.tag_of_vertex[size_t(v)];
    } else {
      tag[size_t(v)] = shell.next_tag++;
      out.new_tags.push_back(tag[size_t(v)]);
      out.new_xyz.push_back(to_eigen(sm.point(v)));
    }
    shell.node_tags.push_back(size_t(tag[size_t(v)]));
    const Vector3d x = to_eigen(sm.point(v));
    shell.coords.insert(shell.coords.end(), {x.x(), x.y(), x.z()});
  }
  for (auto f : sm.faces()) {
    std::array<long, 3> t{};
    int k = 0;
    for (auto v : CGAL::vertices_around_face(sm.halfedge(f), sm)) t[size_t(k++)] = tag[size_t(v)];
    for (long x : t) shell.connectivity.push_back(size_t(x));
    if (!s.fixed_face[f]) out.exterior.push_back(t);
  }
  return shell;
}

// Step 6, one mesher: the volume inside the shell, its triangles kept, in a
// gmsh model of its own; its inner nodes and tets into `out`. Throws gmsh's
// message (a std::string) when it fails.
void mesh_inside(const TaggedShell& shell, const BridgeFillInput& in, int mesher, BridgeFill& out) {
  gmsh::model::add("tunica-bridge");
  gmsh::model::addDiscreteEntity(2, 1);
  gmsh::model::mesh::addNodes(2, 1, shell.node_tags, shell.coords);
  gmsh::model::mesh::addElementsByType(1, 2, {}, shell.connectivity);
  // A volume of the built-in kernel over the discrete shell: gmsh meshes it
  // (a discrete volume it would leave empty) and keeps the shell's triangles.
  const int volume = gmsh::model::geo::addVolume({gmsh::model::geo::addSurfaceLoop({1})});
  gmsh::model::geo::synchronize();
  gmsh::model::mesh::setSizeCallback([&](int, int, double x, double y, double z) { return in.size(Vector3d(x, y, z)); });
  gmsh::option::setNumber("Mesh.Algorithm3D", mesher);
  gmsh::option::setNumber("Mesh.Renumber", 0);  // the shell's node tags are the caller's
  generate_mesh(3);
  gmsh::option::setNumber("Mesh.OptimizeThreshold", 0.3);
  gmsh::model::mesh::optimize("", false, 3, {{3, volume}});
  {  // boundary recovery may insert Steiner points into the shell: not ours to keep
    std::vector<size_t> shell_tags, etags, enodes;
    std::vector<double> shell_xyz, params;
    gmsh::model::mesh::getNodes(shell_tags, shell_xyz, params, 2, 1, false, false);
    gmsh::model::mesh::getElementsByType(2, etags, enodes, 1);
    if (shell_tags.size() != shell.node_tags.size() || enodes.size() != shell.connectivity.size())
      throw std::string("the shell's mesh was changed");
  }
  std::vector<size_t> inner_tags, etags, enodes;
  std::vector<double> inner_xyz, params;
  gmsh::model::mesh::getNodes(inner_tags, inner_xyz, params, 3, volume, false, false);
  gmsh::model::mesh::getElementsByType(4, etags, enodes, volume);
  if (enodes.empty()) throw std::string("no tetrahedra");
  std::unordered_map<size_t, long> renamed;
  long inner = shell.next_tag;
  for (size_t i = 0; i < inner_tags.size(); ++i) {
    renamed[inner_tags[i]] = inner;
    out.new_tags.push_back(inner++);
    out.new_xyz.emplace_back(inner_xyz[3 * i], inner_xyz[3 * i + 1], inner_xyz[3 * i + 2]);
  }
  for (size_t e = 0; e + 3 < enodes.size(); e += 4) {
    std::array<long, 4> t{};
    for (size_t k = 0; k < 4; ++k) {
      const auto it = renamed.find(enodes[e + k]);
      t[k] = it != renamed.end() ? it->second : long(enodes[e + k]);
    }
    out.tets.push_back(t);
  }
  // In the order of their sorted nodes: gmsh's optimizer leaves its own.
  std::sort(out.tets.begin(), out.tets.end(),
            [](const auto& a, const auto& b) { return sorted_nodes(a) < sorted_nodes(b); });
}

// Step 6: by gmsh's Delaunay (reproducible, as the volumes: gmsh_model.cpp),
// else by HXT; the caller's gmsh model and options restored.
void mesh_volume(const TaggedShell& shell, const BridgeFillInput& in, BridgeFill& out) {
  std::string previous;
  gmsh::model::getCurrent(previous);
  double renumber = 1, algorithm = 10;
  gmsh::option::getNumber("Mesh.Renumber", renumber);
  gmsh::option::getNumber("Mesh.Algorithm3D", algorithm);
  auto restore = [&] {
    gmsh::model::mesh::removeSizeCallback();
    gmsh::option::setNumber("Mesh.Renumber", renumber);
    gmsh::option::setNumber("Mesh.Algorithm3D", algorithm);
    gmsh::model::remove();
    gmsh::model::setCurrent(previous);
  };
  std::string failure;
  for (const int mesher : {1, 10}) {
    BridgeFill volume = out;
    try {
      mesh_inside(shell, in, mesher, volume);
      restore();
      out = std::move(volume);
      return;
    } catch (const std::string& e) {
      restore();
      failure = "gmsh could not mesh the bridge region: " + e;
    }
  }
  throw NoFill{failure};
}

}  // namespace

BridgeFill fill_bridge(const BridgeFillInput& in) {
  BridgeFill out;
  try {
    Shell shell;
    open_shell(in, shell);
    close_rims(in, shell);
    out.rims = int(shell.rims.size());
    even_out(*in.exterior, shell);
    const TaggedShell tagged = tag_shell(shell, in.first_tag, out);
    mesh_volume(tagged, in, out);
  } catch (const NoFill& e) {
    out.failure = e.why;
  }
  return out;
}

}  // namespace tunica::mesh
