// The P1 (linear, 4-node) tetrahedron of formulation.md 2.1: one interpolation
// for displacement, velocity and pressure on every element.
//
// Reference element: the unit right tetrahedron, nodes
//   0: (0,0,0)   1: (1,0,0)   2: (0,1,0)   3: (0,0,1),
// shape functions N0 = 1 - xi - eta - zeta, N1 = xi, N2 = eta, N3 = zeta,
// reference volume 1/6. The map x(xi) = x0 + J xi is affine, so J = dx/dxi,
// the physical gradients and the metric are constant on an element.
//
// Everything here is fixed-size Eigen and inline: it runs at every
// quadrature point and allocates nothing. Covered by tests/fem/test_tetrahedron.cpp.
#pragma once
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <Eigen/LU>

namespace tunica::fem {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
using TetNodes = Eigen::Matrix<double, 3, 4>;      ///< column a: coordinates of node a
using TetGradients = Eigen::Matrix<double, 3, 4>;  ///< column a: grad_x N_a
using TetShape = Eigen::Vector4d;                  ///< N_0..N_3 at one point

/// N_a(xi) on the reference element; they sum to 1 everywhere.
inline TetShape tet_shape(const Vec3& xi) {
  return {1.0 - xi.x() - xi.y() - xi.z(), xi.x(), xi.y(), xi.z()};
}

/// Reference gradients dN_a/dxi (column a); constant.
inline Eigen::Matrix<double, 3, 4> tet_reference_gradients() {
  Eigen::Matrix<double, 3, 4> g;
  g << -1, 1, 0, 0,  //
      -1, 0, 1, 0,   //
      -1, 0, 0, 1;
  return g;
}

/// J = dx/dxi = [x1 - x0, x2 - x0, x3 - x0].
inline Mat3 tet_jacobian(const TetNodes& x) {
  Mat3 j;
  j.col(0) = x.col(1) - x.col(0);
  j.col(1) = x.col(2) - x.col(0);
  j.col(2) = x.col(3) - x.col(0);
  return j;
}

/// Signed volume det(J)/6, positive when (x1-x0).((x2-x0)x(x3-x0)) > 0
/// (the orientation the mesher writes).
inline double tet_volume(const TetNodes& x) { return tet_jacobian(x).determinant() / 6.0; }
/// The same of the tetrahedron (a, b, c, d), for code that holds points.
inline double tet_volume(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
  return (b - a).dot((c - a).cross(d - a)) / 6.0;
}

/// x(xi) = sum_a N_a(xi) x_a: the physical position of a reference point.
inline Vec3 tet_map(const TetNodes& x, const Vec3& xi) { return x * tet_shape(xi); }

/// What an element loop needs once per element.
struct TetGeometry {
  Mat3 dxi_dx;        ///< J^{-1}, row k = grad_x xi_k
  TetGradients grad;  ///< column a: grad_x N_a = J^{-T} dN_a/dxi
  double volume = 0;  ///< signed, det(J)/6
};

/// Gradients, inverse Jacobian and signed volume of one element. A degenerate
/// element (volume 0) gives non-finite entries: callers check `volume` first.
inline TetGeometry tet_geometry(const TetNodes& x) {
  const Mat3 j = tet_jacobian(x);
  TetGeometry g;
  g.volume = j.determinant() / 6.0;
  g.dxi_dx = j.inverse();
  g.grad = g.dxi_dx.transpose() * tet_reference_gradients();
  return g;
}

/// grad_x N_a, column a (see tet_geometry).
inline TetGradients tet_gradients(const TetNodes& x) { return tet_geometry(x).grad; }

/// Element metric tensor of the fluid's tau_M (formulation.md 2.1, PERIGEE's
/// get_metric): G = 2^{-2/3} (dxi/dx)^T M (dxi/dx), M = [[2,1,1],[1,2,1],[1,1,2]].
/// M = I + 1 1^T turns the plain sum_k grad xi_k grad xi_k^T of the right
/// reference tet into 2^{-2/3} sum_{a=0..3} grad N_a grad N_a^T: the same for
/// every node ordering (the Pauli/Whiting correction).
inline Mat3 tet_metric(const Mat3& dxi_dx) {
  constexpr double kScale = 0.6299605249474365;  // 2^{-2/3}
  Mat3 m;
  m << 2, 1, 1, 1, 2, 1, 1, 1, 2;
  return kScale * dxi_dx.transpose() * m * dxi_dx;
}
inline Mat3 tet_metric(const TetNodes& x) { return tet_metric(Mat3(tet_jacobian(x).inverse())); }

/// Diameter of the circumscribed sphere: the solid's element length h_e
/// (formulation.md 2.1), on reference coordinates. The centre c solves
/// 2 (x_a - x_0) . c = |x_a|^2 - |x_0|^2, a = 1..3.
inline double tet_circumdiameter(const TetNodes& x) {
  const Mat3 j = tet_jacobian(x);
  Vec3 rhs;
  for (int a = 0; a < 3; ++a) rhs[a] = 0.5 * j.col(a).squaredNorm();
  const Vec3 c = j.transpose().partialPivLu().solve(rhs);  // relative to x0
  return 2.0 * c.norm();
}

}  // namespace tunica::fem
