// The rigid-wall scene through Makefile.cases: straight-tube with
// scene.wall: rigid and a `fluid` section runs input, lumen, the lumen-only
// mesh and the flow solve (tunica-solve --scene fluid into
// runs/<case>/<level>/solve/), and nothing else (no wall, no centerlines);
// a second run does nothing; an edit of the fluid section re-runs the solve
// only.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "../support/testing.hpp"
#include "make_testing.hpp"

namespace tunica::testing {
namespace {

namespace fs = std::filesystem;

std::string rigid_tube_case(double resistance) {
  std::ifstream in(std::string(TUNICA_SOURCE_DIR) + "/cases/straight-tube/case.yaml");
  std::stringstream s;
  s << in.rdbuf();
  std::string text = s.str();
  const size_t at = text.find("wall: neo-hookean");
  EXPECT_NE(at, std::string::npos) << "cases/straight-tube/case.yaml changed";
  text.replace(at, 17, "wall: rigid");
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
  {
    std::ifstream csv(run_dir + "/solve/outlets.csv");
    std::string header, row, last;
    std::getline(csv, header);
    while (std::getline(csv, row))
      if (!row.empty()) last = row;
    std::stringstream h(header), l(last);
    std::map<std::string, double> value;
    for (std::string n, v; std::getline(h, n, ',') && std::getline(l, v, ',');) value[n] = std::stod(v);
    EXPECT_NEAR(value["outlet_tube_pressure"], 1000 * value["outlet_tube_flow"], 5e-3 * 300);
    EXPECT_NEAR(-value["inlet_flow"], 0.3, 1e-9);
  }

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

}  // namespace
}  // namespace tunica::testing
