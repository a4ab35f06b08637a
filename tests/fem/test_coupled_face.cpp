// Outlet face terms (formulation.md 5): the backflow stabilization kernel and
// the Assembler's flux-coupled faces (traction -P(Q) n, Q the face's flux,
// rank-one tangent as a dense block), both against central differences of
// the residual; the coupled face through the whole assembly path: PETSc
// matrix preallocation, nodal constraints (fixed and skew), the face flux.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <random>

#include "../support/box_mesh.hpp"
#include "../support/petsc_testing.hpp"
#include "fem/assembly.hpp"
#include "fem/face_kernels.hpp"
#include "fem/partitioned_mesh.hpp"

namespace tunica::fem {
namespace {

using testing::dense;
using testing::values;

// PETSc for the assembly tests of this binary, finalized after all tests.
class PetscEnvironment : public ::testing::Environment {
 public:
  static void ensure() {
    PetscBool up = PETSC_FALSE;
    PetscInitialized(&up);
    if (!up) ASSERT_EQ(PetscInitializeNoArguments(), 0);
  }
  void TearDown() override {
    PetscBool up = PETSC_FALSE;
    PetscInitialized(&up);
    if (up) PetscFinalize();
  }
};
const auto* const kPetsc = ::testing::AddGlobalTestEnvironment(new PetscEnvironment);

TEST(fem_face_kernels, backflow_stabilization) {
  const double rho = 1.06, beta = 0.2;
  BackflowStabilization bf(rho, beta);
  FaceState s;
  s.X << 0, 0.1, 0.02, 0, 0.01, 0.09, 0.01, 0.02, 0.03;
  s.u.setZero();
  const Vec3 n = tri_unit_normal(s.X);
  // Inflow at node 0, outflow at nodes 1 and 2: some quadrature points see
  // backflow, others not (away from the switch v.n = 0).
  s.v.col(0) = -20 * n + Vec3(3, -1, 2);
  s.v.col(1) = 15 * n + Vec3(-2, 4, 1);
  s.v.col(2) = -6 * n + Vec3(1, 1, -3);
  StageCoefficients c{1.5, 2e-3, 0, true, 2e-3};
  FaceVector R = FaceVector::Zero();
  FaceMatrix K = FaceMatrix::Zero();
  bf.evaluate(s, c, R, &K);
  // The residual written out at the 3 points (barycentric 2/3, 1/6, 1/6), weights A/3.
  FaceVector expected = FaceVector::Zero();
  const double area = tri_area(s.X);
  const double bary[3][3] = {{2.0 / 3, 1.0 / 6, 1.0 / 6}, {1.0 / 6, 2.0 / 3, 1.0 / 6}, {1.0 / 6, 1.0 / 6, 2.0 / 3}};
  int backflow_points = 0;
  for (const auto& L : bary) {
    const Vec3 v = L[0] * s.v.col(0) + L[1] * s.v.col(1) + L[2] * s.v.col(2);
    const double vn = std::min(v.dot(n), 0.0);
    backflow_points += vn < 0;
    for (int A = 0; A < 3; ++A) expected.segment<3>(4 * A) -= area / 3 * beta * rho * L[A] * vn * v;
  }
  EXPECT_GT(backflow_points, 0);
  EXPECT_LT(backflow_points, 3);
  EXPECT_LE((R - expected).norm(), 1e-12 * expected.norm());
  for (int k = 0; k < 12; ++k) {
    if (k % 4 == 3) {
      EXPECT_EQ(K.col(k).norm(), 0.0);
      continue;
    }
    const double eps = 1e-5;
    FaceState sp = s, sm = s;
    sp.v(k % 4, k / 4) += eps;
    sm.v(k % 4, k / 4) -= eps;
    FaceVector Rp = FaceVector::Zero(), Rm = FaceVector::Zero();
    bf.evaluate(sp, c, Rp, nullptr);
    bf.evaluate(sm, c, Rm, nullptr);
    EXPECT_LE((K.col(k) - c.delta * (Rp - Rm) / (2 * eps)).norm(), 1e-8 * K.norm()) << "column " << k;
  }
  // Pure outflow: nothing.
  FaceState out = s;
  for (int a = 0; a < 3; ++a) out.v.col(a) = 10 * n;
  R.setZero();
  bf.evaluate(out, c, R, nullptr);
  EXPECT_EQ(R.norm(), 0.0);
}

// P(Q) = P0 + R1 Q + R3 Q^3: nonlinear, so dP/dQ must be taken at the iterate.
class CubicCoupling : public FluxCoupling {
 public:
  void pressure(double Q, double, double& P, double& dP_dQ) const override {
    P = 50 + 3000 * Q + 2e6 * Q * Q * Q;
    dP_dQ = 3000 + 6e6 * Q * Q;
    last_Q = Q;
  }
  mutable double last_Q = 0;
};

// The cube [0, L]^3 of 2x2x2 cells, 6 Kuhn tetrahedra each; face `outlet` at z = L.
data::TetMesh cube_mesh(double L) {
  const testing::KuhnBox b{2, 2, 2};
  data::TetMesh m = testing::kuhn_box(b, 0.5 * L, {"fluid"}, [](int) { return 0; });
  m.file = "cube";
  for (int j = 0; j < 2; ++j)
    for (int i = 0; i < 2; ++i) {
      m.faces["outlet"].push_back({b.id(i, j, 2), b.id(i + 1, j, 2), b.id(i + 1, j + 1, 2)});
      m.faces["outlet"].push_back({b.id(i, j, 2), b.id(i, j + 1, 2), b.id(i + 1, j + 1, 2)});
    }
  return m;
}

void set_velocity(Vec y, const std::vector<Vec3>& v) {
  PetscScalar* a;
  VecGetArray(y, &a);
  for (size_t i = 0; i < v.size(); ++i)
    for (int c = 0; c < 3; ++c) a[4 * i + size_t(c)] = v[i][c];
  VecRestoreArray(y, &a);
  update_ghosts(y);
}

TEST(fem_coupled_face, tangent_matches_finite_differences_through_the_assembly) {
  PetscEnvironment::ensure();
  const double L = 0.1;
  const data::TetMesh mesh = cube_mesh(L);
  const PartitionedMesh pm(mesh, PETSC_COMM_SELF);
  ASSERT_EQ(pm.faces("outlet").size(), 8u);
  NodalConstraints constraints(pm.n_nodes());
  std::vector<int> fixed, skew;
  for (int v = 0; v < pm.n_nodes(); ++v) {
    if (mesh.nodes[size_t(v)].x() < 1e-12) constraints.fix(v), fixed.push_back(v);  // a wall x = 0
    if ((mesh.nodes[size_t(v)] - Vec3(L, 0.5 * L, L)).norm() < 1e-12) {
      constraints.constrain(v, Vec3(1, 1, 0).normalized());  // a skew (sliding) rim node
      skew.push_back(v);
    }
  }
  ASSERT_EQ(skew.size(), 1u);
  const CubicCoupling coupling;
  const BackflowStabilization backflow(1.06, 0.2);
  const std::vector<const VolumeKernel*> kernels(1, nullptr);  // the face terms alone

  for (bool with_backflow : {false, true}) {
    std::vector<FaceLoad> loads;
    if (with_backflow) loads.push_back({"outlet", &backflow});
    const Assembler assembler(pm, kernels, loads, constraints, nullptr, {{"outlet", &coupling}});
    PetscVec u = assembler.create_vector(), y = assembler.create_vector(), ydot = assembler.create_vector(),
             R = assembler.create_vector(), Rp = assembler.create_vector(), Rm = assembler.create_vector();
    PetscMat K = assembler.create_matrix();
    // Uniform axial flow first: Q = w L^2 exactly.
    std::vector<Vec3> v(size_t(pm.n_nodes()), Vec3(0, 0, 3.0));
    set_velocity(y, v);
    const StageCoefficients c{1.5, 2e-3, 0, true, 2e-3};
    ASSERT_TRUE(assembler.assemble(u, y, ydot, c, 0.0, R, K));
    EXPECT_NEAR(coupling.last_Q, 3.0 * L * L, 1e-15);
    // A random field with backflow over part of the face.
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> r(-1, 1);
    for (auto& w : v) w = Vec3(2 * r(rng), 2 * r(rng), 1 + 4 * r(rng));
    set_velocity(y, v);
    ASSERT_TRUE(assembler.assemble(u, y, ydot, c, 0.0, R, K));
    const int n = 4 * pm.n_nodes();
    const Eigen::MatrixXd Kd = dense(K, n);
    double worst = 0, scale = 0;
    int checked = 0;
    for (int node = 0; node < pm.n_nodes(); ++node) {
      const NodeBasis* b = constraints.basis(node);
      for (int comp = 0; comp < 3; ++comp) {
        if (b && comp < b->n_constrained) continue;  // identity column
        const Vec3 d = b ? Vec3(b->Q.col(comp)) : Vec3::Unit(comp);
        const double eps = 1e-4;
        std::vector<Vec3> vp = v, vm = v;
        vp[size_t(node)] += eps * d;
        vm[size_t(node)] -= eps * d;
        set_velocity(y, vp);
        ASSERT_TRUE(assembler.assemble(u, y, ydot, c, 0.0, Rp, nullptr));
        set_velocity(y, vm);
        ASSERT_TRUE(assembler.assemble(u, y, ydot, c, 0.0, Rm, nullptr));
        const Eigen::VectorXd fd = c.delta * (values(Rp) - values(Rm)) / (2 * eps);
        worst = std::max(worst, (Kd.col(4 * node + comp) - fd).cwiseAbs().maxCoeff());
        scale = std::max(scale, Kd.col(4 * node + comp).cwiseAbs().maxCoeff());
        ++checked;
      }
    }
    std::printf("coupled face%s: %d columns, max |K - FD| = %.3e of max |K| = %.3e\n",
                with_backflow ? " + backflow" : "", checked, worst, scale);
    EXPECT_GT(scale, 0.0);
    EXPECT_LE(worst, 1e-6 * scale);
    // The coupling reaches nodes that share no element: (L/2, 0, L) and (L/2, L, L).
    auto node_at = [&](double x, double yy, double z) {
      for (int k = 0; k < pm.n_nodes(); ++k)
        if ((mesh.nodes[size_t(k)] - Vec3(x, yy, z)).norm() < 1e-12) return k;
      return -1;
    };
    const int a = node_at(0.5 * L, 0, L), bnode = node_at(0.5 * L, L, L);
    EXPECT_GT(std::abs(Kd(4 * a + 2, 4 * bnode + 2)), 0.0);
    // Constrained rows and columns: identity.
    for (int f : fixed)
      for (int comp = 0; comp < 3; ++comp) {
        EXPECT_EQ(Kd(4 * f + comp, 4 * f + comp), 1.0);
        EXPECT_EQ(Kd.row(4 * f + comp).cwiseAbs().sum(), 1.0);
        EXPECT_EQ(Kd.col(4 * f + comp).cwiseAbs().sum(), 1.0);
      }
  }
}

// Left out of the matrix (the block preconditioner's sparse tangent): the
// residual is the same to the last bit, K is the dense-block K less exactly
// the rank-one term delta dP/dQ b b^T, and no entry couples nodes that share
// no element.
TEST(fem_coupled_face, the_rank_one_tangent_can_be_left_out_of_the_matrix) {
  PetscEnvironment::ensure();
  const double L = 0.1;
  const data::TetMesh mesh = cube_mesh(L);
  const PartitionedMesh pm(mesh, PETSC_COMM_SELF);
  NodalConstraints constraints(pm.n_nodes());
  const CubicCoupling coupling;
  const BackflowStabilization backflow(1.06, 0.2);
  const std::vector<const VolumeKernel*> kernels(1, nullptr);
  Assembler dense_tangent(pm, kernels, {{"outlet", &backflow}}, constraints, nullptr, {{"outlet", &coupling}});
  Assembler sparse_tangent(pm, kernels, {{"outlet", &backflow}}, constraints, nullptr, {{"outlet", &coupling}});
  sparse_tangent.set_coupled_tangent(false);
  PetscVec u = dense_tangent.create_vector(), y = dense_tangent.create_vector(), ydot = dense_tangent.create_vector(),
           R1 = dense_tangent.create_vector(), R2 = dense_tangent.create_vector();
  PetscMat K1 = dense_tangent.create_matrix(), K2 = sparse_tangent.create_matrix();
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> r(-1, 1);
  std::vector<Vec3> v(size_t(pm.n_nodes()));
  for (auto& w : v) w = Vec3(r(rng), r(rng), 2 + r(rng));
  set_velocity(y, v);
  const StageCoefficients c{1.5, 2e-3, 0, true, 2e-3};
  ASSERT_TRUE(dense_tangent.assemble(u, y, ydot, c, 0.0, R1, K1));
  const double Q = coupling.last_Q;
  ASSERT_TRUE(sparse_tangent.assemble(u, y, ydot, c, 0.0, R2, K2));
  EXPECT_EQ(values(R1), values(R2));
  double P = 0, dP_dQ = 0;
  coupling.pressure(Q, 0.0, P, dP_dQ);
  const int n = 4 * pm.n_nodes();
  Eigen::VectorXd b = Eigen::VectorXd::Zero(n);  // int N_A n dA over the outlet (z = L: n = e_z)
  for (const auto& t : mesh.faces.at("outlet")) {
    const Vec3 an = (mesh.nodes[size_t(t[1])] - mesh.nodes[size_t(t[0])])
                        .cross(mesh.nodes[size_t(t[2])] - mesh.nodes[size_t(t[0])]) / 6.0;
    for (int node : t) b.segment<3>(4 * node) += an.z() > 0 ? an : Vec3(-an);
  }
  const Eigen::MatrixXd difference = dense(K1, n) - dense(K2, n) - c.delta * dP_dQ * b * b.transpose();
  std::printf("coupled face left out: |K_dense - K_sparse - delta dP/dQ b b^T| = %.3e of |K_dense| = %.3e\n",
              difference.cwiseAbs().maxCoeff(), dense(K1, n).cwiseAbs().maxCoeff());
  EXPECT_LE(difference.cwiseAbs().maxCoeff(), 1e-12 * dense(K1, n).cwiseAbs().maxCoeff());
  PetscInt nz_dense = 0, nz_sparse = 0;
  MatInfo info;
  MatGetInfo(K1, MAT_LOCAL, &info);
  nz_dense = PetscInt(info.nz_allocated);
  MatGetInfo(K2, MAT_LOCAL, &info);
  nz_sparse = PetscInt(info.nz_allocated);
  EXPECT_LT(nz_sparse, nz_dense) << "the dense block is not even preallocated";
}

}  // namespace
}  // namespace tunica::fem
