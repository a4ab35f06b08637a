#include "geometry/bspline.hpp"

#include <Eigen/Dense>
#include <algorithm>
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

std::vector<double> basis_functions(const std::vector<double>& knots, int p, double t) {
  const int n = int(knots.size()) - p - 1;  // number of poles
  t = std::clamp(t, knots[size_t(p)], knots[size_t(n)]);
  // Cox-de Boor recursion from degree 0 up; the last span is closed at t = 1.
  std::vector<double> N(knots.size() - 1, 0.0);
  for (size_t i = 0; i + 1 < knots.size(); ++i)
    if ((t >= knots[i] && t < knots[i + 1]) || (t == knots[size_t(n)] && int(i) == n - 1))
      N[i] = 1.0;
  for (int d = 1; d <= p; ++d)
    for (size_t i = 0; i + d + 1 < knots.size(); ++i) {
      double v = 0;
      const double a = knots[i + d] - knots[i], b = knots[i + d + 1] - knots[i + 1];
      if (a > 0) v += (t - knots[i]) / a * N[i];
      if (b > 0) v += (knots[i + d + 1] - t) / b * N[i + 1];
      N[i] = v;
    }
  N.resize(size_t(n));
  return N;
}

Eigen::Vector3d ClampedBSpline::evaluate(double t) const {
  const auto N = basis_functions(knots, degree, t);
  Eigen::Vector3d x = Eigen::Vector3d::Zero();
  for (size_t i = 0; i < poles.size(); ++i) x += N[i] * poles[i];
  return x;
}

std::vector<double> averaged_knots(const std::vector<double>& params, int p) {
  const int n = int(params.size());
  std::vector<double> k(size_t(n + p + 1), 0.0);
  for (int i = n; i < n + p + 1; ++i) k[size_t(i)] = 1.0;
  for (int j = 1; j <= n - p - 1; ++j) {
    double s = 0;
    for (int i = j; i < j + p; ++i) s += params[size_t(i)];
    k[size_t(j + p)] = s / p;
  }
  return k;
}

namespace {

// The interpolation rows A(k, .) = N_.(u_k), B(k) = Q_k of the points.
void interpolation_rows(const std::vector<double>& knots, int degree, const std::vector<double>& u,
                        const std::vector<Eigen::Vector3d>& Q, Eigen::MatrixXd& A, Eigen::MatrixXd& B) {
  for (size_t k = 0; k < Q.size(); ++k) {
    const auto N = basis_functions(knots, degree, u[k]);
    for (int c = 0; c < A.cols(); ++c) A(long(k), c) = N[size_t(c)];
    B.row(long(k)) = Q[k].transpose();
  }
}

// The spline whose poles solve A P = B.
ClampedBSpline solved_spline(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const std::vector<double>& knots,
                             int degree) {
  const Eigen::MatrixXd P = A.partialPivLu().solve(B);
  ClampedBSpline b;
  b.degree = degree;
  b.knots = knots;
  for (long i = 0; i < P.rows(); ++i) b.poles.push_back(P.row(i).transpose());
  return b;
}

}  // namespace

ClampedBSpline interpolate_clamped(const std::vector<Eigen::Vector3d>& points,
                                   const std::vector<double>& params,
                                   const std::vector<double>& knots, int degree) {
  const int n = int(points.size());
  Eigen::MatrixXd A(n, n), Q(n, 3);
  interpolation_rows(knots, degree, params, points, A, Q);
  return solved_spline(A, Q, knots, degree);
}

ClampedBSpline interpolate_with_end_derivatives(const std::vector<Eigen::Vector3d>& Q,
                                                const std::vector<double>& u, int p) {
  const int n = int(Q.size()) - 1;  // data points Q_0..Q_n, poles P_0..P_{n+2}
  std::vector<double> knots(size_t(n + p + 4), 0.0);
  for (int i = n + 3; i < n + p + 4; ++i) knots[size_t(i)] = 1.0;
  for (int j = 1; j <= n - p + 2; ++j) {  // eq. 9.22
    double s = 0;
    for (int i = j - 1; i <= j + p - 2; ++i) s += u[size_t(std::clamp(i, 0, n))];
    knots[size_t(j + p)] = s / p;
  }
  const Eigen::Vector3d D0 = (Q[1] - Q[0]) / (u[1] - u[0]);
  const Eigen::Vector3d Dn = (Q[size_t(n)] - Q[size_t(n - 1)]) / (u[size_t(n)] - u[size_t(n - 1)]);
  const int m = n + 3;
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(m, m), B(m, 3);
  interpolation_rows(knots, p, u, Q, A, B);
  // Clamped ends: C'(0) = p / u_{p+1} (P_1 - P_0), C'(1) = p / (1 - u_{m-1}) (P_{m-1} - P_{m-2}).
  const double a = p / knots[size_t(p + 1)], b = p / (1.0 - knots[size_t(m - 1)]);
  A(n + 1, 0) = -a, A(n + 1, 1) = a, B.row(n + 1) = D0.transpose();
  A(n + 2, m - 2) = -b, A(n + 2, m - 1) = b, B.row(n + 2) = Dn.transpose();
  return solved_spline(A, B, knots, p);
}

ClampedBSpline interpolate_catmull_rom(const std::vector<Eigen::Vector3d>& Q) {
  const size_t K = Q.size();
  ClampedBSpline c;
  c.degree = 3;
  c.knots.assign(4, 0.0);
  for (size_t k = 1; k + 1 < K; ++k) c.knots.insert(c.knots.end(), 2, double(k) / double(K - 1));
  c.knots.insert(c.knots.end(), 4, 1.0);
  // Tangents per unit of the point index; on a span of parameter length
  // 1/(K-1) the Bezier poles beside Q_k are Q_k -+ T_k / 3. With double knots
  // these are the B-spline poles (the shared Bezier pole Q_k, their midpoint,
  // drops out).
  auto tangent = [&](size_t k) -> Eigen::Vector3d {
    if (k == 0) return Q[1] - Q[0];
    if (k == K - 1) return Q[K - 1] - Q[K - 2];
    return 0.5 * (Q[k + 1] - Q[k - 1]);
  };
  c.poles.push_back(Q[0]);
  c.poles.push_back(Q[0] + tangent(0) / 3);
  for (size_t k = 1; k + 1 < K; ++k) {
    c.poles.push_back(Q[k] - tangent(k) / 3);
    c.poles.push_back(Q[k] + tangent(k) / 3);
  }
  c.poles.push_back(Q[K - 1] - tangent(K - 1) / 3);
  c.poles.push_back(Q[K - 1]);
  return c;
}

ClampedBSpline insert_knot(const ClampedBSpline& c, double t) {
  const int p = c.degree;
  int k = p;  // span: knots[k] <= t < knots[k+1]
  while (k + 1 < int(c.knots.size()) - p - 1 && c.knots[size_t(k + 1)] <= t) ++k;
  ClampedBSpline out;
  out.degree = p;
  out.knots = c.knots;
  out.knots.insert(out.knots.begin() + k + 1, t);
  for (int i = 0; i <= int(c.poles.size()); ++i) {
    if (i <= k - p) out.poles.push_back(c.poles[size_t(i)]);
    else if (i > k) out.poles.push_back(c.poles[size_t(i - 1)]);
    else {
      const double a = (t - c.knots[size_t(i)]) / (c.knots[size_t(i + p)] - c.knots[size_t(i)]);
      out.poles.push_back((1 - a) * c.poles[size_t(i - 1)] + a * c.poles[size_t(i)]);
    }
  }
  return out;
}

}  // namespace tunica::geometry
