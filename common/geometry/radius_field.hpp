// The local vessel radius anywhere near a vessel tree, from its contours
// (issue 24, Deliver 1): the sizes of the surface tessellation follow it, so
// a model whose radii span 10x gets edges that span 10x.
//
// Along a branch the radius is interpolated linearly between consecutive
// sections (a chain of truncated cones on the centroids). Off a branch's own
// tube the value grows with a bounded slope,
//   r(x) = min over cones of  r_c(x) + slope * max(0, d_c(x) - r_c(x)),
// d_c the distance to the cone's axis segment and r_c the radius there, over
// the cones a point projects onto (a branch's ends, and the outer side of a
// bend between two cones, take the end section's). On a tube's own surface
// that is its radius; a thin branch's radius reaches into
// the parent around its origin and fades out over (r_parent - r_child) /
// slope, so the sizes change gradually there, never within one element.
#pragma once
#include <vector>

#include "geometry/section.hpp"

namespace tunica::geometry {

class RadiusField {
 public:
  /// One entry per branch: its sections in path order (at least one each).
  RadiusField(const std::vector<std::vector<Section>>& branches, double slope);

  double operator()(const Vec3& x) const;
  double smallest() const { return smallest_; }
  double largest() const { return largest_; }

 private:
  struct Cone {
    Vec3 a, axis;  // start centroid, end - start
    double ra, rb;
  };
  std::vector<std::vector<Cone>> branches_;  // each branch's cones in path order
  double slope_, smallest_, largest_;
};

}  // namespace tunica::geometry
