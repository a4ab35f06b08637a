// The linear tetrahedral mesh of fluid and wall that the solver, the fibre
// and prestress stages share: nodes, tetrahedra by region, named boundary
// faces, and the numbering back to the whole file. io/msh_reader fills it
// from the gmsh file tunica-mesh writes.
#pragma once
#include <Eigen/Core>

#include <array>
#include <cstddef>
#include <map>
#include <string>
#include <vector>

namespace tunica::data {

/// A linear tetrahedral mesh with named regions and boundary faces.
/// Node ids are 0-based and compact: the nodes of the kept tetrahedra, in
/// ascending gmsh node tag. For Tunica's files (tags 1..N) and all regions
/// kept, node i has tag i + 1: the numbering of FsiMesh and mesh.vtu.
struct TetMesh {
  std::string file;
  std::vector<Eigen::Vector3d> nodes;
  std::vector<std::array<int, 4>> tets;   ///< node ids, orientation as in the file
  std::vector<int> tet_region;            ///< per tet: index into region_names
  std::vector<std::string> region_names;  ///< kept physical volumes, by physical tag
  std::vector<int> region_tags;           ///< their physical tags (fluid 1, wall 2)
  /// Per kept physical surface: its triangles (node ids, orientation as in the file).
  std::map<std::string, std::vector<std::array<int, 3>>> faces;
  /// Per node: its id in the whole file's numbering (all nodes of all
  /// tetrahedra, ascending tag), so that fields of a wall-only mesh can be
  /// matched with those of the full mesh. The identity when nothing was dropped.
  std::vector<int> original_node;
  std::size_t n_original_nodes = 0;
  std::vector<std::size_t> node_tags;     ///< per node: its gmsh tag
  /// A layered wall (physical volumes wall_<layer>, read as the region
  /// "wall"): the layers from the lumen out, and per tet its layer (-1 in
  /// the fluid). Both empty for a one-layer wall.
  std::vector<std::string> layer_names;
  std::vector<int> tet_layer;

  /// Index of region `name` in region_names, -1 if absent.
  int region_index(const std::string& name) const;
  bool compacted() const { return nodes.size() != n_original_nodes; }
};

}  // namespace tunica::data
