// The deviatoric part G_d(C) of the Gibbs free energy G(C, P) = G_d(C) + G_v(P)
// (paper eq. G_split; formulation.md 1 and 4; PERIGEE's
// IMaterialModel_ich). One class per model; the element kernels only see
// IsochoricModel.
//
// Conventions (docs/material.md):
// - G_d is an energy per unit reference volume (dyn/cm^2), PERIGEE's rho0*G_iso.
// - S = 2 dG_d/dC, the second Piola-Kirchhoff stress of G_d (symmetric); the
//   full PK2 stress is S - P J C^-1 (MixedSolid::pk2_stress).
// - CC = 4 d2G_d/dCdC as a Mat9 (tensor.hpp: row 3I+J, column 3K+L), with
//   the minor and major symmetries; derivatives with respect to a symmetric C,
//   i.e. dG/dC_IJ = dG/dC_JI = half the derivative along E_IJ + E_JI.
#pragma once
#include <string>

#include "material/fibers.hpp"
#include "material/tensor.hpp"

namespace tunica::material {

class IsochoricModel {
 public:
  virtual ~IsochoricModel() = default;
  /// G_d(C); fills S and, when CC is not null, the tangent CC. `fibers` may be
  /// null for models without fibres (uses_fibers() false).
  virtual double evaluate(const Mat3& C, const FiberPair* fibers, Mat3& S, Mat9* CC) const = 0;
  /// Small-strain shear modulus of the model at C = I (for wave speeds, tau).
  virtual double shear_modulus() const = 0;
  virtual bool uses_fibers() const { return false; }
  /// Whether it needs FiberPair::n0, the wall normal (a non-symmetric dispersion).
  virtual bool uses_fiber_normals() const { return false; }
  virtual std::string name() const = 0;
  /// The argument of each fibre family's energy (for output; the paper's
  /// I = kappa I1 + (1 - 3 kappa) I4 - 1 for GOH): fills I[0..n) and returns
  /// n, the number of families (0 for models without fibres).
  virtual int fiber_invariants(const Mat3& C, const FiberPair& fibers, double I[2]) const {
    return 0;
  }
};

/// What every model built on C-tilde = J^-2/3 C needs of C, computed once per
/// evaluation.
struct IsochoricKinematics {
  Mat3 C, Cinv;
  double J_m23 = 1;  // J^-2/3 = det(C)^-1/3
  double I1 = 3;     // tr C (the full invariant)
};
IsochoricKinematics isochoric_kinematics(const Mat3& C);

/// Pulls an energy Psi(C-tilde) back to C (Holzapfel 2000, eqs. 6.80, 6.168).
/// Given the fictitious stress S_bar = 2 dPsi/dC-tilde and tangent
/// CC_bar = 4 d2Psi/dC-tilde2 (null when zero, as for neo-Hookean), adds
///   S  += J^-2/3 DEV[S_bar],  DEV[A] = A - (A:C)/3 C^-1,
///   CC += J^-4/3 P:CC_bar:P^T + 2/3 J^-2/3 (S_bar:C) P~ - 2/3 (C^-1 (x) S_iso + S_iso (x) C^-1)
/// with P = I - 1/3 C^-1 (x) C, P~ = C^-1 (.) C^-1 - 1/3 C^-1 (x) C^-1 and S_iso
/// the stress added here.
void add_isochoric_response(const IsochoricKinematics& k, const Mat3& S_bar, const Mat9* CC_bar,
                            Mat3& S, Mat9* CC);

}  // namespace tunica::material
