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

// formulation.md 8's SIMPLE preset with BoomerAMG on both blocks; FGMRES so
// that a user may make the inner solves Krylov (a non-constant preconditioner).
const char* kFieldSplitDefaults =
    "-ksp_type fgmres -ksp_gmres_restart 200 -ksp_rtol 1e-8 -ksp_max_it 1000 "
    "-pc_fieldsplit_type schur -pc_fieldsplit_schur_fact_type full -pc_fieldsplit_schur_precondition selfp "
    "-fieldsplit_v_ksp_type preonly -fieldsplit_v_pc_type hypre -fieldsplit_v_pc_hypre_type boomeramg "
    "-fieldsplit_p_ksp_type preonly -fieldsplit_p_pc_type hypre -fieldsplit_p_pc_hypre_type boomeramg";

// The block preconditioner (linear_solver.hpp; docs/solver.md "Block
// preconditioner"): the inner solve's options under `block_`. The velocity
// block's own preconditioner is set in prepare_preconditioner (a split by
// region where there are two, GAMG where there is one).
const char* kBlockDefaults =
    "-ksp_type fgmres -ksp_gmres_restart 100 -ksp_max_it 200 "
    "-block_ksp_type gmres -block_ksp_pc_side right -block_ksp_gmres_restart 100 -block_ksp_rtol 1e-4 "
    "-block_ksp_max_it 300 "
    "-block_pc_type fieldsplit -block_pc_fieldsplit_type schur -block_pc_fieldsplit_schur_fact_type upper "
    "-block_pc_fieldsplit_schur_precondition selfp "
    "-block_fieldsplit_v_ksp_type preonly "
    "-block_fieldsplit_v_pc_fieldsplit_type multiplicative "
    "-block_fieldsplit_v_fieldsplit_fluid_ksp_type preonly -block_fieldsplit_v_fieldsplit_fluid_pc_type gamg "
    "-block_fieldsplit_p_ksp_type preonly -block_fieldsplit_p_pc_type hypre "
    "-block_fieldsplit_p_pc_hypre_type boomeramg -block_fieldsplit_p_pc_hypre_boomeramg_coarsen_type HMIS "
    "-block_fieldsplit_p_pc_hypre_boomeramg_interp_type ext+i -block_fieldsplit_p_pc_hypre_boomeramg_strong_threshold 0.5 "
    "-block_fieldsplit_p_pc_hypre_boomeramg_P_max 4 -block_fieldsplit_p_pc_hypre_boomeramg_agg_nl 1";

// The inner solve's iteration count, kept on the outer KSP.
constexpr const char* kInnerIterations = "tunica_block_inner_iterations";

PetscErrorCode count_iterations(KSP, PetscInt it, PetscReal, void* counter) {
  if (it > 0) ++*static_cast<long*>(counter);
  return 0;
}

PetscErrorCode delete_counter(void* counter) {
  delete static_cast<long*>(counter);
  return 0;
}

// A counter of `inner`'s iterations, composed on `outer` (inner_iterations()).
void count_inner_iterations(KSP outer, KSP inner) {
  PetscContainer counter;
  TUNICA_PETSC(PetscContainerCreate(PetscObjectComm(reinterpret_cast<PetscObject>(outer)), &counter));
  long* count = new long(0);
  TUNICA_PETSC(PetscContainerSetPointer(counter, count));
  TUNICA_PETSC(PetscContainerSetUserDestroy(counter, delete_counter));
  TUNICA_PETSC(PetscObjectCompose(reinterpret_cast<PetscObject>(outer), kInnerIterations,
                                  reinterpret_cast<PetscObject>(counter)));
  TUNICA_PETSC(PetscContainerDestroy(&counter));  // the KSP holds it
  TUNICA_PETSC(KSPMonitorSet(inner, count_iterations, count, nullptr));
}

// Names under which the layout rides on the KSP until prepare_preconditioner;
// the wall's rows also under kSymmetricWall where their block is symmetric.
constexpr const char* kFluidVelocity = "tunica_block_v_fluid";
constexpr const char* kWallVelocity = "tunica_block_v_wall";
constexpr const char* kSymmetricWall = "tunica_block_v_wall_symmetric";

// The inner field split of a `block` KSP, or null.
PC block_field_split(KSP ksp) {
  PC pc;
  TUNICA_PETSC(KSPGetPC(ksp, &pc));
  PetscBool nested = PETSC_FALSE, split = PETSC_FALSE;
  TUNICA_PETSC(PetscObjectTypeCompare(reinterpret_cast<PetscObject>(pc), PCKSP, &nested));
  if (!nested) return nullptr;
  KSP inner;
  TUNICA_PETSC(PCKSPGetKSP(pc, &inner));
  TUNICA_PETSC(KSPGetPC(inner, &pc));
  TUNICA_PETSC(PetscObjectTypeCompare(reinterpret_cast<PetscObject>(pc), PCFIELDSPLIT, &split));
  return split ? pc : nullptr;  // null: a user's -block_pc_type
}

