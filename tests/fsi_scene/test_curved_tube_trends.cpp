// The curved-tube benchmark's trends (paper Sec. 3.2, issue 10) through the
// whole pipeline, on a test-size mesh of cases/curved-tube (16 edges around,
// size 0.5 radii, one boundary layer: ~21k tetrahedra) over the prestretch:
// the cosine ramp to 3.0 mL/s in 0.1 s and its hold to t = 0.2 s against
// R = 35553.33 (80 mmHg at the end), dt = 0.05 s. Seven of the case's named
// variants, one mesh (`make compare`):
//  - both neo-Hookean cases widen the outlet more than GOH case 3;
//  - at kappa = 1/3 (the paper's 0.333) the fibre term is isotropic: the
//    curves of theta = 40 and 50 deg coincide to solver tolerance, where
//    theta moves them by a quarter of A_0 at kappa = 0;
//  - at kappa = 0 the area change falls as theta grows (40, 47, 50 deg).
// And the outlet pressure of 80 mmHg at t = 0.2 s for the paper's three
// material cases. Cases 1 and 3 go on into the pulse to t = 0.55 s, the
// step nearest the inflow's peak: the outlet pressure near 108 mmHg, case 1
// wider than case 3 at every step. The paper shows the whole pulse on its
// fine mesh; here that is a bench run (bench/curved-tube-trends.sh,
// docs/fsi.md).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "../pipeline/make_testing.hpp"
#include "../support/testing.hpp"

