// Volumetric Gibbs energies: the paper's (Simo-Taylor) law and the fully
// incompressible limit. J = dG/dP, rho = rho0/J and beta = (1/rho) drho/dP are
// checked by central differences of G and rho (formulation.md 1: beta
// >= 0, density growing with pressure), G against the paper's printed formula
// and against the Legendre transform of W(J) = K/4 (J^2 - 1 - 2 ln J).
#include <gtest/gtest.h>

#include <cmath>

#include "material/volumetric.hpp"

using namespace tunica::material;

namespace {

constexpr double kRho0 = 1.0;     // g/cm^3 (paper Table 1)
constexpr double kK = 6.762e6;    // 676.2 kPa

// Central difference of f at P with a step relative to the scale of P and K.
template <class F>
double fd(F f, double P) {
  const double h = 1e-6 * (std::abs(P) + kK);
  return (f(P + h) - f(P - h)) / (2 * h);
}

const double kPressures[] = {-2 * kK, -0.3 * kK, -1e5, 0.0, 1.3e5, 0.1 * kK, 5 * kK};

}  // namespace

TEST(SimoTaylorVolumetric, MatchesThePapersFormula) {
  const SimoTaylorVolumetric vol(kRho0, kK);
  for (double P : kPressures) {
    const double s = std::sqrt(P * P + kK * kK);
    // Paper eq. G_v (per unit mass) times rho0, and its rho.
    const double G_v = (-P * P + P * s) / (2 * kK * kRho0) -
                       kK / (2 * kRho0) * std::log((s - P) / kK);
    const VolumetricState v = vol.evaluate(P);
    EXPECT_NEAR(v.G, kRho0 * G_v, 1e-9 * (std::abs(v.G) + kK)) << P;
    EXPECT_NEAR(v.rho, kRho0 / kK * (s + P), 1e-14 * v.rho) << P;
  }
}

TEST(SimoTaylorVolumetric, IsTheLegendreTransformOfTheHelmholtzEnergy) {
  // G(P) = W(J) + P J where -W'(J) = P, W(J) = K/4 (J^2 - 1 - 2 ln J).
  const SimoTaylorVolumetric vol(kRho0, kK);
  for (double P : kPressures) {
    const double J = vol.evaluate(P).J;
    EXPECT_NEAR(-kK / 2 * (J - 1 / J), P, 1e-9 * (std::abs(P) + kK)) << P;
    const double W = kK / 4 * (J * J - 1 - 2 * std::log(J));
    EXPECT_NEAR(vol.evaluate(P).G, W + P * J, 1e-9 * (std::abs(P) + kK)) << P;
  }
}

TEST(SimoTaylorVolumetric, DensityAndCompressibilityAreDerivativesOfTheEnergy) {
  const SimoTaylorVolumetric vol(kRho0, kK);
  auto G = [&](double P) { return vol.evaluate(P).G; };
  auto rho = [&](double P) { return vol.evaluate(P).rho; };
  auto beta = [&](double P) { return vol.evaluate(P).beta; };
  for (double P : kPressures) {
    const VolumetricState v = vol.evaluate(P);
    EXPECT_NEAR(v.J, fd(G, P), 1e-8 * v.J) << P;                   // J = dG/dP
    EXPECT_NEAR(v.rho, kRho0 / fd(G, P), 1e-8 * v.rho) << P;       // rho = rho0 / G'
    EXPECT_NEAR(v.drho_dP, fd(rho, P), 1e-7 * v.drho_dP) << P;
    EXPECT_NEAR(v.beta, fd(rho, P) / v.rho, 1e-7 * v.beta) << P;  // beta = rho'/rho
    EXPECT_NEAR(v.dbeta_dP, fd(beta, P), 1e-6 * std::abs(v.beta) / kK) << P;
    EXPECT_GT(v.beta, 0.0);
  }
}

TEST(SimoTaylorVolumetric, ReferenceStateAndCompressionSign) {
  const SimoTaylorVolumetric vol(kRho0, kK);
  const VolumetricState v0 = vol.evaluate(0);
  EXPECT_DOUBLE_EQ(v0.G, 0.0);
  EXPECT_DOUBLE_EQ(v0.J, 1.0);
  EXPECT_DOUBLE_EQ(v0.rho, kRho0);
  EXPECT_DOUBLE_EQ(v0.beta, 1 / kK);  // the bulk modulus at rest
  EXPECT_DOUBLE_EQ(v0.dbeta_dP, 0.0);
  EXPECT_LT(vol.evaluate(1e5).J, 1.0);  // positive pressure compresses
  EXPECT_GT(vol.evaluate(-1e5).J, 1.0);
}

TEST(SimoTaylorVolumetric, FiniteAtExtremePressures) {
  // Neither s - P nor s + P may cancel to zero.
  const SimoTaylorVolumetric vol(kRho0, kK);
  for (double P : {1e9 * kK, -1e9 * kK}) {
    const VolumetricState v = vol.evaluate(P);
    EXPECT_TRUE(std::isfinite(v.G) && std::isfinite(v.rho) && v.J > 0) << P;
    const double J_exact = P > 0 ? kK / (std::hypot(P, kK) + P) : (std::hypot(P, kK) - P) / kK;
    EXPECT_NEAR(v.J, J_exact, 1e-12 * J_exact);
  }
}

TEST(IncompressibleVolumetric, ConstantDensityNoCompressibility) {
  const IncompressibleVolumetric vol(kRho0);
  EXPECT_TRUE(vol.incompressible());
  EXPECT_TRUE(std::isinf(vol.bulk_modulus()));
  for (double P : kPressures) {
    const VolumetricState v = vol.evaluate(P);
    EXPECT_EQ(v.G, P);
    EXPECT_EQ(v.J, 1.0);
    EXPECT_EQ(v.rho, kRho0);
    EXPECT_EQ(v.drho_dP, 0.0);
    EXPECT_EQ(v.beta, 0.0);
    EXPECT_EQ(v.dbeta_dP, 0.0);
  }
}

TEST(IncompressibleVolumetric, IsTheLargeBulkModulusLimit) {
  for (double P : {-1e5, 1e5}) {
    const VolumetricState lim = IncompressibleVolumetric(kRho0).evaluate(P);
    const VolumetricState v = SimoTaylorVolumetric(kRho0, 1e8 * kK).evaluate(P);
    EXPECT_NEAR(v.rho, lim.rho, 1e-9);
    EXPECT_NEAR(v.G, lim.G, 1e-9 * std::abs(P));
    EXPECT_LT(v.beta, 1e-14);
  }
}
