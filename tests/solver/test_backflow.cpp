// Backflow stabilization (fem::BackflowStabilization, beta = 0.2) in the
// fluid scene: a bent tube (gmsh torus segment, tube radius 0.15 cm, bend
// radius 0.6 cm, 90 degrees, coarse h = 0.05), a pulsatile inflow with a
// reversed-flow phase, Q(t) = 1 + 4 sin(2 pi t/T) cm^3/s (T = 0.2 s; mean
// velocity from -42 to +71 cm/s, Re up to ~560), a resistance outlet, two
// cycles at dt = 0.01 s. With the stabilization the run completes with
// finite fields and the outlet passes the inflow, reversed phase included.
// The same run without it (beta = 0) is measured below (see the comment at
// its assertions and docs/verification.md).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>

#include "../support/testing.hpp"
#include "lumen_meshes.hpp"
#include "io/msh_reader.hpp"
#include "io/xdmf.hpp"

namespace tunica::testing {
namespace {
using namespace lumen;

constexpr double kPeriod = 0.2, kAmplitude = 4;

std::string bent_case(double beta, int steps) {
  return "material:\n  fluid: {density: 1.06, viscosity: 0.04}\n"
         "fluid:\n"
         "  inlet: {face: inlet, flow: {type: fourier, a0: 1.0, b: [4], period: 0.2 s}}\n"
         "  walls: [interface]\n"
         "  outlets:\n    outlet: {type: resistance, R: 1000, backflow: " +
         std::to_string(beta) +
         "}\n"
         "time: {dt: 0.01, steps: " + std::to_string(steps) + "}\n"
         "solver:\n  newton: {rtol: 1e-6, atol: 1e-10, max_iterations: 12}\n  max_cutbacks: 2\n";
}

struct BentRun {
  RunResult result;
  std::map<std::string, std::vector<double>> csv;
  std::string out;
};

BentRun run_bent(const TempDir& dir, const std::string& mesh, double beta, int steps, const std::string& tag) {
  write_file(dir / (tag + ".yaml"), bent_case(beta, steps));
  BentRun r;
  r.out = dir / tag;
  r.result = run(bin("tunica-solve") + " --scene fluid --case " + (dir / (tag + ".yaml")) + " --mesh " + mesh +
                 " --out " + r.out);
  if (std::filesystem::exists(r.out + "/outlets.csv")) r.csv = read_columns(r.out + "/outlets.csv");
  return r;
}

// What a run did: Newton iterations and sub-steps (cut-backs) from
// solver-log.json, the largest speed on the outlet face over the steps of
// the reversed phase (Q(t) < 0), and over all steps.
struct Measures {
  int newton = 0, substeps = 0, steps = 0;
  double outlet_speed = 0, reversed_speed = 0;
};
Measures measure(const BentRun& r, const std::string& mesh_file) {
  Measures m;
  const nlohmann::json log = nlohmann::json::parse(std::ifstream(r.out + "/solver-log.json"));
  for (const auto& s : log["steps"]) {
    ++m.steps;
    for (const auto& n : s["newton_iterations"]) m.newton += n.get<int>(), ++m.substeps;
  }
  const data::TetMesh mesh = io::read_msh(mesh_file, {{"fluid"}, {}});
  std::set<int> outlet;
  for (const auto& t : mesh.faces.at("outlet")) outlet.insert(t.begin(), t.end());
  const auto steps = io::read_xdmf_steps(r.out + "/results.xdmf");
  for (size_t k = 0; k < steps.size(); ++k) {
    const auto v = io::read_h5_dataset(r.out + "/results.h5", "/velocity/" + std::to_string(k));
    const bool reversed = 1 + kAmplitude * std::sin(2 * M_PI * steps[k].time / kPeriod) < 0;
    for (int n : outlet) {
      const double speed = std::hypot(v[3 * size_t(n)], v[3 * size_t(n) + 1], v[3 * size_t(n) + 2]);
      m.outlet_speed = std::max(m.outlet_speed, speed);
      if (reversed) m.reversed_speed = std::max(m.reversed_speed, speed);
    }
  }
  return m;
}

TEST(Backflow, ReversedFlowTwoCyclesOnABentTube) {
  const TempDir dir("backflow");
  const std::string mesh = dir / "bent.msh";
  write_bent_tube(mesh, 0.05, 0.15, 0.6, M_PI / 2);

  const BentRun with = run_bent(dir, mesh, 0.2, 40, "with");
  ASSERT_EQ(with.result.code, 0) << with.result.output;
  const auto& t = with.csv.at("time");
  ASSERT_EQ(t.size(), 41u);
  EXPECT_NEAR(t.back(), 2 * kPeriod, 1e-9);
  double most_reversed = 0, worst_balance = 0;
  for (size_t k = 1; k < t.size(); ++k) {
    const double in = -with.csv.at("inlet_flow")[k], out = with.csv.at("outlet_flow")[k];
    const double q = 1 + kAmplitude * std::sin(2 * M_PI * t[k] / kPeriod);
    EXPECT_NEAR(in, q, 1e-8 * std::max(1.0, std::abs(q)));
    EXPECT_TRUE(std::isfinite(out) && std::isfinite(with.csv.at("outlet_pressure")[k]));
    worst_balance = std::max(worst_balance, std::abs(out - in) / (1 + kAmplitude));
    most_reversed = std::min(most_reversed, out);
  }
  std::printf("with backflow stabilization: outlet flow down to %.3f cm^3/s, |Q_out - Q_in| <= %.2e of the peak\n",
              most_reversed, worst_balance);
  EXPECT_LT(most_reversed, -0.5 * (kAmplitude - 1));  // the outlet did see the reversed phase
  EXPECT_LT(worst_balance, 1e-10);  // sum of the mass rows = the flux balance: exact
  // Finite velocity and pressure at the last step.
  const auto steps = io::read_xdmf_steps(with.out + "/results.xdmf");
  ASSERT_EQ(steps.size(), 41u);
  for (const char* field : {"/velocity/", "/pressure/"}) {
    const auto v = io::read_h5_dataset(with.out + "/results.h5", field + std::to_string(steps.size() - 1));
    ASSERT_FALSE(v.empty());
    for (double x : v) ASSERT_TRUE(std::isfinite(x)) << field;
  }

  const Measures mw = measure(with, mesh);

  // The first cycle without the stabilization. Measured (h = 0.05, dt =
  // 0.01): it completes too at this Reynolds number, with more cut-backs and
  // Newton iterations (23 sub-steps and 131 iterations for the cycle, vs 44
  // and 232 for the two stabilized ones) and a faster velocity on the outlet
  // face in the reversed phase: up to 94.4 cm/s, vs 71.0 cm/s with beta = 0.2
  // (over both of its cycles). No divergence was seen on this coarse mesh,
  // also with Q = 1 + 8 sin(2 pi t/T) (both runs complete with cut-backs).
  const BentRun without = run_bent(dir, mesh, 0.0, 20, "without");
  const Measures mo = measure(without, mesh);
  std::printf("with beta = 0.2: exit 0, %d steps, %d sub-steps, %d Newton iterations, outlet speed <= %.1f cm/s, "
              "<= %.1f cm/s in the reversed phase\n",
              mw.steps, mw.substeps, mw.newton, mw.outlet_speed, mw.reversed_speed);
  std::printf("with beta = 0:   exit %d, %d steps, %d sub-steps, %d Newton iterations, outlet speed <= %.1f cm/s, "
              "<= %.1f cm/s in the reversed phase\n",
              without.result.code, mo.steps, mo.substeps, mo.newton, mo.outlet_speed, mo.reversed_speed);
  EXPECT_EQ(without.result.code, 0) << without.result.output;
  EXPECT_GT(mo.reversed_speed, 1.15 * mw.reversed_speed);
}

}  // namespace
}  // namespace tunica::testing
