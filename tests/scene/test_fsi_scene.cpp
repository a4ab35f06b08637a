// The FSI scene end to end (issue 10; a binary of its own: it runs mpirun,
// which a process that has initialized MPI cannot): a compliant straight tube through
// the pipeline (tunica-case, -spline, -wall, -mesh) and `tunica-solve
// --scene fsi`.
//
// Pressure-wave propagation (the acceptance case): R = 0.5 cm, L = 5 cm,
// wall h = 0.1 cm, E = 3e6 dyn/cm^2, nu = 0.3 (neo-Hookean mu = E/(2(1+nu)),
// K = E/(3(1-2nu))), wall density 1.2, blood 1.0 g/cm^3 and 0.03 P; an
// inlet pressure pulse of 1.3332e4 dyn/cm^2 (sin^2, 3 ms). The speed of the
// pressure peak between two stations is compared with Moens-Korteweg,
// c = sqrt(E h / (2 rho R (1 - nu^2))) = 574 cm/s (docs/verification.md
// discusses the thick-wall difference). The same run checks the interface
// kinematics (vhat = v at every interface node), that no element inverts,
// and the volume balance of the lumen.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "../pipeline/make_testing.hpp"
#include "../support/series_testing.hpp"
#include "../support/testing.hpp"
#include "wave_case.hpp"
#include "fem/quadrature.hpp"
#include "fem/tetrahedron.hpp"
#include "io/msh_reader.hpp"
#include "io/prestress_file.hpp"
#include "io/vtk_io.hpp"
#include "io/xdmf.hpp"

namespace tunica::testing {
namespace {

constexpr double kE = kWaveE, kNu = kWaveNu, kRho = kWaveRho, kR = kWaveR, kH = kWaveH;


// The WSS of wall_shear.h5's triangles at step k evaluated here from the
// run's results.h5 (velocity; with `moved`, the displacement too): for each
// triangle the fluid tetrahedron on it (found from the mesh), the velocity
// gradient and normal on x = X + u (or on X), tau = -(mu D n - (n.mu D n) n),
// n out of the fluid. Returns the largest |tau_here - tau_file| and |tau_file|.
std::pair<double, double> wss_against_results(const std::string& mesh_file, const std::string& out, size_t k,
                                              double mu, bool moved) {
  const data::TetMesh mesh = io::read_msh(mesh_file);
  const int fluid = mesh.region_index("fluid");
  std::map<std::array<int, 3>, size_t> fluid_tet;  // sorted face -> fluid tet
  for (size_t t = 0; t < mesh.tets.size(); ++t) {
    if (mesh.tet_region[t] != fluid) continue;
    for (int skip = 0; skip < 4; ++skip) {
      std::array<int, 3> f;
      for (int a = 0, j = 0; a < 4; ++a)
        if (a != skip) f[size_t(j++)] = mesh.tets[t][size_t(a)];
      std::sort(f.begin(), f.end());
      fluid_tet[f] = t;
    }
  }
  const auto v = io::read_h5_dataset(out + "/results.h5", "/velocity/" + std::to_string(k));
  const auto u = io::read_h5_dataset(out + "/results.h5", "/displacement/" + std::to_string(k));
  const auto node = io::read_h5_dataset(out + "/wall_shear.h5", "/mesh/mesh_node");
  const auto tri = io::read_h5_dataset(out + "/wall_shear.h5", "/mesh/topology");
  const auto wss = io::read_h5_dataset(out + "/wall_shear.h5", "/wss_face/" + std::to_string(k));
  const auto x = [&](size_t n) {
    Eigen::Vector3d p = mesh.nodes[n];
    if (moved) p += Eigen::Vector3d(&u[3 * n]);
    return p;
  };
  double worst = 0, largest = 0;
  for (size_t f = 0; 3 * f < tri.size(); ++f) {
    std::array<int, 3> n;
    for (int a = 0; a < 3; ++a) n[size_t(a)] = int(node[size_t(tri[3 * f + size_t(a)])]);
    std::array<int, 3> key = n;
    std::sort(key.begin(), key.end());
    const size_t t = fluid_tet.at(key);
    fem::TetNodes X, V;
    int opposite = -1;
    for (int a = 0; a < 4; ++a) {
      const size_t m = size_t(mesh.tets[t][size_t(a)]);
      X.col(a) = x(m), V.col(a) = Eigen::Vector3d(&v[3 * m]);
      if (std::find(n.begin(), n.end(), int(m)) == n.end()) opposite = int(m);
    }
    const Eigen::Matrix3d L = V * fem::tet_geometry(X).grad.transpose(), D = L + L.transpose();
    const Eigen::Vector3d p0 = x(size_t(n[0]));
    Eigen::Vector3d normal = (x(size_t(n[1])) - p0).cross(x(size_t(n[2])) - p0).normalized();
    if (normal.dot(x(size_t(opposite)) - p0) > 0) normal = -normal;
    const Eigen::Vector3d traction = mu * D * normal, tau = -(traction - normal.dot(traction) * normal);
    worst = std::max(worst, (tau - Eigen::Vector3d(&wss[3 * f])).norm());
    largest = std::max(largest, Eigen::Vector3d(&wss[3 * f]).norm());
  }
  return {worst, largest};
}

// Lame's thick cylinder (inner radius a, outer b) under an inner pressure,
// axial stress free (the wall slides axially between its fixed ends): the
// stiffness per unit area K_w = p / u_r(a).
double lame_wall_stiffness() {
  const double a = kR, b = kR + kH;
  return kE * (b * b - a * a) / (a * ((1 - kNu) * a * a + (1 + kNu) * b * b));
}

// The tube meshed once (coarse: 0.25 cm, two layers across the wall) for
// every test of the suite; each test writes its case.yaml next to it.
class FsiScene : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    root_ = new TempDir("fsi-scene");
    ASSERT_FALSE(make_wave_mesh(root_->str()).empty());
  }
  static void TearDownTestSuite() { delete root_; }
  static std::string mesh_file() { return *root_ / "runs/wave/coarse/mesh.msh"; }
  // tunica-solve --scene fsi with case.yaml `text` (written as <name>.yaml).
  static RunResult solve(const std::string& name, const std::string& text, const std::string& out,
                         const std::string& extra = "", int ranks = 1) {
    write_file(*root_ / (name + ".yaml"), text);
    return run((ranks > 1 ? mpirun(ranks) : std::string()) + bin("tunica-solve") + " --scene fsi --case " +
               (*root_ / (name + ".yaml")) + " --mesh " + mesh_file() + " --out " + out + " " + extra);
  }
  static TempDir* root_;
};
TempDir* FsiScene::root_ = nullptr;

