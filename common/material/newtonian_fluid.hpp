// Incompressible Newtonian fluid (formulation.md 1 and 2.2): constant
// density rho, beta = 0, viscous Cauchy stress
//   sigma_visc = 2 mu eps(v) = mu (grad v + grad v^T),  (grad v)_ij = dv_i/dx_j,
// the full 2 mu eps(v) as PERIGEE assembles it (not its deviator: equal when
// div v = 0). The total stress is sigma_visc - p I.
// Tests: tests/material/test_simple_laws.cpp.
#pragma once
#include "material/tensor.hpp"

namespace tunica::material {

/// The paper's blood (Sec. 3.3), PERIGEE's FSI defaults: g/cm^3 and poise.
constexpr double kBloodDensity = 1.06;
constexpr double kBloodViscosity = 0.04;

class NewtonianFluid {
 public:
  /// rho (g/cm^3), mu (poise).
  NewtonianFluid(double rho, double mu) : rho_(rho), mu_(mu) {}

  double density() const { return rho_; }
  double viscosity() const { return mu_; }
  /// nu = mu / rho, as in tau_M's C_I nu^2 G:G.
  double kinematic_viscosity() const { return mu_ / rho_; }

  Mat3 viscous_stress(const Mat3& grad_v) const { return mu_ * (grad_v + grad_v.transpose()); }
  /// dsigma_ij / d(grad v)_kl = mu (d_ik d_jl + d_il d_jk).
  Mat9 tangent() const;
  /// The viscous block of K_vv for nodes A, B (formulation.md 2.2, grad w : 2 mu
  /// eps(v) with w = N_A e_i, v = N_B e_j): mu (gA . gB d_ij + gA_j gB_i).
  Mat3 viscous_block(const Vec3& grad_NA, const Vec3& grad_NB) const {
    return mu_ * sym_gradient_block(grad_NA, grad_NB);
  }

 private:
  double rho_, mu_;
};

}  // namespace tunica::material
