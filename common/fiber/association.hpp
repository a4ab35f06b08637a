// The associated point of a wall point on a set of centerlines (paper
// Sec. 2.2, "multi-branched vessel", Algorithm 1) and the treatment of the
// bifurcation regions (Algorithm 2).
//
// F(x, {x_i^k}): the centerline point of line k closest to x (kd-tree per
// line, geometry::PointLocator). The associated point is
//   absolute distance:     argmin_k d^k,              d^k = |x - F(x, line k)|
//   relative (Algorithm 1): argmin_k d^k / r^k,       r^k = the radius recorded at F
// and the pseudo-axial direction e_a' is the line's unit tangent there, in
// the flow direction (inlet -> outlet; central differences of the points).
//
// Bifurcations (Algorithm 2). Tunica's centerlines run from the inlet to each
// outlet (VMTK's convention), so two lines share their common trunk and
// separate at a junction. For each pair (k, l) we find where each leaves the
// other's canal surface (tube function theta >= 0, centerline/tube_function):
// x_l, the first point of line l outside canal k after a run inside it, and
// x_k likewise. The line with the larger radius recorded at its exit point
// is the parent, the other the child. (The paper compares the radii of the
// parent-line spheres touching these points; with shared trunks both
// spheres are the trunk's and tie, the exit radii do not.) Then, for every
// point j of the child with t_j = d_j / r_closest < 1 (d_j, r_closest: the
// distance to and the recorded radius of the closest parent point, the
// radii as extracted), r_j <- r_j phi(t_j). A child of several parents
// takes the smallest factor, so the result does not depend on the order of
// the pairs. The shared trunk (t ~ 0) of a child then carries radii
// epsilon r, and its wall points go to the parent line, which has the same
// points and tangents there.
// Tests: tests/fiber/test_association.cpp.
#pragma once
#include <Eigen/Core>

#include <memory>
#include <string>
#include <vector>

#include "centerline/tube_function.hpp"
#include "geometry/surface_ops.hpp"

namespace tunica::fiber {

using Vec3 = Eigen::Vector3d;

/// The scaling function phi of Algorithm 2: smooth, increasing on [0, 1],
/// phi(0) = epsilon, phi(1) = 1.
///   power:      phi(t) = epsilon + (1 - epsilon) t^n        (n = exponent > 0)
///   smoothstep: phi(t) = epsilon + (1 - epsilon) (3 t^2 - 2 t^3)
/// Default: power, n = 2, epsilon = 1e-3 (docs/fiber.md).
struct ScalingFunction {
  enum class Form { kPower, kSmoothstep };
  Form form = Form::kPower;
  double exponent = 2;
  double epsilon = 1e-3;
  double operator()(double t) const;
};

/// A parent-child pair found on the lines (indices into the line list).
struct Bifurcation {
  int parent = -1, child = -1;
  int parent_exit = -1, child_exit = -1;  ///< point indices of the exit points
  double parent_radius = 0, child_radius = 0;  ///< recorded radii there
};

/// The bifurcations of `lines`: every pair whose lines run inside each
/// other's canal surface and then leave it (see above).
std::vector<Bifurcation> find_bifurcations(const std::vector<centerline::Centerline>& lines);

/// Algorithm 2: the radii of every line after the scaling of the child
/// points inside their parents' canal surfaces. Returns [line][point].
std::vector<std::vector<double>> scaled_radii(const std::vector<centerline::Centerline>& lines,
                                              const std::vector<Bifurcation>& bifurcations,
                                              const ScalingFunction& phi);

enum class Metric { kAbsolute, kRelative };

struct Association {
  int line = -1, point = -1;  ///< the associated point: line index, point index
  double distance = 0;        ///< d = |x - associated point|
  double ratio = 0;           ///< d / r of the associated point (the network's radii)
  double min_ratio = 0;       ///< the smallest d^k / r^k over the lines (= ratio for the relative metric)
};

/// The centerlines with a kd-tree per line, the radii Algorithm 1 uses and
/// the unit tangents at the points. Queries are const and thread-safe.
class CenterlineNetwork {
 public:
  /// `radii`: per line and point, the radii to use (Algorithm 2's, or the
  /// recorded ones when empty). Lines need >= 2 points.
  CenterlineNetwork(std::vector<centerline::Centerline> lines, std::vector<std::vector<double>> radii = {});
  ~CenterlineNetwork();

  /// The associated point of x. With `exclude` >= 0 that line is skipped
  /// (the next choice, for a degenerate e_a' on the first).
  Association associate(const Vec3& x, Metric metric, int exclude = -1) const;
  const Vec3& tangent(int line, int point) const { return tangents_[size_t(line)][size_t(point)]; }
  const Vec3& point(int line, int point) const { return lines_[size_t(line)].points[size_t(point)]; }
  double radius(int line, int point) const { return radii_[size_t(line)][size_t(point)]; }
  const std::vector<centerline::Centerline>& lines() const { return lines_; }
  size_t size() const { return lines_.size(); }

 private:
  std::vector<centerline::Centerline> lines_;
  std::vector<std::vector<double>> radii_;
  std::vector<std::vector<Vec3>> tangents_;
  std::vector<std::unique_ptr<geometry::PointLocator>> locators_;
  // Runs of consecutive points with their bounding box and largest radius:
  // lower bounds of d^k and d^k/r^k that skip a line's kd-tree search when it
  // cannot beat the best line so far (exact; with Algorithm 2 a child's
  // shared trunk carries tiny radii and is skipped almost everywhere).
  struct Chunk {
    Eigen::Vector3d lo, hi;
    double max_radius = 0;
  };
  std::vector<std::vector<Chunk>> chunks_;
};

}  // namespace tunica::fiber
