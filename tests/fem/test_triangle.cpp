// The 3-node boundary triangle (common/fem/triangle.hpp): area-weighted
// normals and areas against hand values, shape functions.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

#include "fem/triangle.hpp"

using namespace tunica::fem;

TEST(fem_triangle, RightTriangleInTheXyPlane) {
  TriNodes x;
  x << 0, 2, 0,  //
      0, 0, 3,   //
      1, 1, 1;
  EXPECT_NEAR(tri_area(x), 3.0, 1e-15);
  EXPECT_LT((tri_area_normal(x) - Eigen::Vector3d(0, 0, 3)).norm(), 1e-15);
  TriNodes flipped = x;  // the other orientation points the other way
  flipped.col(1).swap(flipped.col(2));
  EXPECT_LT((tri_area_normal(flipped) + tri_area_normal(x)).norm(), 1e-15);
  EXPECT_LT((tri_unit_normal(x) - Eigen::Vector3d::UnitZ()).norm(), 1e-15);
}

TEST(fem_triangle, RotatedEquilateralTriangle) {
  const double side = 1.3;
  TriNodes x;
  x << 0, side, side / 2,  //
      0, 0, side * std::sqrt(3.0) / 2, 0, 0, 0;
  const Eigen::Matrix3d r = Eigen::AngleAxisd(1.1, Eigen::Vector3d(0.3, 1, -0.4).normalized()).toRotationMatrix();
  const TriNodes y = (r * x).colwise() + Eigen::Vector3d(2, -1, 4);
  EXPECT_NEAR(tri_area(y), std::sqrt(3.0) / 4 * side * side, 1e-14);
  const Eigen::Vector3d n = tri_unit_normal(y);
  EXPECT_NEAR(n.norm(), 1.0, 1e-15);
  for (int a = 0; a < 3; ++a) EXPECT_NEAR(n.dot(y.col((a + 1) % 3) - y.col(a)), 0.0, 1e-14);
  EXPECT_LT((n - r.col(2)).norm(), 1e-14);  // the rotated +z
}

TEST(fem_triangle, ShapeFunctions) {
  const TriShape n = tri_shape({0.2, 0.3});
  EXPECT_NEAR(n.sum(), 1.0, 1e-15);
  EXPECT_DOUBLE_EQ(n[0], 0.5);
  TriNodes x;
  x << 0, 1, 0, 0, 0, 1, 5, 5, 5;
  EXPECT_LT((tri_map(x, {0.2, 0.3}) - Eigen::Vector3d(0.2, 0.3, 5)).norm(), 1e-15);
  EXPECT_LT((tri_map(x, {1, 0}) - x.col(1)).norm(), 1e-15);
}
