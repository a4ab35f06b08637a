#include "mesh/fsi_mesher.hpp"
#include "core/constants.hpp"

#include <gmsh.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <map>
#include <memory>
#include <optional>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "core/error.hpp"
#include "fem/tetrahedron.hpp"
#include "core/gmsh_session.hpp"
#include "core/step_log.hpp"
#include "core/progress.hpp"
#include "geometry/surface_ops.hpp"
#include "mesh/bridge_fill.hpp"
#include "mesh/gmsh_generate.hpp"
#include "mesh/input_surfaces.hpp"
#include "mesh/node_relocation.hpp"
#include "mesh/wall_refinement.hpp"
#include "mesh/quality.hpp"
#include "mesh/wall_extrusion.hpp"

namespace tunica::mesh {
namespace geo = gmsh::model::geo;
using Eigen::Vector3d;

namespace {

using Tri = std::array<long, 3>;
Tri sorted(Tri t) {
  std::sort(t.begin(), t.end());
  return t;
}

std::vector<size_t> entity_nodes(int dim, int tag, std::vector<double>& coords) {
  std::vector<size_t> tags;
  std::vector<double> params;
  gmsh::model::mesh::getNodes(tags, coords, params, dim, tag, true, false);
  return tags;
}

Vector3d centroid_of(int dim, int tag) {
  std::vector<double> c;
  const auto tags = entity_nodes(dim, tag, c);
  Vector3d m = Vector3d::Zero();
  for (size_t i = 0; i < tags.size(); ++i) m += Vector3d(c[3 * i], c[3 * i + 1], c[3 * i + 2]);
  return tags.empty() ? Vector3d(NAN, NAN, NAN) : Vector3d(m / double(tags.size()));
}

// The acceptance floor of issue 4.
constexpr double kMinDihedralDeg = 5;
// The fluid's tets worked on by node relocation: only those near the floor,
// so that a boundary layer of ordinary quality keeps its heights exactly.
constexpr double kFluidRelocationDeg = 7;

double smallest_dihedral(const FsiMesh& m) {
  double worst = 180;
  for (const auto& t : m.tets)
    worst = std::min(worst, min_dihedral_deg(m.nodes[size_t(t[0])], m.nodes[size_t(t[1])], m.nodes[size_t(t[2])],
                                             m.nodes[size_t(t[3])]));
  return worst;
}

// The worst tets of a region lifted by moving its nodes (node_relocation.hpp):
// nodes inside the region freely, exterior nodes along the exterior (the wall);
// nodes on any other tagged face (interface, caps) and nodes the other region
// uses stay, so the shared lumen surface and the planar caps are untouched.
// The fluid's layer nodes move too: at a flow divider whose crest is about an
// element wide the layer's columns lean (at parallel-branches' 60 deg from
// the normal) and split into slivers; only tets under `target_deg` are worked on.
void relocate_region_nodes(FsiMesh& m, int region, const geometry::SurfaceProjector* exterior, double target_deg) {
  std::vector<NodeFreedom> freedom(m.nodes.size(), NodeFreedom::fixed);
  std::vector<std::array<int, 4>> tets;
  for (size_t t = 0; t < m.tets.size(); ++t)
    if (m.region[t] == region) {
      tets.push_back(m.tets[t]);
      for (int v : m.tets[t]) freedom[size_t(v)] = NodeFreedom::free;
    }
  if (tets.empty()) return;
  auto on_exterior = [&](size_t f) { return exterior && m.face_names[size_t(m.face_tag[f] - 1)] == "exterior"; };
  for (size_t f = 0; f < m.faces.size(); ++f)
    if (on_exterior(f))
      for (int v : m.faces[f])
        if (freedom[size_t(v)] == NodeFreedom::free) freedom[size_t(v)] = NodeFreedom::on_surface;
  for (size_t f = 0; f < m.faces.size(); ++f)
    if (!on_exterior(f))
      for (int v : m.faces[f]) freedom[size_t(v)] = NodeFreedom::fixed;
  for (size_t t = 0; t < m.tets.size(); ++t)
    if (m.region[t] != region)
      for (int v : m.tets[t]) freedom[size_t(v)] = NodeFreedom::fixed;
  RelocationOptions options;
  options.target_deg = target_deg;
  const auto r = relocate_nodes(
      m.nodes, tets, freedom, [&](int, const Vector3d& x) { return exterior->closest(x); }, options);
  if (r.bad_before > 0)
    log_info(std::string(region == 1 ? "fluid" : "wall") + " node relocation: smallest dihedral angle " +
             std::to_string(r.before_deg) + " -> " + std::to_string(r.after_deg) + " deg; tets under " +
             std::to_string(int(target_deg)) + " deg " + std::to_string(r.bad_before) + " -> " +
             std::to_string(r.bad_after) + " (" + std::to_string(r.moves) + " moves)");
}

struct RawTet {
  std::array<long, 4> n;  // gmsh node tags
  int region;
  bool prism;  // one of the 3 tets of a split prism
};

// The wall in `layers` layers over the triangles of the lumen surfaces (the
// interface), each turned away from the fluid tet it bounds.
WallExtrusion extrude_wall_layers(const std::vector<RawTet>& raw, const std::vector<int>& lumen_surfaces,
                                  const std::map<size_t, Vector3d>& position, const data::PolyData& lumen_wall,
                                  const data::PolyData& exterior_wall, const std::vector<SurfaceFace>& caps, int layers) {
  WallExtrusionInput in;
  std::map<Tri, long> opposite;  // interface triangle -> the fluid node opposite it
  for (int s : lumen_surfaces) {
    std::vector<size_t> etags, enodes;
    gmsh::model::mesh::getElementsByType(2, etags, enodes, s);
    for (size_t e = 0; e + 2 < enodes.size(); e += 3) {
      const Tri t = {long(enodes[e]), long(enodes[e + 1]), long(enodes[e + 2])};
      in.triangles.push_back(t);
      opposite[sorted(t)] = -1;
    }
  }
  for (const auto& r : raw) {
    if (r.region != 1) continue;
    for (int k = 0; k < 4; ++k) {
      const auto it = opposite.find(sorted({r.n[size_t((k + 1) % 4)], r.n[size_t((k + 2) % 4)], r.n[size_t((k + 3) % 4)]}));
      if (it != opposite.end()) it->second = r.n[size_t(k)];
    }
  }
  std::set<long> nodes;
  for (auto& t : in.triangles) {
    const long o = opposite.at(sorted(t));
    if (o < 0) throw NumericalError("wall extrusion", NAN, "an interface triangle bounds no fluid tetrahedron");
    const Vector3d &a = position.at(size_t(t[0])), &b = position.at(size_t(t[1])), &c = position.at(size_t(t[2]));
    if ((b - a).cross(c - a).dot(position.at(size_t(o)) - a) > 0) std::swap(t[1], t[2]);
    nodes.insert(t.begin(), t.end());
  }
  for (long v : nodes) in.node_tags.push_back(v), in.node_xyz.push_back(position.at(size_t(v)));
  in.exterior = &exterior_wall;
  in.lumen = &lumen_wall;
  in.caps = caps;
  in.layers = layers;
  in.first_tag = long(position.rbegin()->first) + 1;
  in.bridges = true;
  return extrude_wall(in);
}

}  // namespace

// Default first-layer height over the element size (see build_fsi_mesh).
constexpr double kFirstLayerShare = 0.25;

FsiMesh build_fsi_mesh(const data::PolyData& lumen, const std::vector<SurfaceFace>& lumen_faces,
                       const std::string& lumen_file, const data::PolyData& exterior,
                       const std::vector<SurfaceFace>& exterior_faces, const std::string& exterior_file,
                       const MeshOptions& options) {
  const bool wall = !options.lumen_only;
  // 1. Check the input surfaces.
  auto step = StepLog::mark("checks of the input surfaces");
  const InputSurfaces input = check_input_surfaces(lumen, lumen_faces, lumen_file, exterior, exterior_faces,
                                                    exterior_file, wall);
  const std::vector<int>& lumen_ids = input.lumen_ids;
  const std::vector<int>& exterior_ids = input.exterior_ids;
  const SurfaceFace* lumen_wall = input.lumen_wall;
  const std::vector<SurfaceFace>& caps = input.caps;
  double r_min = INFINITY;
  for (const auto& c : caps)
    r_min = std::min(r_min, c.radius);

  FsiMesh result;
  if (options.layers < 1) throw InputError("--layers", "", "at least one boundary layer is needed");
  if (!(options.ratio > 0 && options.ratio <= 1)) throw InputError("--ratio", "", "the layer ratio must be in (0, 1]");
  if (!(options.size > 0) && !(options.relative_size > 0))
    throw InputError("--relative-size", "", "the relative element size must be positive");
  result.wall_elements = wall ? options.wall_elements : 0;

  const double sign_lumen = enclosed_volume(lumen) > 0 ? 1 : -1;  // outward normals wanted
  const double sign_ext = wall && enclosed_volume(exterior) < 0 ? -1 : 1;
  // The size field: local radius and wall thickness measured on the wall faces.
  auto wall_faces = [](const data::PolyData& s, int id, double sign) {
    data::PolyData w = geometry::face_subset(s, id);
    if (sign < 0)
      for (auto& t : w.triangles) std::swap(t[1], t[2]);
    return w;
  };
  const data::PolyData lumen_wall_faces = wall_faces(lumen, lumen_wall->id, sign_lumen);
  const data::PolyData ext_wall_faces =
      wall ? wall_faces(exterior, find_face(exterior_faces, "wall")->id, sign_ext) : data::PolyData{};
  // Elements across the wall: n extruded layers (wall_extrusion.hpp), or,
  // where the extrusion fails, a Delaunay wall at the size that gives them.
  bool extrude = wall;
  const auto exterior_projector =
      wall ? std::make_unique<const geometry::SurfaceProjector>(ext_wall_faces) : nullptr;
  auto size_field = [&] {
    return std::make_unique<const SizeField>(lumen_wall_faces, ext_wall_faces,
                                             SizeRule{options.size, options.relative_size, options.min_size, options.max_size,
                                                      result.wall_elements, extrude});
  };
  step.then("size field (local radius, wall thickness)");
  auto sizes_ptr = size_field();
  const SizeField* sizes = sizes_ptr.get();
  result.size = sizes->max_size(), result.min_size = sizes->min_size();
  // The layer next to the wall is split into tets whose smallest dihedral
  // angle falls with h_1 / s (s the triangle size): below about 0.15 it drops
  // under 5 degrees, and gmsh's triangles near a junction run larger than the
  // size asked, so the default keeps h_1 >= kFirstLayerShare s. A relative thickness
  // follows the local radius (gmsh scales the extrusion by a view), so thin
  // and thick branches get the same layer in radii.
  const double first_share = layer_heights(options.layers, options.ratio, 1.0).front();
  const std::vector<double> radii = sizes->radii();
  result.bl_reference_radius = *std::min_element(radii.begin(), radii.end());
  if (options.bl_thickness > 0) {
    result.bl_thickness = options.bl_thickness;
  } else {
    double relative = options.bl_relative;
    if (!(relative > 0))
      relative = options.size > 0 ? std::max(0.15, kFirstLayerShare * options.size / first_share / result.bl_reference_radius)
                                  : std::max(0.15, kFirstLayerShare * options.relative_size / first_share);
    if (options.size > 0) {  // absolute sizes: a uniform layer, sized at the thinnest place
      result.bl_thickness = relative * result.bl_reference_radius;
    } else {
      if (relative >= 0.5)
        throw InputError(lumen_file, "mesh.bl_thickness",
                         "a boundary layer of " + std::to_string(relative) + " local radii leaves no core");
      result.bl_scaled = true;
      result.bl_thickness = relative * result.bl_reference_radius;
    }
  }
  result.heights = layer_heights(options.layers, options.ratio, result.bl_thickness);
  const size_t thinnest = size_t(std::min_element(radii.begin(), radii.end()) - radii.begin());
  result.min_local_radius = radii[thinnest];
  result.max_local_radius = *std::max_element(radii.begin(), radii.end());
  result.radius_source = sizes->radius_from_contours() ? "contours" : "rays";
  if (!result.bl_scaled && result.bl_thickness >= 0.5 * result.min_local_radius) {
    const Vector3d& x = lumen_wall_faces.points[thinnest];
    std::ostringstream where;
    where << "the wall near (" << x.x() << ", " << x.y() << ", " << x.z() << "), nearest cap "
          << caps[nearest_cap(caps, x)].name;
    throw InputError(lumen_file, where.str(),
                     "boundary layer of " + std::to_string(result.bl_thickness) +
                         " cm is thicker than half the local radius there (" + std::to_string(result.min_local_radius) +
                         " cm)");
  }

  step.close();
  core::GmshSession session;
  // A thick layer can cross itself where the wall is concave toward the lumen
  // (gmsh's 3D mesher then reports intersecting facets): retry with thinner ones.
  // The interface by MeshAdapt first: gmsh's default Frontal-Delaunay meshes
  // the reparametrized patches in their planes and leaves needles along the
  // patch seams (8.6 deg on curved-tube), which the layer stretches into 4-5
  // degree tets at its top; MeshAdapt improves in 3D (29.7 deg there). Where
  // MeshAdapt's mesh still gives tets under kMinDihedralDeg (sheared layer
  // prisms at a sharp flow divider: 2.8 deg on parallel-branches, where
  // Frontal-Delaunay gives 6.3), the other mesher is tried and the better kept.
  constexpr int kMeshAdapt = 1, kFrontalDelaunay = 6;
  constexpr double kReparamTriangles = 10000;
  int interface_algorithm = kMeshAdapt;
  std::optional<FsiMesh> best;
  constexpr int kQualityTries = 4;
  int quality_tries = 0;
  FsiMesh blank = result;
  for (int attempt = 0;;) {
    result = blank;
    if (attempt > 0) {
      result.bl_thickness = blank.bl_thickness * std::pow(0.5, attempt);
      result.heights = layer_heights(options.layers, options.ratio, result.bl_thickness);
    }
    // The volumes gmsh meshes: the wall only when it is not extruded.
    const bool gmsh_wall = wall && !extrude;
    result.wall_mesh = !wall ? "" : extrude ? "layers" : "delaunay";
    result.wall_layers = sizes->wall_layers();
    try {
      gmsh::option::setNumber("Geometry.ExtrudeReturnLateralEntities", 0);
      // 2. The discrete model: lumen wall (node tags 1..) and exterior wall.
      const size_t ext_offset = lumen.points.size();
      std::vector<int> lumen_surfaces, ext_surfaces;
      const std::vector<double> angles = {40, 20, 60, 80};
      std::string last_error;
      bool classified = false;
      auto phase = StepLog::mark("surface classification (gmsh)");
      for (double angle : angles) {
        gmsh::clear();
        gmsh::model::add("tunica-mesh");
        auto add_surface = [&](int tag, const data::PolyData& s, const std::vector<int>& ids, int wall_id,
                               size_t offset, double sign) {
          gmsh::model::addDiscreteEntity(2, tag);
          std::vector<size_t> node_tags, tri_nodes, tri_tags;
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
        };
        add_surface(1, lumen, lumen_ids, lumen_wall->id, 0, sign_lumen);
        if (gmsh_wall)
          add_surface(2, exterior, exterior_ids, find_face(exterior_faces, "wall")->id, ext_offset, sign_ext);
        try {
          // Patches of at most kReparamTriangles: gmsh parametrizes each
          // patch by one map, whose cost grows faster than its size (the
          // demo's 95k-triangle lumen at coarse: 46.6 s as one patch (gmsh's
          // default bound 250k), 6.1 s at 20k, 2.9 s at 5k; the same mesh
          // within 0.3 % of the tets, smallest angles 8.0 / 8.7 / 8.6 deg).
          gmsh::option::setNumber("Mesh.ReparamMaxTriangles", kReparamTriangles);
          gmsh::model::mesh::classifySurfaces(angle * kPi / 180.0, true, true, kPi);
          gmsh::model::mesh::createGeometry();
          classified = true;
        } catch (const std::string& e) {
          last_error = e;
          continue;
        }
        break;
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
        (votes > 0 ? lumen_surfaces : ext_surfaces).push_back(t);
      }
      if (lumen_surfaces.empty()) throw NumericalError("surface classification", NAN, "no lumen surface after classification");
      if (gmsh_wall && ext_surfaces.empty()) throw NumericalError("surface classification", NAN, "no exterior surface after classification");

      // Rim curves per cap.
      auto rims = [&](const std::vector<int>& surfs, const std::vector<SurfaceFace>& cap_faces,
                      const std::string& file) {
        gmsh::vectorpair dt, bnd;
        for (int s : surfs) dt.push_back({2, s});
        gmsh::model::getBoundary(dt, bnd, true, false, false);
        std::vector<std::vector<int>> per_cap(caps.size());
        for (auto [d, c] : bnd) {
          double dist = 0;
          const size_t k = nearest_cap(cap_faces, centroid_of(1, std::abs(c)), &dist);
          if (dist > 0.25 * cap_faces[k].radius)
            throw InputError(file, "curve " + std::to_string(c),
                             "an open rim of the wall lies on no cap plane (nearest: " + cap_faces[k].name + ")");
          per_cap[k].push_back(std::abs(c));
        }
        for (size_t k = 0; k < caps.size(); ++k)
          if (per_cap[k].empty()) throw InputError(file, "face " + cap_faces[k].name, "no wall rim on cap " + cap_faces[k].name);
        return per_cap;
      };
      const auto lumen_rims = rims(lumen_surfaces, caps, lumen_file);
      std::vector<SurfaceFace> ext_caps;
      for (const auto& c : caps) ext_caps.push_back(*find_face(exterior_faces.empty() ? caps : exterior_faces, c.name));
      std::vector<std::vector<int>> ext_rims;
      if (gmsh_wall) ext_rims = rims(ext_surfaces, ext_caps, exterior_file);

      // 3. Boundary layer, inward (negative heights along outward normals).
      phase.then("boundary layer, core and volume meshes (gmsh)");
      gmsh::vectorpair sources, extruded;
      for (int s : lumen_surfaces) sources.push_back({2, s});
      std::vector<double> cumulative;
      double acc = 0;
      for (double h : result.heights) acc += h, cumulative.push_back(-acc);
      int view_index = -1;
      if (result.bl_scaled) {  // scalar view: local radius / reference radius, per lumen triangle
        const int view = gmsh::view::add("boundary-layer scale");
        std::vector<double> data;
        const auto& P = lumen_wall_faces.points;
        for (const auto& t : lumen_wall_faces.triangles) {
          for (int c = 0; c < 3; ++c)
            for (int v : t) data.push_back(P[size_t(v)][c]);
          for (int v : t) data.push_back(radii[size_t(v)] / result.bl_reference_radius);
        }
        gmsh::view::addListData(view, "ST", int(lumen_wall_faces.triangles.size()), data);
        view_index = gmsh::view::getIndex(view);
      }
      geo::extrudeBoundaryLayer(sources, extruded, std::vector<int>(result.heights.size(), 1), cumulative, true, false,
                                view_index);
      std::vector<int> top, bl_volumes;
      for (auto [d, t] : extruded) {
        if (d == 2) top.push_back(t);
        if (d == 3) bl_volumes.push_back(t);
      }
      geo::synchronize();
      gmsh::vectorpair top_dt, top_bnd;
      for (int t : top) top_dt.push_back({2, t});
      gmsh::model::getBoundary(top_dt, top_bnd, true, false, false);
      std::vector<int> top_curves, loops;
      for (auto [d, c] : top_bnd) top_curves.push_back(std::abs(c));
      geo::addCurveLoops(top_curves, loops);
      if (loops.size() != caps.size())
        throw NumericalError("boundary layer", double(loops.size()),
                             "the top of the boundary layer has " + std::to_string(loops.size()) + " rims for " +
                                 std::to_string(caps.size()) + " caps");
      std::vector<int> core_shell = top, core_caps;
      for (int l : loops) core_caps.push_back(geo::addPlaneSurface({l})), core_shell.push_back(core_caps.back());
      const int core = geo::addVolume({geo::addSurfaceLoop(core_shell)});
      // 4. Annular caps and the wall volume.
      std::vector<int> annular(caps.size(), -1);
      int wall_volume = -1;
      if (gmsh_wall) {
        std::vector<int> shell = ext_surfaces;
        shell.insert(shell.end(), lumen_surfaces.begin(), lumen_surfaces.end());
        for (size_t k = 0; k < caps.size(); ++k) {
          std::vector<int> outer, inner;
          geo::addCurveLoops(ext_rims[k], outer);
          geo::addCurveLoops(lumen_rims[k], inner);
          if (outer.size() != 1 || inner.size() != 1)
            throw InputError(exterior_file, "face " + caps[k].name, "the rims of cap " + caps[k].name + " do not close");
          annular[k] = geo::addPlaneSurface({outer[0], inner[0]});
          shell.push_back(annular[k]);
        }
        wall_volume = geo::addVolume({geo::addSurfaceLoop(shell)});
      }
      geo::synchronize();
      // Sizes per entity: the interface takes the finer (wall) size so that the
      // wall gets its elements across; the fluid core grades out from it.
      std::set<int> interface_tags(lumen_surfaces.begin(), lumen_surfaces.end());
      std::set<int> wall_tags(ext_surfaces.begin(), ext_surfaces.end());
      wall_tags.insert(annular.begin(), annular.end());
      gmsh::model::mesh::setSizeCallback([&](int dim, int tag, double x, double y, double z) {
        SizeRegion region = SizeRegion::fluid;
        if (dim < 2 || (dim == 2 && interface_tags.count(tag))) region = SizeRegion::interface;
        else if ((dim == 2 && wall_tags.count(tag)) || (dim == 3 && tag == wall_volume)) region = SizeRegion::wall;
        return sizes->size(Vector3d(x, y, z), region);
      });
      gmsh::option::setNumber("Mesh.MeshSizeMax", result.size);
      gmsh::option::setNumber("Mesh.MeshSizeMin", 0.5 * result.min_size);
      // Sizes come from the callback alone: extending the fine interface size
      // into the core would fill the whole lumen at the wall size.
      gmsh::option::setNumber("Mesh.MeshSizeExtendFromBoundary", 0);
      // HXT: Delaunay with its own sliver removal; the default Delaunay leaves
      // 1-2 degree slivers against the layer top, and Netgen is not in Debian's gmsh.
      gmsh::option::setNumber("Mesh.Algorithm3D", 10);
      for (int s : lumen_surfaces) gmsh::model::mesh::setAlgorithm(2, s, interface_algorithm);
      generate_mesh(3);
      // Gmsh's own optimizer (node relocation and swaps on tets under quality
      // 0.3) over the Delaunay volumes: HXT's output differs with the CPU's libm
      // (glibc picks FMA variants at run time), and at parallel-branches' wall
      // crotch its worst tet ranged 5.06-5.69 deg over CPU feature sets here
      // (under 2.8 on CI's machine); after this, 5.56-5.65, for a second or two.
      {
        gmsh::vectorpair volumes = {{3, core}};
        if (gmsh_wall) volumes.push_back({3, wall_volume});
        gmsh::option::setNumber("Mesh.OptimizeThreshold", 0.3);
        gmsh::model::mesh::optimize("", false, 3, volumes);
      }
      gmsh::model::mesh::removeSizeCallback();

      // 5. Collect the elements; number the nodes used by volume elements.
      std::map<size_t, int> index;
      std::vector<size_t> all_tags;
      std::vector<double> all_coords, params;
      gmsh::model::mesh::getNodes(all_tags, all_coords, params, -1, -1, false, false);
      std::map<size_t, Vector3d> position;
      for (size_t i = 0; i < all_tags.size(); ++i)
        position[all_tags[i]] = Vector3d(all_coords[3 * i], all_coords[3 * i + 1], all_coords[3 * i + 2]);
      auto node = [&](long tag) {
        auto [it, fresh] = index.emplace(size_t(tag), int(result.nodes.size()));
        if (fresh) result.nodes.push_back(position.at(size_t(tag)));
        return it->second;
      };
      std::vector<RawTet> raw;
      auto collect = [&](int volume, int region) {
        std::vector<int> types;
        std::vector<std::vector<size_t>> etags, enodes;
        gmsh::model::mesh::getElements(types, etags, enodes, 3, volume);
        for (size_t i = 0; i < types.size(); ++i) {
          const auto& n = enodes[i];
          if (types[i] == 4) {
            for (size_t e = 0; e + 3 < n.size(); e += 4)
              raw.push_back({{long(n[e]), long(n[e + 1]), long(n[e + 2]), long(n[e + 3])}, region, false});
          } else if (types[i] == 6) {
            for (size_t e = 0; e + 5 < n.size(); e += 6) {
              ++result.prisms;
              for (const auto& t : split_prism({long(n[e]), long(n[e + 1]), long(n[e + 2]), long(n[e + 3]),
                                                 long(n[e + 4]), long(n[e + 5])}))
                raw.push_back({t, region, true});
            }
          } else {
            throw NumericalError("volume meshing", double(types[i]),
                                 "gmsh produced elements of type " + std::to_string(types[i]) + " in volume " +
                                     std::to_string(volume) + "; only tetrahedra and prisms are handled");
          }
        }
      };
      for (int v : bl_volumes) collect(v, 1);
      collect(core, 1);
      if (gmsh_wall) collect(wall_volume, 2);
      std::vector<std::pair<Tri, std::string>> extruded_faces;  // gmsh node tags, face name
      if (extrude) {
        phase.then("wall columns");
        const auto layers = extrude_wall_layers(raw, lumen_surfaces, position, lumen_wall_faces, ext_wall_faces, caps,
                                                sizes->wall_layers());
        std::string failure = layers.failure;
        BridgeFill bridge;
        if (failure.empty()) {
          for (size_t i = 0; i < layers.new_tags.size(); ++i) position[size_t(layers.new_tags[i])] = layers.new_xyz[i];
          if (!layers.bridge_shell.empty()) {
            // A wall bridge between two lumens (a bifurcation's divider): the
            // columns leave it (wall_extrusion.hpp), Delaunay fills it.
            BridgeFillInput fill;
            fill.shell = layers.bridge_shell;
            fill.tops = layers.exterior;
            fill.position = &position;
            fill.exterior = &ext_wall_faces;
            fill.size = [&](const Vector3d& x) { return sizes->size(x, SizeRegion::bridge); };
            fill.first_tag = long(position.rbegin()->first) + 1;
            phase.then("wall bridge fill");
            bridge = fill_bridge(fill);
            failure = bridge.failure;
          }
        }
        if (!failure.empty()) {
          log_info("wall extrusion: " + failure + "; meshing the wall by Delaunay instead");
          extrude = false;
          sizes_ptr = size_field();
          sizes = sizes_ptr.get();
          blank.size = sizes->max_size(), blank.min_size = sizes->min_size();
          continue;
        }
        for (const auto& t : layers.tets) raw.push_back({t, 2, true});
        for (const auto& t : layers.exterior) extruded_faces.push_back({t, "exterior"});
        for (size_t k = 0; k < caps.size(); ++k)
          for (const auto& t : layers.cap_faces[k]) extruded_faces.push_back({t, "wall_" + caps[k].name});
        if (!bridge.tets.empty()) {
          for (size_t i = 0; i < bridge.new_tags.size(); ++i) position[size_t(bridge.new_tags[i])] = bridge.new_xyz[i];
          for (const auto& t : bridge.tets) raw.push_back({t, 2, false});
          for (const auto& t : bridge.exterior) extruded_faces.push_back({t, "exterior"});
          result.wall_mesh = "layers+bridge";
          result.bridge_tets = long(bridge.tets.size());
          log_info("wall: columns of " + std::to_string(sizes->wall_layers()) + " layers; " +
                   std::to_string(layers.bridge_nodes) + " interface nodes at a wall bridge between two lumens, " +
                   std::to_string(bridge.rims) + " region(s) filled by Delaunay (" +
                   std::to_string(bridge.tets.size()) + " tetrahedra)");
        }
      }
      phase.then("tetrahedra and face tags");
      std::map<Tri, std::array<int, 2>> face_count;  // per sorted face: fluid and wall tets
      for (auto& [t, region, prism] : raw) {
        std::array<int, 4> ids;
        for (int k = 0; k < 4; ++k) ids[size_t(k)] = node(t[size_t(k)]);
        const auto& N = result.nodes;
        double vol = fem::tet_volume(N[size_t(ids[0])], N[size_t(ids[1])], N[size_t(ids[2])], N[size_t(ids[3])]);
        if (vol < 0) std::swap(ids[2], ids[3]), vol = -vol;
        const double scale = std::pow(result.min_size, 3);
        if (!(vol > 1e-12 * scale))
          throw NumericalError("volume meshing", vol, "a zero-volume tetrahedron in region " + std::to_string(region),
                               "try a smaller --size or a thinner boundary layer");
        result.tets.push_back(ids);
        result.region.push_back(region);
        result.from_prism.push_back(char(prism));
        static const int faces[4][3] = {{1, 2, 3}, {0, 2, 3}, {0, 1, 3}, {0, 1, 2}};
        for (const auto& f : faces) ++face_count[sorted({t[size_t(f[0])], t[size_t(f[1])], t[size_t(f[2])]})][size_t(region - 1)];
      }
      // 6. Tag the boundary triangles by their surface entity.
      std::map<Tri, int> tag_of;
      auto name_tag = [&](const std::string& name) {
        auto it = std::find(result.face_names.begin(), result.face_names.end(), name);
        if (it != result.face_names.end()) return int(it - result.face_names.begin()) + 1;
        result.face_names.push_back(name);
        return int(result.face_names.size());
      };
      for (const auto& c : caps) name_tag(c.name);
      name_tag("interface");
      if (wall) {
        name_tag("exterior");
        for (const auto& c : caps) name_tag("wall_" + c.name);
      }
      auto tag_entity = [&](int s, int tag) {
        std::vector<int> types;
        std::vector<std::vector<size_t>> etags, enodes;
        gmsh::model::mesh::getElements(types, etags, enodes, 2, s);
        for (size_t i = 0; i < types.size(); ++i) {
          const auto& n = enodes[i];
          if (types[i] == 2)
            for (size_t e = 0; e + 2 < n.size(); e += 3) tag_of[sorted({long(n[e]), long(n[e + 1]), long(n[e + 2])})] = tag;
          if (types[i] == 3)
            for (size_t e = 0; e + 3 < n.size(); e += 4)
              for (const auto& t : split_quad({long(n[e]), long(n[e + 1]), long(n[e + 2]), long(n[e + 3])}))
                tag_of[sorted(t)] = tag;
        }
      };
      std::set<int> known(lumen_surfaces.begin(), lumen_surfaces.end());
      known.insert(top.begin(), top.end());
      known.insert(ext_surfaces.begin(), ext_surfaces.end());
      known.insert(annular.begin(), annular.end());
      for (int s : lumen_surfaces) tag_entity(s, name_tag("interface"));
      for (int s : ext_surfaces) tag_entity(s, name_tag("exterior"));
      for (size_t k = 0; k < caps.size(); ++k)
        if (gmsh_wall) tag_entity(annular[k], name_tag("wall_" + caps[k].name));
      for (const auto& [t, name] : extruded_faces) tag_of[sorted(t)] = name_tag(name);
      // Core caps and the lateral faces of the layer: the fluid cap nearest each.
      gmsh::model::getEntities(surfaces, 2);
      for (auto [d, s] : surfaces)
        if (!known.count(s)) tag_entity(s, name_tag(caps[nearest_cap(caps, centroid_of(2, s))].name));
      for (const auto& [f, count] : face_count) {
        const bool fluid_bnd = count[0] == 1, wall_bnd = count[1] == 1;
        if (count[0] > 2 || count[1] > 2 || (count[0] == 2 && count[1] > 0) || (count[1] == 2 && count[0] > 0))
          throw NumericalError("volume meshing", NAN, "a triangle is shared by more than two tetrahedra");
        if (!fluid_bnd && !wall_bnd) continue;
        const auto it = tag_of.find(f);
        if (it == tag_of.end()) {
          const Vector3d c = (position.at(size_t(f[0])) + position.at(size_t(f[1])) + position.at(size_t(f[2]))) / 3;
          std::ostringstream where;
          where << " (at " << c.x() << ", " << c.y() << ", " << c.z() << ")";
          throw NumericalError("face tagging", NAN, "a boundary triangle of the " + std::string(fluid_bnd ? "fluid" : "wall") +
                                                        " lies on no tagged surface" + where.str());
        }
        const std::string& name = result.face_names[size_t(it->second - 1)];
        if (name == "interface" && wall && !(fluid_bnd && wall_bnd))
          throw NumericalError("conformity", NAN, "an interface triangle is not shared by one fluid and one wall tetrahedron");
        if (fluid_bnd && wall_bnd && name != "interface")
          throw NumericalError("conformity", NAN, "a fluid-wall triangle is tagged " + name);
        result.faces.push_back({index.at(size_t(f[0])), index.at(size_t(f[1])), index.at(size_t(f[2]))});
        result.face_tag.push_back(it->second);
      }
      // Under kMinDihedralDeg: mesh again, by Frontal-Delaunay, and keep the
      // best. Again after that too (up to kQualityTries in all): gmsh's
      // Delaunay volumes differ from run to run (pointer-ordered sets), and
      // parallel-branches' wall crotch measured 4.59-6.07 deg over runs.
      // The count across the wall made good by bisection (wall_refinement.hpp),
      // again after the relocation, whose moves can take a piece off a ray.
      auto refine_across = [&] {
        if (!wall || result.wall_elements <= 1) return;
        const int across = result.wall_elements;
        const auto cut = refine_wall_across(result, across);
        if (cut.rays_under_before > 0)
          log_info("wall: " + std::to_string(cut.rays_under_before) + " interface rays crossed fewer than " +
                   std::to_string(across) + " tets; " + std::to_string(cut.bisections) + " edges bisected in " +
                   std::to_string(cut.rounds) + " round(s), " + std::to_string(cut.rays_under_after) + " left");
      };
      phase.then("elements across the wall, node relocation");
      refine_across();
      if (wall) relocate_region_nodes(result, 2, exterior_projector.get(), RelocationOptions{}.target_deg);
      refine_across();
      relocate_region_nodes(result, 1, nullptr, kFluidRelocationDeg);
      const double worst = smallest_dihedral(result);
      if (!best || worst > smallest_dihedral(*best)) best = result;
      // A wall bridge's fill still under it with Frontal-Delaunay on the
      // lumen: the Delaunay wall, its tries afresh (the best mesh is kept).
      if (worst < kMinDihedralDeg && result.bridge_tets > 0 && interface_algorithm == kFrontalDelaunay) {
        log_info("smallest dihedral angle " + std::to_string(worst) +
                 " deg with the columns and a bridge fill; meshing the wall by Delaunay instead");
        extrude = false;
        sizes_ptr = size_field();
        sizes = sizes_ptr.get();
        blank.size = sizes->max_size(), blank.min_size = sizes->min_size();
        quality_tries = 0;
        continue;
      }
      if (worst < kMinDihedralDeg && ++quality_tries < kQualityTries) {
        log_info("smallest dihedral angle " + std::to_string(worst) + " deg with " +
                 (interface_algorithm == kMeshAdapt ? "MeshAdapt" : "Frontal-Delaunay") +
                 " on the lumen; meshing it again by Frontal-Delaunay");
        interface_algorithm = kFrontalDelaunay;
        continue;
      }
      result = *best;
      break;
    } catch (const std::string& e) {
      if (attempt < 2 && e.find("HXT") != std::string::npos) {
        ++attempt;
        log_info("gmsh: " + e + "; retrying with a boundary layer of " + std::to_string(0.5 * result.bl_thickness) +
                 " cm" + (result.bl_scaled ? " at the reference radius" : ""));
        continue;
      }
      throw NumericalError("gmsh", NAN, e, "try another --size or --bl-thickness");
    }
  }
  return result;
}

}  // namespace tunica::mesh
