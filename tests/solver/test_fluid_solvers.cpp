// The fluid scene's linear solvers and parallel runs: the field-split (v | p)
// Schur preconditioner with BoomerAMG gives the direct solve's Poiseuille
// pressure drop to solver tolerance, logging its Krylov iterations per
// step, and its options yield to the command line; 2 MPI ranks give the
// 1-rank flow; outlets.png is a valid PNG.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <fstream>

#include "fluid_testing.hpp"
#include "io/xdmf.hpp"

namespace tunica::testing {
namespace {

struct Fixture {
  TempDir dir{"fluid-solvers"};
  std::string mesh = dir / "tube.msh";
  Fixture() { write_tube(mesh, 0.09); }
};
const Fixture& fixture() {
  static Fixture f;
  return f;
}

nlohmann::json read_log(const std::string& out) {
  nlohmann::json log;
  std::ifstream(out + "/solver-log.json") >> log;
  return log;
}

TEST(fluid_solvers, fieldsplit_gives_the_direct_pressure_drop) {
  const Fixture& f = fixture();
  write_file(f.dir / "direct.yaml", fluid_case());
  write_file(f.dir / "split.yaml", replaced(fluid_case(), "solver:\n", "solver:\n  linear: fieldsplit\n"));
  const RunResult d = solve_fluid(f.dir / "direct.yaml", f.mesh, f.dir / "direct");
  ASSERT_EQ(d.code, 0) << d.output;
  const RunResult s = solve_fluid(f.dir / "split.yaml", f.mesh, f.dir / "split");
  ASSERT_EQ(s.code, 0) << s.output;
  auto a = last_row(f.dir / "direct/outlets.csv"), b = last_row(f.dir / "split/outlets.csv");
  const double dp_direct = a["inlet_pressure"] - a["outlet_pressure"], dp_split = b["inlet_pressure"] - b["outlet_pressure"];
  const nlohmann::json log = read_log(f.dir / "split");
  EXPECT_EQ(log["linear_solver"], "fieldsplit");
  int krylov = 0;
  for (const auto& step : log["steps"]) krylov += int(step["linear_iterations"]);
  std::printf("Poiseuille dP: direct %.12g, fieldsplit %.12g (relative difference %.2e); fieldsplit: %d Newton, "
              "%d FGMRES iterations\n",
              dp_direct, dp_split, std::abs(dp_split - dp_direct) / dp_direct, int(log["steps"][0]["newton_iterations"]),
              krylov);
  // Newton stops at rtol 1e-10 per block in both runs.
  EXPECT_NEAR(dp_split, dp_direct, 1e-7 * dp_direct);
  EXPECT_NEAR(b["outlet_flow"], a["outlet_flow"], 1e-7 * kQ);
  EXPECT_GT(krylov, int(log["steps"][0]["newton_iterations"]));  // an iterative solve: more than one per Newton step
  // The preset's options are defaults: the command line overrides them
  // (a loose Krylov tolerance: fewer Krylov iterations per Newton iteration).
  const RunResult loose = solve_fluid(f.dir / "split.yaml", f.mesh, f.dir / "loose", "-ksp_rtol 1e-3");
  ASSERT_EQ(loose.code, 0) << loose.output;
  const nlohmann::json ll = read_log(f.dir / "loose");
  const double per_newton = double(krylov) / int(log["steps"][0]["newton_iterations"]);
  const double per_newton_loose = double(int(ll["steps"][0]["linear_iterations"])) / int(ll["steps"][0]["newton_iterations"]);
  std::printf("FGMRES iterations per Newton iteration: rtol 1e-8 (preset) %.1f, -ksp_rtol 1e-3 %.1f\n", per_newton,
              per_newton_loose);
  EXPECT_LT(per_newton_loose, 0.7 * per_newton);
  auto c = last_row(f.dir / "loose/outlets.csv");
  EXPECT_NEAR(c["inlet_pressure"] - c["outlet_pressure"], dp_direct, 1e-7 * dp_direct);  // Newton still converges
  // The direct solve logs one "iteration" per Newton step.
  const nlohmann::json dl = read_log(f.dir / "direct");
  EXPECT_EQ(int(dl["steps"][0]["linear_iterations"]), int(dl["steps"][0]["newton_iterations"]));
}

TEST(fluid_solvers, two_ranks_give_the_one_rank_flow) {
  if (!have_mpirun()) GTEST_SKIP() << "mpirun not found";
  const Fixture& f = fixture();
  write_file(f.dir / "np.yaml", fluid_case());
  std::vector<std::vector<double>> v, p;
  std::vector<std::map<std::string, double>> rows;
  for (int n : {1, 2}) {
    const std::string out = f.dir / ("np" + std::to_string(n));
    const RunResult r = solve_fluid(f.dir / "np.yaml", f.mesh, out, "", n);
    ASSERT_EQ(r.code, 0) << r.output;
    EXPECT_EQ(int(read_log(out)["ranks"]), n);
    v.push_back(io::read_h5_dataset(out + "/results.h5", "/velocity/1"));
    p.push_back(io::read_h5_dataset(out + "/results.h5", "/pressure/1"));
    rows.push_back(last_row(out + "/outlets.csv"));
  }
  double dv = 0, vmax = 0, dp = 0, pmax = 0;
  for (size_t i = 0; i < v[0].size(); ++i) dv = std::max(dv, std::abs(v[0][i] - v[1][i])), vmax = std::max(vmax, std::abs(v[0][i]));
  for (size_t i = 0; i < p[0].size(); ++i) dp = std::max(dp, std::abs(p[0][i] - p[1][i])), pmax = std::max(pmax, std::abs(p[0][i]));
  std::printf("1 vs 2 ranks: max |dv| %.2e (of %.3f cm/s), max |dp| %.2e (of %.4f dyn/cm^2), outlet flow %.15g vs %.15g\n",
              dv, vmax, dp, pmax, rows[0]["outlet_flow"], rows[1]["outlet_flow"]);
  EXPECT_LE(dv, 1e-8 * vmax);
  EXPECT_LE(dp, 1e-8 * pmax);
  for (const char* k : {"inlet_flow", "outlet_flow", "inlet_pressure", "outlet_pressure"})
    EXPECT_NEAR(rows[0][k], rows[1][k], 1e-8 * std::max(std::abs(rows[0][k]), 1.0)) << k;
}

// The PNG signature, an IHDR chunk of the plot's size, and an IEND chunk.
TEST(fluid_solvers, outlets_png_is_written) {
  const Fixture& f = fixture();
  write_file(f.dir / "png.yaml", fluid_case());
  const RunResult r = solve_fluid(f.dir / "png.yaml", f.mesh, f.dir / "png");
  ASSERT_EQ(r.code, 0) << r.output;
  std::ifstream in(f.dir / "png/outlets.png", std::ios::binary);
  ASSERT_TRUE(in.good());
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  ASSERT_GT(bytes.size(), 1000u);
  EXPECT_EQ(bytes.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
  EXPECT_EQ(bytes.substr(12, 4), "IHDR");
  auto be32 = [&](size_t at) {
    return (unsigned(uint8_t(bytes[at])) << 24) | (unsigned(uint8_t(bytes[at + 1])) << 16) |
           (unsigned(uint8_t(bytes[at + 2])) << 8) | unsigned(uint8_t(bytes[at + 3]));
  };
  EXPECT_EQ(be32(16), 960u);      // width
  EXPECT_EQ(be32(20), 3 * 380u);  // three panels: flow, pressure, area
  EXPECT_EQ(bytes.substr(bytes.size() - 8, 4), "IEND");
}

}  // namespace
}  // namespace tunica::testing
