// Deviatoric energies: neo-Hookean, GOH and the shared isochoric pull-back.
// Stresses are checked against finite differences of the energy, tangents
// against finite differences of the stress, energies and stresses against
// hand-computed numbers (plain Python, written into the literals below).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "material/goh.hpp"
#include "material/neo_hookean.hpp"
#include "material_testing.hpp"

using namespace tunica::material;
using namespace tunica::material::testing;

namespace {

constexpr double kMu = 4.14e5;   // 41.4 kPa (paper Table 1), dyn/cm^2
constexpr double kK1 = 2.0188e7;  // 2018.8 kPa
constexpr double kK2 = 20;

// The linearized tangent of neo-Hookean at C = I: 2 mu (I_sym - 1/3 I (x) I).
Mat9 neo_hookean_tangent_at_identity(double mu) {
  Mat9 CC = Mat9::Zero();
  for (int I = 0; I < 3; ++I)
    for (int J = 0; J < 3; ++J)
      for (int K = 0; K < 3; ++K)
        for (int L = 0; L < 3; ++L)
          CC(idx(I, J), idx(K, L)) = mu * ((I == K) * (J == L) + (I == L) * (J == K)) -
                                     2.0 / 3.0 * mu * (I == J) * (K == L);
  return CC;
}

}  // namespace

TEST(NeoHookean, HandComputedUniaxialStretch) {
  // F = diag(1.2, 1/sqrt(1.2), 1/sqrt(1.2)), mu = 1: J = 1, I1 = 1.44 + 2/1.2.
  const double l = 1.2;
  const Mat3 C = Vec3(l * l, 1 / l, 1 / l).asDiagonal();
  Mat3 S;
  const double G = NeoHookean(1.0).evaluate(C, nullptr, S, nullptr);
  EXPECT_NEAR(G, 0.05333333333333323, 1e-14);
  EXPECT_NEAR(S(0, 0), 0.2808641975308641, 1e-14);
  EXPECT_NEAR(S(1, 1), -0.2426666666666666, 1e-14);
  EXPECT_NEAR(S(2, 2), -0.2426666666666666, 1e-14);
  EXPECT_NEAR(S(0, 1), 0.0, 1e-15);
}

TEST(NeoHookean, IsochoricSoVolumeChangeAloneIsFree) {
  // C = J^2/3 I: C-tilde = I, so G = 0 and S = 0 for any J.
  Mat3 S;
  Mat9 CC;
  const double G = NeoHookean(kMu).evaluate(std::pow(1.3, 2.0 / 3.0) * Mat3::Identity(), nullptr,
                                            S, &CC);
  EXPECT_NEAR(G, 0.0, 1e-10 * kMu);
  EXPECT_LT(S.cwiseAbs().maxCoeff(), 1e-10 * kMu);
}

TEST(NeoHookean, StressFreeAtIdentityWithLinearizedTangent) {
  Mat3 S;
  Mat9 CC;
  EXPECT_NEAR(NeoHookean(kMu).evaluate(Mat3::Identity(), nullptr, S, &CC), 0.0, 1e-16 * kMu);
  EXPECT_LT(S.cwiseAbs().maxCoeff(), 1e-16 * kMu);
  EXPECT_TRUE(near_rel(CC, neo_hookean_tangent_at_identity(kMu), 1e-15));
}

TEST(NeoHookean, StressAndTangentAreDerivativesOfEnergy) {
  check_derivatives(NeoHookean(kMu), 11, false);
}

TEST(NeoHookean, ObjectiveAndFrameCovariant) {
  check_objectivity(NeoHookean(kMu), 12);
  check_frame_covariance(NeoHookean(kMu), 13);
}

