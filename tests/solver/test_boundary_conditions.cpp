// case.yaml `boundary_conditions` to nodal constraints, on a hand-made
// annulus (the wall's end face of a tube: radii 1 to 1.2, three rings of 24
// nodes, in the plane z = 0): fixed_axial's radial line (the curved-tube
// benchmark's marked nodes, paper Sec. 3.2).
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <cmath>

#include "core/error.hpp"
#include "solver/boundary_conditions.hpp"

using tunica::ConfigNode;
using tunica::InputError;
using namespace tunica::solver;

namespace {

constexpr int kAround = 24, kRings = 3;

// Node k of ring j at angle 2 pi k / 24 (ring j shifted by half a step when
// odd, so that one ring has no node on the x axis: the line takes the
// nearest within half an edge).
tunica::data::TetMesh annulus() {
  tunica::data::TetMesh m;
  m.file = "annulus.msh";
  for (int j = 0; j < kRings; ++j)
    for (int k = 0; k < kAround; ++k) {
      const double a = 2 * M_PI * (k + 0.5 * (j % 2)) / kAround, r = 1 + 0.1 * j;
      m.nodes.emplace_back(r * std::cos(a), r * std::sin(a), 0.0);
    }
  auto& tris = m.faces["wall_inlet"];
  for (int j = 0; j + 1 < kRings; ++j)
    for (int k = 0; k < kAround; ++k) {
      const int a = j * kAround + k, b = j * kAround + (k + 1) % kAround;
      const int c = (j + 1) * kAround + k, d = (j + 1) * kAround + (k + 1) % kAround;
      tris.push_back({a, b, d});
      tris.push_back({a, d, c});
    }
  m.n_original_nodes = m.nodes.size();
  return m;
}

ConfigNode section(const std::string& yaml) {
  return ConfigNode(YAML::Load(yaml), "case.yaml", "boundary_conditions", "coarse");
}

}  // namespace

TEST(BoundaryConditions, ARadialLineMovesOnlyRadiallyTheRestOnlyInPlane) {
  const auto mesh = annulus();
  const auto bcs = read_boundary_conditions(section("wall_inlet: {type: fixed_axial, radial_line: [1, 0, 3]}"), mesh);
  ASSERT_EQ(bcs.size(), 1u);
  // The line: ring 0 and ring 2 at angle 0; ring 1's nodes at +-7.5 deg are
  // 0.144 from the x axis, more than half the mean edge length (0.127).
  std::vector<int> line = bcs[0].line_nodes;
  std::sort(line.begin(), line.end());
  EXPECT_EQ(line, (std::vector<int>{0, 2 * kAround}));
  const auto c = build_constraints(bcs, mesh);
  for (int v = 0; v < int(mesh.nodes.size()); ++v) {
    const auto* b = c.basis(v);
    ASSERT_NE(b, nullptr) << v;
    const bool on_line = v == 0 || v == 2 * kAround;
    ASSERT_EQ(b->n_constrained, on_line ? 2 : 1) << v;
    // The free directions (the last columns of Q): e_r on the line, the
    // plane z = 0 elsewhere.
    const Eigen::Vector3d e_r = Eigen::Vector3d(mesh.nodes[size_t(v)].x(), mesh.nodes[size_t(v)].y(), 0).normalized();
    for (int col = b->n_constrained; col < 3; ++col) {
      const Eigen::Vector3d free = b->Q.col(col);
      EXPECT_NEAR(free.z(), 0, 1e-12) << v;
      if (on_line) EXPECT_NEAR(std::abs(free.dot(e_r)), 1, 1e-12) << v;
    }
  }
}

TEST(BoundaryConditions, ARadialLineAlongTheAxisOrMissingTheFaceIsRefused) {
  const auto mesh = annulus();
  try {
    read_boundary_conditions(section("wall_inlet: {type: fixed_axial, radial_line: [0, 0, 2]}"), mesh);
    FAIL() << "a line along the axis was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("boundary_conditions.wall_inlet.radial_line"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("parallel to the axis"), std::string::npos) << e.what();
  }
  // A ray from the centroid that no node of the face lies on: half the
  // annulus (y > 0), the ray toward -y crosses its hole only.
  tunica::data::TetMesh half = mesh;  // the half y > 0.05 only
  auto& tris = half.faces["wall_inlet"];
  tris.erase(std::remove_if(tris.begin(), tris.end(),
                            [&](const std::array<int, 3>& t) {
                              for (int v : t)
                                if (mesh.nodes[size_t(v)].y() < 0.05) return true;
                              return false;
                            }),
             tris.end());
  try {
    read_boundary_conditions(section("wall_inlet: {type: fixed_axial, radial_line: [0, -1, 0]}"), half);
    FAIL() << "a ray off the face was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("no node of face 'wall_inlet'"), std::string::npos) << e.what();
  }
}