namespace tunica::testing {
namespace {

namespace fs = std::filesystem;

// cases/curved-tube/case.yaml with each `from` replaced by `to` (each must be there).
std::string test_case() {
  std::ifstream in(TUNICA_SOURCE_DIR "/cases/curved-tube/case.yaml");
  std::stringstream s;
  s << in.rdbuf();
  std::string text = s.str();
  const std::pair<std::string, std::string> edits[] = {
      {"elements_per_circle: {coarse: 48", "elements_per_circle: {coarse: 16"},
      {"size: {coarse: {relative: 0.25}", "size: {coarse: {relative: 0.5}"},
      {"  wall_elements: {coarse: 2", "  layers: 1\n  wall_elements: {coarse: 2"},
      {"time: {dt: 1e-3 s, end_time: {coarse: 0.005 s", "time: {dt: 0.05 s, end_time: {coarse: 0.2 s"},
      {"solver: {linear: reused-lu, newton: {rtol: 1e-6}}",
       "solver: {linear: reused-lu, newton: {rtol: 1e-6, max_iterations: 12}}"},
      // The paper's case 1 and case 3 on into the pulse, to t = 0.55 s: the
      // step nearest the inflow's peak (7.97 mL/s at t = 0.536 s).
      {"  nh-case1: {scene.wall: neo-hookean,", "  nh-case1: {scene.wall: neo-hookean, time.end_time: 0.55 s,"},
      {"  goh-case3: {}", "  goh-case3: {time.end_time: 0.55 s}"}};
  for (const auto& [from, to] : edits) {
    const size_t at = text.find(from);
    EXPECT_NE(at, std::string::npos) << "cases/curved-tube/case.yaml changed: no '" << from << "'";
    if (at != std::string::npos) text.replace(at, from.size(), to);
  }
  return text;
}

struct Curve {
  std::vector<double> time, area, pressure;
  // The outlet area change and pressure at step k (default: t = 0.2 s, the end of the prestretch).
  double change(size_t k = 4) const { return area.at(k) / area.front() - 1; }
  double mmHg(size_t k = 4) const { return pressure.at(k) / 1333.22; }
};

TEST(CurvedTubeTrends, ThePrestretchOrdersTheWallsAsThePaperDoes) {
  TempDir work("curved-tube-trends");
  const std::string case_dir = work / "curved-tube";
  write_file(case_dir + "/case.yaml", test_case());
  fs::copy_file(TUNICA_SOURCE_DIR "/cases/curved-tube/pulse-flow.csv", case_dir + "/pulse-flow.csv");
  const std::vector<std::string> variants{"nh-case1",   "nh-case2",       "goh-case3",     "goh-t40-k0",
                                          "goh-t50-k0", "goh-t40-k0.333", "goh-t50-k0.333"};  // k0.333: kappa 1/3
  std::string list;
  for (const auto& v : variants) list += (list.empty() ? "" : " ") + v;
  const RunResult r = run(make(work / "runs", "CASE=" + case_dir + " LEVEL=coarse VARIANTS=\"" + list + "\" compare"));
  ASSERT_EQ(r.code, 0) << r.output;
  const std::string level = work / "runs/curved-tube/coarse";
  EXPECT_TRUE(fs::exists(level + "/compare.png"));

  std::map<std::string, Curve> c;
  for (const auto& v : variants) {
    const auto cols = read_columns(level + "/variants/" + v + "/solve/outlets.csv");
    Curve& k = c[v];
    k.time = cols.at("time");
    k.area = cols.at("outlet_vessel_area");
    k.pressure = cols.at("outlet_vessel_pressure");
    const bool pulse = v == "nh-case1" || v == "goh-case3";
    ASSERT_EQ(k.time.size(), pulse ? 12u : 5u) << v;
    ASSERT_NEAR(k.time[4], 0.2, 1e-12) << v;
    ASSERT_NEAR(k.time.back(), pulse ? 0.55 : 0.2, 1e-12) << v;
    std::printf("%-15s outlet area %+.3f %% at t = 0.2 s, pressure %.2f mmHg", v.c_str(), 100 * k.change(), k.mmHg());
    if (pulse) std::printf("; at t = 0.55 s %+.3f %%, %.2f mmHg", 100 * k.change(11), k.mmHg(11));
    std::printf("\n");
  }
  // The same mesh for every variant.
  for (const auto& v : variants) EXPECT_EQ(c[v].area.front(), c["goh-case3"].area.front()) << v;

  // 1. Isotropic walls widen more than case 3's fibre-reinforced one.
  EXPECT_GT(c["nh-case1"].change(), c["goh-case3"].change());
  EXPECT_GT(c["nh-case2"].change(), c["goh-case3"].change());
  EXPECT_GT(c["nh-case1"].change(), c["nh-case2"].change()) << "case 2's mu and K are the larger";

  // 2. kappa = 1/3: theta leaves the curves alone, at every step, to the
  //    Newton tolerance (rtol 1e-6; the fibre direction enters the GOH
  //    energy only through (1 - 3 kappa) I4, which is then 0).
  const double spread_k0 = std::abs(c["goh-t40-k0"].change() - c["goh-t50-k0"].change());
  double worst = 0;
  for (size_t i = 0; i < c["goh-t40-k0.333"].area.size(); ++i)
    worst = std::max(worst, std::abs(c["goh-t40-k0.333"].area[i] - c["goh-t50-k0.333"].area[i]) /
                                c["goh-t40-k0.333"].area.front());
  std::printf("theta 40 vs 50 deg: area change apart by %.2e at kappa = 1/3, by %.2e at kappa = 0\n", worst,
              spread_k0);
  EXPECT_LT(worst, 1e-6);
  EXPECT_GT(spread_k0, 0.1) << "at kappa = 0, theta 40 against 50 deg";

  // 3. kappa = 0: the stiffer, the more circumferential the fibres.
  EXPECT_GT(c["goh-t40-k0"].change(), c["goh-case3"].change()) << "theta 40 against 47 deg";
  EXPECT_GT(c["goh-case3"].change(), c["goh-t50-k0"].change()) << "theta 47 against 50 deg";

  // 4. The outlet pressure at the end of the prestretch: Q R = 3.0 mL/s x
  //    35553.33 = 80.00 mmHg once the wall has stopped filling, for the
  //    paper's three material cases (Sec. 3.2.1) within 2 % (measured
  //    80.17-80.36). The two kappa = 1/3 walls, the softest (+51 %), are
  //    still filling at this step (78.3 mmHg); at dt = 8 ms GOH case 3 gives
  //    79.99 (bench/curved-tube-trends.sh, docs/fsi.md).
  for (const std::string v : {"nh-case1", "nh-case2", "goh-case3"})
    EXPECT_NEAR(c[v].mmHg(), 80.0, 0.02 * 80.0) << v;

  // 5. Into the pulse (R = 7720.86, P_d = 83472.39): near the inflow's peak
  //    the outlet pressure is the paper's 108 mmHg within 2 % (7.97 mL/s x R
  //    + P_d = 108.8 mmHg; measured at t = 0.55 s, the step nearest 0.536 s:
  //    nh-case1 107.66, goh-case3 108.09), and case 1's wall widens more than
  //    case 3's at every step of the pulse.
  for (const std::string v : {"nh-case1", "goh-case3"}) EXPECT_NEAR(c[v].mmHg(11), 108.0, 0.02 * 108.0) << v;
  for (size_t k = 5; k < 12; ++k)
    EXPECT_GT(c["nh-case1"].change(k), c["goh-case3"].change(k)) << "t = " << c["goh-case3"].time[k];
}

}  // namespace
}  // namespace tunica::testing