TEST(GOH, HandComputedStretchAlongAFibre) {
  // F = diag(1.1, 1, 1) (J = 1.1), a0 = e1, b0 = e2, mu = k1 = k2 = 1: the
  // ground matrix sees J^-2/3 I1, the fibres the full I1 = 3.21, I4 = 1.21.
  const Mat3 C = Vec3(1.21, 1, 1).asDiagonal();
  const FiberPair f{Vec3::UnitX(), Vec3::UnitY()};
  Mat3 S;
  double G = GOH(1, 1, 1, 0).evaluate(C, &f, S, nullptr);
  EXPECT_NEAR(G, 0.02873396127220862, 1e-14);
  EXPECT_NEAR(S(0, 0), 0.5475159066252138, 1e-14);
  EXPECT_NEAR(S(1, 1), -0.06569055280176887, 1e-14);  // b0 = e2 unstretched: E = 0
  EXPECT_NEAR(S(2, 2), -0.06569055280176887, 1e-14);
  // With dispersion kappa = 0.2: E_a = 0.126, E_b = 0.042 (the full I1 enters).
  G = GOH(1, 1, 1, 0.2).evaluate(C, &f, S, nullptr);
  EXPECT_NEAR(G, 0.0150746571097099, 1e-14);
  EXPECT_NEAR(S(0, 0), 0.27902869469327807, 1e-14);
  EXPECT_NEAR(S(1, 1), 0.03600496699944151, 1e-14);
  EXPECT_NEAR(S(2, 2), 0.0023456442921967295, 1e-14);
}

TEST(GOH, FibreTermIsNotIsochoric) {
  // A pure volume change stretches the fibres (full I4): stress, unlike NH.
  const FiberPair f{Vec3::UnitX(), Vec3::UnitY()};
  Mat3 S;
  const double G = GOH(kMu, kK1, kK2, 0).evaluate(1.1 * Mat3::Identity(), &f, S, nullptr);
  EXPECT_NEAR(G, 2 * kK1 / (2 * kK2) * std::expm1(kK2 * 0.01), 1e-12 * G);
  EXPECT_GT(S(0, 0), 0.0);
}

TEST(GOH, StressFreeAtIdentity) {
  std::mt19937 rng(21);
  for (double kappa : {0.0, 0.226, 1.0 / 3.0}) {
    const FiberPair f = random_fibers(rng);
    Mat3 S;
    Mat9 CC;
    EXPECT_NEAR(GOH(kMu, kK1, kK2, kappa).evaluate(Mat3::Identity(), &f, S, &CC), 0.0, 1e-9);
    EXPECT_LT(S.cwiseAbs().maxCoeff(), 1e-14 * kK1) << "kappa " << kappa;  // E = 0 to round-off
    // Linearized: NH plus 4 k1 H (x) H per family.
    Mat9 want = neo_hookean_tangent_at_identity(kMu);
    for (const Vec3& a : {f.a0, f.b0}) {
      const Mat3 H = kappa * Mat3::Identity() + (1 - 3 * kappa) * a * a.transpose();
      want += 4 * kK1 * vec9(H) * vec9(H).transpose();
    }
    EXPECT_TRUE(near_rel(CC, want, 1e-14));
  }
}

TEST(GOH, StressAndTangentAreDerivativesOfEnergy) {
  for (double kappa : {0.0, 0.226, 1.0 / 3.0}) {
    check_derivatives(GOH(kMu, kK1, kK2, kappa), 31, true);
    check_derivatives(GOH(kMu, kK1, 1.5, kappa), 32, true);
  }
}

TEST(GOH, ObjectiveAndFrameCovariant) {
  check_objectivity(GOH(kMu, kK1, kK2, 0.1), 33);
  check_frame_covariance(GOH(kMu, kK1, kK2, 0.1), 34);
}

TEST(GOH, FullDispersionIgnoresTheFibreDirections) {
  std::mt19937 rng(41);
  const GOH goh(kMu, kK1, kK2, 1.0 / 3.0);
  for (int trial = 0; trial < 5; ++trial) {
    const Mat3 F = random_F(rng);
    const Mat3 C = F.transpose() * F;
    const FiberPair f1 = random_fibers(rng), f2 = random_fibers(rng);
    const Probe p1{goh, &f1}, p2{goh, &f2};
    EXPECT_NEAR(p1.G(C), p2.G(C), 1e-14 * std::abs(p1.G(C)));
    EXPECT_TRUE(near_rel(p1.S(C), p2.S(C), 1e-14));
    EXPECT_TRUE(near_rel(p1.CC(C), p2.CC(C), 1e-14));
    // ... and is the isotropic exponential of E = I1/3 - 1 (paper's Remark).
    const double E = C.trace() / 3 - 1;
    Mat3 S_nh;
    const double G_nh = NeoHookean(kMu).evaluate(C, nullptr, S_nh, nullptr);
    EXPECT_NEAR(p1.G(C), G_nh + kK1 / kK2 * std::expm1(kK2 * E * E), 1e-12 * std::abs(p1.G(C)));
  }
}

