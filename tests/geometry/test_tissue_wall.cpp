// Tissue surface creation (paper Sec. 2.1.2): exterior contour points on the
// rays from the centroid, at (1 + delta) times the lumen distance.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "core/config.hpp"
#include "core/error.hpp"
#include "geometry/tissue_wall.hpp"

using namespace tunica;
using Eigen::Vector3d;

namespace {
data::Branch irregular_branch() {
  data::Branch b;
  b.name = "v";
  for (int k = 0; k < 3; ++k) {
    data::Contour c;
    c.id = 10 + k;
    for (int i = 0; i < 7; ++i) {
      const double t = 2 * M_PI * i / 7;
      c.contour_points.emplace_back((1 + 0.3 * std::sin(2 * t)) * std::cos(t) + 0.2,
                                    0.6 * std::sin(t) - 0.1, double(k));
    }
    b.contours.contours.push_back(c);
  }
  return b;
}
}  // namespace

TEST(TissueWall, PointsOnRaysFromTheCentroidScaledByOnePlusDelta) {
  geometry::ThicknessRatio delta;
  delta.global = 0.1;
  delta.branch["v"] = 0.2;
  delta.contour["v"][11] = 0.35;
  const auto lumen = irregular_branch();
  const auto ext = geometry::exterior_branches({lumen}, delta)[0];
  for (size_t k = 0; k < 3; ++k) {
    const auto& lc = lumen.contours.contours[k];
    const auto& ec = ext.contours.contours[k];
    Vector3d c = Vector3d::Zero();
    for (const auto& p : lc.contour_points) c += p;
    c /= double(lc.contour_points.size());
    const double d = lc.id == 11 ? 0.35 : 0.2;  // contour beats branch beats global
    for (size_t i = 0; i < lc.contour_points.size(); ++i) {
      const Vector3d a = lc.contour_points[i] - c, b = ec.contour_points[i] - c;
      EXPECT_NEAR(b.norm(), (1 + d) * a.norm(), 1e-12);
      EXPECT_NEAR(a.normalized().dot(b.normalized()), 1.0, 1e-12);  // collinear, same side
    }
  }
}

TEST(TissueWall, NonPositiveDeltaIsRefusedNamingTheKey) {
  const std::string file = ::testing::TempDir() + "/tw-case.yaml";
  std::ofstream(file) << "name: t\nwall:\n  delta: 0.1\n  contours: {v: {3: -0.2}}\n";
  const auto config = CaseConfig::load(file);
  try {
    geometry::read_thickness_ratio(config.section("wall"));
    FAIL() << "negative delta accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("wall.contours.v.3"), std::string::npos) << e.what();
  }
}
