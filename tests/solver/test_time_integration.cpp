// Generalized-alpha parameters (common/solver/time_integration.hpp): the
// formulation.md 3.1 values for rho_inf = 0, 0.5, 1, and, independently of the
// formulas, the two properties they are chosen for on ydot = lambda y: the
// amplification matrix's spectral radius tends to rho_inf as lambda dt -> -inf,
// and the scheme is second-order accurate.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <complex>

#include "core/error.hpp"
#include "solver/time_integration.hpp"

using tunica::solver::GenAlpha;

namespace {

// (y_{n+1}, dt ydot_{n+1}) = A (y_n, dt ydot_n) for ydot = lambda y, z = lambda dt:
//   (1 - am) w_n + am w_{n+1} = z ((1 - af) y_n + af y_{n+1})
//   y_{n+1} = y_n + (1 - gamma) w_n + gamma w_{n+1}
Eigen::Matrix2d amplification(const GenAlpha& g, double z) {
  Eigen::Matrix2d lhs, rhs;
  lhs << -z * g.alpha_f, g.alpha_m, 1.0, -g.gamma;
  rhs << z * (1.0 - g.alpha_f), -(1.0 - g.alpha_m), 1.0, 1.0 - g.gamma;
  return lhs.inverse() * rhs;
}

double spectral_radius(const Eigen::Matrix2d& a) {
  return Eigen::EigenSolver<Eigen::Matrix2d>(a).eigenvalues().cwiseAbs().maxCoeff();
}

// y_1 after one step from y_0 = 1 with a consistent rate ydot_0 = lambda.
double one_step(const GenAlpha& g, double z) { return (amplification(g, z) * Eigen::Vector2d(1.0, z))[0]; }

// y(1) for ydot = -y, y(0) = 1, ydot(0) = -1, in n steps.
double integrate(const GenAlpha& g, int n) {
  const double dt = 1.0 / n;
  Eigen::Vector2d y(1.0, -dt);
  const Eigen::Matrix2d a = amplification(g, -dt);
  for (int i = 0; i < n; ++i) y = a * y;
  return y[0];
}

}  // namespace

TEST(fem_gen_alpha, ParametersAgainstFormulation31) {
  struct Case {
    double rho, alpha_m, alpha_f, gamma;
  };
  for (const Case& c : {Case{0.0, 1.5, 1.0, 1.0}, Case{0.5, 5.0 / 6.0, 2.0 / 3.0, 2.0 / 3.0}, Case{1.0, 0.5, 0.5, 0.5}}) {
    const GenAlpha g = tunica::solver::gen_alpha(c.rho);
    EXPECT_DOUBLE_EQ(g.rho_inf, c.rho);
    EXPECT_NEAR(g.alpha_m, c.alpha_m, 1e-15) << c.rho;
    EXPECT_NEAR(g.alpha_f, c.alpha_f, 1e-15) << c.rho;
    EXPECT_NEAR(g.gamma, c.gamma, 1e-15) << c.rho;
    EXPECT_FALSE(g.backward_euler);
  }
}

TEST(fem_gen_alpha, HighFrequencyDampingIsRhoInf) {
  for (double rho : {0.0, 0.2, 0.5, 0.8, 1.0}) {
    const GenAlpha g = tunica::solver::gen_alpha(rho);
    // rho_inf = 0 is a double root: it moves by ~ |z|^{-1/2}.
    EXPECT_NEAR(spectral_radius(amplification(g, -1e12)), rho, 1e-5) << rho;
    EXPECT_LE(spectral_radius(amplification(g, -3.0)), 1.0 + 1e-12) << rho;  // A-stable on the way
  }
}

TEST(fem_gen_alpha, SecondOrderAccurate) {
  for (double rho : {0.0, 0.5, 1.0}) {
    const GenAlpha g = tunica::solver::gen_alpha(rho);
    const double e1 = std::abs(integrate(g, 50) - std::exp(-1.0));
    const double e2 = std::abs(integrate(g, 100) - std::exp(-1.0));
    EXPECT_NEAR(std::log2(e1 / e2), 2.0, 0.05) << rho;  // global error O(dt^2)
  }
}

TEST(fem_gen_alpha, BackwardEuler) {
  const GenAlpha g = tunica::solver::backward_euler();
  EXPECT_TRUE(g.backward_euler);
  EXPECT_EQ(g.alpha_m, 1.0);
  EXPECT_EQ(g.alpha_f, 1.0);
  EXPECT_EQ(g.gamma, 1.0);
  EXPECT_NEAR(one_step(g, -0.5), 1.0 / 1.5, 1e-15);  // y_1 = y_0 / (1 - z)
  EXPECT_NEAR(spectral_radius(amplification(g, -1e12)), 0.0, 1e-5);
  // First order only: halving dt halves the error.
  EXPECT_NEAR(std::log2(std::abs(integrate(g, 50) - std::exp(-1.0)) / std::abs(integrate(g, 100) - std::exp(-1.0))),
              1.0, 0.05);
}

TEST(fem_gen_alpha, DerivedCoefficients) {
  const GenAlpha g = tunica::solver::gen_alpha(0.5);
  const double dt = 1e-3;
  EXPECT_NEAR(g.delta(dt), 2.0 / 3.0 * 2.0 / 3.0 * dt, 1e-18);
  EXPECT_NEAR(g.delta_u(dt), std::pow(4.0 / 9.0 * dt, 2) / (5.0 / 6.0), 1e-20);
  EXPECT_NEAR(g.predictor_rate(), (2.0 / 3.0 - 1.0) / (2.0 / 3.0), 1e-15);
}

TEST(fem_gen_alpha, RefusesRhoInfOutsideZeroOne) {
  for (double rho : {-0.1, 1.1, std::nan("")}) {
    try {
      tunica::solver::gen_alpha(rho, "case.yaml", "time.rho_inf");
      ADD_FAILURE() << "accepted rho_inf = " << rho;
    } catch (const tunica::InputError& e) {
      EXPECT_EQ(e.file(), "case.yaml");
      EXPECT_EQ(e.record(), "time.rho_inf");
      EXPECT_NE(std::string(e.what()).find("[0, 1]"), std::string::npos) << e.what();
    }
  }
}

TEST(fem_gen_alpha, DefaultIsRhoInfZero) {
  const GenAlpha d, g = tunica::solver::gen_alpha(0.0);
  EXPECT_EQ(d.alpha_m, g.alpha_m);
  EXPECT_EQ(d.alpha_f, g.alpha_f);
  EXPECT_EQ(d.gamma, g.gamma);
}
