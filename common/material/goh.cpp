#include "material/goh.hpp"

#include <cmath>
#include <stdexcept>

#include "material/neo_hookean.hpp"

namespace tunica::material {

GOH::GOH(double mu, double k1, double k2, double kappa)
    : mu_(mu), k1_(k1), k2_(k2), kappa_(kappa) {
  // The case reader refuses bad values with an InputError; this guards callers.
  if (!(k2 > 0) || !(kappa >= 0 && kappa <= 1.0 / 3.0))
    throw std::invalid_argument("GOH: need k2 > 0 and kappa in [0, 1/3]");
}

double GOH::add_family(const IsochoricKinematics& k, const Vec3& f, Mat3& S, Mat9* CC) const {
  const double I4 = f.dot(k.C * f);
  const double E = kappa_ * k.I1 + (1.0 - 3.0 * kappa_) * I4 - 1.0;
  const double e = std::exp(k2_ * E * E);
  const Mat3 H = kappa_ * Mat3::Identity() + (1.0 - 3.0 * kappa_) * f * f.transpose();
  S += 2.0 * k1_ * E * e * H;
  if (CC) add_outer(4.0 * k1_ * (1.0 + 2.0 * k2_ * E * E) * e, H, H, *CC);
  return k1_ / (2.0 * k2_) * std::expm1(k2_ * E * E);  // expm1: exact near E = 0
}

int GOH::fiber_invariants(const Mat3& C, const FiberPair& fibers, double I[2]) const {
  const double I1 = C.trace();
  I[0] = kappa_ * I1 + (1.0 - 3.0 * kappa_) * fibers.a0.dot(C * fibers.a0) - 1.0;
  I[1] = kappa_ * I1 + (1.0 - 3.0 * kappa_) * fibers.b0.dot(C * fibers.b0) - 1.0;
  return 2;
}

double GOH::evaluate(const Mat3& C, const FiberPair* fibers, Mat3& S, Mat9* CC) const {
  if (!fibers) throw std::invalid_argument("GOH::evaluate needs the fibre directions");
  S.setZero();
  if (CC) CC->setZero();
  const IsochoricKinematics k = isochoric_kinematics(C);
  double G = add_neo_hookean(mu_, k, S, CC);
  G += add_family(k, fibers->a0, S, CC);
  G += add_family(k, fibers->b0, S, CC);
  return G;
}

std::unique_ptr<IsochoricModel> read_goh(const ConfigNode& wall) {
  const double mu = checked(wall, "mu", wall.quantity("mu", Dimension::kPressure), kPositive, " dyn/cm^2");
  const double k1 = checked(wall, "k1", wall.quantity("k1", Dimension::kPressure), kNonNegative, " dyn/cm^2");
  const double k2 = checked(wall, "k2", wall.quantity("k2", Dimension::kDimensionless), kPositive);
  const double kappa = checked(wall, "kappa", wall.number("kappa", 0.0), {0, 1.0 / 3.0, false, false, "in [0, 1/3]"});
  return std::make_unique<GOH>(mu, k1, k2, kappa);
}

}  // namespace tunica::material
