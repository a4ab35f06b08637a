// The fluid element kernel (common/fem/fluid_kernel.hpp): the tangent
// against central finite differences of the residual along the Newton
// unknown ydot_{n+1} (ydot_{n+am} += alpha_m e, y_{n+af} += delta e), with
// tau frozen as the tangent assumes, on a mesh at rest and on a moving one
// (ALE: geometry X + u, convection c = v - vhat, mesh frozen in the
// tangent); the ALE form against the same element placed at X + u, and its
// invariance under a common shift of v and vhat; tau's formula; a uniform
// flow at rest pressure has zero residual; the constants are parameters.
#include <gtest/gtest.h>

#include <random>

#include "fem/fluid_kernel.hpp"
#include "fem/quadrature.hpp"

namespace tunica::fem {
namespace {

const material::NewtonianFluid kBlood(1.06, 0.04);

ElementState random_element(unsigned seed, bool moving = false) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1, 1);
  ElementState s;
  s.X << 0, 1, 0.1, 0.2,  //
      0, 0.1, 1.1, 0.1,   //
      0, 0.2, 0.1, 0.9;
  s.X *= 0.05;
  s.u.setZero();
  s.vhat.setZero();
  if (moving)  // a mesh displaced by up to 10 % of the element, moving at up to 10 cm/s
    for (int a = 0; a < 4; ++a)
      for (int i = 0; i < 3; ++i) s.u(i, a) = 0.005 * u(rng), s.vhat(i, a) = 10 * u(rng);
  for (int a = 0; a < 4; ++a) {
    for (int i = 0; i < 3; ++i) {
      s.v(i, a) = 30 * u(rng);
      s.vdot(i, a) = 300 * u(rng);
    }
    s.p[a] = 1e3 * u(rng);
    s.pdot[a] = 0;
  }
  return s;
}

ElementState perturbed(ElementState s, int k, bool rate, double eps) {
  const int a = k / 4, comp = k % 4;
  if (comp < 3) (rate ? s.vdot : s.v)(comp, a) += eps;
  else if (!rate) s.p[a] += eps;  // the fluid has no pdot
  return s;
}

ElementMatrix fd_tangent(const FluidKernel& kernel, const ElementState& s, const StageCoefficients& c) {
  ElementMatrix K = ElementMatrix::Zero();
  for (int k = 0; k < 16; ++k) {
    const bool p = k % 4 == 3;
    for (bool rate : {true, false}) {
      // With tau frozen the residual is a cubic polynomial of the fields: central
      // differences are exact up to eps^2 terms, so moderate steps beat round-off.
      const double eps = p ? 1.0 : (rate ? 1.0 : 1e-3), weight = rate ? c.alpha_m : c.delta;
      ElementVector Rp, Rm;
      EXPECT_TRUE(kernel.evaluate(perturbed(s, k, rate, eps), c, Rp, nullptr));
      EXPECT_TRUE(kernel.evaluate(perturbed(s, k, rate, -eps), c, Rm, nullptr));
      K.col(k) += weight * (Rp - Rm) / (2 * eps);
    }
  }
  return K;
}

void expect_blocks_match(const ElementMatrix& K, const ElementMatrix& K_fd, double tol) {
  for (int rb = 0; rb < 2; ++rb)
    for (int cb = 0; cb < 2; ++cb) {
      double scale = 0, err = 0;
      for (int r = 0; r < 16; ++r)
        for (int col = 0; col < 16; ++col) {
          if ((r % 4 == 3) != (rb == 1) || (col % 4 == 3) != (cb == 1)) continue;
          scale = std::max(scale, std::abs(K_fd(r, col)));
          err = std::max(err, std::abs(K(r, col) - K_fd(r, col)));
        }
      EXPECT_GT(scale, 0);
      EXPECT_LE(err, tol * scale) << "block " << (rb ? "p" : "v") << (cb ? "p" : "v") << ": scale " << scale
                                  << " error " << err;
    }
}

class FluidTangent : public ::testing::TestWithParam<std::tuple<unsigned, bool, bool>> {};

TEST_P(FluidTangent, MatchesCentralDifferencesWithFrozenTau) {
  const auto [seed, inertia, moving] = GetParam();
  const ElementState s = random_element(seed, moving);
  FluidStabilization stab;
  stab.freeze_tau = &s;
  const FluidKernel kernel(kBlood, stab);
  // rho_inf = 0.5: alpha_m = 5/6, alpha_f = 2/3, gamma = 2/3; dt = 1e-3.
  StageCoefficients c;
  c.alpha_m = 5.0 / 6, c.dt = 1e-3, c.delta = 2.0 / 3 * 2.0 / 3 * c.dt, c.delta_u = 0, c.inertia = inertia;
  ElementVector R;
  ElementMatrix K;
  ASSERT_TRUE(kernel.evaluate(s, c, R, &K));
  expect_blocks_match(K, fd_tangent(kernel, s, c), 1e-7);
}

