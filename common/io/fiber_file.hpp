// fibers.h5: the GOH fibre directions per wall quadrature point (architecture.md 1,
// stage 5 `tunica-fiber` writes it, `tunica-solve` reads it; docs/solver.md
// "fibers.h5").
//
// Datasets (float64, row-major):
//   /fiber_a0, /fiber_b0           [n_wall_tets, 5, 3]  unit vectors, reference configuration
//   /e_r, /e_c, /e_a (optional)    [n_wall_tets, 5, 3]  the local basis they came from
//   /quadrature_points (optional)  [n_wall_tets, 5, 3]  where (reference coordinates)
// The header (format "tunica-fibers", the quadrature rule, the mesh
// signature that detects fibres written for another mesh) is that of
// io/wall_quadrature_file.hpp.
// Covered by tests/io/test_fiber_file.cpp.
#pragma once
#include <Eigen/Core>

#include <cstdint>
#include <string>
#include <vector>

#include "io/msh_reader.hpp"
#include "io/wall_quadrature_file.hpp"
#include "material/fibers.hpp"

namespace tunica::io {

/// fiber_mesh_signature is wall_mesh_signature (io/wall_quadrature_file.hpp).
inline MeshSignature fiber_mesh_signature(const data::TetMesh& mesh) { return wall_mesh_signature(mesh); }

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
/// FiberPair::n0 is /e_r where the file has it, else zero.
std::vector<material::FiberPair> read_fiber_file(const std::string& file, const data::TetMesh& mesh);

}  // namespace tunica::io
