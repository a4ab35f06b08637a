// The interface between the one assembly loop and the continuum law of a
// region (formulation.md 2, 3.4): unknowns velocity v and pressure p at every
// node, 4 per node in the order (v_x, v_y, v_z, p); element vectors and
// matrices use row 4a + c for node a, component c.
//
// Each region of the mesh carries one VolumeKernel (the solid now, the ALE
// fluid next); each loaded boundary face one FaceKernel. The loop knows only
// these interfaces, the kernels know nothing of PETSc, partitions or the
// global numbering.
//
// Tangent convention (formulation.md 3.3-3.4): the Newton unknown is the rate
// ydot_{n+1}; through the generalized-alpha relations and the eliminated
// displacement,
//   K = alpha_m dR/d(ydot_{n+am}) + delta dR/d(y_{n+af}) + delta_u dR/d(u_{n+af}),
// delta = alpha_f gamma dt, delta_u = delta^2/alpha_m (GenAlpha::delta, delta_u).
#pragma once
#include <Eigen/Core>

#include <array>

#include "fem/tetrahedron.hpp"
#include "fem/triangle.hpp"
#include "material/fibers.hpp"

namespace tunica::fem {

inline constexpr int kDofsPerNode = 4;  ///< v_x, v_y, v_z, p
using ElementVector = Eigen::Matrix<double, 16, 1>;
using ElementMatrix = Eigen::Matrix<double, 16, 16>;
using FaceVector = Eigen::Matrix<double, 12, 1>;
using FaceMatrix = Eigen::Matrix<double, 12, 12>;

/// The generalized-alpha weights of the tangent (see above), and whether
/// inertia is assembled (false: quasi-static load stepping).
struct StageCoefficients {
  double alpha_m = 1, delta = 1, delta_u = 1;
  bool inertia = true;
  double dt = 0;  ///< the step, for the fluid's tau_M (C_T/dt^2); 0: no such term
};

/// One element at the stage t_{n+af}: reference nodes and the stage fields at
/// its 4 nodes (column a = node a).
struct ElementState {
  TetNodes X;                 ///< reference coordinates
  TetNodes u;                 ///< displacement u_{n+af}
  TetNodes v;                 ///< velocity v_{n+af}
  TetNodes vdot;              ///< acceleration vdot_{n+am}
  Eigen::Vector4d p, pdot;    ///< pressure p_{n+af}, rate pdot_{n+am}
  /// Mesh velocity vhat_{n+am} of an ALE (non-Lagrangian) region; zero on a
  /// mesh at rest (the rigid-wall fluid) and unused by Lagrangian kernels.
  TetNodes vhat = TetNodes::Zero();
  /// Fibre pairs at the wall quadrature points (kWallQuadraturePoints), or null.
  const material::FiberPair* fibers = nullptr;
  /// The prestress sigma0 (Cauchy, reference configuration) at the wall
  /// quadrature points, or null (none; paper Sec. 2.4, formulation.md 2.3).
  const Mat3* prestress = nullptr;
  /// The tissue layer of a layered wall's element (data::TetMesh::tet_layer), -1 otherwise.
  int layer = -1;
};

/// Quantities per element for output, averaged over the element's volume
/// (the wall quadrature, weights included).
struct ElementOutput {
  Mat3 cauchy_stress = Mat3::Zero();       ///< sigma = sigma_d - p I + sigma0
  double von_mises = 0;                    ///< sqrt(3/2 dev(sigma):dev(sigma))
  double max_principal_strain = 0;         ///< largest eigenvalue of E = (C - I)/2
  double fiber_invariant[2] = {0, 0};      ///< I_f = kappa I1 + (1 - 3 kappa) I4_f - 1 (GOH)
  double J = 1;                            ///< det F
};

class VolumeKernel {
 public:
  virtual ~VolumeKernel() = default;
  /// Element residual R and, when K is not null, its tangent.
  /// Returns false if the element is inverted (J <= 0) or a value is not
  /// finite: the caller treats the iterate as failed.
  virtual bool evaluate(const ElementState& s, const StageCoefficients& c, ElementVector& R,
                        ElementMatrix* K) const = 0;
  virtual ElementOutput output(const ElementState& s) const = 0;
  virtual bool uses_fibers() const { return false; }
  /// True when the displacement of this region's nodes is eliminated by the
  /// kinematic relation udot = v (Lagrangian solid).
  virtual bool lagrangian() const { return true; }
};

/// One boundary triangle at the stage: reference nodes, u_{n+af} and
/// v_{n+af} at its 3 nodes. The node order makes the face normal point out
/// of the body (the assembly orients it).
struct FaceState {
  TriNodes X, u, v;
  double time = 0;  ///< t_{n+af}, for time-dependent loads
  std::array<int, 3> nodes{{-1, -1, -1}};  ///< the mesh's node ids, for loads given per node
};

class FaceKernel {
 public:
  virtual ~FaceKernel() = default;
  /// Adds the face's contribution to the residual (and tangent).
  virtual void evaluate(const FaceState& s, const StageCoefficients& c, FaceVector& R,
                        FaceMatrix* K) const = 0;
};

}  // namespace tunica::fem
