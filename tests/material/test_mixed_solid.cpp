// The composed solid: total stresses and the wave speed of the solid tau.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "material/goh.hpp"
#include "material/mixed_solid.hpp"
#include "material/neo_hookean.hpp"
#include "material_testing.hpp"

using namespace tunica::material;
using namespace tunica::material::testing;

namespace {

MixedSolid goh_solid() {
  return MixedSolid(std::make_unique<GOH>(4.14e5, 2.0188e7, 20, 0.226),
                    std::make_unique<SimoTaylorVolumetric>(1.0, 6.762e6));
}

}  // namespace

TEST(MixedSolid, TotalStressesAtRestAreThePressure) {
  const MixedSolid solid = goh_solid();
  const FiberPair f{Vec3::UnitX(), Vec3::UnitY()};
  const double P = 1.2e5;
  EXPECT_TRUE(near_rel(solid.pk2_stress(Mat3::Identity(), P, &f), Mat3(-P * Mat3::Identity()),
                       1e-14));
  EXPECT_TRUE(near_rel(solid.cauchy_stress(Mat3::Identity(), P, &f),
                       Mat3(-P * Mat3::Identity()), 1e-14));
}

TEST(MixedSolid, CauchyIsThePushForwardOfPk2) {
  // sigma = J^-1 F S F^T with S = S_d - P J C^-1, i.e. sigma = sigma_d - P I.
  const MixedSolid solid = goh_solid();
  std::mt19937 rng(81);
  for (int trial = 0; trial < 5; ++trial) {
    const Mat3 F = random_F(rng);
    const FiberPair f{random_unit(rng), random_unit(rng)};
    const double P = 1e5 * (trial - 2);
    const Mat3 S = solid.pk2_stress(F, P, &f);
    EXPECT_TRUE(near_rel(solid.cauchy_stress(F, P, &f),
                         Mat3(F * S * F.transpose() / F.determinant()), 1e-12));
    Mat3 S_d;
    solid.isochoric().evaluate(F.transpose() * F, &f, S_d, nullptr);
    EXPECT_TRUE(near_rel(S, Mat3(S_d - P * F.determinant() * (F.transpose() * F).inverse()),
                         1e-13));
  }
}

TEST(MixedSolid, WaveSpeeds) {
  // Compressible: P-wave sqrt((K + 4 mu/3)/rho0); incompressible: shear wave.
  EXPECT_NEAR(goh_solid().wave_speed(), std::sqrt((6.762e6 + 4 * 4.14e5 / 3) / 1.0), 1e-9);
  const MixedSolid nh(std::make_unique<NeoHookean>(2.5504e6),
                      std::make_unique<IncompressibleVolumetric>(1.2));
  EXPECT_TRUE(nh.incompressible());
  EXPECT_FALSE(nh.uses_fibers());
  EXPECT_NEAR(nh.wave_speed(), std::sqrt(2.5504e6 / 1.2), 1e-9);
  EXPECT_DOUBLE_EQ(nh.rho0(), 1.2);
}
