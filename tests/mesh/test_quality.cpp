// Mesh quality (common/mesh/quality.hpp) against independent numbers:
// scaled Jacobians of tets with known values, dihedral and Jacobian
// histograms of a hand-built mesh, elements across a hand-built layered slab
// (3 Kuhn tets per box layer along a vertical line), boundary-layer steps of
// a hand-built stack, and the straight-tube mesh of build_fsi_mesh.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <numeric>
#include <set>

#include "mesh/quality.hpp"
#include "fem/tetrahedron.hpp"
#include "tube_mesh.hpp"

using namespace tunica;
using namespace tunica::testing;
using Eigen::Vector3d;

namespace {

const Vector3d O(0, 0, 0), X(1, 0, 0), Y(0, 1, 0), Z(0, 0, 1);

// Regular tet of edge sqrt(2) (alternate corners of the unit cube), positive order.
const Vector3d R0(0, 0, 0), R1(1, 1, 0), R2(0, 1, 1), R3(1, 0, 1);

long sum(const std::vector<long>& v) { return std::accumulate(v.begin(), v.end(), 0L); }

}  // namespace

TEST(ScaledJacobian, RegularTetIsOne) {
  ASSERT_GT(fem::tet_volume(R0, R1, R2, R3), 0);
  EXPECT_NEAR(mesh::scaled_jacobian(R0, R1, R2, R3), 1.0, 1e-12);
  // Any size, any even permutation.
  EXPECT_NEAR(mesh::scaled_jacobian(3 * R1, 3 * R2, 3 * R0, 3 * R3), 1.0, 1e-12);
}

TEST(ScaledJacobian, RightCornerTetIsOneOverSqrt2) {
  // Corner O: edges 1, 1, 1 (sqrt(2) J / L = sqrt(2)); corners X, Y, Z: edges
  // 1, sqrt(2), sqrt(2), so sqrt(2) * 1 / 2: the minimum is 1/sqrt(2).
  EXPECT_NEAR(mesh::scaled_jacobian(O, X, Y, Z), 1 / std::sqrt(2.0), 1e-12);
  // The Kuhn tet of the unit cube (0, x, x+y, x+y+z): J = 1, worst corners
  // have edges 1, sqrt(2), sqrt(3): sqrt(2) / sqrt(6) = 1/sqrt(3).
  EXPECT_NEAR(mesh::scaled_jacobian(O, X, X + Y, X + Y + Z), 1 / std::sqrt(3.0), 1e-12);
}

