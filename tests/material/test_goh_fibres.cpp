// The paper's future work in the GOH law (Sec. 4): the non-symmetric fibre
// dispersion (kappa_ip, kappa_op) and the tension-only switch. Stress against
// finite differences of the energy, tangent against finite differences of the
// stress, objectivity; the switch's derivatives on each side; the equal-weight
// dispersion against the paper's law; a compressed fibre bundle.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/error.hpp"
#include "material/goh.hpp"
#include "material/material_config.hpp"
#include "material_testing.hpp"

using namespace tunica::material;
using namespace tunica::material::testing;
using tunica::InputError;

namespace {

constexpr double kMu = 4.14e5, kK1 = 2.0188e7, kK2 = 20;  // paper Table 1, dyn/cm^2

FiberSwitch tension(FiberSwitch::Criterion c, FiberSwitch::Form f, double width = 0.05) {
  FiberSwitch s;
  s.criterion = c, s.form = f, s.width = width;
  return s;
}
constexpr auto kI4 = FiberSwitch::Criterion::kI4;
constexpr auto kE = FiberSwitch::Criterion::kE;
constexpr auto kSharp = FiberSwitch::Form::kSharp;
constexpr auto kSmooth = FiberSwitch::Form::kSmooth;

// The switch's variable of family a0 at C.
double switch_variable(const GOH& goh, const Mat3& C, const FiberPair& f) {
  if (goh.tension_switch().criterion == kI4) return f.a0.dot(C * f.a0) - 1.0;
  return goh.dispersion().structure_tensor(f.a0, f.n0).cwiseProduct(C).sum() - 1.0;
}

// C = alpha^2 F0^T F0 with alpha chosen so that family a0's switch variable
// is x: both I4 and E are linear in alpha^2.
Mat3 deformation_at(const GOH& goh, const FiberPair& f, double x, std::mt19937& rng) {
  const Mat3 F0 = random_F(rng, 0.2);
  const Mat3 C0 = F0.transpose() * F0;
  const double q0 = switch_variable(goh, C0, f) + 1.0;
  return (1.0 + x) / q0 * C0;
}

// S and CC against finite differences of G and S at C (steps small against
// the distance to the switch).
void expect_consistent(const GOH& goh, const Mat3& C, const FiberPair& f, const std::string& where) {
  const Probe p{goh, &f};
  EXPECT_TRUE(near_rel(p.S(C), fd_stress([&](const Mat3& c) { return p.G(c); }, C, 1e-7), 1e-6)) << where;
  EXPECT_TRUE(near_rel(p.CC(C), fd_tangent([&](const Mat3& c) { return p.S(c); }, C, 1e-7), 1e-5)) << where;
  EXPECT_TRUE(has_tangent_symmetries(p.CC(C), 1e-13)) << where;
}

TEST(FiberDispersion, EqualWeightsAreThePapersRotationallySymmetricTensor) {
  std::mt19937 rng(41);
  for (int trial = 0; trial < 5; ++trial) {
    const Vec3 f = random_unit(rng), n0 = random_unit(rng);
    for (double kappa : {0.0, 0.1, 0.226, 1.0 / 3.0}) {
      // kappa_op nudged by 1e-300 takes the general (f, t, n) frame; equal weights
      // must give kappa I + (1 - 3 kappa) f (x) f there to round-off.
      const Mat3 general = FiberDispersion{kappa, kappa + 1e-300}.structure_tensor(f, n0);
      const Mat3 paper = kappa * Mat3::Identity() + (1 - 3 * kappa) * f * f.transpose();
      EXPECT_LT((general - paper).cwiseAbs().maxCoeff(), 4e-16) << kappa;
      EXPECT_NEAR(general.trace(), 1.0, 1e-15);
    }
  }
}

TEST(FiberDispersion, WeightsLieAlongTheFibreTheWallPlaneAndTheNormal) {
  const Vec3 f = Vec3(1, 1, 0).normalized(), n0(0.3, 0.3, 1);  // n0 not orthogonal to f: projected
  const Mat3 H = FiberDispersion{0.2, 0.05}.structure_tensor(f, n0);
  const Vec3 n = Vec3(0, 0, 1), t = Vec3(-1, 1, 0).normalized();
  EXPECT_NEAR(f.dot(H * f), 0.75, 1e-15);
  EXPECT_NEAR(t.dot(H * t), 0.2, 1e-15);
  EXPECT_NEAR(n.dot(H * n), 0.05, 1e-15);
  EXPECT_NEAR(f.dot(H * n), 0.0, 1e-15);
  EXPECT_THROW(FiberDispersion({0.2, 0.05}).structure_tensor(f, Vec3::Zero()), std::invalid_argument);
  EXPECT_THROW(FiberDispersion({0.4, 0.3}).check(), std::invalid_argument);  // the mean keeps 0.3 < 0.4
}

TEST(FiberDispersion, GohApproachesThePapersLawAsTheWeightsMeet) {
  std::mt19937 rng(42);
  const GOH paper(kMu, kK1, kK2, 0.226);
  for (int trial = 0; trial < 4; ++trial) {
    const Mat3 F = random_F(rng);
    const Mat3 C = F.transpose() * F;
    const FiberPair f = random_fibers(rng);
    const Probe want{paper, &f};
    for (double d : {1e-4, 1e-6, 1e-8}) {
      const GOH near(kMu, kK1, kK2, FiberDispersion{0.226, 0.226 + d});
      const Probe got{near, &f};
      EXPECT_TRUE(near_rel(got.S(C), want.S(C), 30 * d)) << d;
      EXPECT_TRUE(near_rel(got.CC(C), want.CC(C), 30 * d)) << d;
    }
  }
}

TEST(FiberDispersion, StressAndTangentAreDerivativesOfEnergyAndObjective) {
  for (const FiberDispersion d : {FiberDispersion{0.2, 0.05}, FiberDispersion{0.0, 0.3}, FiberDispersion{0.45, 0.0}}) {
    const GOH goh(kMu, kK1, kK2, d);
    EXPECT_TRUE(goh.uses_fiber_normals());
    check_derivatives(goh, 51, true);
    check_derivatives(GOH(kMu, kK1, 1.5, d), 52, true);
    check_objectivity(goh, 53);
    check_frame_covariance(goh, 54);
  }
  EXPECT_FALSE(GOH(kMu, kK1, kK2, 0.1).uses_fiber_normals());
}

TEST(FiberSwitch, SmoothStepRisesC2FromMinusWidthToZero) {
  const FiberSwitch s = tension(kE, kSmooth, 0.05);
  EXPECT_EQ(s(-0.05).s, 0.0);
  EXPECT_EQ(s(-0.06).s, 0.0);
  EXPECT_EQ(s(0.0).s, 1.0);
  EXPECT_EQ(s(0.3).s, 1.0);
  EXPECT_NEAR(s(-0.025).s, 0.5, 1e-15);  // the quintic's midpoint
  // Derivatives against central differences inside, and vanishing at the ends.
  for (double x : {-0.045, -0.03, -0.01, -0.002}) {
    const double h = 1e-6;
    EXPECT_NEAR(s(x).ds, (s(x + h).s - s(x - h).s) / (2 * h), 1e-6 * 30 / 0.05) << x;
    EXPECT_NEAR(s(x).d2s, (s(x + h).ds - s(x - h).ds) / (2 * h), 1e-4 * 60 / 0.0025) << x;
  }
  for (double x : {-0.05 + 1e-9, -1e-9}) {
    EXPECT_NEAR(s(x).ds, 0.0, 1e-6);
    EXPECT_NEAR(s(x).d2s, 0.0, 1e-3);
  }
  const FiberSwitch sharp = tension(kI4, kSharp);
  EXPECT_EQ(sharp(1e-12).s, 1.0);
  EXPECT_EQ(sharp(0.0).s, 0.0);  // at rest the sharp switch is off: a fibre bears load once stretched
  EXPECT_EQ(sharp(-1e-12).s, 0.0);
  EXPECT_FALSE(FiberSwitch{}.active());
  EXPECT_EQ(FiberSwitch{}(-0.5).s, 1.0);
}

// Each form and criterion, with the family on each side of its switch and
// (smooth) inside the ramp: S = 2 dG/dC and CC = 2 dS/dC there.
TEST(FiberSwitch, StressAndTangentAreDerivativesOnEachSideOfTheSwitch) {
  std::mt19937 rng(61);
  for (const auto criterion : {kI4, kE})
    for (const auto form : {kSharp, kSmooth})
      for (const FiberDispersion d : {FiberDispersion{0.1, 0.1}, FiberDispersion{0.2, 0.05}}) {
        const GOH goh(kMu, kK1, kK2, d, tension(criterion, form, 0.05));
        const FiberPair f = random_fibers(rng);
        for (double x : {-0.2, -0.04, -0.02, -0.005, 0.005, 0.1}) {
          const Mat3 C = deformation_at(goh, f, x, rng);
          ASSERT_NEAR(switch_variable(goh, C, f), x, 1e-12);
          expect_consistent(goh, C, f, goh.tension_switch().describe() + " at x = " + std::to_string(x));
        }
      }
}

TEST(FiberSwitch, ObjectiveAndFrameCovariant) {
  const GOH goh(kMu, kK1, kK2, FiberDispersion{0.2, 0.05}, tension(kE, kSmooth, 0.5));
  check_objectivity(goh, 71);
  check_frame_covariance(goh, 72);
}

// A bundle along a0 = b0 = e_x compressed uniaxially and isochorically,
// F = diag(l, l^-1/2, l^-1/2), l from 0.98 to 0.8: the fibre stress (GOH's
// minus its neo-Hookean matrix's) is zero with the switch and not without.
TEST(FiberSwitch, ACompressedBundleBearsNoFibreStress) {
  const FiberPair f{Vec3::UnitX(), Vec3::UnitX(), Vec3::UnitZ()};
  const GOH matrix(kMu, 0.0, kK2, 0.0);
  for (double kappa : {0.0, 0.226}) {
    const GOH plain(kMu, kK1, kK2, kappa);
    for (double l = 0.98; l >= 0.8 - 1e-12; l -= 0.02) {
      const Mat3 F = Vec3(l, 1 / std::sqrt(l), 1 / std::sqrt(l)).asDiagonal();
      const Mat3 C = F.transpose() * F;
      const Mat3 S_matrix = Probe{matrix, &f}.S(C);
      EXPECT_GT((Probe{plain, &f}.S(C) - S_matrix).norm(), 1e-3 * kMu) << "the paper's fibres bear compression";
      for (const auto criterion : {kI4, kE})
        for (const auto form : {kSharp, kSmooth}) {
          const GOH switched(kMu, kK1, kK2, FiberDispersion{kappa, kappa}, tension(criterion, form, 0.01));
          EXPECT_TRUE(near_rel(Probe{switched, &f}.S(C), S_matrix, 1e-15))
              << switched.tension_switch().describe() << " kappa " << kappa << " l " << l;
        }
    }
  }
  // Stretched, the switch changes nothing.
  const Mat3 F = Vec3(1.1, 1 / std::sqrt(1.1), 1 / std::sqrt(1.1)).asDiagonal();
  const GOH plain(kMu, kK1, kK2, 0.226), switched(kMu, kK1, kK2, FiberDispersion{0.226, 0.226}, tension(kE, kSmooth));
  const Mat3 C = F.transpose() * F;
  const Probe p_plain{plain, &f}, p_switched{switched, &f};
  EXPECT_EQ(p_plain.S(C), p_switched.S(C));
}

// Holzapfel and Ogden's I4 criterion with a dispersed family: at I4 = 1 the
// energy's argument E = kappa (I1 - 3) is not zero, so the sharp switch makes
// the energy jump (docs/material.md); the E criterion's does not.
TEST(FiberSwitch, TheSharpI4SwitchOfADispersedFamilyJumpsTheEnergy) {
  const FiberPair f{Vec3::UnitX(), Vec3::UnitX(), Vec3::UnitZ()};
  auto energy_at = [&](const GOH& g, double I4) {
    // Stretch x to I4 and shear the y-z plane so that I1 > 3.
    Mat3 F = Mat3::Identity();
    F(0, 0) = std::sqrt(I4), F(1, 2) = 0.3;
    return Probe{g, &f}.G(F.transpose() * F);
  };
  const GOH on_I4(kMu, kK1, kK2, FiberDispersion{0.226, 0.226}, tension(kI4, kSharp));
  const GOH on_E(kMu, kK1, kK2, FiberDispersion{0.226, 0.226}, tension(kE, kSharp));
  EXPECT_GT(energy_at(on_I4, 1 + 1e-9) - energy_at(on_I4, 1 - 1e-9), 1e-3 * kK1 * 1e-3);
  EXPECT_NEAR(energy_at(on_E, 1 + 1e-9), energy_at(on_E, 1 - 1e-9), 1e-6 * kMu);
}

}  // namespace
