#include "material/neo_hookean.hpp"

namespace tunica::material {

double add_neo_hookean(double mu, const IsochoricKinematics& k, Mat3& S, Mat9* CC) {
  add_isochoric_response(k, mu * Mat3::Identity(), nullptr, S, CC);
  return 0.5 * mu * (k.J_m23 * k.I1 - 3.0);
}

double NeoHookean::evaluate(const Mat3& C, const FiberPair*, Mat3& S, Mat9* CC) const {
  S.setZero();
  if (CC) CC->setZero();
  return add_neo_hookean(mu_, isochoric_kinematics(C), S, CC);
}

std::unique_ptr<IsochoricModel> read_neo_hookean(const ConfigNode& wall) {
  return std::make_unique<NeoHookean>(checked(wall, "mu", wall.quantity("mu", Dimension::kPressure), kPositive, " dyn/cm^2"));
}

}  // namespace tunica::material
