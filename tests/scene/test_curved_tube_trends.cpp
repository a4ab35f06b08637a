// The curved-tube benchmark's trends (paper Sec. 3.2, issue 10) through the
// whole pipeline, on a test-size mesh of cases/curved-tube (16 edges around,
// size 0.5 radii, one boundary layer: ~21k tetrahedra) at dt = 0.05 s, over
// the prestretch (the cosine ramp to 3.0 mL/s in 0.1 s and its hold to
// t = 0.2 s against R = 35553.33: 80 mmHg at its end) and one whole pulse
// after it (t = 0.2-1.2 s against R = 7720.86, P_d = 83472.39). Named
// variants of the case, one mesh per test (`make compare`), three tests so
// that ctest runs them side by side:
//  - both neo-Hookean cases widen the outlet more than GOH case 3, and the
//    outlet pressure is the paper's 80 mmHg at t = 0.2 s and 108 mmHg near
//    the inflow's peak;
//  - at kappa = 0 the area change falls as theta grows (40, 46, 50 deg), to
//    t = 0.6 s, past the inflow's peak;
//  - at kappa = 1/3 (the paper's 0.333) the fibre term is isotropic: the
//    curves of theta = 40 and 50 deg coincide to solver tolerance (to
//    t = 0.6 s too).
// Each ordering is asserted at every step from the end of the prestretch to
// the end of its run; so are, for every variant, the interface's no-slip
// and that no element inverts. The paper's fine mesh is a bench run
// (bench/curved-tube-trends.sh, docs/fsi.md).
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

constexpr size_t kPrestretchEnd = 4;  // t = 0.2 s
constexpr size_t kPeak = 11;          // t = 0.55 s: the step nearest the inflow's peak (7.97 mL/s at 0.536 s)
constexpr size_t kSteps = 25;         // t = 0, 0.05, ..., 1.2 s
constexpr double kDt = 0.05;          // s

// cases/curved-tube/case.yaml with each `from` replaced by `to` (each must be there).
std::string test_case(const std::string& end_time) {
  std::ifstream in(TUNICA_SOURCE_DIR "/cases/curved-tube/case.yaml");
  std::stringstream s;
  s << in.rdbuf();
  std::string text = s.str();
  const std::pair<std::string, std::string> edits[] = {
      {"elements_per_circle: {coarse: 48", "elements_per_circle: {coarse: 16"},
      {"size: {coarse: {relative: 0.25}", "size: {coarse: {relative: 0.5}"},
      {"  wall_elements: {coarse: 2", "  layers: 1\n  wall_elements: {coarse: 2"},
      {"time: {dt: 1e-3 s, end_time: {coarse: 0.005 s", "time: {dt: 0.05 s, end_time: {coarse: " + end_time},
      {"solver: {linear: reused-lu, newton: {rtol: 1e-6}}",
       "solver: {linear: reused-lu, newton: {rtol: 1e-6, max_iterations: 12}}"}};
  for (const auto& [from, to] : edits) {
    const size_t at = text.find(from);
    EXPECT_NE(at, std::string::npos) << "cases/curved-tube/case.yaml changed: no '" << from << "'";
    if (at != std::string::npos) text.replace(at, from.size(), to);
  }
  return text;
}

struct Curve {
  std::vector<double> time, area, pressure;
  // The outlet area change and mean pressure (mmHg) at step k.
  double change(size_t k) const { return area.at(k) / area.front() - 1; }
  double mmHg(size_t k) const { return pressure.at(k) / 1333.22; }
};

