// A surface coloured by a field, as a PNG drawn without a display (the
// paper's figures of the wall at t = 0.536 s: displacement, von Mises
// stress, the fibre invariant): the triangles projected orthographically,
// a depth buffer, Lambert shading (two-sided), 2x2 supersampling, a colour
// bar; the raster and text of io/canvas.hpp. Tested by
// tests/io/test_surface_render.cpp.
#pragma once
#include <Eigen/Core>

#include <array>
#include <limits>
#include <string>
#include <vector>

#include "io/canvas.hpp"

namespace tunica::io {

struct SurfaceScene {
  std::vector<Eigen::Vector3d> points;
  std::vector<std::array<int, 3>> triangles;
  /// One value per triangle, or one per point (interpolated across each triangle).
  std::vector<double> values;
  /// Black segments drawn over the surface (e.g. the reference position's rims).
  std::vector<std::array<Eigen::Vector3d, 2>> outline;
  /// Coloured segments over the surface (centerlines by radius, fibre
  /// directions), each with a value on the colour bar; hidden where the
  /// surface lies nearer the viewer by more than `segment_depth_slack`
  /// (model units); a NaN value draws it dark grey (a mesh edge).
  /// Triangles whose value is NaN are drawn grey: a backdrop.
  struct Segment {
    Eigen::Vector3d a, b;
    double value = 0;
  };
  std::vector<Segment> segments;
  double segment_width = 2;  ///< pixels
  double segment_depth_slack = 0;
  std::string title, label;
  /// The colour bar's range (values beyond it take its end colours); NaN:
  /// the values' 1st and 99th percentiles.
  double lo = std::numeric_limits<double>::quiet_NaN(), hi = std::numeric_limits<double>::quiet_NaN();
};

struct SurfaceView {
  Eigen::Vector3d direction{0, 0, -1};  ///< the viewer looks along it
  Eigen::Vector3d up{0, 1, 0};          ///< up on the image (its part normal to direction)
  int width = 960, height = 640;
};

/// The colour of s in [0, 1] (clamped): dark blue through green to yellow.
Color colour_map(double s);

/// The rendering; std::invalid_argument if the values match neither the
/// triangles nor the points, or the view is degenerate.
Canvas render_surface(const SurfaceScene& scene, const SurfaceView& view);
/// render_surface, written atomically as a PNG.
void write_surface_png(const std::string& file, const SurfaceScene& scene, const SurfaceView& view);

/// The boundary faces of the tetrahedra `tets` (faces no other of them
/// shares), oriented outward; `tet_of` receives each face's tetrahedron.
std::vector<std::array<int, 3>> boundary_faces(const std::vector<std::array<int, 4>>& tets,
                                               const std::vector<Eigen::Vector3d>& points,
                                               std::vector<int>* tet_of = nullptr);

/// The section of `tets` by the plane {x : (x - point) . normal = 0}, of
/// those with a vertex within `radius` of `point`: triangles over points
/// on the tets' edges, each point at `t` of the way from edge[0] to edge[1];
/// `tet_of` receives each triangle's tetrahedron (an index into `tets`).
struct PlaneSection {
  std::vector<std::array<int, 2>> edge;
  std::vector<double> t;
  std::vector<std::array<int, 3>> triangles;
  std::vector<int> tet_of;
};
PlaneSection plane_section(const std::vector<std::array<int, 4>>& tets, const std::vector<Eigen::Vector3d>& points,
                           const Eigen::Vector3d& point, const Eigen::Vector3d& normal, double radius);

/// A step of a tunica-solve results.xdmf as a scene: the outer surface of
/// the tetrahedra of `region` (their physical tag; 0: all), moved by `warp`
/// times the step's displacement (if it has one), coloured by `field` (a
/// cell or node field; a vector's or tensor's magnitude); with `outline`,
/// the reference position's feature edges (the rims) in black.
struct ResultsView {
  std::string xdmf;
  double time = 0;  ///< the step nearest it (the later of two as near; past the end: the last)
  std::string field = "von_mises";
  int region = 0;
  double warp = 1;
  bool outline = true;
  /// With `slice`: the section of the tetrahedra by the plane through
  /// slice_point normal to slice_normal (in the reference position, drawn
  /// moved: a material section, e.g. the stress across a layered wall),
  /// within slice_radius of the point; the outline is the section's rims.
  bool slice = false;
  Eigen::Vector3d slice_point = Eigen::Vector3d::Zero(), slice_normal = Eigen::Vector3d::UnitZ();
  double slice_radius = std::numeric_limits<double>::infinity();
};
/// InputError naming the file and the field or step for a bad request;
/// `step_time` receives the time of the step shown.
SurfaceScene results_scene(const ResultsView& view, double* step_time = nullptr);

/// The edges of `triangles` that only one of them has (a section's or an
/// open surface's rims), as segments.
std::vector<std::array<Eigen::Vector3d, 2>> rim_edges(const std::vector<std::array<int, 3>>& triangles,
                                                      const std::vector<Eigen::Vector3d>& points);
/// The feature edges: those whose two triangles' normals are more than
/// `angle_deg` apart, and those not shared by exactly two (rims).
std::vector<std::array<Eigen::Vector3d, 2>> feature_edges(const std::vector<std::array<int, 3>>& triangles,
                                                          const std::vector<Eigen::Vector3d>& points,
                                                          double angle_deg = 45);

/// The view along the normal of the points' best-fit plane (the smallest
/// principal axis), up along the largest: a planar vessel seen face-on.
SurfaceView face_on_view(const std::vector<Eigen::Vector3d>& points);

}  // namespace tunica::io
