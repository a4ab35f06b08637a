// The P1 tetrahedron (common/fem/tetrahedron.hpp): shape functions, physical
// gradients, signed volume, metric tensor G (formulation.md 2.1) and the
// circumsphere diameter, against hand computations.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <random>

#include "fem/tetrahedron.hpp"

using namespace tunica::fem;

namespace {

// A general (non-symmetric) element, positively oriented.
TetNodes general_tet() {
  TetNodes x;
  x.col(0) << 0.3, -0.2, 1.1;
  x.col(1) << 1.7, 0.1, 0.9;
  x.col(2) << 0.5, 1.4, 1.3;
  x.col(3) << 0.6, 0.2, 2.6;
  return x;
}

TetNodes unit_right_tet() {
  TetNodes x;
  x << 0, 1, 0, 0,  //
      0, 0, 1, 0,   //
      0, 0, 0, 1;
  return x;
}

// Regular tetrahedron with edge L, positively oriented: alternate corners of
// a cube of side L/sqrt(2).
TetNodes regular_tet(double edge) {
  const double s = edge / std::sqrt(2.0);
  TetNodes x;
  x << 0, s, s, 0,  //
      0, 0, s, s,   //
      0, s, 0, s;
  return x;
}

Mat3 rotation() { return Eigen::AngleAxisd(0.7, Vec3(1, -2, 0.5).normalized()).toRotationMatrix(); }

constexpr double kTol = 1e-13;

}  // namespace

TEST(fem_tetrahedron, ShapeFunctionsAreNodalAndSumToOne) {
  const std::array<Vec3, 4> corners = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(0, 0, 1)};
  for (int b = 0; b < 4; ++b) {
    const TetShape n = tet_shape(corners[size_t(b)]);
    for (int a = 0; a < 4; ++a) EXPECT_DOUBLE_EQ(n[a], a == b ? 1.0 : 0.0);
  }
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1, 2);  // partition of unity holds off the element too
  for (int i = 0; i < 50; ++i) EXPECT_NEAR(tet_shape(Vec3(u(rng), u(rng), u(rng))).sum(), 1.0, kTol);
}

TEST(fem_tetrahedron, MapSendsTheCentroidToTheMeanOfTheNodes) {
  const TetNodes x = general_tet();
  EXPECT_LT((tet_map(x, Vec3::Constant(0.25)) - x.rowwise().mean()).norm(), kTol);
  for (int a = 1; a < 4; ++a) EXPECT_LT((tet_map(x, Vec3::Unit(a - 1)) - x.col(a)).norm(), kTol);
}

TEST(fem_tetrahedron, SignedVolumeAgainstHandValues) {
  EXPECT_NEAR(tet_volume(unit_right_tet()), 1.0 / 6.0, kTol);
  TetNodes box = unit_right_tet();  // corner tet of an a x b x c box: abc/6
  box.row(0) *= 2.0, box.row(1) *= 3.0, box.row(2) *= 0.5;
  EXPECT_NEAR(tet_volume(box), 2.0 * 3.0 * 0.5 / 6.0, kTol);
  const double edge = 1.7;  // regular: L^3 / (6 sqrt 2)
  EXPECT_NEAR(tet_volume(regular_tet(edge)), std::pow(edge, 3) / (6.0 * std::sqrt(2.0)), kTol);
  TetNodes swapped = general_tet();  // an odd permutation flips the sign
  swapped.col(1).swap(swapped.col(2));
  EXPECT_NEAR(tet_volume(swapped), -tet_volume(general_tet()), kTol);
  // Rigid motions keep it.
  const TetNodes moved = (rotation() * general_tet()).colwise() + Vec3(5, -3, 2);
  EXPECT_NEAR(tet_volume(moved), tet_volume(general_tet()), kTol);
  EXPECT_NEAR(tet_geometry(general_tet()).volume, tet_volume(general_tet()), kTol);
}

