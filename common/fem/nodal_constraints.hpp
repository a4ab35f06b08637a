// Homogeneous velocity constraints per node: the velocity (hence, starting
// from rest, the displacement) of a node is kept in a subspace. Fixed nodes
// lose all three directions, axially fixed ones one (the axis), radially
// sliding ones two (axial and circumferential).
//
// Each constrained node gets an orthonormal basis Q whose first
// n_constrained columns are the constrained directions. The assembly works
// in that basis at the node (K <- T^T K T, R <- T^T R, T = diag(Q, 1)), sets
// the constrained rows and columns to the identity and the residual entries
// to zero, so the increment has zero constrained components; it is turned
// back with x = Q x~ (skew boundary conditions, e.g. Hughes, The Finite
// Element Method, Sec. 1.16).
#pragma once
#include <Eigen/Core>
#include <Eigen/LU>

#include <vector>

namespace tunica::fem {

struct NodeBasis {
  Eigen::Matrix3d Q = Eigen::Matrix3d::Identity();
  int n_constrained = 0;
};

class NodalConstraints {
 public:
  explicit NodalConstraints(int n_nodes = 0) : index_(size_t(n_nodes), -1) {}
  /// Adds the constraint "velocity . direction = 0" at `node`; directions
  /// already implied by earlier ones (within 1e-8) are ignored.
  void constrain(int node, const Eigen::Vector3d& direction);
  void fix(int node);  ///< all three directions
  /// The basis of `node`, null for an unconstrained node.
  const NodeBasis* basis(int node) const {
    const int i = index_[size_t(node)];
    return i < 0 ? nullptr : &bases_[size_t(i)];
  }
  int n_nodes() const { return int(index_.size()); }
  /// Number of constrained directions over all nodes.
  long n_constrained() const;

 private:
  std::vector<int> index_;
  std::vector<NodeBasis> bases_;
};

}  // namespace tunica::fem
