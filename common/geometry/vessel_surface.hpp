// The lumen (or exterior) surface of a vessel tree from its contours: the
// whole of paper Sec. 2.1.1 steps 1-5, shared by tunica-spline and
// tunica-wall ("lofts, unites and smooths it exactly as the lumen").
#pragma once
#include <string>
#include <vector>

#include "core/config.hpp"
#include "geometry/loft.hpp"
#include "geometry/surface_ops.hpp"
#include "io/simvascular.hpp"

namespace tunica::geometry {

/// Settings of case.yaml's `lumen` section (docs/case-format.md).
struct SurfaceSettings {
  int contour_samples = 64;
  std::string loft = "nurbs";    // across sections: SimVascular's "nurbs" or "spline" method
  double size = 0;               // absolute max edge (cm), used when > 0
  double relative_size = 0.25;   // else: this times the smallest contour radius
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
};

/// Sections -> loft -> union -> tessellation -> local smoothing -> checks.
/// The result is checked (closed, manifold, outward, one piece, no
/// self-intersection): a failure is a NumericalError, never a silent output.
VesselSurface build_vessel_surface(const std::vector<io::Branch>& branches,
                                   const SurfaceSettings& settings, const std::string& brep_file);

/// Writes `<stem>.vtp` (cell data ModelFaceID, point data Smoothed) and
/// `<stem>.faces.json` (face ids, names, and for caps their branch, contour,
/// centre and normal).
void write_vessel_surface(const VesselSurface& s, const std::string& vtp_file,
                          const std::string& faces_file);

/// Radius of the section nearest to `x` (by centroid) among all branches
/// (`branch` >= 0: among that branch's sections only).
double local_radius(const std::vector<LoftBranch>& branches, const Eigen::Vector3d& x,
                    int branch = -1);

}  // namespace tunica::geometry
