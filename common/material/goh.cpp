#include "material/goh.hpp"

#include <cmath>
#include <stdexcept>

#include "material/neo_hookean.hpp"

namespace tunica::material {

GOH::GOH(double mu, double k1, double k2, FiberDispersion dispersion, FiberSwitch tension)
    : mu_(mu), k1_(k1), k2_(k2), dispersion_(dispersion), switch_(tension) {
  // The case reader refuses bad values with an InputError; this guards callers.
  if (!(k2 > 0)) throw std::invalid_argument("GOH: need k2 > 0");
  dispersion_.check();
}

// E_f = H_f : C - 1, with H_f when asked. The symmetric form keeps the
// paper's kappa I1 + (1 - 3 kappa) I4 - 1 (and its bits).
double GOH::invariant(const Mat3& C, double I1, const Vec3& f, const Vec3& n0, Mat3* H) const {
  if (dispersion_.symmetric()) {
    const double kappa = dispersion_.kappa_ip;
    if (H) *H = dispersion_.structure_tensor(f, n0);
    return kappa * I1 + (1.0 - 3.0 * kappa) * f.dot(C * f) - 1.0;
  }
  const Mat3 Hf = dispersion_.structure_tensor(f, n0);
  if (H) *H = Hf;
  return Hf.cwiseProduct(C).sum() - 1.0;
}

double GOH::add_family(const IsochoricKinematics& k, const Vec3& f, const Vec3& n0, Mat3& S, Mat9* CC) const {
  Mat3 H;
  const double E = invariant(k.C, k.I1, f, n0, &H);
  const bool on_I4 = switch_.criterion == FiberSwitch::Criterion::kI4;
  const FiberSwitch::Value s = switch_(on_I4 ? f.dot(k.C * f) - 1.0 : E);
  if (s.s == 0 && s.ds == 0 && s.d2s == 0) return 0.0;  // a compressed fibre, switched off
  const double e = std::exp(k2_ * E * E);
  const double W = k1_ / (2.0 * k2_) * std::expm1(k2_ * E * E);  // expm1: exact near E = 0
  S += 2.0 * k1_ * E * e * s.s * H;
  if (CC) add_outer(4.0 * k1_ * (1.0 + 2.0 * k2_ * E * E) * e * s.s, H, H, *CC);
  if (s.ds != 0 || s.d2s != 0) {  // inside the smooth switch's ramp
    const Mat3 X = on_I4 ? Mat3(f * f.transpose()) : H;
    S += 2.0 * s.ds * W * X;
    if (CC) {
      add_outer(4.0 * s.ds * k1_ * E * e, H, X, *CC);
      add_outer(4.0 * s.ds * k1_ * E * e, X, H, *CC);
      add_outer(4.0 * s.d2s * W, X, X, *CC);
    }
  }
  return s.s * W;
}

int GOH::fiber_invariants(const Mat3& C, const FiberPair& fibers, double I[2]) const {
  const double I1 = C.trace();
  I[0] = invariant(C, I1, fibers.a0, fibers.n0, nullptr);
  I[1] = invariant(C, I1, fibers.b0, fibers.n0, nullptr);
  return 2;
}

double GOH::evaluate(const Mat3& C, const FiberPair* fibers, Mat3& S, Mat9* CC) const {
  if (!fibers) throw std::invalid_argument("GOH::evaluate needs the fibre directions");
  S.setZero();
  if (CC) CC->setZero();
  const IsochoricKinematics k = isochoric_kinematics(C);
  double G = add_neo_hookean(mu_, k, S, CC);
  G += add_family(k, fibers->a0, fibers->n0, S, CC);
  G += add_family(k, fibers->b0, fibers->n0, S, CC);
  return G;
}

std::unique_ptr<IsochoricModel> read_goh(const ConfigNode& wall) {
  const double mu = checked(wall, "mu", wall.quantity("mu", Dimension::kPressure), kPositive, " dyn/cm^2");
  const double k1 = checked(wall, "k1", wall.quantity("k1", Dimension::kPressure), kNonNegative, " dyn/cm^2");
  const double k2 = checked(wall, "k2", wall.quantity("k2", Dimension::kDimensionless), kPositive);
  return std::make_unique<GOH>(mu, k1, k2, read_fiber_dispersion(wall), read_fiber_switch(wall));
}

}  // namespace tunica::material
