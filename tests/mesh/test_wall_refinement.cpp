// Elements across the wall by edge bisection (common/mesh/wall_refinement.hpp)
// on a one-layer slab of Kuhn tets whose interface rays run up the box
// edges (one piece each): afterwards every ray crosses the requested count
// (wall_elements_across, the measure of mesh-quality.json), while the volume,
// the area of every tagged surface, the interface triangles and the old
// nodes are what they were, and every face inside is shared by two tets.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cstdio>
#include <map>
#include <set>

#include "mesh/node_relocation.hpp"
#include "mesh/quality.hpp"
#include "fem/tetrahedron.hpp"
#include "mesh/wall_refinement.hpp"
#include "tube_mesh.hpp"

using namespace tunica;
using namespace tunica::testing;
using Eigen::Vector3d;

namespace {

auto slab_tags = [](const std::string& side) {
  return side == "bottom" ? std::string("interface") : side == "top" ? std::string("exterior") : std::string("wall_side");
};

double volume(const mesh::FsiMesh& m) {
  double v = 0;
  for (const auto& t : m.tets) v += fem::tet_volume(m.nodes[size_t(t[0])], m.nodes[size_t(t[1])], m.nodes[size_t(t[2])], m.nodes[size_t(t[3])]);
  return v;
}

std::map<int, double> area_per_tag(const mesh::FsiMesh& m) {
  std::map<int, double> a;
  for (size_t f = 0; f < m.faces.size(); ++f) {
    const auto& t = m.faces[f];
    const Vector3d& p = m.nodes[size_t(t[0])];
    a[m.face_tag[f]] += 0.5 * (m.nodes[size_t(t[1])] - p).cross(m.nodes[size_t(t[2])] - p).norm();
  }
  return a;
}

std::set<std::array<int, 3>> sorted_faces(const mesh::FsiMesh& m, const std::string& name) {
  std::set<std::array<int, 3>> out;
  for (size_t f = 0; f < m.faces.size(); ++f)
    if (m.face_names[size_t(m.face_tag[f] - 1)] == name) {
      auto t = m.faces[f];
      std::sort(t.begin(), t.end());
      out.insert(t);
    }
  return out;
}

double smallest_dihedral(const mesh::FsiMesh& m) {
  double worst = 180;
  for (const auto& t : m.tets)
    worst = std::min(worst, mesh::min_dihedral_deg(m.nodes[size_t(t[0])], m.nodes[size_t(t[1])], m.nodes[size_t(t[2])],
                                                   m.nodes[size_t(t[3])]));
  return worst;
}

}  // namespace

TEST(WallRefinement, BisectionGivesEveryRayTheRequestedCountAndKeepsTheSurfaces) {
  auto m = kuhn_block(3, 3, {0, 1}, 2, 0, 0, slab_tags);
  m.wall_elements = 3;
  m.from_prism.assign(m.tets.size(), 1);
  const auto before = mesh::wall_elements_across(m);
  ASSERT_GT(before.samples, 0);
  EXPECT_EQ(before.max, 1) << "one layer: each ray up a box edge is one piece";
  const double volume0 = volume(m), worst0 = smallest_dihedral(m);
  const auto area0 = area_per_tag(m);
  const auto interface0 = sorted_faces(m, "interface");
  const auto nodes0 = m.nodes;

  const auto r = mesh::refine_wall_across(m, 3);
  EXPECT_EQ(r.rays_under_before, before.samples);
  EXPECT_EQ(r.rays_under_after, 0);
  EXPECT_GE(r.bisections, 2 * before.samples) << "two cuts a ray at least (1 -> 3 pieces)";
  const auto after = mesh::wall_elements_across(m);
  EXPECT_EQ(after.samples, before.samples);
  EXPECT_EQ(after.rejected, before.rejected);
  EXPECT_GE(after.min, 3);
  EXPECT_EQ(after.under_requested, 0);

  EXPECT_NEAR(volume(m), volume0, 1e-12);
  for (const auto& [tag, a] : area_per_tag(m)) EXPECT_NEAR(a, area0.at(tag), 1e-12) << m.face_names[size_t(tag - 1)];
  EXPECT_EQ(sorted_faces(m, "interface"), interface0) << "the interface is never cut";
  for (size_t v = 0; v < nodes0.size(); ++v) EXPECT_EQ(m.nodes[v], nodes0[v]);
  EXPECT_EQ(m.region.size(), m.tets.size());
  EXPECT_EQ(m.from_prism.size(), m.tets.size());
  for (size_t e = 0; e < m.tets.size(); ++e) {
    const auto& t = m.tets[e];
    EXPECT_GT(fem::tet_volume(m.nodes[size_t(t[0])], m.nodes[size_t(t[1])], m.nodes[size_t(t[2])], m.nodes[size_t(t[3])]), 0) << e;
  }
  // Conforming: a face is shared by two tets, or is one of the tagged triangles.
  const auto count = face_counts(m.tets);
  std::set<std::array<int, 3>> tagged;
  for (const auto& name : m.face_names)
    for (const auto& f : sorted_faces(m, name)) tagged.insert(f);
  for (const auto& [f, c] : count) {
    EXPECT_LE(c, 2);
    EXPECT_EQ(c == 1, tagged.count(f) == 1) << f[0] << " " << f[1] << " " << f[2];
  }
  EXPECT_EQ(tagged.size(), m.faces.size()) << "no tagged triangle twice";
  // The floor: no new tet under min(8 deg, the worst of the tets it replaced).
  std::printf("%ld rays, %ld cuts in %d rounds; smallest dihedral %.2f -> %.2f deg\n", r.rays_under_before,
              r.bisections, r.rounds, worst0, smallest_dihedral(m));
  EXPECT_GE(smallest_dihedral(m), std::min(8.0, worst0) - 1e-9);
}

