// Lumped-parameter outlets of the fluid scene (common/solver/outlets.hpp),
// through tunica-solve on a gmsh tube r = 0.3 cm, L = 3 cm, h = 0.1 (rigid
// walls, blood rho = 1.06, mu = 0.04), pulsatile inflow started by the
// paper's cosine ramp:
// - resistance: the mean outlet pressure equals R Q + P_d at every step;
// - RCR: the mean outlet pressure follows an independent RK4 integration
//   (200 sub-steps per step of 0.01 s) of C dP_c/dt = Q - (P_c - P_d)/R_d,
//   P = P_c + R_p Q, driven by the computed outlet flow (linear between steps);
// - the inflow flux equals Q(t) of the waveform, written out here, at every step;
// - Newton converges in a few iterations (the rank-one tangent is exact);
// - bad outlet data exits 1 without output.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "../support/testing.hpp"
#include "lumen_meshes.hpp"

namespace tunica::testing {
namespace {
using namespace lumen;

constexpr double kR = 0.3, kL = 3.0, kH = 0.1;

// The inflow of these tests, independently of waveform.cpp: cosine ramp to
// Q(0.1 s) = 1.0 over 0.1 s, no hold, then 1.0 + 0.6 sin(2 pi t'/0.2).
double inflow(double t) {
  if (t < 0.1) return 0.5 * (1 - std::cos(M_PI * t / 0.1));
  return 1.0 + 0.6 * std::sin(2 * M_PI * (t - 0.1) / 0.2);
}

// The ramp and a quarter period at dt = 0.01 s (resistance), the ramp and
// a whole period at dt = 0.005 s (RCR: its own time error is O(dt^2), 0.8 %
// at dt = 0.01 s with tau = 0.1 s, measured against the RK4 reference).
std::string outlet_case(const std::string& outlet, double dt = 0.01, int steps = 15) {
  return "material:\n  fluid: {density: 1.06, viscosity: 0.04}\n"
         "fluid:\n"
         "  inlet: {face: inlet, flow: {type: fourier, a0: 1.0, b: [0.6], period: 0.2 s}, ramp: 0.1 s}\n"
         "  walls: [interface]\n"
         "  outlets:\n    outlet: " +
         outlet + "\n" + "time: {dt: " + std::to_string(dt) + ", steps: " + std::to_string(steps) +
         "}\n"
         "solver:\n  newton: {rtol: 1e-9, atol: 1e-12}\n";
}

struct FluidRun {
  std::map<std::string, std::vector<double>> csv;
  nlohmann::json log;
};

FluidRun solve(const TempDir& dir, const std::string& mesh, const std::string& outlet, double dt = 0.01,
              int steps = 15) {
  write_file(dir / "case.yaml", outlet_case(outlet, dt, steps));
  const std::string out = dir / "out";
  const RunResult r =
      run(bin("tunica-solve") + " --scene fluid --case " + (dir / "case.yaml") + " --mesh " + mesh + " --out " + out);
  EXPECT_EQ(r.code, 0) << r.output;
  return {read_columns(out + "/outlets.csv"), nlohmann::json::parse(std::ifstream(out + "/solver-log.json"))};
}

// Inflow flux = Q(t) at every step (flow is int v.n_out: negative at the inlet).
void expect_inflow_flux(const FluidRun& r) {
  const auto& t = r.csv.at("time");
  ASSERT_GE(t.size(), 2u);
  double worst = 0;
  for (size_t k = 1; k < t.size(); ++k) {
    const double Q = inflow(t[k]), err = std::abs(-r.csv.at("inlet_flow")[k] - Q) / std::abs(Q);
    worst = std::max(worst, err);
    EXPECT_LE(err, 1e-8) << "t = " << t[k];
  }
  std::printf("inflow flux vs Q(t): worst relative error %.2e over %zu steps\n", worst, t.size() - 1);
}

void expect_quick_newton(const FluidRun& r) {
  int most = 0;
  for (const auto& s : r.log["steps"]) most = std::max(most, s["newton_iterations"].back().get<int>());
  std::printf("Newton iterations per step: at most %d\n", most);
  EXPECT_LE(most, 5);
}

class Outlets : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new TempDir("outlets");
    write_tube(*dir_ / "tube.msh", kH, kR, kL);
  }
  static void TearDownTestSuite() { delete dir_; }
  static std::string mesh() { return *dir_ / "tube.msh"; }
  static TempDir* dir_;
};
TempDir* Outlets::dir_ = nullptr;

