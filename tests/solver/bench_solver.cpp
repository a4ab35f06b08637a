// Benchmark helpers run by bench/solver-throughput.sh (disabled in the test
// suite: --gtest_also_run_disabled_tests). They report, they do not fail on
// time.
//   solver_bench.DISABLED_prepare            quarter-tube meshes and analytic fibres
//                                            in $TUNICA_BENCH_DIR for h in $TUNICA_BENCH_H
//   solver_bench.DISABLED_kernel_throughput  SolidKernel::evaluate alone, NH and GOH
//   solver_bench.DISABLED_inflation_convergence  the NH inflation error on the
//                                            meshes of $TUNICA_BENCH_H ($TUNICA_BENCH_STEPS steps)
#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <sstream>

#include "fem/solid_kernel.hpp"
#include "material/goh.hpp"
#include "material/neo_hookean.hpp"
#include "solver_testing.hpp"

namespace tunica::testing {
namespace {

std::vector<double> bench_sizes() {
  std::vector<double> h;
  std::istringstream in(std::getenv("TUNICA_BENCH_H") ? std::getenv("TUNICA_BENCH_H") : "0.035 0.025");
  for (double x; in >> x;) h.push_back(x);
  return h;
}
std::string bench_dir() { return std::getenv("TUNICA_BENCH_DIR") ? std::getenv("TUNICA_BENCH_DIR") : "."; }
std::string mesh_name(double h) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "tube-h%.4f", h);
  return buf;
}

TEST(solver_bench, DISABLED_prepare) {
  for (double h : bench_sizes()) {
    const std::string stem = bench_dir() + "/" + mesh_name(h);
    write_quarter_tube(stem + ".msh", TubeWall{}, h);
    write_tube_fibers(stem + "-fibers.h5", stem + ".msh", 47 * M_PI / 180);
    const data::TetMesh m = io::read_msh(stem + ".msh", {{"wall"}, {}});
    std::printf("mesh %s %zu nodes %zu tets\n", (stem + ".msh").c_str(), m.nodes.size(), m.tets.size());
  }
}

TEST(solver_bench, DISABLED_kernel_throughput) {
  using namespace material;
  const MixedSolid nh(std::make_unique<NeoHookean>(1e6), std::make_unique<IncompressibleVolumetric>(1.0));
  const MixedSolid goh(std::make_unique<GOH>(4.14e4, 2.0188e6, 20, 0.226), std::make_unique<IncompressibleVolumetric>(1.0));
  fem::ElementState s;
  s.X << 0, 1, 0.1, 0.2, 0, 0.1, 1.1, 0.1, 0, 0.2, 0.1, 0.9;
  s.X *= 0.02;
  s.u = 0.05 * s.X;
  s.v.setConstant(0.1);
  s.vdot.setConstant(1.0);
  s.p << 1e4, 2e4, 1.5e4, 1.2e4;
  s.pdot.setConstant(1e3);
  std::array<FiberPair, fem::kWallQuadraturePoints> fibers;
  for (auto& f : fibers) f = goh_fiber_pair(Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitZ(), Eigen::Vector3d::UnitX(), 0.8);
  for (const auto& [name, solid] : {std::make_pair("neo-hookean", &nh), std::make_pair("goh", &goh)})
    for (bool tangent : {true, false})
      for (bool inertia : {false, true}) {
        const fem::SolidKernel kernel(*solid);
        s.fibers = solid->uses_fibers() ? fibers.data() : nullptr;
        fem::ElementVector R;
        fem::ElementMatrix K;
        const fem::StageCoefficients c{1.5, 1e-3, 1e-6 / 1.5, inertia};
        const int n = 200000;
        volatile double sink = 0;  // keeps the loop
        const auto t0 = std::chrono::steady_clock::now();
        for (int i = 0; i < n; ++i) {
          s.u(0, 1) = 1e-3 * (i % 7);  // defeat hoisting
          kernel.evaluate(s, c, R, tangent ? &K : nullptr);
          sink = sink + R[0];
        }
        const double sec = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        std::printf("kernel %s %s %s: %.3g elements/s, %.3g quadrature-point evaluations/s\n", name,
                    tangent ? "residual+tangent" : "residual", inertia ? "dynamic" : "quasi-static", n / sec,
                    n * fem::kWallQuadraturePoints / sec);
      }
}

TEST(solver_bench, DISABLED_inflation_convergence) {
  const int steps = std::getenv("TUNICA_BENCH_STEPS") ? std::atoi(std::getenv("TUNICA_BENCH_STEPS")) : 40;
  const TubeWall tube;
  const double P = 2e5, mu = 1e6;
  const double exact = inflated_radius(neo_hookean_difference(mu), tube.Ri, tube.Ro, P);
  std::vector<double> h, err;
  for (double size : bench_sizes()) {
    const std::string stem = bench_dir() + "/" + mesh_name(size);
    write_file(stem + "-nh.yaml",
               inflation_case("{model: neo-hookean, mu: 1e6, incompressible: true}", P, steps));
    const auto t0 = std::chrono::steady_clock::now();
    const RunResult r = solve(stem + "-nh.yaml", stem + ".msh", stem + "-nh");
    ASSERT_EQ(r.code, 0) << r.output;
    const double sec = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const Inflation inf = inner_radius(stem + "-nh", stem + ".msh", "interface");
    const data::TetMesh m = io::read_msh(stem + ".msh", {{"wall"}, {}});
    h.push_back(size);
    err.push_back(std::abs(inf.mean_radius.back() - exact) / (exact - tube.Ri));
    std::printf("convergence h %.4f: %zu nodes %zu tets, r_i %.6f exact %.6f, error of u_r %.3f%%, %.1f s\n", size,
                m.nodes.size(), m.tets.size(), inf.mean_radius.back(), exact, 100 * err.back(), sec);
    if (err.size() > 1)
      std::printf("convergence order %.4f -> %.4f: %.2f\n", h[h.size() - 2], size,
                  std::log(err[err.size() - 2] / err.back()) / std::log(h[h.size() - 2] / size));
  }
}

}  // namespace
}  // namespace tunica::testing
