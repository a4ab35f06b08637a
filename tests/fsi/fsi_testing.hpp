// Shared by the FSI tests: a two-region box mesh (fluid below, wall above),
// PETSc set up once per test binary, dense copies of PETSc objects.
#pragma once
#include <gtest/gtest.h>
#include <petsc.h>

#include <Eigen/Dense>
#include <vector>

#include "fem/petsc.hpp"
#include "io/msh_reader.hpp"

namespace tunica::testing {

class FsiPetscEnvironment : public ::testing::Environment {
 public:
  void SetUp() override {
    PetscBool up;
    PetscInitialized(&up);
    if (!up) ASSERT_EQ(PetscInitializeNoArguments(), 0);
  }
  void TearDown() override { PetscFinalize(); }
};
/// Registered once per binary (an inline variable).
inline const auto* const kFsiPetsc = ::testing::AddGlobalTestEnvironment(new FsiPetscEnvironment);

// n x n x 2 cubes of side h, six tetrahedra each; layer k = 0 fluid, k = 1 wall.
// Faces: interface (z = h), wall_side (x = 0 in the wall layer), inlet (z = 0).
inline io::MshMesh two_layer_box(int n, double h) {
  io::MshMesh m;
  m.file = "two-layer-box";
  auto id = [n](int i, int j, int k) { return i + (n + 1) * (j + (n + 1) * k); };
  for (int k = 0; k <= 2; ++k)
    for (int j = 0; j <= n; ++j)
      for (int i = 0; i <= n; ++i) m.nodes.emplace_back(h * i, h * j, h * k);
  const int perms[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
  for (int k = 0; k < 2; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i)
        for (const auto& p : perms) {
          int c[3] = {i, j, k};
          std::array<int, 4> t;
          t[0] = id(c[0], c[1], c[2]);
          for (int s = 0; s < 3; ++s) {
            ++c[p[s]];
            t[size_t(s + 1)] = id(c[0], c[1], c[2]);
          }
          const auto& X = m.nodes;
          if ((X[size_t(t[1])] - X[size_t(t[0])]).cross(X[size_t(t[2])] - X[size_t(t[0])]).dot(X[size_t(t[3])] - X[size_t(t[0])]) < 0)
            std::swap(t[2], t[3]);  // positive volume
          m.tets.push_back(t);
          m.tet_region.push_back(k);
        }
  m.region_names = {"fluid", "wall"};
  m.region_tags = {1, 2};
  for (int a = 0; a < n; ++a)
    for (int b = 0; b < n; ++b) {
      m.faces["interface"].push_back({id(a, b, 1), id(a + 1, b, 1), id(a + 1, b + 1, 1)});
      m.faces["interface"].push_back({id(a, b, 1), id(a, b + 1, 1), id(a + 1, b + 1, 1)});
      m.faces["inlet"].push_back({id(a, b, 0), id(a + 1, b, 0), id(a + 1, b + 1, 0)});
      m.faces["inlet"].push_back({id(a, b, 0), id(a, b + 1, 0), id(a + 1, b + 1, 0)});
    }
  for (int j = 0; j < n; ++j) {  // x = 0, 1 <= k <= 2: the Kuhn split's diagonal (0,j,1)-(0,j+1,2)
    m.faces["wall_side"].push_back({id(0, j, 1), id(0, j + 1, 1), id(0, j + 1, 2)});
    m.faces["wall_side"].push_back({id(0, j, 1), id(0, j, 2), id(0, j + 1, 2)});
  }
  for (size_t v = 0; v < m.nodes.size(); ++v) m.original_node.push_back(int(v)), m.node_tags.push_back(v + 1);
  m.n_original_nodes = m.nodes.size();
  return m;
}

inline Eigen::MatrixXd dense(Mat K, int n) {
  std::vector<PetscInt> idx(static_cast<size_t>(n));
  for (int i = 0; i < n; ++i) idx[size_t(i)] = i;
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> D(n, n);
  EXPECT_EQ(MatGetValues(K, n, idx.data(), n, idx.data(), D.data()), 0);
  return D;
}

inline Eigen::VectorXd values(Vec R) {
  PetscInt n;
  VecGetLocalSize(R, &n);
  const PetscScalar* r;
  VecGetArrayRead(R, &r);
  Eigen::VectorXd out = Eigen::Map<const Eigen::VectorXd>(r, n);
  VecRestoreArrayRead(R, &r);
  return out;
}

inline void fill(Vec x, const Eigen::VectorXd& values) {
  PetscScalar* a;
  VecGetArray(x, &a);
  for (Eigen::Index i = 0; i < values.size(); ++i) a[i] = values[i];
  VecRestoreArray(x, &a);
  fem::update_ghosts(x);
}

}  // namespace tunica::testing