INSTANTIATE_TEST_SUITE_P(Seeds, FluidTangent,
                         ::testing::Combine(::testing::Values(1u, 2u, 3u), ::testing::Bool(), ::testing::Bool()));

TEST(FluidKernel, AleElementIsTheElementAtItsCurrentPlace) {
  // (X, u) and (X + u, 0) are the same element in space: same residual.
  const FluidKernel kernel(kBlood);
  const ElementState s = random_element(7, true);
  ElementState placed = s;
  placed.X = s.X + s.u;
  placed.u.setZero();
  StageCoefficients c;
  c.dt = 1e-3;
  ElementVector R, Rp;
  ASSERT_TRUE(kernel.evaluate(s, c, R, nullptr));
  ASSERT_TRUE(kernel.evaluate(placed, c, Rp, nullptr));
  EXPECT_LT((R - Rp).norm(), 1e-12 * R.norm());
  // The mesh velocity matters only through c = v - vhat: a common uniform
  // shift of v and vhat leaves every term (r_M, grad v, c) unchanged.
  ElementState shifted = s;
  for (int a = 0; a < 4; ++a) shifted.v.col(a) += Vec3(40, -25, 10), shifted.vhat.col(a) += Vec3(40, -25, 10);
  ElementVector Rs;
  ASSERT_TRUE(kernel.evaluate(shifted, c, Rs, nullptr));
  EXPECT_LT((R - Rs).norm(), 1e-11 * R.norm());
  // ... while moving the mesh alone does change the convection.
  ElementState still = s;
  still.vhat.setZero();
  ElementVector R0;
  ASSERT_TRUE(kernel.evaluate(still, c, R0, nullptr));
  EXPECT_GT((R - R0).norm(), 1e-3 * R.norm());
}

TEST(FluidKernel, TauFollowsTheFormula) {
  const FluidKernel kernel(kBlood);
  const ElementState s = random_element(4);
  const Mat3 G = tet_metric(s.X);
  const Vec3 c(10, -5, 20);
  double tm, tc;
  kernel.tau(c, G, 1e-3, tm, tc);
  const double nu = 0.04 / 1.06;
  const double expect = 1 / (1.06 * std::sqrt(4 / 1e-6 + c.dot(G * c) + 36 * nu * nu * (G.array() * G.array()).sum()));
  EXPECT_NEAR(tm, expect, 1e-14 * expect);
  EXPECT_NEAR(tc, 1 / (expect * G.trace()), 1e-12 / (expect * G.trace()));
  // The constants are parameters.
  FluidStabilization other;
  other.c_t = 0, other.c_i = 0, other.c_tauc = 2;
  const FluidKernel k2(kBlood, other);
  double tm2, tc2;
  k2.tau(c, G, 1e-3, tm2, tc2);
  EXPECT_NEAR(tm2, 1 / (1.06 * std::sqrt(c.dot(G * c))), 1e-12 * tm2);
  EXPECT_NEAR(tc2, 2 / (tm2 * G.trace()), 1e-10 * tc2);
}

TEST(FluidKernel, UniformFlowAtConstantPressureHasZeroResidual) {
  const FluidKernel kernel(kBlood);
  ElementState s = random_element(5);
  for (int a = 0; a < 4; ++a) s.v.col(a) = Vec3(3, -1, 7), s.vdot.col(a).setZero(), s.p[a] = 500;
  StageCoefficients c;
  c.dt = 1e-3;
  ElementVector R;
  ASSERT_TRUE(kernel.evaluate(s, c, R, nullptr));
  // The -div(w) p term integrates to boundary terms, not to zero per node;
  // their sum over the nodes does vanish (sum_a grad N_a = 0).
  Vec3 sum = Vec3::Zero();
  for (int a = 0; a < 4; ++a) {
    sum += R.segment<3>(4 * a);
    EXPECT_NEAR(R[4 * a + 3], 0, 1e-12);
  }
  EXPECT_LT(sum.norm(), 1e-10);
  for (int a = 0; a < 4; ++a) s.p[a] = 0;
  ASSERT_TRUE(kernel.evaluate(s, c, R, nullptr));
  EXPECT_LT(R.norm(), 1e-12);
}

TEST(FluidKernel, InvertedElementFails) {
  const FluidKernel kernel(kBlood);
  ElementState s = random_element(6);
  s.X.col(0).swap(s.X.col(1));
  ElementVector R;
  EXPECT_FALSE(kernel.evaluate(s, {}, R, nullptr));
}

}  // namespace
}  // namespace tunica::fem
