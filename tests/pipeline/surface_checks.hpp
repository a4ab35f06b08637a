// Checks of a lumen or exterior surface against the contours it came from
// (issue acceptance of tunica-spline / tunica-wall), shared by the tests.
#pragma once
#include <gtest/gtest.h>

#include <gmsh.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "geometry/section.hpp"
#include "geometry/surface_ops.hpp"
#include "data/segmentation.hpp"
#include "data/poly_data.hpp"

namespace tunica::testing {

/// Closed, manifold, outward-oriented, one connected component, no self-intersection.
inline void expect_valid_surface(const data::PolyData& s, const std::string& what) {
  const auto r = geometry::check_surface(s);
  EXPECT_TRUE(r.closed) << what;
  EXPECT_TRUE(r.manifold) << what;
  EXPECT_TRUE(r.outward) << what;
  EXPECT_EQ(r.components, 1) << what;
  EXPECT_FALSE(r.self_intersects) << what;
  EXPECT_GT(r.volume, 0) << what;
}

struct ContourPoint {
  Eigen::Vector3d x;
  double radius;  // mean radius of its contour
  std::string branch;
  int contour;
};

/// A contour's centroid and mean radius.
struct SectionInfo {
  Eigen::Vector3d centroid, normal;
  double radius;
  std::string branch;
  int contour;
};
inline std::vector<SectionInfo> contour_sections(const std::vector<data::Branch>& branches) {
  std::vector<SectionInfo> out;
  for (const auto& b : branches)
    for (const auto& c : b.contours.contours) {
      Eigen::Vector3d m = Eigen::Vector3d::Zero();
      for (const auto& p : c.contour_points) m += p;
      m /= double(c.contour_points.size());
      double r = 0;
      for (const auto& p : c.contour_points) r += (p - m).norm();
      Eigen::Vector3d normal;
      geometry::fit_plane(c.contour_points, m, normal);
      out.push_back({m, normal, r / c.contour_points.size(), b.name, c.id});
    }
  return out;
}
/// Every contour point with the mean radius of its contour.
inline std::vector<ContourPoint> contour_points(const std::vector<data::Branch>& branches) {
  std::vector<ContourPoint> out;
  const auto sections = contour_sections(branches);
  size_t k = 0;
  for (const auto& b : branches)
    for (const auto& c : b.contours.contours) {
      for (const auto& p : c.contour_points) out.push_back({p, sections[k].radius, b.name, c.id});
      ++k;
    }
  return out;
}

/// Is x within the tube of another branch than `own`, enlarged by
/// `margin` times its radius plus `extra` cm? The tube: within the radius
/// (interpolated) of the polyline through the contour centroids.
inline bool near_other_branch(const std::vector<data::Branch>& branches, const std::string& own,
                              const Eigen::Vector3d& x, double extra, double margin = 0) {
  for (const auto& b : branches) {
    if (b.name == own) continue;
    const auto axis = contour_sections({b});
    for (size_t k = 0; k + 1 < axis.size(); ++k) {
      const Eigen::Vector3d d = axis[k + 1].centroid - axis[k].centroid;
      const double t = std::clamp((x - axis[k].centroid).dot(d) / d.squaredNorm(), 0.0, 1.0);
      const double r = (1 - t) * axis[k].radius + t * axis[k + 1].radius;
      if ((x - (axis[k].centroid + t * d)).norm() < r * (1 + margin) + extra) return true;
    }
  }
  return false;
}

/// Is x inside another branch's tube (swallowed by the union)?
inline bool inside_other_branch(const std::vector<data::Branch>& branches, const std::string& own,
                                const Eigen::Vector3d& x, double margin) {
  return near_other_branch(branches, own, x, 0.0, margin);
}

inline const SectionInfo& nearest_section(const std::vector<SectionInfo>& s, const Eigen::Vector3d& x) {
  size_t best = 0;
  for (size_t i = 1; i < s.size(); ++i)
    if ((s[i].centroid - x).norm() < (s[best].centroid - x).norm()) best = i;
  return s[best];
}

/// The local radius and thickness ratio at x: x projected onto the polyline of
/// contour centroids of its nearest branch, radius and delta interpolated.
struct LocalWall {
  std::string branch;
  double radius = 0, delta = 0;
};
template <class DeltaOf>
inline LocalWall local_wall(const std::vector<SectionInfo>& s, const Eigen::Vector3d& x, DeltaOf delta_of) {
  // Between which two consecutive contour planes of a branch does x lie? There,
  // interpolate by the distances to the two planes; of several such branches,
  // take the one whose exterior tube passes nearest to x.
  LocalWall best;
  double best_d = INFINITY;
  for (size_t i = 0; i + 1 < s.size(); ++i) {
    if (s[i].branch != s[i + 1].branch) continue;
    const Eigen::Vector3d axis = s[i + 1].centroid - s[i].centroid;
    const Eigen::Vector3d n0 = s[i].normal.dot(axis) > 0 ? s[i].normal : -s[i].normal;
    const Eigen::Vector3d n1 = s[i + 1].normal.dot(axis) > 0 ? s[i + 1].normal : -s[i + 1].normal;
    const double d0 = (x - s[i].centroid).dot(n0), d1 = (x - s[i + 1].centroid).dot(n1);
    if (d0 < -1e-9 || d1 > 1e-9) continue;
    const double t = d0 / (d0 - d1);
    const double r = (1 - t) * s[i].radius + t * s[i + 1].radius;
    const double dl = (1 - t) * delta_of(s[i].branch, s[i].contour) + t * delta_of(s[i].branch, s[i + 1].contour);
    const Eigen::Vector3d c = (1 - t) * s[i].centroid + t * s[i + 1].centroid;
    const double dist = std::abs((x - c).norm() - (1 + dl) * r) / r;
    if (dist < best_d) best_d = dist, best = {s[i].branch, r, dl};
  }
  return best;
}

/// Vertices of the wall face (ModelFaceID 1).
inline std::vector<Eigen::Vector3d> wall_vertices(const data::PolyData& s) {
  std::vector<bool> on(s.points.size(), false);
  const auto& ids = s.cell_data.at("ModelFaceID").values;
  for (size_t t = 0; t < ids.size(); ++t)
    if (ids[t] == 1)
      for (int v : s.triangles[t]) on[size_t(v)] = true;
  std::vector<Eigen::Vector3d> out;
  for (size_t i = 0; i < on.size(); ++i)
    if (on[i]) out.push_back(s.points[i]);
  return out;
}

/// Exact distance from each point to the non-planar faces of a B-Rep file
/// (gmsh's OpenCASCADE projection), independent of any tessellation.
inline std::vector<double> distances_to_brep_walls(const std::string& brep,
                                                   const std::vector<Eigen::Vector3d>& xs) {
  gmsh::initialize(0, nullptr, false);
  gmsh::option::setNumber("General.Terminal", 0);
  gmsh::vectorpair imported;
  gmsh::model::occ::importShapes(brep, imported);
  gmsh::model::occ::synchronize();
  gmsh::vectorpair faces;
  gmsh::model::getEntities(faces, 2);
  struct Wall {
    int tag;
    Eigen::AlignedBox3d box;
  };
  std::vector<Wall> walls;
  for (auto [d, t] : faces) {
    std::string type;
    gmsh::model::getType(2, t, type);
    if (type == "Plane") continue;
    double x0, y0, z0, x1, y1, z1;
    gmsh::model::getBoundingBox(2, t, x0, y0, z0, x1, y1, z1);
    walls.push_back({t, Eigen::AlignedBox3d(Eigen::Vector3d(x0, y0, z0), Eigen::Vector3d(x1, y1, z1))});
  }
  // A face's box is never farther than the face: faces by box distance,
  // the projection skipped once a box lies beyond the nearest point found.
  std::vector<double> out;
  std::vector<std::pair<double, int>> order(walls.size());
  for (const auto& x : xs) {
    for (size_t w = 0; w < walls.size(); ++w) order[w] = {walls[w].box.exteriorDistance(x), walls[w].tag};
    std::sort(order.begin(), order.end());
    double best = INFINITY;
    for (auto [box_distance, tag] : order) {
      if (box_distance >= best) break;
      std::vector<double> c, uv;
      gmsh::model::getClosestPoint(2, tag, {x.x(), x.y(), x.z()}, c, uv);
      best = std::min(best, (Eigen::Vector3d(c[0], c[1], c[2]) - x).norm());
    }
    out.push_back(best);
  }
  gmsh::finalize();
  return out;
}

/// Smoothed vertices of a surface written by tunica-spline/wall.
inline std::vector<Eigen::Vector3d> smoothed_vertices(const data::PolyData& s) {
  std::vector<Eigen::Vector3d> out;
  const auto& m = s.point_data.at("Smoothed").values;
  for (size_t i = 0; i < s.points.size(); ++i)
    if (m[i] > 0.5) out.push_back(s.points[i]);
  return out;
}

/// Fidelity: contour points on the surface within `tolerance` local radii,
/// outside the smoothing neighbourhoods (and not swallowed by another branch).
/// Returns the worst relative distance among the points checked.
inline double worst_fidelity(const data::PolyData& surface, const std::vector<data::Branch>& branches,
                             size_t* n_checked = nullptr) {
  const auto pts = contour_points(branches);
  const auto smoothed = smoothed_vertices(surface);
  std::vector<Eigen::Vector3d> xs;
  for (const auto& p : pts) xs.push_back(p.x);
  const auto d = geometry::distances_to_surface(surface, xs);
  std::vector<double> ds;
  if (!smoothed.empty()) ds = geometry::nearest_distances(smoothed, xs);
  double worst = 0;
  size_t n = 0;
  for (size_t i = 0; i < pts.size(); ++i) {
    if (!smoothed.empty() && ds[i] < 0.5 * pts[i].radius) continue;  // near a smoothed region
    if (inside_other_branch(branches, pts[i].branch, pts[i].x, 0.02)) continue;
    worst = std::max(worst, d[i] / pts[i].radius);
    ++n;
  }
  if (n_checked) *n_checked = n;
  return worst;
}

}  // namespace tunica::testing
