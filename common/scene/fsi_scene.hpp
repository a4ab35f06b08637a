// The `fsi` scene of tunica-solve (issue 10; paper Sec. 3, formulation.md 1-3,
// 6): both regions of mesh.msh in one (v, p) Newton system of the unified
// continuum, the fluid's ALE kernel on `fluid`, the wall's law on `wall`.
//
// - Interface: velocity and displacement continuous (one node), pressure
//   discontinuous (interface twins, fem/interface_split.hpp, tied in the
//   partition and the assembly).
// - Kinematics: the wall's nodes (the interface included) are Lagrangian,
//   u from v by the time scheme; the fluid's are ALE, u = u^ the harmonic
//   extension of the interface displacement (solver/mesh_motion.hpp; the
//   inlet and outlet caps slide in their planes), solved after the
//   predictor and after every Newton correction (UnifiedProblem's
//   after-update hook), the mesh velocity vhat its generalized-alpha rate.
// - Boundary data: case.yaml `fluid` (inlet Q(t) or P(t), outlets; no rigid
//   walls: the lumen is the interface; a flow inlet's velocity is imposed
//   off the interface, whose rim moves with the wall) and
//   `boundary_conditions` (the wall's faces: wall_inlet, wall_outlet_*,
//   exterior; not `interface`, which the fluid loads).
//
// Outputs in <out>: results.xdmf/.h5 on the split mesh (the wall's
// tetrahedra use the twins, so ParaView shows the pressure jump; a twin's
// displacement and velocity are its original's), outlets.csv/.png (inlet
// and outlets: flow, mean pressure, area on the moving geometry), fsi.csv
// (per step: lumen volume, its rate, net inflow, smallest J in each region,
// largest |vhat - v| at the interface), solver-log.json, checkpoint.h5.
#pragma once
#include <mpi.h>

#include <string>
#include <vector>

#include "scene/scene_inputs.hpp"
#include "solver/time_stepper.hpp"

namespace tunica::scene {

/// One row of fsi.csv (at the end of a step).
struct FsiStepMeasure {
  double time = 0;
  double lumen_volume = 0;        ///< deformed fluid region
  double net_inflow = 0;          ///< -sum of int v.n da over inlet and outlets (into the lumen)
  double min_J_fluid = 0, min_J_wall = 0;  ///< det of the deformation gradient (fluid: the mesh map)
  double interface_slip = 0;      ///< max |vhat_{n+am} - v_{n+af}| over interface nodes
  double max_von_mises_wall = 0;  ///< largest von Mises stress of the wall's elements (dyn/cm^2)
  double p99_von_mises_wall = 0;  ///< the von Mises stress exceeded in 1 % of the wall's volume
  double max_displacement_wall = 0;  ///< largest |u| of the wall's nodes (cm)
  std::vector<double> slice_area; ///< per outputs.slices entry: the lumen's section (cm^2)
};

struct FsiRunSummary : solver::RunSummary {
  long n_twins = 0;                      ///< interface pressure twins (nodes of the split mesh beyond n_nodes)
  std::vector<FsiStepMeasure> measures;  ///< the start first
  std::string outlets_file, fsi_file;
};

/// PETSc must be initialized. Collective over `comm`.
FsiRunSummary run_fsi(const SceneInputs& inputs, MPI_Comm comm);

}  // namespace tunica::scene
