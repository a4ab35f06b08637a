// Local node relocation to lift the worst tetrahedra of a finished mesh
// (optimization-based smoothing, Freitag & Ollivier-Gooch 1997): a node of a
// bad tetrahedron moves to where the smallest dihedral angle of the
// tetrahedra around it is largest, among a few trial positions, and only when
// that angle grows. Surface nodes move within their surface (a projection),
// fixed nodes never. So the mesh's smallest angle can only grow, and the
// topology is kept.
//
// Why it is needed: at parallel-branches' crotch gmsh's exterior surface mesh
// has edges ten times shorter than their neighbours in the crease, and the
// Delaunay wall's tetrahedra on them come out at 4.6-6.1 degrees, varying run
// to run; moving the crease nodes apart along the exterior lifts them.
#pragma once
#include <Eigen/Core>

#include <array>
#include <functional>
#include <vector>

namespace tunica::mesh {

enum class NodeFreedom : char { fixed, free, on_surface };

struct RelocationOptions {
  double target_deg = 12;  ///< tetrahedra under this are worked on
  int sweeps = 8;          ///< passes over them
};

struct RelocationReport {
  double before_deg = 180, after_deg = 180;  ///< smallest dihedral angle of the tets handed in
  int moves = 0;                             ///< accepted node moves
  int bad_before = 0, bad_after = 0;         ///< tets under target_deg
};

/// Relocates nodes of `tets` (positively oriented) in place. `project` maps a
/// point to the surface of an on_surface node (called with the node's id).
RelocationReport relocate_nodes(std::vector<Eigen::Vector3d>& nodes, const std::vector<std::array<int, 4>>& tets,
                                const std::vector<NodeFreedom>& freedom,
                                const std::function<Eigen::Vector3d(int, const Eigen::Vector3d&)>& project,
                                const RelocationOptions& options = {});

}  // namespace tunica::mesh
