// The pieces of a fluid problem that the fluid and FSI scenes both set up:
// the inflow profile and its prescription, the stabilization constants and
// the outlet faces of the case's fluid section.
//
// Inflow profile: w solves -lap w = 1 on the inlet face (P1 on its
// triangles), w = 0 on its rim (nodes shared with any other face); the
// velocity is v = Q(t) w / F (-n_out), F the flux of w along -n_out
// through the inlet triangles, so its flux is Q exactly (P1 integral) on a
// planar or faceted cap.
#pragma once
#include <nlohmann/json.hpp>

#include <array>
#include <set>
#include <vector>

#include "core/config.hpp"
#include "data/tet_mesh.hpp"
#include "fem/assembly.hpp"
#include "fem/fluid_kernel.hpp"
#include "solver/fluid_boundary.hpp"
#include "solver/outlets.hpp"
#include "solver/unified_state.hpp"

namespace tunica::solver {

/// The unit-flux inflow profile of the inlet triangles `faces` (see above):
/// per mesh node w / int w (n . n_t) dA (zero off the inlet and on its rim;
/// n the face's mean normal, n_t a triangle's), so that the velocity
/// profile * n passes a unit flux exactly (P1), planar face or not.
std::vector<double> inflow_profile(const data::TetMesh& mesh, const std::vector<std::array<int, 3>>& faces);

/// `fluid.stabilization: {c_t, c_i, c_tauc}` (fem::FluidStabilization's defaults).
fem::FluidStabilization read_stabilization(const ConfigNode& fluid);
/// The faces with an outlet model: the outlets, and a traction inlet as a
/// pressure face without backflow term.
std::vector<OutletSpec> outlet_faces(const FluidBoundary& bc);
/// solver-log.json's physics.outlets: per face its type and backflow beta.
nlohmann::json outlet_physics(const std::vector<OutletSpec>& faces);
/// A flow inlet: v = Q(t) w (-n_out) prescribed at `nodes` (mesh ids; they
/// must be constrained), w the unit-flux inflow_profile of the inlet face.
void prescribe_inflow(UnifiedState& state, const fem::Assembler& assembler, const FluidBoundary& bc,
                      const std::set<int>& nodes);

}  // namespace tunica::solver
