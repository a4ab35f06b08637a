// Dense copies of small PETSc objects, for comparing assembled systems in tests.
#pragma once
#include <gtest/gtest.h>
#include <petsc.h>

#include <Eigen/Dense>
#include <vector>

namespace tunica::testing {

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

}  // namespace tunica::testing
