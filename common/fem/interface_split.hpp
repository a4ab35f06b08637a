// The pressure is discontinuous across the fluid-solid interface while the
// velocity and displacement are continuous (formulation.md 1, "Interface";
// PERIGEE renumbers the interface nodes of the solid elements in the
// pressure connectivity). Here the split is made on the mesh: every
// interface node gets a twin, the solid's tetrahedra and boundary faces use
// the twins, and `velocity_node` ties each twin to its fluid-side original.
// The assembly then takes velocity and displacement of a node from its
// velocity node (one set of unknowns on both sides) and its pressure from
// the node itself (two pressures at an interface point). Twins are appended
// after the original nodes, in ascending order of their originals.
#pragma once
#include <string>
#include <vector>

#include "data/tet_mesh.hpp"
#include "fem/nodal_constraints.hpp"

namespace tunica::fem {

struct InterfaceSplit {
  data::TetMesh mesh;                  ///< the twins appended; solid tets and faces renumbered
  std::vector<int> velocity_node;    ///< per node of `mesh`: itself, or a twin's original
  int n_twins = 0;
  bool is_twin(int node) const { return velocity_node[size_t(node)] != node; }
};

/// `mesh` as it is: every node its own velocity node, no twins.
InterfaceSplit unsplit(const data::TetMesh& mesh);

/// Splits `mesh` along the nodes shared by region `solid` and any other
/// region (the `interface`). Faces: the triangles of a physical surface
/// that are faces of solid tetrahedra only move to the twins; those shared
/// by both sides (the interface itself) keep the fluid-side nodes. A mesh
/// with no shared nodes comes back unchanged (every node its own velocity node).
InterfaceSplit split_interface_pressure(const data::TetMesh& mesh, const std::string& solid = "wall");

/// The pressure is discontinuous across a layered wall's layer interfaces
/// too (the mean stress jumps with the law, the traction does not): `split`
/// split again along each, the outer layer's tets on twins whose velocity
/// nodes are their originals'. Unchanged for a wall of one layer.
InterfaceSplit split_layer_pressure(InterfaceSplit split);

/// Constraints given on the nodes of a split mesh, put on their velocity
/// nodes (InterfaceSplit::velocity_node).
void constrain_at_velocity_nodes(const NodalConstraints& on_split, const std::vector<int>& velocity_node,
                                 NodalConstraints& into);

}  // namespace tunica::fem
