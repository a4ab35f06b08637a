// Bad input to tunica-spline / tunica-wall: exit code 1, a message naming the
// file and the contour (or key), and no output file.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <filesystem>

#include "../support/testing.hpp"
#include "io/simvascular.hpp"

using namespace tunica;
using namespace tunica::testing;
namespace fs = std::filesystem;

namespace {

class BadInput : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::make_unique<TempDir>("bad");
    const auto r = run(bin("tunica-case") + " --kind " + kind() + " --out " + dir_->str());
    ASSERT_EQ(r.code, 0) << r.output;
  }
  virtual std::string kind() const { return "straight-tube"; }
  std::string ctgr(const std::string& branch) const { return *dir_ / ("Segmentations/" + branch + ".ctgr"); }
  data::ContourGroup group(const std::string& branch) const { return io::read_ctgr(ctgr(branch)); }
  void save(const std::string& branch, const data::ContourGroup& g) const { io::write_ctgr(ctgr(branch), g); }

  // Runs `tool`; expects exit 1, every fragment in the message, and no output.
  void expect_refused(const std::string& tool, const std::vector<std::string>& fragments) {
    const std::string out = *dir_ / "out";
    const auto r = run(bin(tool) + " --case " + (*dir_ / "case.yaml") + " --out " + out);
    EXPECT_EQ(r.code, 1) << r.output;
    for (const auto& f : fragments) EXPECT_NE(r.output.find(f), std::string::npos) << "missing '" << f << "' in: " << r.output;
    const bool empty = !fs::exists(out) || fs::is_empty(out);
    EXPECT_TRUE(empty) << "output written despite the error";
  }
  std::unique_ptr<TempDir> dir_;
};

class BadJunction : public BadInput {
  std::string kind() const override { return "t-junction"; }
};

}  // namespace

TEST_F(BadInput, NonCoplanarContourPoints) {
  auto g = group("tube");
  auto& c = g.contours[2];
  c.contour_points[3] += 0.3 * c.path_point.tangent;
  save("tube", g);
  expect_refused("tunica-spline", {"tube.ctgr", "contour " + std::to_string(c.id), "coplanar"});
}

TEST_F(BadInput, ContourPlaneMissesItsPathPoint) {
  auto g = group("tube");
  auto& c = g.contours[1];
  c.path_point.pos += 0.5 * c.path_point.tangent;
  save("tube", g);
  expect_refused("tunica-spline", {"tube.ctgr", "contour " + std::to_string(c.id), "path point"});
}

TEST_F(BadInput, ContoursThatCrossAlongThePath) {
  auto g = group("tube");
  // Swap the geometry of two contours' neighbours: contour 1 tilted through contour 2.
  auto& c = g.contours[1];
  const auto& next = g.contours[2];
  const Eigen::Vector3d centre = next.path_point.pos;
  const Eigen::Vector3d t = c.path_point.tangent.normalized();
  const Eigen::Vector3d u = (c.contour_points[0] - c.path_point.pos).normalized();
  // Rotate contour 1 by 80 degrees about u and move it onto contour 2's centre.
  const double a = 80 * M_PI / 180;
  auto rot = [&](const Eigen::Vector3d& v) {
    return v * std::cos(a) + u.cross(v) * std::sin(a) + u * u.dot(v) * (1 - std::cos(a));
  };
  for (auto& p : c.contour_points) p = centre + rot(p - c.path_point.pos);
  c.path_point.pos = centre;
  c.path_point.tangent = rot(t);
  save("tube", g);
  expect_refused("tunica-spline", {"tube.ctgr", "crosses contour"});
}

TEST_F(BadInput, PathWithFewerThanTwoContours) {
  auto g = group("tube");
  g.contours.resize(1);
  save("tube", g);
  expect_refused("tunica-spline", {"tube.ctgr", "at least 2"});
}

TEST_F(BadInput, NonPositiveThicknessRatio) {
  std::ofstream(*dir_ / "case.yaml", std::ios::app) << "";
  // Rewrite the wall section with delta = 0.
  std::ifstream in(*dir_ / "case.yaml");
  std::string text((std::istreambuf_iterator<char>(in)), {});
  const auto pos = text.find("delta:");
  ASSERT_NE(pos, std::string::npos) << text;
  text.replace(pos, text.find('\n', pos) - pos, "delta: 0");
  write_file(*dir_ / "case.yaml", text);
  expect_refused("tunica-wall", {"case.yaml", "wall.delta", "> 0"});
}

TEST_F(BadJunction, BranchesWhoseLoftsDoNotMeet) {
  auto g = group("side");
  // Move the side branch 5 cm away from the main tube.
  for (auto& c : g.contours) {
    for (auto& p : c.contour_points) p.z() += 5.0;
    c.path_point.pos.z() += 5.0;
  }
  save("side", g);
  expect_refused("tunica-spline", {"side.ctgr", "does not meet"});
}

TEST_F(BadInput, ThicknessRatioForABranchThatDoesNotExist) {
  std::ifstream in(*dir_ / "case.yaml");
  std::string text((std::istreambuf_iterator<char>(in)), {});
  const auto pos = text.find("delta:");
  ASSERT_NE(pos, std::string::npos) << text;
  text.insert(text.find('\n', pos) + 1, "  branches: {tubee: 0.2}\n");
  write_file(*dir_ / "case.yaml", text);
  expect_refused("tunica-wall", {"case.yaml", "wall.branches.tubee", "tube"});
}
