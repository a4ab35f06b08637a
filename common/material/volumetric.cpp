#include "material/volumetric.hpp"

#include <cmath>
#include <limits>

namespace tunica::material {

VolumetricState SimoTaylorVolumetric::evaluate(double P) const {
  const double s = std::hypot(P, K_);
  // s - P or s + P cancels for large |P|, and K ln J for large K: write
  // J = 1 + x/K (or 1/(1 + x/K)) with x free of cancellation, s - K = P^2/(s + K).
  const double d = P * P / (s + K_);
  const double J = P >= 0 ? K_ / (s + P) : (s - P) / K_;
  const double ln_J = P >= 0 ? -std::log1p((d + P) / K_) : std::log1p((d - P) / K_);
  VolumetricState v;
  v.J = J;
  v.G = 0.5 * (P * J - K_ * ln_J);
  v.rho = rho0() / J;
  v.beta = 1.0 / s;
  v.drho_dP = v.rho * v.beta;
  v.dbeta_dP = -P / (s * s * s);
  return v;
}

VolumetricState IncompressibleVolumetric::evaluate(double P) const {
  VolumetricState v;
  v.G = P;
  v.J = 1;
  v.rho = rho0();
  return v;
}

double IncompressibleVolumetric::bulk_modulus() const {
  return std::numeric_limits<double>::infinity();
}

}  // namespace tunica::material
