// The contours' radius field (geometry/radius_field.hpp): exact on the
// tubes the sections describe, graded off them by the slope, and a thin
// branch's radius where it leaves a large one.
#include <gtest/gtest.h>

#include <cmath>

#include "geometry/radius_field.hpp"

namespace tunica::geometry {
namespace {

// Sections of a straight branch from `start` along `dir`, radius linear in arc length.
std::vector<Section> branch(const Vec3& start, const Vec3& dir, double length, double r0, double r1, int n) {
  std::vector<Section> out;
  for (int k = 0; k < n; ++k) {
    const double t = double(k) / (n - 1);
    Section s;
    s.contour_id = k, s.centroid = start + t * length * dir, s.normal = dir, s.radius = r0 + t * (r1 - r0);
    out.push_back(s);
  }
  return out;
}

TEST(RadiusField, IsTheTaperedTubesRadiusOnItsSurfaceAndAxis) {
  const RadiusField field({branch(Vec3::Zero(), Vec3::UnitZ(), 10, 1.0, 0.5, 6)}, 0.3);
  for (double z : {0.0, 1.0, 3.7, 5.0, 9.2, 10.0}) {
    const double r = 1.0 - 0.05 * z;
    EXPECT_NEAR(field(Vec3(0, 0, z)), r, 1e-12) << z;                            // axis
    EXPECT_NEAR(field(Vec3(r * std::cos(z), r * std::sin(z), z)), r, 1e-12) << z;  // surface
  }
  EXPECT_DOUBLE_EQ(field.smallest(), 0.5);
  EXPECT_DOUBLE_EQ(field.largest(), 1.0);
}

TEST(RadiusField, GrowsWithTheSlopeAwayFromTheTube) {
  const RadiusField field({branch(Vec3::Zero(), Vec3::UnitZ(), 10, 0.4, 0.4, 3)}, 0.3);
  for (double d : {0.4, 1.0, 2.5, 7.0}) EXPECT_NEAR(field(Vec3(d, 0, 5)), 0.4 + 0.3 * (d - 0.4), 1e-12) << d;
}

TEST(RadiusField, AThinBranchSetsItsOwnRadiusAtItsOriginAndFadesIntoTheParent) {
  // Parent r = 1 along z; a child r = 0.2 leaving along +x from the axis at z = 5.
  const RadiusField field({branch(Vec3::Zero(), Vec3::UnitZ(), 10, 1, 1, 11),
                           branch(Vec3(0, 0, 5), Vec3::UnitX(), 4, 0.2, 0.2, 9)},
                          0.3);
  EXPECT_NEAR(field(Vec3(1, 0, 5)), 0.2, 1e-12);         // the child's origin on the parent's wall
  EXPECT_NEAR(field(Vec3(3, 0.2, 5)), 0.2, 1e-12);       // the child's own wall
  EXPECT_NEAR(field(Vec3(0, 1, 5)), 0.2 + 0.3 * 0.8, 1e-12);  // a quarter turn round the parent: graded
  EXPECT_NEAR(field(Vec3(-1, 0, 0.5)), 1.0, 1e-12);       // far from the child: the parent's
}

}  // namespace
}  // namespace tunica::geometry
