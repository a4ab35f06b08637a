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
};

inline std::string wave_case(const WaveTube& w) {
  const double mu = w.E / (2 * (1 + kWaveNu)), K = w.E / (3 * (1 - 2 * kWaveNu));
  std::ostringstream s;
  s << "name: wave\nscene:\n  wall: neo-hookean\ngeometry:\n  generator: straight-tube\n  parameters:\n"
       "    radius: 0.5 cm\n    length: 5 cm\n    contour_points: 64\n    contour_spacing: 1\n    path_spacing: 0.1\n"
       "  branches: [tube]\nlumen: {}\nwall:\n  delta: 0.2\n"
       "mesh:\n  size: {coarse: 0.25 cm}\n  wall_elements: {coarse: 2}\n  layers: 1\n"
       "material:\n  wall: {model: neo-hookean, mu: "
    << mu << ", bulk_modulus: " << K << ", density: " << w.wall_density
    << "}\n  fluid: {density: 1.0, viscosity: 0.03}\n"
       "fluid:\n  inlet: "
    << (w.flow_inlet ? "{face: inlet, flow: 3 mL/s, ramp: 0.01 s}"
                     : "{face: inlet, pressure: {type: table, file: pulse.csv, period: 1 s}}")
    << "\n  outlets:\n    outlet_tube: "
    << (w.flow_inlet ? "{type: pressure, value: 10 mmHg}" : "{type: resistance, R: 731}")
    << "\n"
       "boundary_conditions:\n  wall_inlet: {type: fixed_axial}\n  wall_outlet_tube: {type: fixed_axial}\n"
       "time: {dt: "
    << w.dt << ", steps: " << w.steps << w.time_extra << "}\nsolver: " << w.solver << "\n";
  return s.str();
}

inline std::string pulse_table() {
  std::ostringstream s;
  for (int k = 0; k <= 12; ++k) s << 0.003 * k / 12 << ", " << 1.3332e4 * std::pow(std::sin(M_PI * k / 12), 2) << "\n";
  s << "0.5, 0\n";
  return s.str();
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