TEST(ScaledJacobian, FlatTetIsZeroAndInvertedIsNegative) {
  EXPECT_NEAR(mesh::scaled_jacobian(O, X, Y, Vector3d(0.3, 0.4, 0)), 0.0, 1e-15);
  EXPECT_EQ(mesh::scaled_jacobian(O, O, O, O), 0.0);
  EXPECT_NEAR(mesh::scaled_jacobian(O, Y, X, Z), -1 / std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(mesh::scaled_jacobian(R0, R2, R1, R3), -1.0, 1e-12);
  EXPECT_LT(mesh::scaled_jacobian(O, X, Y, Vector3d(0.2, 0.2, -1e-3)), 0);
}

TEST(RegionQuality, HistogramsOfAHandBuiltMesh) {
  // Region 2: the unit cube as 6 Kuhn tets (dihedral angles 45, 45, 60, 90,
  // 90, 90: minimum 45 -> bin 4; SJ 1/sqrt(3) = 0.577 -> bin (0.577 + 1) / 0.1 = 15).
  auto m = kuhn_block(1, 1, {0, 1}, 2, 0, 0, [](const std::string&) { return ""; });
  ASSERT_EQ(m.tets.size(), 6u);
  // Region 1: the regular tet (70.53 deg -> bin 7, SJ 1 -> last bin 19) and the
  // right-corner tet (54.74 deg at its slanted face -> bin 5, SJ 0.707 -> bin 17).
  const int base = int(m.nodes.size());
  for (const auto& p : {R0, R1, R2, R3}) m.nodes.push_back(p + Vector3d(5, 0, 0));
  for (const auto& p : {O, X, Y, Z}) m.nodes.push_back(p + Vector3d(10, 0, 0));
  m.tets.push_back({base, base + 1, base + 2, base + 3});
  m.tets.push_back({base + 4, base + 5, base + 6, base + 7});
  m.region.push_back(1);
  m.region.push_back(1);

  const auto wall = mesh::region_quality(m.nodes, m.tets, m.region, 2);
  EXPECT_EQ(wall.tets, 6);
  EXPECT_EQ(wall.nodes, 8);
  EXPECT_NEAR(wall.volume, 1.0, 1e-12);
  EXPECT_NEAR(wall.min_dihedral_deg, 45.0, 1e-9);
  ASSERT_EQ(wall.dihedral.counts.size(), 18u);
  EXPECT_EQ(wall.dihedral.counts[4], 6);
  EXPECT_EQ(sum(wall.dihedral.counts), 6);
  EXPECT_NEAR(wall.min_scaled_jacobian, 1 / std::sqrt(3.0), 1e-12);
  ASSERT_EQ(wall.scaled_jacobian.counts.size(), 20u);
  EXPECT_EQ(wall.scaled_jacobian.counts[15], 6);

  const auto fluid = mesh::region_quality(m.nodes, m.tets, m.region, 1);
  EXPECT_EQ(fluid.tets, 2);
  EXPECT_EQ(fluid.nodes, 8);
  EXPECT_NEAR(fluid.volume, 1.0 / 3.0 + 1.0 / 6.0, 1e-12);
  EXPECT_NEAR(fluid.min_dihedral_deg, std::acos(1 / std::sqrt(3.0)) * 180 / M_PI, 1e-9);
  EXPECT_EQ(fluid.dihedral.counts[5], 1);
  EXPECT_EQ(fluid.dihedral.counts[7], 1);
  EXPECT_EQ(sum(fluid.dihedral.counts), 2);
  EXPECT_NEAR(fluid.min_scaled_jacobian, 1 / std::sqrt(2.0), 1e-12);
  EXPECT_EQ(fluid.scaled_jacobian.counts[17], 1);
  EXPECT_EQ(fluid.scaled_jacobian.counts[19], 1);

  // The report carries the same numbers.
  m.face_names = {"interface"};
  const auto j = mesh::quality_report(m);
  EXPECT_EQ(j["regions"]["wall"]["dihedral_histogram_10deg"][4].get<long>(), 6);
  EXPECT_EQ(j["regions"]["fluid"]["scaled_jacobian_histogram"]["counts"][17].get<long>(), 1);
  EXPECT_NEAR(j["regions"]["fluid"]["min_scaled_jacobian"].get<double>(), 1 / std::sqrt(2.0), 1e-12);
}

TEST(Histogram, BinsAndClamping) {
  mesh::Histogram h(-1, 0.1, 20);
  for (double x : {-5.0, -1.0, -0.95, 0.0, 0.05, 0.999, 1.0, 7.0}) h.add(x);
  EXPECT_EQ(h.counts[0], 3);   // below lo, -1, -0.95
  EXPECT_EQ(h.counts[10], 2);  // 0, 0.05
  EXPECT_EQ(h.counts[19], 3);  // 0.999, 1, above
}

namespace {
auto wall_tags = [](const std::string& side) {
  return side == "bottom" ? std::string("interface") : side == "top" ? std::string("exterior") : std::string("wall_side");
};
}  // namespace

TEST(WallElementsAcross, VerticalLineThroughKuhnLayersCrossesThreePerLayer) {
  // A vertical line at a generic (x, y) meets the orderings of the box's
  // local coordinates (x, y, z) it passes: z below both, between, above: 3
  // of the 6 Kuhn tets per box layer. Layers of unequal height.
  const std::vector<double> z = {0, 0.5, 1.2, 2.0};
  const auto m = kuhn_block(4, 4, z, 2, 0, 0, wall_tags);
  for (const Vector3d& p : {Vector3d(1.3, 1.6, 0), Vector3d(2.71, 0.42, 0), Vector3d(3.9, 3.1, 0)}) {
    const auto w = mesh::walk_ray(m, 2, -1, p, Vector3d(0, 0, 1));
    EXPECT_TRUE(w.reached) << p.transpose();
    EXPECT_EQ(w.elements, 9) << p.transpose();
    EXPECT_NEAR(w.length, 2.0, 1e-9);
  }
  // A ray along a box edge stays on tet faces: no interior crossed.
  const auto edge = mesh::walk_ray(m, 2, -1, Vector3d(2, 2, 0), Vector3d(0, 0, 1));
  EXPECT_EQ(edge.elements, 0);
  EXPECT_EQ(edge.steps, 3);  // one tet of the edge's ring per layer, walked through
  EXPECT_TRUE(edge.reached);
}

TEST(WallElementsAcross, NormalRaysFromTheInterfaceNodesOfAShearedSlab) {
  // The slab is sheared (node (i, j, k) at (i + 0.05 z, j + 0.11 z, z)), so the
  // vertical ray from bottom node (i, j) runs inside column (i-1, j-1): local
  // coordinates (1 - 0.05 z, 1 - 0.11 z, z - k) change order twice per layer,
  // 3 tets per layer, 3 layers: 9. Nodes with i = 0 or j = 0 start outside the
  // slab and are rejected.
  const int n = 4;
  const auto m = kuhn_block(n, n, {0, 1, 2, 3}, 2, 0.05, 0.11, wall_tags);
  const auto normals = mesh::interface_normals(m);
  for (int v = 0; v < (n + 1) * (n + 1); ++v) EXPECT_NEAR((normals[size_t(v)] - Z).norm(), 0, 1e-12) << v;
  const auto w = mesh::wall_elements_across(m);
  EXPECT_EQ(w.samples, n * n);
  EXPECT_EQ(w.rejected, 2 * n + 1);
  EXPECT_EQ(w.min, 9);
  EXPECT_EQ(w.max, 9);
  EXPECT_DOUBLE_EQ(w.mean, 9.0);
  EXPECT_NEAR(w.thickness_mean, 3.0, 1e-9);
  ASSERT_EQ(w.histogram.size(), 10u);
  EXPECT_EQ(w.histogram[9], n * n);
  // Every other node.
  const auto half = mesh::wall_elements_across(m, 2);
  EXPECT_EQ(half.samples + half.rejected, ((n + 1) * (n + 1) + 1) / 2);
}

TEST(WallElementsAcross, NormalRaysUpStraightColumnsCountOnePiecePerLayer) {
  // Unsheared: the normal ray from an inner interface node runs up a vertical
  // box edge, along tet edges only (0 interiors crossed): the count is the
  // pieces the layers cut it into, one per layer, as for an extruded wall.
  const int n = 3;
  const auto m = kuhn_block(n, n, {0, 0.4, 1.0, 1.3, 2.0}, 2, 0, 0, wall_tags);
  const Vector3d inner(1, 2, 0);
  const auto w = mesh::walk_ray(m, 2, -1, inner, Vector3d(0, 0, 1));
  EXPECT_EQ(w.elements, 0);
  EXPECT_EQ(w.steps, 4);
  EXPECT_TRUE(w.reached);
  const auto across = mesh::wall_elements_across(m);
  EXPECT_GE(across.samples, (n - 1) * (n - 1));  // at least the inner nodes
  EXPECT_EQ(across.min, 4);
  EXPECT_EQ(across.max, 4);
  EXPECT_NEAR(across.thickness_mean, 2.0, 1e-9);
}

TEST(BoundaryLayer, StepsOfAHandBuiltStack) {
  // Fluid below the interface z = 0: layers 0.1, 0.2, 0.4 (wall first), then a core box.
  auto m = kuhn_block(3, 2, {-1.7, -0.7, -0.3, -0.1, 0}, 1, 0, 0, [](const std::string& side) {
    return side == "top" ? std::string("interface") : std::string("inlet");
  });
  m.heights = {0.1, 0.2, 0.4};
  auto bl = mesh::boundary_layer_measure(m, 1, 0.9, 100);
  EXPECT_EQ(bl.samples, 4 * 3);
  EXPECT_EQ(bl.rejected, 0);
  ASSERT_EQ(bl.mean_steps.size(), 3u);
  for (size_t k = 0; k < 3; ++k) EXPECT_NEAR(bl.mean_steps[k], m.heights[k], 1e-12);
  ASSERT_EQ(bl.mean_ratios.size(), 2u);
  EXPECT_NEAR(bl.mean_ratios[0], 0.5, 1e-12);
  EXPECT_NEAR(bl.mean_ratios[1], 0.5, 1e-12);
  EXPECT_NEAR(bl.max_relative_deviation, 0, 1e-12);
  ASSERT_EQ(bl.steps.size(), 12u);
  // Requested heights that the mesh misses by 20 % in the third layer.
  m.heights = {0.1, 0.2, 0.5};
  bl = mesh::boundary_layer_measure(m);
  EXPECT_NEAR(bl.max_relative_deviation, 0.2, 1e-12);
  EXPECT_NEAR(bl.mean_relative_deviation, 0.2 / 3, 1e-12);
  // More layers requested than there are aligned edges: 5 steps break off at the bottom.
  m.heights = {0.1, 0.2, 0.4, 1.0, 1.0};
  bl = mesh::boundary_layer_measure(m);
  EXPECT_EQ(bl.samples, 0);
  EXPECT_EQ(bl.rejected, 12);
}

TEST(StraightTubeQuality, ReportOfTheFsiMesh) {
  const auto& tube = straight_tube();
  ASSERT_TRUE(tube.error.empty()) << tube.error;
  const auto& m = tube.mesh;
  const auto j = mesh::quality_report(m);
  std::cout << j.dump(1).substr(0, 4000) << "\n";
  for (const std::string r : {"fluid", "wall"}) {
    const auto& q = j["regions"][r];
    EXPECT_GT(q["min_scaled_jacobian"].get<double>(), 0) << r;
    EXPECT_EQ(q["dihedral_histogram_10deg"].get<std::vector<long>>().size(), 18u);
    EXPECT_EQ(sum(q["dihedral_histogram_10deg"].get<std::vector<long>>()), q["tetrahedra"].get<long>()) << r;
    EXPECT_EQ(sum(q["scaled_jacobian_histogram"]["counts"].get<std::vector<long>>()), q["tetrahedra"].get<long>());
  }
  // The dihedral part agrees with the mesher's own quality file.
  TempDir d("meshq-json");
  mesh::write_quality_json(d / "q.json", m);
  nlohmann::json old;
  std::ifstream(d / "q.json") >> old;
  for (const std::string r : {"fluid", "wall"})
    for (const std::string k : {"nodes", "tetrahedra", "min_dihedral_deg", "dihedral_histogram_10deg", "volume"})
      EXPECT_EQ(old["regions"][r][k], j["regions"][r][k]) << r << " " << k;

  // Wall: thickness delta r = 0.03 cm along the normal, a few tets across.
  const auto& w = j["wall_elements_across"];
  const long interface_nodes = w["samples"].get<long>() + w["rejected"].get<long>();
  EXPECT_GT(w["samples"].get<long>(), 0.9 * interface_nodes);
  // The rejected rays are those of the rim nodes (in the cap planes: the ray
  // runs in the annular cap face, crossing no tet interior).
  std::set<int> interface, rim;
  for (size_t f = 0; f < m.faces.size(); ++f)
    if (m.face_names[size_t(m.face_tag[f] - 1)] == "interface") interface.insert(m.faces[f].begin(), m.faces[f].end());
  for (size_t f = 0; f < m.faces.size(); ++f)
    if (m.face_names[size_t(m.face_tag[f] - 1)].rfind("wall_", 0) == 0)
      for (int v : m.faces[f])
        if (interface.count(v)) rim.insert(v);
  std::cout << rim.size() << " rim nodes, " << w["rejected"] << " rejected rays\n";
  EXPECT_EQ(long(interface.size()), interface_nodes);
  EXPECT_LE(w["rejected"].get<long>(), long(rim.size()));
  EXPECT_GE(w["min"].get<int>(), 1);
  EXPECT_GE(w["mean"].get<double>(), 1.0);
  EXPECT_NEAR(w["thickness_mean"].get<double>(), kTubeDelta * kTubeRadius, 0.05 * kTubeDelta * kTubeRadius);

  // Boundary layer: the steps are the requested heights within 10 %.
  const auto bl = mesh::boundary_layer_measure(m);
  std::cout << "boundary layer: " << bl.samples << " samples, " << bl.rejected << " rejected, deviation mean "
            << bl.mean_relative_deviation << " max " << bl.max_relative_deviation << "\n";
  EXPECT_GT(bl.samples, 0.9 * (bl.samples + bl.rejected));
  ASSERT_EQ(bl.mean_steps.size(), size_t(kTubeLayers));
  for (size_t k = 0; k < bl.mean_steps.size(); ++k) EXPECT_NEAR(bl.mean_steps[k] / m.heights[k], 1.0, 0.10) << k;
  EXPECT_LT(bl.max_relative_deviation, 0.10);
  for (double r : bl.mean_ratios) EXPECT_NEAR(r, kTubeRatio, 0.1 * kTubeRatio);
}
