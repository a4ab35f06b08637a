#include "fiber/stress_basis.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <stdexcept>

namespace tunica::fiber {

LocalBasis principal_basis(const Mat3& sigma, const LocalBasis& reference) {
  const Eigen::SelfAdjointEigenSolver<Mat3> eig(0.5 * (sigma + sigma.transpose()));
  const Mat3 v = eig.eigenvectors();  // columns, eigenvalues ascending: min, mid, max
  LocalBasis b;
  b.e_r = v.col(0).normalized();
  if (b.e_r.dot(reference.e_r) < 0) b.e_r = -b.e_r;
  b.e_a = v.col(1).normalized();
  if (b.e_a.dot(reference.e_a) < 0) b.e_a = -b.e_a;
  b.e_a = (b.e_a - b.e_a.dot(b.e_r) * b.e_r).normalized();  // orthogonal to round-off
  b.e_c = b.e_a.cross(b.e_r);
  return b;
}

}  // namespace tunica::fiber
