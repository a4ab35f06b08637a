// Node relocation (node_relocation.hpp): the worst tetrahedra get better, the
// mesh's smallest angle never gets worse, fixed nodes stay bitwise, surface
// nodes stay on their surface, no tetrahedron inverts.
#include <gtest/gtest.h>

#include <cmath>

#include "mesh/fsi_mesher.hpp"
#include "mesh/node_relocation.hpp"
#include "fem/tetrahedron.hpp"

using namespace tunica::mesh;
namespace fem = tunica::fem;
using Eigen::Vector3d;

namespace {

double smallest(const std::vector<Vector3d>& x, const std::vector<std::array<int, 4>>& tets, double* min_volume) {
  double q = 180;
  *min_volume = INFINITY;
  for (const auto& t : tets) {
    const auto &a = x[size_t(t[0])], &b = x[size_t(t[1])], &c = x[size_t(t[2])], &d = x[size_t(t[3])];
    q = std::min(q, min_dihedral_deg(a, b, c, d));
    *min_volume = std::min(*min_volume, fem::tet_volume(a, b, c, d));
  }
  return q;
}

// Orients the tets positively; returns the mesh's smallest dihedral angle.
double orient(const std::vector<Vector3d>& x, std::vector<std::array<int, 4>>& tets) {
  for (auto& t : tets)
    if (fem::tet_volume(x[size_t(t[0])], x[size_t(t[1])], x[size_t(t[2])], x[size_t(t[3])]) < 0) std::swap(t[2], t[3]);
  double vol = 0;
  const double q = smallest(x, tets, &vol);
  EXPECT_GT(vol, 0);
  return q;
}

}  // namespace

// The octahedron |x|+|y|+|z| <= 1 as 8 tets around a free centre node: with
// the centre at the origin each is a corner tet (smallest angle 54.74 deg,
// acos(1/sqrt 3)); pushed toward a face the tets there flatten.
TEST(NodeRelocation, AFreeNodeMovesBackToWhereItsTetsAreGood) {
  std::vector<Vector3d> x = {{0.55, 0.3, 0.1}, {1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  std::vector<std::array<int, 4>> tets;
  for (int a : {1, 2})
    for (int b : {3, 4})
      for (int c : {5, 6}) tets.push_back({0, a, b, c});
  const double before = orient(x, tets);
  const auto fixed = x;
  std::vector<NodeFreedom> freedom(x.size(), NodeFreedom::fixed);
  freedom[0] = NodeFreedom::free;
  RelocationOptions options;
  options.target_deg = 50, options.sweeps = 200;
  const auto r = relocate_nodes(x, tets, freedom, [](int, const Vector3d& p) { return p; }, options);
  double vol = 0;
  const double after = smallest(x, tets, &vol);
  std::cout << "octahedron: smallest dihedral " << before << " -> " << after << " deg, centre at "
            << x[0].transpose() << ", " << r.moves << " moves\n";
  EXPECT_NEAR(r.before_deg, before, 1e-12);
  EXPECT_NEAR(r.after_deg, after, 1e-12);
  EXPECT_LT(before, 25);
  EXPECT_GT(after, 50);
  EXPECT_GT(vol, 0);
  for (size_t i = 1; i < x.size(); ++i) EXPECT_EQ(x[i], fixed[i]) << i;
}

// A fan of 8 tets from a fixed apex over a 3x3 grid on z = 0 whose centre node
// lies on the plane (projected back onto it) and was pushed next to a corner:
// it moves back along the plane, never off it.
TEST(NodeRelocation, ASurfaceNodeStaysOnItsSurface) {
  std::vector<Vector3d> x;
  for (int j = 0; j < 3; ++j)
    for (int i = 0; i < 3; ++i) x.emplace_back(i, j, 0);
  x[4] = Vector3d(1.85, 1.8, 0);  // the centre, near corner 8
  x.emplace_back(1, 1, 1);         // apex, node 9
  std::vector<std::array<int, 4>> tets;
  for (int j = 0; j < 2; ++j)
    for (int i = 0; i < 2; ++i) {
      const int a = 3 * j + i, b = a + 1, c = a + 3, d = a + 4;
      tets.push_back({a, b, d, 9});
      tets.push_back({a, d, c, 9});
    }
  const double before = orient(x, tets);
  const auto start = x;
  std::vector<NodeFreedom> freedom(x.size(), NodeFreedom::fixed);
  freedom[4] = NodeFreedom::on_surface;
  int projections = 0;
  const auto plane = [&](int v, const Vector3d& p) {
    EXPECT_EQ(v, 4);
    ++projections;
    return Vector3d(p.x(), p.y(), 0);
  };
  RelocationOptions options;
  options.sweeps = 100;
  options.target_deg = 30;
  relocate_nodes(x, tets, freedom, plane, options);
  double vol = 0;
  const double after = smallest(x, tets, &vol);
  std::cout << "plane fan: smallest dihedral " << before << " -> " << after << " deg, centre at " << x[4].transpose()
            << "\n";
  EXPECT_GT(projections, 0);
  EXPECT_EQ(x[4].z(), 0.0);
  EXPECT_GT(after, before + 5);
  EXPECT_LT((x[4] - Vector3d(1, 1, 0)).norm(), 0.5);
  EXPECT_GT(vol, 0);
  for (size_t i = 0; i < x.size(); ++i)
    if (i != 4) EXPECT_EQ(x[i], start[i]) << i;
}

// Nothing to do: a mesh without a tet under the target is left bitwise.
TEST(NodeRelocation, LeavesGoodTetsAlone) {
  std::vector<Vector3d> x = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  std::vector<std::array<int, 4>> tets = {{0, 1, 2, 3}};
  orient(x, tets);
  const auto start = x;
  const std::vector<NodeFreedom> freedom(4, NodeFreedom::free);
  const auto r = relocate_nodes(x, tets, freedom, [](int, const Vector3d& p) { return p; });
  EXPECT_EQ(r.moves, 0);
  EXPECT_EQ(r.bad_before, 0);
  EXPECT_EQ(x, start);
}
