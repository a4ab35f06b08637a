#include "solver/linear_solver.hpp"

#include <cstdlib>
#include <sstream>
#include <vector>

#include "core/error.hpp"

namespace tunica::solver {

namespace {

bool is_number(const std::string& s) {
  char* end = nullptr;
  std::strtod(s.c_str(), &end);
  return !s.empty() && end && *end == '\0';
}

// FORMULATION 8's SIMPLE preset with BoomerAMG on both blocks; FGMRES so
// that a user may make the inner solves Krylov (a non-constant preconditioner).
const char* kFieldSplitDefaults =
    "-ksp_type fgmres -ksp_gmres_restart 200 -ksp_rtol 1e-8 -ksp_max_it 1000 "
    "-pc_fieldsplit_type schur -pc_fieldsplit_schur_fact_type full -pc_fieldsplit_schur_precondition selfp "
    "-fieldsplit_v_ksp_type preonly -fieldsplit_v_pc_type hypre -fieldsplit_v_pc_hypre_type boomeramg "
    "-fieldsplit_p_ksp_type preonly -fieldsplit_p_pc_type hypre -fieldsplit_p_pc_hypre_type boomeramg";

// The block preconditioner (linear_solver.hpp; docs/solver.md "Block
// preconditioner"): the inner solve's options under `block_`.
const char* kBlockDefaults =
    "-ksp_type fgmres -ksp_gmres_restart 100 -ksp_max_it 200 "
    "-block_ksp_type gmres -block_ksp_gmres_restart 100 -block_ksp_rtol 1e-2 -block_ksp_max_it 300 "
    "-block_pc_type fieldsplit -block_pc_fieldsplit_type schur -block_pc_fieldsplit_schur_fact_type full "
    "-block_pc_fieldsplit_schur_precondition selfp "
    "-block_fieldsplit_v_ksp_type preonly -block_fieldsplit_v_pc_type gamg "
    "-block_fieldsplit_p_ksp_type preonly -block_fieldsplit_p_pc_type hypre "
    "-block_fieldsplit_p_pc_hypre_type boomeramg";

// The block preconditioner's field split over pm's rows (make_linear_solver).
void set_field_split_layout(KSP ksp, const fem::PartitionedMesh& pm) {
  PC pc;
  TUNICA_PETSC(KSPGetPC(ksp, &pc));
  PetscBool nested = PETSC_FALSE;
  TUNICA_PETSC(PetscObjectTypeCompare(reinterpret_cast<PetscObject>(pc), PCKSP, &nested));
  if (nested) {
    KSP inner;
    TUNICA_PETSC(PCKSPGetKSP(pc, &inner));
    TUNICA_PETSC(KSPGetPC(inner, &pc));
  }
  PetscBool split = PETSC_FALSE;
  TUNICA_PETSC(PetscObjectTypeCompare(reinterpret_cast<PetscObject>(pc), PCFIELDSPLIT, &split));
  if (!split) return;  // a user's -block_pc_type
  const PetscInt n = pm.n_owned(), first = 4 * pm.first_owned();
  std::vector<PetscInt> v(3 * static_cast<size_t>(n)), p(static_cast<size_t>(n));
  for (PetscInt i = 0; i < n; ++i) {
    for (int c = 0; c < 3; ++c) v[size_t(3 * i + c)] = first + 4 * i + c;
    p[size_t(i)] = first + 4 * i + 3;
  }
  fem::PetscIs is_v, is_p;
  TUNICA_PETSC(ISCreateGeneral(pm.comm(), 3 * n, v.data(), PETSC_COPY_VALUES, is_v.out()));
  TUNICA_PETSC(ISSetBlockSize(is_v, 3));
  TUNICA_PETSC(ISCreateGeneral(pm.comm(), n, p.data(), PETSC_COPY_VALUES, is_p.out()));
  // The rigid-body modes of the velocity block: the wall's elastic near-null
  // space; for the fluid's mass-and-viscous rows the translations are the
  // smooth modes AMG must keep, and the rotations do no harm.
  fem::PetscVec coords;
  TUNICA_PETSC(VecCreateMPI(pm.comm(), 3 * n, PETSC_DETERMINE, coords.out()));
  TUNICA_PETSC(VecSetBlockSize(coords, 3));
  PetscScalar* x;
  TUNICA_PETSC(VecGetArray(coords, &x));
  for (PetscInt i = 0; i < n; ++i)
    for (int c = 0; c < 3; ++c) x[3 * i + c] = pm.mesh().nodes[size_t(pm.owned_nodes()[size_t(i)])][c];
  TUNICA_PETSC(VecRestoreArray(coords, &x));
  fem::PetscHandle<MatNullSpace, MatNullSpaceDestroy> modes;
  TUNICA_PETSC(MatNullSpaceCreateRigidBody(coords, modes.out()));
  TUNICA_PETSC(PetscObjectCompose(reinterpret_cast<PetscObject>(is_v.get()), "nearnullspace",
                                  reinterpret_cast<PetscObject>(modes.get())));
  TUNICA_PETSC(PCFieldSplitSetIS(pc, "v", is_v));
  TUNICA_PETSC(PCFieldSplitSetIS(pc, "p", is_p));
}

}  // namespace

LinearSolverKind linear_solver_kind(const std::string& name) {
  return name == "fieldsplit"  ? LinearSolverKind::kFieldSplit
         : name == "reused-lu" ? LinearSolverKind::kReusedLu
         : name == "block"     ? LinearSolverKind::kBlock
                               : LinearSolverKind::kDirect;
}

void add_default_petsc_options(const std::string& options, const std::string& file, const std::string& key) {
  std::istringstream in(options);
  std::vector<std::string> tokens;
  for (std::string t; in >> t;) tokens.push_back(t);
  for (size_t i = 0; i < tokens.size(); ++i) {
    const std::string& name = tokens[i];
    if (name.size() < 2 || name[0] != '-' || is_number(name))
      throw InputError(file, "key " + key, "expected PETSc options '-name [value] ...', got '" + name + "'");
    std::string value;
    if (i + 1 < tokens.size() && (tokens[i + 1][0] != '-' || is_number(tokens[i + 1]))) value = tokens[++i];
    PetscBool set;
    TUNICA_PETSC(PetscOptionsHasName(nullptr, nullptr, name.c_str(), &set));
    if (!set) TUNICA_PETSC(PetscOptionsSetValue(nullptr, name.c_str(), value.empty() ? nullptr : value.c_str()));
  }
}

const char* linear_solver_name(LinearSolverKind kind) {
  switch (kind) {
    case LinearSolverKind::kFieldSplit: return "fieldsplit";
    case LinearSolverKind::kReusedLu: return "reused-lu";
    case LinearSolverKind::kBlock: return "block";
    default: return "direct";
  }
}

bool keeps_preconditioner(LinearSolverKind kind) {
  return kind == LinearSolverKind::kReusedLu || kind == LinearSolverKind::kBlock;
}

fem::PetscKsp make_linear_solver(const fem::PartitionedMesh& pm, LinearSolverKind kind) {
  fem::PetscKsp ksp;
  TUNICA_PETSC(KSPCreate(pm.comm(), ksp.out()));
  PC pc;
  TUNICA_PETSC(KSPGetPC(ksp, &pc));
  if (kind == LinearSolverKind::kDirect) {
    TUNICA_PETSC(KSPSetType(ksp, KSPPREONLY));
    TUNICA_PETSC(PCSetType(pc, PCLU));
    TUNICA_PETSC(PCFactorSetMatSolverType(pc, MATSOLVERMUMPS));
  } else if (kind == LinearSolverKind::kReusedLu) {
    TUNICA_PETSC(KSPSetType(ksp, KSPGMRES));
    TUNICA_PETSC(KSPGMRESSetRestart(ksp, 60));
    TUNICA_PETSC(KSPSetTolerances(ksp, 1e-10, 1e-50, PETSC_DEFAULT, 60));
    TUNICA_PETSC(PCSetType(pc, PCLU));
    TUNICA_PETSC(PCFactorSetMatSolverType(pc, MATSOLVERMUMPS));
  } else if (kind == LinearSolverKind::kBlock) {
    add_default_petsc_options(kBlockDefaults, "(built-in)", "solver.linear: block");
    TUNICA_PETSC(KSPSetType(ksp, KSPFGMRES));  // the inner solve is not a fixed linear map
    TUNICA_PETSC(PCSetType(pc, PCKSP));
    KSP inner;
    TUNICA_PETSC(PCKSPGetKSP(pc, &inner));
    TUNICA_PETSC(KSPSetOptionsPrefix(inner, "block_"));
  } else {
    add_default_petsc_options(kFieldSplitDefaults, "(built-in)", "solver.linear: fieldsplit");
    TUNICA_PETSC(KSPSetType(ksp, KSPFGMRES));
    TUNICA_PETSC(PCSetType(pc, PCFIELDSPLIT));
    TUNICA_PETSC(PCFieldSplitSetBlockSize(pc, 4));
    const PetscInt v[3] = {0, 1, 2}, p[1] = {3};
    TUNICA_PETSC(PCFieldSplitSetFields(pc, "v", 3, v, v));
    TUNICA_PETSC(PCFieldSplitSetFields(pc, "p", 1, p, p));
  }
  TUNICA_PETSC(KSPSetFromOptions(ksp));
  if (kind == LinearSolverKind::kBlock) set_field_split_layout(ksp, pm);
  return ksp;
}

}  // namespace tunica::solver
