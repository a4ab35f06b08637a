// The pieces of a fluid problem that the fluid and FSI scenes both set up:
// the flow caps' profiles and their prescription, the stabilization
// constants and the outlet faces of the case's fluid section.
//
// Flow profile of a cap (the inlet or any fluid.flows face): w solves
// -lap w = 1 on the cap (P1 on its triangles; parabolic on a circle),
// w = 0 on its rim (nodes shared with any other face); the velocity is
// v = Q(t) w / F (-n_out), Q the flow into the domain, F the flux of w along
// -n_out through the cap's triangles, so its flux is Q exactly (P1
// integral) on a planar or faceted cap.
#pragma once
#include <nlohmann/json.hpp>

#include <array>
#include <set>
#include <vector>

#include "core/config.hpp"
#include "data/tet_mesh.hpp"
#include "fem/assembly.hpp"
#include "fem/fluid_kernel.hpp"
#include "fem/nodal_constraints.hpp"
#include "solver/fluid_boundary.hpp"
#include "solver/outlets.hpp"
#include "solver/unified_state.hpp"

namespace tunica::solver {

/// The unit-flux profile of the cap triangles `faces` (see above):
/// per mesh node w / int w (n . n_t) dA (zero off the cap and on its rim;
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
/// solver-log.json's physics.flows: per flow cap its direction and waveform.
nlohmann::json flow_physics(const FluidBoundary& bc);
/// The faces of outlets.csv: the inlet, the other flow caps, the outlets.
std::vector<std::string> measured_faces(const FluidBoundary& bc);
/// The Dirichlet nodes of each flow cap, in bc.flows' order: its nodes
/// less those in `moving` (the FSI interface, whose rim moves with the wall).
std::vector<std::set<int>> flow_cap_nodes(const data::TetMesh& mesh, const FluidBoundary& bc,
                                          const std::set<int>& moving = {});
/// The same, each of them fixed in `constraints`.
std::vector<std::set<int>> constrain_flow_caps(const data::TetMesh& mesh, const FluidBoundary& bc,
                                               fem::NodalConstraints& constraints, const std::set<int>& moving = {});
/// Per flow cap k: v = Q_k(t) w_k (-n_out) prescribed at `nodes[k]` (mesh
/// ids; they must be constrained), w_k the cap's unit-flux inflow_profile.
/// Returns each cap's prescription index in `state` (scale_prescribed).
std::vector<int> prescribe_flows(UnifiedState& state, const fem::Assembler& assembler, const FluidBoundary& bc,
                                 const std::vector<std::set<int>>& nodes);

}  // namespace tunica::solver
