#include "mesh/tet_primitives.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>

#include "core/constants.hpp"
#include "fem/tetrahedron.hpp"

namespace tunica::mesh {

using Eigen::Vector3d;

double min_dihedral_deg(const Vector3d& a, const Vector3d& b, const Vector3d& c, const Vector3d& d) {
  const std::array<Vector3d, 4> p = {a, b, c, d};
  // Face normals (outward up to sign) opposite each vertex.
  std::array<Vector3d, 4> n;
  for (int i = 0; i < 4; ++i) {
    const Vector3d& x = p[size_t((i + 1) % 4)];
    const Vector3d& y = p[size_t((i + 2) % 4)];
    const Vector3d& z = p[size_t((i + 3) % 4)];
    Vector3d m = (y - x).cross(z - x);
    if (m.dot(p[size_t(i)] - x) > 0) m = -m;  // outward
    n[size_t(i)] = m.normalized();
  }
  double best = 180;
  for (int i = 0; i < 4; ++i)
    for (int j = i + 1; j < 4; ++j) {
      const double cosang = std::clamp(-n[size_t(i)].dot(n[size_t(j)]), -1.0, 1.0);
      best = std::min(best, std::acos(cosang) * 180.0 / kPi);
    }
  return best;
}

double oriented_min_dihedral_deg(const Vector3d& a, const Vector3d& b, const Vector3d& c, const Vector3d& d) {
  return fem::tet_volume(a, b, c, d) > 0 ? min_dihedral_deg(a, b, c, d) : -1;
}

std::array<std::array<long, 4>, 3> split_prism(const std::array<long, 6>& in) {
  std::array<long, 6> p = in;
  const int k = int(std::min_element(p.begin(), p.end()) - p.begin());
  if (k >= 3) p = {in[3], in[4], in[5], in[0], in[1], in[2]};  // lowest node on the bottom
  const int s = int(std::min_element(p.begin(), p.begin() + 3) - p.begin());
  const std::array<long, 6> q = {p[size_t(s)], p[size_t((s + 1) % 3)], p[size_t((s + 2) % 3)],
                                 p[size_t(3 + s)], p[size_t(3 + (s + 1) % 3)], p[size_t(3 + (s + 2) % 3)]};
  const long a = q[0], b = q[1], c = q[2], d = q[3], e = q[4], f = q[5];
  // a is the lowest: quads abed and acfd are cut through a; bcfe through its lowest.
  if (std::min(b, f) < std::min(c, e)) return {{{a, b, c, f}, {a, b, f, e}, {a, e, f, d}}};
  return {{{a, b, c, e}, {a, e, c, f}, {a, e, f, d}}};
}

// Quad (p, q, r, s), in cyclic order, cut by the diagonal through its lowest node.
std::array<std::array<long, 3>, 2> split_quad(const std::array<long, 4>& q) {
  const int k = int(std::min_element(q.begin(), q.end()) - q.begin());
  const long a = q[size_t(k)], b = q[size_t((k + 1) % 4)], c = q[size_t((k + 2) % 4)], d = q[size_t((k + 3) % 4)];
  return {{{a, b, c}, {a, c, d}}};
}

}  // namespace tunica::mesh
