// Reader of the gmsh mesh.msh that tunica-mesh writes (DESIGN section 1, mesh
// tags): physical volumes `fluid` and `wall`, physical surfaces `inlet`,
// `outlet_<branch>`, `interface`, `exterior`, `wall_inlet`,
// `wall_outlet_<branch>`, one node numbering for both volumes. It goes
// through the gmsh API (any format gmsh reads), never a hand-written parser.
// Covered by tests/io/test_msh_reader.cpp.
#pragma once
#include <Eigen/Core>

#include <array>
#include <cstddef>
#include <map>
#include <string>
#include <vector>

namespace tunica::io {

struct MshReadOptions {
  /// Physical volumes to keep ("wall" alone for the solid mode); empty: all.
  std::vector<std::string> regions;
  /// Physical surfaces to keep; each must lie on the kept volumes. Empty:
  /// every surface that does (the fluid-only `inlet` drops out of a wall mesh).
  std::vector<std::string> faces;
};

/// A linear tetrahedral mesh with named regions and boundary faces.
/// Node ids are 0-based and compact: the nodes of the kept tetrahedra, in
/// ascending gmsh node tag. For Tunica's files (tags 1..N) and all regions
/// kept, node i has tag i + 1: the numbering of FsiMesh and mesh.vtu.
struct MshMesh {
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

  /// Index of region `name` in region_names, -1 if absent.
  int region_index(const std::string& name) const;
  bool compacted() const { return nodes.size() != n_original_nodes; }
};

/// Reads `file`. InputError naming the file for: a missing file, a file that
/// is not a gmsh mesh, no tetrahedra in a physical volume, elements other
/// than linear tetrahedra in a physical volume, a volume in two physical
/// groups, a requested region or surface absent (the message lists those
/// present), a surface triangle that is not a face of a kept tetrahedron.
/// Uses its own gmsh session: not to be called while another one is open.
MshMesh read_msh(const std::string& file, const MshReadOptions& options = {});

}  // namespace tunica::io
