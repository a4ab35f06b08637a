// Shared machinery of the material tests: random deformations and central
// finite differences with respect to a symmetric C.
#pragma once
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <functional>
#include <random>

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

}  // namespace tunica::material::testing
