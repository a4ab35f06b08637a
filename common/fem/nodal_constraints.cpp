#include "fem/nodal_constraints.hpp"

#include <cmath>

namespace tunica::fem {

namespace {
// Completes the orthonormal columns [0, k) of Q to a right-handed basis.
void complete_basis(Eigen::Matrix3d& Q, int k) {
  for (int c = k; c < 3; ++c) {
    // The coordinate axis least aligned with the columns so far, orthogonalized.
    Eigen::Vector3d best = Eigen::Vector3d::Zero();
    for (int axis = 0; axis < 3; ++axis) {
      Eigen::Vector3d e = Eigen::Vector3d::Unit(axis);
      for (int j = 0; j < c; ++j) e -= e.dot(Q.col(j)) * Q.col(j);
      if (e.norm() > best.norm()) best = e;
    }
    Q.col(c) = best.normalized();
  }
  if (Q.determinant() < 0) Q.col(2) = -Q.col(2);
}
}  // namespace

void NodalConstraints::constrain(int node, const Eigen::Vector3d& direction) {
  int& i = index_[size_t(node)];
  if (i < 0) {
    i = int(bases_.size());
    bases_.emplace_back();
  }
  NodeBasis& b = bases_[size_t(i)];
  if (b.n_constrained == 3) return;
  Eigen::Vector3d d = direction.normalized();
  for (int j = 0; j < b.n_constrained; ++j) d -= d.dot(b.Q.col(j)) * b.Q.col(j);
  if (!(d.norm() > 1e-8)) return;
  b.Q.col(b.n_constrained++) = d.normalized();
  complete_basis(b.Q, b.n_constrained);
  if (b.n_constrained == 3) b.Q.setIdentity();  // fixed: any basis will do
}

void NodalConstraints::fix(int node) {
  for (int axis = 0; axis < 3; ++axis) constrain(node, Eigen::Vector3d::Unit(axis));
}

long NodalConstraints::n_constrained() const {
  long n = 0;
  for (const auto& b : bases_) n += b.n_constrained;
  return n;
}

}  // namespace tunica::fem
