#include "solver/mesh_motion.hpp"

#include <petscksp.h>

#include <string>

#include "core/error.hpp"
#include "solver/linear_solver.hpp"

namespace tunica::solver {

namespace {

std::vector<const fem::VolumeKernel*> region_kernel(const fem::PartitionedMesh& pm, int region,
                                                     const fem::VolumeKernel* k) {
  std::vector<const fem::VolumeKernel*> kernels(pm.mesh().region_names.size(), nullptr);
  kernels.at(size_t(region)) = k;
  return kernels;
}

fem::NodalConstraints mesh_constraints(const fem::PartitionedMesh& pm, int region, const MeshBoundary& b) {
  const data::TetMesh& mesh = pm.mesh();
  fem::NodalConstraints c(int(mesh.nodes.size()));
  std::vector<char> moving(mesh.nodes.size(), 0);
  for (size_t t = 0; t < mesh.tets.size(); ++t)
    if (mesh.tet_region[t] == region)
      for (int v : mesh.tets[t]) moving[size_t(v)] = 1;
  for (const auto& [node, normal] : b.sliding) c.constrain(node, normal.normalized());
  for (int node : b.prescribed) c.fix(node);
  for (size_t v = 0; v < moving.size(); ++v)
    if (!moving[v]) c.fix(int(v));
  return c;
}

}  // namespace

MeshMotion::MeshMotion(const fem::PartitionedMesh& pm, int region, const MeshBoundary& boundary,
                       MeshSolver solver)
    : constraints_(mesh_constraints(pm, region, boundary)),
      assembler_(pm, region_kernel(pm, region, &kernel_), {}, constraints_, nullptr) {
  K_ = assembler_.create_matrix();
  // Every row's diagonal as an explicit zero before the assembly, so that the
  // final assembly keeps its slot: inserted after it, in the rows no element
  // of the region reaches (the wall's), each entry moved the rest of the
  // matrix (t-junction coarse: 90 s of memmove before the first step).
  {
    PetscInt first = 0, end = 0;
    TUNICA_PETSC(MatGetOwnershipRange(K_, &first, &end));
    for (PetscInt i = first; i < end; ++i) TUNICA_PETSC(MatSetValue(K_, i, i, 0.0, INSERT_VALUES));
    TUNICA_PETSC(MatAssemblyBegin(K_, MAT_FLUSH_ASSEMBLY));
    TUNICA_PETSC(MatAssemblyEnd(K_, MAT_FLUSH_ASSEMBLY));
  }
  // The element blocks are (int grad N_A . grad N_B) I: of a 4x4 node block
  // only the three diagonal entries are not zero (all nine at a sliding
  // node, rotated into its basis). Stored without the zeros the operator
  // has about a quarter of the block pattern's entries, which its LU's
  // fill, every CG product and the AMG hierarchy see.
  TUNICA_PETSC(MatSetOption(K_, MAT_IGNORE_ZERO_ENTRIES, PETSC_TRUE));
  R_ = assembler_.create_vector();
  x_ = assembler_.create_vector();
  zero_ = assembler_.create_vector();
  fem::StageCoefficients c;
  assembler_.assemble(zero_, zero_, zero_, c, 0.0, R_, K_);
  // Rows no element of the region reaches (pressure slots of nodes outside
  // it): a unit diagonal keeps the operator nonsingular; their increment is 0.
  fem::PetscVec d = assembler_.create_vector();
  TUNICA_PETSC(MatGetDiagonal(K_, d));
  PetscScalar* a;
  PetscInt n;
  TUNICA_PETSC(VecGetLocalSize(d, &n));
  TUNICA_PETSC(VecGetArray(d, &a));
  for (PetscInt i = 0; i < n; ++i)
    if (a[i] == 0) a[i] = 1;
  TUNICA_PETSC(VecRestoreArray(d, &a));
  TUNICA_PETSC(MatDiagonalSet(K_, d, INSERT_VALUES));  // into the kept slots: no new nonzero

  TUNICA_PETSC(KSPCreate(pm.comm(), ksp_.out()));
  TUNICA_PETSC(KSPSetOptionsPrefix(ksp_, "mesh_"));
  // The operator never changes: factored (or its AMG hierarchy built) once;
  // every extension (one per Newton correction, and one per Krylov
  // iteration of a Jacobian-free Newton) is then two triangular solves, or
  // a few CG iterations.
  PC pc;
  TUNICA_PETSC(KSPGetPC(ksp_, &pc));
  if (solver == MeshSolver::kLu) {
    set_direct_lu(ksp_);
  } else {
    // The operator is symmetric positive definite: the constraints are
    // eliminated symmetrically in each node's basis (unit rows and columns).
    TUNICA_PETSC(KSPSetType(ksp_, KSPCG));
    TUNICA_PETSC(KSPSetTolerances(ksp_, 1e-8, 1e-300, PETSC_DEFAULT, 500));
    TUNICA_PETSC(KSPSetNormType(ksp_, KSP_NORM_UNPRECONDITIONED));
    TUNICA_PETSC(PCSetType(pc, PCGAMG));
  }
  TUNICA_PETSC(KSPSetOperators(ksp_, K_, K_));
  TUNICA_PETSC(KSPSetFromOptions(ksp_));
  TUNICA_PETSC(KSPSetUp(ksp_));
}

int MeshMotion::extend(Vec u) {
  const double start = MPI_Wtime();
  fem::StageCoefficients c;
  assembler_.assemble(u, zero_, zero_, c, 0.0, R_, nullptr);
  TUNICA_PETSC(VecScale(R_, -1.0));
  TUNICA_PETSC(KSPSolve(ksp_, R_, x_));
  KSPConvergedReason reason;
  TUNICA_PETSC(KSPGetConvergedReason(ksp_, &reason));
  PetscInt its;
  TUNICA_PETSC(KSPGetIterationNumber(ksp_, &its));
  if (reason < 0) {
    PetscReal norm;
    TUNICA_PETSC(KSPGetResidualNorm(ksp_, &norm));
    throw NumericalError("mesh motion (harmonic extension)", norm,
                         "the linear solve did not converge (KSP reason " + std::to_string(int(reason)) + " after " +
                             std::to_string(int(its)) + " iterations)",
                         "check the -mesh_ PETSc options (e.g. -mesh_ksp_type cg -mesh_pc_type gamg -mesh_ksp_rtol 1e-12)");
  }
  assembler_.to_cartesian(x_);
  TUNICA_PETSC(VecAXPY(u, 1.0, x_));
  fem::update_ghosts(u);
  seconds_ += MPI_Wtime() - start;
  return int(its);
}

}  // namespace tunica::solver
