// The solid element and face kernels (common/fem/solid_kernel.hpp,
// face_kernels.hpp): the tangent against central finite differences of the
// residual along the Newton unknown ydot_{n+1}, through the stage relations
// (ydot_{n+am} += alpha_m e, y_{n+af} += delta e, u_{n+af} += delta_u e);
// a rigid motion at rest has zero residual; the element volume integrals;
// the output quantities at a homogeneous deformation.
#include <gtest/gtest.h>

#include <memory>
#include <random>

#include "fem/face_kernels.hpp"
#include "fem/quadrature.hpp"
#include "fem/solid_kernel.hpp"
#include "material/goh.hpp"
#include "material/neo_hookean.hpp"

namespace tunica::fem {
namespace {

using material::MixedSolid;

std::unique_ptr<MixedSolid> neo_hookean(bool incompressible) {
  std::unique_ptr<material::VolumetricModel> vol;
  if (incompressible)
    vol = std::make_unique<material::IncompressibleVolumetric>(1.2);
  else
    vol = std::make_unique<material::SimoTaylorVolumetric>(1.2, 5e6);
  return std::make_unique<MixedSolid>(std::make_unique<material::NeoHookean>(4e5), std::move(vol));
}

std::unique_ptr<MixedSolid> goh(bool incompressible) {
  std::unique_ptr<material::VolumetricModel> vol;
  if (incompressible)
    vol = std::make_unique<material::IncompressibleVolumetric>(1.0);
  else
    vol = std::make_unique<material::SimoTaylorVolumetric>(1.0, 6.762e5);
  return std::make_unique<MixedSolid>(std::make_unique<material::GOH>(4.14e4, 2.0188e6, 20, 0.226),
                                      std::move(vol));
}

// A generic tetrahedron of size ~0.05 cm with a random stage state.
struct RandomElement {
  ElementState s;
  std::array<material::FiberPair, kWallQuadraturePoints> fibers;
  explicit RandomElement(unsigned seed, double strain = 0.15) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(-1, 1);
    s.X << 0, 1, 0.1, 0.2,  //
        0, 0.1, 1.1, 0.1,   //
        0, 0.2, 0.1, 0.9;
    s.X *= 0.05;
    for (int a = 0; a < 4; ++a)
      for (int i = 0; i < 3; ++i) {
        s.u(i, a) = strain * 0.05 * u(rng);
        s.v(i, a) = 0.3 * u(rng);
        s.vdot(i, a) = 20 * u(rng);
      }
    for (int a = 0; a < 4; ++a) {
      s.p[a] = 2e4 * (1 + u(rng));
      s.pdot[a] = 1e5 * u(rng);
    }
    for (auto& f : fibers) {
      f.a0 = Vec3(u(rng), u(rng), u(rng)).normalized();
      f.b0 = Vec3(u(rng), u(rng), u(rng)).normalized();
    }
    s.fibers = fibers.data();
  }
};

// The three stage fields the Newton unknown k (node k/4, component k%4)
// moves: its rate (vdot or pdot), its value (v or p), the displacement.
enum class Field { kRate, kValue, kDisplacement };

ElementState perturbed(ElementState s, int k, Field f, double eps) {
  const int a = k / 4, comp = k % 4;
  if (f == Field::kDisplacement) {
    if (comp < 3) s.u(comp, a) += eps;
  } else if (comp < 3) {
    (f == Field::kRate ? s.vdot : s.v)(comp, a) += eps;
  } else {
    (f == Field::kRate ? s.pdot : s.p)[a] += eps;
  }
  return s;
}

// Finite-difference tangent of the volume kernel, K = alpha_m dR/d(rate) +
// delta dR/d(value) + delta_u dR/du, each derivative central with a step
// suited to its field.
ElementMatrix fd_tangent(const VolumeKernel& kernel, const ElementState& s, const StageCoefficients& c) {
  ElementMatrix K = ElementMatrix::Zero();
  for (int k = 0; k < 16; ++k) {
    const bool p = k % 4 == 3;
    const std::array<std::pair<Field, double>, 3> parts = {
        {{Field::kRate, c.alpha_m}, {Field::kValue, c.delta}, {Field::kDisplacement, c.delta_u}}};
    for (const auto& [field, weight] : parts) {
      // Steps: rates 1e-2 cm/s^2 or 1 dyn/cm^2/s, values 1e-4 cm/s or 1 dyn/cm^2, u 1e-8 cm.
      const double eps = field == Field::kRate ? (p ? 1.0 : 1e-2)
                         : field == Field::kValue ? (p ? 1.0 : 1e-4) : 1e-8;
      ElementVector Rp, Rm;
      EXPECT_TRUE(kernel.evaluate(perturbed(s, k, field, eps), c, Rp, nullptr));
      EXPECT_TRUE(kernel.evaluate(perturbed(s, k, field, -eps), c, Rm, nullptr));
      K.col(k) += weight * (Rp - Rm) / (2 * eps);
    }
  }
  return K;
}

// Compares blockwise, relative to the largest entry of each (v, p) block pair.
void expect_tangent_matches(const ElementMatrix& K, const ElementMatrix& K_fd, double tol) {
  for (int rb = 0; rb < 2; ++rb)
    for (int cb = 0; cb < 2; ++cb) {
      double scale = 0, err = 0;
      for (int r = 0; r < 16; ++r)
        for (int col = 0; col < 16; ++col) {
          if ((r % 4 == 3) != (rb == 1) || (col % 4 == 3) != (cb == 1)) continue;
          scale = std::max(scale, std::abs(K_fd(r, col)));
          err = std::max(err, std::abs(K(r, col) - K_fd(r, col)));
        }
      EXPECT_LE(err, tol * scale) << "block " << (rb ? "p" : "v") << (cb ? "p" : "v") << ": scale " << scale;
    }
}

struct KernelCase {
  const char* name;
  bool goh, incompressible, inertia;
};

void PrintTo(const KernelCase& k, std::ostream* os) { *os << k.name; }

class fem_solid_kernel : public ::testing::TestWithParam<KernelCase> {};

TEST_P(fem_solid_kernel, tangent_matches_finite_differences) {
  const KernelCase& kc = GetParam();
  const auto solid = kc.goh ? goh(kc.incompressible) : neo_hookean(kc.incompressible);
  const SolidKernel kernel(*solid);
  // dt 1e-5: inertia dominates, 1e-1: stiffness dominates.
  for (unsigned seed : {1u, 2u, 3u})
  for (double dt : {1e-5, 1e-3, 1e-1}) {
    RandomElement e(seed);
    StageCoefficients c{5.0 / 6.0, 2.0 / 3.0 * 2.0 / 3.0 * dt, 0, kc.inertia};
    c.delta_u = c.delta * c.delta / c.alpha_m;
    ElementVector R;
    ElementMatrix K;
    ASSERT_TRUE(kernel.evaluate(e.s, c, R, &K));
    // Residual-only evaluation is the same residual.
    ElementVector R2;
    ASSERT_TRUE(kernel.evaluate(e.s, c, R2, nullptr));
    EXPECT_EQ((R - R2).norm(), 0.0);
    expect_tangent_matches(K, fd_tangent(kernel, e.s, c), 2e-6);
  }
}

// The largest |K_ij - K_ji| over the velocity rows' block, relative to its largest entry.
double velocity_block_asymmetry(const ElementMatrix& K) {
  double scale = 0, asym = 0;
  for (int r = 0; r < 16; ++r)
    for (int col = 0; col < 16; ++col)
      if (r % 4 != 3 && col % 4 != 3) {
        scale = std::max(scale, std::abs(K(r, col)));
        asym = std::max(asym, std::abs(K(r, col) - K(col, r)));
      }
  return asym / scale;
}

// The velocity rows' block of the tangent is symmetric, which the block
// preconditioner's Cholesky factor of the wall's rows relies on (docs/solver.md
// "Block preconditioner"): the hyperelastic stress, the pressure's geometric
// term and the mass are second derivatives. Not quite so: the inertia's
// dJ/du term rho vdot N_A g_B^T, 1e-6 of the block at most here (an
// acceleration of 20 cm/s^2; a perturbation of the preconditioner, no more);
// and not at all with a prestress: J sigma0 F^-T has no potential, so the
// FSI scene factors a prestressed wall by LU.
TEST_P(fem_solid_kernel, velocity_block_is_symmetric_without_prestress) {
  const KernelCase& kc = GetParam();
  const auto solid = kc.goh ? goh(kc.incompressible) : neo_hookean(kc.incompressible);
  const SolidKernel kernel(*solid);
  std::array<Mat3, kWallQuadraturePoints> sigma0;
  for (size_t q = 0; q < sigma0.size(); ++q) sigma0[q] = 1e5 * Mat3::Identity() + 3e4 * double(q + 1) * Mat3::Ones();
  for (double dt : {1e-5, 1e-1}) {
    RandomElement e(7, 0.3);
    StageCoefficients c{5.0 / 6.0, 2.0 / 3.0 * 2.0 / 3.0 * dt, 0, kc.inertia};
    c.delta_u = c.delta * c.delta / c.alpha_m;
    ElementVector R;
    ElementMatrix K;
    ASSERT_TRUE(kernel.evaluate(e.s, c, R, &K));
    EXPECT_LT(velocity_block_asymmetry(K), 1e-6) << "dt " << dt;
    e.s.vdot.setZero();
    ASSERT_TRUE(kernel.evaluate(e.s, c, R, &K));
    EXPECT_LT(velocity_block_asymmetry(K), 1e-13) << "dt " << dt << ", at rest";
    e.s.prestress = sigma0.data();
    ASSERT_TRUE(kernel.evaluate(e.s, c, R, &K));
    EXPECT_GT(velocity_block_asymmetry(K), 1e-8) << "dt " << dt << ", prestressed";  // far above rounding
  }
}

INSTANTIATE_TEST_SUITE_P(cases, fem_solid_kernel,
                         ::testing::Values(KernelCase{"nh_compressible_dynamic", false, false, true},
                                           KernelCase{"nh_incompressible_dynamic", false, true, true},
                                           KernelCase{"nh_incompressible_quasistatic", false, true, false},
                                           KernelCase{"nh_compressible_quasistatic", false, false, false},
                                           KernelCase{"goh_compressible_dynamic", true, false, true},
                                           KernelCase{"goh_incompressible_quasistatic", true, true, false}),
                         [](const auto& info) { return std::string(info.param.name); });

// The prestress term J sigma0 F^-T (paper Sec. 2.4) and its linearization:
// random symmetric sigma0 per quadrature point, both materials, all regimes.
TEST(fem_solid_kernel_prestress, tangent_matches_finite_differences) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1, 1);
  std::array<Mat3, kWallQuadraturePoints> sigma0;
  for (Mat3& s0 : sigma0) {
    const Mat3 A = Mat3::NullaryExpr([&] { return u(rng); });
    s0 = 2e5 * (A + A.transpose());
  }
  for (bool goh_wall : {false, true})
    for (bool inertia : {true, false}) {
      const auto solid = goh_wall ? goh(false) : neo_hookean(false);
      const SolidKernel kernel(*solid);
      for (double dt : {1e-5, 1e-1}) {
        RandomElement e(4);
        e.s.prestress = sigma0.data();
        StageCoefficients c{5.0 / 6.0, 2.0 / 3.0 * 2.0 / 3.0 * dt, 0, inertia};
        c.delta_u = c.delta * c.delta / c.alpha_m;
        ElementVector R;
        ElementMatrix K;
        ASSERT_TRUE(kernel.evaluate(e.s, c, R, &K));
        expect_tangent_matches(K, fd_tangent(kernel, e.s, c), 2e-6);
      }
    }
}

