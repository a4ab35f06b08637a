#include "solver/newton.hpp"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <deque>
#include <optional>
#include <sstream>

#include "solver/linear_solver.hpp"

namespace tunica::solver {

int NewtonReport::linear_iterations() const {
  int n = 0;
  for (const auto& h : history) n += h.linear_iterations;
  return n;
}

// Anderson mixing (see newton.hpp). mix(f) takes the raw increment f_k at
// z_k and returns f_k - sum_j gamma_j (dz_j + df_j), gamma minimizing the
// weighted |f_k - sum_j gamma_j df_j|; applied(step) records z_{k+1} - z_k.
class NewtonSolver::Anderson {
 public:
  explicit Anderson(int window) : m_(window) {}

  /// True if f was changed.
  bool mix(Vec f) {
    if (!w_) {  // the weights of the step: 1/|f_v|, 1/|f_p| of its first increment
      TUNICA_PETSC(VecDuplicate(f, w_.out()));
      PetscReal n[4];
      TUNICA_PETSC(VecStrideNormAll(f, NORM_2, n));
      const double nv = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
      for (int c = 0; c < 4; ++c) {
        const double b = c < 3 ? nv : n[3];
        TUNICA_PETSC(VecStrideSet(w_, c, b > 0 ? 1 / b : 0.0));
      }
    }
    fem::PetscVec fw = weighted(f);
    if (f_prev_) {  // the secant pair of the last step: (dz, df = f_k - f_{k-1})
      TUNICA_PETSC(VecAYPX(f_prev_, -1.0, f));  // f_prev_ <- f - f_prev_
      TUNICA_PETSC(VecAYPX(fw_prev_, -1.0, fw));
      pairs_.push_back({std::move(dz_), std::move(f_prev_), std::move(fw_prev_)});
      if (int(pairs_.size()) > m_) pairs_.pop_front();
    }
    // Mix only while Newton gains little (a linear rate): where the tangent
    // is good enough for a fast rate the secant pairs would only slow it.
    double now = 0;
    TUNICA_PETSC(VecNorm(fw, NORM_2, &now));
    const bool slow = now > kSlowRate * last_;
    last_ = now;
    TUNICA_PETSC(VecDuplicate(f, f_prev_.out()));
    TUNICA_PETSC(VecCopy(f, f_prev_));
    fw_prev_ = std::move(fw);
    const int k = int(pairs_.size());
    if (k == 0 || !slow) return false;
    Eigen::MatrixXd G(k, k);
    Eigen::VectorXd b(k);
    for (int i = 0; i < k; ++i) {
      TUNICA_PETSC(VecDot(pairs_[size_t(i)].dfw, fw_prev_, &b[i]));
      for (int j = 0; j <= i; ++j) {
        TUNICA_PETSC(VecDot(pairs_[size_t(i)].dfw, pairs_[size_t(j)].dfw, &G(i, j)));
        G(j, i) = G(i, j);
      }
    }
    G.diagonal() *= 1 + 1e-10;  // the pairs may be nearly dependent
    const Eigen::VectorXd gamma = G.ldlt().solve(b);
    if (!gamma.allFinite()) return false;
    for (int i = 0; i < k; ++i)
      TUNICA_PETSC(VecAXPBYPCZ(f, -gamma[i], -gamma[i], 1.0, pairs_[size_t(i)].dz, pairs_[size_t(i)].df));
    return true;
  }
  void applied(Vec step, double scale) {
    TUNICA_PETSC(VecDuplicate(step, dz_.out()));
    TUNICA_PETSC(VecCopy(step, dz_));
    TUNICA_PETSC(VecScale(dz_, scale));
  }
  /// The mixed increment misled (the line search cut it): f <- this
  /// iteration's plain increment, and the pairs are forgotten.
  void plain(Vec f) {
    TUNICA_PETSC(VecCopy(f_prev_, f));
    pairs_.clear();
  }

