// fibers.h5: the GOH fibre directions per wall quadrature point (DESIGN 1,
// stage 5 `tunica-fiber` writes it, `tunica-solve` reads it; docs/solver.md
// "fibers.h5").
//
// Datasets (float64, row-major):
//   /fiber_a0, /fiber_b0           [n_wall_tets, 5, 3]  unit vectors, reference configuration
//   /e_r, /e_c, /e_a (optional)    [n_wall_tets, 5, 3]  the local basis they came from
//   /quadrature_points (optional)  [n_wall_tets, 5, 3]  where (reference coordinates)
// Attributes of the root group:
//   format "tunica-fibers", version 1,
//   quadrature_rule "tet5-degree3" (fem::kWallQuadrature, points in the order of
//   TetQuadrature::xi), n_quadrature_points 5,
//   mesh_n_nodes      nodes of the whole mesh.msh (every region),
//   mesh_n_wall_tets  tetrahedra of the `wall` region,
//   wall_connectivity_fnv1a64  "0x%016x": FNV-1a (64 bit) of the wall
//     tetrahedra's node ids in the whole-mesh numbering, 0-based, as int64
//     little-endian, 4 per tetrahedron in read_msh order.
// Tetrahedron k of the datasets is the k-th wall tetrahedron of read_msh.
// The three signature values detect fibres written for another mesh.
// Covered by tests/io/test_fiber_file.cpp.
#pragma once
#include <Eigen/Core>

#include <cstdint>
#include <string>
#include <vector>

#include "io/msh_reader.hpp"
#include "material/fibers.hpp"

namespace tunica::io {

struct MeshSignature {
  std::int64_t n_nodes = 0;     ///< of the whole mesh
  std::int64_t n_wall_tets = 0;
  std::uint64_t wall_connectivity_hash = 0;
  bool operator==(const MeshSignature& o) const {
    return n_nodes == o.n_nodes && n_wall_tets == o.n_wall_tets && wall_connectivity_hash == o.wall_connectivity_hash;
  }
};

/// The signature of `mesh`'s `wall` region, read whole or wall only (the
/// same value either way). InputError if the mesh has no `wall` region.
MeshSignature fiber_mesh_signature(const MshMesh& mesh);

struct FiberField {
  MeshSignature signature;
  /// kWallQuadraturePoints per wall tetrahedron, tetrahedron-major.
  std::vector<material::FiberPair> fibers;
  /// Optional, same layout (empty when absent).
  std::vector<Eigen::Vector3d> e_r, e_c, e_a, points;
};

/// Writes `field` (through a temporary name: the file appears complete or not at all).
void write_fiber_file(const std::string& file, const FiberField& field);

/// Reads the fibres for `mesh` (read with the `wall` region). InputError
/// naming the file for: not a fibers.h5, another quadrature rule, a
/// signature that differs from the mesh's ("fibres written for another
/// mesh"), wrong dataset shapes, directions that are not unit vectors.
std::vector<material::FiberPair> read_fiber_file(const std::string& file, const MshMesh& mesh);

}  // namespace tunica::io