// A hydrostatic prestress -P I acts as P added to the pressure in the
// momentum rows (J sigma0 g_A = -J P g_A), and the output stress carries
// sigma0 as the paper's sigma = sigma_d - p I + sigma0.
TEST(fem_solid_kernel_prestress, hydrostatic_prestress_is_a_pressure) {
  const auto solid = goh(false);
  const SolidKernel kernel(*solid);
  const double P = 3.7e4;
  std::array<Mat3, kWallQuadraturePoints> sigma0;
  sigma0.fill(-P * Mat3::Identity());
  RandomElement with(9), shifted(9);
  with.s.prestress = sigma0.data();
  shifted.s.p.array() += P;
  const StageCoefficients c{1, 1e-3, 1e-6, false};
  ElementVector R1, R2;
  ASSERT_TRUE(kernel.evaluate(with.s, c, R1, nullptr));
  ASSERT_TRUE(kernel.evaluate(shifted.s, c, R2, nullptr));
  for (int A = 0; A < 4; ++A)
    EXPECT_LE((R1.segment<3>(4 * A) - R2.segment<3>(4 * A)).norm(), 1e-12 * R2.norm()) << "node " << A;
  const ElementOutput a = kernel.output(with.s), b = kernel.output(shifted.s);
  EXPECT_LE((a.cauchy_stress - b.cauchy_stress).norm(), 1e-9 * b.cauchy_stress.norm());
}

