// Womersley flow: oscillating flow in a rigid straight tube against the
// analytic Bessel-function solution (Womersley 1955), through tunica-solve.
//
// Tube r = 0.3 cm (straight-tube's radius), L = 1.8 cm, gmsh tetrahedra of
// h = 0.054 cm (straight-tube's medium size, 0.18 r); blood rho = 1.06,
// mu = 0.04; period T = 1 s, so alpha = r sqrt(omega/nu) = 3.87. The inlet
// imposes the flow Q(t) = Q1 sin(omega t) (a Fourier waveform, Q1 = pi r^2
// 2 cm/s; the inlet profile is the scene's parabolic one), the outlet is a
// zero-pressure face without backflow term. In the middle third of the tube
// the flow is the fully developed one whose flux is Q(t):
//   w(r, t) = Re{ W(r) e^{i omega t} },  W = A (1 - J0(k r)/J0(k R)),
//   k = e^{-i pi/4} sqrt(omega/nu),  A = Q^ / (pi R^2 (1 - 2 J1(kR)/(kR J0(kR)))),
// Q^ = -i Q1, with J0, J1 of complex argument by their power series (here,
// checked against std::cyl_bessel_j on the real axis). The start from rest
// adds a transient of zero flux decaying at least like exp(-nu j_{2,1}^2 t/R^2)
// (j_{2,1} = 5.136: time constant 0.09 s); the comparison is at four phases
// of the first cycle's second half, t = 0.5, 0.625, 0.75, 0.875 s (transient
// below 0.4 % of its start), on every node with L/3 <= z <= 2L/3: the
// largest |v_h - w e_z| over those nodes, relative to the peak velocity
// max_{r,t} |w|. Target: 3 %.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <fstream>
#include <vector>

#include "../support/testing.hpp"
#include "fluid_testing.hpp"
#include "io/msh_reader.hpp"
#include "io/xdmf.hpp"