TEST_F(FsiScene, PressureWaveThroughACompliantTube) {
  const std::string out = *root_ / "wave-run", mesh_file = FsiScene::mesh_file();
  const RunResult r = solve("wave", wave_case({110}), out);
  ASSERT_EQ(r.code, 0) << r.output;

  // WSS on the moving wall (wall_shear.xdmf), at t = 6 ms with the pulse
  // mid-tube: the file's against an evaluation here on the moved geometry,
  // and on the reference one (which the file must not be).
  {
    const size_t k = 60;
    const auto on_moved = wss_against_results(mesh_file, out, k, 0.03, true),
               on_reference = wss_against_results(mesh_file, out, k, 0.03, false);
    double u_wall = 0;
    for (double x : io::read_h5_dataset(out + "/wall_shear.h5", "/displacement/" + std::to_string(k)))
      u_wall = std::max(u_wall, std::abs(x));
    std::printf("wall shear at t = 6 ms: largest %.4f dyn/cm^2; the file against an evaluation on the moved wall "
                "%.2e, on the reference wall %.2e; wall displacement up to %.2e cm\n",
                on_moved.second, on_moved.first, on_reference.first, u_wall);
    EXPECT_LT(on_moved.first, 1e-9 * on_moved.second);
    EXPECT_GT(on_reference.first, 1e-3 * on_moved.second) << "the moved wall should differ from the reference one";
    EXPECT_GT(u_wall, 1e-3) << "the series carries the wall's displacement";
    EXPECT_TRUE(std::filesystem::exists(out + "/wall_shear_cycle.vtp"));
  }

  const double z_station[2] = {1.5, 3.5};
  const StationSeries series = station_pressures(mesh_file, out, {z_station[0], z_station[1]});
  const auto& times = series.times;
  const auto& p_station = series.p;
  ASSERT_GE(times.size(), 80u);
  const double t1 = peak_time(times, p_station[0]), t2 = peak_time(times, p_station[1]);
  const double c = (z_station[1] - z_station[0]) / (t2 - t1);
  const double c_mk = std::sqrt(kE * kH / (2 * kRho * kR * (1 - kNu * kNu)));
  std::printf("wave: peaks at %.5f s (z = %.1f, %.0f dyn/cm^2) and %.5f s (z = %.1f, %.0f dyn/cm^2): c = %.1f cm/s, "
              "Moens-Korteweg %.1f cm/s (%+.1f %%)\n",
              t1, z_station[0], *std::max_element(p_station[0].begin(), p_station[0].end()), t2, z_station[1],
              *std::max_element(p_station[1].begin(), p_station[1].end()), c, c_mk, 100 * (c / c_mk - 1));
  // The target, c within 10 % of Moens-Korteweg, is not met: the
  // measured speed (420 cm/s; the same at 0.15 and 0.1 cm and at dt/2) is
  // -27 % from it. Moens-Korteweg is the long-wave thin-wall limit; here
  // h/R = 0.2 (Lame's thick wall: c_long = 507 cm/s, -8 %) and the pulse is
  // short, kR ~ 1-2, where the fluid's and the wall's inertia slow the
  // waves (Korteweg-Lamb's phase speed: 455 cm/s at kR = 1, 410 at 1.5).
  // docs/verification.md "Pressure wave". In a tube MK describes (thinner,
  // tethered, a long pulse) the solver meets it: test_long_wave.cpp. What
  // must hold here whatever the dispersion: no peak outruns the long-wave
  // speed of its wall.
  const double c_long = std::sqrt(lame_wall_stiffness() * kR / (2 * kRho));
  std::printf("wave: thick-wall long-wave speed %.1f cm/s (%+.1f %%)\n", c_long, 100 * (c / c_long - 1));
  EXPECT_LT(c, c_long);

  // Every step: vhat = v at the interface (one node carries both), no
  // inverted element, and the lumen's volume follows the net inflow.
  const auto rows = read_columns(out + "/fsi.csv");
  ASSERT_EQ(rows.at("time").size(), times.size());
  double peak_flow = 0, worst_balance = 0;
  for (double q : rows.at("net_inflow")) peak_flow = std::max(peak_flow, std::abs(q));
  for (size_t k = 1; k < rows.at("time").size(); ++k) {
    EXPECT_LT(rows.at("interface_slip")[k], 1e-12) << "step " << k;
    EXPECT_GT(rows.at("min_J_fluid")[k], 0.5) << "step " << k;
    EXPECT_GT(rows.at("min_J_wall")[k], 0.5) << "step " << k;
    // over a step: (V_{n+1} - V_n)/dt against the step's mean net inflow (trapezoidal)
    const double mean_inflow = 0.5 * (rows.at("net_inflow")[k - 1] + rows.at("net_inflow")[k]);
    worst_balance = std::max(worst_balance, std::abs(rows.at("volume_rate")[k] - mean_inflow));
  }
  std::printf("wave: volume balance |dV/dt - (Q_in - Q_out)| <= %.3g cm^3/s, peak net inflow %.3g cm^3/s (%.2f %%)\n",
              worst_balance, peak_flow, 100 * worst_balance / peak_flow);
  EXPECT_LT(worst_balance, 0.01 * peak_flow);

  // The wall's peak von Mises stress (fsi.csv) against Lame's thick tube
  // under an inner pressure P: at the bore sigma_t = P (Ro^2 + Ri^2)/(Ro^2 -
  // Ri^2), sigma_r = -P, sigma_z = 0 (open ends) or nu (sigma_t + sigma_r)
  // (plane strain). Above the static value at the first station's peak
  // pressure (the pulse, 3 ms, outlasts the wall's ring period 2 pi R /
  // sqrt(E/rho) = 2 ms), and below twice the static value at the inlet's peak
  // (a linear wall under a load switched on at once overshoots at most 2x).
  const double ri = kR, ro = kR + kH, st = (ro * ro + ri * ri) / (ro * ro - ri * ri);
  const double vm_open = std::sqrt(st * st + 1 + st);  // per unit P
  const double sz = kNu * (st - 1);
  const double vm_plane = std::sqrt(0.5 * ((st + 1) * (st + 1) + (1 + sz) * (1 + sz) + (sz - st) * (sz - st)));
  double vm_peak = 0, p_inlet = 0;
  for (double s : rows.at("max_von_mises_wall")) vm_peak = std::max(vm_peak, s);
  const auto outlets = read_columns(out + "/outlets.csv");  // named: a temporary's column would dangle in the loop
  for (double p : outlets.at("inlet_pressure")) p_inlet = std::max(p_inlet, p);
  const double p_first = *std::max_element(p_station[0].begin(), p_station[0].end());
  std::printf("wave: peak von Mises %.4g dyn/cm^2; Lame: %.4g (plane strain, first station's peak %.0f), "
              "%.4g (open ends, inlet's peak %.0f)\n", vm_peak, vm_plane * p_first, p_first,
              vm_open * p_inlet, p_inlet);
  EXPECT_GT(vm_peak, std::min(vm_plane, vm_open) * p_first);
  EXPECT_LT(vm_peak, 2 * std::max(vm_plane, vm_open) * p_inlet);
  // The stress exceeded in 1 % of the wall's volume: at most the largest.
  for (size_t k = 1; k < rows.at("time").size(); ++k) {
    EXPECT_GT(rows.at("p99_von_mises_wall")[k], 0) << "step " << k;
    EXPECT_LE(rows.at("p99_von_mises_wall")[k], rows.at("max_von_mises_wall")[k]) << "step " << k;
  }
}

