// Shared machinery of the material tests: random deformations and central
// finite differences with respect to a symmetric C.
#pragma once
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <functional>
#include <random>

#include "material/isochoric.hpp"
#include "material/tensor.hpp"

namespace tunica::material::testing {

/// F = I + amplitude * U(-1, 1) per entry, redrawn until det F > 0.3.
inline Mat3 random_F(std::mt19937& rng, double amplitude = 0.25) {
  std::uniform_real_distribution<double> u(-1, 1);
  for (;;) {
    Mat3 F = Mat3::Identity();
    for (int i = 0; i < 9; ++i) F.data()[i] += amplitude * u(rng);
    if (F.determinant() > 0.3) return F;
  }
}

inline Mat3 random_rotation(std::mt19937& rng) {
  std::normal_distribution<double> n;
  Eigen::Quaterniond q(n(rng), n(rng), n(rng), n(rng));
  return q.normalized().toRotationMatrix();
}

inline Vec3 random_unit(std::mt19937& rng) {
  std::normal_distribution<double> n;
  return Vec3(n(rng), n(rng), n(rng)).normalized();
}

/// E_IJ = (e_I e_J^T + e_J e_I^T)/2: moving C along it keeps C symmetric, and
/// dG/dh = dG/dC_IJ of the symmetric derivative.
inline Mat3 sym_direction(int I, int J) {
  Mat3 E = Mat3::Zero();
  E(I, J) += 0.5;
  E(J, I) += 0.5;
  return E;
}

/// S_IJ = 2 dG/dC_IJ by central differences of step h.
inline Mat3 fd_stress(const std::function<double(const Mat3&)>& G, const Mat3& C, double h) {
  Mat3 S;
  for (int I = 0; I < 3; ++I)
    for (int J = 0; J < 3; ++J) {
      const Mat3 E = sym_direction(I, J);
      S(I, J) = 2 * (G(C + h * E) - G(C - h * E)) / (2 * h);
    }
  return S;
}

/// CC_IJKL = 2 dS_IJ/dC_KL by central differences of step h.
inline Mat9 fd_tangent(const std::function<Mat3(const Mat3&)>& S, const Mat3& C, double h) {
  Mat9 CC;
  for (int K = 0; K < 3; ++K)
    for (int L = 0; L < 3; ++L) {
      const Mat3 E = sym_direction(K, L);
      const Mat3 dS = 2 * (S(C + h * E) - S(C - h * E)) / (2 * h);
      CC.col(idx(K, L)) = vec9(dS);
    }
  return CC;
}

/// max |got - want| <= rel * max |want| (entry-wise, relative to the largest).
template <class A, class B>
::testing::AssertionResult near_rel(const A& got, const B& want, double rel) {
  const double err = (got - want).cwiseAbs().maxCoeff();
  const double scale = want.cwiseAbs().maxCoeff();
  if (err <= rel * scale) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "max error " << err << " > " << rel << " * " << scale
                                       << "\n got:\n" << got << "\n want:\n" << want;
}

/// Both minor symmetries and the major symmetry of a Mat9 tangent.
inline ::testing::AssertionResult has_tangent_symmetries(const Mat9& CC, double rel) {
  const double tol = rel * CC.cwiseAbs().maxCoeff();
  for (int I = 0; I < 3; ++I)
    for (int J = 0; J < 3; ++J)
      for (int K = 0; K < 3; ++K)
        for (int L = 0; L < 3; ++L) {
          const double c = CC(idx(I, J), idx(K, L));
          if (std::abs(c - CC(idx(J, I), idx(K, L))) > tol ||
              std::abs(c - CC(idx(I, J), idx(L, K))) > tol ||
              std::abs(c - CC(idx(K, L), idx(I, J))) > tol)
            return ::testing::AssertionFailure() << "asymmetric at " << I << J << K << L;
        }
  return ::testing::AssertionSuccess();
}

/// Two random fibre directions and a random wall normal.
inline FiberPair random_fibers(std::mt19937& rng) { return {random_unit(rng), random_unit(rng), random_unit(rng)}; }

// Energy, stress and tangent of one model as functions of C alone.
struct Probe {
  const IsochoricModel& model;
  const FiberPair* fibers;
  double G(const Mat3& C) const {
    Mat3 S;
    return model.evaluate(C, fibers, S, nullptr);
  }
  Mat3 S(const Mat3& C) const {
    Mat3 S;
    model.evaluate(C, fibers, S, nullptr);
    return S;
  }
  Mat9 CC(const Mat3& C) const {
    Mat3 S;
    Mat9 CC;
    model.evaluate(C, fibers, S, &CC);
    return CC;
  }
};

// At 8 random F: S = 2 dG/dC (rel 1e-6), CC = 2 dS/dC (rel 1e-5), the CC
// symmetries, and S from the call with a tangent equal to the one without.
inline void check_derivatives(const IsochoricModel& model, unsigned seed, bool fibers) {
  std::mt19937 rng(seed);
  for (int trial = 0; trial < 8; ++trial) {
    const Mat3 F = random_F(rng);
    const Mat3 C = F.transpose() * F;
    const FiberPair f = random_fibers(rng);
    const Probe p{model, fibers ? &f : nullptr};
    EXPECT_TRUE(near_rel(p.S(C), fd_stress([&](const Mat3& c) { return p.G(c); }, C, 1e-5), 1e-6))
        << model.name() << " trial " << trial;
    const Mat9 CC = p.CC(C);
    EXPECT_TRUE(near_rel(CC, fd_tangent([&](const Mat3& c) { return p.S(c); }, C, 1e-5), 1e-5))
        << model.name() << " trial " << trial;
    EXPECT_TRUE(has_tangent_symmetries(CC, 1e-13)) << model.name();
    Mat3 S_with, S_without;
    Mat9 unused;
    model.evaluate(C, p.fibers, S_with, &unused);
    model.evaluate(C, p.fibers, S_without, nullptr);
    EXPECT_TRUE(near_rel(S_with, S_without, 1e-15));
    EXPECT_TRUE(near_rel(S_with, Mat3(S_with.transpose()), 1e-15));
  }
}

// Objectivity: C = F^T F does not see a rotation Q applied after F.
inline void check_objectivity(const IsochoricModel& model, unsigned seed) {
  std::mt19937 rng(seed);
  for (int trial = 0; trial < 5; ++trial) {
    const Mat3 F = random_F(rng), Q = random_rotation(rng);
    const FiberPair f = random_fibers(rng);
    const Probe p{model, &f};
    const Mat3 QF = Q * F;
    EXPECT_TRUE(near_rel(p.S(QF.transpose() * QF), p.S(F.transpose() * F), 1e-12));
  }
}

// Rotating the reference frame (C -> R C R^T, fibres -> R f) rotates S and CC
// with it and leaves G: the formulas are tensorial, no component slipped.
inline void check_frame_covariance(const IsochoricModel& model, unsigned seed) {
  std::mt19937 rng(seed);
  for (int trial = 0; trial < 5; ++trial) {
    const Mat3 F = random_F(rng), R = random_rotation(rng);
    const Mat3 C = F.transpose() * F, Cr = R * C * R.transpose();
    const FiberPair f = random_fibers(rng), fr{R * f.a0, R * f.b0, R * f.n0};
    const Probe p{model, &f}, pr{model, &fr};
    EXPECT_NEAR(pr.G(Cr), p.G(C), 1e-11 * std::abs(p.G(C)) + 1e-9);
    EXPECT_TRUE(near_rel(pr.S(Cr), Mat3(R * p.S(C) * R.transpose()), 1e-11));
    // CC_IJKL rotates as R_Ii R_Jj R_Kk R_Ll CC_ijkl = (R (x) R) CC (R (x) R)^T.
    Mat9 RR;
    for (int I = 0; I < 3; ++I)
      for (int J = 0; J < 3; ++J)
        for (int i = 0; i < 3; ++i)
          for (int j = 0; j < 3; ++j) RR(idx(I, J), idx(i, j)) = R(I, i) * R(J, j);
    EXPECT_TRUE(near_rel(pr.CC(Cr), Mat9(RR * p.CC(C) * RR.transpose()), 1e-11));
  }
}

}  // namespace tunica::material::testing
