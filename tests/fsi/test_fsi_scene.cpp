// The FSI scene end to end (issue 10): a compliant straight tube through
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

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>

#include "../pipeline/make_testing.hpp"
#include "../support/testing.hpp"
#include "io/msh_reader.hpp"
#include "io/xdmf.hpp"

namespace tunica::testing {
namespace {

constexpr double kE = 3e6, kNu = 0.3, kRho = 1.0, kR = 0.5, kH = 0.1;

std::string wave_case(int steps) {
  const double mu = kE / (2 * (1 + kNu)), K = kE / (3 * (1 - 2 * kNu));
  std::ostringstream s;
  s << "name: wave\nscene:\n  wall: neo-hookean\ngeometry:\n  generator: straight-tube\n  parameters:\n"
       "    radius: 0.5 cm\n    length: 5 cm\n    contour_points: 64\n    contour_spacing: 1\n    path_spacing: 0.1\n"
       "  branches: [tube]\nlumen: {}\nwall:\n  delta: 0.2\n"
       "mesh:\n  size: {coarse: 0.25 cm}\n  wall_elements: {coarse: 2}\n  layers: 1\n"
       "material:\n  wall: {model: neo-hookean, mu: "
    << mu << ", bulk_modulus: " << K
    << ", density: 1.2}\n  fluid: {density: 1.0, viscosity: 0.03}\n"
       "fluid:\n  inlet: {face: inlet, pressure: {type: table, file: pulse.csv, period: 1 s}}\n"
       "  outlets:\n    outlet_tube: {type: resistance, R: 731}\n"  // ~ rho c / A: few reflections
       "boundary_conditions:\n  wall_inlet: {type: fixed_axial}\n  wall_outlet_tube: {type: fixed_axial}\n"
       "time: {dt: 1e-4, steps: "
    << steps << "}\nsolver: {linear: reused-lu}\n";
  return s.str();
}

std::string pulse_table() {
  std::ostringstream s;
  for (int k = 0; k <= 12; ++k) s << 0.003 * k / 12 << ", " << 1.3332e4 * std::pow(std::sin(M_PI * k / 12), 2) << "\n";
  s << "0.5, 0\n";
  return s.str();
}

// The columns of a CSV file with a header line.
std::map<std::string, std::vector<double>> read_csv(const std::string& file) {
  std::ifstream in(file);
  std::string line;
  std::getline(in, line);
  std::vector<std::string> names;
  std::stringstream h(line);
  for (std::string n; std::getline(h, n, ',');) names.push_back(n);
  std::map<std::string, std::vector<double>> cols;
  while (std::getline(in, line)) {
    std::stringstream r(line);
    std::string v;
    for (size_t k = 0; k < names.size() && std::getline(r, v, ','); ++k) cols[names[k]].push_back(std::stod(v));
  }
  return cols;
}

// Time of the largest value, refined by the parabola through it and its neighbours.
double peak_time(const std::vector<double>& t, const std::vector<double>& p) {
  size_t k = 0;
  for (size_t i = 1; i < p.size(); ++i)
    if (p[i] > p[k]) k = i;
  if (k == 0 || k + 1 >= p.size()) return t[k];
  const double a = p[k - 1], b = p[k], c = p[k + 1], d = 0.5 * (a - c) / (a - 2 * b + c);
  return t[k] + d * (t[k + 1] - t[k]);
}

// Per output step: its time, and the cross-section mean of the fluid
// pressure over the slab |z - z_s| < 0.15 cm at each station z_s.
struct StationSeries {
  std::vector<double> times;
  std::vector<std::vector<double>> p;  // per station
};
StationSeries station_pressures(const std::string& mesh_file, const std::string& out, const std::vector<double>& z) {
  const io::MshMesh mesh = io::read_msh(mesh_file);
  const int fluid = mesh.region_index("fluid");
  std::vector<char> in_fluid(mesh.nodes.size(), 0);
  for (size_t t = 0; t < mesh.tets.size(); ++t)
    if (mesh.tet_region[t] == fluid)
      for (int v : mesh.tets[t]) in_fluid[size_t(v)] = 1;
  StationSeries s;
  s.p.resize(z.size());
  const auto steps = io::read_xdmf_steps(out + "/results.xdmf");
  for (size_t k = 0; k < steps.size(); ++k) {
    const auto p = io::read_h5_dataset(out + "/results.h5", "/pressure/" + std::to_string(k));
    s.times.push_back(steps[k].time);
    for (size_t i = 0; i < z.size(); ++i) {
      double sum = 0;
      int n = 0;
      for (size_t v = 0; v < mesh.nodes.size(); ++v)  // the originals; twins (wall pressure) come after
        if (in_fluid[v] && std::abs(mesh.nodes[v].z() - z[i]) < 0.15) sum += p[v], ++n;
      EXPECT_GT(n, 10) << "station z = " << z[i];
      s.p[i].push_back(n ? sum / n : 0.0);
    }
  }
  return s;
}

TEST(FsiScene, PressureWaveTravelsAtTheMoensKortewegSpeed) {
  TempDir root("fsi-wave");
  const std::string case_dir = root / "wave";
  write_file(case_dir + "/case.yaml", wave_case(85));
  write_file(case_dir + "/pulse.csv", pulse_table());
  const std::string runs = root / "runs";
  const RunResult m = run(make(runs, "CASE=" + case_dir + " LEVEL=coarse all"));
  ASSERT_EQ(m.code, 0) << m.output;
  const std::string mesh_file = runs + "/wave/coarse/mesh.msh", out = root / "fsi";
  const RunResult r = run(bin("tunica-solve") + " --scene fsi --case " + case_dir + "/case.yaml --mesh " + mesh_file +
                          " --out " + out);
  ASSERT_EQ(r.code, 0) << r.output;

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
  EXPECT_NEAR(c, c_mk, 0.10 * c_mk);

  // Every step: vhat = v at the interface (one node carries both), no
  // inverted element, and the lumen's volume follows the net inflow.
  const auto rows = read_csv(out + "/fsi.csv");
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
}

// Diagnostic: the station curves of an existing run (WAVE_DIR: the output
// folder, WAVE_MESH: its mesh.msh) as CSV on stdout.
TEST(FsiScene, DISABLED_PrintStationCurves) {
  const char *dir = std::getenv("WAVE_DIR"), *mesh = std::getenv("WAVE_MESH");
  if (!dir || !mesh) GTEST_SKIP() << "set WAVE_DIR and WAVE_MESH";
  const std::vector<double> z{0.5, 1.0, 1.5, 2.0, 2.5, 3.0, 3.5, 4.0, 4.5};
  const StationSeries s = station_pressures(mesh, dir, z);
  for (size_t k = 0; k < s.times.size(); ++k) {
    std::printf("%.5f", s.times[k]);
    for (const auto& p : s.p) std::printf(",%.1f", p[k]);
    std::printf("\n");
  }
  for (size_t i = 0; i < z.size(); ++i) std::printf("peak z = %.1f: t = %.5f\n", z[i], peak_time(s.times, s.p[i]));
}

}  // namespace
}  // namespace tunica::testing