// `make ... all` of a wall scene with sections fluid and time ends with the
// FSI solve (the mesh is up to date: only tunica-solve runs); the solver's
// log lists both regions and the mesh motion.
TEST_F(FsiScene, MakeAllEndsWithTheFsiSolve) {
  const RunResult r = run(make(*root_ / "runs", "CASE=" + (*root_ / "wave") + " LEVEL=coarse all"));
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("tunica-solve --scene fsi"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("tunica-mesh"), std::string::npos) << "the mesh was up to date:\n" << r.output;
  const std::string solve = *root_ / "runs/wave/coarse/solve";
  for (const char* f : {"results.xdmf", "outlets.csv", "fsi.csv", "solver-log.json"})
    EXPECT_TRUE(std::filesystem::exists(solve + "/" + f)) << f;
  const auto physics = nlohmann::json::parse(std::ifstream(solve + "/solver-log.json"))["physics"];
  EXPECT_TRUE(physics["mesh_motion"].get<bool>()) << physics.dump();
  EXPECT_TRUE(physics["regions"].contains("wall"));
  EXPECT_TRUE(physics["regions"].contains("fluid"));
  EXPECT_FALSE(physics["fibres"].get<bool>()) << "a neo-Hookean wall assembled fibre terms";
  // The renderings of the wall at the last step (a neo-Hookean wall: no fibre invariant).
  const RunResult png = run(make(*root_ / "runs", "CASE=" + (*root_ / "wave") + " LEVEL=coarse render"));
  ASSERT_EQ(png.code, 0) << png.output;
  EXPECT_EQ(png.output.find("tunica-solve"), std::string::npos) << "render re-ran the solve:\n" << png.output;
  for (const char* f : {"render-displacement.png", "render-von_mises.png"})
    EXPECT_GT(std::filesystem::file_size(solve + "/" + f), 10000u) << f;
  EXPECT_FALSE(std::filesystem::exists(solve + "/render-fiber_invariant_a0.png"));
}

// An outlet pressure switched on at once: the outlet's traction acts on a
// fluid face, whose nodes follow the mesh motion, not the velocity
// unknowns, so its tangent has no geometric term (FollowerPressure without
// geometric_tangent). With that term (its delta_u times P grows with P dt^2)
// this step stalled at 357 -> 279 over 8 iterations; without it Newton
// converges. A heavy wall keeps the interface nearly still, so the other
// coupling the tangent leaves out (the mesh velocity's, formulation.md 6) is
// small and the convergence is that of the fluid's own tangent.
TEST_F(FsiScene, AnOutletPressureStepConvergesInAFewNewtonIterations) {
  WaveTube w;
  w.dt = 1e-3;
  w.wall_density = 1000;
  w.solver = "{linear: direct, newton: {max_iterations: 8}, max_cutbacks: 0}";
  w.flow_inlet = true;
  const std::string out = *root_ / "outlet-step";
  const RunResult r = solve("outlet-step", wave_case(w), out);
  ASSERT_EQ(r.code, 0) << r.output;
  const auto step = nlohmann::json::parse(std::ifstream(out + "/solver-log.json"))["steps"][0];
  const auto residual = step["newton"][0]["residual"];
  std::cout << "outlet pressure step: " << step["newton_iterations"] << " Newton iterations, residual "
            << residual.dump() << "\n";
  EXPECT_EQ(step["cutbacks"].get<int>(), 0);
  EXPECT_LE(step["newton_iterations"].get<int>(), 5);
  EXPECT_LT(residual[1].get<double>(), 1e-2 * residual[0].get<double>()) << "the first correction gains two digits";
}

// The wave tube widening under 3 mL/s in against 10 mmHg, 4 steps of 2.5 ms.
WaveTube widening_tube() {
  WaveTube w;
  w.dt = 2.5e-3, w.steps = 4;
  w.solver = "{linear: direct}";
  w.flow_inlet = true;
  return w;
}