TEST(WallRefinement, ACutThatWouldMakeAWorseTetIsRefused) {
  // A slab 0.1 thick on unit boxes: its Kuhn tets are flat already, and
  // halving a vertical edge makes them flatter still (under 8 deg and under
  // the worst of the tets it replaces): no cut, the mesh as it was.
  auto m = kuhn_block(2, 2, {0, 0.1}, 2, 0, 0, slab_tags);
  const auto tets0 = m.tets;
  const auto r = mesh::refine_wall_across(m, 2);
  EXPECT_GT(r.rays_under_before, 0);
  EXPECT_EQ(r.rays_under_after, r.rays_under_before);
  EXPECT_EQ(r.bisections, 0);
  EXPECT_EQ(m.tets, tets0);
  EXPECT_EQ(m.nodes.size(), 18u);
}

TEST(WallRefinement, ASliverOnAFoldOfTheInterfaceIsSplitByItsInnerEdge) {
  // The interface folds along ab (a shallow valley: c and d 0.02 above it);
  // the tet abcd lies on both interface triangles, its four nodes fixed for
  // the wall's relocation: a sliver of 2.6 deg that no move can lift. Above
  // it two tets to the apex e, on the exterior. The one edge of abcd on no
  // tagged triangle, cd, is cut; its midpoint, the one free node, lets the
  // relocation lift the halves (still flat on the fold until it moves).
  mesh::FsiMesh m;
  const double h = 0.02;
  m.nodes = {{0, 0, 0}, {0, 1, 0}, {-1, 0.5, h}, {1, 0.5, h}, {0, 0.5, 1}};  // a b c d e
  auto positive = [&](std::array<int, 4> t) {
    const auto& x = m.nodes;
    if (fem::tet_volume(x[size_t(t[0])], x[size_t(t[1])], x[size_t(t[2])], x[size_t(t[3])]) < 0) std::swap(t[2], t[3]);
    return t;
  };
  m.tets = {positive({0, 1, 2, 3}), positive({0, 2, 3, 4}), positive({1, 2, 3, 4})};
  m.region = {2, 2, 2};
  m.from_prism = {0, 0, 0};
  m.face_names = {"interface", "exterior"};
  m.faces = {{0, 1, 2}, {0, 3, 1}, {0, 4, 2}, {0, 3, 4}, {1, 2, 4}, {1, 4, 3}};
  m.face_tag = {1, 1, 2, 2, 2, 2};
  const double volume0 = volume(m), worst0 = smallest_dihedral(m);
  ASSERT_LT(worst0, 5);
  const auto faces0 = m.faces;

  EXPECT_EQ(mesh::split_pinned_slivers(m, 5), 1);
  ASSERT_EQ(m.nodes.size(), 6u);
  EXPECT_NEAR((m.nodes[5] - Vector3d(0, 0.5, h)).norm(), 0, 1e-15) << "the midpoint of cd";
  EXPECT_EQ(m.tets.size(), 6u) << "every tet on cd cut";
  EXPECT_EQ(m.faces, faces0) << "no tagged triangle has cd";
  EXPECT_NEAR(volume(m), volume0, 1e-15);
  for (const auto& [f, c] : face_counts(m.tets)) EXPECT_LE(c, 2);
  for (const auto& t : m.tets)
    EXPECT_GT(fem::tet_volume(m.nodes[size_t(t[0])], m.nodes[size_t(t[1])], m.nodes[size_t(t[2])], m.nodes[size_t(t[3])]), 0);
  std::vector<mesh::NodeFreedom> freedom(m.nodes.size(), mesh::NodeFreedom::fixed);
  freedom[5] = mesh::NodeFreedom::free;
  const auto moved = mesh::relocate_nodes(m.nodes, m.tets, freedom, [](int, const Vector3d& x) { return x; });
  std::printf("smallest dihedral %.2f -> %.2f deg (%d moves)\n", worst0, smallest_dihedral(m), moved.moves);
  EXPECT_GT(smallest_dihedral(m), 4 * worst0);
  EXPECT_NEAR(volume(m), volume0, 1e-15);
  // A second call finds nothing to cut: no tet under 5 deg has four fixed nodes.
  EXPECT_EQ(mesh::split_pinned_slivers(m, std::min(5.0, smallest_dihedral(m))), 0);
}
