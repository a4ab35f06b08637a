// A solid for the mixed u-v-p formulation (paper Sec. 2.3; PERIGEE's
// MaterialModel_Mixed_Elasticity): G(C, P) = G_d(C) + G_v(P), the reference
// density rho0 living in the volumetric part. The element kernel uses the
// parts directly: S_d and CC from isochoric(), rho, beta, beta' from
// volumetric(); the helpers below give the total stresses for output and the
// prestress update. Tests: tests/material/test_mixed_solid.cpp.
#pragma once
#include <memory>

#include "material/isochoric.hpp"
#include "material/volumetric.hpp"

namespace tunica::material {

class MixedSolid {
 public:
  MixedSolid(std::unique_ptr<IsochoricModel> isochoric, std::unique_ptr<VolumetricModel> volumetric);

  const IsochoricModel& isochoric() const { return *isochoric_; }
  const VolumetricModel& volumetric() const { return *volumetric_; }
  double rho0() const { return volumetric_->rho0(); }
  bool uses_fibers() const { return isochoric_->uses_fibers(); }
  bool uses_fiber_normals() const { return isochoric_->uses_fiber_normals(); }
  bool incompressible() const { return volumetric_->incompressible(); }

  /// Wave speed of the solid tau (formulation.md 2.3): sqrt((K + 4 mu/3)/rho0)
  /// (P-wave) if compressible, sqrt(mu/rho0) (shear wave) if incompressible.
  double wave_speed() const;
  /// The total second Piola-Kirchhoff stress S = 2 dG_d/dC - P J C^-1 at F.
  Mat3 pk2_stress(const Mat3& F, double P, const FiberPair* fibers) const;
  /// The Cauchy stress sigma_d - P I, sigma_d = J^-1 F (2 dG_d/dC) F^T (the
  /// prestress sigma0 is the caller's to add).
  Mat3 cauchy_stress(const Mat3& F, double P, const FiberPair* fibers) const;

 private:
  std::unique_ptr<IsochoricModel> isochoric_;
  std::unique_ptr<VolumetricModel> volumetric_;
};

}  // namespace tunica::material
