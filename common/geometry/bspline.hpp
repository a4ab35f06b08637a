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

/// Clamped (open) B-spline of degree `degree` with the full knot vector
/// (end knots repeated degree + 1 times).
struct ClampedBSpline {
  int degree = 2;
  std::vector<double> knots;
  std::vector<Eigen::Vector3d> poles;
  Eigen::Vector3d evaluate(double t) const;
};

/// Knots by averaging (Piegl & Tiller, The NURBS Book, eq. 9.8) for
/// interpolation at `params` (increasing, from 0 to 1).
std::vector<double> averaged_knots(const std::vector<double>& params, int degree);

/// The clamped B-spline of `degree` through `points` at `params`, on `knots`.
ClampedBSpline interpolate_clamped(const std::vector<Eigen::Vector3d>& points,
                                   const std::vector<double>& params,
                                   const std::vector<double>& knots, int degree);

/// The clamped B-spline of `degree` through `points` at `params` whose end
/// derivatives are the end finite differences of the data (Piegl & Tiller
/// sec. 9.2.2: two more poles, knots by eq. 9.22). This is the "derivative"
/// knot type of SimVascular's NURBS loft along the vessel.
ClampedBSpline interpolate_with_end_derivatives(const std::vector<Eigen::Vector3d>& points,
                                                const std::vector<double>& params, int degree);

/// The C1 cubic B-spline through `points` at uniform parameters k/(K-1) whose
/// tangent at each interior point is half the difference of its neighbours
/// (Catmull-Rom: the Kochanek spline with zero tension, bias and continuity on
/// the point index, which SimVascular's "spline" loft fits along the vessel),
/// and at each end the difference to its neighbour. Interior knots are double
/// (the cubic Hermite pieces as one B-spline: 2K poles).
ClampedBSpline interpolate_catmull_rom(const std::vector<Eigen::Vector3d>& points);

/// Boehm's knot insertion: the same curve with knot `t` added (one more pole).
ClampedBSpline insert_knot(const ClampedBSpline& c, double t);

/// B-spline basis functions N_{i,p}(t), i = 0 .. n_poles - 1, on `knots`.
std::vector<double> basis_functions(const std::vector<double>& knots, int degree, double t);

}  // namespace tunica::geometry
