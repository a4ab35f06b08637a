// The paper's second example (Sec. 3.3, issue 26) at test size:
// - the waveforms in cases/abdominal-aorta/flows and
//   cases/simvascular-demo/flows are what make_flows.py writes (same bytes),
//   and each table closes its one-second period;
// - the case's initialization flow (prestress.flow: the steady rigid-wall
//   flow that loads the prestress and starts the FSI run) on its own coarse
//   lumen mesh, its first load step: the four visceral outlets pass their
//   prescribed outflows (the linear ramp, written out here) to 1e-6, the inflow its
//   sum, the infrarenal outlet the rest (mass balance of the rigid lumen),
//   its pressure R_p Q + P_c(0).
// The whole case (initial flow, prestress, two cardiac cycles of FSI, four
// wall models) is patient scale: bench/, not CI (docs/abdominal-aorta.md).
#include <gtest/gtest.h>

#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "../support/testing.hpp"
#include "make_testing.hpp"

namespace tunica::testing {
namespace {

namespace fs = std::filesystem;

// The rows (time, flow) of a waveform table: '#' comments and the header skipped.
std::pair<std::vector<double>, std::vector<double>> table_rows(const fs::path& file) {
  std::ifstream in(file);
  std::vector<double> t, q;
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#' || !std::isdigit(static_cast<unsigned char>(line[0]))) continue;
    t.push_back(std::stod(line));
    q.push_back(std::stod(line.substr(line.find(',') + 1)));
  }
  return {t, q};
}

TEST(AbdominalAorta, TheWaveformsAreWhatTheirGeneratorWrites) {
  const TempDir dir("aa-flows");
  const std::string cases = std::string(TUNICA_SOURCE_DIR) + "/cases";
  const RunResult r = run("python3 " + cases + "/abdominal-aorta/flows/make_flows.py --out " + (dir / "aa") +
                          " --demo-out " + (dir / "demo"));
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("RCR pressure 72.000 to 103.000 mmHg"), std::string::npos) << r.output;
  int files = 0;
  for (const auto& [mine, shipped] : {std::pair{dir / "aa", cases + "/abdominal-aorta/flows"},
                                      std::pair{dir / "demo", cases + "/simvascular-demo/flows"}})
    for (const auto& e : fs::directory_iterator(mine)) {
      ++files;
      const fs::path ours = fs::path(shipped) / e.path().filename();
      ASSERT_TRUE(fs::exists(ours)) << ours;
      EXPECT_EQ(file_text(e.path()), file_text(ours)) << ours << " is not make_flows.py's output";
      const auto [t, q] = table_rows(ours);
      ASSERT_EQ(t.size(), 101u) << ours;
      EXPECT_DOUBLE_EQ(t.back() - t.front(), 1.0) << ours;
      EXPECT_DOUBLE_EQ(q.back(), q.front()) << ours << ": the last row closes the period";
    }
  EXPECT_EQ(files, 6);
}

// Q(t) of a flow ramped to `to` linearly over 4 s (prestress.flow's load steps).
double ramped(double t, double to) { return to * std::min(t, 4.0) / 4; }

TEST(AbdominalAorta, TheInitialFlowPassesThePrescribedOutflowsAndTheRestLeavesThroughTheRcrOutlet) {
  const TempDir dir("aa-initial-flow");
  // A copy of the case whose steady initialization flow runs its first load step (of 4).
  fs::copy(std::string(TUNICA_SOURCE_DIR) + "/cases/abdominal-aorta", dir / "abdominal-aorta",
           fs::copy_options::recursive);
  std::string text = file_text(dir / "abdominal-aorta/case.yaml");
  const std::string steps = "time: {dt: 1 s, steps: 4, quasi_static: true}";
  ASSERT_NE(text.find(steps), std::string::npos);
  text.replace(text.find(steps), steps.size(), "time: {dt: 1 s, steps: 1, quasi_static: true}");
  write_file(dir / "abdominal-aorta/case.yaml", text);
  const std::string runs = dir / "runs", case_dir = dir / "abdominal-aorta";
  // The rigid-wall flow needs the lumen's mesh only (the case's coarse sizes).
  RunResult r = run(make(runs, "CASE=" + case_dir + " LEVEL=coarse lumen"));
  ASSERT_EQ(r.code, 0) << r.output;
  const std::string level = runs + "/abdominal-aorta/coarse";
  r = run(bin("tunica-mesh") + " --case " + case_dir + "/case.yaml --level coarse --lumen " + level +
          "/lumen.vtp --lumen-only --out " + level);
  ASSERT_EQ(r.code, 0) << r.output;
  const std::string out = dir / "initial-flow";
  r = run(bin("tunica-solve") + " --scene fluid --initialization --case " + case_dir + "/case.yaml --mesh " + level +
          "/mesh.msh --out " + out);
  ASSERT_EQ(r.code, 0) << r.output;
  const auto c = read_columns(out + "/outlets.csv");
  const auto& t = c.at("time");
  ASSERT_EQ(t.size(), 2u);
  const std::map<std::string, double> outflow = {{"outlet_celiac", 8.875649}, {"outlet_sma", 5.379181},
                                                 {"outlet_left_renal", 5.821043}, {"outlet_right_renal", 5.821043}};
  for (size_t k = 1; k < t.size(); ++k) {
    const double in = -c.at("inlet_flow")[k];
    EXPECT_NEAR(in, ramped(t[k], 27.971304), 1e-6 * ramped(t[k], 27.971304)) << "t = " << t[k];
    double visceral = 0;
    for (const auto& [face, q] : outflow) {
      const double got = c.at(face + "_flow")[k], want = ramped(t[k], q);
      EXPECT_NEAR(got, want, 1e-6 * want) << face << " at t = " << t[k];
      visceral += got;
    }
    const double ir = c.at("outlet_aorta_flow")[k];
    EXPECT_NEAR(ir, in - visceral, 1e-8 * in) << "mass balance at t = " << t[k];
    EXPECT_NEAR(ir, ramped(t[k], 2.074388), 1e-6 * in) << "the infrarenal share at t = " << t[k];
    // The resistance R_p with the capacitor's pressure: the mean cap pressure
    // is R_p Q + P_c(0) up to the viscous normal stress (small here).
    EXPECT_NEAR(c.at("outlet_aorta_pressure")[k], 330.69 * ir + 96247.2, 1e-3 * 96247.2) << "t = " << t[k];
    std::printf("t = %g s: inflow %.6g mL/s, visceral %.6g, infrarenal %.6g, its pressure %.3f mmHg\n", t[k], in,
                visceral, ir, c.at("outlet_aorta_pressure")[k] / 1333.22);
  }
}

}  // namespace
}  // namespace tunica::testing
