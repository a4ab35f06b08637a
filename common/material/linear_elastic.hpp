// Small-strain isotropic linear elasticity, for the stress-based local-basis
// baseline (a static inflation whose principal stress directions give e_c,
// e_a, e_r; paper Sec. 3.1, after Alastrue 2010):
//   sigma = lambda tr(eps) I + 2 mu eps,  eps = sym(grad u),
// with (grad u)_ij = du_i/dx_j. Tests: tests/material/test_simple_laws.cpp.
#pragma once
#include "material/tensor.hpp"

namespace tunica::material {

class LinearElastic {
 public:
  /// Lame parameters (dyn/cm^2).
  LinearElastic(double lambda, double mu) : lambda_(lambda), mu_(mu) {}
  /// From Young's modulus E and Poisson's ratio nu (< 1/2):
  /// lambda = E nu / ((1 + nu)(1 - 2 nu)), mu = E / (2 (1 + nu)).
  static LinearElastic from_young_poisson(double E, double nu);

  Mat3 stress(const Mat3& grad_u) const;
  /// dsigma_ij / d(grad u)_kl = lambda d_ij d_kl + mu (d_ik d_jl + d_il d_jk).
  Mat9 tangent() const;
  /// Element stiffness block K_ij = int grad N_A . sigma(N_B e_j) . e_i per unit
  /// volume: lambda gA_i gB_j + mu (gA . gB d_ij + gA_j gB_i).
  Mat3 stiffness_block(const Vec3& grad_NA, const Vec3& grad_NB) const;

  double lambda() const { return lambda_; }
  double mu() const { return mu_; }

 private:
  double lambda_, mu_;
};

}  // namespace tunica::material
