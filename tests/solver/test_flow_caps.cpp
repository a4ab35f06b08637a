// Flow-prescribed caps beyond the inlet (`fluid.flows`, issue 26 Deliver 2),
// through tunica-solve's fluid scene on gmsh lumens (rigid walls, blood
// rho = 1.06, mu = 0.04):
// - a tee (tube r = 0.3 cm, L = 3 cm; branch r = 0.2 cm from its middle):
//   pulsatile inflow at the inlet, a pulsatile outflow prescribed at the
//   branch, a resistance at the outlet. The branch passes its waveform
//   (written out here, independently of waveform.cpp) to 1e-6 at every
//   step, the outlet the rest (the mass equation tested with q = 1 is exact);
// - a tube whose outflow is prescribed at its outlet and whose inlet is a
//   traction (pressure 0) face: the flow reversed against the usual set-up
//   gives the Hagen-Poiseuille drop 8 mu L Q / (pi r^4) as the forward one;
// - bad input: a flow on a face that is not a cap, a face named twice, a
//   flow on every cap (no pressure anywhere): exit 1 naming the key, no output.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "../support/testing.hpp"
#include "lumen_meshes.hpp"

namespace tunica::testing {
namespace {
using namespace lumen;

constexpr double kR = 0.3, kL = 3.0, kRb = 0.2, kLb = 1.2, kH = 0.1, kMu = 0.04;

// The waveforms, independently of waveform.cpp: a cosine ramp over 0.1 s to
// the periodic part's value at its own t = 0, then the periodic part.
double cosine_ramp(double t, double to) { return 0.5 * (1 - std::cos(M_PI * t / 0.1)) * to; }
double inflow(double t) { return t < 0.1 ? cosine_ramp(t, 1.0) : 1.0 + 0.6 * std::sin(2 * M_PI * (t - 0.1) / 0.2); }
double branch_outflow(double t) {
  return t < 0.1 ? cosine_ramp(t, 0.4) : 0.3 + 0.1 * std::cos(2 * M_PI * (t - 0.1) / 0.2);
}

std::string fluid_case(const std::string& fluid, double dt, int steps, const std::string& extra = "") {
  return "material:\n  fluid: {density: 1.06, viscosity: " + std::to_string(kMu) + "}\n" + "fluid:\n" + fluid +
         "time: {dt: " + std::to_string(dt) + ", steps: " + std::to_string(steps) + extra + "}\n" +
         "solver:\n  newton: {rtol: 1e-10, atol: 1e-12}\n";
}

const std::string kTeeFluid =
    "  inlet: {face: inlet, flow: {type: fourier, a0: 1.0, b: [0.6], period: 0.2 s}, ramp: 0.1 s}\n"
    "  flows:\n"
    "    branch: {outflow: {type: fourier, a0: 0.3, a: [0.1], period: 0.2 s}, ramp: 0.1 s}\n"
    "  walls: [interface]\n"
    "  outlets:\n    outlet: {type: resistance, R: 1000}\n";

class FlowCaps : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new TempDir("flow-caps");
    write_tee(*dir_ / "tee.msh", kH, kR, kL, kRb, kLb);
    write_tube(*dir_ / "tube.msh", kH, kR, kL);
  }
  static void TearDownTestSuite() { delete dir_; }
  static TempDir* dir_;

  // tunica-solve --scene fluid on `mesh` with case text `text`; output in dir/name.
  static RunResult solve(const std::string& name, const std::string& mesh, const std::string& text) {
    write_file(*dir_ / (name + ".yaml"), text);
    return run(bin("tunica-solve") + " --scene fluid --case " + (*dir_ / (name + ".yaml")) + " --mesh " +
               (*dir_ / mesh) + " --out " + (*dir_ / name));
  }
};
TempDir* FlowCaps::dir_ = nullptr;

TEST_F(FlowCaps, ABranchPassesItsPrescribedOutflowAndTheOutletTheRest) {
  const RunResult r = solve("tee", "tee.msh", fluid_case(kTeeFluid, 0.01, 15));
  ASSERT_EQ(r.code, 0) << r.output;
  const auto c = read_columns(*dir_ / "tee/outlets.csv");
  const auto& t = c.at("time");
  ASSERT_EQ(t.size(), 16u);
  double worst_branch = 0, worst_balance = 0;
  for (size_t k = 1; k < t.size(); ++k) {
    // flow = int v . n_out: negative into the domain, positive out of it.
    const double in = -c.at("inlet_flow")[k], branch = c.at("branch_flow")[k], out = c.at("outlet_flow")[k];
    EXPECT_NEAR(in, inflow(t[k]), 1e-8 * inflow(t[k])) << "t = " << t[k];
    const double err = std::abs(branch - branch_outflow(t[k])) / branch_outflow(t[k]);
    EXPECT_LE(err, 1e-6) << "t = " << t[k] << ": branch " << branch << " for " << branch_outflow(t[k]);
    worst_branch = std::max(worst_branch, err);
    worst_balance = std::max(worst_balance, std::abs(in - branch - out) / in);
    EXPECT_NEAR(out, in - branch, 1e-8 * in) << "t = " << t[k];
  }
  std::printf("tee: branch outflow vs its waveform, worst relative error %.2e; mass balance %.2e of the inflow\n",
              worst_branch, worst_balance);
  // outlets-cycle.json over the last cycle (the run is shorter: all of it),
  // against the rows of outlets.csv summed up here.
  const auto cycle = nlohmann::json::parse(std::ifstream(*dir_ / "tee/outlets-cycle.json"));
  for (const std::string face : {"inlet", "branch", "outlet"}) {
    const auto &p = c.at(face + "_pressure"), &q = c.at(face + "_flow");
    double mean = 0;
    for (size_t k = 1; k < t.size(); ++k) mean += 0.5 * (q[k] + q[k - 1]) * (t[k] - t[k - 1]) / (t.back() - t[0]);
    const auto& j = cycle["faces"][face];
    EXPECT_DOUBLE_EQ(j["pressure"]["max"].get<double>(), *std::max_element(p.begin(), p.end())) << face;
    EXPECT_DOUBLE_EQ(j["pressure"]["min"].get<double>(), *std::min_element(p.begin(), p.end())) << face;
    EXPECT_NEAR(j["pressure"]["max_mmHg"].get<double>() * 1333.22387415, j["pressure"]["max"].get<double>(),
                1e-9 * std::abs(j["pressure"]["max"].get<double>()));
    EXPECT_NEAR(j["flow"]["mean"].get<double>(), mean, 1e-12 * std::abs(mean) + 1e-15) << face;
  }
  EXPECT_DOUBLE_EQ(cycle["window"][0].get<double>(), 0.0);
  const auto log = nlohmann::json::parse(std::ifstream(*dir_ / "tee/solver-log.json"));
  EXPECT_EQ(log["physics"]["flows"]["branch"]["direction"], "out");
  EXPECT_EQ(log["physics"]["flows"]["inlet"]["direction"], "in");
  EXPECT_NE(r.output.find("'branch' outflow cosine ramp to 0.4"), std::string::npos) << r.output;
}