// quadrature_stress (what Algorithm 3 adds to sigma0): sigma_d - p I at each
// point, at a homogeneous stretch of incompressible neo-Hookean mu dev(b) - p(x_q) I.
TEST(fem_solid_kernel_prestress, quadrature_stress_at_a_homogeneous_stretch) {
  const auto solid = neo_hookean(true);
  const SolidKernel kernel(*solid);
  RandomElement e(3);
  const double l = 1.15, mu = 4e5;
  const Mat3 F = Vec3(l, 1 / std::sqrt(l), 1 / std::sqrt(l)).asDiagonal();
  for (int a = 0; a < 4; ++a) e.s.u.col(a) = (F - Mat3::Identity()) * e.s.X.col(a);
  std::array<Mat3, kWallQuadraturePoints> sigma;
  kernel.quadrature_stress(e.s, sigma.data());
  const Mat3 b = F * F.transpose();
  const TetQuadrature& quad = wall_quadrature();
  for (int q = 0; q < quad.n_points; ++q) {
    const Mat3 expected = mu * (b - b.trace() / 3 * Mat3::Identity()) - quad.shape[size_t(q)].dot(e.s.p) * Mat3::Identity();
    EXPECT_LE((sigma[size_t(q)] - expected).norm(), 1e-9 * expected.norm()) << "point " << q;
  }
}

