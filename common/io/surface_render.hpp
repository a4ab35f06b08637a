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
  std::string title, label;
  /// The colour bar's range; NaN: the values' own.
  double lo = std::numeric_limits<double>::quiet_NaN(), hi = std::numeric_limits<double>::quiet_NaN();
};

struct SurfaceView {
  Eigen::Vector3d direction{0, 0, -1};  ///< the viewer looks along it
  Eigen::Vector3d up{0, 1, 0};          ///< up on the image (its part normal to direction)
  int width = 960, height = 640;
};

/// The colour of s in [0, 1] (clamped): dark blue through green to yellow.
Color colour_map(double s);

/// Writes the rendering atomically; std::invalid_argument if the values
/// match neither the triangles nor the points, or the view is degenerate.
void write_surface_png(const std::string& file, const SurfaceScene& scene, const SurfaceView& view);

/// The boundary faces of the tetrahedra `tets` (faces no other of them
/// shares), oriented outward; `tet_of` receives each face's tetrahedron.
std::vector<std::array<int, 3>> boundary_faces(const std::vector<std::array<int, 4>>& tets,
                                               const std::vector<Eigen::Vector3d>& points,
                                               std::vector<int>* tet_of = nullptr);

}  // namespace tunica::io
