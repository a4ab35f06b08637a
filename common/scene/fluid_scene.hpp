// The `fluid` scene of tunica-solve (issue 8): the fluid region of mesh.msh
// alone with rigid walls (a mesh from `tunica-mesh --lumen-only`, or the
// fluid region of an FSI mesh). The same core as the solid scene: one
// Assembler loop, here with the FluidKernel on region `fluid`, the
// UnifiedState without mesh motion, the TimeStepper and Newton.
//
// Boundary conditions (case.yaml section `fluid`, docs/solver.md "Fluid"):
// inlet Q(t) or P(t), no-slip walls, pressure/resistance/RCR outlets with
// backflow stabilization, parsed by fluid_boundary.hpp (waveforms:
// waveform.hpp, outlet models: outlets.hpp); `stabilization: {c_t, c_i,
// c_tauc}` is read here.
// Inflow profile: solver/fluid_setup.hpp. Output: results.xdmf/.h5 (velocity, pressure, stress),
// outlets.csv (per output step: time, then per inlet/outlet face flow
// int v.n_out dA, mean pressure, area) and its plot outlets.png,
// wall_shear.xdmf/.h5 (WSS on the wall faces) and wall_shear_cycle.vtp
// (TAWSS, OSI; solver/wall_shear.hpp), solver-log.json, checkpoint.h5
// (time.checkpoint_every; --restart continues from it: solver/checkpoint.hpp).
#pragma once
#include <mpi.h>

#include <nlohmann/json.hpp>

#include <set>
#include <string>
#include <vector>

#include "core/config.hpp"
#include "fem/fluid_kernel.hpp"
#include "data/tet_mesh.hpp"
#include "scene/scene_inputs.hpp"
#include "solver/fluid_boundary.hpp"
#include "solver/time_stepper.hpp"

namespace tunica::scene {

struct FluidRunSummary : solver::RunSummary {
  std::string outlets_file;
};

/// PETSc must be initialized. Collective over `comm`.
FluidRunSummary run_fluid(const SceneInputs& inputs, MPI_Comm comm);

}  // namespace tunica::scene
