// Cross-sections of a vessel branch prepared for lofting (paper Sec. 2.1.1,
// step 1): each segmented contour is checked (coplanar, on its path point's
// plane, at least 3 points), projected onto its best-fit plane, oriented
// counter-clockwise about the flow direction, resampled at equal arc length
// and aligned in start point with its predecessor so the loft does not twist.
#pragma once
#include <Eigen/Core>

#include <string>
#include <vector>

#include "data/segmentation.hpp"

namespace tunica::geometry {

using Vec3 = Eigen::Vector3d;

/// A planar closed contour.
struct Section {
  int contour_id = 0;        // id in the .ctgr
  Vec3 centroid;             // arithmetic mean of the contour points (paper: "centroid")
  Vec3 normal;               // unit plane normal, along the flow direction
  double radius = 0;         // mean distance of the points from the centroid
  std::vector<Vec3> points;  // resampled, counter-clockwise about `normal`, no repeat
};

/// Tolerances of the checks, relative to the contour's mean radius.
struct SectionChecks {
  double coplanar = 0.02;      // max distance of a point from the best-fit plane
  double on_path_plane = 0.05; // max distance of the path point from that plane
};

/// Best-fit plane of points (least squares): centroid and unit normal.
void fit_plane(const std::vector<Vec3>& points, Vec3& centroid, Vec3& normal);

/// Resamples a closed polygon (no repeated end point) to `n` points equally
/// spaced in arc length, the first at polygon[0].
std::vector<Vec3> resample_closed(const std::vector<Vec3>& polygon, int n);

/// Prepares every contour of `branch` (checks first: an InputError names the
/// .ctgr file and the contour). Needs at least two contours.
std::vector<Section> prepare_sections(const data::Branch& branch, int samples,
                                      const SectionChecks& checks = {});

/// Cyclic shift of `next` that best matches `prev` point by point once both are
/// centred and scaled by their radii; applied to `next`.
void align_start(const Section& prev, Section& next);

/// True when the closed polyline `b` pierces the disc bounded by `a` (or vice
/// versa): consecutive contours that cross each other.
bool sections_cross(const Section& a, const Section& b);

}  // namespace tunica::geometry
