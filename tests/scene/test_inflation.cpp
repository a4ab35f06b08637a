// Inflation of a thick tube wall under internal pressure in plane strain
// (ends axially fixed, a quarter with symmetry planes), quasi-static, run
// through tunica-solve: the deformed inner radius against the incompressible
// analytic relation (neo-Hookean) and the semi-analytic one (GOH), the
// observed convergence order over mesh levels, Newton's quadratic
// convergence, no locking at K/mu = 1000, and GOH kappa = 1/3 independent
// of the fibre angle. Numbers: docs/verification.md "Solid".
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdlib>
#include <cstdio>
#include <fstream>

#include "../solver/solver_testing.hpp"

namespace tunica::testing {
namespace {

const TubeWall kTube;  // R_i 0.3, R_o 0.45, L 0.1 cm

// One inflation run: mesh of size h, case, results; returns the largest
// relative error of the inner-radius displacement r_i - R_i over the steps.
struct InflationRun {
  Inflation inflation;
  std::vector<double> analytic;  // r_i per step
  double max_error = 0;          // max_k |u_FE - u_an| / u_an at the last steps
  nlohmann::json log;
  std::string output;
};

InflationRun inflate(const TempDir& dir, const std::string& tag, double h, const std::string& material, double P,
                     int steps, const std::function<double(double)>& difference, const std::string& extra = "",
                     const std::string& fibers_theta = "") {
  InflationRun run;
  const std::string mesh = dir / (tag + ".msh"), case_file = dir / (tag + ".yaml"), out = dir / tag;
  write_quarter_tube(mesh, kTube, h);
  write_file(case_file, inflation_case(material, P, steps, extra));
  std::string args;
  if (!fibers_theta.empty()) {
    write_tube_fibers(dir / (tag + "-fibers.h5"), mesh, std::stod(fibers_theta));
    args = "--fibers " + (dir / (tag + "-fibers.h5"));
  }
  const RunResult r = solve(case_file, mesh, out, args);
  run.output = r.output;
  EXPECT_EQ(r.code, 0) << r.output;
  if (r.code != 0) return run;
  run.inflation = inner_radius(out, mesh, "interface");
  std::ifstream(out + "/solver-log.json") >> run.log;
  for (size_t k = 0; k < run.inflation.time.size(); ++k) {
    const double Pk = P * run.inflation.time[k];  // linear ramp over t in [0, 1]
    const double ra = k == 0 ? kTube.Ri : inflated_radius(difference, kTube.Ri, kTube.Ro, Pk);
    run.analytic.push_back(ra);
    if (k == 0) continue;
    const double err = std::abs(run.inflation.mean_radius[k] - ra) / (ra - kTube.Ri);
    run.max_error = std::max(run.max_error, err);
  }
  return run;
}

void print_table(const char* title, const InflationRun& run, double P) {
  std::printf("%s\n  %8s %12s %12s %12s %10s\n", title, "P", "r_i FE", "r_i exact", "spread", "err u_r");
  for (size_t k = 1; k < run.analytic.size(); ++k)
    std::printf("  %8.0f %12.6f %12.6f %12.2e %9.3f%%\n", P * run.inflation.time[k], run.inflation.mean_radius[k],
                run.analytic[k], run.inflation.max_radius[k] - run.inflation.min_radius[k],
                100 * std::abs(run.inflation.mean_radius[k] - run.analytic[k]) / (run.analytic[k] - kTube.Ri));
}

// The closed form of the neo-Hookean integral checks the quadrature of the
// semi-analytic solutions: P = mu [ln(R/r) - c/(2 r^2)] from r_i to r_o.
TEST(solver_inflation, analytic_relation_closed_form) {
  const double mu = 1e6, Ri = kTube.Ri, Ro = kTube.Ro;
  for (double c : {0.01, 0.0621, 0.2}) {
    const double ri = std::sqrt(Ri * Ri + c), ro = std::sqrt(Ro * Ro + c);
    const double closed = mu * (std::log(Ro / ro) - c / (2 * ro * ro) - std::log(Ri / ri) + c / (2 * ri * ri));
    EXPECT_NEAR(inflation_pressure(neo_hookean_difference(mu), Ri, Ro, c), closed, 1e-10 * closed);
  }
  // GOH with k1 = 0 is neo-Hookean.
  EXPECT_NEAR(inflation_pressure(goh_difference(1e6, 0, 20, 0.1, 0.8), Ri, Ro, 0.05),
              inflation_pressure(neo_hookean_difference(1e6), Ri, Ro, 0.05), 1e-6);
}

const char* kNeoHookean = "{model: neo-hookean, mu: 1e6, incompressible: true}";
const double kNeoHookeanPressure = 2e5;  // 150 mmHg: inner hoop stretch 1.27
// 20 load steps: the rate form of the mass balance drifts by O(dt^2) in u_r
// (5.7e-4 cm at 5 steps, 9e-6 at 40 on h = 0.035), well below the mesh error.
const int kSteps = 20;

double order(double e0, double e1, double h0, double h1) { return std::log(e0 / e1) / std::log(h0 / h1); }

// Three mesh levels: within 1 % on the finest, and the observed order.
TEST(solver_inflation, neo_hookean_incompressible_against_analytic) {
  TempDir dir("inflate-nh");
  const std::vector<double> h = {0.05, 0.035, 0.025};
  std::vector<double> err;
  for (size_t l = 0; l < h.size(); ++l) {
    const InflationRun run = inflate(dir, "nh" + std::to_string(l), h[l], kNeoHookean, kNeoHookeanPressure, kSteps,
                                     neo_hookean_difference(1e6));
    ASSERT_FALSE(run.analytic.empty());
    char title[96];
    std::snprintf(title, sizeof title, "incompressible neo-Hookean, h = %.3f", h[l]);
    if (l + 1 == h.size()) print_table(title, run, kNeoHookeanPressure);
    err.push_back(run.max_error);
    std::printf("h = %.3f: largest error of u_r over the steps %.3f%%\n", h[l], 100 * err.back());
  }
  for (size_t l = 1; l < h.size(); ++l)
    std::printf("observed order h %.3f -> %.3f: %.2f\n", h[l - 1], h[l], order(err[l - 1], err[l], h[l - 1], h[l]));
  const double overall = order(err.front(), err.back(), h.front(), h.back());
  std::printf("observed order h %.3f -> %.3f: %.2f\n", h.front(), h.back(), overall);
  EXPECT_LE(err.back(), 0.01);
  EXPECT_GE(overall, 1.5);
}

// Newton on one large load step: the residual ratios of the full
// (consistent) tangent, q_k = log(R_k+1/R_k)/log(R_k/R_k-1), approach 2.
TEST(solver_inflation, newton_converges_quadratically) {
  TempDir dir("inflate-newton");
  const InflationRun run = inflate(dir, "nh", 0.035, kNeoHookean, kNeoHookeanPressure, 2, neo_hookean_difference(1e6),
                                   "solver: {newton: {rtol: 1e-13, atol: 1e-30}, max_cutbacks: 0}\n");
  ASSERT_EQ(run.log["steps"].size(), 2u);
  for (const auto& step : run.log["steps"]) {
    const std::vector<double> r = step["newton"][0]["residual"];
    std::printf("step %d residuals:", int(step["step"]));
    for (double x : r) std::printf(" %.3e", x);
    std::printf("\n  R_k+1/R_k^2:");
    for (size_t k = 1; k < r.size(); ++k) std::printf(" %.2e", r[k] / (r[k - 1] * r[k - 1]));
    std::printf("\n  orders q_k:");
    // Above the round-off floor, R_k+1/R_k^2 stays bounded (quadratic
    // convergence) and the order reaches 2 once Newton is in its basin.
    const double floor = r.back();  // the round-off level reached
    double best_q = 0, c_min = 1e300, c_max = 0;
    for (size_t k = 1; k < r.size(); ++k) {
      if (r[k] < 1e2 * floor) break;
      const double c = r[k] / (r[k - 1] * r[k - 1]);
      c_min = std::min(c_min, c), c_max = std::max(c_max, c);
      if (k + 1 < r.size() && r[k + 1] >= 1e2 * floor) {
        const double q = std::log(r[k + 1] / r[k]) / std::log(r[k] / r[k - 1]);
        std::printf(" %.2f", q);
        best_q = std::max(best_q, q);
      }
    }
    std::printf("\n");
    EXPECT_GE(best_q, 1.8);
    EXPECT_LE(c_max, 20 * c_min);
    EXPECT_LE(int(step["newton"][0]["iterations"]), 7);
  }
}

// Near-incompressible (Simo-Taylor, K/mu = 1000): no locking; the same
// inflation as the incompressible analytic relation within 2 %.
TEST(solver_inflation, near_incompressible_neo_hookean_does_not_lock) {
  TempDir dir("inflate-nh-k");
  const InflationRun run = inflate(dir, "nhk", 0.025, "{model: neo-hookean, mu: 1e6, bulk_modulus: 1e9}",
                                   kNeoHookeanPressure, kSteps, neo_hookean_difference(1e6));
  print_table("neo-Hookean K/mu = 1000, h = 0.025, against the incompressible relation", run, kNeoHookeanPressure);
  EXPECT_LE(run.max_error, 0.02);
}

// GOH with the paper's abdominal-aorta parameters (Table 2), incompressible,
// fibres at +-47 deg from the axis, up to 120 mmHg, against the
// semi-analytic relation.
const double kGohPressure = 120 * 1333.22387415;  // 120 mmHg

class solver_inflation_goh : public ::testing::TestWithParam<double> {};

TEST_P(solver_inflation_goh, against_semi_analytic) {
  const double kappa = GetParam(), theta = 47 * M_PI / 180;
  TempDir dir("inflate-goh");
  const std::string material = "{model: goh, mu: 41.4 kPa, k1: 2018.8 kPa, k2: 20, kappa: " + std::to_string(kappa) +
                               ", theta: 47 deg, incompressible: true}";
  const InflationRun run = inflate(dir, "goh", 0.025, material, kGohPressure, kSteps,
                                   goh_difference(4.14e5, 2.0188e7, 20, kappa, theta), "", std::to_string(theta));
  char title[96];
  std::snprintf(title, sizeof title, "GOH kappa = %.3f, theta = 47 deg, h = 0.025", kappa);
  print_table(title, run, kGohPressure);
  EXPECT_LE(run.max_error, 0.02);
}

INSTANTIATE_TEST_SUITE_P(kappa, solver_inflation_goh, ::testing::Values(0.0, 0.226));

// A rung of the study harness's GOH inflation ladder (bench/study.py, study
// inflation-goh; not run by ctest): the kappa = 0 case above at element size
// TUNICA_STUDY_H with 40 load steps; one `study:` line with the error and
// the work.
TEST(solver_inflation, DISABLED_GohStudyRung) {
  const char* h = std::getenv("TUNICA_STUDY_H");
  const double theta = 47 * M_PI / 180;
  TempDir dir("inflate-goh-study");
  const std::string material = "{model: goh, mu: 41.4 kPa, k1: 2018.8 kPa, k2: 20, kappa: 0, theta: 47 deg, incompressible: true}";
  const InflationRun run = inflate(dir, "goh", h ? std::atof(h) : 0.025, material, kGohPressure, 40,
                                   goh_difference(4.14e5, 2.0188e7, 20, 0, theta), "", std::to_string(theta));
  long newton = 0, linear = 0;
  for (const auto& st : run.log["steps"]) newton += st["newton_iterations"].get<long>(), linear += st["linear_iterations"].get<long>();
  std::printf("study: error %.10g unknowns %ld newton %ld linear %ld\n", run.max_error, 4 * run.log["nodes"].get<long>(),
              newton, linear);
}

// kappa = 1/3 makes H_f = I/3 for every fibre direction: the GOH wall is
// isotropic and theta = 40 and 50 deg inflate it identically (to solver
// tolerance) on the same mesh.
TEST(solver_inflation, goh_isotropic_dispersion_ignores_fibre_angle) {
  TempDir dir("inflate-goh-iso");
  const std::string material = "{model: goh, mu: 41.4 kPa, k1: 2018.8 kPa, k2: 20, kappa: 0.3333333333333333, "
                               "theta: 47 deg, incompressible: true}";
  const std::string mesh = dir / "m.msh";
  write_quarter_tube(mesh, kTube, 0.05);
  write_file(dir / "c.yaml", inflation_case(material, kGohPressure, 4, "solver: {newton: {rtol: 1e-12}}\n"));
  std::vector<std::vector<double>> u;
  for (double theta : {40.0, 50.0}) {
    const std::string fibers = dir / ("f" + std::to_string(int(theta)) + ".h5"), out = dir / std::to_string(int(theta));
    write_tube_fibers(fibers, mesh, theta * M_PI / 180);
    const RunResult r = solve(dir / "c.yaml", mesh, out, "--fibers " + fibers);
    ASSERT_EQ(r.code, 0) << r.output;
    u.push_back(io::read_h5_dataset(out + "/results.h5", "/displacement/4"));
  }
  double diff = 0, size = 0;
  for (size_t i = 0; i < u[0].size(); ++i) diff = std::max(diff, std::abs(u[0][i] - u[1][i])), size = std::max(size, std::abs(u[0][i]));
  std::printf("kappa = 1/3: max |u(40 deg) - u(50 deg)| = %.2e cm, max |u| = %.2e cm\n", diff, size);
  EXPECT_LE(diff, 1e-9 * size);
}

}  // namespace
}  // namespace tunica::testing
