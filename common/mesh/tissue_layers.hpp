// A layered tissue wall (the paper's future work, Sec. 4; issue 28): the
// wall from the lumen out in layers (media, adventitia), each a fraction of
// the local thickness. The extruded wall (wall_extrusion.hpp) puts a column
// level at every layer boundary, so the boundary is the surface at that
// fraction of the local thickness along every column, and its triangles are
// shared by the two layers' tetrahedra by construction. Wall tetrahedra not
// in a column (a bridge's Delaunay fill, a Delaunay wall) take the layer of
// their centroid's relative depth d_lumen / (d_lumen + d_exterior).
// docs/mesh.md "Layered wall".
#pragma once
#include <string>
#include <vector>

#include "core/config.hpp"
#include "data/poly_data.hpp"
#include "mesh/fsi_mesh.hpp"
#include "mesh/mesh_options.hpp"

namespace tunica::mesh {

/// `wall.layers`: absent (one layer) or a list of at least two
/// {name: <lowercase word>, fraction: f}, lumen first, fractions summing to
/// 1 (within 1e-9); InputError naming the entry otherwise.
std::vector<TissueLayer> read_tissue_layers(const ConfigNode& wall);

/// The column levels for `per_layer` steps in each layer: fractions of the
/// column from 0 to 1 (size layers * per_layer + 1), equal steps within a
/// layer, a level on every boundary; and the layer of each step.
struct ColumnLevels {
  std::vector<double> level;  ///< per level k = 0..n
  std::vector<int> layer;     ///< per step k = 0..n-1
};
ColumnLevels column_levels(const std::vector<TissueLayer>& layers, int per_layer);

/// Layers of the wall tetrahedra still without one (tissue_layer -1) by
/// their centroid's relative depth between `lumen` and `exterior`.
void layer_by_depth(const std::vector<double>& fractions, const data::PolyData& lumen, const data::PolyData& exterior,
                    FsiMesh& mesh);

/// The internal faces layer_<a>_<b> between neighbouring layers' tetrahedra,
/// added to the mesh's tagged faces; the number of triangles.
long tag_layer_interfaces(FsiMesh& mesh);

}  // namespace tunica::mesh