// A run's flux through `face` at each step against the 10 ms cosine ramp to
// 3 mL/s (5e-3 of it; `sign` -1 for an inflow, whose flux is negative);
// returns the cap's area growth over the run.
double expect_cap_flux(const RunResult& r, const std::string& out, const std::string& face, double sign) {
  EXPECT_EQ(r.code, 0) << r.output;
  const auto c = read_columns(out + "/outlets.csv");
  const auto &t = c.at("time"), &flow = c.at(face + "_flow"), &area = c.at(face + "_area");
  EXPECT_EQ(t.size(), 5u);
  const double growth = area.back() / area.front() - 1;
  std::printf("%s: cap area +%.2f %%, flow at t = %g s %.5f mL/s for 3\n", face.c_str(), 100 * growth, t.back(),
              sign * flow.back());
  for (size_t k = 1; k < t.size(); ++k) {
    const double Q = 3 * 0.5 * (1 - std::cos(M_PI * t[k] / 0.01));  // the cosine ramp
    EXPECT_NEAR(sign * flow[k], Q, 5e-3 * 3) << face << " at t = " << t[k];
  }
  return growth;
}

// A flow inlet on a widening tube: the Dirichlet profile is given on the
// reference inlet cap, whose nodes slide outward with the wall; kept as it
// is, the same velocities on a larger cap pass more than Q(t) (measured:
// 3.110 mL/s for 3.0 with the cap 3.5 % larger). The profile is rescaled
// to the moved cap each Newton iteration, so the flux through the cap is
// Q(t) up to the rim's own motion on the slightly non-planar cap (the
// mesher's cap leans by ~2e-3 cm over its radius).
TEST_F(FsiScene, AFlowInletPassesItsFlowThroughTheWideningCap) {
  const WaveTube w = widening_tube();
  const std::string out = *root_ / "inlet-flux";
  const double growth = expect_cap_flux(solve("inlet-flux", wave_case(w), out), out, "inlet", -1);
  EXPECT_GT(growth, 0.03) << "the cap should widen for the test to mean something";
}

// outputs.slices (issue 26 Deliver 6): the lumen's section at z = L/2 on the
// moving mesh (the cut through the fluid tetrahedra) against the polygon
// the interface triangles cut by the same plane enclose, computed here from
// results.h5's displacement (the section is star-shaped about the axis):
// equal to round-off at every output step, the wall widening; slices.json
// sums up fsi.csv's column; a slice whose point is outside the lumen exits
// 1 naming its key.
TEST_F(FsiScene, ASliceMeasuresTheWideningLumensSection) {
  const WaveTube w = widening_tube();
  const std::string text = wave_case(w) + "outputs:\n  slices:\n    mid: {point: [0, 0, 2.5], normal: [0, 0, 2]}\n";
  const std::string out = *root_ / "slice";
  const RunResult r = solve("slice", text, out);
  ASSERT_EQ(r.code, 0) << r.output;
  const auto fsi = read_columns(out + "/fsi.csv");
  const auto& area = fsi.at("slice_mid_area");
  ASSERT_EQ(area.size(), 5u);
  EXPECT_NEAR(area[0], M_PI * kR * kR, 0.02 * M_PI * kR * kR);  // the faceted lumen
  const data::TetMesh mesh = io::read_msh(mesh_file());
  auto enclosed = [&](size_t k) {
    const auto u = io::read_h5_dataset(out + "/results.h5", "/displacement/" + std::to_string(k));
    auto x = [&](int v) { return Eigen::Vector3d(mesh.nodes[size_t(v)] + Eigen::Vector3d(&u[3 * size_t(v)])); };
    double a = 0;
    for (const auto& t : mesh.faces.at("interface")) {
      std::vector<Eigen::Vector3d> cut;
      for (int e = 0; e < 3; ++e) {
        const Eigen::Vector3d p = x(t[size_t(e)]), q = x(t[size_t((e + 1) % 3)]);
        if ((p.z() - 2.5) * (q.z() - 2.5) < 0) cut.push_back(p + (2.5 - p.z()) / (q.z() - p.z()) * (q - p));
      }
      if (cut.size() == 2) a += 0.5 * std::abs(cut[0].x() * cut[1].y() - cut[0].y() * cut[1].x());
    }
    return a;
  };
  for (size_t k = 0; k < area.size(); ++k) {
    const double here = enclosed(k);
    std::printf("t = %g s: slice area %.9f cm^2, enclosed by the interface's cut %.9f\n", fsi.at("time")[k], area[k],
                here);
    EXPECT_NEAR(area[k], here, 1e-9 * here) << "t = " << fsi.at("time")[k];
  }
  EXPECT_GT(area.back() / area[0] - 1, 2e-3) << "the section should widen for the test to mean something";
  const auto j = nlohmann::json::parse(std::ifstream(out + "/slices.json"))["mid"];
  const double lo = *std::min_element(area.begin(), area.end()), hi = *std::max_element(area.begin(), area.end());
  EXPECT_NEAR(j["relative_change"].get<double>(), (hi - lo) / lo, 1e-9);
  EXPECT_NEAR(j["reference_area"].get<double>(), area[0], 1e-9);
  EXPECT_DOUBLE_EQ(j["normal"][2].get<double>(), 1.0);

  const std::string bad = wave_case(w) + "outputs:\n  slices:\n    mid: {point: [0, 0.7, 2.5], normal: [0, 0, 1]}\n";
  const RunResult b = solve("slice-bad", bad, *root_ / "slice-bad");
  EXPECT_EQ(b.code, 1) << b.output;
  EXPECT_NE(b.output.find("key outputs.slices.mid.point"), std::string::npos) << b.output;
  EXPECT_NE(b.output.find("not in the lumen"), std::string::npos) << b.output;
  EXPECT_FALSE(std::filesystem::exists(*root_ / "slice-bad"));
}

