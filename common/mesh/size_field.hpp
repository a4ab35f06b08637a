// Mesh size from the vessel itself (issue 4, Deliver 1): a size relative to
// the local radius, so a small branch gets as many elements across as a large
// one, and in the wall a size that puts the requested number of elements
// across the local wall thickness.
//
// Both are measured once at the lumen wall vertices by ray casting (local
// radius: half the distance to the opposite wall along the inward normal;
// wall thickness: distance to the exterior along the outward normal, or to
// the lumen where the normal meets it first, across a wall bridge) and
// carried to any point by its nearest lumen vertex.
#pragma once
#include <Eigen/Core>

#include <memory>
#include <vector>

#include "geometry/surface_ops.hpp"
#include "data/poly_data.hpp"

namespace tunica::mesh {

/// By default an extruded wall layer (t / n thick) is at least this times the
/// interface size (mesh.wall_layer_aspect): split prisms lose dihedral angle
/// as they flatten (a right prism over an equilateral triangle, split in 3:
/// 6.6 deg at height / side 0.1, 16 deg at 0.25, 18.8 deg at 0.3), and the
/// columns shear where the wall curves (curved-tube fine, 7 layers at 0.32:
/// 10.6 deg).
constexpr double kWallLayerShare = 0.3;

struct SizeRule {
  double absolute = 0;       ///< cm; > 0: this size everywhere in the fluid (capped by the wall rule)
  double relative = 0.2;     ///< else: relative x local radius,
  double min = 0, max = 0;   ///< clamped to [min, max] where > 0 (cm)
  int wall_elements = 0;  ///< > 0: elements across the wall thickness (a Delaunay wall: sized kAcross t, one across, and bisected to this)
  bool wall_layers = false;  ///< the wall is extruded in layers (wall_extrusion.hpp), wall_elements of them, or,
                             ///< when that is 0, about one fluid element size thick: the size only keeps
                             ///< the layers from getting flat (layer_aspect)
  double layer_aspect = kWallLayerShare;  ///< least wall layer thickness / interface size
  double thinnest_layer = 1;  ///< the thinnest tissue layer's share of the thickness (1: one layer), each
                              ///< extruded in wall_layers() steps
};

/// Triangles crossed by a radial segment through a layer of tets of size h
/// are about 1.5 t / h for isotropic Delaunay tets (measured, docs/mesh.md):
/// the wall size t / n x kAcross gives at least n elements across.
constexpr double kAcross = 1.5;


/// Largest slope of the local radius along the wall (dimensionless): where a
/// small branch meets a large vessel the radius, hence the size and the layer
/// thickness, grow by at most this per unit length.
constexpr double kRadiusSlope = 0.3;

/// bridge: the Delaunay fill of a wall bridge between two lumens
/// (bridge_fill.hpp), sized as a Delaunay wall of wall_layers() elements.
enum class SizeRegion { fluid, wall, interface, bridge };

class SizeField {
 public:
  /// `lumen_wall`, `exterior_wall`: the wall faces only, oriented outward;
  /// `exterior_wall` may be empty (rigid wall).
  SizeField(const data::PolyData& lumen_wall, const data::PolyData& exterior_wall, const SizeRule& rule);

  double local_radius(const Eigen::Vector3d& x) const { return radius_[size_t(locator_->nearest(x))]; }
  double wall_thickness(const Eigen::Vector3d& x) const { return thickness_[size_t(locator_->nearest(x))]; }
  double size(const Eigen::Vector3d& x, SizeRegion region) const;

  /// Per lumen vertex (in the order of `lumen_wall.points`).
  const std::vector<double>& radii() const { return radius_; }
  const std::vector<double>& thicknesses() const { return thickness_; }
  /// Smallest and largest size the rule gives over the lumen vertices.
  double min_size() const { return min_size_; }
  /// Layers of an extruded wall (SizeRule::wall_layers); 0 otherwise.
  int wall_layers() const { return rule_.wall_layers ? layers_ : 0; }
  double max_size() const { return max_size_; }
  /// The radius came from the lumen's LocalRadius point data (the contours),
  /// not from ray casting.
  bool radius_from_contours() const { return radius_from_contours_; }

 private:
  SizeRule rule_;
  std::unique_ptr<geometry::PointLocator> locator_;
  std::vector<double> radius_, thickness_;
  double min_size_ = 0, max_size_ = 0;
  int layers_ = 0;
  bool radius_from_contours_ = false;
  void measure_radius(const data::PolyData& lumen, const std::vector<Eigen::Vector3d>& normals);
  double fluid_size(size_t v) const;
  double wall_size(size_t v) const;
};

/// Area-weighted vertex normals of a triangulated surface.
std::vector<Eigen::Vector3d> vertex_normals(const data::PolyData& surface);

}  // namespace tunica::mesh