// An index set of `rows` (global), of block size `bs`.
fem::PetscIs index_set(MPI_Comm comm, const std::vector<PetscInt>& rows, PetscInt bs) {
  fem::PetscIs is;
  TUNICA_PETSC(ISCreateGeneral(comm, PetscInt(rows.size()), rows.data(), PETSC_COPY_VALUES, is.out()));
  TUNICA_PETSC(ISSetBlockSize(is, bs));
  return is;
}

// The rigid-body modes of the owned nodes `local` (indices < n_owned) from
// their reference coordinates, composed on `is` as the near-null space the
// field split hands to its block's AMG. For the wall's velocity rows they
// are the elastic near-null space; for the fluid's mass-and-viscous rows the
// translations are the smooth modes AMG must keep, and the rotations do no harm.
void attach_rigid_body_modes(IS is, const fem::PartitionedMesh& pm, const std::vector<PetscInt>& local) {
  fem::PetscVec coords;
  TUNICA_PETSC(VecCreateMPI(pm.comm(), 3 * PetscInt(local.size()), PETSC_DETERMINE, coords.out()));
  TUNICA_PETSC(VecSetBlockSize(coords, 3));
  PetscScalar* x;
  TUNICA_PETSC(VecGetArray(coords, &x));
  for (size_t k = 0; k < local.size(); ++k)
    for (int c = 0; c < 3; ++c) x[3 * k + size_t(c)] = pm.mesh().nodes[size_t(pm.owned_nodes()[size_t(local[k])])][c];
  TUNICA_PETSC(VecRestoreArray(coords, &x));
  fem::PetscHandle<MatNullSpace, MatNullSpaceDestroy> modes;
  TUNICA_PETSC(MatNullSpaceCreateRigidBody(coords, modes.out()));
  TUNICA_PETSC(PetscObjectCompose(reinterpret_cast<PetscObject>(is), "nearnullspace",
                                  reinterpret_cast<PetscObject>(modes.get())));
}

// The block preconditioner's split over pm's rows: v = components 0-2 and
// p = 3 of every node; within v, the fluid's and the wall's velocity nodes
// (`wall`, per mesh node; empty or one-sided: no region split). The region
// split is kept on the KSP (composed) for prepare_preconditioner.
void set_field_split_layout(KSP ksp, const fem::PartitionedMesh& pm, const std::vector<char>& wall,
                            bool symmetric_wall) {
  PC pc = block_field_split(ksp);
  if (!pc) return;
  const PetscInt n = pm.n_owned(), first = pm.first_owned();
  std::vector<PetscInt> v, p, rows[2], local[2];  // [0] fluid, [1] wall
  for (PetscInt i = 0; i < n; ++i) {
    const int side = wall.empty() ? 0 : wall[size_t(pm.owned_nodes()[size_t(i)])] ? 1 : 0;
    for (int c = 0; c < 3; ++c) {
      v.push_back(4 * (first + i) + c);
      rows[side].push_back(3 * (first + i) + c);  // in the v block's numbering
    }
    p.push_back(4 * (first + i) + 3);
    local[side].push_back(i);
  }
  const fem::PetscIs is_v = index_set(pm.comm(), v, 3), is_p = index_set(pm.comm(), p, 1);
  long counts[2] = {long(local[0].size()), long(local[1].size())}, total[2];
  MPI_Allreduce(counts, total, 2, MPI_LONG, MPI_SUM, pm.comm());
  if (total[0] > 0 && total[1] > 0) {
    const fem::PetscIs fluid = index_set(pm.comm(), rows[0], 3), solid = index_set(pm.comm(), rows[1], 3);
    attach_rigid_body_modes(fluid, pm, local[0]);
    TUNICA_PETSC(PetscObjectCompose(reinterpret_cast<PetscObject>(ksp), kFluidVelocity,
                                    reinterpret_cast<PetscObject>(fluid.get())));
    TUNICA_PETSC(PetscObjectCompose(reinterpret_cast<PetscObject>(ksp), kWallVelocity,
                                    reinterpret_cast<PetscObject>(solid.get())));
    if (symmetric_wall)
      TUNICA_PETSC(PetscObjectCompose(reinterpret_cast<PetscObject>(ksp), kSymmetricWall,
                                      reinterpret_cast<PetscObject>(solid.get())));
  } else {  // one region: every owned node is on its side
    attach_rigid_body_modes(is_v, pm, total[1] > 0 ? local[1] : local[0]);
  }
  TUNICA_PETSC(PCFieldSplitSetIS(pc, "v", is_v));
  TUNICA_PETSC(PCFieldSplitSetIS(pc, "p", is_p));
}