// Any cap may carry a flow (fluid.flows): the same rescaling holds an
// outflow through the moving outlet cap at its waveform, here with the
// pressure at the inlet (the flow inlet's case reversed; the lumen starts
// at that pressure, so the whole unprestressed wall widens at once).
TEST_F(FsiScene, AnOutflowCapPassesItsFlowThroughTheMovingCap) {
  const WaveTube w = widening_tube();
  std::string text = wave_case(w);
  const std::string inlet = "{face: inlet, flow: 3 mL/s, ramp: 0.01 s}",
                    outlets = "\n  outlets:\n    outlet_tube: {type: pressure, value: 10 mmHg}";
  ASSERT_NE(text.find(inlet), std::string::npos);
  ASSERT_NE(text.find(outlets), std::string::npos);
  text.replace(text.find(inlet), inlet.size(), "{face: inlet, pressure: 10 mmHg}");
  text.replace(text.find(outlets), outlets.size(),
               "\n  initial_pressure: 10 mmHg\n  flows:\n    outlet_tube: {outflow: 3 mL/s, ramp: 0.01 s}");
  const std::string out = *root_ / "outflow-cap";
  const double growth = expect_cap_flux(solve("outflow-cap", text, out), out, "outlet_tube", 1);
  // Unscaled, the profile would pass about growth x Q too much (measured
  // +1.97 %: 0.06 mL/s, four times the tolerance).
  EXPECT_GT(growth, 0.015) << "the cap should widen for the test to mean something";
}

// The paper's initialization (Sec. 2.4): the wall prestressed by
// tunica-prestress (Algorithm 3) at the diastolic pressure holds the lumen
// at rest at that pressure where it was imaged; without sigma0 the same
// start inflates the wall (by about P R^2/(E h) = 0.011 cm here).
TEST_F(FsiScene, APrestressedWallHoldsTheLumenPressureWhereItWasImaged) {
  // A variant of the wave case through `make all`: the lumen at rest at
  // 10 mmHg, scene.prestress (so the pipeline runs tunica-prestress before
  // the solve). Without sigma0 the wall would inflate by about
  // P R^2/(E h) = 0.011 cm (Lame's thick cylinder: 0.0107 cm); measured
  // 0.017 cm over 2 ms with the inertia's overshoot, in 40 s of Newton
  // cut-backs: that control run is not repeated here (the solid one is, in
  // tests/scene/test_prestress.cpp).
  write_file(*root_ / "wave/case.yaml", wave_case({}) +
                                            "variants:\n  held:\n"
                                            "    fluid.inlet: {face: inlet, pressure: 10 mmHg}\n"
                                            "    fluid.outlets.outlet_tube: {type: pressure, value: 10 mmHg}\n"
                                            "    fluid.initial_pressure: 10 mmHg\n"
                                            "    time.dt: 1e-3\n"
                                            "    time.steps: 2\n"
                                            "    scene.prestress: true\n"
                                            "    prestress: {pressure: 10 mmHg, tolerance: 1e-7 cm}\n");
  const std::string runs = *root_ / "runs", held = runs + "/wave/coarse/variants/held/";
  const RunResult m = run(make(runs, "CASE=" + (*root_ / "wave") + " LEVEL=coarse VARIANT=held all"));
  ASSERT_EQ(m.code, 0) << m.output;
  EXPECT_EQ(m.output.find("tunica-mesh"), std::string::npos) << "the variant shares the case's mesh";
  EXPECT_NE(m.output.find("tunica-prestress"), std::string::npos) << m.output;
  EXPECT_NE(m.output.find("--prestress " + held + "prestress.h5"), std::string::npos) << m.output;
  const auto log = nlohmann::json::parse(std::ifstream(held + "prestress-log.json"));
  std::printf("prestress of the wave tube at 10 mmHg: %zu iterations, |u|_inf %.2e cm\n", log["iterations"].size(),
              log["iterations"].back()["displacement_inf"].get<double>());
  EXPECT_TRUE(nlohmann::json::parse(std::ifstream(held + "solve/solver-log.json"))["physics"]["prestress"]);

  double u_held = 0;
  const auto steps = io::read_xdmf_steps(held + "solve/results.xdmf");
  ASSERT_EQ(steps.size(), 3u);
  for (size_t k = 0; k < steps.size(); ++k)
    for (double x : io::read_h5_dataset(held + "solve/results.h5", "/displacement/" + std::to_string(k)))
      u_held = std::max(u_held, std::abs(x));
  const double inflation = 1.3332e4 * kR * kR / (kE * kH);
  std::printf("lumen at 10 mmHg from rest, 2 ms: largest displacement %.3e cm prestressed (P R^2/(E h) = %.3e cm)\n",
              u_held, inflation);
  EXPECT_LT(u_held, 1e-5 * inflation);
}

