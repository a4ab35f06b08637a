// The wall's per-quadrature-point inputs of a solid or FSI problem: the
// fibre directions (when its law needs them) and the prestress sigma0, read
// for the wall tetrahedra and laid out over every tetrahedron as the
// Assembler takes them.
#pragma once
#include <Eigen/Core>

#include <string>
#include <vector>

#include "data/tet_mesh.hpp"
#include "fem/quadrature.hpp"
#include "material/fibers.hpp"
#include "material/material_config.hpp"

namespace tunica::solver {

/// The wall's fibres (kWallQuadraturePoints per wall tetrahedron of `mesh`)
/// from `fibers_file` if its law needs them, else none; InputError if the
/// file is needed and not given, or written for another mesh.
std::vector<material::FiberPair> read_wall_fibers(const material::Materials& materials, const std::string& fibers_file,
                                                  const data::TetMesh& mesh, const std::string& case_file);

/// The wall's law of each tissue layer of `mesh` (the SolidKernel's
/// layers): the layers of a layered material.wall, matched to the mesh's by
/// name and order; `wall` for every layer of a layered mesh with one law;
/// that one law for a one-layer wall. InputError naming material.wall when
/// the material's layers are not the mesh's. The laws are lent from `wall`
/// and `layers` (Materials::wall, ::wall_layers).
std::vector<const material::MixedSolid*> wall_laws(const material::MixedSolid* wall,
                                                   const std::vector<material::WallLayerLaw>& layers,
                                                   const data::TetMesh& mesh, const std::string& case_file);

/// sigma0 from `prestress_file` (kWallQuadraturePoints per wall tetrahedron
/// of `mesh`), none if the name is empty; InputError as read_prestress_file.
std::vector<Eigen::Matrix3d> read_wall_prestress(const std::string& prestress_file, const data::TetMesh& mesh);

/// Values at the wall's quadrature points (kWallQuadraturePoints per wall
/// tetrahedron, mesh order) spread over every tetrahedron of `mesh`, T{}
/// off the wall: the layout the Assembler takes. Empty stays empty.
template <class T>
std::vector<T> on_every_tet(const data::TetMesh& mesh, const std::vector<T>& wall_values) {
  if (wall_values.empty()) return {};
  constexpr size_t n = fem::kWallQuadraturePoints;
  const int wall = mesh.region_index("wall");
  std::vector<T> all(mesh.tets.size() * n, T{});
  size_t k = 0;
  for (size_t t = 0; t < mesh.tets.size(); ++t)
    if (mesh.tet_region[t] == wall)
      for (size_t q = 0; q < n; ++q) all[t * n + q] = wall_values[k++];
  return all;
}

}  // namespace tunica::solver
