// The morphology-based local basis {e_r, e_c, e_a} of the arterial wall
// (paper Sec. 2.2, "Generation of local basis vectors for a single vessel"):
//
//  1. e_r at a surface node: the vertex normal of the interior (`interface`)
//     or exterior (`exterior`) wall surface, pointing toward the exterior (a
//     quadratic least-squares fit over the node's 2-ring in the frame of the
//     area-weighted normal: the irregular fans of the mesher tilt the
//     area-weighted normal itself by up to 3 degrees on a coarse tube);
//     inside the wall the distance-weighted sum
//       e_r(x) = w_ex e_r(x_ex) + w_in e_r(x_in),
//       w_ex = d_in / (d_ex + d_in),  w_in = d_ex / (d_ex + d_in),
//     normalized, with x_in, x_ex the closest points of the two surfaces.
//  2. e_c = e_a' x e_r with e_a' the pseudo-axial direction (the centerline
//     tangent at the associated point, association.hpp);
//  3. e_a = e_r x e_c. All normalized: (e_r, e_c, e_a) is right-handed,
//     e_r x e_c = e_a.
//
// Closest points (RadialOptions::closest): the paper takes the closest
// surface *nodes* and their normals. On a coarse mesh a node can lie half an
// element away around the circumference, so its normal is off the radial
// direction at x by half the angular node spacing (7 degrees at 25 nodes per
// circle). The default refines the closest node to the closest point on the
// surface, searched on the node's triangles and then walking across the edge
// (or around the vertex) the best foot point lies on while the distance
// decreases: on the mesher's irregular triangulations the foot point is not
// always on the closest node's own triangles. The vertex normals are
// interpolated there (Phong normal), which is what the paper's construction converges to under mesh
// refinement. Both are kd-tree searches (geometry::PointLocator), never scans.
// Tests: tests/fiber/test_local_basis.cpp.
#pragma once
#include <Eigen/Core>

#include <array>
#include <memory>
#include <vector>

#include "geometry/surface_ops.hpp"
#include "data/tet_mesh.hpp"

namespace tunica::fiber {

using Vec3 = Eigen::Vector3d;

/// (e_r, e_c, e_a): radial, circumferential, axial; right-handed.
struct LocalBasis {
  Vec3 e_r = Vec3::UnitX(), e_c = Vec3::UnitY(), e_a = Vec3::UnitZ();
};

/// Steps 2 and 3: e_c = e_a' x e_r, e_a = e_r x e_c, normalized. Returns
/// false (and leaves `basis` alone) when e_a' is within 1e-6 rad of e_r,
/// where e_c is undefined. `e_r` must be a unit vector.
bool complete_basis(const Vec3& e_r, const Vec3& pseudo_axial, LocalBasis& basis);

enum class ClosestOnSurface {
  kNode,   ///< the paper: closest node, its vertex normal
  kPoint,  ///< closest point on the surface near the closest node, interpolated normal
};

struct RadialOptions {
  ClosestOnSurface closest = ClosestOnSurface::kPoint;
};

/// One wall surface (interior or exterior) with vertex normals oriented
/// toward the exterior and a kd-tree over its nodes.
class WallSurface {
 public:
  /// `triangles` are faces of `wall_tets` (read_msh guarantees it); their
  /// normals are oriented with the wall tetrahedron each bounds, so the
  /// file's triangle orientation does not matter. `into_wall`: the
  /// interface, whose exterior-pointing normal points into the wall.
  WallSurface(const std::vector<Vec3>& nodes, const std::vector<std::array<int, 4>>& wall_tets,
              const std::vector<std::array<int, 3>>& triangles, bool into_wall);
  ~WallSurface();

  struct Hit {
    Vec3 point, normal;  ///< the closest point and the unit normal there
    double distance = 0;
  };
  /// `seed` >= 0 (closest-point mode only): start the search at that node
  /// instead of the kd-tree's closest node (a nearby point's, e.g. the
  /// element centroid's: the walk then finds the same local minimum); with
  /// `*triangle` >= 0 too, at that triangle (the previous nearby point's).
  /// `triangle` (optional) receives the triangle of the closest point.
  Hit closest(const Vec3& x, ClosestOnSurface mode, int seed = -1, int* triangle = nullptr) const;
  /// The closest node (kd-tree).
  int nearest_node(const Vec3& x) const { return locator_->nearest(x); }

  /// Unit vertex normal (fitted) of surface node `i` (local index).
  const Vec3& node_normal(int i) const { return normals_[size_t(i)]; }
  size_t n_nodes() const { return points_.size(); }

 private:
  std::vector<Vec3> points_, normals_;
  std::vector<std::array<int, 3>> triangles_;        // local node ids, oriented
  std::vector<std::vector<int>> incident_;           // per node: its triangles
  std::vector<std::array<int, 3>> across_;           // per triangle: neighbour across the edge opposite vertex i, or -1
  std::unique_ptr<geometry::PointLocator> locator_;
};

/// e_r everywhere in the wall: step 1 above.
class RadialField {
 public:
  /// `mesh` must hold the `wall` region and the `interface` and `exterior`
  /// faces (InputError naming the mesh file otherwise).
  RadialField(const data::TetMesh& mesh, RadialOptions options = {});
  Vec3 at(const Vec3& x) const;
  /// Search seeds for points near `x` (their closest nodes on both surfaces,
  /// then the triangles of the last point searched from it).
  struct Seed {
    int interior = -1, exterior = -1;
    int interior_triangle = -1, exterior_triangle = -1;
  };
  Seed seed(const Vec3& x) const;
  /// at(x) starting from `seed`, which it updates (closest-point mode; the
  /// nodes mode ignores it).
  Vec3 at(const Vec3& x, Seed& seed) const;
  const WallSurface& interior() const { return *interior_; }
  const WallSurface& exterior() const { return *exterior_; }

 private:
  RadialOptions options_;
  std::unique_ptr<WallSurface> interior_, exterior_;
};

}  // namespace tunica::fiber
