// The 3-node triangle of P1 boundary faces (inlet, outlets, interface, ...).
// Reference element: nodes (0,0), (1,0), (0,1); N0 = 1 - xi - eta, N1 = xi,
// N2 = eta; reference area 1/2. Inline and allocation-free, like the
// tetrahedron. Covered by tests/fem/test_triangle.cpp.
#pragma once
#include <Eigen/Core>
#include <Eigen/Geometry>

namespace tunica::fem {

using TriNodes = Eigen::Matrix<double, 3, 3>;  ///< column a: coordinates of node a
using TriShape = Eigen::Vector3d;              ///< N_0..N_2 at one point

inline TriShape tri_shape(const Eigen::Vector2d& xi) { return {1.0 - xi.x() - xi.y(), xi.x(), xi.y()}; }

/// x(xi) = sum_a N_a(xi) x_a.
inline Eigen::Vector3d tri_map(const TriNodes& x, const Eigen::Vector2d& xi) { return x * tri_shape(xi); }

/// Area-weighted normal n A = (x1 - x0) x (x2 - x0) / 2: right-handed in the
/// node order, its length is the area. Boundary integrals of a P1 face use
/// int f n dA = n_A * 2 sum_q w_q f(xi_q), since |dx/dxi x dx/deta| = 2A.
inline Eigen::Vector3d tri_area_normal(const TriNodes& x) {
  return 0.5 * (x.col(1) - x.col(0)).cross(x.col(2) - x.col(0));
}
inline double tri_area(const TriNodes& x) { return tri_area_normal(x).norm(); }
/// Unit normal; a degenerate face (area 0) gives the zero vector.
inline Eigen::Vector3d tri_unit_normal(const TriNodes& x) { return tri_area_normal(x).normalized(); }

}  // namespace tunica::fem
