#include "fem/face_kernels.hpp"
#include "core/constants.hpp"

#include <cmath>

#include "fem/quadrature.hpp"

namespace tunica::fem {

namespace {
// [d]_x, the matrix of w -> d x w.
Mat3 cross_matrix(const Vec3& d) {
  Mat3 m;
  m << 0, -d.z(), d.y(), d.z(), 0, -d.x(), -d.y(), d.x(), 0;
  return m;
}
}  // namespace

void FollowerPressure::evaluate(const FaceState& s, const StageCoefficients& c, FaceVector& R,
                                FaceMatrix* K) const {
  const double P = pressure(s.time);
  double Pn[3], sum = 0;
  for (int A = 0; A < 3; ++A) sum += Pn[A] = nodal_.empty() ? P : P * nodal_[size_t(s.nodes[size_t(A)])];
  const TriNodes x = s.X + s.u;
  const Vec3 a = tri_area_normal(x);
  for (int A = 0; A < 3; ++A) R.segment<3>(4 * A) += (Pn[A] + sum) / 12.0 * a;
  if (!K || !geometric_tangent_) return;
  for (int B = 0; B < 3; ++B) {
    const Vec3 d = x.col((B + 1) % 3) - x.col((B + 2) % 3);
    const Mat3 da_dxB = -0.5 * cross_matrix(d);
    for (int A = 0; A < 3; ++A) K->block<3, 3>(4 * A, 4 * B) += c.delta_u * (Pn[A] + sum) / 12.0 * da_dxB;
  }
}

void RobinSupport::evaluate(const FaceState& s, const StageCoefficients& c, FaceVector& R,
                            FaceMatrix* K) const {
  const double area = tri_area(s.X);
  for (int A = 0; A < 3; ++A)
    for (int B = 0; B < 3; ++B) {
      const double M = area * (A == B ? 2.0 : 1.0) / 12.0;
      R.segment<3>(4 * A) += M * (k_ * s.u.col(B) + c_ * s.v.col(B));
      if (K) K->block<3, 3>(4 * A, 4 * B) += (c.delta_u * k_ + c.delta * c_) * M * Mat3::Identity();
    }
}

void NodalTraction::evaluate(const FaceState& s, const StageCoefficients&, FaceVector& R, FaceMatrix*) const {
  const double area = tri_area(s.X);
  for (int A = 0; A < 3; ++A)
    for (int B = 0; B < 3; ++B)
      R.segment<3>(4 * A) -= area * (A == B ? 2.0 : 1.0) / 12.0 * Vec3(&t_[3 * size_t(s.nodes[size_t(B)])]);
}

void BackflowStabilization::evaluate(const FaceState& s, const StageCoefficients& c, FaceVector& R,
                                     FaceMatrix* K) const {
  const TriNodes x = s.X + s.u;
  const Vec3 an = tri_area_normal(x);
  const double area = an.norm();
  if (!(area > 0)) return;
  const Vec3 n = an / area;
  const TriQuadrature& quad = tri_quadrature(TriRule::kPoints3);
  for (int q = 0; q < quad.n_points; ++q) {
    const TriShape& N = quad.shape[size_t(q)];
    const Vec3 v = s.v * N;
    const double vn = v.dot(n);
    if (vn >= 0) continue;  // outflow: nothing (and no derivative)
    const double w = 2 * area * quad.weight[size_t(q)] * beta_ * rho_;
    for (int A = 0; A < 3; ++A) {
      R.segment<3>(4 * A) -= w * N[A] * vn * v;
      if (!K) continue;
      const Mat3 D = vn * Mat3::Identity() + v * n.transpose();
      for (int B = 0; B < 3; ++B) K->block<3, 3>(4 * A, 4 * B) -= c.delta * w * N[A] * N[B] * D;
    }
  }
}

LoadHistory ramp(double duration, bool cosine) {
  return [duration, cosine](double t) {
    if (t >= duration) return 1.0;
    if (t <= 0) return 0.0;
    const double s = t / duration;
    return cosine ? 0.5 * (1.0 - std::cos(kPi * s)) : s;
  };
}

}  // namespace tunica::fem
