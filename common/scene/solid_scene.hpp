// The `solid` scene of tunica-solve: the wall region of mesh.msh alone, with
// the case's material, boundary conditions, time stepping and solver
// settings. In three parts, so that other compositions (the fibre stage's
// stress baseline) build a solid problem in memory and solve it without
// files: the problem read and checked (nothing written: bad input is an
// InputError, exit 1, no output), its discrete system on the ranks, and the
// run. run_solid writes <out>/results.xdmf + results.h5 step by step (the
// last complete step stays readable if the run stops), faces.csv,
// <out>/solver-log.json (also after a numerical failure, which is then
// rethrown: exit 2), and checkpoint.h5 with time.checkpoint_every (restart:
// solver/checkpoint.hpp).
#pragma once
#include <mpi.h>

#include <Eigen/Core>

#include <memory>
#include <string>
#include <vector>

#include "data/tet_mesh.hpp"
#include "fem/assembly.hpp"
#include "fem/nodal_constraints.hpp"
#include "fem/partitioned_mesh.hpp"
#include "fem/solid_kernel.hpp"
#include "material/fibers.hpp"
#include "material/material_config.hpp"
#include "material/mixed_solid.hpp"
#include "scene/scene_inputs.hpp"
#include "solver/boundary_conditions.hpp"
#include "solver/linear_solver.hpp"
#include "solver/solver_settings.hpp"
#include "solver/time_stepper.hpp"
#include "solver/unified_state.hpp"

namespace tunica::scene {

/// A solid problem on the wall region, every input read and checked.
struct SolidProblem {
  data::TetMesh mesh;                          ///< the wall region (a layered wall's split, fem/interface_split.hpp)
  std::vector<int> velocity_node;              ///< per node of `mesh`: itself, or a pressure twin's original
  std::shared_ptr<const material::MixedSolid> wall;
  std::vector<material::WallLayerLaw> wall_layers;  ///< a layered wall's laws (Materials::wall_layers)
  std::vector<material::FiberPair> fibers;     ///< per wall quadrature point, empty without
  std::vector<Eigen::Matrix3d> prestress;      ///< sigma0 per wall quadrature point, empty without
  std::vector<solver::BoundaryCondition> bcs;
  solver::TimeSettings time;
  solver::SolverSettings settings;
};

/// The case's solid problem (sections material, boundary_conditions, time,
/// solver) on the wall of `in.mesh_file`, its fibres and prestress.
SolidProblem read_solid_problem(const SceneInputs& in, const CaseConfig& config);

/// Its discrete system on `comm`: the partition, the constraints and face
/// loads of its boundary conditions, the solid kernel on the wall, the
/// assembler, the state at rest and the linear solver. Collective.
class SolidSystem {
 public:
  SolidSystem(const SolidProblem& problem, MPI_Comm comm);
  SolidSystem(const SolidSystem&) = delete;
  SolidSystem& operator=(const SolidSystem&) = delete;

  const fem::PartitionedMesh pm;
  const fem::NodalConstraints constraints;
  const solver::FaceLoads loads;
  const fem::SolidKernel kernel;

 private:
  std::vector<const fem::VolumeKernel*> kernels_;  // before the assembler, which keeps them

 public:
  fem::Assembler assembler;
  solver::UnifiedState state;
  fem::PetscKsp ksp;
};

/// The Cauchy stress of every wall tetrahedron owned by this rank (global
/// tet id, stress) at the system's current state.
std::vector<std::pair<int, Eigen::Matrix3d>> cauchy_stress(SolidSystem& system);

using SolidRunSummary = solver::RunSummary;

/// PETSc must be initialized. Collective over `comm`.
SolidRunSummary run_solid(const SceneInputs& inputs, MPI_Comm comm);

}  // namespace tunica::scene
