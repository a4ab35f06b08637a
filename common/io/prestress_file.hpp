// prestress.h5: the wall's prestress sigma0 per quadrature point (architecture.md 1,
// stage 6: `tunica-prestress` writes it by the paper's Algorithm 3,
// `tunica-solve --prestress` reads it; formulation.md 7.1).
//
// Dataset (float64, row-major):
//   /sigma0  [n_wall_tets, 5, 6]  Cauchy stress, dyn/cm^2, in the order
//                                 xx, yy, zz, yz, xz, xy (formulation.md 7.1)
// under the header of io/wall_quadrature_file.hpp (format "tunica-prestress"),
// whose mesh signature refuses a prestress computed on another mesh.
// Covered by tests/io/test_prestress_file.cpp.
#pragma once
#include <Eigen/Core>

#include <string>
#include <vector>

#include "io/msh_reader.hpp"
#include "io/wall_quadrature_file.hpp"

namespace tunica::io {

/// Writes sigma0 (kWallQuadraturePoints symmetric tensors per wall
/// tetrahedron of `signature`, tetrahedron-major), whole or not at all.
void write_prestress_file(const std::string& file, const MeshSignature& signature,
                          const std::vector<Eigen::Matrix3d>& sigma0);

/// Reads sigma0 for `mesh` (read with its `wall` region). InputError naming
/// the file for what WallQuadratureFile refuses and for a value that is not
/// finite (naming the tetrahedron and point).
std::vector<Eigen::Matrix3d> read_prestress_file(const std::string& file, const data::TetMesh& mesh);

}  // namespace tunica::io
