// tunica-fiber as the pipeline runs it: fibers.h5 that the solver's reader
// accepts, fibers.vtu, the case's fiber section, the stress baseline against
// the morphology method on the T-junction, and the refusal of bad input
// (exit 1, a message naming the file, no output).
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <filesystem>

#include "fiber/generator.hpp"
#include "fiber_testing.hpp"
#include "io/fiber_file.hpp"
#include "io/xdmf.hpp"

namespace tunica::testing {
namespace {

namespace fs = std::filesystem;
constexpr double kDeg = 3.14159265358979323846 / 180.0;

std::string fiber_tool(const FiberCase& c, const std::string& out, const std::string& extra = "") {
  return bin("tunica-fiber") + " --mesh " + c.mesh_file + " --centerlines " + c.centerlines_file + " --out " + out +
         " " + extra;
}

std::vector<Eigen::Vector3d> vectors(const std::string& file, const std::string& name) {
  const auto v = io::read_h5_dataset(file, name);
  std::vector<Eigen::Vector3d> out(v.size() / 3);
  for (size_t i = 0; i < out.size(); ++i) out[i] = {v[3 * i], v[3 * i + 1], v[3 * i + 2]};
  return out;
}

void expect_no_output(const std::string& dir) {
  EXPECT_FALSE(fs::exists(dir + "/fibers.h5"));
  EXPECT_FALSE(fs::exists(dir + "/fibers.vtu"));
  if (fs::exists(dir))
    for (const auto& e : fs::directory_iterator(dir)) ADD_FAILURE() << "left behind: " << e.path();
}

TEST(FiberTool, WritesFilesTheSolverReadsWithTheCaseAngles) {
  const auto& c = fiber_case("t-junction");
  ASSERT_TRUE(c.error.empty()) << c.error;
  TempDir dir("fiber-tool");
  // The case's fiber section: theta and gamma, and a branch of its own.
  write_file(dir / "case.yaml", "fiber:\n  theta: 30 deg\n  gamma: 5 deg\n  branches: {side: {theta: 60 deg}}\n");
  const RunResult r = run(fiber_tool(c, dir / "out", "--case " + dir / "case.yaml"));
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("fibers.h5"), std::string::npos) << r.output;
  // The solver's reader: format, quadrature rule, mesh signature, unit vectors.
  const auto mesh = io::read_msh(c.mesh_file, {{"wall"}, {}});
  const auto fibers = io::read_fiber_file(dir / "out/fibers.h5", mesh);
  ASSERT_EQ(fibers.size(), mesh.tets.size() * 5);
  const auto e_a = vectors(dir / "out/fibers.h5", "/e_a"), e_c = vectors(dir / "out/fibers.h5", "/e_c"),
             e_r = vectors(dir / "out/fibers.h5", "/e_r");
  long main = 0, side = 0;
  for (size_t i = 0; i < fibers.size(); ++i) {
    const double gamma = 5 * kDeg, cg = std::cos(gamma);
    const double a = fibers[i].a0.dot(e_a[i]), cc = fibers[i].a0.dot(e_c[i]);
    ASSERT_NEAR(fibers[i].a0.dot(e_r[i]), std::sin(gamma), 1e-12);
    ASSERT_NEAR(fibers[i].b0.dot(e_c[i]), -cc, 1e-12);
    // theta from a0: 30 deg on the main line's points, 60 on the side's.
    const double theta = std::atan2(cc / cg, a / cg) / kDeg;
    if (std::abs(theta - 30) < 1e-9) ++main;
    else if (std::abs(theta - 60) < 1e-9) ++side;
    else ADD_FAILURE() << "point " << i << ": theta " << theta;
  }
  std::printf("t-junction: %ld points at theta 30 deg (main line), %ld at 60 deg (side line)\n", main, side);
  EXPECT_GT(main, 0);
  EXPECT_GT(side, 0);
  // fibers.vtu: the wall mesh with the vectors at nodes and cells.
  const auto grid = io::read_vtu(dir / "out/fibers.vtu");
  EXPECT_EQ(grid.tetrahedra.size(), mesh.tets.size());
  for (const char* name : {"e_r", "e_c", "e_a", "fiber_a0", "fiber_b0"}) {
    ASSERT_TRUE(grid.point_data.count(name)) << name;
    ASSERT_TRUE(grid.cell_data.count(name)) << name;
    EXPECT_EQ(grid.point_data.at(name).values.size(), 3 * grid.points.size()) << name;
    EXPECT_EQ(grid.cell_data.at(name).values.size(), 3 * grid.tetrahedra.size()) << name;
  }
}

TEST(FiberTool, MorphologyBeatsStressOnTheJunctionAxis) {
  const auto& c = fiber_case("t-junction");
  ASSERT_TRUE(c.error.empty()) << c.error;
  TempDir dir("fiber-stress");
  const TrueGeometry g(c);
  double mean[2][2] = {{0, 0}, {0, 0}};  // [method][outside, junction]
  for (int m = 0; m < 2; ++m) {
    const std::string method = m ? "stress" : "morphology", out = dir / method;
    const RunResult r = run(fiber_tool(c, out, "--method " + method));
    ASSERT_EQ(r.code, 0) << r.output;
    const auto e_a = vectors(out + "/fibers.h5", "/e_a"), e_c = vectors(out + "/fibers.h5", "/e_c"),
               e_r = vectors(out + "/fibers.h5", "/e_r"), x = vectors(out + "/fibers.h5", "/quadrature_points");
    double sum[2] = {0, 0}, n[2] = {0, 0}, orth = 0;
    for (size_t i = 0; i < x.size(); ++i) {
      orth = std::max({orth, std::abs(e_a[i].dot(e_c[i])), std::abs(e_a[i].dot(e_r[i])), std::abs(e_c[i].dot(e_r[i])),
                       std::abs(e_r[i].cross(e_c[i]).dot(e_a[i]) - 1)});
      const int b = g.wall_branch(x[i]) >= 0 ? g.wall_branch(x[i]) : g.nearest_branch(x[i]);
      const Eigen::Vector3d t = g.axis_tangent(size_t(b), x[i]);
      const double angle = std::atan2(e_a[i].cross(t).norm(), std::abs(e_a[i].dot(t))) / kDeg;
      const int j = g.junction(x[i]) >= 0;
      sum[j] += angle, n[j] += 1;
    }
    EXPECT_LE(orth, 1e-10) << method;
    for (int j = 0; j < 2; ++j) mean[m][j] = sum[j] / n[j];
    std::printf("t-junction, %s: mean angle of e_a to the true axis %.2f deg outside, %.2f deg in the junction region\n",
                method.c_str(), mean[m][0], mean[m][1]);
  }
  EXPECT_LT(mean[0][1], mean[1][1]) << "the paper's claim: the morphology method is better at the junction";
  EXPECT_LT(mean[0][0], mean[1][0]);
}

class FiberBadInput : public ::testing::Test {
 protected:
  void expect_refused(const std::string& command, const std::string& needle, const std::string& out) {
    const RunResult r = run(command);
    EXPECT_EQ(r.code, 1) << command << "\n" << r.output;
    EXPECT_NE(r.output.find(needle), std::string::npos) << "message lacks '" << needle << "':\n" << r.output;
    expect_no_output(out);
  }
};

TEST_F(FiberBadInput, MeshWithoutWallRegion) {
  const auto& c = fiber_case("t-junction");
  ASSERT_TRUE(c.error.empty()) << c.error;
  TempDir dir("fiber-bad-mesh");
  // A one-tetrahedron gmsh mesh with a fluid volume only.
  write_file(dir / "fluid.msh",
             "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$PhysicalNames\n1\n3 1 \"fluid\"\n$EndPhysicalNames\n"
             "$Nodes\n4\n1 0 0 0\n2 1 0 0\n3 0 1 0\n4 0 0 1\n$EndNodes\n$Elements\n1\n1 4 2 1 1 1 2 3 4\n$EndElements\n");
  expect_refused(bin("tunica-fiber") + " --mesh " + dir / "fluid.msh" + " --centerlines " + c.centerlines_file +
                     " --out " + dir / "out",
                 "fluid.msh", dir / "out");
}

TEST_F(FiberBadInput, CenterlinesOfAnotherCase) {
  const auto& c = fiber_case("t-junction");
  const auto& other = fiber_case("straight-tube");
  ASSERT_TRUE(c.error.empty() && other.error.empty()) << c.error << other.error;
  TempDir dir("fiber-bad-lines");
  expect_refused(bin("tunica-fiber") + " --mesh " + c.mesh_file + " --centerlines " + other.centerlines_file + " --out " +
                     dir / "out",
                 "do not reach the wall", dir / "out");
}

TEST_F(FiberBadInput, ThetaOutOfRange) {
  const auto& c = fiber_case("t-junction");
  ASSERT_TRUE(c.error.empty()) << c.error;
  TempDir dir("fiber-bad-theta");
  expect_refused(fiber_tool(c, dir / "out", "--theta 95"), "theta must be in [0, 90] deg", dir / "out");
  write_file(dir / "case.yaml", "fiber:\n  theta: -10 deg\n");
  expect_refused(fiber_tool(c, dir / "out", "--case " + dir / "case.yaml"), "fiber.theta", dir / "out");
  write_file(dir / "typo.yaml", "fiber:\n  tehta: 40 deg\n");
  expect_refused(fiber_tool(c, dir / "out", "--case " + dir / "typo.yaml"), "did you mean 'theta'", dir / "out");
  write_file(dir / "clash.yaml",
             "material:\n  wall: {model: goh, mu: 1, k1: 1, k2: 1, theta: 40 deg, bulk_modulus: 1}\nfiber:\n  theta: 45 deg\n");
  expect_refused(fiber_tool(c, dir / "out", "--case " + dir / "clash.yaml"), "disagrees with material.wall.theta",
                 dir / "out");
  write_file(dir / "branch.yaml", "fiber:\n  branches: {nowhere: {theta: 40 deg}}\n");
  expect_refused(fiber_tool(c, dir / "out", "--case " + dir / "branch.yaml"), "outlet_nowhere", dir / "out");
}

}  // namespace
}  // namespace tunica::testing
