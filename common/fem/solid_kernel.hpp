// The solid element of the unified continuum (formulation.md 2.3 and 4; paper
// Sec. 2.3): mixed u-v-p VMS on the reference configuration (total
// Lagrangian), P1 tetrahedra, the shared wall quadrature.
//
// With F = I + grad_X u, J = det F, g_A = F^-T grad_X N_A (the spatial
// gradient of N_A), S the PK2 stress of G_d and (rho, beta) of G_v(p):
//
//   R_A^v = int_X { N_A rho J vdot + grad_X N_A . (F S) - J p g_A + J sigma0 g_A }
//   (inertia: dynamic only; sigma0 the prestress, paper Sec. 2.4: the
//   Cauchy stress is sigma_d - p I + sigma0, its PK1 part J sigma0 F^-T)
//   R_A^p = int_X { N_A J (beta pdot + div_x v) + stab_A }
//
// and the traction faces add their terms (face_kernels.hpp). The pressure
// stabilization stab_A has two forms:
// - dynamic (PERIGEE's VMS, formulation.md 2.3): the fine-scale velocity
//   v' = -tau_M R_M, R_M = J (rho vdot + grad_x p), enters the mass balance:
//   stab_A = tau_M g_A . R_M, tau_M = c_m (h_e/c) (J/rho0), c the wave speed
//   (MixedSolid::wave_speed), h_e the reference circumdiameter.
// - quasi-static (no inertia, time a load parameter): the fine scales of
//   elastostatics are displacements, u' = -tau_u R_M with tau_u = c_u h_e^2/mu,
//   and the mass balance sees their rate: stab_A = tau_u J g_A . grad_x pdot.
//   Unlike tau_M R_M, this does not depend on the (arbitrary) pseudo-time
//   scale: integrated over the load history it is the Brezzi-Pitkaranta term.
// tau_C (grad-div) is zero, as in PERIGEE (formulation.md 10.3). No body force.
//
// The tangent is consistent (section 4) and includes what PERIGEE omits there:
// dJ/du and drho/dp in the inertia term, the J-dependence of tau_M and the
// prestress term's linearization. Since F is constant on a P1 element,
// the isochoric terms need only the element integrals of S and CC, so
// neo-Hookean is evaluated once per element and GOH once per quadrature point
// (its fibres differ between points). Checked against finite differences of
// the residual in tests/fem/test_solid_kernel.cpp.
#pragma once
#include "fem/element_kernel.hpp"
#include <vector>

#include "material/mixed_solid.hpp"

namespace tunica::fem {

struct SolidStabilization {
  double c_m = 1e-2;  ///< dynamic: tau_M = c_m (h_e/c) J/rho0 (PERIGEE's incompressible constant)
  double c_u = 1e-2;  ///< quasi-static: tau_u = c_u h_e^2/mu
};

class SolidKernel : public VolumeKernel {
 public:
  /// `solid` is lent: it must outlive the kernel.
  SolidKernel(const material::MixedSolid& solid, SolidStabilization stabilization = {});
  /// A layered wall (mesh/tissue_layers.hpp): the law of each tissue layer,
  /// lumen first, picked by ElementState::layer (lent, as above).
  SolidKernel(std::vector<const material::MixedSolid*> layers, SolidStabilization stabilization = {});
  bool evaluate(const ElementState& s, const StageCoefficients& c, ElementVector& R,
                ElementMatrix* K) const override;
  ElementOutput output(const ElementState& s) const override;
  /// sigma_d(u) - p I at each wall quadrature point (sigma0 left out): the
  /// increment of the prestress in Algorithm 3 (tunica-prestress).
  void quadrature_stress(const ElementState& s, Mat3* sigma) const;
  bool uses_fibers() const override;

 private:
  /// The element's law: its layer's (std::out_of_range for a layer the
  /// kernel was not given), the one law otherwise.
  const material::MixedSolid& solid(const ElementState& s) const;
  std::vector<const material::MixedSolid*> solids_;
  SolidStabilization stab_;
};

}  // namespace tunica::fem
