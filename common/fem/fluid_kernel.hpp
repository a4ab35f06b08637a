// The fluid element of the unified continuum (formulation.md 2.2 and 3.4):
// ALE-VMS for the incompressible Navier-Stokes equations on P1 tetrahedra,
// the shared 5-point volume rule. The element lives on the moving
// configuration x = X + u_{n+af} (u the mesh displacement) and convects
// with c = v - vhat (vhat the mesh velocity at n+am); a mesh at rest
// (u = vhat = 0) is the rigid-wall fluid. The tangent freezes the mesh
// (no shape derivatives, formulation.md 6): the mesh coupling is a
// block-Gauss-Seidel inside Newton.
//
// With r_M = rho (vdot + (grad_x v) c) + grad_x p (no body force; the viscous
// part of r_M vanishes for P1), r_C = div v, v' = -tau_M r_M, p' = -tau_C r_C:
//
//   R_A,i^v = int { N_A rho (vdot_i + (grad v c)_i) - dN_A/dx_i p + (grad N_A . 2 mu eps(v))_i
//                   + tau_M rho (c . grad N_A) r_M,i           (SUPG)
//                   - tau_M rho N_A ((grad v) r_M)_i           (cross term)
//                   - tau_M^2 rho (r_M . grad N_A) r_M,i       (fine-scale Reynolds stress)
//                   + tau_C dN_A/dx_i div v }                  (grad-div)
//   R_A^p   = int { N_A div v + tau_M grad N_A . r_M }         (PSPG)
//
//   tau_M = 1 / (rho sqrt(C_T/dt^2 + c.G c + C_I nu^2 G:G)),  tau_C = c_tauc / (tau_M tr G),
//
// G the element metric (tet_metric, formulation.md 2.1), evaluated per
// quadrature point. Without inertia (steady) the vdot and C_T terms drop.
// The tangent follows formulation.md 3.4's rule: every v, vdot, p is
// differentiated (inside r_M and c too), tau_M and tau_C are frozen,
//   K = alpha_m dR/dvdot_{n+am} + delta dR/d(v, p)_{n+af}.
// Checked against central differences in tests/fem/test_fluid_kernel.cpp
// (with frozen tau: FluidStabilization::freeze_tau).
#pragma once
#include "fem/element_kernel.hpp"
#include "material/newtonian_fluid.hpp"

namespace tunica::fem {

/// The constants of tau (formulation.md 2.2, PERIGEE's defaults).
struct FluidStabilization {
  double c_t = 4;      ///< C_T, the time term of tau_M
  double c_i = 36;     ///< C_I, the viscous term of tau_M
  double c_tauc = 1;   ///< tau_C scale (PERIGEE's rigid-wall -c_tauc)
  /// Testing only: tau_M and tau_C from this state instead of the element's
  /// own (the tangent freezes tau, so a finite-difference check must too).
  const ElementState* freeze_tau = nullptr;
};

class FluidKernel : public VolumeKernel {
 public:
  /// `fluid` is lent: it must outlive the kernel.
  FluidKernel(const material::NewtonianFluid& fluid, FluidStabilization stabilization = {});
  bool evaluate(const ElementState& s, const StageCoefficients& c, ElementVector& R,
                ElementMatrix* K) const override;
  /// Element mean of the Cauchy stress 2 mu eps(v) - p I (J = 1).
  ElementOutput output(const ElementState& s) const override;
  bool lagrangian() const override { return false; }
  /// tau_M, tau_C at a point with advection velocity c, metric G, step dt (0: steady).
  void tau(const Vec3& c, const Mat3& G, double dt, double& tau_m, double& tau_c) const;

 private:
  const material::NewtonianFluid& fluid_;
  FluidStabilization stab_;
};

}  // namespace tunica::fem