// A rotated, translated element at rest with zero pressure: no stress, no
// residual (frame indifference of the stress terms).
TEST(fem_solid_kernel_basic, rigid_motion_at_rest_has_zero_residual) {
  const auto solid = goh(false);
  const SolidKernel kernel(*solid);
  RandomElement e(7);
  const Mat3 Q = Eigen::AngleAxisd(0.7, Vec3(1, 2, 3).normalized()).toRotationMatrix();
  for (int a = 0; a < 4; ++a) e.s.u.col(a) = Q * e.s.X.col(a) - e.s.X.col(a) + Vec3(0.1, -0.2, 0.3);
  e.s.v.setZero();
  e.s.vdot.setZero();
  e.s.p.setZero();
  e.s.pdot.setZero();
  ElementVector R;
  ASSERT_TRUE(kernel.evaluate(e.s, {1, 1, 1, true}, R, nullptr));
  EXPECT_LE(R.norm(), 1e-9);
}

// Homogeneous uniaxial stretch l, incompressible NH at pressure p: the
// stress terms sum to zero over the nodes (equilibrium of an element), and
// the output stress is sigma = mu dev(b) - p I.
TEST(fem_solid_kernel_basic, homogeneous_stretch_output) {
  const auto solid = neo_hookean(true);
  const SolidKernel kernel(*solid);
  RandomElement e(3);
  const double l = 1.2, mu = 4e5, p = 3e4;
  const Mat3 F = Vec3(l, 1 / std::sqrt(l), 1 / std::sqrt(l)).asDiagonal();
  for (int a = 0; a < 4; ++a) e.s.u.col(a) = (F - Mat3::Identity()) * e.s.X.col(a);
  e.s.p.setConstant(p);
  const ElementOutput out = kernel.output(e.s);
  const Mat3 b = F * F.transpose();
  const Mat3 sigma = mu * (b - b.trace() / 3 * Mat3::Identity()) - p * Mat3::Identity();
  EXPECT_LE((out.cauchy_stress - sigma).norm(), 1e-9 * sigma.norm());
  EXPECT_NEAR(out.J, 1.0, 1e-12);
  EXPECT_NEAR(out.max_principal_strain, 0.5 * (l * l - 1), 1e-12);
  const double s11 = sigma(0, 0) - sigma(1, 1);  // uniaxial: von Mises = |s11 - s22|
  EXPECT_NEAR(out.von_mises, std::abs(s11), 1e-9 * std::abs(s11));
  ElementVector R;
  ASSERT_TRUE(kernel.evaluate(e.s, {1, 1, 1, false}, R, nullptr));
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(R[i] + R[4 + i] + R[8 + i] + R[12 + i], 0.0, 1e-9 * mu * 0.05 * 0.05);
}

