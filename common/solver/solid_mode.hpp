// The `solid` scene of tunica-solve (DESIGN 3 "solid only (inflation tests)"):
// the wall region of mesh.msh alone, with the case's material, boundary
// conditions, time stepping and solver settings. Reads and checks every
// input before writing anything (bad input: InputError, exit 1, no output);
// then writes <out>/results.xdmf + results.h5 step by step (the last
// complete step stays readable if the run stops) and <out>/solver-log.json
// (also after a numerical failure, which is then rethrown: exit 2), and
// checkpoint.h5 with time.checkpoint_every (restart: solver/checkpoint.hpp).
#pragma once
#include <mpi.h>

#include <string>
#include <vector>

#include <Eigen/Core>

#include "fem/quadrature.hpp"
#include "data/tet_mesh.hpp"
#include "material/material_config.hpp"
#include "solver/linear_solver.hpp"  // add_default_petsc_options
#include "solver/time_stepper.hpp"

namespace tunica::solver {

struct SolidRunInputs {
  std::string case_file, level = "coarse";
  std::string mesh_file, fibers_file, out_dir;
  std::string prestress_file;  ///< prestress.h5 of tunica-prestress ("" for none)
  bool restart = false;  ///< continue from <out_dir>/checkpoint.h5 (solver/checkpoint.hpp)
  std::string variant;   ///< an entry of case.yaml's variants ("" for none)
};

using SolidRunSummary = RunSummary;

/// The wall's fibres (kWallQuadraturePoints per wall tetrahedron of `mesh`)
/// from `fibers_file` if its law needs them, else none; InputError if the
/// file is needed and not given, or written for another mesh.
std::vector<material::FiberPair> read_wall_fibers(const material::Materials& materials, const std::string& fibers_file,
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

/// PETSc must be initialized. Collective over `comm`.
SolidRunSummary run_solid(const SolidRunInputs& inputs, MPI_Comm comm);

}  // namespace tunica::solver