 private:
  fem::PetscVec weighted(Vec v) const {
    fem::PetscVec r;
    TUNICA_PETSC(VecDuplicate(v, r.out()));
    TUNICA_PETSC(VecPointwiseMult(r, w_, v));
    return r;
  }
  struct Pair {
    fem::PetscVec dz, df, dfw;
  };
  static constexpr double kSlowRate = 0.2;  // |f_k| / |f_k-1| above which the increments are mixed
  int m_;
  double last_ = 0;  // |f_k-1| (weighted)
  fem::PetscVec w_, f_prev_, fw_prev_, dz_;
  std::deque<Pair> pairs_;
};

// The full Jacobian's action by a forward difference of the residual (see
// newton.hpp), as a PETSc shell matrix over R's layout. The difference step
// h = sqrt(eps) (|z| + |x0|) / |w|, x0 = K^-1 R the preconditioned residual:
// the iterate's own size where it has one, the Newton step's where it has
// not (a state at rest, a predictor at zero rate), so that h w is neither
// lost in round-off nor large against the nonlinearity. |x0| is read off the
// first product of the solve: right-preconditioned GMRES from a zero guess
// first multiplies w = K^-1 (R / |R|), so |x0| = |R| |w| (a preconditioner
// application saved per Newton iteration: with the block preconditioner
// one inner Krylov solve). The unit rows (fixed components) act as the
// tangent's identity there.
class NewtonSolver::JacobianFree {
 public:
  JacobianFree(NonlinearSystem& system, Vec layout) : system_(system) {
    for (fem::PetscVec* v : {&R0_, &Rh_, &w_, &unit_}) TUNICA_PETSC(VecDuplicate(layout, v->out()));
    system.unit_rows(unit_);
    PetscInt m, M;
    TUNICA_PETSC(VecGetLocalSize(layout, &m));
    TUNICA_PETSC(VecGetSize(layout, &M));
    MPI_Comm comm;
    TUNICA_PETSC(PetscObjectGetComm(reinterpret_cast<PetscObject>(layout), &comm));
    TUNICA_PETSC(MatCreateShell(comm, m, m, M, M, this, J_.out()));
    TUNICA_PETSC(MatShellSetOperation(J_, MATOP_MULT, reinterpret_cast<void (*)(void)>(&JacobianFree::mult)));
  }
  Mat matrix() const { return J_; }
  /// The base point: R(z) at the current iterate; h's scale comes with the
  /// first product (above).
  void set_base(Vec R) {
    TUNICA_PETSC(VecCopy(R, R0_));
    TUNICA_PETSC(VecNorm(R, NORM_2, &r0_norm_));
    scale_pending_ = true;
  }
  int residuals() const { return residuals_; }

 private:
  static PetscErrorCode mult(Mat A, Vec w, Vec y) {
    JacobianFree* self = nullptr;
    PetscErrorCode ierr = MatShellGetContext(A, &self);
    if (ierr) return ierr;
    try {  // no C++ exception through PETSc's frames
      self->apply(w, y);
    } catch (const std::exception& e) {
      SETERRQ(PETSC_COMM_SELF, PETSC_ERR_LIB, "%s", e.what());
    }
    return 0;
  }
  void apply(Vec w, Vec y) {
    PetscReal wn;
    TUNICA_PETSC(VecNorm(w, NORM_2, &wn));
    if (wn == 0) {
      TUNICA_PETSC(VecSet(y, 0.0));
      return;
    }
    if (scale_pending_) scale_ = system_.iterate_norm() + r0_norm_ * wn, scale_pending_ = false;
    const double h = std::sqrt(2.2e-16) * (scale_ > 0 ? scale_ : 1.0) / wn;
    // The free components of w, as an increment (Cartesian): z + h w and back.
    TUNICA_PETSC(VecCopy(w, w_));
    TUNICA_PETSC(VecPointwiseMult(Rh_, unit_, w));
    TUNICA_PETSC(VecAXPY(w_, -1.0, Rh_));
    system_.prepare_increment(w_);
    system_.update(w_, h);
    const bool valid = system_.assemble(Rh_, nullptr);
    system_.update(w_, -h);
    ++residuals_;
    if (!valid) {  // GMRES stops on it (KSP_DIVERGED_NANORINF): the step is cut
      TUNICA_PETSC(VecSet(y, std::nan("")));
      return;
    }
    TUNICA_PETSC(VecWAXPY(y, -1.0, R0_, Rh_));
    TUNICA_PETSC(VecScale(y, 1 / h));
    TUNICA_PETSC(VecPointwiseMult(w_, unit_, w));
    TUNICA_PETSC(VecAXPY(y, 1.0, w_));
  }

