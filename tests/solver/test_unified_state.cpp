// Per-node kinematics of the unified state (solver/unified_state.hpp): on the
// two-layer box, the wall's nodes (the interface included) are Lagrangian
// and the fluid's are ALE. After a predictor, Newton corrections and a mesh
// displacement: at Lagrangian entries the kinematic relation udot_{n+am} =
// v_{n+af} holds; at ALE entries u_{n+1} is the mesh displacement and obeys
// the generalized-alpha update u_{n+1} = u_n + dt ((1 - gamma) udot_n +
// gamma udot_{n+1}), later corrections leave it, and udot_stage() is its rate
// at n+am (the mesh velocity). Pressure slots carry no displacement.
#include <gtest/gtest.h>

#include <random>

#include "fem/assembly.hpp"
#include "fem/interface_split.hpp"
#include "../support/fsi_testing.hpp"
#include "solver/time_integration.hpp"
#include "solver/unified_state.hpp"

namespace tunica::testing {
namespace {

using namespace tunica::fem;

Eigen::VectorXd ghosted_owned(Vec x, int n) {  // one rank: the owned part is everything
  Eigen::VectorXd v = values(x);
  return v.head(n);
}

TEST(UnifiedState, LagrangianAndAleNodesFollowTheirOwnKinematics) {
  use_petsc();
  const data::TetMesh mesh = two_layer_box(2, 0.1);
  const InterfaceSplit split = split_interface_pressure(mesh);
  const PartitionedMesh pm(split.mesh, PETSC_COMM_SELF, split.velocity_node);
  const NodalConstraints constraints(pm.n_nodes());
  const Assembler assembler(pm, {nullptr, nullptr}, {}, constraints, nullptr);
  const int N = 4 * pm.n_nodes();
  // Lagrangian: every velocity node of a wall tetrahedron.
  Eigen::VectorXd mask = Eigen::VectorXd::Zero(N);
  const int wall = split.mesh.region_index("wall");
  for (size_t t = 0; t < split.mesh.tets.size(); ++t)
    if (split.mesh.tet_region[t] == wall)
      for (int v : split.mesh.tets[t])
        for (int c = 0; c < 3; ++c) mask[4 * split.velocity_node[size_t(v)] + c] = 1;
  PetscVec m = assembler.create_vector();
  fill(m, mask);
  solver::UnifiedState state(assembler, m);
  EXPECT_TRUE(state.lagrangian());

  std::mt19937 rng(3);
  std::uniform_real_distribution<double> r(-1, 1);
  auto random = [&](double a) {
    Eigen::VectorXd v(N);
    for (int i = 0; i < N; ++i) v[i] = i % 4 == 3 ? 0 : a * r(rng);
    return v;
  };
  const Eigen::VectorXd u0 = random(1e-3), udot0 = random(0.1), y0 = random(1.0), ydot0 = random(10.0);
  state.restore([&](Vec u, Vec udot, Vec y, Vec ydot) { fill(u, u0), fill(udot, udot0), fill(y, y0), fill(ydot, ydot0); });

  const solver::GenAlpha g = solver::gen_alpha(0.2);
  const double dt = 1e-3;
  state.predict(g, dt);
  PetscVec x = assembler.create_vector(), uhat = assembler.create_vector();
  fill(x, random(50.0));
  state.correct(x, 1.0);
  const Eigen::VectorXd mesh_u = random(2e-3);
  fill(uhat, mesh_u);
  state.set_mesh_displacement(uhat);
  fill(x, random(30.0));
  state.correct(x, 0.5);  // a line-search step after the mesh moved

  const Eigen::VectorXd u_af = values(state.u_stage()).head(N), y_af = values(state.y_stage()).head(N);
  const Eigen::VectorXd udot_am = ghosted_owned(state.udot_stage(), N);
  // u_{n+1}, udot_{n+1} back from the stage values.
  const Eigen::VectorXd u1 = (u_af - (1 - g.alpha_f) * u0) / g.alpha_f;
  const Eigen::VectorXd udot1 = (udot_am - (1 - g.alpha_m) * udot0) / g.alpha_m;
  double kin = 0, ale_u = 0, ale_rate = 0, pressure_slots = 0;
  int n_lag = 0, n_ale = 0;
  for (int i = 0; i < N; ++i) {
    if (i % 4 == 3) {
      pressure_slots = std::max({pressure_slots, std::abs(u_af[i]), std::abs(udot_am[i])});
      continue;
    }
    if (mask[i] == 1) {
      kin = std::max(kin, std::abs(udot_am[i] - y_af[i])), ++n_lag;
    } else {
      ale_u = std::max(ale_u, std::abs(u1[i] - mesh_u[i]));
      ale_rate = std::max(ale_rate, std::abs(u1[i] - u0[i] - dt * ((1 - g.gamma) * udot0[i] + g.gamma * udot1[i])));
      ++n_ale;
    }
  }
  std::printf("Lagrangian entries %d: max |udot_am - v_af| = %.2e; ALE entries %d: max |u - u^| = %.2e, "
              "generalized-alpha residual %.2e\n", n_lag, kin, n_ale, ale_u, ale_rate);
  EXPECT_GT(n_lag, 0);
  EXPECT_GT(n_ale, 0);
  EXPECT_LT(kin, 1e-12);
  EXPECT_LT(ale_u, 1e-15);
  EXPECT_LT(ale_rate, 1e-15);
  EXPECT_EQ(pressure_slots, 0.0);
}

}  // namespace
}  // namespace tunica::testing
