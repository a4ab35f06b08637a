// The assembly with interface twins (fem/assembly.hpp, fem/interface_split.hpp):
// on a box whose lower half is fluid and upper half wall, the split system
// with the pressure made continuous again (twin p = original p) is the
// unsplit system: R = E^T R_split and K = E^T K_split E, where E copies each
// node's (v, p) to its split slots (v to the velocity node, p to the node and
// to its twin). The fluid (ALE VMS) and solid (neo-Hookean) kernels, a
// follower pressure on a wall face through twins, and a fixed interface node
// all take part; the twins' velocity slots hold garbage the assembly must not
// read, and get unit rows.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <memory>
#include <random>

#include "../support/fsi_testing.hpp"
#include "fem/assembly.hpp"
#include "fem/face_kernels.hpp"
#include "fem/fluid_kernel.hpp"
#include "fem/interface_split.hpp"
#include "fem/solid_kernel.hpp"
#include "material/neo_hookean.hpp"

namespace tunica::testing {
namespace {

using namespace tunica::fem;

TEST(TiedAssembly, SplitSystemWithContinuousPressureIsTheUnsplitOne) {
  use_petsc();
  const double h = 0.1;
  const data::TetMesh mesh = two_layer_box(3, h);
  const InterfaceSplit split = split_interface_pressure(mesh);
  ASSERT_EQ(split.n_twins, 16);
  const PartitionedMesh whole(mesh, PETSC_COMM_SELF), tied(split.mesh, PETSC_COMM_SELF, split.velocity_node);
  ASSERT_TRUE(tied.has_ties());

  const material::NewtonianFluid blood(1.06, 0.04);
  const FluidKernel fluid(blood);
  const material::MixedSolid wall(std::make_unique<material::NeoHookean>(4e5),
                                  std::make_unique<material::SimoTaylorVolumetric>(1.2, 5e6));
  const SolidKernel solid(wall);
  const std::vector<const VolumeKernel*> kernels = {&fluid, &solid};
  const FollowerPressure load(1.3e4, [](double) { return 1.0; });
  // One interface node fixed (the constraint lives at the velocity node).
  const int n = int(mesh.nodes.size());
  NodalConstraints c_whole(n), c_tied(int(split.mesh.nodes.size()));
  const int fixed = 1 + 4 * (0 + 4 * 1);  // node (1, 0, 1): on the interface
  ASSERT_NEAR(mesh.nodes[size_t(fixed)].z(), h, 1e-12);
  c_whole.fix(fixed);
  c_tied.fix(fixed);
  const Assembler A(whole, kernels, {{"wall_side", &load}}, c_whole, nullptr);
  const Assembler B(tied, kernels, {{"wall_side", &load}}, c_tied, nullptr);

  // A random stage state on the unsplit mesh, its copy on the split one
  // (twins: the original's pressure, garbage velocity and displacement).
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> r(-1, 1);
  const int N = 4 * n, Ns = 4 * int(split.mesh.nodes.size());
  Eigen::VectorXd u(N), y(N), ydot(N);
  for (int i = 0; i < N; ++i) {
    const bool p = i % 4 == 3;
    u[i] = p ? 0 : 0.02 * h * r(rng);
    y[i] = p ? 1e3 * r(rng) : 5 * r(rng);
    ydot[i] = p ? 1e4 * r(rng) : 50 * r(rng);
  }
  Eigen::MatrixXd E = Eigen::MatrixXd::Zero(Ns, N);
  for (int v = 0; v < int(split.mesh.nodes.size()); ++v) {
    const int o = split.velocity_node[size_t(v)];
    if (v == o)
      for (int c = 0; c < 3; ++c) E(4 * v + c, 4 * o + c) = 1;
    E(4 * v + 3, 4 * o + 3) = 1;
  }
  Eigen::VectorXd us = E * u, ys = E * y, ydots = E * ydot;
  for (int t = n; t < int(split.mesh.nodes.size()); ++t)
    for (int c = 0; c < 3; ++c) us[4 * t + c] = 1e3, ys[4 * t + c] = -7e3, ydots[4 * t + c] = 9e5;

  const StageCoefficients coef{1.5, 2e-3, 2.7e-6, true, 2e-3};
  PetscVec Ua = A.create_vector(), Ya = A.create_vector(), Da = A.create_vector(), Ra = A.create_vector();
  PetscVec Ub = B.create_vector(), Yb = B.create_vector(), Db = B.create_vector(), Rb = B.create_vector();
  PetscMat Ka = A.create_matrix(), Kb = B.create_matrix();
  fill(Ua, u), fill(Ya, y), fill(Da, ydot), fill(Ub, us), fill(Yb, ys), fill(Db, ydots);
  ASSERT_TRUE(A.assemble(Ua, Ya, Da, coef, 0.0, Ra, Ka));
  ASSERT_TRUE(B.assemble(Ub, Yb, Db, coef, 0.0, Rb, Kb));

  const Eigen::VectorXd R = values(Ra), Rs = values(Rb);
  const Eigen::MatrixXd K = dense(Ka, N), Ks = dense(Kb, Ns);
  Eigen::MatrixXd K_free = K;  // the scale without the fixed node's unit rows
  for (int c = 0; c < 3; ++c) K_free(4 * fixed + c, 4 * fixed + c) = 0;
  const double r_scale = R.cwiseAbs().maxCoeff(), k_scale = K_free.cwiseAbs().maxCoeff();
  const double r_err = (E.transpose() * Rs - R).cwiseAbs().maxCoeff();
  const double k_err = (E.transpose() * Ks * E - K).cwiseAbs().maxCoeff();
  std::printf("tied assembly: %d twins; |E^T R_split - R| = %.2e of %.2e, |E^T K_split E - K| = %.2e of %.2e\n",
              split.n_twins, r_err, r_scale, k_err, k_scale);
  EXPECT_GT(r_scale, 0.0);
  EXPECT_LE(r_err, 1e-12 * r_scale);
  EXPECT_LE(k_err, 1e-12 * k_scale);
  // The pressure is split: the twin's row holds the wall's mass balance, the
  // original's the fluid's (both nonzero at an interface node).
  const int a = 1 + 4 * (1 + 4 * 1), twin = [&] {  // node (1, 1, 1)
    for (int t = n; t < int(split.mesh.nodes.size()); ++t)
      if (split.velocity_node[size_t(t)] == a) return t;
    return -1;
  }();
  ASSERT_GE(twin, 0);
  EXPECT_NE(Rs[4 * a + 3], 0.0);
  EXPECT_NE(Rs[4 * twin + 3], 0.0);
  // Twins' velocity slots: unit rows and columns, zero residual.
  for (int t = n; t < int(split.mesh.nodes.size()); ++t)
    for (int c = 0; c < 3; ++c) {
      EXPECT_EQ(Rs[4 * t + c], 0.0);
      EXPECT_EQ(Ks(4 * t + c, 4 * t + c), 1.0);
      EXPECT_EQ(Ks.row(4 * t + c).cwiseAbs().sum(), 1.0);
      EXPECT_EQ(Ks.col(4 * t + c).cwiseAbs().sum(), 1.0);
    }
  // A flux through a wall face with twins reads the velocity nodes too.
  const double qa = A.face_flux(whole.local_faces("wall_side"), u.data(), y.data());
  std::vector<double> us_v(us.data(), us.data() + Ns), ys_v(ys.data(), ys.data() + Ns);
  const double qb = B.face_flux(tied.local_faces("wall_side"), us_v.data(), ys_v.data());
  EXPECT_NE(qa, 0.0);
  EXPECT_NEAR(qa, qb, 1e-14 * std::abs(qa));
}

}  // namespace
}  // namespace tunica::testing
