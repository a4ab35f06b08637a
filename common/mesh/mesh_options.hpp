// What the mesher is asked for: sizes, boundary layer, wall elements,
// the memory bound; from case.yaml's `mesh` section (docs/mesh.md).
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "core/config.hpp"

namespace tunica::mesh {

/// One layer of a layered tissue wall (tissue_layers.hpp).
struct TissueLayer {
  std::string name;   ///< media, adventitia, ...: physical volume wall_<name>
  double fraction;    ///< of the local wall thickness, in (0, 1); all sum to 1
};

struct MeshOptions {
  double size = 0;            ///< element size, cm; <= 0: relative_size x the local radius
  double relative_size = 0.2; ///< fluid element size / local radius (when size <= 0)
  double min_size = 0, max_size = 0;  ///< > 0: the relative size clamped to these (cm)
  int wall_elements = 0;      ///< > 0: elements across the wall thickness (extruded wall layers; 0: automatic)
  double wall_layer_aspect = 0.3;  ///< an extruded wall layer is at least this times the interface size (size_field.hpp)
  int layers = 3;           ///< boundary layers
  double ratio = 0.75;      ///< each layer, toward the wall, is `ratio` times the one inside it
  double bl_thickness = 0;  ///< total boundary-layer thickness, cm (uniform); <= 0: bl_relative x the local radius
  double bl_relative = 0;   ///< <= 0: max(0.15, enough for h_1 >= 0.2 x the element size)
  bool lumen_only = false;  ///< rigid wall: fluid only, no wall.* groups
  std::int64_t max_memory = 0;  ///< bytes; past it the mesher stops, exit 2 (0: 80 % of the machine's)
  /// gmsh's mesher of the Delaunay core (and wall): "delaunay" (gmsh's own:
  /// the same input gives the same mesh, bit for bit) or "hxt" (its
  /// parallel one: faster on large meshes, but its refinement inserts
  /// points in an order that differs from run to run).
  std::string volume_mesher = "delaunay";
  /// How the wall is meshed: "layers" (columns of wall_elements layers over
  /// the interface, a Delaunay fill where they meet another lumen, the
  /// Delaunay wall where they fail) or "delaunay" (the Delaunay wall at once:
  /// for a model whose columns are known to fail, as at close branch
  /// origins, it saves the columns' try and the first mesh).
  std::string wall_mesh = "layers";
  /// Where the columns fail: false, the Delaunay wall in this process (the
  /// library's default); true, WallColumnsFailed is thrown instead, so that
  /// tunica-mesh starts itself again with wall_mesh delaunay (a second mesh
  /// in one process is not reproducible: docs/reliability.md).
  bool restart_for_delaunay_wall = false;
  /// Why an earlier process gave the columns up (TUNICA_WALL_FALLBACK):
  /// kept in mesh-quality.json as wall_fallback.
  std::string wall_fallback;
  /// wall.layers (read_tissue_layers): empty for one layer; else each gets
  /// wall_elements (or the automatic count) across.
  std::vector<TissueLayer> tissue_layers;
};

/// The `mesh` section of case.yaml (keys size, layers, ratio, bl_thickness,
/// wall_elements, wall_layer_aspect, max_memory, volume_mesher, wall_mesh; each may be a map over levels) over `defaults`:
/// the one place the options are checked. InputError names the key.
/// tunica-mesh reads the case's section, then its command line's flags as a
/// section of their own over it.
MeshOptions read_mesh_options(const ConfigNode& mesh, MeshOptions defaults = {});

/// Heights of the layers from the wall inward: h_1 (at the wall) ... h_n,
/// h_{k} = ratio * h_{k+1}, summing to `thickness`.
std::vector<double> layer_heights(int layers, double ratio, double thickness);

}  // namespace tunica::mesh