// The wall's velocity rows of the velocity split `v` by one MUMPS
// factorization: Cholesky (LDL^T of one triangle, half the LU's factor)
// where the block is symmetric, LU otherwise. Set here, not as an options
// default, so that each solver gets its own; -block_fieldsplit_v_fieldsplit_wall_
// options still win (the sub-solver reads them at its set-up).
void set_wall_factor(PC v, bool symmetric) {
  PetscInt n = 0;
  KSP* subs = nullptr;
  TUNICA_PETSC(PCFieldSplitGetSubKSP(v, &n, &subs));  // [fluid, wall]
  KSP wall = subs[n - 1];
  TUNICA_PETSC(PetscFree(subs));
  TUNICA_PETSC(KSPSetType(wall, KSPPREONLY));
  PC pc;
  TUNICA_PETSC(KSPGetPC(wall, &pc));
  TUNICA_PETSC(PCSetType(pc, symmetric ? PCCHOLESKY : PCLU));
  TUNICA_PETSC(PCFactorSetMatSolverType(pc, MATSOLVERMUMPS));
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

void set_direct_lu(KSP ksp) {
  PC pc;
  TUNICA_PETSC(KSPGetPC(ksp, &pc));
  TUNICA_PETSC(KSPSetType(ksp, KSPPREONLY));
  TUNICA_PETSC(PCSetType(pc, PCLU));
  TUNICA_PETSC(PCFactorSetMatSolverType(pc, MATSOLVERMUMPS));
}

fem::PetscKsp make_linear_solver(const fem::PartitionedMesh& pm, LinearSolverKind kind,
                                 const std::vector<char>& wall_velocity_nodes, bool symmetric_wall) {
  fem::PetscKsp ksp;
  TUNICA_PETSC(KSPCreate(pm.comm(), ksp.out()));
  PC pc;
  TUNICA_PETSC(KSPGetPC(ksp, &pc));
  if (kind == LinearSolverKind::kDirect) {
    set_direct_lu(ksp);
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
    count_inner_iterations(ksp, inner);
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
  if (kind == LinearSolverKind::kBlock) set_field_split_layout(ksp, pm, wall_velocity_nodes, symmetric_wall);
  return ksp;
}

long inner_iterations(KSP ksp) {
  PetscObject counter = nullptr;
  TUNICA_PETSC(PetscObjectQuery(reinterpret_cast<PetscObject>(ksp), kInnerIterations, &counter));
  if (!counter) return 0;
  void* count = nullptr;
  TUNICA_PETSC(PetscContainerGetPointer(reinterpret_cast<PetscContainer>(counter), &count));
  return *static_cast<long*>(count);
}

void prepare_preconditioner(KSP ksp) {
  PC pc = block_field_split(ksp);
  if (!pc) return;
  PetscObject ready = nullptr, fluid = nullptr, wall = nullptr, symmetric = nullptr;
  TUNICA_PETSC(PetscObjectQuery(reinterpret_cast<PetscObject>(ksp), "tunica_block_ready", &ready));
  if (ready) return;
  PetscInt n = 0;
  KSP* subs = nullptr;
  TUNICA_PETSC(PCFieldSplitGetSubKSP(pc, &n, &subs));  // [v, Schur complement]
  PC v;
  TUNICA_PETSC(KSPGetPC(subs[0], &v));
  TUNICA_PETSC(PetscFree(subs));
  TUNICA_PETSC(PetscObjectQuery(reinterpret_cast<PetscObject>(ksp), kFluidVelocity, &fluid));
  TUNICA_PETSC(PetscObjectQuery(reinterpret_cast<PetscObject>(ksp), kWallVelocity, &wall));
  TUNICA_PETSC(PetscObjectQuery(reinterpret_cast<PetscObject>(ksp), kSymmetricWall, &symmetric));
  if (fluid && wall) {
    // An AMG V-cycle does not do for the wall's velocity rows (the thin
    // fibre-reinforced wall's soft bending modes; measured on the curved
    // tube, those rows alone: 80-142 GMRES iterations to 1e-6 with GAMG or
    // BoomerAMG, the fluid's 5-6), so the velocity block is split by
    // region: the fluid's rows by GAMG, then the wall's by their own LU (a
    // shell two to seven elements thick: a surface's fill, about n log n;
    // the whole system so preconditioned: 27 iterations to 1e-6).
    TUNICA_PETSC(PCSetType(v, PCFIELDSPLIT));
    TUNICA_PETSC(PCFieldSplitSetIS(v, "fluid", reinterpret_cast<IS>(fluid)));
    TUNICA_PETSC(PCFieldSplitSetIS(v, "wall", reinterpret_cast<IS>(wall)));
    set_wall_factor(v, symmetric != nullptr);
  } else {
    TUNICA_PETSC(PCSetType(v, PCGAMG));
  }
  TUNICA_PETSC(PCSetFromOptions(v));  // -block_fieldsplit_v_... win
  TUNICA_PETSC(PetscObjectCompose(reinterpret_cast<PetscObject>(ksp), "tunica_block_ready",
                                  reinterpret_cast<PetscObject>(v)));
}

}  // namespace tunica::solver