TEST_F(Outlets, ResistancePressureIsRQPlusPd) {
  const TempDir dir("outlets-resistance");
  const double R = 1500, Pd = 200;
  const FluidRun r = solve(dir, mesh(), "{type: resistance, R: " + std::to_string(R) + ", P_d: " + std::to_string(Pd) + "}");
  expect_inflow_flux(r);
  expect_quick_newton(r);
  const auto& t = r.csv.at("time");
  double worst = 0;
  for (size_t k = 1; k < t.size(); ++k) {
    const double expected = R * r.csv.at("outlet_flow")[k] + Pd, p = r.csv.at("outlet_pressure")[k];
    const double err = std::abs(p - expected) / std::abs(expected);
    worst = std::max(worst, err);
    EXPECT_LE(err, 5e-3) << "t = " << t[k] << ": mean outlet pressure " << p << ", R Q + P_d " << expected;
  }
  std::printf("resistance: mean outlet pressure vs R Q + P_d, worst relative error %.3e\n", worst);
}

// Other values until a time (the curved-tube prestretch, paper Sec. 3.2):
// R = 3000, P_d = 0 while the stage time t_{n+af} (= t_{n+1} at rho_inf = 0)
// is before 0.08 s, then R = 1500, P_d = 200.
TEST_F(Outlets, ResistanceTakesItsEarlierValuesUntilTheirTime) {
  const TempDir dir("outlets-resistance-before");
  const FluidRun r = solve(dir, mesh(), "{type: resistance, R: 1500, P_d: 200, before: {time: 0.08 s, R: 3000, P_d: 0}}");
  const auto& t = r.csv.at("time");
  int before = 0;
  for (size_t k = 1; k < t.size(); ++k) {
    const bool early = t[k] < 0.08 - 1e-12;
    before += early;
    const double expected = (early ? 3000 : 1500) * r.csv.at("outlet_flow")[k] + (early ? 0 : 200);
    EXPECT_NEAR(r.csv.at("outlet_pressure")[k], expected, 5e-3 * std::abs(expected)) << "t = " << t[k];
  }
  EXPECT_EQ(before, 7);  // t = 0.01 ... 0.07
}

// RK4 of the RCR ODE over [t_k, t_k+1] with Q linear between the samples.
std::vector<double> rcr_reference(const std::vector<double>& t, const std::vector<double>& Q, double Rp, double C,
                                  double Rd, double Pd, double Pc0) {
  std::vector<double> P{Pc0 + Rp * Q[0]};
  double Pc = Pc0;
  const int sub = 200;
  for (size_t k = 0; k + 1 < t.size(); ++k) {
    const double h = (t[k + 1] - t[k]) / sub;
    auto q = [&](double s) { return Q[k] + (Q[k + 1] - Q[k]) * (s - t[k]) / (t[k + 1] - t[k]); };
    auto f = [&](double s, double pc) { return (q(s) - (pc - Pd) / Rd) / C; };
    for (int i = 0; i < sub; ++i) {
      const double s = t[k] + i * h;
      const double k1 = f(s, Pc), k2 = f(s + h / 2, Pc + h / 2 * k1), k3 = f(s + h / 2, Pc + h / 2 * k2),
                   k4 = f(s + h, Pc + h * k3);
      Pc += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
    }
    P.push_back(Pc + Rp * Q[k + 1]);
  }
  return P;
}

