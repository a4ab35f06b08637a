// Reader of the gmsh mesh.msh that tunica-mesh writes (architecture.md 1, mesh
// tags): physical volumes `fluid` and `wall`, physical surfaces `inlet`,
// `outlet_<branch>`, `interface`, `exterior`, `wall_inlet`,
// `wall_outlet_<branch>`, one node numbering for both volumes. It goes
// through the gmsh API (any format gmsh reads), never a hand-written parser.
// Covered by tests/io/test_msh_reader.cpp.
#pragma once
#include <string>
#include <vector>

#include "data/tet_mesh.hpp"

namespace tunica::io {

struct MshReadOptions {
  /// Physical volumes to keep ("wall" alone for the solid mode); empty: all.
  std::vector<std::string> regions;
  /// Physical surfaces to keep; each must lie on the kept volumes. Empty:
  /// every surface that does (the fluid-only `inlet` drops out of a wall mesh).
  std::vector<std::string> faces;
};

/// Reads `file`. InputError naming the file for: a missing file, a file that
/// is not a gmsh mesh, no tetrahedra in a physical volume, elements other
/// than linear tetrahedra in a physical volume, a volume in two physical
/// groups, a requested region or surface absent (the message lists those
/// present), a surface triangle that is not a face of a kept tetrahedron.
/// Uses its own gmsh session: not to be called while another one is open.
data::TetMesh read_msh(const std::string& file, const MshReadOptions& options = {});

}  // namespace tunica::io
