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
// Inflow profile: w solves -lap w = 1 on the inlet face (P1 on its
// triangles), w = 0 on its rim (nodes shared with any other face); the
// velocity is v = Q(t) w / F (-n_out), F the flux of w along -n_out
// through the inlet triangles, so its flux is Q exactly (P1 integral) on a
// planar or faceted cap. Output: results.xdmf/.h5 (velocity, pressure, stress),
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
#include "solver/fluid_boundary.hpp"
#include "solver/time_stepper.hpp"

namespace tunica::solver {

struct FluidRunInputs {
  std::string case_file, level = "coarse";
  std::string mesh_file, out_dir;
  bool restart = false;  ///< continue from <out_dir>/checkpoint.h5 (solver/checkpoint.hpp)
  std::string variant;   ///< an entry of case.yaml's variants ("" for none)
  /// The rigid-wall flow of the prestress initialization (paper Sec. 2.4):
  /// the case with prestress.flow's dotted keys applied (time, inflow, ...).
  bool initialization = false;
};

struct FluidRunSummary : RunSummary {
  std::string outlets_file;
};

/// PETSc must be initialized. Collective over `comm`.
FluidRunSummary run_fluid(const FluidRunInputs& inputs, MPI_Comm comm);

/// The unit-flux inflow profile of the inlet triangles `faces` (see above):
/// per mesh node w / int w (n . n_t) dA (zero off the inlet and on its rim;
/// n the face's mean normal, n_t a triangle's), so that the velocity
/// profile * n passes a unit flux exactly (P1), planar face or not.
std::vector<double> inflow_profile(const data::TetMesh& mesh, const std::vector<std::array<int, 3>>& faces);

// Pieces of the fluid scene that the FSI scene shares.

/// `fluid.stabilization: {c_t, c_i, c_tauc}` (fem::FluidStabilization's defaults).
fem::FluidStabilization read_stabilization(const ConfigNode& fluid);
/// The faces with an outlet model: the outlets, and a traction inlet as a
/// pressure face without backflow term.
std::vector<OutletSpec> outlet_faces(const FluidBoundary& bc);
/// solver-log.json's physics.outlets: per face its type and backflow beta.
nlohmann::json outlet_physics(const std::vector<OutletSpec>& faces);
/// A flow inlet: v = Q(t) w (-n_out) prescribed at `nodes` (mesh ids; they
/// must be constrained), w the unit-flux inflow_profile of the inlet face.
void prescribe_inflow(UnifiedState& state, const fem::Assembler& assembler, const FluidBoundary& bc,
                      const std::set<int>& nodes);

}  // namespace tunica::solver
