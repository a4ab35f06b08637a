// Centerlines as discrete polylines with radii, and the tube function of the
// paper (Sec. 2.2): theta_k(x) = min_s (|x - c_k(s)|^2 - r_k(s)^2), the
// canal surface of line k being theta_k = 0 (inside where theta_k < 0). The
// fibre generator's bifurcation treatment uses these (issue 5, item 4).
#pragma once
#include <Eigen/Core>

#include <string>
#include <vector>

#include "data/poly_data.hpp"

namespace tunica::centerline {

/// One centerline, ordered from the inlet to its outlet (the flow direction).
struct Centerline {
  std::string outlet;                   // face name of the outlet cap
  std::vector<Eigen::Vector3d> points;  // c_k(s_i)
  std::vector<double> radii;            // r_k(s_i), MaximumInscribedSphereRadius
};

/// theta_k(x) on the discrete line: the minimum over its segments of
/// |x - c(t)|^2 - r(t)^2 with c and r linear in t in [0, 1] on each segment
/// (exact minimum of that quadratic in t, not a sampling).
double tube_function(const Centerline& line, const Eigen::Vector3d& x);
/// Canal surface test: x inside the tube of `line` iff theta_k(x) < 0.
bool inside_canal_surface(const Centerline& line, const Eigen::Vector3d& x);

/// VMTK-style branch splitting with the tube function, per point of each line:
/// TractIds: index of the run of points along the line with one group;
/// Blanking: 1 where the point lies inside another line's canal surface without
/// lying on that line (the bifurcation region), else 0;
/// GroupIds: one id per distinct (lines the point lies on, blanking) pair, so
/// coinciding stretches of different lines (a shared trunk) share a group.
/// A point lies on line j when within `tolerance` local radii of it.
struct BranchSplit {
  std::vector<std::vector<int>> group, blanking, tract;  // [line][point]
};
BranchSplit split_branches(const std::vector<Centerline>& lines, double tolerance = 0.05);

/// The lines of a centerlines.vtp (polylines, point data
/// MaximumInscribedSphereRadius, field data OutletNames when present).
std::vector<Centerline> centerlines_from_polydata(const data::PolyData& poly);

}  // namespace tunica::centerline