// The variants through `make compare` on the test mesh, their outlet curves.
std::map<std::string, Curve> run_variants(const std::string& name, const std::vector<std::string>& variants,
                                          size_t steps = kSteps) {
  TempDir work(name);
  const std::string case_dir = work / "curved-tube";
  write_file(case_dir + "/case.yaml", test_case(std::to_string(kDt * double(steps - 1)) + " s"));
  fs::copy_file(TUNICA_SOURCE_DIR "/cases/curved-tube/pulse-flow.csv", case_dir + "/pulse-flow.csv");
  std::string list;
  for (const auto& v : variants) list += (list.empty() ? "" : " ") + v;
  std::map<std::string, Curve> c;
  const RunResult r = run(make(work / "runs", "CASE=" + case_dir + " LEVEL=coarse VARIANTS=\"" + list + "\" compare"));
  EXPECT_EQ(r.code, 0) << r.output;
  if (r.code != 0) return c;
  const std::string level = work / "runs/curved-tube/coarse";
  EXPECT_TRUE(fs::exists(level + "/compare.png"));
  for (const auto& v : variants) {
    const auto cols = read_columns(level + "/variants/" + v + "/solve/outlets.csv");
    Curve& k = c[v];
    k.time = cols.at("time");
    k.area = cols.at("outlet_vessel_area");
    k.pressure = cols.at("outlet_vessel_pressure");
    EXPECT_EQ(k.time.size(), steps) << v;
    if (k.time.size() != steps) return {};
    EXPECT_NEAR(k.time[kPrestretchEnd], 0.2, 1e-12) << v;
    EXPECT_NEAR(k.time.back(), kDt * double(steps - 1), 1e-12) << v;
    // Every step: the fluid's velocity is the wall's at the interface, and no
    // element inverts. The volume balance ((V_k - V_{k-1}) / dt against the
    // step's mean net inflow) is printed, not asserted: at dt = 0.05 s it is
    // the lag of generalized-alpha's kinematics (udot_{n+am} = v_{n+af}, a
    // first-order difference from the flux), 0.5-2.9 % of the peak inflow
    // here, 0.16 % at dt = 8 ms (bench/curved-tube-trends.sh; the wave test
    // asserts it, 0.66 %).
    const auto f = read_columns(level + "/variants/" + v + "/solve/fsi.csv");
    double peak_inflow = 0, balance = 0;
    for (double q : cols.at("inlet_flow")) peak_inflow = std::max(peak_inflow, std::abs(q));
    const auto& Q = f.at("net_inflow");
    for (size_t i = 1; i < f.at("time").size(); ++i) {
      balance = std::max(balance, std::abs(f.at("volume_rate")[i] - 0.5 * (Q[i - 1] + Q[i])));
      EXPECT_LT(f.at("interface_slip")[i], 1e-12) << v << " at t = " << f.at("time")[i];
      EXPECT_GT(f.at("min_J_fluid")[i], 0) << v << " at t = " << f.at("time")[i];
      EXPECT_GT(f.at("min_J_wall")[i], 0) << v << " at t = " << f.at("time")[i];
    }
    double lo = INFINITY, hi = -INFINITY;
    for (size_t i = kPrestretchEnd; i < steps; ++i) lo = std::min(lo, k.change(i)), hi = std::max(hi, k.change(i));
    std::printf("%-15s outlet area %+.3f %% at t = 0.2 s, %+.3f %% at 0.55 s, %+.3f..%+.3f %% over the pulse; "
                "%.2f mmHg at 0.2 s, %.2f at 0.55 s; volume balance %.2f %% of the peak inflow\n",
                v.c_str(), 100 * k.change(kPrestretchEnd), 100 * k.change(kPeak), 100 * lo, 100 * hi,
                k.mmHg(kPrestretchEnd), k.mmHg(kPeak), 100 * balance / peak_inflow);
  }
  // The same mesh for every variant.
  for (const auto& v : variants) EXPECT_EQ(c[v].area.front(), c[variants.front()].area.front()) << v;
  return c;
}

// `wider` widens the outlet more than `narrower` at every step from the end
// of the prestretch to the end of the run (`steps`).
void expect_wider(const std::map<std::string, Curve>& c, const std::string& wider, const std::string& narrower,
                  size_t steps = kSteps) {
  for (size_t k = kPrestretchEnd; k < steps; ++k)
    EXPECT_GT(c.at(wider).change(k), c.at(narrower).change(k))
        << wider << " against " << narrower << " at t = " << c.at(wider).time[k];
}