// GOH invariants in the output: I_f = kappa I1 + (1 - 3 kappa) I4 - 1 with the
// element's fibre per point, averaged with the quadrature weights.
TEST(fem_solid_kernel_basic, fiber_invariant_output) {
  const auto solid = goh(true);
  const SolidKernel kernel(*solid);
  RandomElement e(5);
  const Mat3 F = Vec3(1.1, 1.0, 1 / 1.1).asDiagonal();
  for (int a = 0; a < 4; ++a) e.s.u.col(a) = (F - Mat3::Identity()) * e.s.X.col(a);
  const Mat3 C = F.transpose() * F;
  const TetQuadrature& quad = wall_quadrature();
  double expected[2] = {0, 0};
  for (int q = 0; q < quad.n_points; ++q) {
    const double w = 6 * quad.weight[size_t(q)];  // sums to 1
    expected[0] += w * (0.226 * C.trace() + (1 - 3 * 0.226) * e.fibers[size_t(q)].a0.dot(C * e.fibers[size_t(q)].a0) - 1);
    expected[1] += w * (0.226 * C.trace() + (1 - 3 * 0.226) * e.fibers[size_t(q)].b0.dot(C * e.fibers[size_t(q)].b0) - 1);
  }
  const ElementOutput out = kernel.output(e.s);
  EXPECT_NEAR(out.fiber_invariant[0], expected[0], 1e-12);
  EXPECT_NEAR(out.fiber_invariant[1], expected[1], 1e-12);
}

// The displacement columns of a face kernel's tangent against central
// differences of its residual (u moved by delta_u eps); pressure columns zero.
void expect_face_tangent(const FaceKernel& load, const FaceState& s, const StageCoefficients& c, const FaceMatrix& K) {
  for (int k = 0; k < 12; ++k) {
    if (k % 4 == 3) {
      EXPECT_EQ(K.col(k).norm(), 0.0);
      continue;
    }
    const double eps = 1e-2;
    FaceState sp = s, sm = s;
    sp.u(k % 4, k / 4) += c.delta_u * eps;
    sm.u(k % 4, k / 4) -= c.delta_u * eps;
    FaceVector Rp = FaceVector::Zero(), Rm = FaceVector::Zero();
    load.evaluate(sp, c, Rp, nullptr);
    load.evaluate(sm, c, Rm, nullptr);
    EXPECT_LE((K.col(k) - (Rp - Rm) / (2 * eps)).norm(), 1e-7 * K.norm()) << "column " << k;
  }
}

// Face kernels: tangent by central differences; the pressure's total force
// P a on a flat face, the Robin force k u A for a uniform u.
TEST(fem_face_kernels, follower_pressure) {
  FollowerPressure load(1.6e4, ramp(0.1, true));
  FaceState s;
  s.X << 0, 0.1, 0.02, 0, 0.01, 0.09, 0.01, 0.02, 0.03;
  s.u << 0.003, -0.002, 0.001, 0.002, 0.004, -0.001, -0.003, 0.001, 0.002;
  s.v.setZero();
  s.time = 0.05;
  EXPECT_NEAR(load.pressure(0.05), 0.8e4, 1e-9);
  EXPECT_NEAR(load.pressure(0.2), 1.6e4, 1e-12);
  StageCoefficients c{1.5, 1e-3, 1e-6 / 1.5, true};
  FaceVector R = FaceVector::Zero();
  FaceMatrix K = FaceMatrix::Zero();
  load.evaluate(s, c, R, &K);
  const Vec3 total = R.segment<3>(0) + R.segment<3>(4) + R.segment<3>(8);
  EXPECT_LE((total - load.pressure(0.05) * tri_area_normal(s.X + s.u)).norm(), 1e-9 * total.norm());
  expect_face_tangent(load, s, c, K);
}

