#include "material/isochoric.hpp"

#include <cmath>

namespace tunica::material {

IsochoricKinematics isochoric_kinematics(const Mat3& C) {
  IsochoricKinematics k;
  k.C = C;
  k.Cinv = C.inverse();
  k.J_m23 = 1.0 / std::cbrt(C.determinant());
  k.I1 = C.trace();
  return k;
}

void add_isochoric_response(const IsochoricKinematics& k, const Mat3& S_bar, const Mat9* CC_bar,
                            Mat3& S, Mat9* CC) {
  const double tr_S_bar = (S_bar.array() * k.C.array()).sum();  // S_bar : C
  const Mat3 S_iso = k.J_m23 * (S_bar - tr_S_bar / 3.0 * k.Cinv);
  S += S_iso;
  if (!CC) return;
  if (CC_bar) {
    // P:CC_bar:P^T expanded: CC_bar has the minor symmetries, so the identity
    // part of P acts as the identity and only rank-one corrections remain.
    const Vec9 ci = vec9(k.Cinv), c = vec9(k.C);
    const Vec9 left = CC_bar->transpose() * c;  // C : CC_bar
    const Vec9 right = (*CC_bar) * c;           // CC_bar : C
    const double ccc = c.dot(right);            // C : CC_bar : C
    const double w = k.J_m23 * k.J_m23;
    CC->noalias() += w * (*CC_bar);
    CC->noalias() -= (w / 3.0) * (ci * left.transpose() + right * ci.transpose());
    CC->noalias() += (w * ccc / 9.0) * ci * ci.transpose();
  }
  const double w = 2.0 / 3.0 * k.J_m23 * tr_S_bar;
  add_sym_product(w, k.Cinv, *CC);
  add_outer(-w / 3.0, k.Cinv, k.Cinv, *CC);
  add_outer(-2.0 / 3.0, k.Cinv, S_iso, *CC);
  add_outer(-2.0 / 3.0, S_iso, k.Cinv, *CC);
}

}  // namespace tunica::material
