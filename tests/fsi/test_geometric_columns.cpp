// The FSI tangent's columns of the moving interface (Assembler::set_moving_nodes): on the
// two-layer box (ALE fluid below, neo-Hookean wall above), the tangent's
// column of an interface node's vdot equals the central difference of the
// assembled residual when that node's unknown moves as the generalized-alpha
// relations move it: vdot_{n+am} by alpha_m, v_{n+af} by delta, the
// displacement u_{n+af} by delta_u and (the node moving with the wall) the
// mesh velocity vhat_{n+am} by delta. Without the geometric columns the
// fluid rows miss the node's motion: the same comparison fails (measured:
// 1.7e-10 with, 1.2e-3 without, of a column scale of 0.36).
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <memory>
#include <random>

#include "fsi_testing.hpp"
#include "fem/assembly.hpp"
#include "fem/fluid_kernel.hpp"
#include "fem/solid_kernel.hpp"
#include "material/neo_hookean.hpp"

namespace tunica::testing {
namespace {

using namespace tunica::fem;

TEST(GeometricColumns, TheTangentFollowsTheResidualAsAnInterfaceNodeMoves) {
  const double h = 0.1;
  const io::MshMesh mesh = two_layer_box(3, h);
  const PartitionedMesh pm(mesh, PETSC_COMM_SELF);
  const material::NewtonianFluid blood(1.06, 0.04);
  const FluidKernel fluid(blood);
  const material::MixedSolid wall(std::make_unique<material::NeoHookean>(4e5),
                                  std::make_unique<material::SimoTaylorVolumetric>(1.2, 5e6));
  const SolidKernel solid(wall);
  const NodalConstraints none(int(mesh.nodes.size()));
  Assembler with(pm, {&fluid, &solid}, {}, none, nullptr), without(pm, {&fluid, &solid}, {}, none, nullptr);
  std::vector<char> moving(mesh.nodes.size(), 0);
  for (const auto& t : mesh.faces.at("interface"))
    for (int v : t) moving[size_t(v)] = 1;
  with.set_moving_nodes(moving);

  // A random stage state (a pressure of 1e4 dyn/cm^2 scale, the wall's
  // nodes displaced by a few per cent of h).
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> r(-1, 1);
  const int N = 4 * int(mesh.nodes.size());
  Eigen::VectorXd u(N), y(N), ydot(N), vhat(N);
  for (int i = 0; i < N; ++i) {
    const bool p = i % 4 == 3;
    u[i] = p ? 0 : 0.03 * h * r(rng);
    y[i] = p ? 1e4 * (1 + 0.1 * r(rng)) : 20 * r(rng);
    ydot[i] = p ? 1e5 * r(rng) : 200 * r(rng);
    vhat[i] = p ? 0 : 5 * r(rng);
  }
  const StageCoefficients c{1.5, 2e-3, 2.7e-6, true, 2e-3};
  PetscVec U = with.create_vector(), Y = with.create_vector(), D = with.create_vector(), W = with.create_vector();
  PetscVec R = with.create_vector();
  PetscMat K = with.create_matrix();
  with.set_mesh_velocity(W), without.set_mesh_velocity(W);
  auto residual = [&](const Eigen::VectorXd& du, const Eigen::VectorXd& dy, const Eigen::VectorXd& dd,
                      const Eigen::VectorXd& dw) {
    fill(U, u + du), fill(Y, y + dy), fill(D, ydot + dd), fill(W, vhat + dw);
    EXPECT_TRUE(with.assemble(U, Y, D, c, 0.0, R, nullptr));
    return Eigen::VectorXd(values(R));
  };
  fill(U, u), fill(Y, y), fill(D, ydot), fill(W, vhat);
  ASSERT_TRUE(with.assemble(U, Y, D, c, 0.0, R, K));
  const Eigen::MatrixXd Kw = dense(K, N);
  ASSERT_TRUE(without.assemble(U, Y, D, c, 0.0, R, K));
  const Eigen::MatrixXd Ko = dense(K, N);

  // Node (1, 1, 1): on the interface, inside the box.
  const int a = 1 + 4 * (1 + 4 * 1);
  ASSERT_TRUE(moving[size_t(a)]);
  double worst_with = 0, worst_without = 0, scale = 0;
  for (int i = 0; i < 3; ++i) {
    const int col = 4 * a + i;
    const double eps = 1e-2;  // in vdot units: u moves by delta_u eps = 2.7e-8 cm
    Eigen::VectorXd e = Eigen::VectorXd::Zero(N);
    e[col] = eps;
    const Eigen::VectorXd fd = (residual(c.delta_u * e, c.delta * e, c.alpha_m * e, c.delta * e) -
                                residual(-c.delta_u * e, -c.delta * e, -c.alpha_m * e, -c.delta * e)) /
                               (2 * eps);
    scale = std::max(scale, fd.cwiseAbs().maxCoeff());
    worst_with = std::max(worst_with, (Kw.col(col) - fd).cwiseAbs().maxCoeff());
    worst_without = std::max(worst_without, (Ko.col(col) - fd).cwiseAbs().maxCoeff());
  }
  std::printf("interface node's columns against central differences: %.2e with the geometric columns, "
              "%.2e without, of %.2e\n", worst_with, worst_without, scale);
  EXPECT_LT(worst_with, 1e-5 * scale);
  EXPECT_GT(worst_without, 1e-3 * scale) << "the fluid's dependence on the node's motion should show";
}

}  // namespace
}  // namespace tunica::testing

