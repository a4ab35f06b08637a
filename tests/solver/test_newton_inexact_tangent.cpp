// Newton with an inexact tangent, as the FSI scene's (its tangent leaves
// the fluid's dependence on the mesh motion out): R(z) = (D + L) z + c z^3 - b
// with a rank-2 coupling L that the tangent K = D + 3 c diag(z^2) omits.
// Plain Newton then converges linearly at the rate of D^-1 L; Anderson
// mixing over the last increments (NewtonSettings::anderson) recovers the
// missing rank-2 part from the secant pairs and converges in a few
// iterations more than the exact tangent needs. A Jacobian-free Newton
// (NewtonSettings::jacobian_free: GMRES over differences of the residual,
// the inexact tangent's LU as its preconditioner) converges as Newton with
// the exact tangent does. The root is checked with the full residual, not
// with the solver's own report.
#include <gtest/gtest.h>
#include <petsc.h>

#include <Eigen/Dense>

#include "../support/fsi_testing.hpp"
#include "solver/newton.hpp"

namespace tunica::testing {
namespace {

constexpr int kNodes = 10, kN = 4 * kNodes;  // block 4: (v, p) per node, as the unified state

struct Problem {
  Eigen::MatrixXd D, L;
  Eigen::VectorXd b;
  double c = 0.5;
  Problem() {
    D = Eigen::MatrixXd::Zero(kN, kN);
    for (int i = 0; i < kN; ++i) D(i, i) = (i % 4 == 3 ? 1e3 : 1.0) * (2 + 0.1 * i);  // the p rows of another scale
    for (int i = 0; i + 1 < kN; ++i) D(i, i + 1) = D(i + 1, i) = -0.3;
    // L = S Q diag(0.85, -0.6) Q^T S, S = sqrt(diag D), Q two orthonormal
    // columns: D^-1 L has eigenvalues near 0.85 and -0.6, so plain Newton
    // takes full steps and gains ~15 % an iteration (the FSI runs' rate).
    Eigen::MatrixXd Q(kN, 2);
    for (int i = 0; i < kN; ++i) Q(i, 0) = std::sin(0.3 * i + 0.2), Q(i, 1) = std::cos(0.7 * i);
    Q = Eigen::HouseholderQR<Eigen::MatrixXd>(Q).householderQ() * Eigen::MatrixXd::Identity(kN, 2);
    const Eigen::VectorXd S = D.diagonal().cwiseSqrt();
    L = S.asDiagonal() * Q * Eigen::Vector2d(0.85, -0.6).asDiagonal() * Q.transpose() * S.asDiagonal();
    b = Eigen::VectorXd::LinSpaced(kN, 1, 3);
  }
  Eigen::VectorXd residual(const Eigen::VectorXd& z) const { return (D + L) * z + c * z.array().cube().matrix() - b; }
};

// `fixed` > 0: the first `fixed` components are held (zero residual rows,
// unit rows of K), as a constrained node's of the Assembler.
class System : public solver::NonlinearSystem {
 public:
  System(const Problem& p, bool exact, int fixed = 0)
      : p_(p), exact_(exact), fixed_(fixed), z_(Eigen::VectorXd::Zero(kN)) {}
  bool assemble(Vec R, Mat K) override {
    ++residuals_;
    Eigen::VectorXd r = p_.residual(z_);
    r.head(fixed_).setZero();
    fill(R, r);
    if (K) {
      Eigen::MatrixXd J = p_.D;
      J.diagonal() += 3 * p_.c * z_.array().square().matrix();
      if (exact_) J += p_.L;
      J.topRows(fixed_).setZero();
      J.leftCols(fixed_).setZero();
      for (int i = 0; i < fixed_; ++i) J(i, i) = 1;
      for (int i = 0; i < kN; ++i)
        for (int j = 0; j < kN; ++j) TUNICA_PETSC(MatSetValue(K, i, j, J(i, j), INSERT_VALUES));
      TUNICA_PETSC(MatAssemblyBegin(K, MAT_FINAL_ASSEMBLY));
      TUNICA_PETSC(MatAssemblyEnd(K, MAT_FINAL_ASSEMBLY));
    }
    return true;
  }
  void update(Vec x, double scale) override { z_ += scale * values(x); }
  double iterate_norm() const override { return z_.norm(); }
  void unit_rows(Vec mask) const override {
    Eigen::VectorXd m = Eigen::VectorXd::Zero(kN);
    m.head(fixed_).setOnes();
    fill(mask, m);
  }
  const Eigen::VectorXd& z() const { return z_; }
  int residuals() const { return residuals_; }

