// A two-layer thick tube inflated (issue 28 acceptance; the layered wall of
// mesh/tissue_layers.hpp and a law per layer, SolidKernel's layers): the
// quarter tube of test_inflation.cpp split at R_m = R_i + 2/3 (R_o - R_i),
// media and adventitia incompressible neo-Hookean of different shear
// moduli, plane strain, a follower pressure. Against the semi-analytic
// solution integrated layer by layer (independent of the code under test):
//   P = int_{r_i}^{r_m} mu_m (l^2 - l^-2)/r dr + int_{r_m}^{r_o} mu_a (l^2 - l^-2)/r dr,
//   l = r / sqrt(r^2 - c), c = r_i^2 - R_i^2,
// the inner radius within 1 % at the finest of three levels with its order;
// the stresses per cell against sigma_rr(r) = -P + int_{r_i}^{r} ..., and
// sigma_tt = sigma_rr + mu (l^2 - l^-2): sigma_rr continuous across R_m,
// sigma_tt jumping by (mu_m - mu_a)(l^2 - l^-2) there.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "../solver/solver_testing.hpp"
#include "io/xdmf.hpp"

namespace tunica::testing {
namespace {

const TubeWall kTube;  // R_i 0.3, R_o 0.45, L 0.1 cm
const double kRm = kTube.Ri + 2.0 / 3.0 * (kTube.Ro - kTube.Ri);
const double kMuMedia = 1e6, kMuAdventitia = 2e5, kPressure = 1.5e5;
const int kSteps = 20;  // as test_inflation.cpp: the rate form's drift well below the mesh error
const char* kLayeredLaw =
    "{media: {model: neo-hookean, mu: 1e6, incompressible: true},"
    " adventitia: {model: neo-hookean, mu: 2e5, incompressible: true}}";

// P(c), both layers.
double layered_pressure(double c) {
  return inflation_pressure(neo_hookean_difference(kMuMedia), kTube.Ri, kRm, c) +
         inflation_pressure(neo_hookean_difference(kMuAdventitia), kRm, kTube.Ro, c);
}

// c at pressure P (P(c) increasing): bisection.
double layered_c(double P) {
  double lo = 0, hi = kTube.Ri * kTube.Ri;
  while (layered_pressure(hi) < P) hi *= 2;
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    (layered_pressure(mid) < P ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

// sigma_rr and sigma_tt at reference radius R, pressure P, parameter c.
struct Stress {
  double rr, tt;
};
Stress analytic_stress(double R, double P, double c) {
  const bool media = R < kRm;
  const double below = media ? inflation_pressure(neo_hookean_difference(kMuMedia), kTube.Ri, R, c)
                             : inflation_pressure(neo_hookean_difference(kMuMedia), kTube.Ri, kRm, c) +
                                   inflation_pressure(neo_hookean_difference(kMuAdventitia), kRm, R, c);
  const double r = std::sqrt(R * R + c), l = r / R;
  const double rr = -P + below;
  return {rr, rr + neo_hookean_difference(media ? kMuMedia : kMuAdventitia)(l)};
}

struct LayeredRun {
  double u_error = 0;  // largest |u_FE - u_an| / u_an of the inner radius over the steps
  std::string out, mesh;
};

LayeredRun inflate_layered(const TempDir& dir, const std::string& tag, double h) {
  LayeredRun run;
  run.mesh = dir / (tag + ".msh"), run.out = dir / tag;
  write_layered_quarter_tube(run.mesh, kTube, kRm, h);
  write_file(dir / (tag + ".yaml"), inflation_case(kLayeredLaw, kPressure, kSteps));
  const RunResult r = solve(dir / (tag + ".yaml"), run.mesh, run.out);
  EXPECT_EQ(r.code, 0) << r.output;
  if (r.code != 0) return run;
  const Inflation inf = inner_radius(run.out, run.mesh, "interface");
  for (size_t k = 1; k < inf.time.size(); ++k) {
    const double ra = std::sqrt(kTube.Ri * kTube.Ri + layered_c(kPressure * inf.time[k]));
    run.u_error = std::max(run.u_error, std::abs(inf.mean_radius[k] - ra) / (ra - kTube.Ri));
  }
  return run;
}

TEST(LayeredInflation, InnerRadiusAgainstTheLayerByLayerSolution) {
  TempDir dir("layered-inflation");
  const std::vector<double> h = {0.05, 0.035, 0.025};
  std::vector<double> err;
  LayeredRun finest;
  for (size_t l = 0; l < h.size(); ++l) {
    finest = inflate_layered(dir, "l" + std::to_string(l), h[l]);
    ASSERT_GT(finest.u_error, 0) << "no run at h = " << h[l];
    err.push_back(finest.u_error);
    std::printf("h = %.3f: largest error of u_r(R_i) over the steps %.3f%%\n", h[l], 100 * err.back());
  }
  const double order = std::log(err.front() / err.back()) / std::log(h.front() / h.back());
  std::printf("observed order h %.3f -> %.3f: %.2f\n", h.front(), h.back(), order);
  EXPECT_LE(err.back(), 0.01);
  EXPECT_GE(order, 1.5);

  // The finest level's cell stresses at the last step, hoop and radial, in
  // two bands one element from R_m on either side.
  const data::TetMesh mesh = io::read_msh(finest.mesh, {{"wall"}, {}});
  ASSERT_EQ(mesh.layer_names, (std::vector<std::string>{"media", "adventitia"}));
  const size_t last = io::read_xdmf_steps(finest.out + "/results.xdmf").size() - 1;
  std::vector<size_t> dims;
  const auto sigma = io::read_h5_dataset(finest.out + "/results.h5", "/cauchy_stress/" + std::to_string(last), &dims);
  ASSERT_EQ(dims[0], mesh.tets.size());
  const double c = layered_c(kPressure);
  double err2 = 0, norm2 = 0;
  double band_tt[2] = {0, 0}, band_rr[2] = {0, 0}, band_n[2] = {0, 0}, want_tt[2] = {0, 0}, want_rr[2] = {0, 0};
  for (size_t e = 0; e < mesh.tets.size(); ++e) {
    Eigen::Vector3d X = Eigen::Vector3d::Zero();
    for (int n : mesh.tets[e]) X += 0.25 * mesh.nodes[size_t(n)];
    const double R = std::hypot(X.x(), X.y());
    const Eigen::Vector3d er(X.x() / R, X.y() / R, 0), et(-er.y(), er.x(), 0);
    Eigen::Matrix3d s;
    for (int i = 0; i < 9; ++i) s(i / 3, i % 3) = sigma[9 * e + size_t(i)];
    const double rr = er.dot(s * er), tt = et.dot(s * et);
    // The cell's layer is the mesh's: its centroid on the right side of R_m.
    EXPECT_EQ(mesh.tet_layer[e], R < kRm ? 0 : 1) << "tet " << e << " at R = " << R;
    const Stress want = analytic_stress(R, kPressure, c);
    err2 += (rr - want.rr) * (rr - want.rr) + (tt - want.tt) * (tt - want.tt);
    norm2 += want.rr * want.rr + want.tt * want.tt;
    const int side = R < kRm ? 0 : 1;
    if (std::abs(R - kRm) < 0.02) {
      band_tt[side] += tt, band_rr[side] += rr, ++band_n[side];
      want_tt[side] += want.tt, want_rr[side] += want.rr;
    }
  }
  const double rel = std::sqrt(err2 / norm2);
  for (int k = 0; k < 2; ++k) band_tt[k] /= band_n[k], band_rr[k] /= band_n[k], want_tt[k] /= band_n[k], want_rr[k] /= band_n[k];
  const double rm = std::sqrt(kRm * kRm + c), l = rm / kRm;
  const double jump = (kMuMedia - kMuAdventitia) * (l * l - 1 / (l * l));
  std::printf("stresses: relative L2 error %.3f; within 0.02 cm of R_m: sigma_tt media %.0f (analytic %.0f), "
              "adventitia %.0f (%.0f), jump %.0f (at R_m: %.0f); sigma_rr %.0f / %.0f (%.0f / %.0f)\n",
              rel, band_tt[0], want_tt[0], band_tt[1], want_tt[1], band_tt[0] - band_tt[1], jump, band_rr[0],
              band_rr[1], want_rr[0], want_rr[1]);
  EXPECT_LT(rel, 0.05);
  // The hoop stress jumps at R_m as the solution does (the bands' mean
  // analytic values bracket R_m, so the jump they see is the analytic one
  // plus the field's slope across a band); the radial one is continuous.
  EXPECT_NEAR(band_tt[0] - band_tt[1], want_tt[0] - want_tt[1], 0.1 * jump);
  EXPECT_GT(band_tt[0] - band_tt[1], 0.5 * jump);
  // sigma_rr runs from -P to 0 across the wall: each band's within 2 % of P.
  EXPECT_NEAR(band_rr[0], want_rr[0], 0.02 * kPressure);
  EXPECT_NEAR(band_rr[1], want_rr[1], 0.02 * kPressure);
}

// A law per layer needs a mesh with those layers; a layered mesh with one
// law gives each layer that law.
TEST(LayeredInflation, TheLayersOfTheLawsAreTheMeshs) {
  TempDir dir("layered-mismatch");
  write_quarter_tube(dir / "one.msh", kTube, 0.06);
  write_file(dir / "case.yaml", inflation_case(kLayeredLaw, kPressure, 1));
  const RunResult one = solve(dir / "case.yaml", dir / "one.msh", dir / "out");
  EXPECT_EQ(one.code, 1) << one.output;
  EXPECT_NE(one.output.find("key material.wall"), std::string::npos) << one.output;
  EXPECT_NE(one.output.find("one layer"), std::string::npos) << one.output;
  EXPECT_FALSE(std::filesystem::exists(dir / "out"));
  write_layered_quarter_tube(dir / "two.msh", kTube, kRm, 0.06);
  write_file(dir / "swapped.yaml",
             inflation_case("{adventitia: {model: neo-hookean, mu: 2e5, incompressible: true},"
                            " media: {model: neo-hookean, mu: 1e6, incompressible: true}}",
                            kPressure, 1));
  const RunResult swapped = solve(dir / "swapped.yaml", dir / "two.msh", dir / "out");
  EXPECT_EQ(swapped.code, 1) << swapped.output;
  EXPECT_NE(swapped.output.find("in its order"), std::string::npos) << swapped.output;
  write_file(dir / "single.yaml", inflation_case("{model: neo-hookean, mu: 1e6, incompressible: true}", kPressure, 2));
  EXPECT_EQ(solve(dir / "single.yaml", dir / "two.msh", dir / "single").code, 0);
}

}  // namespace
}  // namespace tunica::testing
