// The wall as n layers of prisms between the fixed lumen interface mesh and
// the exterior surface (issue 4, "wall resolution"): every interface node is
// joined to the exterior by a straight column of n equal steps along its
// outward normal, every interface triangle gives n prisms, each split into 3
// tets by the lowest-node rule of split_prism (so neighbours cut their shared
// quads alike). A ray along the normal then crosses exactly n elements,
// whatever the interface size, which only needs to keep the layers from
// getting too flat (SizeField, kWallLayerShare).
//
// Columns near a cap are turned into the cap plane (rim columns lie in it,
// so the annular caps stay planar). A ray that runs off along the wall
// (past a junction's crease) goes to the nearest exterior point instead.
// Where tets come out flatter than target_dihedral_deg, the offending columns
// are repaired: directions averaged with their neighbours', then (columns
// converging in a concave crease of the exterior) their ends relaxed over the
// exterior. A column that meets the lumen again crosses a wall bridge between
// two lumens (the divider of a bifurcation, where columns from both sides
// would meet): with `bridges` its node, two rings around it and any column
// that stays inverted or under min_dihedral_deg after smoothing are left out,
// and the region they leave (bridge_shell: its interface triangles and the
// lateral faces of the columns around it) is for bridge_fill.hpp; without,
// the extrusion reports failure and the caller meshes the wall by Delaunay.
// With `bridges`, columns that stay invalid away from any bridge (a crease
// between two close branch origins) are left to such a region too, two
// rings wider, so that the Delaunay fill stays local (issue 24).
#pragma once
#include <Eigen/Core>

#include <array>
#include <string>
#include <vector>

#include "data/poly_data.hpp"
#include "mesh/fsi_mesh.hpp"
#include "mesh/tet_primitives.hpp"

namespace tunica::mesh {

struct WallExtrusionInput {
  std::vector<long> node_tags;                 ///< the interface nodes (any ids, all distinct)
  std::vector<Eigen::Vector3d> node_xyz;       ///< their positions
  std::vector<std::array<long, 3>> triangles;  ///< interface triangles, normal away from the fluid
  const data::PolyData* exterior = nullptr;      ///< exterior wall faces (caps dropped)
  const data::PolyData* lumen = nullptr;         ///< lumen wall faces (caps dropped): a column may not re-enter it
  std::vector<SurfaceFace> caps;               ///< the exterior caps (planes), in cap order
  int layers = 1;
  /// Each level's share of its column, 0 to 1 (layers + 1 of them,
  /// increasing); empty: equal steps k / layers.
  std::vector<double> levels;
  long first_tag = 0;                          ///< ids of new nodes start here
  double target_dihedral_deg = 10;             ///< columns of flatter tets are smoothed, up to smoothing_rounds times
  double min_dihedral_deg = 5;                 ///< then flatter (or inverted) tets count as failures
  int smoothing_rounds = 40;
  bool bridges = false;                        ///< leave a bridge region instead of failing (see above)
};

struct WallExtrusion {
  std::vector<long> new_tags;                 ///< the nodes added (layers 1..n of every column)
  std::vector<Eigen::Vector3d> new_xyz;
  std::vector<std::array<long, 4>> tets;      ///< positive volume
  std::vector<int> tet_step;                  ///< per tet: its step k (between levels k and k + 1)
  std::vector<std::array<long, 3>> exterior;  ///< top triangles
  std::vector<std::vector<std::array<long, 3>>> cap_faces;  ///< per cap: the lateral faces of the rim columns
  double min_dihedral_deg = 180;
  int smoothed_columns = 0;                   ///< columns whose direction was averaged
  /// With `bridges`: the bridge region's boundary so far, its interface
  /// triangles and the columns' lateral faces (split as their tets split
  /// them), all with normals into the region; its open rims are the column
  /// tops on the exterior.
  std::vector<std::array<long, 3>> bridge_shell;
  int bridge_nodes = 0;                       ///< interface nodes without a column
  std::string failure;                        ///< empty when the extrusion is valid
};

WallExtrusion extrude_wall(const WallExtrusionInput& in);

}  // namespace tunica::mesh
