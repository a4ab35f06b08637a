// The in-place insertion of element blocks (fem/direct_insertion.hpp): an
// assembly into a matrix whose pattern is set (the second and later ones of
// a Newton solve) gives, entry for entry, the matrix MatSetValuesBlocked
// builds on a fresh one, on a box of fluid under wall with a fixed node, a
// follower pressure and interface twins (whose elements keep scalar
// insertion); and a matrix that is not yet assembled is left to
// MatSetValues. Two ranks (the off-diagonal part, rows through the stash)
// are checked by the solver's two-rank runs (tests/solver, tests/scene).
#include <gtest/gtest.h>

#include <memory>

#include "../support/fsi_testing.hpp"
#include "fem/assembly.hpp"
#include "fem/direct_insertion.hpp"
#include "fem/face_kernels.hpp"
#include "fem/fluid_kernel.hpp"
#include "fem/interface_split.hpp"
#include "fem/solid_kernel.hpp"
#include "material/neo_hookean.hpp"

namespace tunica::testing {
namespace {

using namespace tunica::fem;

Eigen::MatrixXd dense(Mat K) {
  PetscInt n = 0;
  TUNICA_PETSC(MatGetSize(K, &n, nullptr));
  Eigen::MatrixXd D = Eigen::MatrixXd::Zero(n, n);
  for (PetscInt r = 0; r < n; ++r) {
    PetscInt nc = 0;
    const PetscInt* cols;
    const PetscScalar* vals;
    TUNICA_PETSC(MatGetRow(K, r, &nc, &cols, &vals));
    for (PetscInt k = 0; k < nc; ++k) D(r, cols[k]) = vals[k];
    TUNICA_PETSC(MatRestoreRow(K, r, &nc, &cols, &vals));
  }
  return D;
}

void expect_in_place_equals_fresh(bool twins) {
  const data::TetMesh box = two_layer_box(3, 0.1);
  const InterfaceSplit split = split_interface_pressure(box);
  const data::TetMesh& mesh = twins ? split.mesh : box;
  const PartitionedMesh pm = twins ? PartitionedMesh(mesh, PETSC_COMM_SELF, split.velocity_node)
                                   : PartitionedMesh(mesh, PETSC_COMM_SELF);
  const material::NewtonianFluid blood(1.06, 0.04);
  const FluidKernel fluid(blood);
  const material::MixedSolid wall(std::make_unique<material::NeoHookean>(4e5),
                                  std::make_unique<material::SimoTaylorVolumetric>(1.2, 5e6));
  const SolidKernel solid(wall);
  const FollowerPressure load(1.3e4, [](double) { return 1.0; });
  NodalConstraints constraints(int(mesh.nodes.size()));
  constraints.fix(1 + 4 * 4);
  const Assembler A(pm, {&fluid, &solid}, {{"wall_side", &load}}, constraints, nullptr);

  const StageValues v = random_stage(int(mesh.nodes.size()), 5, 1e-3);
  PetscVec U = A.create_vector(), Y = A.create_vector(), D = A.create_vector(), R = A.create_vector();
  fill(U, v.u), fill(Y, v.y), fill(D, v.ydot);
  const StageCoefficients c{1.5, 2e-3, 2.7e-6, true, 2e-3};

  PetscMat fresh = A.create_matrix(), reused = A.create_matrix();
  {  // not yet assembled: nothing is taken
    const DirectInsertion none(fresh, 0, pm.n_owned());
    EXPECT_FALSE(none.active());
  }
  ASSERT_TRUE(A.assemble(U, Y, D, c, 0.0, R, fresh));
  // `reused` gets its pattern from an assembly at another state, then the one compared.
  fill(Y, Eigen::VectorXd(2 * v.y));
  ASSERT_TRUE(A.assemble(U, Y, D, c, 0.0, R, reused));
  {
    const DirectInsertion in_place(reused, 0, pm.n_owned());
    EXPECT_TRUE(in_place.active());
  }
  fill(Y, v.y);
  ASSERT_TRUE(A.assemble(U, Y, D, c, 0.0, R, reused));
  const Eigen::MatrixXd Kf = dense(fresh), Kr = dense(reused);
  EXPECT_GT(Kf.cwiseAbs().maxCoeff(), 0);
  EXPECT_EQ((Kf - Kr).cwiseAbs().maxCoeff(), 0.0) << "largest entry " << Kf.cwiseAbs().maxCoeff();
}

TEST(DirectInsertion, AnAssemblyInPlaceIsTheFreshMatrixEntryForEntry) {
  use_petsc();
  expect_in_place_equals_fresh(false);
}

TEST(DirectInsertion, WithInterfaceTwinsToo) {
  use_petsc();
  expect_in_place_equals_fresh(true);
}

}  // namespace
}  // namespace tunica::testing
