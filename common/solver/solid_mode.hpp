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

#include "io/msh_reader.hpp"
#include "material/material_config.hpp"
#include "solver/linear_solver.hpp"  // add_default_petsc_options
#include "solver/time_stepper.hpp"

namespace tunica::solver {

struct SolidRunInputs {
  std::string case_file, level = "coarse";
  std::string mesh_file, fibers_file, out_dir;
  bool restart = false;  ///< continue from <out_dir>/checkpoint.h5 (solver/checkpoint.hpp)
  std::string variant;   ///< an entry of case.yaml's variants ("" for none)
};

using SolidRunSummary = RunSummary;

/// The wall's fibres (kWallQuadraturePoints per wall tetrahedron of `mesh`)
/// from `fibers_file` if its law needs them, else none; InputError if the
/// file is needed and not given, or written for another mesh.
std::vector<material::FiberPair> read_wall_fibers(const material::Materials& materials, const std::string& fibers_file,
                                                  const io::MshMesh& mesh, const std::string& case_file);

/// PETSc must be initialized. Collective over `comm`.
SolidRunSummary run_solid(const SolidRunInputs& inputs, MPI_Comm comm);

}  // namespace tunica::solver
