// The boundary data of the fluid (case.yaml section `fluid`, docs/solver.md
// "Fluid"): inlet, no-slip walls, outlets. Parsing and checks against the
// mesh's faces only; what the solver builds from it lives with the scene
// (scene/fluid_scene) and the outlet models (outlets.hpp).
//
//   fluid:
//     inlet: {face: inlet, flow: <waveform>, ramp: <ramp>}   # Q(t), cm^3/s into the domain
//     inlet: {face: inlet, pressure: <waveform>, ramp: ...}  # or a traction inlet h = -P(t) n
//     walls: [interface]          # no-slip; default: every face neither inlet nor outlet
//     outlets: {<face>: {type: pressure | resistance | rcr, ...}}
//
// Waveforms and ramps: waveform.hpp; outlets: outlets.hpp.
#pragma once
#include <string>
#include <vector>

#include "core/config.hpp"
#include "data/tet_mesh.hpp"
#include "solver/outlets.hpp"
#include "solver/waveform.hpp"

namespace tunica::solver {

struct FluidBoundary {
  std::string inlet;            ///< face name
  bool inlet_pressure = false;  ///< true: traction inlet P(t); false: flow Q(t)
  Waveform inlet_value;         ///< Q(t) (cm^3/s) or P(t) (dyn/cm^2)
  std::vector<std::string> walls;
  std::vector<OutletSpec> outlets;
};

/// Reads the keys inlet, walls, outlets of `fluid` (the caller checks the
/// section's other keys); every face must exist in `mesh` (InputError
/// naming the key and listing the mesh's faces), at least one outlet.
FluidBoundary read_fluid_boundary(const ConfigNode& fluid, const data::TetMesh& mesh);

}  // namespace tunica::solver
