// Wall shear stress (solver/wall_shear.hpp, formulation.md 7.2):
// - the cycle statistics on synthetic series whose TAWSS and OSI are known
//   in closed form (a reversing axial field, a rotating one, a constant one),
//   and their checkpoint state;
// - steady Poiseuille flow through tunica-solve on meshes with wall layers:
//   |tau| = 4 mu Q/(pi r^3) along the wall, pointing downstream, converging
//   with the first layer's thickness; TAWSS = |tau| and OSI = 0;
// - a dynamic run with a flow that speeds up without reversing: OSI = 0,
//   TAWSS = the time average of the written series.
#include <gtest/gtest.h>

#include <cmath>

#include "fluid_testing.hpp"
#include "io/vtk_io.hpp"
#include "io/xdmf.hpp"
#include "solver/wall_shear.hpp"

namespace tunica::testing {
namespace {

using solver::WssCycleStatistics;

// tau(t) = (a + cos(2 pi t/T)) e_x over one period: with theta0 = acos(-a),
// int |tau| dt = T/(2 pi) (4 a theta0 + 4 sin theta0 - 2 pi a), |int tau dt| = T |a|.
TEST(wall_shear, osi_of_a_reversing_field_is_the_closed_form) {
  const double T = 0.8, a = 0.3;
  const int n = 4000;
  WssCycleStatistics s(3);  // vector 0 reversing, 1 rotating, 2 constant
  for (int k = 0; k <= n; ++k) {
    const double t = T * k / n, w = 2 * M_PI * t / T;
    s.add(t, {a + std::cos(w), 0, 0, std::cos(w), std::sin(w), 0, 0.2, -0.1, 0.3});
  }
  const double theta0 = std::acos(-a);
  const double magnitude = (4 * a * theta0 + 4 * std::sin(theta0) - 2 * M_PI * a) / (2 * M_PI);
  const double osi = 0.5 * (1 - std::abs(a) / magnitude);
  const auto tawss = s.tawss(), o = s.osi();
  std::printf("reversing: TAWSS %.8f (exact %.8f), OSI %.8f (exact %.8f)\n", tawss[0], magnitude, o[0], osi);
  EXPECT_NEAR(tawss[0], magnitude, 1e-6);
  EXPECT_NEAR(o[0], osi, 1e-6);
  EXPECT_NEAR(tawss[1], 1.0, 1e-9);  // rotating at constant magnitude: no net direction
  EXPECT_NEAR(o[1], 0.5, 1e-9);
  EXPECT_NEAR(tawss[2], std::sqrt(0.14), 1e-12);
  EXPECT_NEAR(o[2], 0.0, 1e-12);
  EXPECT_DOUBLE_EQ(s.first_time(), 0.0);
  EXPECT_DOUBLE_EQ(s.last_time(), T);
}

TEST(wall_shear, statistics_resume_from_their_state) {
  auto tau = [](double t) { return std::vector<double>{std::sin(3 * t) - 0.2, t * t, 1.0}; };
  WssCycleStatistics whole(1), first(1);
  for (int k = 0; k <= 50; ++k) whole.add(0.02 * k, tau(0.02 * k));
  for (int k = 0; k <= 20; ++k) first.add(0.02 * k, tau(0.02 * k));
  WssCycleStatistics second(1);
  second.restore(first.state());
  for (int k = 21; k <= 50; ++k) second.add(0.02 * k, tau(0.02 * k));
  EXPECT_EQ(second.tawss()[0], whole.tawss()[0]);
  EXPECT_EQ(second.osi()[0], whole.osi()[0]);
  EXPECT_GT(whole.osi()[0], 0.01);
  EXPECT_THROW(WssCycleStatistics(2).restore(first.state()), std::invalid_argument);
  WssCycleStatistics one(1);  // a steady solve: one sample
  one.add(1.0, {3, 4, 0});
  EXPECT_DOUBLE_EQ(one.tawss()[0], 5.0);
  EXPECT_DOUBLE_EQ(one.osi()[0], 0.0);
}

TEST(wall_shear, window_start) {
  EXPECT_DOUBLE_EQ(solver::wss_window_start(3.0, 1.0, false), 2.0);
  EXPECT_DOUBLE_EQ(solver::wss_window_start(0.5, 1.0, false), 0.0);
  EXPECT_DOUBLE_EQ(solver::wss_window_start(3.0, 0.0, false), 0.0);
  EXPECT_DOUBLE_EQ(solver::wss_window_start(1.0, 0.0, true), 1.0);
}

struct SurfaceSeries {
  std::vector<double> xyz, wss;  // per surface node
  std::vector<size_t> dims;
};
SurfaceSeries read_wss(const std::string& out, int step) {
  SurfaceSeries s;
  s.xyz = io::read_h5_dataset(out + "/wall_shear.h5", "/mesh/geometry");
  s.wss = io::read_h5_dataset(out + "/wall_shear.h5", "/wss/" + std::to_string(step), &s.dims);
  return s;
}

double magnitude(const std::vector<double>& w, size_t k) {
  return std::sqrt(w[3 * k] * w[3 * k] + w[3 * k + 1] * w[3 * k + 1] + w[3 * k + 2] * w[3 * k + 2]);
}

struct WallShearError {
  double mean = 0, worst = 0, transverse = 0;
};

// Steady Poiseuille in a tube of length 0.6 (the Poisson inflow profile is
// close to the parabola: developed from the inlet) with wall layers whose
// first is `first_layer` thick: |tau| at the wall nodes of the middle third
// against 4 mu Q/(pi r^3); TAWSS = |tau| and OSI = 0 (one steady sample).
WallShearError poiseuille_wss(const TempDir& dir, double first_layer) {
  const double L = 0.6, exact = 4 * kMu * kQ / (M_PI * std::pow(kR, 3));
  const std::string tag = "l" + std::to_string(int(std::lround(first_layer * 1e4)));
  write_layered_tube(dir / (tag + ".msh"), 0.08, first_layer, L, 0.05);
  write_file(dir / "case.yaml", fluid_case());
  const RunResult r = solve_fluid(dir / "case.yaml", dir / (tag + ".msh"), dir / tag);
  EXPECT_EQ(r.code, 0) << r.output;
  const auto steps = io::read_xdmf_steps(dir / (tag + "/wall_shear.xdmf"));
  EXPECT_EQ(steps.size(), 2u);
  EXPECT_TRUE(steps.back().attributes.count("wss") && steps.back().attributes.count("wss_face"));
  const SurfaceSeries s = read_wss(dir / tag, 1);
  EXPECT_EQ(s.dims[1], 3u);
  WallShearError e;
  int n = 0;
  for (size_t k = 0; k < s.dims[0]; ++k) {
    const double z = s.xyz[3 * k + 2];
    if (z < L / 3 || z > 2 * L / 3) continue;
    const double mag = magnitude(s.wss, k);
    e.mean += mag, ++n;
    e.worst = std::max(e.worst, std::abs(mag - exact) / exact);
    e.transverse = std::max(e.transverse, std::hypot(s.wss[3 * k], s.wss[3 * k + 1]) / mag);
    EXPECT_GT(s.wss[3 * k + 2], 0) << "downstream";
  }
  EXPECT_GT(n, 50);
  e.mean = std::abs(e.mean / n - exact) / exact;
  std::printf("first layer %.4f cm: WSS over %d wall nodes of the middle third: mean error %.2f %% of 4 mu Q/(pi r^3) "
              "= %.5f, worst node %.2f %%, largest transverse part %.4f\n",
              first_layer, n, 100 * e.mean, exact, 100 * e.worst, e.transverse);
  const data::PolyData cycle = io::read_vtp(dir / (tag + "/wall_shear_cycle.vtp"));
  EXPECT_EQ(cycle.points.size(), s.dims[0]);
  for (size_t k = 0; k < std::min(s.dims[0], cycle.points.size()); ++k) {
    EXPECT_NEAR(cycle.point_data.at("TAWSS").values[k], magnitude(s.wss, k), 1e-12 * exact);
    EXPECT_EQ(cycle.point_data.at("OSI").values[k], 0.0);
  }
  return e;
}

TEST(wall_shear, poiseuille_wall_shear_stress) {
  const TempDir dir("wss-poiseuille");
  const WallShearError coarse = poiseuille_wss(dir, 0.012), fine = poiseuille_wss(dir, 0.006);
  // The P1 gradient of a wall tetrahedron is the parabola's slope about
  // halfway into it: a bias of order (first layer)/(2 r), hence the wall
  // layers (isotropic tetrahedra graded to 0.02 cm at the wall: 4.3 %).
  // Measured: mean 1.66 % / 0.44 %, worst node 2.2 % / 0.8 %, transverse 1e-3.
  EXPECT_LT(fine.mean, 0.01);
  EXPECT_LT(fine.mean, coarse.mean);
  EXPECT_LT(coarse.mean, 0.03);
  EXPECT_LT(fine.worst, 0.02);
  EXPECT_LT(fine.transverse, 0.01);
}

// A flow ramped up over the run (cosine ramp longer than the run): tau grows
// but never turns, so OSI = 0; TAWSS over the whole run (no period) is the
// trapezoidal mean of |tau| of the written steps.
TEST(wall_shear, accelerating_flow_has_zero_osi) {
  const TempDir dir("wss-dynamic");
  write_tube(dir / "tube.msh", 0.1, kR, 1.0);
  write_file(dir / "case.yaml", replaced(replaced(fluid_case(), "flow: 0.3}", "flow: 0.3, ramp: 0.1}"),
                                        "time: {dt: 1, steps: 1, quasi_static: true}", "time: {dt: 0.01, steps: 5}"));
  const RunResult r = solve_fluid(dir / "case.yaml", dir / "tube.msh", dir / "out");
  ASSERT_EQ(r.code, 0) << r.output;
  const data::PolyData cycle = io::read_vtp(dir / "out/wall_shear_cycle.vtp");
  const auto& osi = cycle.point_data.at("OSI").values;
  const auto& tawss = cycle.point_data.at("TAWSS").values;
  std::vector<SurfaceSeries> series;
  for (int k = 0; k <= 5; ++k) series.push_back(read_wss(dir / "out", k));
  double worst_osi = 0, worst_tawss = 0, largest = 0;
  for (size_t i = 0; i < osi.size(); ++i) {
    double integral = 0;
    for (int k = 0; k < 5; ++k) {
      auto mag = [&](int j) {
        const auto& w = series[size_t(j)].wss;
        return std::sqrt(w[3 * i] * w[3 * i] + w[3 * i + 1] * w[3 * i + 1] + w[3 * i + 2] * w[3 * i + 2]);
      };
      integral += 0.5 * 0.01 * (mag(k) + mag(k + 1));
    }
    worst_osi = std::max(worst_osi, osi[i]);
    worst_tawss = std::max(worst_tawss, std::abs(tawss[i] - integral / 0.05));
    largest = std::max(largest, tawss[i]);
  }
  std::printf("accelerating flow: max OSI %.3e, max |TAWSS - mean of the series| %.3e (max TAWSS %.4f)\n",
              worst_osi, worst_tawss, largest);
  EXPECT_GT(largest, 0.01);
  EXPECT_LT(worst_osi, 1e-3);
  EXPECT_LT(worst_tawss, 1e-9 * largest);
}

}  // namespace
}  // namespace tunica::testing
