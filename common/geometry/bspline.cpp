#include "geometry/bspline.hpp"

#include <Eigen/Dense>
#include <cmath>

namespace tunica::geometry {

Eigen::Vector3d PeriodicBSpline::evaluate(double t) const {
  // Uniform cubic: on span j, with local u in [0,1), the curve is a blend of
  // poles j-1, j, j+1, j+2; the interpolation condition then holds at u = 0
  // of span i: C(i/n) = (P_{i-1} + 4 P_i + P_{i+1}) / 6.
  const int n = int(poles.size());
  double s = t * n;
  s -= std::floor(s / n) * n;
  const int j = int(std::floor(s)) % n;
  const double u = s - std::floor(s);
  const double b0 = (1 - u) * (1 - u) * (1 - u) / 6;
  const double b1 = (3 * u * u * u - 6 * u * u + 4) / 6;
  const double b2 = (-3 * u * u * u + 3 * u * u + 3 * u + 1) / 6;
  const double b3 = u * u * u / 6;
  auto P = [&](int i) { return poles[size_t(((i % n) + n) % n)]; };
  return b0 * P(j - 1) + b1 * P(j) + b2 * P(j + 1) + b3 * P(j + 2);
}

PeriodicBSpline interpolate_periodic(const std::vector<Eigen::Vector3d>& points) {
  const int n = int(points.size());
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(n, n);
  Eigen::MatrixXd Q(n, 3);
  for (int i = 0; i < n; ++i) {
    A(i, (i - 1 + n) % n) += 1.0 / 6;
    A(i, i) += 4.0 / 6;
    A(i, (i + 1) % n) += 1.0 / 6;
    Q.row(i) = points[size_t(i)].transpose();
  }
  // The cyclic matrix is strictly diagonally dominant: LU without pivoting issues.
  const Eigen::MatrixXd P = A.partialPivLu().solve(Q);
  PeriodicBSpline c;
  for (int i = 0; i < n; ++i) c.poles.push_back(P.row(i).transpose());
  return c;
}

}  // namespace tunica::geometry
