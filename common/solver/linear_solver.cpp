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

}  // namespace

LinearSolverKind linear_solver_kind(const std::string& name) {
  return name == "fieldsplit"  ? LinearSolverKind::kFieldSplit
         : name == "reused-lu" ? LinearSolverKind::kReusedLu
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
  return kind == LinearSolverKind::kFieldSplit ? "fieldsplit" : kind == LinearSolverKind::kReusedLu ? "reused-lu" : "direct";
}

fem::PetscKsp make_linear_solver(MPI_Comm comm, LinearSolverKind kind) {
  fem::PetscKsp ksp;
  TUNICA_PETSC(KSPCreate(comm, ksp.out()));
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
  return ksp;
}

}  // namespace tunica::solver
