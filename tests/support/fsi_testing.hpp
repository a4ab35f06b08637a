// Shared by the FSI tests: a two-region box mesh (fluid below, wall above),
// PETSc set up by the tests that use it (use_petsc), dense copies of PETSc objects.
#pragma once
#include <gtest/gtest.h>
#include <petsc.h>

#include <Eigen/Dense>
#include <random>
#include <vector>

#include "box_mesh.hpp"
#include "petsc_testing.hpp"
#include "fem/petsc.hpp"
#include "data/tet_mesh.hpp"

namespace tunica::testing {

/// PETSc for the tests that use it in-process, initialized by the first
/// that calls this and finalized after the last test. Not at start-up: a
/// binary that also starts `mpirun` children (test_solver) must not hold an
/// initialized MPI when it does (Open MPI's singleton environment reaches the
/// child mpirun, which then exits 1 without a word).
inline void use_petsc() {
  PetscBool up;
  PetscInitialized(&up);
  if (!up) ASSERT_EQ(PetscInitializeNoArguments(), 0);
}

class FsiPetscEnvironment : public ::testing::Environment {
 public:
  void TearDown() override {
    PetscBool up;
    PetscInitialized(&up);
    if (up) PetscFinalize();
  }
};
/// Registered once per binary (an inline variable).
inline const auto* const kFsiPetsc = ::testing::AddGlobalTestEnvironment(new FsiPetscEnvironment);

// n x n x 2 cubes of side h (Kuhn tetrahedra); layer k = 0 fluid, k = 1 wall.
// Faces: interface (z = h), wall_side (x = 0 in the wall layer), inlet (z = 0).
inline data::TetMesh two_layer_box(int n, double h) {
  const KuhnBox b{n, n, 2};
  data::TetMesh m = kuhn_box(b, h, {"fluid", "wall"}, [](int k) { return k; });
  m.file = "two-layer-box";
  auto id = [&](int i, int j, int k) { return b.id(i, j, k); };
  for (int a = 0; a < n; ++a)
    for (int c = 0; c < n; ++c) {
      m.faces["interface"].push_back({id(a, c, 1), id(a + 1, c, 1), id(a + 1, c + 1, 1)});
      m.faces["interface"].push_back({id(a, c, 1), id(a, c + 1, 1), id(a + 1, c + 1, 1)});
      m.faces["inlet"].push_back({id(a, c, 0), id(a + 1, c, 0), id(a + 1, c + 1, 0)});
      m.faces["inlet"].push_back({id(a, c, 0), id(a, c + 1, 0), id(a + 1, c + 1, 0)});
    }
  for (int j = 0; j < n; ++j) {  // x = 0, 1 <= k <= 2: the Kuhn split's diagonal (0,j,1)-(0,j+1,2)
    m.faces["wall_side"].push_back({id(0, j, 1), id(0, j + 1, 1), id(0, j + 1, 2)});
    m.faces["wall_side"].push_back({id(0, j, 1), id(0, j, 2), id(0, j + 1, 2)});
  }
  return m;
}

/// A random stage state over n nodes, 4 values each (v or u, then p):
/// displacements up to `u_scale`, velocities 5, rates 50, pressures 1e3 and
/// their rates 1e4 (the tangent and assembly tests' state).
struct StageValues {
  Eigen::VectorXd u, y, ydot;
};
inline StageValues random_stage(int n_nodes, unsigned seed, double u_scale) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> r(-1, 1);
  const int N = 4 * n_nodes;
  StageValues s{Eigen::VectorXd(N), Eigen::VectorXd(N), Eigen::VectorXd(N)};
  for (int i = 0; i < N; ++i) {
    const bool p = i % 4 == 3;
    s.u[i] = p ? 0 : u_scale * r(rng);
    s.y[i] = p ? 1e3 * r(rng) : 5 * r(rng);
    s.ydot[i] = p ? 1e4 * r(rng) : 50 * r(rng);
  }
  return s;
}

inline void fill(Vec x, const Eigen::VectorXd& values) {
  PetscScalar* a;
  VecGetArray(x, &a);
  for (Eigen::Index i = 0; i < values.size(); ++i) a[i] = values[i];
  VecRestoreArray(x, &a);
  fem::update_ghosts(x);
}

}  // namespace tunica::testing