TEST(CurvedTubeTrends, IsotropicWallsWidenMoreThanGohCase3OverThePulse) {
  const auto c = run_variants("curved-tube-trends-materials", {"nh-case1", "nh-case2", "goh-case3"});
  ASSERT_EQ(c.size(), 3u);
  // 1. Isotropic walls widen more than case 3's fibre-reinforced one; case
  //    2's mu and K are the larger.
  expect_wider(c, "nh-case1", "goh-case3");
  expect_wider(c, "nh-case2", "goh-case3");
  expect_wider(c, "nh-case1", "nh-case2");
  // 2. The outlet pressure at the end of the prestretch: Q R = 3.0 mL/s x
  //    35553.33 = 80.00 mmHg once the wall has stopped filling (measured
  //    80.17-80.36; at dt = 8 ms GOH case 3 gives 79.99, docs/fsi.md); near
  //    the inflow's peak: 7.97 mL/s x 7720.86 + P_d = 108.8 mmHg, the paper's
  //    "near 108" (at t = 0.55 s, the step nearest 0.536 s). Within 2 %.
  for (const auto& [v, k] : c) {
    EXPECT_NEAR(k.mmHg(kPrestretchEnd), 80.0, 0.02 * 80.0) << v;
    EXPECT_NEAR(k.mmHg(kPeak), 108.0, 0.02 * 108.0) << v;
  }
}

TEST(CurvedTubeTrends, AtKappaZeroTheAreaChangeFallsAsThetaGrowsThroughThePulsesPeak) {
  // To t = 0.6 s, past the inflow's peak: the rise from the prestretch's
  // 80 mmHg to the peak's 108 spans the loads of the pulse, whose fall
  // passes through them again and ends a little below (the whole pulse, run
  // once: the area change's least value within 0.2 % of A_0 of its value at
  // t = 0.2 s for each theta). The materials test above runs the whole pulse.
  const size_t steps = kPeak + 2;
  const auto c = run_variants("curved-tube-trends-theta", {"goh-t40-k0", "goh-t46-k0", "goh-t50-k0"}, steps);
  ASSERT_EQ(c.size(), 3u);
  // The more circumferential the fibres, the stiffer the tube's hoop.
  expect_wider(c, "goh-t40-k0", "goh-t46-k0", steps);
  expect_wider(c, "goh-t46-k0", "goh-t50-k0", steps);
}

TEST(CurvedTubeTrends, AtKappaOneThirdThetaLeavesTheCurvesAloneThroughThePulsesPeak) {
  // To t = 0.6 s, past the inflow's peak (the largest load): an identity of
  // the energy holds at any load, and the pulse's fall adds none.
  const size_t steps = kPeak + 2;
  const auto c = run_variants("curved-tube-trends-kappa", {"goh-t40-k0.333", "goh-t50-k0.333"}, steps);  // kappa 1/3
  ASSERT_EQ(c.size(), 2u);
  // theta 40 and 50 deg to the Newton tolerance (rtol 1e-6) at every step:
  // the fibre direction enters the GOH energy only through (1 - 3 kappa) I4,
  // which is then 0. (At kappa = 0 they are 0.24 of A_0 apart at t = 0.2 s,
  // the test above.) The walls do move: the softest of the sweep.
  const Curve &a = c.at("goh-t40-k0.333"), &b = c.at("goh-t50-k0.333");
  double worst = 0;
  for (size_t i = 0; i < steps; ++i) worst = std::max(worst, std::abs(a.area[i] - b.area[i]) / a.area.front());
  std::printf("theta 40 vs 50 deg at kappa = 1/3: outlet area apart by %.2e of A_0 at most\n", worst);
  EXPECT_LT(worst, 1e-6);
  EXPECT_GT(a.change(kPrestretchEnd), 0.2);
}

}  // namespace
}  // namespace tunica::testing
