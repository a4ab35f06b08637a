// The rigid-wall scene through Makefile.cases: straight-tube with
// scene.wall: rigid and a `fluid` section runs input, lumen, the lumen-only
// mesh and the flow solve (tunica-solve --scene fluid into
// runs/<case>/<level>/solve/), and nothing else (no wall, no centerlines);
// a second run does nothing; an edit of the fluid section re-runs the solve
// only.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include <Eigen/Core>

#include "../support/testing.hpp"
#include "io/msh_reader.hpp"
#include "make_testing.hpp"

namespace tunica::testing {
namespace {

namespace fs = std::filesystem;

std::string rigid_tube_case(double resistance) {
  std::string text = straight_tube_case_with_wall("rigid");
  text.replace(text.find("name: straight-tube"), 19, "name: rigid-tube");
  return text +
         "material:\n  fluid: {density: 1.06, viscosity: 0.04}\n"
         "fluid:\n"
         "  inlet: {face: inlet, flow: 0.3 mL/s}\n"
         "  outlets:\n    outlet_tube: {type: resistance, R: " +
         std::to_string(resistance) +
         "}\n"
         "time: {dt: 1, steps: 1, quasi_static: true}\n";
}

TEST(RigidScene, RunsLumenMeshSolveAndNothingElse) {
  const TempDir root("rigid-scene");
  const std::string case_dir = root / "rigid-tube", runs = root / "runs";
  write_file(case_dir + "/case.yaml", rigid_tube_case(1000));
  RunResult r = run(make(runs, "CASE=" + case_dir + " LEVEL=coarse all"));
  ASSERT_EQ(r.code, 0) << r.output;
  const std::string run_dir = runs + "/rigid-tube/coarse";
  EXPECT_NE(r.output.find("scene wall=rigid: lumen mesh solve up to date"), std::string::npos) << r.output;
  for (const char* tool : {"tunica-case", "tunica-spline", "tunica-mesh", "tunica-solve"})
    EXPECT_NE(r.output.find(tool), std::string::npos) << tool << " did not run:\n" << r.output;
  for (const char* tool : {"tunica-wall", "tunica-centerline", "tunica-fiber"})
    EXPECT_EQ(r.output.find(tool), std::string::npos) << tool << " ran:\n" << r.output;
  for (const char* f : {"lumen.vtp", "mesh.msh", "solve/outlets.csv", "solve/results.xdmf", "solve/results.h5",
                        "solve/solver-log.json"})
    EXPECT_TRUE(fs::exists(run_dir + "/" + f)) << f;
  for (const char* f : {"exterior.vtp", "centerlines.vtp"}) EXPECT_FALSE(fs::exists(run_dir + "/" + f)) << f;
  // The outlet carries the resistance: its mean pressure is R Q (Q = 0.3).
  auto value = last_row(run_dir + "/solve/outlets.csv");
  EXPECT_NEAR(value["outlet_tube_pressure"], 1000 * value["outlet_tube_flow"], 5e-3 * 300);
  EXPECT_NEAR(-value["inlet_flow"], 0.3, 1e-9);

  // Nothing to do the second time.
  r = run(make(runs, "CASE=" + case_dir + " LEVEL=coarse all"));
  ASSERT_EQ(r.code, 0) << r.output;
  for (const char* tool : {"tunica-spline", "tunica-mesh", "tunica-solve"})
    EXPECT_EQ(r.output.find(tool), std::string::npos) << tool << " re-ran:\n" << r.output;

  // A new resistance: the solve only.
  write_file(case_dir + "/case.yaml", rigid_tube_case(2000));
  r = run(make(runs, "CASE=" + case_dir + " LEVEL=coarse all"));
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("tunica-solve"), std::string::npos) << r.output;
  for (const char* tool : {"tunica-case", "tunica-spline", "tunica-mesh"})
    EXPECT_EQ(r.output.find(tool), std::string::npos) << tool << " re-ran:\n" << r.output;
}

// Issue 8: the inflow flux equals Q exactly on the SimVascular demo's aorta
// inlet, a segmented, non-circular section (its radius from the centroid
// varies by the figure printed), meshed coarsely by the pipeline as a rigid
// scene; the inflow construction is what is checked, not the flow.
TEST(RigidScene, DemoProjectsNonCircularInletCarriesQExactly) {
  const TempDir root("rigid-demo");
  const std::string case_dir = root / "demo", runs = root / "runs";
  const double Q = 5.0;  // mL/s
  write_file(case_dir + "/case.yaml",
             "name: demo\nscene:\n  wall: rigid\ngeometry:\n  project: " + demo_dir() +
                 "\n  branches: [aorta, right_iliac]\n"
                 "lumen:\n  elements_per_circle: {coarse: 24}\n"
                 "mesh:\n  size: {coarse: {relative: 0.8}}\n  layers: 1\n"
                 "material:\n  fluid: {density: 1.06, viscosity: 0.04}\n"
                 "fluid:\n  inlet: {face: inlet, flow: " + std::to_string(Q) + " mL/s}\n"
                 "  outlets:\n    outlet_aorta: {type: resistance, R: 1000}\n"
                 "    outlet_right_iliac: {type: resistance, R: 4000}\n"
                 "time: {dt: 1, steps: 1, quasi_static: true}\n"
                 // The flow itself is not solved (the first iterate is accepted:
                 // atol above any residual): the step writes the prescribed
                 // inflow, whose flux outlets.csv measures.
                 "solver:\n  newton: {atol: 1e30}\n");
  RunResult r = run(make(runs, "CASE=" + case_dir + " LEVEL=coarse all"));
  ASSERT_EQ(r.code, 0) << r.output;
  const std::string run_dir = runs + "/demo/coarse";
  // How far from circular the meshed inlet is: its rim's distance to the centroid.
  const auto mesh = io::read_msh(run_dir + "/mesh.msh");
  const auto& inlet = mesh.faces.at("inlet");
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  std::set<int> nodes;
  for (const auto& t : inlet) nodes.insert(t.begin(), t.end());
  for (int n : nodes) c += mesh.nodes[size_t(n)];
  c /= double(nodes.size());
  std::map<std::pair<int, int>, int> edge_count;  // the rim: edges of one inlet triangle
  for (const auto& t : inlet)
    for (int k = 0; k < 3; ++k) ++edge_count[std::minmax(t[size_t(k)], t[size_t((k + 1) % 3)])];
  double rmin = 1e300, rmax = 0;
  for (const auto& [e, n] : edge_count)
    if (n == 1)
      for (int v : {e.first, e.second}) {
        const double d = (mesh.nodes[size_t(v)] - c).norm();
        rmin = std::min(rmin, d), rmax = std::max(rmax, d);
      }
  std::printf("demo inlet: %zu triangles, rim radius %.4f to %.4f cm (ratio %.3f)\n", inlet.size(), rmin, rmax,
              rmax / rmin);
  EXPECT_GT(rmax / rmin, 1.02) << "the demo's inlet is expected not to be a circle";
  auto value = last_row(run_dir + "/solve/outlets.csv");
  ASSERT_TRUE(value.count("inlet_flow")) << "no inlet_flow column in outlets.csv";
  EXPECT_NEAR(-value["inlet_flow"], Q, 1e-8 * Q);
}

}  // namespace
}  // namespace tunica::testing