 private:
  const Problem& p_;
  bool exact_;
  int fixed_;
  Eigen::VectorXd z_;
  int residuals_ = 0;
};

struct Outcome {
  bool converged;
  int iterations;
  double true_residual;  // |R(z)| / |R(0)| at the end
};

struct Options {
  bool jacobian_free = false;
  int refactor_after = 0;  // > 0: the LU kept while GMRES needs at most this many iterations
  int fixed = 0;
};

// Newton's lent work objects for kN unknowns: R, x, a dense K, and an LU
// (alone, or preconditioning GMRES).
struct Workspace {
  fem::PetscVec R, x;
  fem::PetscMat K;
  fem::PetscKsp ksp;
  explicit Workspace(bool gmres) {
    TUNICA_PETSC(VecCreateSeq(PETSC_COMM_SELF, kN, R.out()));
    TUNICA_PETSC(VecSetBlockSize(R, 4));
    TUNICA_PETSC(VecDuplicate(R, x.out()));
    TUNICA_PETSC(MatCreateSeqDense(PETSC_COMM_SELF, kN, kN, nullptr, K.out()));
    TUNICA_PETSC(KSPCreate(PETSC_COMM_SELF, ksp.out()));
    TUNICA_PETSC(KSPSetType(ksp, gmres ? KSPGMRES : KSPPREONLY));
    PC pc;
    TUNICA_PETSC(KSPGetPC(ksp, &pc));
    TUNICA_PETSC(PCSetType(pc, PCLU));
  }
};

Outcome run(bool exact_tangent, int anderson, Options o = {}) {
  const Problem p;
  Workspace w(o.jacobian_free);
  solver::NewtonSettings s;
  s.max_iterations = 60;
  s.anderson = anderson;
  s.jacobian_free = o.jacobian_free;
  s.refactor_after = o.refactor_after;
  solver::NewtonSolver newton(s, w.ksp, w.R, w.K, w.x);
  System system(p, exact_tangent, o.fixed);
  const solver::NewtonReport r = newton.solve(system);
  Eigen::VectorXd full = p.residual(system.z());
  full.head(o.fixed).setZero();
  std::printf("  %s tangent, anderson %d, jacobian_free %d, refactor_after %d, fixed %d: %d iterations, %d linear, "
              "%d residuals; |R| %.2e, |z_fixed| %.1e\n",
              exact_tangent ? "exact" : "inexact", anderson, int(o.jacobian_free), o.refactor_after, o.fixed,
              r.iterations(), r.linear_iterations(), system.residuals(), full.norm() / p.b.norm(),
              system.z().head(o.fixed).norm());
  EXPECT_EQ(system.z().head(o.fixed).norm(), 0.0) << "a held component moved";
  return {r.converged, r.iterations(), full.norm() / p.b.norm()};
}

TEST(NewtonAnderson, MixingMakesUpForATangentThatLeavesACouplingOut) {
  use_petsc();
  const Outcome plain = run(false, 0), mixed = run(false, 5), exact = run(true, 0), exact_mixed = run(true, 5);
  std::printf("Newton iterations to 1e-8: tangent without the coupling %d (%s), with Anderson(5) %d; "
              "exact tangent %d, with Anderson(5) %d\n",
              plain.iterations, plain.converged ? "converged" : "not converged", mixed.iterations, exact.iterations,
              exact_mixed.iterations);
  ASSERT_TRUE(mixed.converged);
  ASSERT_TRUE(exact.converged);
  ASSERT_TRUE(exact_mixed.converged);
  EXPECT_GT(plain.iterations, 25) << "the omitted coupling should slow plain Newton down for the test to mean something";
  EXPECT_LE(mixed.iterations, 15);  // measured: 12, where plain Newton has not converged after 60
  EXPECT_LE(exact_mixed.iterations, exact.iterations + 2) << "mixing should not spoil an exact tangent";
  for (const Outcome& o : {mixed, exact, exact_mixed}) EXPECT_LT(o.true_residual, 1e-7);
}

}  // namespace
}  // namespace tunica::testing

