// The pressure-wave tube of the FSI acceptance (issue 10), shared by the
// FSI scene tests and the `hard` suite: R = 0.5 cm, L = 5 cm, wall h = 0.1 cm
// (delta 0.2), E = 3e6 dyn/cm^2, nu = 0.3 as a neo-Hookean (mu = E/(2(1+nu)),
// K = E/(3(1-2nu))), wall density 1.2, blood 1.0 g/cm^3 and 0.03 P; an inlet
// pressure pulse of 1.3332e4 dyn/cm^2 (sin^2 over 3 ms, pulse.csv next to
// case.yaml); a resistance outlet near rho c / A; the wall's annuli fixed
// axially. Meshed at 0.25 cm with two layers across the wall.
#pragma once
#include <cmath>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "../pipeline/make_testing.hpp"
#include "../support/testing.hpp"
#include "io/msh_reader.hpp"
#include "io/xdmf.hpp"

namespace tunica::testing {

constexpr double kWaveE = 3e6, kWaveNu = 0.3, kWaveRho = 1.0, kWaveR = 0.5, kWaveH = 0.1;

struct WaveTube {
  int steps = 1;
  double dt = 1e-4;
  double E = kWaveE, wall_density = 1.2;
  std::string time_extra;                    ///< more keys of `time`, e.g. ", checkpoint_every: 2"
  std::string solver = "{linear: reused-lu}";
  /// Instead of the pulse against the resistance: 3 mL/s in (cosine ramp,
  /// 10 ms) against a 10 mmHg outlet pressure (the wall widens).
  bool flow_inlet = false;
  // The tube (the acceptance's by default): length, wall thickness / radius,
  // element size and elements across the wall, the outlet's resistance, and
  // the exterior held axially (a tethered tube, the plane strain
  // Moens-Korteweg's (1 - nu^2) assumes).
  double length = 5, delta = 0.2, size = 0.25, outlet_resistance = 731, viscosity = 0.03;
  int wall_elements = 2;
  bool tethered = false;
};

inline std::string wave_case(const WaveTube& w) {
  const double mu = w.E / (2 * (1 + kWaveNu)), K = w.E / (3 * (1 - 2 * kWaveNu));
  std::ostringstream s;
  s << "name: wave\nscene:\n  wall: neo-hookean\ngeometry:\n  generator: straight-tube\n  parameters:\n"
       "    radius: 0.5 cm\n    length: "
    << w.length << " cm\n    contour_points: 64\n    contour_spacing: 1\n    path_spacing: 0.1\n"
       "  branches: [tube]\nlumen: {}\nwall:\n  delta: "
    << w.delta << "\nmesh:\n  size: {coarse: " << w.size << " cm}\n  wall_elements: {coarse: " << w.wall_elements
    << "}\n  layers: 1\n"
       "material:\n  wall: {model: neo-hookean, mu: "
    << mu << ", bulk_modulus: " << K << ", density: " << w.wall_density
    << "}\n  fluid: {density: 1.0, viscosity: " << w.viscosity << "}\n"
       "fluid:\n  inlet: "
    << (w.flow_inlet ? "{face: inlet, flow: 3 mL/s, ramp: 0.01 s}"
                     : "{face: inlet, pressure: {type: table, file: pulse.csv, period: 1 s}}")
    << "\n  outlets:\n    outlet_tube: "
    << (w.flow_inlet ? std::string("{type: pressure, value: 10 mmHg}")
                     : "{type: resistance, R: " + std::to_string(w.outlet_resistance) + "}")
    << "\n"
       "boundary_conditions:\n  wall_inlet: {type: fixed_axial}\n  wall_outlet_tube: {type: fixed_axial}\n"
    << (w.tethered ? "  exterior: {type: fixed_axial, axis: [0, 0, 1]}\n" : "") << "time: {dt: "
    << w.dt << ", steps: " << w.steps << w.time_extra << "}\nsolver: " << w.solver << "\n";
  return s.str();
}

/// The inlet pulse: amplitude sin^2(pi t / duration) for t < duration, then 0.
inline std::string pulse_table(double duration = 0.003, double amplitude = 1.3332e4) {
  std::ostringstream s;
  for (int k = 0; k <= 12; ++k) s << duration * k / 12 << ", " << amplitude * std::pow(std::sin(M_PI * k / 12), 2) << "\n";
  s << "0.5, 0\n";
  return s.str();
}

/// Time of the largest value, refined by the parabola through it and its neighbours.
inline double peak_time(const std::vector<double>& t, const std::vector<double>& p) {
  size_t k = 0;
  for (size_t i = 1; i < p.size(); ++i)
    if (p[i] > p[k]) k = i;
  if (k == 0 || k + 1 >= p.size()) return t[k];
  const double a = p[k - 1], b = p[k], c = p[k + 1], d = 0.5 * (a - c) / (a - 2 * b + c);
  return t[k] + d * (t[k + 1] - t[k]);
}

/// Per output step: its time, and the cross-section mean of the fluid
/// pressure over the slab |z - z_s| < 0.15 cm at each station z_s.
struct StationSeries {
  std::vector<double> times;
  std::vector<std::vector<double>> p;  // per station
};
inline StationSeries station_pressures(const std::string& mesh_file, const std::string& out,
                                       const std::vector<double>& z) {
  const data::TetMesh mesh = io::read_msh(mesh_file);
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

/// Writes the case (wave/case.yaml, its pulse.csv, and a pulse.csv in `dir`
/// for the case files tests write there) and meshes it by the pipeline at
/// coarse; returns mesh.msh (an empty string if meshing failed, reported).
inline std::string make_wave_mesh(const std::string& dir) {
  write_file(dir + "/wave/case.yaml", wave_case({}));
  write_file(dir + "/wave/pulse.csv", pulse_table());
  write_file(dir + "/pulse.csv", pulse_table());
  const RunResult m = run(make(dir + "/runs", "CASE=" + dir + "/wave LEVEL=coarse mesh"));
  EXPECT_EQ(m.code, 0) << m.output;
  return m.code == 0 ? dir + "/runs/wave/coarse/mesh.msh" : "";
}

}  // namespace tunica::testing
