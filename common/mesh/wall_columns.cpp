// Step 4 of the mesher (mesher_steps.hpp): the wall extruded in columns over
// the interface, a wall bridge between two lumens filled by Delaunay.
#include <gmsh.h>

#include <Eigen/Geometry>
#include <cmath>
#include <cstdlib>
#include <set>
#include <string>

#include "core/error.hpp"
#include "core/progress.hpp"
#include "core/step_log.hpp"
#include "mesh/bridge_fill.hpp"
#include "mesh/mesher_steps.hpp"
#include "mesh/tissue_layers.hpp"
#include "mesh/wall_extrusion.hpp"

namespace tunica::mesh {
using Eigen::Vector3d;

namespace {

// The interface triangles (of the lumen patches), each turned away from the
// fluid tet it bounds, and their nodes.
void interface_triangles(const ModelEntities& model, const RawMesh& raw, WallExtrusionInput& in) {
  std::map<Tri, long> opposite;  // interface triangle -> the fluid node opposite it
  for (int s : model.lumen_surfaces) {
    std::vector<size_t> etags, enodes;
    gmsh::model::mesh::getElementsByType(2, etags, enodes, s);
    for (size_t e = 0; e + 2 < enodes.size(); e += 3) {
      const Tri t = {long(enodes[e]), long(enodes[e + 1]), long(enodes[e + 2])};
      in.triangles.push_back(t);
      opposite[sorted(t)] = -1;
    }
  }
  for (const auto& r : raw.tets) {
    if (r.region != 1) continue;
    for (int k = 0; k < 4; ++k) {
      const auto it = opposite.find(sorted({r.n[size_t((k + 1) % 4)], r.n[size_t((k + 2) % 4)], r.n[size_t((k + 3) % 4)]}));
      if (it != opposite.end()) it->second = r.n[size_t(k)];
    }
  }
  std::set<long> nodes;
  const auto& x = raw.position;
  for (auto& t : in.triangles) {
    const long o = opposite.at(sorted(t));
    if (o < 0) throw NumericalError("wall extrusion", NAN, "an interface triangle bounds no fluid tetrahedron");
    const Vector3d &a = x.at(size_t(t[0])), &b = x.at(size_t(t[1])), &c = x.at(size_t(t[2]));
    if ((b - a).cross(c - a).dot(x.at(size_t(o)) - a) > 0) std::swap(t[1], t[2]);
    nodes.insert(t.begin(), t.end());
  }
  for (long v : nodes) in.node_tags.push_back(v), in.node_xyz.push_back(x.at(size_t(v)));
}

// The wall in `levels` over the interface.
WallExtrusion extrude_columns(const ModelEntities& model, const MesherInput& in, const RawMesh& raw,
                              const ColumnLevels& levels) {
  WallExtrusionInput extrusion;
  interface_triangles(model, raw, extrusion);
  extrusion.exterior = &in.exterior_wall;
  extrusion.lumen = &in.lumen_wall;
  extrusion.caps = in.caps();
  extrusion.layers = int(levels.layer.size());
  extrusion.levels = levels.level;
  extrusion.first_tag = raw.next_tag();
  extrusion.bridges = true;
  return extrude_wall(extrusion);
}

// A columns failure on demand (TUNICA_INJECT_FAULT=wall-columns), for the
// test of the mesher's restart for a Delaunay wall: no shipped case's
// columns fail any more.
bool columns_fault_injected() {
  const char* spec = std::getenv("TUNICA_INJECT_FAULT");
  return spec && std::string(spec) == "wall-columns";
}

void add_nodes(const std::vector<long>& tags, const std::vector<Vector3d>& xyz, RawMesh& raw) {
  for (size_t i = 0; i < tags.size(); ++i) raw.position[size_t(tags[i])] = xyz[i];
}

}  // namespace

std::string add_wall_columns(const ModelEntities& model, const MesherInput& in, const SizeField& sizes, RawMesh& raw,
                             FsiMesh& result) {
  // Each tissue layer in wall_layers() steps, a level on every boundary.
  std::vector<TissueLayer> tissue;
  for (size_t l = 0; l < result.tissue_layers.size(); ++l) tissue.push_back({result.tissue_layers[l], result.tissue_fractions[l]});
  if (tissue.empty()) tissue.push_back({"wall", 1.0});
  const ColumnLevels levels = column_levels(tissue, sizes.wall_layers());
  const auto columns = extrude_columns(model, in, raw, levels);
  if (!columns.failure.empty()) return columns.failure;
  if (columns_fault_injected()) return "the wall columns failed on demand (TUNICA_INJECT_FAULT=wall-columns)";
  add_nodes(columns.new_tags, columns.new_xyz, raw);
  BridgeFill bridge;
  if (!columns.bridge_shell.empty()) {
    // A wall bridge between two lumens (a bifurcation's divider): the
    // columns leave it (wall_extrusion.hpp), Delaunay fills it.
    BridgeFillInput fill;
    fill.shell = columns.bridge_shell;
    fill.tops = columns.exterior;
    fill.position = &raw.position;
    fill.exterior = &in.exterior_wall;
    fill.size = [&](const Vector3d& x) { return sizes.size(x, SizeRegion::bridge); };
    fill.first_tag = raw.next_tag();
    auto step = StepLog::mark("wall bridge fill");
    bridge = fill_bridge(fill);
    if (!bridge.failure.empty()) return bridge.failure;
  }
  for (size_t i = 0; i < columns.tets.size(); ++i)
    raw.tets.push_back({columns.tets[i], 2, true, levels.layer[size_t(columns.tet_step[i])]});
  for (const auto& t : columns.exterior) raw.named_faces.push_back({t, "exterior"});
  const auto& caps = in.caps();
  for (size_t k = 0; k < caps.size(); ++k)
    for (const auto& t : columns.cap_faces[k]) raw.named_faces.push_back({t, "wall_" + caps[k].name});
  if (bridge.tets.empty()) return "";
  add_nodes(bridge.new_tags, bridge.new_xyz, raw);
  for (const auto& t : bridge.tets) raw.tets.push_back({t, 2, false});
  for (const auto& t : bridge.exterior) raw.named_faces.push_back({t, "exterior"});
  result.wall_mesh = "layers+bridge";
  result.bridge_tets = long(bridge.tets.size());
  log_info("wall: columns of " + std::to_string(levels.layer.size()) + " layers; " +
           std::to_string(columns.bridge_nodes) + " interface nodes at a wall bridge between two lumens, " +
           std::to_string(bridge.rims) + " region(s) filled by Delaunay (" + std::to_string(bridge.tets.size()) +
           " tetrahedra)");
  return "";
}

}  // namespace tunica::mesh