// Steady Stokes-like flow (Re ~ 17) both ways through the same tube: the
// drop between the caps' mean pressures against Hagen-Poiseuille (the same
// 2 % the forward run meets on these meshes, tests/scene/test_fluid.cpp), and
// the reversed run equals the forward one closely.
TEST_F(FlowCaps, AnOutflowPrescribedAtTheOutletDrivesThePoiseuilleDrop) {
  const double Q = 0.3, exact = 8 * kMu * kL * Q / (M_PI * std::pow(kR, 4));
  const std::string steady = ", quasi_static: true";
  const RunResult fwd = solve("forward", "tube.msh",
                              fluid_case("  inlet: {face: inlet, flow: 0.3}\n  walls: [interface]\n"
                                         "  outlets:\n    outlet: {type: pressure, value: 0}\n",
                                         1, 1, steady));
  ASSERT_EQ(fwd.code, 0) << fwd.output;
  const RunResult rev = solve("reversed", "tube.msh",
                              fluid_case("  inlet: {face: inlet, pressure: 0}\n  walls: [interface]\n"
                                         "  flows:\n    outlet: {outflow: 0.3 mL/s}\n",
                                         1, 1, steady));
  ASSERT_EQ(rev.code, 0) << rev.output;
  auto a = last_row(*dir_ / "forward/outlets.csv"), b = last_row(*dir_ / "reversed/outlets.csv");
  EXPECT_NEAR(b["outlet_flow"], Q, 1e-8 * Q);
  EXPECT_NEAR(-b["inlet_flow"], Q, 1e-8 * Q);
  const double dp_fwd = a["inlet_pressure"] - a["outlet_pressure"], dp_rev = b["inlet_pressure"] - b["outlet_pressure"];
  std::printf("Poiseuille drop: forward %.6g, reversed %.6g, Hagen-Poiseuille %.6g dyn/cm^2\n", dp_fwd, dp_rev, exact);
  EXPECT_LT(std::abs(dp_rev - exact) / exact, 0.05);
  EXPECT_LT(std::abs(dp_rev - dp_fwd) / dp_fwd, 0.02);
}

TEST_F(FlowCaps, BadFlowCapsExitOneNamingTheKey) {
  auto error = [&](const std::string& flows, const std::string& outlets = "    outlet: {type: pressure, value: 0}\n") {
    const std::string text =
        fluid_case("  inlet: {face: inlet, flow: 0.3}\n  walls: [interface]\n" + flows + "  outlets:\n" + outlets, 0.01, 1);
    const RunResult r = solve("bad", "tube.msh", text);
    EXPECT_EQ(r.code, 1) << r.output;
    EXPECT_FALSE(std::filesystem::exists(*dir_ / "bad")) << flows;
    return r.output;
  };
  const std::string not_cap = error("  flows:\n    interface: {outflow: 0.1}\n");
  EXPECT_NE(not_cap.find("key fluid.flows.interface"), std::string::npos) << not_cap;
  EXPECT_NE(not_cap.find("not a cap"), std::string::npos) << not_cap;
  const std::string twice = error("  flows:\n    outlet: {outflow: 0.1}\n");
  EXPECT_NE(twice.find("key fluid.outlets.outlet"), std::string::npos) << twice;
  EXPECT_NE(twice.find("already fluid.flows.outlet"), std::string::npos) << twice;
  const std::string both = error("  flows:\n    outlet: {outflow: 0.1, flow: 0.1}\n", "    {}\n");
  EXPECT_NE(both.find("key fluid.flows.outlet.flow"), std::string::npos) << both;
  const std::string no_pressure = error("  flows:\n    outlet: {outflow: 0.3}\n", "    {}\n");
  EXPECT_NE(no_pressure.find("key fluid.outlets"), std::string::npos) << no_pressure;
  EXPECT_NE(no_pressure.find("at least one outlet"), std::string::npos) << no_pressure;
  const std::string no_face = error("  flows:\n    outlet_x: {outflow: 0.3}\n");
  EXPECT_NE(no_face.find("did you mean 'outlet'"), std::string::npos) << no_face;
}

}  // namespace
}  // namespace tunica::testing
