#include "material/linear_elastic.hpp"

namespace tunica::material {

LinearElastic LinearElastic::from_young_poisson(double E, double nu) {
  return {E * nu / ((1 + nu) * (1 - 2 * nu)), E / (2 * (1 + nu))};
}

Mat3 LinearElastic::stress(const Mat3& grad_u) const {
  const Mat3 eps = 0.5 * (grad_u + grad_u.transpose());
  return lambda_ * eps.trace() * Mat3::Identity() + 2 * mu_ * eps;
}

Mat9 LinearElastic::tangent() const {
  Mat9 CC = Mat9::Zero();
  add_outer(lambda_, Mat3::Identity(), Mat3::Identity(), CC);
  add_sym_identity(2 * mu_, CC);
  return CC;
}

Mat3 LinearElastic::stiffness_block(const Vec3& grad_NA, const Vec3& grad_NB) const {
  return lambda_ * grad_NA * grad_NB.transpose() + mu_ * sym_gradient_block(grad_NA, grad_NB);
}

}  // namespace tunica::material
