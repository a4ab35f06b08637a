// The lumen (or exterior) surface of a vessel tree from its contours: the
// whole of paper Sec. 2.1.1 steps 1-5, shared by tunica-spline and
// tunica-wall ("lofts, unites and smooths it exactly as the lumen").
#pragma once
#include <memory>
#include <string>
#include <vector>

#include "core/config.hpp"
#include "geometry/loft.hpp"
#include "geometry/radius_field.hpp"
#include "geometry/surface_ops.hpp"
#include "data/segmentation.hpp"

namespace tunica::geometry {

/// Settings of case.yaml's `lumen` section (docs/case-format.md).
struct SurfaceSettings {
  int contour_samples = 64;
  std::string loft = "nurbs";    // across sections: SimVascular's "nurbs" or "spline" method
  // Largest triangle edge: absolute, or relative x the local contour radius
  // (RadiusField), optionally clamped.
  ConfigNode::Length size{0, 0.15};
  int elements_per_circle = 48;
  SmoothingOptions smoothing;
  double smoothing_radius = 0.5;  // neighbourhood of junction curves, in local radii
};
SurfaceSettings read_surface_settings(const ConfigNode& lumen);

struct VesselSurface {
  UnitedSurface united;              // smoothed surface, ModelFaceID, face names
  std::vector<bool> smoothed;        // per vertex: inside a smoothing neighbourhood
  std::vector<LoftBranch> branches;  // the prepared sections
  double max_move = 0;               // largest smoothing displacement (cm)
  std::shared_ptr<const RadiusField> radius;  // the contours' local radius
};

/// Sections -> loft -> union -> tessellation -> local smoothing -> checks.
/// The result is checked (closed, manifold, outward, one piece, no
/// self-intersection): a failure is a NumericalError, never a silent output.
VesselSurface build_vessel_surface(const std::vector<data::Branch>& branches,
                                   const SurfaceSettings& settings, const std::string& brep_file);

/// Writes `<stem>.vtp` (cell data ModelFaceID, point data Smoothed and
/// LocalRadius: the contours' RadiusField at each vertex) and
/// `<stem>.faces.json` (face ids, names, and for caps their branch, contour,
/// centre and normal).
void write_vessel_surface(const VesselSurface& s, const std::string& vtp_file,
                          const std::string& faces_file);

/// Slope of the contour radius field off a branch's own tube (RadiusField):
/// where a thin branch leaves a large vessel the sizes grow by at most this
/// per unit length (the mesher's kRadiusSlope likewise).
constexpr double kSurfaceRadiusSlope = 0.3;

/// Radius of the section nearest to `x` (by centroid) among all branches
/// (`branch` >= 0: among that branch's sections only).
double local_radius(const std::vector<LoftBranch>& branches, const Eigen::Vector3d& x,
                    int branch = -1);

}  // namespace tunica::geometry