// A pressure given per node (linear on the face): the nodal forces against
// int N_A P da n by the edge-midpoint rule (exact for the quadratic N_A P),
// the tangent by central differences, and equal nodal values as the uniform load.
TEST(fem_face_kernels, follower_pressure_per_node) {
  std::vector<double> nodal(10, 0.0);
  nodal[4] = 1.0e4, nodal[7] = 2.5e4, nodal[2] = 0.5e4;
  FollowerPressure load(nodal, ramp(0.0, false));
  FaceState s;
  s.X << 0, 0.1, 0.02, 0, 0.01, 0.09, 0.01, 0.02, 0.03;
  s.u << 0.003, -0.002, 0.001, 0.002, 0.004, -0.001, -0.003, 0.001, 0.002;
  s.v.setZero();
  s.nodes = {4, 7, 2};
  StageCoefficients c{1.5, 1e-3, 1e-6 / 1.5, true};
  FaceVector R = FaceVector::Zero();
  FaceMatrix K = FaceMatrix::Zero();
  load.evaluate(s, c, R, &K);
  const TriNodes x = s.X + s.u;
  const Vec3 a = tri_area_normal(x);
  const double P[3] = {1.0e4, 2.5e4, 0.5e4};
  for (int A = 0; A < 3; ++A) {
    double integral = 0;  // int N_A P da / area: midpoints of the edges, weights 1/3
    for (int m = 0; m < 3; ++m) {
      const int i = m, j = (m + 1) % 3;
      const double NA = (A == i || A == j) ? 0.5 : 0.0;
      integral += NA * 0.5 * (P[i] + P[j]) / 3;
    }
    EXPECT_LE((R.segment<3>(4 * A) - integral * a).norm(), 1e-12 * R.norm()) << "node " << A;
  }
  expect_face_tangent(load, s, c, K);
  std::vector<double> same(10, 1.6e4);
  FaceVector Ru = FaceVector::Zero(), Rn = FaceVector::Zero();
  FollowerPressure(1.6e4, ramp(0.0, false)).evaluate(s, c, Ru, nullptr);
  FollowerPressure(same, ramp(0.0, false)).evaluate(s, c, Rn, nullptr);
  EXPECT_LE((Ru - Rn).norm(), 1e-14 * Ru.norm());
}

// On a fluid face (an outlet) the nodes follow the mesh motion, not the
// unknowns: the same traction, no geometric tangent.
TEST(fem_face_kernels, follower_pressure_on_a_fluid_face_has_no_geometric_tangent) {
  FollowerPressure solid(1.6e4, ramp(0.1, true)), fluid(1.6e4, ramp(0.1, true), false);
  FaceState s;
  s.X << 0, 0.1, 0.02, 0, 0.01, 0.09, 0.01, 0.02, 0.03;
  s.u << 0.003, -0.002, 0.001, 0.002, 0.004, -0.001, -0.003, 0.001, 0.002;
  s.v.setZero();
  s.time = 0.05;
  StageCoefficients c{1.5, 1e-3, 1e-6 / 1.5, true};
  FaceVector Rs = FaceVector::Zero(), Rf = FaceVector::Zero();
  FaceMatrix Ks = FaceMatrix::Zero(), Kf = FaceMatrix::Zero();
  solid.evaluate(s, c, Rs, &Ks);
  fluid.evaluate(s, c, Rf, &Kf);
  EXPECT_EQ((Rs - Rf).norm(), 0.0);
  EXPECT_GT(Ks.norm(), 0.0);
  EXPECT_EQ(Kf.norm(), 0.0);
}

TEST(fem_face_kernels, robin_support) {
  RobinSupport robin(2e5, 30);
  FaceState s;
  s.X << 0, 0.1, 0, 0, 0, 0.1, 0, 0, 0;  // right triangle, area 0.005, in the x-y plane
  s.u.setZero();
  s.v.setZero();
  for (int a = 0; a < 3; ++a) s.u.col(a) = Vec3(1e-3, 0, -2e-3), s.v.col(a) = Vec3(0, 0.1, 0);
  StageCoefficients c{1.0, 1e-3, 1e-6, true};
  FaceVector R = FaceVector::Zero();
  FaceMatrix K = FaceMatrix::Zero();
  robin.evaluate(s, c, R, &K);
  const Vec3 total = R.segment<3>(0) + R.segment<3>(4) + R.segment<3>(8);
  EXPECT_LE((total - 0.005 * (2e5 * s.u.col(0) + 30 * s.v.col(0))).norm(), 1e-12);
  for (int k = 0; k < 12; ++k) {
    if (k % 4 == 3) continue;
    const double eps = 1.0;
    FaceState sp = s, sm = s;
    sp.u(k % 4, k / 4) += c.delta_u * eps, sp.v(k % 4, k / 4) += c.delta * eps;
    sm.u(k % 4, k / 4) -= c.delta_u * eps, sm.v(k % 4, k / 4) -= c.delta * eps;
    FaceVector Rp = FaceVector::Zero(), Rm = FaceVector::Zero();
    robin.evaluate(sp, c, Rp, nullptr);
    robin.evaluate(sm, c, Rm, nullptr);
    EXPECT_LE((K.col(k) - (Rp - Rm) / (2 * eps)).norm(), 1e-10 * K.norm()) << "column " << k;
  }
}

}  // namespace
}  // namespace tunica::fem
