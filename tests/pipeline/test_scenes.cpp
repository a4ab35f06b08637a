// Scene minimality (issue 9, architecture.md 3): `make ... all` runs exactly the
// stages a scene needs, and the solver assembles only the physics present.
// straight-tube with scene.wall set to each value; the tools that ran are
// read from make's output (each stage echoes its command line).
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "../solver/solver_testing.hpp"
#include "../support/testing.hpp"
#include "make_testing.hpp"

namespace tunica::testing {
namespace {

const std::vector<std::string> kTools = {"tunica-case",       "tunica-spline", "tunica-wall", "tunica-mesh",
                                         "tunica-centerline", "tunica-fiber",  "tunica-solve"};

std::set<std::string> tools_run(const std::string& make_output) {
  std::set<std::string> ran;
  std::istringstream lines(make_output);
  for (std::string line; std::getline(lines, line);)
    for (const auto& tool : kTools)
      if (line.rfind("build/bin/" + tool + " ", 0) == 0 || line.find("/bin/" + tool + " ") != std::string::npos)
        ran.insert(tool);
  return ran;
}

struct Scene {
  std::string wall;
  std::set<std::string> stages;  // the tools `all` must run, and no other
  std::string extra;             // case.yaml sections the scene needs
};

class SceneStages : public ::testing::TestWithParam<Scene> {};

TEST_P(SceneStages, AllRunsExactlyTheScenesStages) {
  const Scene& scene = GetParam();
  TempDir root("scene-" + scene.wall);
  const std::string case_dir = root / "tube";
  write_file(case_dir + "/case.yaml", straight_tube_case_with_wall(scene.wall) + scene.extra);
  const RunResult r = run(make(root / "runs", "CASE=" + case_dir + " LEVEL=coarse all"));
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_EQ(tools_run(r.output), scene.stages) << r.output;
}

INSTANTIATE_TEST_SUITE_P(
    Scenes, SceneStages,
    ::testing::Values(
        Scene{"rigid",
              {"tunica-case", "tunica-spline", "tunica-mesh", "tunica-solve"},
              "material:\n  fluid: {density: 1.06, viscosity: 0.04}\n"
              "fluid:\n  inlet: {face: inlet, flow: 0.3 mL/s}\n"
              "  outlets:\n    outlet_tube: {type: resistance, R: 1000}\n"
              "time: {dt: 1, steps: 1, quasi_static: true}\n"},
        Scene{"neo-hookean", {"tunica-case", "tunica-spline", "tunica-wall", "tunica-mesh"}, ""},
        Scene{"goh",
              {"tunica-case", "tunica-spline", "tunica-wall", "tunica-mesh", "tunica-centerline", "tunica-fiber"},
              ""}),
    [](const ::testing::TestParamInfo<Scene>& info) {
      std::string n = info.param.wall;
      std::replace(n.begin(), n.end(), '-', '_');
      return n;
    });

// The solver's log lists the physics it assembled: the rigid-wall flow has
// no mesh motion and no fibres; a neo-Hookean wall no fibre terms, a GOH
// wall fibre terms.
TEST(ScenePhysics, SolverLogListsWhatWasAssembled) {
  TempDir dir("scene-physics");
  const std::string mesh = dir / "quarter.msh";
  write_quarter_tube(mesh, TubeWall{}, 0.06);
  auto physics = [&](const std::string& name, const std::string& material, const std::string& args) {
    write_file(dir / (name + ".yaml"), inflation_case(material, 1000, 1));
    const RunResult r = solve(dir / (name + ".yaml"), mesh, dir / name, args);
    EXPECT_EQ(r.code, 0) << r.output;
    return nlohmann::json::parse(std::ifstream(dir / (name + "/solver-log.json")))["physics"];
  };
  const auto nh = physics("nh", "{model: neo-hookean, mu: 100 kPa, bulk_modulus: 5000 kPa}", "");
  EXPECT_FALSE(nh["fibres"].get<bool>()) << nh.dump();
  EXPECT_FALSE(nh["mesh_motion"].get<bool>());
  EXPECT_EQ(nh["regions"].size(), 1u);
  write_tube_fibers(dir / "fibers.h5", mesh, 0.8);
  const auto goh = physics("goh", "{model: goh, mu: 21.4 kPa, k1: 1018.8 kPa, k2: 20, kappa: 0, theta: 47 deg, "
                                  "bulk_modulus: 207.1 kPa}",
                           "--fibers " + (dir / "fibers.h5"));
  EXPECT_TRUE(goh["fibres"].get<bool>()) << goh.dump();

  // The rigid-wall flow on the lumen of straight-tube's coarse mesh.
  const std::string runs = dir / "runs";
  ASSERT_EQ(run(make(runs, "CASE=straight-tube LEVEL=coarse mesh")).code, 0);
  write_file(dir / "flow.yaml",
             "material:\n  fluid: {density: 1.06, viscosity: 0.04}\n"
             "fluid:\n  inlet: {face: inlet, flow: 0.3 mL/s}\n"
             "  outlets:\n    outlet_tube: {type: rcr, R_p: 100, C: 1e-4, R_d: 1000}\n"
             "time: {dt: 0.01, steps: 1}\n");
  const RunResult r = run(bin("tunica-solve") + " --scene fluid --case " + (dir / "flow.yaml") + " --mesh " +
                          runs + "/straight-tube/coarse/mesh.msh --out " + (dir / "flow"));
  ASSERT_EQ(r.code, 0) << r.output;
  const auto flow = nlohmann::json::parse(std::ifstream(dir / "flow/solver-log.json"))["physics"];
  EXPECT_FALSE(flow["mesh_motion"].get<bool>()) << flow.dump();
  EXPECT_FALSE(flow["fibres"].get<bool>());
  EXPECT_TRUE(flow["regions"].contains("fluid"));
  EXPECT_FALSE(flow["regions"].contains("wall")) << "the rigid-wall flow assembled the wall";
  EXPECT_EQ(flow["outlets"]["outlet_tube"]["type"], "rcr");
}


// Named variants (case.yaml variants, docs/case-format.md): a variant runs
// only its own stages, in runs/<case>/<level>/variants/<name>/, on the case's
// mesh and centerlines; it solves with its own material (a stiffer wall
// stores less of the same inflow); `make compare` plots the
// variants' outlets together; an unknown variant is refused.
TEST(Variants, RunOnlyTheirOwnStagesOnTheCasesMesh) {
  TempDir root("scene-variants");
  const std::string case_dir = root / "tube";
  std::filesystem::create_directories(case_dir);
  // straight-tube, meshed coarser (the runs are what costs here).
  std::string tube = straight_tube_case_with_wall("neo-hookean");
  const std::string size = "size: {coarse: {relative: 0.25}";
  ASSERT_NE(tube.find(size), std::string::npos) << "cases/straight-tube/case.yaml changed";
  tube.replace(tube.find(size), size.size(), "layers: 1\n  size: {coarse: {relative: 0.4}");
  write_file(case_dir + "/case.yaml",
             tube +
                 "material:\n"
                 "  wall: {model: neo-hookean, mu: 100 kPa, bulk_modulus: 1000 kPa, density: 1.2}\n"
                 "  fluid: {density: 1.0, viscosity: 0.04}\n"
                 "fluid:\n  inlet: {face: inlet, flow: 3 mL/s, ramp: 0.005 s}\n"
                 "  outlets:\n    outlet_tube: {type: resistance, R: 4000}\n"
                 "boundary_conditions:\n  wall_inlet: {type: fixed_axial}\n  wall_outlet_tube: {type: fixed_axial}\n"
                 "time: {dt: 2e-3 s, steps: 5}\n"
                 "solver: {linear: reused-lu}\n"
                 "variants:\n"
                 "  stiff: {material.wall.mu: 400 kPa}\n"
                 "  goh: {scene.wall: goh, material.wall: {model: goh, mu: 21.4 kPa, k1: 1018.8 kPa, k2: 20,\n"
                 "                                        kappa: 0, theta: 47 deg, bulk_modulus: 207.1 kPa}}\n");
  const std::string runs = root / "runs", run_dir = runs + "/tube/coarse";
  RunResult r = run(make(runs, "CASE=" + case_dir + " all"));
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_EQ(tools_run(r.output), (std::set<std::string>{"tunica-case", "tunica-spline", "tunica-wall", "tunica-mesh",
                                                        "tunica-solve"}))
      << r.output;
  const auto mesh_time = std::filesystem::last_write_time(run_dir + "/mesh.msh");
  const auto base_time = std::filesystem::last_write_time(run_dir + "/solve/outlets.csv");

  r = run(make(runs, "CASE=" + case_dir + " VARIANT=stiff all"));
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_EQ(tools_run(r.output), (std::set<std::string>{"tunica-solve"})) << r.output;
  EXPECT_NE(r.output.find("--variant stiff"), std::string::npos) << r.output;
  // The same mesh (mesh.msh untouched), the case's own solve left alone.
  EXPECT_EQ(std::filesystem::last_write_time(run_dir + "/mesh.msh"), mesh_time);
  EXPECT_EQ(std::filesystem::last_write_time(run_dir + "/solve/outlets.csv"), base_time);
  // Its material, as the solver read it, and its effect: with 4 times mu
  // the lumen stores less of the inflow (statically 4 times less; 10 ms
  // after the start the wall still rings, and part of the inflow goes out:
  // measured 1.43 times less).
  const auto log = nlohmann::json::parse(std::ifstream(run_dir + "/variants/stiff/solve/solver-log.json"));
  EXPECT_EQ(log["variant"], "stiff");
  EXPECT_EQ(log["material"]["wall"]["mu"], "400 kPa") << log["material"].dump();
  EXPECT_EQ(log["material"]["wall"]["bulk_modulus"], "1000 kPa");
  EXPECT_FALSE(nlohmann::json::parse(std::ifstream(run_dir + "/solve/solver-log.json")).contains("variant"));
  const auto soft = read_columns(run_dir + "/solve/fsi.csv");
  const auto stiff = read_columns(run_dir + "/variants/stiff/solve/fsi.csv");
  const double soft_change = soft.at("lumen_volume").back() - soft.at("lumen_volume").front();
  const double stiff_change = stiff.at("lumen_volume").back() - stiff.at("lumen_volume").front();
  std::cout << "lumen volume change 10 ms after a 5 ms ramp to 3 mL/s against R = 4000: mu 100 kPa " << soft_change
            << " cm^3, mu 400 kPa " << stiff_change << " cm^3\n";
  EXPECT_GT(stiff_change, 0);
  EXPECT_GT(soft_change, 1.2 * stiff_change);

  // A GOH variant of a neo-Hookean case: centerlines (the case's) and its own fibres.
  r = run(make(runs, "CASE=" + case_dir + " VARIANT=goh all"));
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_EQ(tools_run(r.output), (std::set<std::string>{"tunica-centerline", "tunica-fiber", "tunica-solve"}))
      << r.output;
  EXPECT_TRUE(std::filesystem::exists(run_dir + "/centerlines.vtp"));
  EXPECT_TRUE(std::filesystem::exists(run_dir + "/variants/goh/fibers.h5"));
  EXPECT_FALSE(std::filesystem::exists(run_dir + "/fibers.h5"));
  EXPECT_TRUE(nlohmann::json::parse(std::ifstream(run_dir + "/variants/goh/solve/solver-log.json"))["physics"]["fibres"]
                  .get<bool>());

  // compare: nothing re-runs, one plot.
  r = run(make(runs, "CASE=" + case_dir + " VARIANTS=\"stiff goh\" compare"));
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_TRUE(tools_run(r.output).empty()) << r.output;
  EXPECT_NE(r.output.find("--y outlet_tube_area"), std::string::npos) << r.output;
  EXPECT_GT(std::filesystem::file_size(run_dir + "/compare.png"), 10000u);

  r = run(make(runs, "CASE=" + case_dir + " VARIANT=stif all"));
  EXPECT_NE(r.code, 0);
  EXPECT_NE(r.output.find("no variant 'stif' (did you mean 'stiff'?)"), std::string::npos) << r.output;
  EXPECT_FALSE(std::filesystem::exists(run_dir + "/variants/stif/solve"));
}

}  // namespace
}  // namespace tunica::testing