TEST_F(Outlets, RcrPressureFollowsTheWindkesselOde) {
  const TempDir dir("outlets-rcr");
  // tau = R_d C = 0.1 s, half the period: the capacitor filters the pulse.
  const double Rp = 300, C = 5e-5, Rd = 2000, Pd = 0, P0 = 500;
  char spec[200];
  std::snprintf(spec, sizeof spec, "{type: rcr, R_p: %g, C: %g, R_d: %g, P_d: %g, initial_pressure: %g}", Rp, C, Rd,
                Pd, P0);
  const FluidRun r = solve(dir, mesh(), spec, 0.005, 60);
  expect_inflow_flux(r);
  expect_quick_newton(r);
  const auto& t = r.csv.at("time");
  const std::vector<double> ref = rcr_reference(t, r.csv.at("outlet_flow"), Rp, C, Rd, Pd, P0);
  double scale = 0, worst = 0, worst_rel = 0;
  for (double p : ref) scale = std::max(scale, std::abs(p));
  for (size_t k = 1; k < t.size(); ++k) {
    const double p = r.csv.at("outlet_pressure")[k], err = std::abs(p - ref[k]);
    worst = std::max(worst, err / scale);
    worst_rel = std::max(worst_rel, err / std::abs(ref[k]));
    EXPECT_LE(err, 1e-2 * std::abs(ref[k])) << "t = " << t[k] << ": mean outlet pressure " << p << ", RK4 " << ref[k];
  }
  std::printf("RCR: mean outlet pressure vs RK4 of the ODE: worst error %.3e of the largest pressure, %.3e of the "
              "pressure at that step (P from %.1f to %.1f)\n",
              worst, worst_rel, *std::min_element(ref.begin(), ref.end()), scale);
  // The capacitor matters: the pressure is not (R_p + R_d) Q + P_d.
  double resistive = 0;
  for (size_t k = 1; k < t.size(); ++k)
    resistive = std::max(resistive, std::abs(ref[k] - (Rp + Rd) * r.csv.at("outlet_flow")[k] - Pd) / scale);
  EXPECT_GT(resistive, 0.1);
}

// SimVascular's own files (issue 29): an inflow .flow (negative into the
// model, as SimVascular writes it) and an rcrt.dat give the outlets.csv of
// the same values typed into case.yaml, to the digit.
TEST_F(Outlets, SimVascularFlowAndRcrtFilesGiveTheOutletsOfTheirValues) {
  const TempDir dir("outlets-simvascular");
  std::string table, flow;
  for (int k = 0; k <= 20; ++k) {
    const double t = 0.01 * k, Q = 1.0 + 0.6 * std::sin(2 * M_PI * t / 0.2);
    table += std::to_string(t) + " " + std::to_string(Q) + "\n";
    flow += std::to_string(t) + " " + std::to_string(-Q) + "\n";
  }
  write_file(dir / "q.csv", table);
  write_file(dir / "inflow.flow", flow);
  write_file(dir / "rcrt.dat", "2\n2\n300\n5e-05\n2000\n0.0 100\n1.0 100\n");
  auto run_case = [&](const std::string& name, const std::string& inflow, const std::string& outlet) {
    std::string text = outlet_case(outlet, 0.005, 30);
    text.replace(text.find("{type: fourier"), text.find("}, ramp") + 1 - text.find("{type: fourier"), inflow);
    write_file(dir / (name + ".yaml"), text);
    const std::string out = dir / name;
    const RunResult r = run(bin("tunica-solve") + " --scene fluid --case " + (dir / (name + ".yaml")) + " --mesh " +
                            mesh() + " --out " + out);
    EXPECT_EQ(r.code, 0) << r.output;
    return read_columns(out + "/outlets.csv");
  };
  const auto typed = run_case("typed", "{type: table, file: q.csv}", "{type: rcr, R_p: 300, C: 5e-5, R_d: 2000, P_d: 100}");
  const auto files = run_case("files", "{type: simvascular, file: inflow.flow}", "{type: rcr, file: rcrt.dat}");
  ASSERT_EQ(typed.size(), files.size());
  for (const auto& [column, values] : typed) {
    ASSERT_EQ(values.size(), files.at(column).size()) << column;
    for (size_t k = 0; k < values.size(); ++k)
      EXPECT_NEAR(files.at(column)[k], values[k], 1e-12 * (1 + std::abs(values[k]))) << column << " row " << k;
  }
  EXPECT_GT(typed.at("outlet_pressure").back(), 100.0);
}

