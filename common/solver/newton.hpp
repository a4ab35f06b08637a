// Newton's method with a backtracking line search for one time step of the
// unified continuum (formulation.md 3.3, with the full tangent renewed every
// iteration), over PETSc's KSP for the linear solves.
//
// Convergence is judged per block (momentum rows v, mass rows p: they carry
// different units): each block's 2-norm must fall below rtol times the
// largest it had in this step, or the whole residual below atol. The line
// search halves the step while the scaled residual
//   m = sqrt((|R_v|/s_v)^2 + (|R_p|/s_p)^2),  s_b = that largest norm,
// does not decrease by the Armijo fraction 1e-4 alpha, or the iterate is
// invalid (an inverted element).
//
// Where the tangent leaves a coupling out (the FSI scene's: the fluid's
// dependence on the mesh motion, formulation.md 6) Newton converges only
// linearly. With `anderson` = m > 0 each increment is mixed with the last m
// (Anderson acceleration of the map z -> z + f(z), f the increment of the
// inexact tangent; the secant pairs (applied step, change of f) make up the
// missing part on the space they span: IQN-ILS of partitioned FSI solvers,
// here on the monolithic iterate). The least squares weigh the momentum and
// mass components by the step's first increment, as the merit does.
//
// With `jacobian_free` the linear solve is over the full Jacobian instead:
// its action J w = (R(z + h w) - R(z)) / h is a residual evaluation at a
// perturbed iterate (the system's update, mesh motion included), and the
// assembled tangent is only GMRES's preconditioner (its LU, kept while it
// serves). Newton then converges as Newton does (inexact Newton: the linear
// solve to `forcing` relative), at one residual per Krylov iteration.
#pragma once
#include <string>
#include <vector>

#include "fem/petsc.hpp"

namespace tunica::solver {

struct NewtonSettings {
  double rtol = 1e-8;
  double atol = 1e-10;
  int max_iterations = 20;
  bool line_search = true;
  int max_halvings = 6;
  /// > 0: the preconditioner (an LU) is kept while the linear solve needs at
  /// most this many iterations (linear_solver.hpp, reused-lu); 0: renewed
  /// with every tangent.
  int refactor_after = 0;
  /// > 0: Anderson acceleration over this many previous increments (above); 0: off.
  int anderson = 0;
  /// GMRES over finite differences of the residual, the tangent as its
  /// preconditioner (above); needs a Krylov linear solver.
  bool jacobian_free = false;
  /// Relative tolerance of the Jacobian-free linear solve (the forcing term).
  double forcing = 1e-3;
  /// > 0: give up (a failure, so the time step is cut back) after this many
  /// iterations in a row whose line search kept at most 1/8 of the step: a
  /// load step too large for Newton from here (an exponential wall's first
  /// step from rest crawls on at 1/16 for ten iterations); 0: off.
  int stall_after = 0;
};

/// One Newton iteration's residual (before its correction) and linear solve.
struct NewtonIteration {
  double residual = 0, residual_v = 0, residual_p = 0;
  int linear_iterations = 0;
  /// The inner Krylov iterations of a nested preconditioner (`block`), 0 else.
  int inner_linear_iterations = 0;
  double step_length = 1;  ///< accepted line-search step alpha
};

struct NewtonReport {
  bool converged = false;
  std::vector<NewtonIteration> history;  ///< last entry: the final residual
  std::string failure;                   ///< why not converged
  double linear_seconds = 0;             ///< wall time in KSPSolve (factorization included)
  int iterations() const { return history.empty() ? 0 : int(history.size()) - 1; }
  int linear_iterations() const;
  double final_residual() const { return history.empty() ? 0 : history.back().residual; }
};

/// What Newton needs of the problem at one step.
class NonlinearSystem {
 public:
  virtual ~NonlinearSystem() = default;
  /// R (and K unless null) at the current iterate; false if the iterate is invalid.
  virtual bool assemble(Vec R, Mat K) = 0;
  /// Turns a solution of K x = -R into the increment update() expects.
  virtual void prepare_increment(Vec x) {}
  /// iterate += scale x.
  virtual void update(Vec x, double scale) = 0;
  /// |iterate| in the units of x (the Jacobian-free difference step's scale).
  virtual double iterate_norm() const { return 0; }
  /// mask <- 1 at the rows K carries as unit rows (fixed components), 0 elsewhere.
  virtual void unit_rows(Vec mask) const { TUNICA_PETSC(VecSet(mask, 0.0)); }
};

class NewtonSolver {
 public:
  /// `ksp`, `R`, `K`, `x` are lent work objects of the problem's layout.
  NewtonSolver(NewtonSettings settings, KSP ksp, Vec R, Mat K, Vec x);
  NewtonReport solve(NonlinearSystem& system);

 private:
  NewtonIteration norms(double linear_its, double step) const;
  class Anderson;
  class JacobianFree;
  struct LinearStep {  // one Krylov solve for the Newton increment, into x_
    KSPConvergedReason reason = KSP_CONVERGED_ITERATING;
    PetscInt its = 0;  // outer iterations (both tries with a stale factor)
    int inner = 0;     // the block preconditioner's inner iterations
  };
  LinearStep solve_linear(NonlinearSystem& system, JacobianFree* jfnk, bool& K_current, PetscReal dtol, PetscInt maxit);

  NewtonSettings s_;
  KSP ksp_;
  Vec R_, x_;
  Mat K_;
  bool factor_current_ = false;  // refactor_after > 0: the last factor may serve the next solve
};

}  // namespace tunica::solver