  NonlinearSystem& system_;
  fem::PetscVec R0_, Rh_, w_, unit_;
  fem::PetscMat J_;
  double scale_ = 0;
  PetscReal r0_norm_ = 0;
  bool scale_pending_ = false;
  int residuals_ = 0;
};

namespace {

// The lent KSP set for the Jacobian-free Newton (tolerance the forcing term;
// right preconditioning, so that GMRES judges the true residual |R + J x|,
// which a weak mode of K would let the preconditioned one mislead), and
// given back as it came however solve() ends.
struct LentKsp {
  LentKsp(KSP k, bool jacobian_free, double forcing) : ksp(k), on(jacobian_free) {
    TUNICA_PETSC(KSPGetTolerances(ksp, &rtol, &abstol, &dtol, &maxit));
    if (!on) return;
    TUNICA_PETSC(KSPGetPCSide(ksp, &side));
    TUNICA_PETSC(KSPGetNormType(ksp, &norm));
    TUNICA_PETSC(KSPSetTolerances(ksp, forcing, 1e-50, dtol, maxit));
    TUNICA_PETSC(KSPSetPCSide(ksp, PC_RIGHT));
    TUNICA_PETSC(KSPSetNormType(ksp, KSP_NORM_UNPRECONDITIONED));
  }
  ~LentKsp() {
    if (on) KSPSetTolerances(ksp, rtol, abstol, dtol, maxit), KSPSetPCSide(ksp, side), KSPSetNormType(ksp, norm);
  }
  LentKsp(const LentKsp&) = delete;
  LentKsp& operator=(const LentKsp&) = delete;
  KSP ksp;
  bool on;
  PetscReal rtol = 0, abstol = 0, dtol = 0;
  PetscInt maxit = 0;
  PCSide side = PC_LEFT;
  KSPNormType norm = KSP_NORM_DEFAULT;
};

}  // namespace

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

NewtonSolver::LinearStep NewtonSolver::solve_linear(NonlinearSystem& system, JacobianFree* jfnk, bool& K_current,
                                                    PetscReal dtol, PetscInt maxit) {
  // K x = -R (or J x = -R, K preconditioning).
  TUNICA_PETSC(KSPSetOperators(ksp_, jfnk ? jfnk->matrix() : K_, K_));
  const bool reuse = s_.refactor_after > 0;
  auto fresh_tangent = [&] {  // x_ as scratch for the residual
    if (!K_current) system.assemble(x_, K_);
    K_current = true;
  };
  if (!factor_current_) fresh_tangent();
  if (reuse) TUNICA_PETSC(KSPSetReusePreconditioner(ksp_, factor_current_ ? PETSC_TRUE : PETSC_FALSE));
  TUNICA_PETSC(KSPSetUp(ksp_));  // the factor (or the block preconditioner) is set up here, once
  prepare_preconditioner(ksp_);
  if (jfnk) {
    // A kept factor gets a few times the iterations that would keep it,
    // then a fresh one (the Jacobian-free iterations cost a residual each).
    TUNICA_PETSC(KSPSetTolerances(ksp_, s_.forcing, 1e-50, dtol,
                                  factor_current_ ? std::min<PetscInt>(maxit, 3 * s_.refactor_after) : maxit));
    jfnk->set_base(R_);
  }
  TUNICA_PETSC(VecScale(R_, -1.0));
  const long inner_before = inner_iterations(ksp_);
  LinearStep out;
  TUNICA_PETSC(KSPSolve(ksp_, R_, x_));
  TUNICA_PETSC(KSPGetConvergedReason(ksp_, &out.reason));
  TUNICA_PETSC(KSPGetIterationNumber(ksp_, &out.its));
  if (reuse && out.reason < 0 && factor_current_) {  // a stale factor: again with a fresh one
    const PetscInt first = out.its;
    fresh_tangent();
    if (jfnk) TUNICA_PETSC(KSPSetTolerances(ksp_, s_.forcing, 1e-50, dtol, maxit));
    TUNICA_PETSC(KSPSetReusePreconditioner(ksp_, PETSC_FALSE));
    TUNICA_PETSC(KSPSolve(ksp_, R_, x_));
    TUNICA_PETSC(KSPGetConvergedReason(ksp_, &out.reason));
    TUNICA_PETSC(KSPGetIterationNumber(ksp_, &out.its));
    out.its += first;
  }
  if (reuse) factor_current_ = out.reason > 0 && out.its <= s_.refactor_after;
  out.inner = int(inner_iterations(ksp_) - inner_before);
  return out;
}

NewtonReport NewtonSolver::solve(NonlinearSystem& system) {
  NewtonReport report;
  // Jacobian-free with a kept factor: K serves only the preconditioner, so
  // it is assembled only when a factorization is due.
  const bool lazy_tangent = s_.jacobian_free && s_.refactor_after > 0;
  bool K_current = !(lazy_tangent && factor_current_);  // K_ assembled at the iterate
  if (!system.assemble(R_, K_current ? K_ : nullptr)) {
    report.failure = "the predictor inverts an element";
    return report;
  }
  NewtonIteration current = norms(0, 1);
  report.history.push_back(current);
  double ref_v = current.residual_v, ref_p = current.residual_p;
  // Each block (momentum rows, mass rows) against its own largest value in
  // the step; a block whose largest value is still within atol (zero, or
  // round-off: a step that starts in equilibrium, the mass rows at 5e-14
  // where the momentum rows hold 5e-3) is left out of the merit, where it
  // would veto every step by rising to 1e-11, and is not asked for rtol
  // times its round-off.
  auto merit = [&](const NewtonIteration& it) {
    const double a = ref_v > s_.atol ? it.residual_v / ref_v : 0, b = ref_p > s_.atol ? it.residual_p / ref_p : 0;
    return std::hypot(a, b);
  };
  auto converged = [&](const NewtonIteration& it, int k) {
    if (it.residual <= s_.atol) return true;
    return k >= 1 && it.residual_v <= std::max(s_.rtol * ref_v, s_.atol) &&
           it.residual_p <= std::max(s_.rtol * ref_p, s_.atol);
  };
  std::optional<Anderson> anderson;
  if (s_.anderson > 0) anderson.emplace(s_.anderson);
  std::optional<JacobianFree> jfnk;
  if (s_.jacobian_free) jfnk.emplace(system, R_);
  const LentKsp lent(ksp_, s_.jacobian_free, s_.forcing);
  int short_steps = 0;  // iterations in a row with alpha <= 1/8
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
    const double start = MPI_Wtime();
    const LinearStep linear = solve_linear(system, jfnk ? &*jfnk : nullptr, K_current, lent.dtol, lent.maxit);
    const PetscInt its = linear.its;
    const int inner = linear.inner;
    report.linear_seconds += MPI_Wtime() - start;
    if (linear.reason < 0) {
      std::ostringstream w;
      w << "the linear solver failed (" << KSPConvergedReasons[linear.reason] << ", " << its << " iterations)";
      report.failure = w.str();
      return report;
    }
    system.prepare_increment(x_);
    bool mixed = anderson && anderson->mix(x_);

    // Line search: the full step with the tangent, then halvings without it;
    // if none decreases the merit, go on from the smallest valid one.
    const double m0 = merit(current);
    double alpha = 1, applied = 0;
    bool valid = false;
    int tried = 0;
    NewtonIteration trial;
    auto line_search = [&] {
      applied = 0;
      for (int h = 0; h <= (s_.line_search ? s_.max_halvings : 0); ++h) {
        alpha = std::ldexp(1.0, -h);
        system.update(x_, alpha - applied);
        applied = alpha;
        tried = h;
        K_current = h == 0 && !lazy_tangent;
        valid = system.assemble(R_, K_current ? K_ : nullptr);
        if (!valid) continue;
        trial = norms(double(its), alpha);
        if (!s_.line_search || merit(trial) <= (1 - 1e-4 * alpha) * m0 || converged(trial, k + 1)) break;
      }
    };
    line_search();
    if (mixed && (tried > 0 || !valid)) {  // the mixed step misled: undo it, forget the pairs, the plain increment
      system.update(x_, -applied);
      anderson->plain(x_);
      mixed = false;
      line_search();
    }
    if (!valid) {
      system.update(x_, -applied);
      report.failure = "every line-search step inverts an element";
      return report;
    }
    if (tried > 0 && !lazy_tangent) {  // the tangent at the accepted iterate
      if (!system.assemble(R_, K_)) {
        report.failure = "the accepted step inverts an element";
        return report;
      }
      K_current = true;
    }
    short_steps = alpha <= 0.125 ? short_steps + 1 : 0;
    if (s_.stall_after > 0 && short_steps >= s_.stall_after && !converged(trial, k + 1)) {
      report.history.back().linear_iterations = int(its);
      report.history.back().inner_linear_iterations = inner;
      report.history.back().step_length = alpha;
      report.history.push_back(trial);
      report.failure = "the line search kept at most 1/8 of the step " + std::to_string(short_steps) +
                       " times in a row (newton.stall_after): the step is too large for Newton from here";
      return report;
    }
    if (anderson) anderson->applied(x_, alpha);
    ref_v = std::max(ref_v, trial.residual_v);
    ref_p = std::max(ref_p, trial.residual_p);
    trial.step_length = alpha;
    report.history.back().linear_iterations = int(its);
    report.history.back().inner_linear_iterations = inner;
    report.history.back().step_length = alpha;
    current = trial;
    current.linear_iterations = 0;
    report.history.push_back(current);
  }
}

}  // namespace tunica::solver
