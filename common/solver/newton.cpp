#include "solver/newton.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace tunica::solver {

int NewtonReport::linear_iterations() const {
  int n = 0;
  for (const auto& h : history) n += h.linear_iterations;
  return n;
}

NewtonSolver::NewtonSolver(NewtonSettings settings, KSP ksp, Vec R, Mat K, Vec x)
    : s_(settings), ksp_(ksp), R_(R), x_(x), K_(K) {}

NewtonIteration NewtonSolver::norms(double linear_its, double step) const {
  NewtonIteration it;
  PetscReal n[4];
  TUNICA_PETSC(VecStrideNormAll(R_, NORM_2, n));
  it.residual_v = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
  it.residual_p = n[3];
  it.residual = std::hypot(it.residual_v, it.residual_p);
  it.linear_iterations = int(linear_its);
  it.step_length = step;
  return it;
}

NewtonReport NewtonSolver::solve(NonlinearSystem& system) {
  NewtonReport report;
  if (!system.assemble(R_, K_)) {
    report.failure = "the predictor inverts an element";
    return report;
  }
  NewtonIteration current = norms(0, 1);
  report.history.push_back(current);
  double ref_v = current.residual_v, ref_p = current.residual_p;
  auto merit = [&](const NewtonIteration& it) {
    const double a = ref_v > 0 ? it.residual_v / ref_v : 0, b = ref_p > 0 ? it.residual_p / ref_p : 0;
    return std::hypot(a, b);
  };
  auto converged = [&](const NewtonIteration& it, int k) {
    if (it.residual <= s_.atol) return true;
    return k >= 1 && it.residual_v <= s_.rtol * ref_v && it.residual_p <= s_.rtol * ref_p;
  };
  for (int k = 0;; ++k) {
    if (converged(current, k)) {
      report.converged = true;
      return report;
    }
    if (!std::isfinite(current.residual)) {
      report.failure = "the residual is not finite";
      return report;
    }
    if (k == s_.max_iterations) {
      report.failure = "no convergence in " + std::to_string(k) + " iterations";
      return report;
    }
    // K x = -R.
    TUNICA_PETSC(VecScale(R_, -1.0));
    TUNICA_PETSC(KSPSetOperators(ksp_, K_, K_));
    const double start = MPI_Wtime();
    const bool reuse = s_.refactor_after > 0;
    if (reuse) TUNICA_PETSC(KSPSetReusePreconditioner(ksp_, factor_current_ ? PETSC_TRUE : PETSC_FALSE));
    TUNICA_PETSC(KSPSolve(ksp_, R_, x_));
    KSPConvergedReason reason;
    PetscInt its;
    TUNICA_PETSC(KSPGetConvergedReason(ksp_, &reason));
    TUNICA_PETSC(KSPGetIterationNumber(ksp_, &its));
    if (reuse && reason < 0 && factor_current_) {  // a stale factor: again with a fresh one
      PetscInt first = its;
      TUNICA_PETSC(KSPSetReusePreconditioner(ksp_, PETSC_FALSE));
      TUNICA_PETSC(KSPSolve(ksp_, R_, x_));
      TUNICA_PETSC(KSPGetConvergedReason(ksp_, &reason));
      TUNICA_PETSC(KSPGetIterationNumber(ksp_, &its));
      its += first;
    }
    if (reuse) factor_current_ = reason > 0 && its <= s_.refactor_after;
    report.linear_seconds += MPI_Wtime() - start;
    if (reason < 0) {
      std::ostringstream w;
      w << "the linear solver failed (" << KSPConvergedReasons[reason] << ", " << its << " iterations)";
      report.failure = w.str();
      return report;
    }
    system.prepare_increment(x_);

    // Line search: the full step with the tangent, then halvings without it;
    // if none decreases the merit, go on from the smallest valid one.
    const double m0 = merit(current);
    double alpha = 1, applied = 0;
    bool valid = false;
    int tried = 0;
    NewtonIteration trial;
    for (int h = 0; h <= (s_.line_search ? s_.max_halvings : 0); ++h) {
      alpha = std::ldexp(1.0, -h);
      system.update(x_, alpha - applied);
      applied = alpha;
      tried = h;
      valid = system.assemble(R_, h == 0 ? K_ : nullptr);
      if (!valid) continue;
      trial = norms(double(its), alpha);
      if (!s_.line_search || merit(trial) <= (1 - 1e-4 * alpha) * m0 || converged(trial, k + 1)) break;
    }
    if (!valid) {
      system.update(x_, -applied);
      report.failure = "every line-search step inverts an element";
      return report;
    }
    if (tried > 0 && !system.assemble(R_, K_)) {
      report.failure = "the accepted step inverts an element";
      return report;
    }
    ref_v = std::max(ref_v, trial.residual_v);
    ref_p = std::max(ref_p, trial.residual_p);
    trial.step_length = alpha;
    report.history.back().linear_iterations = int(its);
    report.history.back().step_length = alpha;
    current = trial;
    current.linear_iterations = 0;
    report.history.push_back(current);
  }
}

}  // namespace tunica::solver