namespace tunica::testing {
namespace {

TEST(NewtonJacobianFree, ConvergesAsNewtonWhereTheTangentLeavesACouplingOut) {
  use_petsc();
  const Outcome exact = run(true, 0);
  for (const int refactor_after : {0, 10})
    for (const int fixed : {0, 5}) {
      const Outcome jf = run(false, 0, {true, refactor_after, fixed});
      ASSERT_TRUE(jf.converged) << "refactor_after " << refactor_after << ", fixed " << fixed;
      // Measured: 4 with a fresh LU each iteration, 5 with a kept one (the exact tangent: 4).
      EXPECT_LE(jf.iterations, exact.iterations + 2) << "refactor_after " << refactor_after << ", fixed " << fixed;
      EXPECT_LT(jf.true_residual, 1e-7);
    }
}

}  // namespace
}  // namespace tunica::testing

namespace tunica::testing {
namespace {

// newton.stall_after: R(z) = z - b with a tangent twenty times too soft
// (K = I/20, as a stiffening wall's tangent at rest against its secant).
// Every full step overshoots to -19 (z - b); the line search keeps 1/16
// (the residual times 1/4), so Newton crawls at 1/16 a step. With
// stall_after = 3 it gives up after three such iterations (the time
// stepper then cuts the step); off, it crawls to convergence.
class SoftTangent : public solver::NonlinearSystem {
 public:
  explicit SoftTangent(const Eigen::VectorXd& b) : b_(b), z_(Eigen::VectorXd::Zero(b.size())) {}
  bool assemble(Vec R, Mat K) override {
    fill(R, Eigen::VectorXd(z_ - b_));
    if (K) {
      for (int i = 0; i < int(b_.size()); ++i) TUNICA_PETSC(MatSetValue(K, i, i, 0.05, INSERT_VALUES));
      TUNICA_PETSC(MatAssemblyBegin(K, MAT_FINAL_ASSEMBLY));
      TUNICA_PETSC(MatAssemblyEnd(K, MAT_FINAL_ASSEMBLY));
    }
    return true;
  }
  void update(Vec x, double scale) override { z_ += scale * values(x); }

 private:
  Eigen::VectorXd b_, z_;
};

solver::NewtonReport crawl(int stall_after) {
  const Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(kN, 1, 3);
  Workspace w(false);
  solver::NewtonSettings s;
  s.max_iterations = 60;
  s.stall_after = stall_after;
  solver::NewtonSolver newton(s, w.ksp, w.R, w.K, w.x);
  SoftTangent system(b);
  return newton.solve(system);
}

TEST(NewtonStall, ShortLineSearchStepsEndTheAttemptEarly) {
  use_petsc();
  const solver::NewtonReport on = crawl(3), off = crawl(0);
  std::printf("tangent 20x too soft: stall_after 3: %s after %d iterations (%s); off: %s in %d, step lengths",
              on.converged ? "converged" : "gave up", on.iterations(), on.failure.c_str(),
              off.converged ? "converged" : "not converged", off.iterations());
  for (const auto& h : off.history) std::printf(" %g", h.step_length);
  std::printf("\n");
  ASSERT_TRUE(off.converged);
  for (int k = 0; k < off.iterations(); ++k) EXPECT_EQ(off.history[size_t(k)].step_length, 1.0 / 16) << k;
  EXPECT_FALSE(on.converged);
  EXPECT_EQ(on.iterations(), 3);
  EXPECT_NE(on.failure.find("newton.stall_after"), std::string::npos) << on.failure;
}

}  // namespace
}  // namespace tunica::testing
