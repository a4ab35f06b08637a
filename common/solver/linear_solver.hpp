// The linear solver of the Newton steps (formulation.md 8; docs/solver.md
// "Linear solver"), chosen by case.yaml `solver.linear`:
//
//   direct      preonly + LU (MUMPS): robust, for the small meshes of the
//               tests and benchmarks (the default).
//   reused-lu   GMRES preconditioned by the LU (MUMPS) of an earlier
//               tangent: Newton refactors only when GMRES needed more than
//               solver.newton.refactor_after iterations (default 10) or
//               failed (then it solves again with a fresh factor). The
//               Newton iterates stay those of the exact tangent (rtol 1e-10);
//               the factorization, most of a direct solve's time, is done
//               once per several steps (the FSI scene: PERIGEE renews its
//               tangent every few iterations for the same reason).
//   fieldsplit  FGMRES on the (v | p) block system with a Schur-complement
//               field split (PCFIELDSPLIT over the interlaced block size 4:
//               split "v" = components 0-2, "p" = 3), full factorization,
//               the Schur complement preconditioned by the SIMPLE-type
//               S_p = K_pp - K_pv diag(K_vv)^-1 K_vp (`selfp`), and one
//               hypre BoomerAMG V-cycle on K_vv and on S_p: for large meshes,
//               where the direct solve's memory and time grow too fast.
//   block       the same field split one level down, for the Jacobian-free
//               Newton of the FSI scene (docs/solver.md "Block
//               preconditioner"): FGMRES over the full Jacobian, its
//               preconditioner an inner GMRES (prefix `block_`, rtol 1e-2)
//               on the assembled tangent, itself preconditioned by the Schur
//               split with smoothed-aggregation AMG (GAMG, the rigid-body
//               modes of the nodes as its near-null space) on the velocity
//               block of both regions and BoomerAMG on the SIMPLE Schur
//               complement. No factorization: memory linear in the mesh. The
//               inner solve's matrix products are cheap (sparse), so the
//               outer Krylov solve, each of whose products is a residual,
//               needs about as many iterations as with an LU. Its set-up is
//               kept while the outer solve needs at most
//               solver.newton.refactor_after iterations, as an LU is.
//
// Every choice is a set of PETSc options given as defaults: solver.petsc_options
// and the command line override any of them (e.g. -fieldsplit_v_ksp_type
// gmres -fieldsplit_v_ksp_rtol 1e-2 for PERIGEE's nested "SCR" variant,
// -ksp_rtol, -pc_fieldsplit_schur_fact_type upper).
#pragma once
#include <mpi.h>

#include <string>
#include <vector>

#include "fem/partitioned_mesh.hpp"
#include "fem/petsc.hpp"

namespace tunica::solver {

enum class LinearSolverKind { kDirect, kFieldSplit, kReusedLu, kBlock };

/// "direct" | "fieldsplit" | "reused-lu" | "block" (the case.yaml names).
LinearSolverKind linear_solver_kind(const std::string& name);
const char* linear_solver_name(LinearSolverKind kind);

/// A KSP over `pm`'s rows (the Assembler's layout) configured for `kind`,
/// then from the PETSc options database. For `block`, the field split gets
/// index sets (v = components 0-2, p = 3), the velocity block a split into
/// the fluid's and the wall's velocity nodes where `wall_velocity_nodes`
/// (per mesh node: 1 for the wall's, the interface included) has both, and
/// GAMG's blocks the rigid-body modes of the nodes' reference coordinates.
/// `ksp` as one MUMPS LU solve (KSPPREONLY, PCLU): the direct solver of
/// the system and of the mesh motion.
void set_direct_lu(KSP ksp);

/// `symmetric_wall`: the wall's velocity rows form a symmetric block (no
/// prestress and no face load on the wall: the prestress's J sigma0 F^-T and
/// a follower pressure are not second derivatives), which `block` then
/// factors by Cholesky, in half the LU's memory.
fem::PetscKsp make_linear_solver(const fem::PartitionedMesh& pm, LinearSolverKind kind,
                                 const std::vector<char>& wall_velocity_nodes = {}, bool symmetric_wall = false);

/// Completes a `block` preconditioner once its field split exists (after the
/// first KSPSetUp): the velocity block's own split or GAMG, then its PETSc
/// options. Newton calls it after every set-up; a no-op after the first and
/// for the other kinds.
void prepare_preconditioner(KSP ksp);

/// Whether Newton keeps this kind's preconditioner while it serves
/// (solver.newton.refactor_after applies).
bool keeps_preconditioner(LinearSolverKind kind);

/// The inner Krylov iterations a `block` KSP has done so far (0 for the others).
long inner_iterations(KSP ksp);

/// Adds the `-name value` pairs of `options` to PETSc's options database,
/// except those already set (the command line and -options_file win).
/// InputError naming `file` and `key` for a token that is not an option.
void add_default_petsc_options(const std::string& options, const std::string& file, const std::string& key);

}  // namespace tunica::solver