TEST(GOH, WithoutFibreStiffnessIsNeoHookean) {
  std::mt19937 rng(51);
  const GOH goh(kMu, 0.0, kK2, 0.1);
  const NeoHookean nh(kMu);
  for (int trial = 0; trial < 5; ++trial) {
    const Mat3 F = random_F(rng);
    const Mat3 C = F.transpose() * F;
    const FiberPair f = random_fibers(rng);
    const Probe pg{goh, &f}, pn{nh, nullptr};
    EXPECT_NEAR(pg.G(C), pn.G(C), 1e-14 * std::abs(pn.G(C)));
    EXPECT_TRUE(near_rel(pg.S(C), pn.S(C), 1e-14));
    EXPECT_TRUE(near_rel(pg.CC(C), pn.CC(C), 1e-14));
  }
}

TEST(GOH, NeedsFibres) {
  Mat3 S;
  EXPECT_THROW(GOH(kMu, kK1, kK2, 0).evaluate(Mat3::Identity(), nullptr, S, nullptr),
               std::invalid_argument);
  EXPECT_THROW(GOH(kMu, kK1, kK2, 0.34), std::invalid_argument);
  EXPECT_THROW(GOH(kMu, kK1, 0.0, 0.1), std::invalid_argument);
}

// The pull-back with a nonzero fictitious tangent (NH only uses CC_bar = 0):
// Psi(C~) = c1 (I1~ - 3)^2 + c2 (tr C~^2 - 3), whose S_bar = 4 c1 (I1~ - 3) I
// + 4 c2 C~ and CC_bar = 8 c1 I (x) I + 8 c2 I_sym.
TEST(IsochoricResponse, GeneralFictitiousTangentPullsBackConsistently) {
  const double c1 = 3.0, c2 = 0.7;
  auto energy = [&](const Mat3& C) {
    const Mat3 Ct = std::pow(C.determinant(), -1.0 / 3.0) * C;
    return c1 * std::pow(Ct.trace() - 3, 2) + c2 * ((Ct * Ct).trace() - 3);
  };
  auto response = [&](const Mat3& C, Mat3& S, Mat9* CC) {
    const IsochoricKinematics k = isochoric_kinematics(C);
    const Mat3 Ct = k.J_m23 * C;
    const Mat3 S_bar = 4 * c1 * (Ct.trace() - 3) * Mat3::Identity() + 4 * c2 * Ct;
    Mat9 CC_bar = Mat9::Zero();
    add_outer(8 * c1, Mat3::Identity(), Mat3::Identity(), CC_bar);
    add_sym_identity(8 * c2, CC_bar);
    S.setZero();
    if (CC) CC->setZero();
    add_isochoric_response(k, S_bar, &CC_bar, S, CC);
  };
  std::mt19937 rng(61);
  for (int trial = 0; trial < 8; ++trial) {
    const Mat3 F = random_F(rng, 0.35);
    const Mat3 C = F.transpose() * F;
    Mat3 S;
    Mat9 CC;
    response(C, S, &CC);
    EXPECT_TRUE(near_rel(S, fd_stress(energy, C, 1e-5), 1e-6));
    auto stress = [&](const Mat3& c) {
      Mat3 s;
      response(c, s, nullptr);
      return s;
    };
    EXPECT_TRUE(near_rel(CC, fd_tangent(stress, C, 1e-5), 1e-5));
    EXPECT_TRUE(has_tangent_symmetries(CC, 1e-13));
  }
}
