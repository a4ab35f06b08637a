#include "material/mixed_solid.hpp"

#include <cmath>
#include <stdexcept>

namespace tunica::material {

MixedSolid::MixedSolid(std::unique_ptr<IsochoricModel> isochoric,
                       std::unique_ptr<VolumetricModel> volumetric)
    : isochoric_(std::move(isochoric)), volumetric_(std::move(volumetric)) {
  if (!isochoric_ || !volumetric_) throw std::invalid_argument("MixedSolid: missing part");
}

double MixedSolid::wave_speed() const {
  const double mu = isochoric_->shear_modulus();
  if (incompressible()) return std::sqrt(mu / rho0());
  return std::sqrt((volumetric_->bulk_modulus() + 4.0 * mu / 3.0) / rho0());
}

Mat3 MixedSolid::pk2_stress(const Mat3& F, double P, const FiberPair* fibers) const {
  const Mat3 C = F.transpose() * F;
  Mat3 S;
  isochoric_->evaluate(C, fibers, S, nullptr);
  return S - P * F.determinant() * C.inverse();
}

Mat3 MixedSolid::cauchy_stress(const Mat3& F, double P, const FiberPair* fibers) const {
  Mat3 S;
  isochoric_->evaluate(F.transpose() * F, fibers, S, nullptr);
  return F * S * F.transpose() / F.determinant() - P * Mat3::Identity();
}

}  // namespace tunica::material
