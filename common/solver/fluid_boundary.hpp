// The boundary data of the fluid (case.yaml section `fluid`, docs/solver.md
// "Fluid"): inlet, further flow-prescribed caps, no-slip walls, outlets.
// Parsing and checks against the mesh's faces only; what the solver builds
// from it lives with the scene (scene/fluid_scene, scene/fsi_scene), the
// flow profiles (fluid_setup.hpp) and the outlet models (outlets.hpp).
//
//   fluid:
//     inlet: {face: inlet, flow: <waveform>, ramp: <ramp>}   # Q(t), cm^3/s into the domain
//     inlet: {face: inlet, pressure: <waveform>, ramp: ...}  # or a traction inlet h = -P(t) n
//     flows:                      # any other cap with a prescribed flow (parabolic profile)
//       outlet_celiac: {outflow: <waveform>, ramp: ...}      # Q(t) out of the domain
//       outlet_sma: {flow: <waveform>}                       # or into it (same sign as inlet.flow)
//     walls: [interface]          # no-slip; default: every face neither a cap with a flow nor an outlet
//     outlets: {<face>: {type: pressure | resistance | rcr, ...}}
//
// A flow face must be a cap: a planar face of the fluid region. At least one
// face must carry a pressure (a traction inlet, or an outlet of any type):
// with every cap's flow given, the pressure would be fixed only up to a
// constant and the flows would have to balance exactly.
//
// Waveforms and ramps: waveform.hpp; outlets: outlets.hpp.
#pragma once
#include <Eigen/Core>

#include <array>
#include <string>
#include <vector>

#include "core/config.hpp"
#include "data/tet_mesh.hpp"
#include "solver/outlets.hpp"
#include "solver/waveform.hpp"

namespace tunica::solver {

/// A cap with a prescribed flow: velocity Q(t) w (-n_out), w the unit-flux
/// profile (fluid_setup.hpp inflow_profile).
struct FlowCap {
  std::string face;
  Waveform waveform;   ///< as given in case.yaml
  double sign = 1;     ///< +1: waveform is the flow into the domain; -1: out of it
  /// Q(t) into the domain.
  double into_domain(double t) const { return sign * waveform(t); }
};

struct FluidBoundary {
  std::string inlet;            ///< face name
  bool inlet_pressure = false;  ///< true: traction inlet P(t); false: flow Q(t)
  Waveform inlet_value;         ///< Q(t) (cm^3/s) or P(t) (dyn/cm^2)
  /// Every flow-prescribed cap: a flow inlet first, then fluid.flows in file order.
  std::vector<FlowCap> flows;
  std::vector<std::string> walls;
  std::vector<OutletSpec> outlets;
};

/// Reads the keys inlet, flows, walls, outlets of `fluid` (the caller checks
/// the section's other keys); every face must exist in `mesh` (InputError
/// naming the key and listing the mesh's faces), none named twice, a flow
/// face must be a cap, and some face must carry a pressure (see above).
FluidBoundary read_fluid_boundary(const ConfigNode& fluid, const data::TetMesh& mesh);

/// The unit mean normal of triangles `tris` (their area vectors summed, each
/// turned to agree with the sum so far: the triangles need not be oriented alike).
Eigen::Vector3d mean_normal(const data::TetMesh& mesh, const std::vector<std::array<int, 3>>& tris);

/// How far the face's nodes lie from its mean plane, relative to its
/// equivalent radius sqrt(area/pi): 0 for a planar cap (InputError-free;
/// the face must exist).
double face_flatness(const data::TetMesh& mesh, const std::string& face);

}  // namespace tunica::solver