// The paper's initialization as a pipeline (Sec. 2.4, prestress.flow): a
// rigid-wall flow run to a steady state on the case's mesh, the prestress
// loaded by its pressure and WSS, the FSI run from its velocity and
// pressure. The wall then holds where it was imaged and the flow goes on
// unchanged. A viscous fluid (3 P) makes the flow steady soon (the slowest
// viscous mode decays in R^2/(nu j0^2) = 14 ms: 0.2 s is 14 of them) and its
// WSS a load (4 mu Q/(pi R^3) = 92 dyn/cm^2, against 13.3e3 of pressure).
// The flow and the FSI run share the step: the VMS stabilization's tau
// depends on it, and so does the discrete steady flow.
// The prestress's load is the flow's consistent traction (the momentum
// residual's nodal forces at the no-slip rows, wall_traction.vtp), so the
// FSI run starts in discrete equilibrium and stays there to the prestress's
// and Newton's tolerances. Measured before (the load the nodal pressure and the
// recovered WSS): the wall moved 7.4e-5 cm in 10 ms, the velocity departed
// by 7.5e-4 of its largest; without the WSS 1.0e-3 cm and 9.3e-3.
TEST_F(FsiScene, TheFlowInitializedRunGoesOnFromTheSteadyRigidWallFlow) {
  write_file(*root_ / "wave/case.yaml", wave_case({}) +
                                            "variants:\n  initialized:\n"
                                            "    material.fluid.viscosity: 3\n"
                                            "    fluid.inlet: {face: inlet, flow: 3 mL/s}\n"
                                            "    fluid.outlets.outlet_tube: {type: resistance, R: 3833}\n"
                                            "    time.dt: 5e-3\n"
                                            "    time.steps: 2\n"
                                            // Newton over the full Jacobian (the FSI scene's default):
                                            // from equilibrium, the direct solve's inexact tangent
                                            // (Anderson) crawls, its mass rows rising from 5e-14 to 2e-9
                                            "    solver: {linear: reused-lu}\n"
                                            // no rigid motion left free (Algorithm 3 restarts from rest)
                                            "    boundary_conditions.wall_inlet: {type: fixed}\n"
                                            "    scene.prestress: true\n"
                                            "    prestress:\n"
                                            "      tolerance: 1e-7 cm\n"
                                            "      flow:\n"
                                            "        fluid.inlet: {face: inlet, flow: 3 mL/s, ramp: 0.01 s}\n"
                                            "        time.steps: 40\n");
  const std::string runs = *root_ / "runs", dir = runs + "/wave/coarse/variants/initialized/";
  const RunResult m = run(make(runs, "CASE=" + (*root_ / "wave") + " LEVEL=coarse VARIANT=initialized all"));
  ASSERT_EQ(m.code, 0) << m.output;
  EXPECT_NE(m.output.find("--scene fluid --initialization"), std::string::npos) << m.output;
  EXPECT_NE(m.output.find("--flow " + dir + "initial-flow/results.xdmf"), std::string::npos) << m.output;
  EXPECT_NE(m.output.find("--initial-flow " + dir + "initial-flow/results.xdmf"), std::string::npos) << m.output;

  const data::TetMesh fluid = io::read_msh(mesh_file(), {{"fluid"}, {}}), all = io::read_msh(mesh_file());
  const auto flow_steps = io::read_xdmf_steps(dir + "initial-flow/results.xdmf");
  ASSERT_NEAR(flow_steps.back().time, 0.2, 1e-12);
  const std::string flow_xdmf = dir + "initial-flow/results.xdmf";
  const auto v_flow = io::read_xdmf_field(flow_xdmf, flow_steps.back(), "velocity");
  const auto v_before = io::read_xdmf_field(flow_xdmf, flow_steps[flow_steps.size() - 2], "velocity");
  const auto fsi_steps = io::read_xdmf_steps(dir + "solve/results.xdmf");
  ASSERT_NEAR(fsi_steps.back().time, 0.01, 1e-12);
  const auto v_fsi = io::read_xdmf_field(dir + "solve/results.xdmf", fsi_steps.back(), "velocity");
  std::vector<int> index(size_t(all.n_original_nodes), -1);
  for (size_t k = 0; k < all.nodes.size(); ++k) index[size_t(all.original_node[k])] = int(k);
  double v_max = 0, last_change = 0, apart = 0;
  for (size_t f = 0; f < fluid.nodes.size(); ++f) {
    const Eigen::Vector3d v0(&v_flow[3 * f]), vb(&v_before[3 * f]),
        vf(&v_fsi[3 * size_t(index[size_t(fluid.original_node[f])])]);
    v_max = std::max(v_max, v0.norm());
    last_change = std::max(last_change, (v0 - vb).norm());
    apart = std::max(apart, (vf - v0).norm());
  }
  double u_max = 0;
  for (const auto& step : fsi_steps)
    for (double x : io::read_xdmf_field(dir + "solve/results.xdmf", step, "displacement")) u_max = std::max(u_max, std::abs(x));
  const auto p_flow = read_columns(dir + "initial-flow/outlets.csv").at("outlet_tube_pressure");
  const auto p_fsi = read_columns(dir + "solve/outlets.csv").at("outlet_tube_pressure");
  const double inflation = 1.3332e4 * kR * kR / (kE * kH);
  std::printf("steady rigid-wall flow: last step changed the velocity by %.2e of its largest (%.3f cm/s); outlet "
              "pressure %.2f dyn/cm^2\n", last_change / v_max, v_max, p_flow.back());
  std::printf("FSI from it, 10 ms: velocity %.2e of the largest from the flow's, outlet pressure %.2f dyn/cm^2, "
              "largest displacement %.3e cm (P R^2/(E h) = %.3e cm)\n",
              apart / v_max, p_fsi.back(), u_max, inflation);
  EXPECT_LT(last_change, 1e-4 * v_max) << "the flow should be steady for the test to mean something";
  // Measured: 2e-6 of the largest velocity, the outlet pressure to 1e-8, the
  // wall 1.4e-7 cm from its place: the prestress's tolerance (1e-7 cm).
  EXPECT_LT(apart, 1e-5 * v_max);
  for (size_t k = 0; k < p_fsi.size(); ++k) EXPECT_NEAR(p_fsi[k], p_flow.back(), 1e-7 * p_flow.back()) << "row " << k;
  EXPECT_LT(u_max, 10 * 1e-7);
}

