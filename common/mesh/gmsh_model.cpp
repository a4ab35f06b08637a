// Step 3 of the mesher (mesher_steps.hpp): the gmsh model, from the
// classified input surfaces to the volume meshes.
#include <gmsh.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "core/constants.hpp"
#include "core/error.hpp"
#include "mesh/gmsh_generate.hpp"
#include "mesh/mesher_steps.hpp"
#include "mesh/tet_primitives.hpp"

namespace tunica::mesh {
namespace geo = gmsh::model::geo;
using Eigen::Vector3d;

namespace {

std::vector<size_t> entity_nodes(int dim, int tag, std::vector<double>& coords) {
  std::vector<size_t> tags;
  std::vector<double> params;
  gmsh::model::mesh::getNodes(tags, coords, params, dim, tag, true, false);
  return tags;
}

// The triangles of face `wall_id` of `s` as discrete surface `tag`, its
// nodes tagged offset + 1, ...; turned over where sign < 0.
void add_discrete_surface(int tag, const data::PolyData& s, const std::vector<int>& ids, int wall_id, size_t offset,
                          double sign) {
  gmsh::model::addDiscreteEntity(2, tag);
  std::vector<size_t> node_tags, tri_nodes;
  std::vector<double> coords;
  std::vector<char> used(s.points.size(), 0);
  for (size_t i = 0; i < s.triangles.size(); ++i)
    if (ids[i] == wall_id) {
      auto t = s.triangles[i];
      if (sign < 0) std::swap(t[1], t[2]);
      for (int v : t) used[size_t(v)] = 1, tri_nodes.push_back(offset + size_t(v) + 1);
    }
  for (size_t v = 0; v < s.points.size(); ++v)
    if (used[v]) {
      node_tags.push_back(offset + v + 1);
      for (int k = 0; k < 3; ++k) coords.push_back(s.points[v][k]);
    }
  gmsh::model::mesh::addNodes(2, tag, node_tags, coords);
  gmsh::model::mesh::addElementsByType(tag, 2, {}, tri_nodes);
}

// Per cap, the open boundary curves of `surfaces` on its plane.
std::vector<std::vector<int>> cap_rims(const std::vector<int>& surfaces, const std::vector<SurfaceFace>& caps,
                                       const std::string& file) {
  gmsh::vectorpair dt, boundary;
  for (int s : surfaces) dt.push_back({2, s});
  gmsh::model::getBoundary(dt, boundary, true, false, false);
  std::vector<std::vector<int>> per_cap(caps.size());
  for (auto [d, c] : boundary) {
    double dist = 0;
    const size_t k = nearest_cap(caps, entity_centroid(1, std::abs(c)), &dist);
    if (dist > 0.25 * caps[k].radius)
      throw InputError(file, "curve " + std::to_string(c),
                       "an open rim of the wall lies on no cap plane (nearest: " + caps[k].name + ")");
    per_cap[k].push_back(std::abs(c));
  }
  for (size_t k = 0; k < caps.size(); ++k)
    if (per_cap[k].empty()) throw InputError(file, "face " + caps[k].name, "no wall rim on cap " + caps[k].name);
  return per_cap;
}

// Patches of at most this many triangles: gmsh parametrizes each patch by
// one map, whose cost grows faster than its size (the demo's 95k-triangle
// lumen at coarse: 46.6 s as one patch (gmsh's default bound 250k), 6.1 s at
// 20k, 2.9 s at 5k; the same mesh within 0.3 % of the tets, smallest angles
// 8.0 / 8.7 / 8.6 deg).
constexpr double kReparamTriangles = 10000;

}  // namespace

Vector3d entity_centroid(int dim, int tag) {
  std::vector<double> c;
  const auto tags = entity_nodes(dim, tag, c);
  Vector3d m = Vector3d::Zero();
  for (size_t i = 0; i < tags.size(); ++i) m += Vector3d(c[3 * i], c[3 * i + 1], c[3 * i + 2]);
  return tags.empty() ? Vector3d(NAN, NAN, NAN) : Vector3d(m / double(tags.size()));
}

ModelEntities classify_surfaces(const MesherInput& in, bool gmsh_wall) {
  gmsh::option::setNumber("Geometry.ExtrudeReturnLateralEntities", 0);
  ModelEntities model;
  model.gmsh_wall = gmsh_wall;
  // Lumen wall (node tags 1..) and exterior wall.
  const size_t ext_offset = in.lumen.points.size();
  std::string last_error;
  bool classified = false;
  for (double angle : {40.0, 20.0, 60.0, 80.0}) {
    gmsh::clear();
    gmsh::model::add("tunica-mesh");
    add_discrete_surface(1, in.lumen, in.surfaces.lumen_ids, in.surfaces.lumen_wall->id, 0, in.sign_lumen);
    if (gmsh_wall)
      add_discrete_surface(2, in.exterior, in.surfaces.exterior_ids, find_face(in.exterior_faces, "wall")->id,
                           ext_offset, in.sign_exterior);
    try {
      gmsh::option::setNumber("Mesh.ReparamMaxTriangles", kReparamTriangles);
      gmsh::model::mesh::classifySurfaces(angle * kPi / 180.0, true, true, kPi);
      gmsh::model::mesh::createGeometry();
      classified = true;
      break;
    } catch (const std::string& e) {
      last_error = e;
    }
  }
  if (!classified)
    throw NumericalError("surface classification", NAN, "gmsh createGeometry failed at every angle: " + last_error,
                         "check the input surfaces for folds or self-intersections");
  // Sort the classified surfaces by a vote over the original node tags.
  gmsh::vectorpair surfaces;
  gmsh::model::getEntities(surfaces, 2);
  for (auto [d, t] : surfaces) {
    std::vector<double> c;
    long votes = 0;
    for (size_t n : entity_nodes(2, t, c)) votes += n <= ext_offset ? 1 : -1;
    (votes > 0 ? model.lumen_surfaces : model.exterior_surfaces).push_back(t);
  }
  if (model.lumen_surfaces.empty())
    throw NumericalError("surface classification", NAN, "no lumen surface after classification");
  if (gmsh_wall && model.exterior_surfaces.empty())
    throw NumericalError("surface classification", NAN, "no exterior surface after classification");
  model.lumen_rims = cap_rims(model.lumen_surfaces, in.caps(), in.lumen_file);
  if (gmsh_wall) {
    std::vector<SurfaceFace> exterior_caps;
    for (const auto& c : in.caps()) exterior_caps.push_back(*find_face(in.exterior_faces, c.name));
    model.exterior_rims = cap_rims(model.exterior_surfaces, exterior_caps, in.exterior_file);
  }
  return model;
}

namespace {

// gmsh's scale of a boundary layer that follows the local radius: a scalar
// view of r / r_ref per lumen triangle; -1 for a uniform layer.
int boundary_layer_scale_view(const MesherInput& in, const FsiMesh& plan, const std::vector<double>& radii) {
  if (!plan.bl_scaled) return -1;
  const int view = gmsh::view::add("boundary-layer scale");
  std::vector<double> data;
  const auto& P = in.lumen_wall.points;
  for (const auto& t : in.lumen_wall.triangles) {
    for (int c = 0; c < 3; ++c)
      for (int v : t) data.push_back(P[size_t(v)][c]);
    for (int v : t) data.push_back(radii[size_t(v)] / plan.bl_reference_radius);
  }
  gmsh::view::addListData(view, "ST", int(in.lumen_wall.triangles.size()), data);
  return gmsh::view::getIndex(view);
}

// The layer inward (negative heights along outward normals) and the core
// inside its top, closed by a planar cap per rim.
void add_layer_and_core(const MesherInput& in, const FsiMesh& plan, const std::vector<double>& radii,
                        ModelEntities& model) {
  gmsh::vectorpair sources, extruded;
  for (int s : model.lumen_surfaces) sources.push_back({2, s});
  std::vector<double> cumulative;
  double acc = 0;
  for (double h : plan.heights) acc += h, cumulative.push_back(-acc);
  geo::extrudeBoundaryLayer(sources, extruded, std::vector<int>(plan.heights.size(), 1), cumulative, true, false,
                            boundary_layer_scale_view(in, plan, radii));
  for (auto [d, t] : extruded) {
    if (d == 2) model.layer_top.push_back(t);
    if (d == 3) model.layer_volumes.push_back(t);
  }
  geo::synchronize();
  gmsh::vectorpair top_dt, top_boundary;
  for (int t : model.layer_top) top_dt.push_back({2, t});
  gmsh::model::getBoundary(top_dt, top_boundary, true, false, false);
  std::vector<int> top_curves, loops;
  for (auto [d, c] : top_boundary) top_curves.push_back(std::abs(c));
  geo::addCurveLoops(top_curves, loops);
  if (loops.size() != in.caps().size())
    throw NumericalError("boundary layer", double(loops.size()),
                         "the top of the boundary layer has " + std::to_string(loops.size()) + " rims for " +
                             std::to_string(in.caps().size()) + " caps");
  std::vector<int> core_shell = model.layer_top;
  for (int l : loops) core_shell.push_back(geo::addPlaneSurface({l}));
  model.core = geo::addVolume({geo::addSurfaceLoop(core_shell)});
}

}  // namespace

void add_volumes(const MesherInput& in, const FsiMesh& plan, const std::vector<double>& radii, ModelEntities& model) {
  add_layer_and_core(in, plan, radii, model);
  const auto& caps = in.caps();
  model.annular.assign(caps.size(), -1);
  if (model.gmsh_wall) {  // annular caps and the wall volume
    std::vector<int> shell = model.exterior_surfaces;
    shell.insert(shell.end(), model.lumen_surfaces.begin(), model.lumen_surfaces.end());
    for (size_t k = 0; k < caps.size(); ++k) {
      std::vector<int> outer, inner;
      geo::addCurveLoops(model.exterior_rims[k], outer);
      geo::addCurveLoops(model.lumen_rims[k], inner);
      if (outer.size() != 1 || inner.size() != 1)
        throw InputError(in.exterior_file, "face " + caps[k].name, "the rims of cap " + caps[k].name + " do not close");
      model.annular[k] = geo::addPlaneSurface({outer[0], inner[0]});
      shell.push_back(model.annular[k]);
    }
    model.wall_volume = geo::addVolume({geo::addSurfaceLoop(shell)});
  }
  geo::synchronize();
}

void mesh_volumes(const ModelEntities& model, const SizeField& sizes, const FsiMesh& plan, int interface_algorithm) {
  // Sizes per entity: the interface takes the finer (wall) size so that the
  // wall gets its elements across; the fluid core grades out from it.
  const std::set<int> interface_tags(model.lumen_surfaces.begin(), model.lumen_surfaces.end());
  std::set<int> wall_tags(model.exterior_surfaces.begin(), model.exterior_surfaces.end());
  wall_tags.insert(model.annular.begin(), model.annular.end());
  gmsh::model::mesh::setSizeCallback([&](int dim, int tag, double x, double y, double z) {
    SizeRegion region = SizeRegion::fluid;
    if (dim < 2 || (dim == 2 && interface_tags.count(tag))) region = SizeRegion::interface;
    else if ((dim == 2 && wall_tags.count(tag)) || (dim == 3 && tag == model.wall_volume)) region = SizeRegion::wall;
    return sizes.size(Vector3d(x, y, z), region);
  });
  gmsh::option::setNumber("Mesh.MeshSizeMax", plan.size);
  gmsh::option::setNumber("Mesh.MeshSizeMin", 0.5 * plan.min_size);
  // Sizes come from the callback alone: extending the fine interface size
  // into the core would fill the whole lumen at the wall size.
  gmsh::option::setNumber("Mesh.MeshSizeExtendFromBoundary", 0);
  // gmsh's Delaunay (1) by default: the same input gives the same mesh. HXT
  // (10) is faster on large meshes but not reproducible (its refinement's
  // points differ from run to run on one thread, whatever the heap: 25156
  // to 25280 fluid tets on the wave tube at 0.1 cm). Either is followed by
  // gmsh's optimizer and our node relocation: the smallest angles of the
  // shipped cases stay above the floor with both (docs/reliability.md), the
  // volume step 13 % slower with Delaunay (bench/mesh-cost.sh).
  gmsh::option::setNumber("Mesh.Algorithm3D", plan.volume_mesher == "hxt" ? 10 : 1);
  for (int s : model.lumen_surfaces) gmsh::model::mesh::setAlgorithm(2, s, interface_algorithm);
  generate_mesh(3);
  // Gmsh's own optimizer (node relocation and swaps on tets under quality
  // 0.3) over the Delaunay volumes: HXT's output differs with the CPU's libm
  // (glibc picks FMA variants at run time), and at parallel-branches' wall
  // crotch its worst tet ranged 5.06-5.69 deg over CPU feature sets here
  // (under 2.8 on CI's machine); after this, 5.56-5.65, for a second or two.
  gmsh::vectorpair volumes = {{3, model.core}};
  if (model.gmsh_wall) volumes.push_back({3, model.wall_volume});
  gmsh::option::setNumber("Mesh.OptimizeThreshold", 0.3);
  gmsh::model::mesh::optimize("", false, 3, volumes);
  gmsh::model::mesh::removeSizeCallback();
}

namespace {

// The tets of gmsh volume `volume` into `raw`, its prisms split in three,
// in the order of their sorted node tags: gmsh's optimizer leaves its
// elements in an order of its own, which differs between two runs (two tets
// of curved-tube swapped), and the numbering written follows this order.
void collect_volume(int volume, int region, RawMesh& raw) {
  const size_t first = raw.tets.size();
  std::vector<int> types;
  std::vector<std::vector<size_t>> etags, enodes;
  gmsh::model::mesh::getElements(types, etags, enodes, 3, volume);
  for (size_t i = 0; i < types.size(); ++i) {
    const auto& n = enodes[i];
    if (types[i] == 4) {
      for (size_t e = 0; e + 3 < n.size(); e += 4)
        raw.tets.push_back({{long(n[e]), long(n[e + 1]), long(n[e + 2]), long(n[e + 3])}, region, false});
    } else if (types[i] == 6) {
      for (size_t e = 0; e + 5 < n.size(); e += 6) {
        ++raw.prisms;
        for (const auto& t : split_prism({long(n[e]), long(n[e + 1]), long(n[e + 2]), long(n[e + 3]), long(n[e + 4]),
                                          long(n[e + 5])}))
          raw.tets.push_back({t, region, true});
      }
    } else {
      throw NumericalError("volume meshing", double(types[i]),
                           "gmsh produced elements of type " + std::to_string(types[i]) + " in volume " +
                               std::to_string(volume) + "; only tetrahedra and prisms are handled");
    }
  }
  std::sort(raw.tets.begin() + long(first), raw.tets.end(),
            [](const RawTet& a, const RawTet& b) { return sorted_nodes(a.n) < sorted_nodes(b.n); });
}

}  // namespace

// gmsh's nodes rounded to a grid of 2^-40 of the model's extent (5e-12 of
// it, far below any element): two runs on the same input give nodes that
// differ in their last bits (the boundary layer's extruded rim curves, whose
// normals gmsh sums in an order of its own: 9 coordinates by 1e-16 on the
// wave tube), and the mesh written must be the same bytes (docs/reliability.md).
RawMesh collect_tets(const ModelEntities& model) {
  RawMesh raw;
  std::vector<size_t> tags;
  std::vector<double> coords, params;
  gmsh::model::mesh::getNodes(tags, coords, params, -1, -1, false, false);
  double extent = 0;
  for (double c : coords) extent = std::max(extent, std::abs(c));
  const int exponent = std::ilogb(extent > 0 ? extent : 1.0) - 40;
  for (double& c : coords) c = std::ldexp(std::nearbyint(std::ldexp(c, -exponent)), exponent);
  for (size_t i = 0; i < tags.size(); ++i)
    raw.position[tags[i]] = Vector3d(coords[3 * i], coords[3 * i + 1], coords[3 * i + 2]);
  for (int v : model.layer_volumes) collect_volume(v, 1, raw);
  collect_volume(model.core, 1, raw);
  if (model.gmsh_wall) collect_volume(model.wall_volume, 2, raw);
  return raw;
}

}  // namespace tunica::mesh
