// Centerline extraction (paper Sec. 2.2, Piccinelli et al. 2009, VMTK's
// method): the internal Voronoi diagram of the closed surface, the Eikonal
// equation |grad T| = 1/R solved on it from the inlet seed, backtracking from
// each outlet seed, light smoothing and resampling (docs/centerline.md).
#pragma once
#include <Eigen/Core>

#include <string>
#include <vector>

#include "core/config.hpp"
#include "centerline/tube_function.hpp"
#include "centerline/voronoi.hpp"
#include "data/poly_data.hpp"

namespace tunica::centerline {

/// A planar cap of the surface (a face of <surface>.faces.json).
struct Cap {
  std::string name;
  int id = 0;  // ModelFaceID
  Eigen::Vector3d center = Eigen::Vector3d::Zero(), normal = Eigen::Vector3d::Zero();
  double radius = 0;
};

/// Throws InputError naming `file` when the triangles do not form a closed
/// 2-manifold (an edge used once: open; more than twice: non-manifold).
void check_closed(const data::PolyData& surface, const std::string& file);

/// The faces named in `names` from `faces_json`; centre, normal and radius are
/// taken from the file, or computed from the cap's triangles when absent.
/// An unknown name, or a face without triangles, is an InputError naming the file.
std::vector<Cap> read_caps(const std::string& faces_json, const data::PolyData& surface,
                           const std::vector<std::string>& names);
/// Every face name of `faces_json` starting with "outlet", in file order.
std::vector<std::string> outlet_names(const std::string& faces_json);

struct CenterlineOptions {
  double step = 0.1;         // output spacing, fraction of the local radius
  int smoothing_passes = 10; // moving-average passes at a spacing of 0.05 R
};

/// case.yaml's `centerline` section (docs/case-format.md), over `defaults`.
struct CenterlineSettings {
  std::string surface = "exterior";  // exterior | lumen
  CenterlineOptions options;
  bool split = false;
};
CenterlineSettings read_centerline_settings(const ConfigNode& section, CenterlineSettings defaults = {});

struct CenterlineResult {
  std::vector<Centerline> lines;    // one per outlet, inlet -> outlet
  std::vector<double> travel_time;  // Dijkstra T at each outlet seed (units: 1)
  std::vector<double> raw_length;   // length of each backtracked graph path
  size_t voronoi_vertices = 0, voronoi_edges = 0;
};

/// Seed of a cap: the Voronoi vertex nearest the point one cap radius inside
/// the cap centre along its normal, among those with a radius >= half the
/// cap's radius (NumericalError naming the cap if none).
int seed_vertex(const VoronoiDiagram& v, const Cap& cap);

/// T (travel time, units: 1) and the predecessor tree of the Eikonal equation
/// |grad T| = 1/R from `source`, by Dijkstra on the Voronoi graph.
struct EikonalSolution {
  std::vector<double> time;  // infinity where unreachable
  std::vector<int> previous;  // -1 at the source and where unreachable
};
EikonalSolution solve_eikonal(const VoronoiDiagram& v, int source);

/// Centerlines from `inlet` to each of `outlets`. `file` names the surface in
/// messages. Throws InputError (cap on a part of the surface not connected to
/// the inlet) or NumericalError (no seed, unreachable outlet), naming the cap.
CenterlineResult extract_centerlines(const data::PolyData& surface, const Cap& inlet,
                                     const std::vector<Cap>& outlets, const CenterlineOptions& options,
                                     const std::string& file);

/// centerlines.vtp content: one polyline per line (own points), point data
/// MaximumInscribedSphereRadius, Abscissa (arc length from the inlet),
/// Tangent (unit, flow direction); cell data CenterlineId; field data OutletNames.
data::PolyData centerlines_polydata(const std::vector<Centerline>& lines);

/// Adds the point data GroupIds, Blanking, TractIds of `split` (same line and
/// point order as centerlines_polydata wrote).
void add_branch_split(data::PolyData& poly, const BranchSplit& split);

}  // namespace tunica::centerline