TEST(fem_tetrahedron, GradientsReproduceALinearFieldExactly) {
  const TetNodes x = general_tet();
  const Vec3 g(0.7, -1.3, 2.9);
  const double c = 4.2;
  Eigen::Vector4d u;
  for (int a = 0; a < 4; ++a) u[a] = c + g.dot(x.col(a));
  const TetGradients grad = tet_gradients(x);
  EXPECT_LT((grad * u - g).norm(), 1e-12);
  EXPECT_LT(grad.rowwise().sum().norm(), 1e-12);  // sum_a grad N_a = grad 1 = 0
  // N_a(x_b) = delta_ab, so grad N_a . (x_b - x_0) = delta_ab - delta_a0.
  for (int a = 0; a < 4; ++a)
    for (int b = 1; b < 4; ++b)
      EXPECT_NEAR(grad.col(a).dot(x.col(b) - x.col(0)), double(a == b) - double(a == 0), 1e-12);
  // On the unit right tet they are the reference gradients.
  EXPECT_LT((tet_gradients(unit_right_tet()) - tet_reference_gradients()).norm(), kTol);
}

TEST(fem_tetrahedron, MetricOfTheReferenceTetIsTwoToTheMinusTwoThirdsM) {
  Mat3 m;
  m << 2, 1, 1, 1, 2, 1, 1, 1, 2;
  const Mat3 expected = std::pow(2.0, -2.0 / 3.0) * m;
  EXPECT_LT((tet_metric(unit_right_tet()) - expected).norm(), kTol);
}

TEST(fem_tetrahedron, MetricOfAScaledRotatedTet) {
  // x = s R xi + t: dxi/dx = R^T / s, so G = R (2^{-2/3} M / s^2) R^T.
  const double s = 0.37;
  const Mat3 r = rotation();
  const TetNodes x = (s * r * unit_right_tet()).colwise() + Vec3(1, 2, 3);
  Mat3 m;
  m << 2, 1, 1, 1, 2, 1, 1, 1, 2;
  const Mat3 expected = r * (std::pow(2.0, -2.0 / 3.0) * m / (s * s)) * r.transpose();
  EXPECT_LT((tet_metric(x) - expected).norm(), 1e-12 * expected.norm());
}

TEST(fem_tetrahedron, MetricOfARegularTetIsIsotropic) {
  // |grad N_a| = 1/h, h = L sqrt(2/3); sum_a n_a n_a^T = 4/3 I over the four
  // face normals, so G = 2^{-2/3} (4/3)(3/(2 L^2)) I = 2^{1/3} / L^2 I.
  const double edge = 0.8;
  const TetNodes x = rotation() * regular_tet(edge);
  const Mat3 expected = std::cbrt(2.0) / (edge * edge) * Mat3::Identity();
  EXPECT_LT((tet_metric(x) - expected).norm(), 1e-12 * expected.norm());
}

TEST(fem_tetrahedron, MetricDoesNotDependOnTheNodeOrdering) {
  const TetNodes x = general_tet();
  const Mat3 g0 = tet_metric(x);
  std::array<int, 4> p = {0, 1, 2, 3};
  int orderings = 0;
  do {
    TetNodes y;
    for (int a = 0; a < 4; ++a) y.col(a) = x.col(p[size_t(a)]);
    EXPECT_LT((tet_metric(y) - g0).norm(), 1e-12 * g0.norm());
    ++orderings;
  } while (std::next_permutation(p.begin(), p.end()));
  EXPECT_EQ(orderings, 24);
  // It equals 2^{-2/3} sum_a grad N_a grad N_a^T.
  const TetGradients grad = tet_gradients(x);
  EXPECT_LT((std::pow(2.0, -2.0 / 3.0) * grad * grad.transpose() - g0).norm(), 1e-12 * g0.norm());
}

TEST(fem_tetrahedron, CircumsphereDiameter) {
  // Unit right tet: centre (1/2, 1/2, 1/2), radius sqrt(3)/2.
  EXPECT_NEAR(tet_circumdiameter(unit_right_tet()), std::sqrt(3.0), kTol);
  // Regular tet of edge L: radius L sqrt(3/8).
  const double edge = 2.3;
  EXPECT_NEAR(tet_circumdiameter(rotation() * regular_tet(edge)), 2.0 * edge * std::sqrt(3.0 / 8.0), 1e-12);
  // Every node is at distance h/2 from the centre found independently.
  const TetNodes x = general_tet();
  const double h = tet_circumdiameter(x);
  Mat3 a;
  Vec3 rhs;
  for (int k = 0; k < 3; ++k) {
    a.row(k) = 2.0 * (x.col(k + 1) - x.col(0)).transpose();
    rhs[k] = x.col(k + 1).squaredNorm() - x.col(0).squaredNorm();
  }
  const Vec3 c = a.fullPivLu().solve(rhs);
  for (int k = 0; k < 4; ++k) EXPECT_NEAR((x.col(k) - c).norm(), h / 2, 1e-12);
}
