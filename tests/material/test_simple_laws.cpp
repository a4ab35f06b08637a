// Linear elasticity (stress-based fibre baseline) and the Newtonian fluid,
// against hand computations.
#include <gtest/gtest.h>

#include "material/linear_elastic.hpp"
#include "material/newtonian_fluid.hpp"
#include "material_testing.hpp"

using namespace tunica::material;
using tunica::material::testing::near_rel;

namespace {

// grad u with shear in the 1-2 plane and stretch along 1 and 3.
Mat3 sample_gradient() {
  Mat3 g;
  g << 1e-3, 2e-3, 0,
       0, -5e-4, 4e-4,
       0, 0, 1.5e-3;
  return g;
}

// The stiffness block from a stress law: K_ij = sum_l sigma(e_j gB^T)_il gA_l,
// i.e. grad w : sigma(v) with w = N_A e_i, v = N_B e_j.
template <class Law>
Mat3 block_from_stress(const Law& stress, const Vec3& gA, const Vec3& gB) {
  Mat3 K;
  for (int j = 0; j < 3; ++j) K.col(j) = stress(Vec3::Unit(j) * gB.transpose()) * gA;
  return K;
}

}  // namespace

TEST(LinearElastic, HandComputedStress) {
  // lambda = 2, mu = 1: tr eps = 2e-3; eps_12 = 1e-3, eps_23 = 2e-4.
  const Mat3 sigma = LinearElastic(2.0, 1.0).stress(sample_gradient());
  Mat3 want;
  want << 6e-3, 2e-3, 0,
          2e-3, 3e-3, 4e-4,
          0, 4e-4, 7e-3;
  EXPECT_TRUE(near_rel(sigma, want, 1e-13));
}

TEST(LinearElastic, YoungPoissonConversion) {
  const LinearElastic e = LinearElastic::from_young_poisson(2e6, 0.3);
  EXPECT_NEAR(e.lambda(), 1153846.153846154, 1e-6);  // 2e6 * 0.3 / (1.3 * 0.4)
  EXPECT_NEAR(e.mu(), 769230.7692307692, 1e-6);       // 2e6 / 2.6
}

TEST(LinearElastic, TangentAndStiffnessBlockMatchTheStress) {
  const LinearElastic e(2.5, 1.5);
  const Mat3 g = sample_gradient();
  const Mat9 CC = e.tangent();
  Mat3 sigma;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) sigma(i, j) = CC.row(idx(i, j)).dot(vec9(g));
  EXPECT_TRUE(near_rel(sigma, e.stress(g), 1e-14));
  const Vec3 gA(0.3, -1.2, 0.5), gB(-0.7, 0.4, 1.1);
  EXPECT_TRUE(near_rel(e.stiffness_block(gA, gB),
                       block_from_stress([&](const Mat3& h) { return e.stress(h); }, gA, gB),
                       1e-14));
  // By hand for gA = e1, gB = e2: K_12 = lambda, K_21 = mu, others 0.
  Mat3 want = Mat3::Zero();
  want(0, 1) = 2.5;
  want(1, 0) = 1.5;
  EXPECT_TRUE(near_rel(e.stiffness_block(Vec3::UnitX(), Vec3::UnitY()), want, 1e-15));
}

TEST(NewtonianFluid, HandComputedViscousStress) {
  const NewtonianFluid blood(1.06, 0.04);
  EXPECT_DOUBLE_EQ(blood.density(), 1.06);
  EXPECT_DOUBLE_EQ(blood.viscosity(), 0.04);
  EXPECT_NEAR(blood.kinematic_viscosity(), 0.03773584905660377, 1e-16);
  // Simple shear v = (gamma_dot y, 0, 0): sigma_12 = mu gamma_dot, no normal stress.
  Mat3 shear = Mat3::Zero();
  shear(0, 1) = 100.0;  // 1/s
  Mat3 want = Mat3::Zero();
  want(0, 1) = want(1, 0) = 4.0;  // dyn/cm^2
  EXPECT_TRUE(near_rel(blood.viscous_stress(shear), want, 1e-15));
  // Uniaxial extension: sigma_11 = 2 mu rate.
  EXPECT_DOUBLE_EQ(blood.viscous_stress(Vec3(10, -5, -5).asDiagonal())(0, 0), 0.8);
}

TEST(NewtonianFluid, TangentAndBlockMatchTheStress) {
  const NewtonianFluid blood(1.06, 0.04);
  const Mat3 g = sample_gradient();
  Mat3 sigma;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) sigma(i, j) = blood.tangent().row(idx(i, j)).dot(vec9(g));
  EXPECT_TRUE(near_rel(sigma, blood.viscous_stress(g), 1e-14));
  const Vec3 gA(0.3, -1.2, 0.5), gB(-0.7, 0.4, 1.1);
  EXPECT_TRUE(near_rel(
      blood.viscous_block(gA, gB),
      block_from_stress([&](const Mat3& h) { return blood.viscous_stress(h); }, gA, gB), 1e-14));
}
