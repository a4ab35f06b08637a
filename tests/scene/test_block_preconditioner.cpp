// The block preconditioner (solver.linear: block, issue 30) against the LU
// it replaces (reused-lu), on the wave tube and on the curved tube at
// coarse (GOH case 3, the paper's mesh size class): the same Newton
// iterations step by step, the same states to Newton's tolerance.
//
// Both are inexact Newton methods over the same Jacobian-free operator
// (solver/newton.hpp), whose linear solves stop at the forcing term 1e-3:
// an intermediate residual depends on where the Krylov solve stopped, within
// 1e-3 of the previous one, not on the preconditioner otherwise; the
// converged states agree to Newton's tolerance (rtol 1e-6 per block).
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "../pipeline/make_testing.hpp"
#include "../support/series_testing.hpp"
#include "../support/testing.hpp"
#include "wave_case.hpp"

namespace tunica::testing {
namespace {

namespace fs = std::filesystem;

nlohmann::json solver_log(const std::string& out) {
  return nlohmann::json::parse(std::ifstream(out + "/solver-log.json"));
}

// Step by step: the iteration counts within one of each other, each step's
// first residual (the predictor at the state the last step left) within
// `first_tol` relative, every step converged; returns the largest relative
// difference of the first residuals.
double compare_histories(const nlohmann::json& lu, const nlohmann::json& block, double first_tol) {
  const auto& a = lu["steps"];
  const auto& b = block["steps"];
  EXPECT_EQ(a.size(), b.size());
  double worst = 0;
  for (size_t k = 0; k < std::min(a.size(), b.size()); ++k) {
    const int na = a[k]["newton_iterations"], nb = b[k]["newton_iterations"];
    EXPECT_LE(std::abs(na - nb), 1) << "step " << k + 1;
    EXPECT_EQ(b[k]["cutbacks"].get<int>(), 0) << "step " << k + 1;
    const double ra = a[k]["newton"][0]["residual"][0], rb = b[k]["newton"][0]["residual"][0];
    const double d = std::abs(ra - rb) / ra;
    worst = std::max(worst, d);
    EXPECT_LT(d, first_tol) << "step " << k + 1 << ": first residual " << ra << " (reused-lu), " << rb << " (block)";
    std::printf("step %zu: reused-lu %d Newton its %s; block %d %s\n", k + 1, na,
                a[k]["newton"][0]["residual"].dump().c_str(), nb, b[k]["newton"][0]["residual"].dump().c_str());
  }
  return worst;
}

// tunica-solve --scene fsi with the case files `cases` (reused-lu, then
// block) into `dir`/reused-lu and `dir`/block (`args`: mesh and fibres),
// then the comparison above; the states of every output step within
// Newton's tolerance (rtol 1e-6 per block), and the block run in less memory.
void expect_same_newton_steps(const std::string& name, const TempDir& dir, const std::string (&cases)[2],
                              const std::string& args, size_t output_steps, double first_tol) {
  const std::string outs[2] = {dir / "reused-lu", dir / "block"};
  for (int i = 0; i < 2; ++i) {
    const RunResult r = run(bin("tunica-solve") + " --scene fsi --case " + cases[i] + " " + args + " --out " + outs[i]);
    ASSERT_EQ(r.code, 0) << r.output;
  }
  const auto lu = solver_log(outs[0]), block = solver_log(outs[1]);
  EXPECT_EQ(block["linear_solver"], "block");
  EXPECT_EQ(block["mesh_motion"]["solver"], "cg+gamg");
  // No prestress, no wall face load: the wall's velocity rows are symmetric.
  EXPECT_EQ(block["wall_factor"], "mumps-cholesky");
  EXPECT_GT(block["mesh_motion"]["linear_iterations"].get<long>(), 0) << "the mesh motion is iterative";
  const double first = compare_histories(lu, block, first_tol);
  const double states = series_difference(outs[0], outs[1], "results", output_steps);
  const double mem_lu = lu["peak_memory_mb"], mem_block = block["peak_memory_mb"];
  std::printf("%s: first residuals within %.2e, states within %.2e relative; peak memory %.0f MB (reused-lu), "
              "%.0f MB (block)\n", name.c_str(), first, states, mem_lu, mem_block);
  EXPECT_LT(states, 1e-5);
  EXPECT_LT(mem_block, mem_lu) << "the block preconditioner holds no factor of the whole system";
}

TEST(BlockPreconditioner, TheWaveTubeTakesTheSameNewtonStepsAsTheLu) {
  TempDir dir("block-wave");
  const std::string mesh = make_wave_mesh(dir.str());
  ASSERT_FALSE(mesh.empty());
  WaveTube w;
  w.steps = 5;
  const std::string cases[2] = {dir / "reused-lu.yaml", dir / "block.yaml"};
  w.solver = "{linear: reused-lu, newton: {rtol: 1e-6}}";
  write_file(cases[0], wave_case(w));
  w.solver = "{linear: block, newton: {rtol: 1e-6}}";
  write_file(cases[1], wave_case(w));
  expect_same_newton_steps("wave tube", dir, cases, "--mesh " + mesh, 6, 1e-5);
}

TEST(BlockPreconditioner, TheCurvedTubeAtCoarseTakesTheSameNewtonStepsAsTheLu) {
  TempDir dir("block-curved-tube");
  const std::string case_dir = dir / "curved-tube";
  std::ifstream in(TUNICA_SOURCE_DIR "/cases/curved-tube/case.yaml");
  std::stringstream s;
  s << in.rdbuf();
  std::string text = s.str();
  const std::string time_from = "time: {dt: 1e-3 s, end_time: {coarse: 0.005 s";
  const size_t at = text.find(time_from);
  ASSERT_NE(at, std::string::npos) << "cases/curved-tube/case.yaml changed";
  text.replace(at, text.find('\n', at) - at, "time: {dt: 1e-3 s, steps: 3}");
  write_file(case_dir + "/case.yaml", text);
  fs::copy_file(TUNICA_SOURCE_DIR "/cases/curved-tube/pulse-flow.csv", case_dir + "/pulse-flow.csv");
  const RunResult m = run(make(dir / "runs", "CASE=" + case_dir + " LEVEL=coarse fibers"));
  ASSERT_EQ(m.code, 0) << m.output;
  const std::string level = dir / "runs/curved-tube/coarse";
  const std::string solver_from = "solver: {linear: reused-lu";
  const size_t solver_at = text.find(solver_from);
  ASSERT_NE(solver_at, std::string::npos) << "cases/curved-tube/case.yaml changed";
  write_file(case_dir + "/block.yaml", text.replace(solver_at, solver_from.size(), "solver: {linear: block"));
  const std::string cases[2] = {case_dir + "/case.yaml", case_dir + "/block.yaml"};
  expect_same_newton_steps("curved tube (coarse)", dir, cases,
                           "--mesh " + level + "/mesh.msh --fibers " + level + "/fibers.h5", 4, 1e-4);
}

}  // namespace
}  // namespace tunica::testing
