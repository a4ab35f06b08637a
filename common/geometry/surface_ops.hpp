// Discrete-surface operations on CGAL's polygon-mesh processing: orientation,
// validity checks, local smoothing near junction curves (paper Sec. 2.1.1,
// step 5), distances. CGAL stays inside surface_ops.cpp (slow to compile).
#pragma once
#include <Eigen/Core>

#include <memory>
#include <string>
#include <vector>

#include "data/poly_data.hpp"

namespace tunica::geometry {

/// Makes the triangles consistently oriented with outward normals (the
/// surface must be closed). The order of triangles, hence cell data, is kept.
void orient_outward(data::PolyData& surface);

/// What a valid lumen or exterior surface must be.
struct SurfaceReport {
  bool closed = false;
  bool manifold = false;
  bool outward = false;
  int components = 0;
  bool self_intersects = true;
  double area = 0, volume = 0;
  /// Empty when closed, manifold, outward, one component, no self-intersection.
  std::string problems() const;
};
SurfaceReport check_surface(const data::PolyData& surface);

struct SmoothingOptions {
  std::string method = "taubin";  // taubin | laplacian | none
  int iterations = 20;
  double lambda = 0.5, mu = -0.53;  // Taubin's shrink / inflate factors
};

/// Smooths only the vertices flagged in `movable` (the neighbourhoods of the
/// junction curves); every other vertex stays exactly where it is.
/// Taubin: alternating umbrella steps lambda, mu; laplacian: CGAL's
/// smooth_shape (mean curvature flow) with the other vertices constrained.
void smooth_vertices(data::PolyData& surface, const std::vector<bool>& movable,
                     const SmoothingOptions& options);

/// Unsigned distance from each query point to the surface (AABB tree).
std::vector<double> distances_to_surface(const data::PolyData& surface,
                                         const std::vector<Eigen::Vector3d>& queries);

/// The nearest point of the surface to each query point (AABB tree).
std::vector<Eigen::Vector3d> closest_points(const data::PolyData& surface, const std::vector<Eigen::Vector3d>& queries);

/// The nearest point of one surface, and the first hit of a ray on it, for
/// many queries one at a time (the AABB tree is built once).
class SurfaceProjector {
 public:
  explicit SurfaceProjector(const data::PolyData& surface);
  ~SurfaceProjector();
  SurfaceProjector(SurfaceProjector&&) noexcept;
  Eigen::Vector3d closest(const Eigen::Vector3d& x) const;
  /// The distance along the ray (origin, unit direction) to its first hit
  /// beyond `skip`; +infinity when it hits nothing.
  double ray_hit(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction, double skip) const;

 private:
  struct Tree;
  std::unique_ptr<Tree> tree_;
};

/// The triangles of one face (cell data ModelFaceID == id) with their points only.
data::PolyData face_subset(const data::PolyData& surface, int id);

/// True when the two surfaces intersect or touch (surfaces only: a closed
/// surface lying inside another does not count).
bool surfaces_intersect(const data::PolyData& a, const data::PolyData& b);

/// Symmetric Hausdorff distance, approximated by sampling both surfaces.
double hausdorff_distance(const data::PolyData& a, const data::PolyData& b);

/// A kd-tree over fixed points, queried many times (e.g. from a mesh-size
/// callback). Queries are const and may run concurrently.
class PointLocator {
 public:
  explicit PointLocator(const std::vector<Eigen::Vector3d>& points);
  ~PointLocator();
  PointLocator(const PointLocator&) = delete;
  PointLocator& operator=(const PointLocator&) = delete;
  /// Index of the nearest point; `distance` (optional) receives its distance.
  int nearest(const Eigen::Vector3d& query, double* distance = nullptr) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// For each ray (origin, unit direction), the distance to the first hit of
/// the surface beyond `skip` (so a ray leaving a surface vertex ignores that
/// vertex's own triangles); +infinity when it hits nothing (AABB tree).
std::vector<double> ray_hit_distances(const data::PolyData& surface, const std::vector<Eigen::Vector3d>& origins,
                                      const std::vector<Eigen::Vector3d>& directions, double skip);

/// Indices of the points strictly outside the closed surface (CGAL
/// Side_of_triangle_mesh); points on the surface count as inside.
std::vector<size_t> points_outside(const data::PolyData& closed, const std::vector<Eigen::Vector3d>& points);

/// For each point, the distance to the nearest of `targets` (kd-tree).
std::vector<double> nearest_distances(const std::vector<Eigen::Vector3d>& targets,
                                      const std::vector<Eigen::Vector3d>& points,
                                      std::vector<int>* nearest_index = nullptr);

}  // namespace tunica::geometry
