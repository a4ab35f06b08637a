#include "material/fibers.hpp"

#include <cmath>

namespace tunica::material {

FiberPair goh_fiber_pair(const Vec3& e_c, const Vec3& e_a, const Vec3& e_r, double theta,
                         double gamma) {
  const Vec3 axial = std::cos(gamma) * std::cos(theta) * e_a;
  const Vec3 circ = std::cos(gamma) * std::sin(theta) * e_c;
  const Vec3 radial = std::sin(gamma) * e_r;
  return {axial + circ + radial, axial - circ + radial, e_r};
}

}  // namespace tunica::material
