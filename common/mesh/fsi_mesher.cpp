// The mesher's order of steps and its retries (mesher_steps.hpp has the
// steps, docs/mesh.md the method).
#include "mesh/fsi_mesher.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <optional>
#include <sstream>

#include "core/error.hpp"
#include "core/gmsh_session.hpp"
#include "core/progress.hpp"
#include "core/step_log.hpp"
#include "geometry/surface_ops.hpp"
#include "mesh/mesher_steps.hpp"
#include "mesh/tissue_layers.hpp"
#include "mesh/node_relocation.hpp"
#include "mesh/wall_refinement.hpp"

namespace tunica::mesh {
using Eigen::Vector3d;

namespace {

// The acceptance floor of issue 4.
constexpr double kMinDihedralDeg = 5;
// The fluid's tets worked on by node relocation: only those near the floor,
// so that a boundary layer of ordinary quality keeps its heights exactly.
constexpr double kFluidRelocationDeg = 7;
// The wall's: a Delaunay wall's (or a bridge fill's) slivers up to 12 deg; a
// wall of columns alone only under the 10 deg its columns were smoothed to
// (WallExtrusionInput), since its split prisms take the angles their layers'
// aspect gives them: abdominal-aorta's flat layers put 27,622 tets under 12
// deg, and lifting them took 258k moves and 92 s for 5.2 -> 8.6 deg.
constexpr double kWallRelocationDeg = 12, kColumnWallRelocationDeg = 10;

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

// Step 1: the checks, and the wall faces oriented outward.
MesherInput prepare_input(const data::PolyData& lumen, const std::vector<SurfaceFace>& lumen_faces,
                          const std::string& lumen_file, const data::PolyData& exterior,
                          const std::vector<SurfaceFace>& exterior_faces, const std::string& exterior_file, bool wall) {
  MesherInput in{lumen,
                 lumen_faces,
                 lumen_file,
                 exterior,
                 exterior_faces,
                 exterior_file,
                 wall,
                 check_input_surfaces(lumen, lumen_faces, lumen_file, exterior, exterior_faces, exterior_file, wall),
                 enclosed_volume(lumen) > 0 ? 1.0 : -1.0,
                 wall && enclosed_volume(exterior) < 0 ? -1.0 : 1.0,
                 {},
                 {}};
  auto wall_faces = [](const data::PolyData& s, int id, double sign) {
    data::PolyData w = geometry::face_subset(s, id);
    if (sign < 0)
      for (auto& t : w.triangles) std::swap(t[1], t[2]);
    return w;
  };
  in.lumen_wall = wall_faces(lumen, in.surfaces.lumen_wall->id, in.sign_lumen);
  if (wall) in.exterior_wall = wall_faces(exterior, find_face(exterior_faces, "wall")->id, in.sign_exterior);
  return in;
}

// Step 6: the count across the wall made good by bisection
// (wall_refinement.hpp), again after the relocation, whose moves can take a
// piece off a ray; the worst tets of each region lifted by relocation.
void improve_quality(FsiMesh& result, bool wall, const geometry::SurfaceProjector* exterior) {
  auto refine_across = [&] {
    if (!wall || result.wall_elements <= 1) return;
    const int across = result.wall_elements;
    // Cuts that keep 8 degrees first; a ray they leave (a thin wall on a
    // small branch's stem, inside a bridge fill) may take the mesh's floor.
    for (const double floor_deg : {8.0, kMinDihedralDeg}) {
      const auto cut = refine_wall_across(result, across, floor_deg);
      if (cut.rays_under_before > 0)
        log_info("wall: " + std::to_string(cut.rays_under_before) + " interface rays crossed fewer than " +
                 std::to_string(across) + " tets; " + std::to_string(cut.bisections) + " edges bisected in " +
                 std::to_string(cut.rounds) + " round(s) keeping " + std::to_string(int(floor_deg)) + " deg, " +
                 std::to_string(cut.rays_under_after) + " left");
      if (cut.rays_under_after == 0) break;
    }
  };
  refine_across();
  if (wall) {
    if (const long cut = split_pinned_slivers(result, kMinDihedralDeg); cut > 0)
      log_info("wall: " + std::to_string(cut) + " tets under " + std::to_string(int(kMinDihedralDeg)) +
               " deg with every node fixed, an inner edge of each bisected for the relocation to move");
    relocate_region_nodes(result, 2, exterior,
                          result.wall_mesh == "layers" ? kColumnWallRelocationDeg : kWallRelocationDeg);
  }
  refine_across();
  relocate_region_nodes(result, 1, nullptr, kFluidRelocationDeg);
}

// Steps 3-6 once, on a fresh gmsh model, into `result` (the plan); "" or why
// the wall's columns failed.
std::string mesh_once(const MesherInput& in, const SizeField& sizes, bool extrude, int interface_algorithm,
                      const geometry::SurfaceProjector* exterior, FsiMesh& result) {
  auto phase = StepLog::mark(steps::classification);
  ModelEntities model = classify_surfaces(in, in.wall && !extrude);
  phase.then(steps::volumes);
  add_volumes(in, result, sizes.radii(), model);
  mesh_volumes(model, sizes, result, interface_algorithm);
  RawMesh raw = collect_tets(model);
  result.prisms = raw.prisms;
  if (extrude) {
    phase.then(steps::columns);
    const std::string failure = add_wall_columns(model, in, sizes, raw, result);
    if (!failure.empty()) return failure;
  }
  phase.then(steps::tags);
  number_and_tag(raw, model, in, result);
  phase.then(steps::quality);
  improve_quality(result, in.wall, exterior);
  if (!result.tissue_layers.empty()) {
    phase.then(steps::tissue_layers);
    layer_by_depth(result.tissue_fractions, in.lumen_wall, in.exterior_wall, result);
    const long faces = tag_layer_interfaces(result);
    log_info("wall: " + std::to_string(result.tissue_layers.size()) + " tissue layers, " + std::to_string(faces) +
             " triangles between them");
  }
  return "";
}

// The interface by MeshAdapt first: gmsh's default Frontal-Delaunay meshes
// the reparametrized patches in their planes and leaves needles along the
// patch seams (8.6 deg on curved-tube), which the layer stretches into 4-5
// degree tets at its top; MeshAdapt improves in 3D (29.7 deg there). Where
// MeshAdapt's mesh still gives tets under kMinDihedralDeg (sheared layer
// prisms at a sharp flow divider: 2.8 deg on parallel-branches, where
// Frontal-Delaunay gives 6.3), the other mesher is tried and the better
// kept; again after that too (up to kQualityTries in all): gmsh's Delaunay
// volumes differ from run to run (pointer-ordered sets), and
// parallel-branches' wall crotch measured 4.59-6.07 deg over runs.
constexpr int kMeshAdapt = 1, kFrontalDelaunay = 6;
constexpr int kQualityTries = 4;

}  // namespace

// Default first-layer height over the element size (see plan_boundary_layer).
constexpr double kFirstLayerShare = 0.25;

void plan_boundary_layer(const MeshOptions& options, const SizeField& sizes, const MesherInput& in, FsiMesh& plan) {
  // The layer next to the wall is split into tets whose smallest dihedral
  // angle falls with h_1 / s (s the triangle size): below about 0.15 it drops
  // under 5 degrees, and gmsh's triangles near a junction run larger than the
  // size asked, so the default keeps h_1 >= kFirstLayerShare s. A relative thickness
  // follows the local radius (gmsh scales the extrusion by a view), so thin
  // and thick branches get the same layer in radii.
  const double first_share = layer_heights(options.layers, options.ratio, 1.0).front();
  const std::vector<double>& radii = sizes.radii();
  const size_t thinnest = size_t(std::min_element(radii.begin(), radii.end()) - radii.begin());
  plan.bl_reference_radius = plan.min_local_radius = radii[thinnest];
  plan.max_local_radius = *std::max_element(radii.begin(), radii.end());
  plan.radius_source = sizes.radius_from_contours() ? "contours" : "rays";
  if (options.bl_thickness > 0) {
    plan.bl_thickness = options.bl_thickness;
  } else {
    double relative = options.bl_relative;
    if (!(relative > 0))
      relative = options.size > 0 ? std::max(0.15, kFirstLayerShare * options.size / first_share / plan.bl_reference_radius)
                                  : std::max(0.15, kFirstLayerShare * options.relative_size / first_share);
    if (options.size <= 0) {  // relative sizes: the layer follows the local radius
      if (relative >= 0.5)
        throw InputError(in.lumen_file, "mesh.bl_thickness",
                         "a boundary layer of " + std::to_string(relative) + " local radii leaves no core");
      plan.bl_scaled = true;
    }  // absolute sizes: a uniform layer, sized at the thinnest place
    plan.bl_thickness = relative * plan.bl_reference_radius;
  }
  plan.heights = layer_heights(options.layers, options.ratio, plan.bl_thickness);
  if (!plan.bl_scaled && plan.bl_thickness >= 0.5 * plan.min_local_radius) {
    const Vector3d& x = in.lumen_wall.points[thinnest];
    std::ostringstream where;
    where << "the wall near (" << x.x() << ", " << x.y() << ", " << x.z() << "), nearest cap "
          << in.caps()[nearest_cap(in.caps(), x)].name;
    throw InputError(in.lumen_file, where.str(),
                     "boundary layer of " + std::to_string(plan.bl_thickness) +
                         " cm is thicker than half the local radius there (" + std::to_string(plan.min_local_radius) +
                         " cm)");
  }
}

FsiMesh build_fsi_mesh(const data::PolyData& lumen, const std::vector<SurfaceFace>& lumen_faces,
                       const std::string& lumen_file, const data::PolyData& exterior,
                       const std::vector<SurfaceFace>& exterior_faces, const std::string& exterior_file,
                       const MeshOptions& options) {
  auto step = StepLog::mark(steps::checks);
  const MesherInput in =
      prepare_input(lumen, lumen_faces, lumen_file, exterior, exterior_faces, exterior_file, !options.lumen_only);
  // Elements across the wall: n extruded layers (wall_extrusion.hpp), or,
  // where the extrusion fails, a Delaunay wall at the size that gives them.
  step.then(steps::size_field);
  FsiMesh plan;
  plan.wall_elements = in.wall ? options.wall_elements : 0;
  plan.volume_mesher = options.volume_mesher;
  plan.wall_fallback = options.wall_fallback;
  double thinnest = 1;  // the thinnest tissue layer's share
  for (const TissueLayer& l : in.wall ? options.tissue_layers : std::vector<TissueLayer>{}) {
    plan.tissue_layers.push_back(l.name), plan.tissue_fractions.push_back(l.fraction);
    thinnest = std::min(thinnest, l.fraction);
  }
  bool extrude = in.wall && options.wall_mesh == "layers";
  std::unique_ptr<const SizeField> sizes;
  auto new_size_field = [&] {
    sizes = std::make_unique<const SizeField>(in.lumen_wall, in.exterior_wall,
                                              SizeRule{options.size, options.relative_size, options.min_size,
                                                       options.max_size, plan.wall_elements, extrude,
                                                       options.wall_layer_aspect, thinnest});
    plan.size = sizes->max_size(), plan.min_size = sizes->min_size();
  };
  // The counts to come, and from them each step's time (mesh_forecast.hpp).
  auto forecast = [&] {
    plan.forecast = forecast_mesh(in, *sizes, plan, extrude);
    log_info("mesh: about " + std::to_string(std::lround(plan.forecast.fluid_tetrahedra)) + " fluid and " +
             std::to_string(std::lround(plan.forecast.wall_tetrahedra)) + " wall tetrahedra expected");
  };
  new_size_field();
  plan_boundary_layer(options, *sizes, in, plan);
  forecast();
  step.close();
  const auto exterior_projector = in.wall ? std::make_unique<const geometry::SurfaceProjector>(in.exterior_wall) : nullptr;
  core::GmshSession session;
  // A thick layer can cross itself where the wall is concave toward the
  // lumen (gmsh's 3D mesher then reports intersecting facets): up to two
  // retries, each with a layer half as thick.
  int halvings = 0;
  int interface_algorithm = kMeshAdapt, quality_tries = 0;
  std::optional<FsiMesh> best;
  for (;;) {
    if (StepLog* log = StepLog::current()) log->expect(forecast_step_seconds(plan.forecast));
    FsiMesh result = plan;
    if (halvings > 0) {
      result.bl_thickness = plan.bl_thickness * std::pow(0.5, halvings);
      result.heights = layer_heights(options.layers, options.ratio, result.bl_thickness);
    }
    result.wall_mesh = !in.wall ? "" : extrude ? "layers" : "delaunay";
    result.wall_layers = sizes->wall_layers() * int(std::max<size_t>(1, plan.tissue_layers.size()));
    std::string failure;
    try {
      failure = mesh_once(in, *sizes, extrude, interface_algorithm, exterior_projector.get(), result);
    } catch (const std::string& e) {
      if (halvings < 2 && e.find("HXT") != std::string::npos) {
        ++halvings;
        log_info("gmsh: " + e + "; retrying with a boundary layer of " + std::to_string(0.5 * result.bl_thickness) +
                 " cm" + (result.bl_scaled ? " at the reference radius" : ""));
        continue;
      }
      throw NumericalError("gmsh", NAN, e, "try another --size or --bl-thickness");
    }
    if (!failure.empty()) {
      if (options.restart_for_delaunay_wall) throw WallColumnsFailed(failure);
      log_info("wall extrusion: " + failure + "; meshing the wall by Delaunay instead");
      plan.wall_fallback = failure;
      extrude = false;
      new_size_field();
      forecast();
      continue;
    }
    const double worst = smallest_dihedral(result);
    if (!best || worst > smallest_dihedral(*best)) best = result;
    // A wall bridge's fill still under the floor with Frontal-Delaunay on
    // the lumen: the Delaunay wall, its tries afresh (the best mesh is kept).
    if (worst < kMinDihedralDeg && result.bridge_tets > 0 && interface_algorithm == kFrontalDelaunay) {
      log_info("smallest dihedral angle " + std::to_string(worst) +
               " deg with the columns and a bridge fill; meshing the wall by Delaunay instead");
      extrude = false;
      new_size_field();
      forecast();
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
    return *best;
  }
}

}  // namespace tunica::mesh
