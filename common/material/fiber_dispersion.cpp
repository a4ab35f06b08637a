#include "material/fiber_dispersion.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/error.hpp"

namespace tunica::material {

Mat3 FiberDispersion::structure_tensor(const Vec3& f, const Vec3& n0) const {
  if (symmetric()) return kappa_ip * Mat3::Identity() + (1.0 - 3.0 * kappa_ip) * f * f.transpose();
  const Vec3 n_raw = n0 - n0.dot(f) * f;
  if (!(n_raw.norm() > 1e-8 * n0.norm()) || !(n0.norm() > 0))
    throw std::invalid_argument("FiberDispersion: the wall normal is missing or along the fibre");
  const Vec3 n = n_raw.normalized();
  const Vec3 t = f.cross(n);
  return kappa_ip * t * t.transpose() + kappa_op * n * n.transpose() +
         (1.0 - kappa_ip - kappa_op) * f * f.transpose();
}

void FiberDispersion::check() const {
  const double mean = 1.0 - kappa_ip - kappa_op;
  // The round-off margin lets kappa = 1/3 (written as a decimal) through.
  if (!(kappa_ip >= 0 && kappa_op >= 0 && mean >= std::max(kappa_ip, kappa_op) - 1e-12))
    throw std::invalid_argument("FiberDispersion: need kappa_ip, kappa_op >= 0 and 1 - kappa_ip - kappa_op >= both");
}

FiberDispersion read_fiber_dispersion(const ConfigNode& wall) {
  if (wall.has("kappa") && (wall.has("kappa_ip") || wall.has("kappa_op")))
    throw InputError(wall.file(), "key " + wall.key_path("kappa"),
                     "give kappa (rotationally symmetric) or kappa_ip and kappa_op (non-symmetric), not both");
  if (!wall.has("kappa_ip") && !wall.has("kappa_op")) {
    const double kappa = checked(wall, "kappa", wall.number("kappa", 0.0), {0, 1.0 / 3.0, false, false, "in [0, 1/3]"});
    return {kappa, kappa};
  }
  for (const char* key : {"kappa_ip", "kappa_op"})
    if (!wall.has(key))
      throw InputError(wall.file(), "key " + wall.key_path(key), "missing (kappa_ip and kappa_op go together)");
  FiberDispersion d{checked(wall, "kappa_ip", wall.number("kappa_ip", 0.0), kNonNegative),
                    checked(wall, "kappa_op", wall.number("kappa_op", 0.0), kNonNegative)};
  const double mean = 1.0 - d.kappa_ip - d.kappa_op;
  if (mean < std::max(d.kappa_ip, d.kappa_op) - 1e-12)
    throw InputError(wall.file(), "key " + wall.key_path("kappa_op"),
                     "the mean direction must keep the largest weight: 1 - kappa_ip - kappa_op = " +
                         std::to_string(mean) + " is below kappa_ip or kappa_op");
  return d;
}

}  // namespace tunica::material
