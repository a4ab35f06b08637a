// How a fibre family's collagen is spread about its mean direction f: the
// generalized structure tensor H with E = H : C - 1 (Gasser et al. 2006;
// Holzapfel et al. 2015 for the non-symmetric form; the paper lists the
// latter as future work, Sec. 4). docs/material.md "Fibre dispersion".
//
// In the family's orthonormal frame (f; n, the wall normal made orthogonal
// to f; t = f x n, in the wall's plane):
//   H = kappa_ip t (x) t + kappa_op n (x) n + (1 - kappa_ip - kappa_op) f (x) f,
// kappa_ip the weight spread in the plane of the wall, kappa_op the weight
// spread out of it. kappa_ip = kappa_op = kappa is the paper's
// rotationally symmetric H = kappa I + (1 - 3 kappa) f (x) f. Holzapfel et
// al. 2015 write H = A I + B f (x) f + (1 - 3A - B) n (x) n with their
// concentration parameters (k_ip, k_op), A = 2 k_op k_ip, B = 2 k_op (1 - 2 k_ip):
// our kappa_ip = A and kappa_op = 1 - 2A - B = 1 - 2 k_op.
#pragma once
#include "core/config.hpp"
#include "material/tensor.hpp"

namespace tunica::material {

struct FiberDispersion {
  double kappa_ip = 0;  ///< weight along t, in the wall's plane
  double kappa_op = 0;  ///< weight along n, out of the wall's plane
  /// The paper's rotationally symmetric dispersion (needs no wall normal).
  bool symmetric() const { return kappa_ip == kappa_op; }
  /// H for mean direction f (unit) and wall normal n0 (not along f).
  Mat3 structure_tensor(const Vec3& f, const Vec3& n0) const;
  /// std::invalid_argument unless both weights are >= 0 and the mean
  /// direction keeps the largest: 1 - kappa_ip - kappa_op >= max of them.
  void check() const;
};

/// kappa (symmetric) or kappa_ip and kappa_op of `wall` (one form, not both);
/// InputError naming the key out of range.
FiberDispersion read_fiber_dispersion(const ConfigNode& wall);

}  // namespace tunica::material