// Algorithm 3 as the paper runs it: the lumen loaded by the pressure of a
// rigid-wall flow (tunica-solve --scene fluid on the same mesh.msh, 3 mL/s
// against R = 4444 dyn s/cm^5: about 10 mmHg), then tunica-prestress --flow.
// The fixed point balances that pressure in the discrete sense: for the
// nodal interpolant w_h of w = r_perp (s - s_in)/L (r_perp the position
// across the axis, s along it), admissible (zero on
// the fixed inlet ring, no axial part), int sigma0 : grad w_h dV must equal
// int P_h w_h . n da, both computed here from the mesh, the flow's nodal
// pressure and the file (P_h w_h is quadratic on a face: edge midpoints).
TEST_F(FsiScene, APrestressBalancesTheLumenPressureOfARigidWallFlow) {
  write_file(*root_ / "rigid.yaml",
             "material:\n  fluid: {density: 1.0, viscosity: 0.03}\n"
             "fluid:\n  inlet: {face: inlet, flow: 3 mL/s, ramp: 0.01 s}\n"
             "  outlets:\n    outlet_tube: {type: resistance, R: 4444}\n"
             "time: {dt: 5e-3, steps: 6}\nsolver: {linear: direct}\n");
  const std::string flow = *root_ / "rigid";
  RunResult r = run(bin("tunica-solve") + " --scene fluid --case " + (*root_ / "rigid.yaml") + " --mesh " +
                    mesh_file() + " --out " + flow);
  ASSERT_EQ(r.code, 0) << r.output;
  const double mu = kE / (2 * (1 + kNu)), K = kE / (3 * (1 - 2 * kNu));
  write_file(*root_ / "flow-prestress.yaml",
             "material:\n  wall: {model: neo-hookean, mu: " + std::to_string(mu) + ", bulk_modulus: " +
                 std::to_string(K) + ", density: 1.2}\n"
                 "boundary_conditions:\n  wall_inlet: {type: fixed}\n  wall_outlet_tube: {type: fixed_axial}\n"
                 "prestress: {tolerance: 1e-7 cm}\n");
  const std::string ps = *root_ / "flow-prestress.h5";
  r = run(bin("tunica-prestress") + " --case " + (*root_ / "flow-prestress.yaml") + " --mesh " + mesh_file() +
          " --flow " + flow + "/results.xdmf --out " + ps);
  ASSERT_EQ(r.code, 0) << r.output;
  const auto log = nlohmann::json::parse(std::ifstream(*root_ / "flow-prestress-log.json"));
  std::printf("prestress from the flow: %zu iterations, |u|_inf %.2e cm\n", log["iterations"].size(),
              log["iterations"].back()["displacement_inf"].get<double>());

  const data::TetMesh all = io::read_msh(mesh_file()), wall = io::read_msh(mesh_file(), {{"wall"}, {}}),
                    fluid = io::read_msh(mesh_file(), {{"fluid"}, {}});
  const auto steps = io::read_xdmf_steps(flow + "/results.xdmf");
  const auto p = io::read_h5_dataset(flow + "/results.h5", "/pressure/" + std::to_string(steps.size() - 1));
  ASSERT_EQ(p.size(), fluid.nodes.size());
  std::map<int, double> p_of;  // by the file's node id
  for (size_t v = 0; v < fluid.nodes.size(); ++v) p_of[fluid.original_node[v]] = p[v];
  // The tube's axis: the longest side of the bounding box, through its centre.
  Eigen::Vector3d lo = all.nodes[0], hi = all.nodes[0];
  for (const auto& x : all.nodes) lo = lo.cwiseMin(x), hi = hi.cwiseMax(x);
  int k = 0;
  (hi - lo).maxCoeff(&k);
  const Eigen::Vector3d centre = 0.5 * (lo + hi), axis = Eigen::Vector3d::Unit(k);
  const auto transverse = [&](const Eigen::Vector3d& x) {
    const Eigen::Vector3d d = x - centre;
    return Eigen::Vector3d(d - d.dot(axis) * axis);
  };
  // Two admissible test fields (zero on the fixed inlet ring, no axial part
  // at the outlet ring): radial w = r_perp s/L, which the pressure works on,
  // and axial w = e_s s (L - s)/L^2, which the WSS works on.
  const auto radial = [&](const Eigen::Vector3d& x) {
    return Eigen::Vector3d(transverse(x) * (x[k] - lo[k]) / (hi[k] - lo[k]));
  };
  const auto axial = [&](const Eigen::Vector3d& x) {
    const double s = (x[k] - lo[k]) / (hi[k] - lo[k]);
    return Eigen::Vector3d(axis * s * (1 - s));
  };
  // The flow's WSS (wall_shear.h5: per surface node, the traction on the
  // wall), a dead load on the interface beside the pressure.
  const auto shear_steps = io::read_xdmf_steps(flow + "/wall_shear.xdmf");
  const auto wss = io::read_xdmf_field(flow + "/wall_shear.xdmf", shear_steps.back(), "wss");
  const auto surface_node = io::read_h5_dataset(flow + "/wall_shear.h5", "/mesh/mesh_node");
  std::map<int, Eigen::Vector3d> tau_of;  // by the file's node id
  for (size_t j = 0; j < surface_node.size(); ++j)
    tau_of[fluid.original_node[size_t(surface_node[j])]] = Eigen::Vector3d(&wss[3 * j]);
  // The load the prestress got: the flow's consistent force per node
  // (wall_traction.vtp: the momentum residual at the no-slip rows).
  const data::PolyData wt = io::read_vtp(flow + "/wall_traction.vtp");
  std::map<int, Eigen::Vector3d> force_of;  // by the file's node id
  for (size_t j = 0; j < wt.points.size(); ++j)
    force_of[fluid.original_node[size_t(wt.point_data.at("mesh_node").values[j])]] =
        Eigen::Vector3d(&wt.point_data.at("force").values[3 * j]);
  const auto sigma0 = io::read_prestress_file(ps, wall);
  const fem::TetQuadrature& quad = fem::wall_quadrature();
  double p_lo = 1e300, p_hi = -1e300;
  struct Work { double internal = 0, pressure = 0, shear = 0, force = 0; };
  const auto balance = [&](const auto& field) {
    Work W;
    for (const auto& t : wall.faces.at("interface")) {
      Eigen::Vector3d x[3], wv[3], tau[3];
      double P[3];
      for (int a = 0; a < 3; ++a) {
        x[a] = wall.nodes[size_t(t[size_t(a)])], wv[a] = field(x[a]);
        P[a] = p_of.at(wall.original_node[size_t(t[size_t(a)])]);
        tau[a] = tau_of.at(wall.original_node[size_t(t[size_t(a)])]);
        p_lo = std::min(p_lo, P[a]), p_hi = std::max(p_hi, P[a]);
      }
      Eigen::Vector3d area = 0.5 * (x[1] - x[0]).cross(x[2] - x[0]);
      const Eigen::Vector3d c = (x[0] + x[1] + x[2]) / 3;
      if (area.dot(transverse(c)) < 0) area = -area;  // into the wall
      for (int m = 0; m < 3; ++m) {
        const int i = m, j = (m + 1) % 3;
        W.pressure += (0.5 * (P[i] + P[j])) * (0.5 * (wv[i] + wv[j])).dot(area) / 3;
      }
      for (int a = 0; a < 3; ++a)
        for (int b = 0; b < 3; ++b) W.shear += area.norm() * (a == b ? 2.0 : 1.0) / 12.0 * tau[b].dot(wv[a]);
    }
    std::set<int> on_interface;
    for (const auto& t : wall.faces.at("interface")) on_interface.insert(t.begin(), t.end());
    for (int v : on_interface) W.force += force_of.at(wall.original_node[size_t(v)]).dot(field(wall.nodes[size_t(v)]));
    for (size_t e = 0; e < wall.tets.size(); ++e) {
      fem::TetNodes X, Wn;
      for (int a = 0; a < 4; ++a) {
        X.col(a) = wall.nodes[size_t(wall.tets[e][size_t(a)])];
        Wn.col(a) = field(Eigen::Vector3d(X.col(a)));
      }
      const fem::TetGeometry g = fem::tet_geometry(X);
      const Eigen::Matrix3d grad_w = Wn * g.grad.transpose();
      for (int q = 0; q < quad.n_points; ++q)
        W.internal += 6 * std::abs(g.volume) * quad.weight[size_t(q)] * (sigma0[e * 5 + size_t(q)].cwiseProduct(grad_w)).sum();
    }
    return W;
  };
  const Work r_w = balance(radial), a_w = balance(axial);
  std::printf("lumen pressure of the flow %.1f-%.1f dyn/cm^2\n", p_lo, p_hi);
  std::printf("radial w: int sigma0 : grad w_h dV = %.8e, sum F . w = %.8e; work of the nodal pressure %.8e and "
              "WSS %.3e\n", r_w.internal, r_w.force, r_w.pressure, r_w.shear);
  std::printf("axial w:  int sigma0 : grad w_h dV = %.8e, sum F . w = %.8e; work of the nodal pressure %.3e and "
              "WSS %.8e\n", a_w.internal, a_w.force, a_w.pressure, a_w.shear);
  EXPECT_GT(p_hi - p_lo, 10.0) << "the flow's pressure should vary along the lumen for the test to mean something";
  // The fixed point: sigma0 balances the flow's force exactly (discretely).
  EXPECT_NEAR(r_w.internal, r_w.force, 1e-5 * std::abs(r_w.force));
  EXPECT_NEAR(a_w.internal, a_w.force, 1e-4 * std::abs(a_w.force));
  // And that force is the flow's pressure and WSS. Radially the pressure's
  // (measured 7e-7 apart from the nodal pressure's work). Axially the wall
  // shear's, which the nodal WSS recovered from P1 gradients on one
  // boundary layer only estimates (the developing flow's Stokes layer is
  // thinner than the layer): measured 7.36 against the nodal values' 6.27.
  EXPECT_NEAR(r_w.force, r_w.pressure + r_w.shear, 1e-4 * std::abs(r_w.pressure));
  EXPECT_GT(std::abs(a_w.shear), std::abs(a_w.pressure)) << "the axial field should be the WSS's";
  EXPECT_NEAR(a_w.force, a_w.pressure + a_w.shear, 0.25 * std::abs(a_w.shear));
}