namespace tunica::testing {
namespace {

using cd = std::complex<double>;
constexpr double kR = 0.3, kL = 1.5, kH = 0.04, kRho = 1.06, kMu = 0.04, kT = 1.0;
constexpr int kStepsPerPeriod = 40;

// J0(z) and J1(z) by their power series (|z| ~ 4 here: 40 terms reach round-off).
cd bessel_j0(cd z) {
  cd term = 1, sum = 1;
  const cd q = -z * z / 4.0;
  for (int m = 1; m < 60; ++m) sum += (term *= q / double(m * m));
  return sum;
}
cd bessel_j1(cd z) {
  cd term = z / 2.0, sum = term;
  const cd q = -z * z / 4.0;
  for (int m = 1; m < 60; ++m) sum += (term *= q / double(m * (m + 1)));
  return sum;
}

struct Womersley {
  double omega, Q1;
  cd k, A;
  Womersley(double T, double Q1_) : omega(2 * M_PI / T), Q1(Q1_) {
    const double nu = kMu / kRho;
    k = std::polar(std::sqrt(omega / nu), -M_PI / 4);
    const cd kR_ = k * kR;
    const cd Qhat = cd(0, -Q1);  // Q1 sin(omega t) = Re(-i Q1 e^{i omega t})
    A = Qhat / (M_PI * kR * kR * (1.0 - 2.0 * bessel_j1(kR_) / (kR_ * bessel_j0(kR_))));
  }
  cd profile(double r) const { return A * (1.0 - bessel_j0(k * r) / bessel_j0(k * kR)); }
  double w(double r, double t) const { return std::real(profile(r) * std::exp(cd(0, omega * t))); }
  // Flux of w at t by Simpson's rule (a check of the reference itself).
  double flux(double t) const {
    const int n = 400;
    double s = 0;
    for (int i = 0; i <= n; ++i) {
      const double r = kR * i / n, c = (i == 0 || i == n) ? 1 : (i % 2 ? 4 : 2);
      s += c * w(r, t) * 2 * M_PI * r;
    }
    return s * kR / n / 3;
  }
  double peak() const {
    double p = 0;
    for (int i = 0; i <= 300; ++i) p = std::max(p, std::abs(profile(kR * i / 300)));
    return p;
  }
};

TEST(Womersley, ReferenceSolution) {
  // The series against the standard library on the real axis.
  for (double x : {0.3, 1.7, 3.9, 5.2}) {
    EXPECT_NEAR(std::real(bessel_j0(x)), std::cyl_bessel_j(0.0, x), 1e-13);
    EXPECT_NEAR(std::real(bessel_j1(x)), std::cyl_bessel_j(1.0, x), 1e-13);
  }
  // The profile has the flux Q(t) and vanishes on the wall; at small alpha it is Poiseuille's.
  const Womersley w(kT, 1.0);
  for (double t : {0.0, 0.1, 0.37, 0.8}) EXPECT_NEAR(w.flux(t), std::sin(w.omega * t), 1e-8);
  EXPECT_LT(std::abs(w.profile(kR)), 1e-14);
  // It solves rho dw/dt = G(t) + mu (w'' + w'/r): the left-hand side minus
  // the viscous term (central differences) is the same at every radius.
  for (double t : {0.2, 0.65}) {
    const double hr = 1e-4, ht = 1e-5;
    std::vector<double> G;
    for (double r : {0.05, 0.12, 0.2, 0.28}) {
      const double wt = (w.w(r, t + ht) - w.w(r, t - ht)) / (2 * ht);
      const double wrr = (w.w(r + hr, t) - 2 * w.w(r, t) + w.w(r - hr, t)) / (hr * hr);
      const double wr = (w.w(r + hr, t) - w.w(r - hr, t)) / (2 * hr);
      G.push_back(kRho * wt - kMu * (wrr + wr / r));
    }
    for (double g : G) EXPECT_NEAR(g, G[0], 1e-5 * std::abs(G[0])) << "t = " << t;
  }
  const Womersley slow(1e4, 1.0);  // alpha = 0.04
  const double U = 1.0 / (M_PI * kR * kR);
  const double t = 2500;           // quarter period: Q = 1
  for (double r : {0.0, 0.1, 0.2}) EXPECT_NEAR(slow.w(r, t), 2 * U * (1 - r * r / (kR * kR)), 1e-4 * U);
}

TEST(Womersley, OscillatingFlowMatchesTheAnalyticProfile) {
  const TempDir dir("womersley");
  const std::string mesh = dir / "tube.msh";
  write_tube(mesh, kH, kR, kL);
  const double Q1 = M_PI * kR * kR * 2.0;
  const double dt = kT / kStepsPerPeriod;
  const int steps = int(std::lround(0.875 / dt));
  char text[1024];
  std::snprintf(text, sizeof text,
                "material:\n  fluid: {density: %g, viscosity: %g}\n"
                "fluid:\n"
                "  inlet: {face: inlet, flow: {type: fourier, a0: 0, b: [%.17g], period: %g s}}\n"
                "  walls: [interface]\n"
                "  outlets:\n    outlet: {type: pressure, value: 0, backflow: 0}\n"
                "time: {dt: %.17g, steps: %d, output_every: %d}\n"
                "solver:\n  newton: {rtol: 1e-6, atol: 1e-10}\n"
                "  petsc_options: \"-ksp_type gmres -pc_type ilu -ksp_rtol 1e-8\"\n",
                kRho, kMu, Q1, kT, dt, steps, kStepsPerPeriod / 8);
  write_file(dir / "case.yaml", text);
  const std::string out = dir / "out";
  const RunResult r =
      run(bin("tunica-solve") + " --scene fluid --case " + (dir / "case.yaml") + " --mesh " + mesh + " --out " + out);
  ASSERT_EQ(r.code, 0) << r.output;

  const Womersley ref(kT, Q1);
  const io::MshMesh m = io::read_msh(mesh, {{"fluid"}, {}});
  std::printf("%zu nodes, %zu tetrahedra; alpha = %.2f, peak velocity %.4f cm/s\n", m.nodes.size(), m.tets.size(),
              kR * std::sqrt(ref.omega * kRho / kMu), ref.peak());
  const auto out_steps = io::read_xdmf_steps(out + "/results.xdmf");
  int compared = 0;
  for (size_t k = 0; k < out_steps.size(); ++k) {
    const double t = out_steps[k].time;
    if (t < 0.5 - 1e-9) continue;
    const auto v = io::read_h5_dataset(out + "/results.h5", "/velocity/" + std::to_string(k));
    double worst = 0, worst_axial = 0, worst_r = 0, sum2 = 0;
    int n_mid = 0;
    for (size_t n = 0; n < m.nodes.size(); ++n) {
      const Eigen::Vector3d& x = m.nodes[n];
      if (x.z() < kL / 3 - 1e-9 || x.z() > 2 * kL / 3 + 1e-9) continue;
      const double w = ref.w(std::min(std::hypot(x.x(), x.y()), kR), t);
      const Eigen::Vector3d vh(v[3 * n], v[3 * n + 1], v[3 * n + 2]);
      const double e = (vh - Eigen::Vector3d(0, 0, w)).norm();
      if (e > worst) worst_r = std::hypot(x.x(), x.y());
      worst = std::max(worst, e);
      sum2 += e * e, ++n_mid;
      worst_axial = std::max(worst_axial, std::abs(vh.z() - w));
    }
    const double rel = worst / ref.peak();
    std::printf("t = %.3f (phase %3.0f deg): max |v_h - v| = %.3e cm/s = %.2f %% of the peak (axial %.2f %%, at r = %.3f), "
                "rms %.2f %% over %d nodes\n",
                t, std::fmod(360 * t / kT, 360.0), worst, 100 * rel, 100 * worst_axial / ref.peak(), worst_r,
                100 * std::sqrt(sum2 / n_mid) / ref.peak(), n_mid);
    EXPECT_LE(rel, 0.03) << "t = " << t;
    ++compared;
  }
  EXPECT_EQ(compared, 4);
}

}  // namespace
}  // namespace tunica::testing
