// Closed (periodic) B-spline curves through contour points (paper Sec. 2.1.1,
// step 1). Every section of every branch is fitted with the same degree and
// the same uniform periodic knot vector (one span per sample), so the curves
// handed to the loft are compatible by construction: no degree elevation or
// knot insertion is needed between sections.
#pragma once
#include <Eigen/Core>

#include <vector>

namespace tunica::geometry {

/// Uniform periodic B-spline of degree `degree` with poles P_0..P_{n-1}:
/// C(t) = sum_i N_i(t) P_i, t in [0, 1), knots at i/n.
struct PeriodicBSpline {
  int degree = 3;
  std::vector<Eigen::Vector3d> poles;
  /// Point at parameter t (periodic, any real t).
  Eigen::Vector3d evaluate(double t) const;
};

/// The cubic periodic B-spline that interpolates `points` at t_i = i/n
/// (solves the cyclic system (P_{i-1} + 4 P_i + P_{i+1}) / 6 = Q_i).
PeriodicBSpline interpolate_periodic(const std::vector<Eigen::Vector3d>& points);

}  // namespace tunica::geometry
