// Boundary-face kernels of the solid (formulation.md 2.3, the -int w . h term;
// architecture.md 4 "traction-free (or Robin) exterior wall"). Faces are P1
// triangles whose node order makes the normal point out of the body.
// Checked against finite differences in tests/fem/test_solid_kernel.cpp.
#pragma once
#include <functional>
#include <vector>

#include "fem/element_kernel.hpp"

namespace tunica::fem {

/// A load factor over time, e.g. a ramp; returns the factor at t.
using LoadHistory = std::function<double(double t)>;

/// Follower pressure P(t) on the current face, h = -P n:
///   R_A^v += int_{x} N_A P n da = int_X N_A P J F^-T N dA = P a / 3,
/// a = (x1 - x0) x (x2 - x0)/2 the current area vector (exact on a flat P1
/// face). The tangent through x = X + u_{n+af}:
///   da/dx_B = -[d_B]_x / 2,  d_0 = x1 - x2, d_1 = x2 - x0, d_2 = x0 - x1,
/// times delta_u; it is not symmetric (a follower load). A fluid face (an
/// outlet) takes `geometric_tangent` false: its nodes move with the mesh
/// motion, not with the velocity unknowns (formulation.md 6: no shape
/// derivatives in the tangent), so the term would be spurious there, and
/// it grows with P dt^2 (the FSI Newton stalled under outlet pressure).
///
/// Given per node (P_B at the face's mesh nodes, times the history), P is
/// linear on the face: R_A^v += sum_B M_AB P_B a/A, M_AB = A (1 + d_AB)/12,
/// i.e. (P_A + P_0 + P_1 + P_2)/12 a (P/3 a when all are P).
class FollowerPressure : public FaceKernel {
 public:
  FollowerPressure(double pressure, LoadHistory history, bool geometric_tangent = true)
      : pressure_(pressure), history_(std::move(history)), geometric_tangent_(geometric_tangent) {}
  /// `nodal_pressure` indexed by the mesh's node ids (FaceState::nodes).
  FollowerPressure(std::vector<double> nodal_pressure, LoadHistory history, bool geometric_tangent = true)
      : pressure_(1), nodal_(std::move(nodal_pressure)), history_(std::move(history)),
        geometric_tangent_(geometric_tangent) {}
  void evaluate(const FaceState& s, const StageCoefficients& c, FaceVector& R,
                FaceMatrix* K) const override;
  /// The uniform pressure at t (the nodal factor 1).
  double pressure(double t) const { return pressure_ * history_(t); }

 private:
  double pressure_;
  std::vector<double> nodal_;  // empty: uniform
  LoadHistory history_;
  bool geometric_tangent_;
};

/// Robin (spring-dashpot) support per unit reference area, h = -(k u + c v):
///   R_A^v += int_X N_A (k u + c v) dA,
/// tangent (delta_u k + delta c) M_AB I, M_AB = A0 (1 + d_AB)/12. Models the
/// tissue around the vessel (stiffness dyn/cm^3, damping dyn s/cm^3).
class RobinSupport : public FaceKernel {
 public:
  RobinSupport(double stiffness, double damping) : k_(stiffness), c_(damping) {}
  void evaluate(const FaceState& s, const StageCoefficients& c, FaceVector& R,
                FaceMatrix* K) const override;

 private:
  double k_, c_;
};

/// Backflow stabilization of an outlet (formulation.md 5; Esmaily Moghadam et
/// al. 2011): where the flow enters through the outlet, the traction
/// h = beta rho (v.n)_- v, (x)_- = min(x, 0), removes the kinetic energy
/// carried in, which the convective term would otherwise add:
///   R_A,i += -beta rho int N_A (v.n)_- v_i da
/// on the current face (x = X + u_{n+af}, v = v_{n+af}; rigid walls: the
/// mesh velocity is zero; with mesh motion c = v - vhat would replace v.n,
/// which FaceState does not carry yet). Tangent delta dR/dv, with the
/// switch's derivative (PERIGEE drops it, formulation.md 5):
///   K_Ai,Bj = -delta beta rho int N_A N_B ((v.n)_- delta_ij + H(-v.n) v_i n_j) da,
/// not symmetric; the geometry's derivative (delta_u) is left out.
/// 3-point rule (degree 2). Checked by central differences in
/// tests/fem/test_coupled_face.cpp.
class BackflowStabilization : public FaceKernel {
 public:
  BackflowStabilization(double density, double beta = 0.2) : rho_(density), beta_(beta) {}
  void evaluate(const FaceState& s, const StageCoefficients& c, FaceVector& R,
                FaceMatrix* K) const override;

 private:
  double rho_, beta_;
};

/// Dead traction t per unit reference area, given per node (3 per mesh
/// node, indexed by FaceState::nodes) and linear on the face, h = t:
///   R_A^v -= int_X N_A t dA = sum_B M_AB t_B,  M_AB = A0 (1 + d_AB)/12;
/// no tangent. The prestress's load from a rigid-wall flow (paper Sec. 2.4:
/// sigma0 balances its pressure and WSS): the flow's consistent traction,
/// whose nodal forces it reproduces exactly (scene/fluid_scene.cpp); dead,
/// since Algorithm 3 ends with the wall where it was imaged.
class NodalTraction : public FaceKernel {
 public:
  explicit NodalTraction(std::vector<double> traction) : t_(std::move(traction)) {}
  void evaluate(const FaceState& s, const StageCoefficients& c, FaceVector& R,
                FaceMatrix* K) const override;

 private:
  std::vector<double> t_;
};

/// Cosine or linear ramp from 0 at t = 0 to 1 at t = duration, then 1
/// (duration 0: a step). The cosine ramp (1 - cos(pi t/T))/2 avoids the
/// jump in the load rate (paper Sec. 3.2, after Balzani et al.).
LoadHistory ramp(double duration, bool cosine);

}  // namespace tunica::fem
