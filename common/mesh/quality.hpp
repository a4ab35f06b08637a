// Mesh quality of an FsiMesh (docs/mesh-quality.md): per region the scaled
// Jacobian and the dihedral angles of the tetrahedra, the number of wall
// elements across the wall thickness along the lumen normal, and the
// boundary-layer steps measured along the inward normal against the
// requested heights. quality_report() gathers it all as mesh-quality.json.
#pragma once
#include <Eigen/Core>

#include <array>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "mesh/fsi_mesh.hpp"
#include "mesh/tet_primitives.hpp"

namespace tunica::mesh {

/// Scaled Jacobian of tet (a, b, c, d), Verdict's `tet_scaled_jacobian`:
/// J = (b - a) . ((c - a) x (d - a)) (six times the signed volume, the triple
/// product of the edge vectors from any corner taken in positive order), and
/// at each corner the product L of the lengths of its three edges;
///   SJ = sqrt(2) J / max over corners of L.
/// For J >= 0 this is the minimum over the corners of sqrt(2) J / L, so a
/// regular tet gives 1, the corner of a cube (0, e_x, e_y, e_z) 1/sqrt(2), a flat
/// tet 0, an inverted one a negative value (the corner value nearest zero, as
/// Verdict). Range [-1, 1]; a tet with all corners collapsed gives 0.
double scaled_jacobian(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c,
                       const Eigen::Vector3d& d);

/// Equal-width bins from `lo`: bin k counts lo + k width <= x < lo + (k+1) width;
/// values below lo go to bin 0, values at or above the top to the last bin.
struct Histogram {
  double lo = 0, width = 1;
  std::vector<long> counts;
  Histogram() = default;
  Histogram(double lo, double width, size_t bins) : lo(lo), width(width), counts(bins, 0) {}
  void add(double x);
  nlohmann::json to_json() const;  ///< {"lo", "width", "counts"}
};

/// Element quality of one region (1 fluid, 2 wall).
struct RegionQuality {
  int region = 0;
  long nodes = 0, tets = 0;
  double volume = 0;
  double min_dihedral_deg = 180;           ///< min_dihedral_deg() of fsi_mesher.hpp
  Histogram dihedral{0, 10, 18};           ///< of each tet's smallest dihedral angle, 10-degree bins
  double min_scaled_jacobian = 1;
  Histogram scaled_jacobian{-1, 0.1, 20};  ///< of each tet's scaled Jacobian, bins of 0.1 on [-1, 1]
};

/// Quality of the tets with region[e] == `region` (all tets if `region` is 0
/// or `region_of` is empty). nodes counts the distinct nodes they use.
RegionQuality region_quality(const std::vector<Eigen::Vector3d>& nodes, const std::vector<std::array<int, 4>>& tets,
                             const std::vector<int>& region_of, int region);

/// Elements across the wall: from each sampled interface node, the ray along
/// the outward lumen normal (the area-weighted normal of the node's
/// `interface` triangles, each oriented away from its fluid tet, or toward its
/// wall tet where there is no fluid) is walked through the wall tets until it
/// leaves them. Counted: the distinct wall tets whose interior the ray crosses
/// (the middle of the ray's piece in the tet lies inside it, off its face
/// planes: tets touched at a vertex, or along an edge or face the ray runs in,
/// are walked through but not counted). A ray that leaves the wall
/// through a face other than `exterior` (a wall cap, the interface) or not at
/// all within max_steps is rejected and not part of the statistics.
/// wall_elements_across() counts `steps`: the pieces of positive length the
/// wall tets cut the ray into (a piece inside a tet, or along a face or edge
/// of one: the ray up a column of the extruded wall runs along its edges).
/// For a ray in general position steps == elements.
struct WallCrossing {
  int elements = 0;      ///< tets whose interior the ray crosses
  int steps = 0;         ///< tets walked through (elements plus those touched on their boundary)
  double length = 0;     ///< distance from the node to the exterior along the ray
  bool reached = false;  ///< left the wall through an exterior face
  std::vector<int> path;     ///< the tets walked through, in order
  std::vector<double> ends;  ///< per tet of `path`: the ray parameter (distance) where its piece ends
};
/// The ray of an interface node along the outward lumen normal, walked through
/// the wall's tets as wall_elements_across() does.
struct WallRay {
  int node = -1;
  Eigen::Vector3d direction = Eigen::Vector3d::Zero();  ///< unit; zero: no normal (the ray is rejected)
  WallCrossing crossing;
};
/// Every `stride`-th interface node's ray (in node order), one topology for all.
std::vector<WallRay> interface_rays(const FsiMesh& mesh, int stride = 1);
struct WallAcross {
  long samples = 0, rejected = 0;  ///< accepted rays, rejected rays
  int min = 0, max = 0;
  double mean = 0;
  double thickness_min = 0, thickness_mean = 0, thickness_max = 0;  ///< ray lengths, cm
  std::vector<long> histogram;  ///< histogram[k]: accepted rays crossing k tets
  Eigen::Vector3d min_at = Eigen::Vector3d::Constant(NAN);  ///< the start of a ray crossing `min` tets
  long under_requested = 0;              ///< rays crossing fewer than FsiMesh::wall_elements tets
  std::vector<Eigen::Vector3d> under_at;  ///< the starts of the first 20 of them
};
/// Samples every `stride`-th interface node (in node order); stride >= 1.
WallAcross wall_elements_across(const FsiMesh& mesh, int stride = 1);

/// The walk of one ray: from `origin` (a node of the mesh, `start_node`, or
/// -1 for a point inside a wall tet) along `direction` (normalized inside)
/// through the tets of region `region`. Exposed for tests.
WallCrossing walk_ray(const FsiMesh& mesh, int region, int start_node, const Eigen::Vector3d& origin,
                      const Eigen::Vector3d& direction, int max_steps = 100000);

/// Boundary-layer measurement. From each sampled interface node, the chain of
/// fluid nodes: at each step the fluid edge from the current node whose
/// direction is closest to the inward normal (minus the normal above) is
/// followed, if its cosine with the inward normal is at least `min_cos`; the
/// lengths of the first n = heights.size() steps are the measured layer
/// heights, wall first, compared with FsiMesh::heights. A node whose chain
/// breaks off before n steps is rejected.
struct BoundaryLayerMeasure {
  long samples = 0, rejected = 0;
  std::vector<double> requested;     ///< FsiMesh::heights (wall first)
  std::vector<double> mean_steps;    ///< per layer, over the samples
  std::vector<double> mean_ratios;   ///< step_k / step_{k+1}, compare with MeshOptions::ratio
  double mean_relative_deviation = 0, max_relative_deviation = 0;  ///< |step_k / h_k - 1| over samples and layers
  long over_10_percent = 0;  ///< samples with a layer's deviation over 0.1 (the acceptance's bound)
  std::vector<std::vector<double>> steps;  ///< per accepted sample (first `keep` only, see below)
};
BoundaryLayerMeasure boundary_layer_measure(const FsiMesh& mesh, int stride = 1, double min_cos = 0.9,
                                            size_t keep = 0);

/// The outward lumen normal (unit) at every node of the `interface` faces
/// (zero elsewhere), as used above.
std::vector<Eigen::Vector3d> interface_normals(const FsiMesh& mesh);

/// Where the worst tetrahedra (smallest dihedral angle) lie: `part` is
/// "layer" (a split boundary-layer prism), "layer top" (a core tet touching a
/// layer node), "core", "wall" (Delaunay wall) or "wall layer" (a split prism
/// of the extruded wall); `touches` names the tagged faces its nodes lie on.
struct WorstTet {
  int tet = -1;
  int region = 0;
  std::string part;
  double min_dihedral_deg = 180;
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  std::vector<std::string> touches;
  int layer_nodes = 0;  ///< of its 4 nodes, those of boundary-layer prisms
  double min_face_angle_deg = 180;  ///< smallest angle of its 4 triangles (a needle face bounds the dihedral)
};
/// The `count` tets with the smallest dihedral angles, worst first.
std::vector<WorstTet> worst_tetrahedra(const FsiMesh& mesh, size_t count);

struct QualityOptions {
  int wall_stride = 1;  ///< sample every k-th interface node for the wall count
  int bl_stride = 1;    ///< ... and for the boundary layer
  double bl_min_cos = 0.9;
  size_t worst = 10;  ///< worst tetrahedra listed
};

/// mesh-quality.json: {"regions": {"fluid"|"wall": {nodes, tetrahedra, volume,
/// min_dihedral_deg, dihedral_histogram_10deg, min_scaled_jacobian,
/// scaled_jacobian_histogram}}, "wall_elements_across": {...},
/// "boundary_layer": {layers, heights_wall_first, thickness, prisms_split,
/// measured: {...}}, "size"} (docs/mesh-quality.md).
nlohmann::json quality_report(const FsiMesh& mesh, const QualityOptions& options = {});

}  // namespace tunica::mesh