// An rcrt.dat with two outlets and one face naming it without an index, or an
// index past its entries: exit 1 naming the case.yaml key.
TEST_F(Outlets, AnRcrtFileMustMatchItsFaces) {
  const TempDir dir("outlets-rcrt-bad");
  write_file(dir / "two.dat", "2\n2\n300\n5e-05\n2000\n0 0\n1 0\n2\n30\n5e-05\n200\n0 0\n1 0\n");
  for (const std::string outlet : {"{type: rcr, file: two.dat}", "{type: rcr, file: two.dat, index: 3}",
                                   "{type: rcr, file: missing.dat}"}) {
    write_file(dir / "c.yaml", outlet_case(outlet));
    const RunResult r = run(bin("tunica-solve") + " --scene fluid --case " + (dir / "c.yaml") + " --mesh " + mesh() +
                            " --out " + (dir / "o"));
    EXPECT_EQ(r.code, 1) << outlet << "\n" << r.output;
    EXPECT_FALSE(std::filesystem::exists(dir / "o"));
    EXPECT_NE(r.output.find(outlet.find("missing") != std::string::npos ? "missing.dat" : "c.yaml"), std::string::npos)
        << r.output;
  }
  // With an index the one face takes the second outlet.
  write_file(dir / "c.yaml", outlet_case("{type: rcr, file: two.dat, index: 2}", 0.01, 2));
  EXPECT_EQ(run(bin("tunica-solve") + " --scene fluid --case " + (dir / "c.yaml") + " --mesh " + mesh() + " --out " +
                (dir / "ok")).code,
            0);
}

TEST_F(Outlets, BadOutletDataExitsOne) {
  const TempDir dir("outlets-bad");
  auto code = [&](const std::string& outlet, const std::string& time = "") {
    std::string text = outlet_case(outlet);
    if (!time.empty()) text.replace(text.find("time:"), std::string::npos, time + "\n");
    write_file(dir / "c.yaml", text);
    const RunResult r = run(bin("tunica-solve") + " --scene fluid --case " + (dir / "c.yaml") + " --mesh " + mesh() +
                            " --out " + (dir / "o"));
    EXPECT_FALSE(std::filesystem::exists(dir / "o")) << outlet;
    EXPECT_NE(r.output.find("c.yaml"), std::string::npos) << r.output;
    return r.code;
  };
  EXPECT_EQ(code("{type: resistance, R: -10}"), 1);
  EXPECT_EQ(code("{type: resistance}"), 1);
  EXPECT_EQ(code("{type: rcr, R_p: 100, C: -1e-5, R_d: 1000}"), 1);
  EXPECT_EQ(code("{type: rcr, R_p: -100, C: 1e-5, R_d: 1000}"), 1);
  EXPECT_EQ(code("{type: rcr, R_p: 100, C: 0, R_d: 1000}"), 1);
  EXPECT_EQ(code("{type: rcr, R_p: 100, C: 1e-5, R_d: 1000, backflow: -0.2}"), 1);
  EXPECT_EQ(code("{type: windkessel}"), 1);
  EXPECT_EQ(code("{type: resistance, R: 10 mmHg}"), 1);
  EXPECT_EQ(code("{type: resistance, R: 100}", "time: {dt: 0, steps: 2}"), 1);
  EXPECT_EQ(code("{type: resistance, R: 100}", "time: {dt: -0.01, steps: 2}"), 1);
}

}  // namespace
}  // namespace tunica::testing