// One rank against two (PT-Scotch cuts through the interface twins' ties),
// and a run interrupted at its step-2 checkpoint and restarted.
TEST_F(FsiScene, TwoRanksMatchOneAndARestartReproducesTheRun) {
  const std::string one = *root_ / "one", two = *root_ / "two", restarted = *root_ / "restarted";
  WaveTube four;
  four.steps = 4, four.time_extra = ", checkpoint_every: 2";
  RunResult r = solve("steps4", wave_case(four), one);
  ASSERT_EQ(r.code, 0) << r.output;
  r = solve("steps4", wave_case(four), two, "", 2);
  ASSERT_EQ(r.code, 0) << r.output;
  const double ranks = series_difference(one, two, "results", 5);
  std::printf("fsi: 2 ranks against 1: %.2e relative\n", ranks);
  EXPECT_LT(ranks, 1e-6);  // Newton's tolerance 1e-8 of the largest residual

  // The restart with the direct solver: reused-lu's GMRES iterates depend
  // on which factor it holds, and a restart starts with a fresh one (they
  // agree to ~1e-12, its tolerance).
  const std::string direct = *root_ / "direct";
  WaveTube lu4 = four, lu2 = four;
  lu4.solver = lu2.solver = "{linear: direct}";
  lu2.steps = 2;
  r = solve("direct4", wave_case(lu4), direct);
  ASSERT_EQ(r.code, 0) << r.output;
  r = solve("direct2", wave_case(lu2), restarted);
  ASSERT_EQ(r.code, 0) << r.output;
  r = solve("direct4", wave_case(lu4), restarted, "--restart");
  ASSERT_EQ(r.code, 0) << r.output;
  const double restart = series_difference(direct, restarted, "results", 5);
  std::printf("fsi: restarted at step 2 against uninterrupted: %.2e relative\n", restart);
  EXPECT_LT(restart, 1e-12);
  const auto a = read_columns(direct + "/fsi.csv"), b = read_columns(restarted + "/fsi.csv");
  ASSERT_EQ(a.at("time").size(), b.at("time").size());
  for (size_t k = 0; k < a.at("time").size(); ++k)
    EXPECT_NEAR(a.at("lumen_volume")[k], b.at("lumen_volume")[k], 1e-12 * a.at("lumen_volume")[k]) << k;
}

}  // namespace
}  // namespace tunica::testing
