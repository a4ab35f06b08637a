// io/surface_render: the outer faces of a tetrahedral mesh, a headless
// rendering checked pixel by pixel against where the projection must put
// each surface and which one the depth test must keep, and a results.xdmf
// step turned into a scene (region, warp, field).
#include <gtest/gtest.h>

#include <limits>

#include <Eigen/Geometry>

#include <cmath>
#include <filesystem>
#include <set>

#include "../support/testing.hpp"
#include "core/error.hpp"
#include "io/surface_render.hpp"
#include "io/xdmf.hpp"

namespace tunica::testing {
namespace {

using Eigen::Vector3d;
using io::Color;

// The unit cube as 6 tetrahedra around the diagonal (0,0,0)-(1,1,1).
void unit_cube(std::vector<Vector3d>& p, std::vector<std::array<int, 4>>& tets) {
  for (int k = 0; k < 8; ++k) p.emplace_back(k & 1, (k >> 1) & 1, (k >> 2) & 1);
  tets = {{0, 1, 3, 7}, {0, 3, 2, 7}, {0, 2, 6, 7}, {0, 6, 4, 7}, {0, 4, 5, 7}, {0, 5, 1, 7}};
}

TEST(SurfaceRender, TheBoundaryOfACubeIsTwelveOutwardTriangles) {
  std::vector<Vector3d> p;
  std::vector<std::array<int, 4>> tets;
  unit_cube(p, tets);
  std::vector<int> owner;
  const auto faces = io::boundary_faces(tets, p, &owner);
  ASSERT_EQ(faces.size(), 12u);
  ASSERT_EQ(owner.size(), 12u);
  double volume = 0, area = 0;  // divergence theorem: V = 1/3 sum x.n dA; outward only if V = +1
  for (const auto& f : faces) {
    const Vector3d n2 = (p[size_t(f[1])] - p[size_t(f[0])]).cross(p[size_t(f[2])] - p[size_t(f[0])]);
    const Vector3d c = (p[size_t(f[0])] + p[size_t(f[1])] + p[size_t(f[2])]) / 3;
    volume += c.dot(n2) / 6;
    area += n2.norm() / 2;
    EXPECT_GT(n2.dot(c - Vector3d(0.5, 0.5, 0.5)), 0) << "inward face";
  }
  EXPECT_NEAR(volume, 1.0, 1e-14);
  EXPECT_NEAR(area, 6.0, 1e-14);
}

// The cube's sections: by z = 0.3 the unit square (area 1), by
// x + y + z = 1.5 the regular hexagon of side 1/sqrt(2) (area 3 sqrt(3)/4);
// every point on the plane and on its edge; none beyond the radius.
TEST(SurfaceRender, APlaneSectionOfACubeIsItsSquareOrItsHexagon) {
  std::vector<Vector3d> p;
  std::vector<std::array<int, 4>> tets;
  unit_cube(p, tets);
  struct Case {
    Vector3d point, normal;
    double area;
  };
  for (const Case& c : {Case{{0.5, 0.5, 0.3}, {0, 0, 2}, 1.0},
                        Case{{0.5, 0.5, 0.5}, {1, 1, 1}, 3 * std::sqrt(3.0) / 4}}) {
    const io::PlaneSection s = io::plane_section(tets, p, c.point, c.normal, 10);
    const Vector3d n = c.normal.normalized();
    double area = 0;
    for (const auto& t : s.triangles) {
      Vector3d x[3];
      for (int k = 0; k < 3; ++k) {
        const auto& e = s.edge[size_t(t[size_t(k)])];
        const double w = s.t[size_t(t[size_t(k)])];
        EXPECT_GE(w, 0);
        EXPECT_LE(w, 1);
        x[k] = (1 - w) * p[size_t(e[0])] + w * p[size_t(e[1])];
        EXPECT_NEAR((x[k] - c.point).dot(n), 0, 1e-14);
      }
      area += (x[1] - x[0]).cross(x[2] - x[0]).norm() / 2;
    }
    EXPECT_NEAR(area, c.area, 1e-14);
    EXPECT_EQ(s.tet_of.size(), s.triangles.size());
  }
  EXPECT_TRUE(io::plane_section(tets, p, {5, 5, 0.3}, {0, 0, 1}, 1).triangles.empty()) << "beyond the radius";
}

double distance(const std::array<int, 3>& px, const Color& c) {
  double d = 0;
  for (int k = 0; k < 3; ++k) d = std::max(d, std::abs(px[size_t(k)] - 255 * c[size_t(k)]));
  return d;
}

// Two unit squares facing the viewer: the front one (z = 0) coloured by x
// (0 to 1), the back one (z = -1) larger (x, y in [-0.5, 1.5]) and at 1.
// Looking along -z the front square must cover its own projection with
// the colour map of x, the back one only the rim around it; looking along
// +z (from behind) the back square hides the front one.
TEST(SurfaceRender, PixelsShowTheNearestSurfaceWithItsValue) {
  io::SurfaceScene s;
  s.points = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {-0.5, -0.5, -1}, {1.5, -0.5, -1}, {1.5, 1.5, -1}, {-0.5, 1.5, -1}};
  s.triangles = {{0, 1, 2}, {0, 2, 3}, {4, 5, 6}, {4, 6, 7}};
  s.values = {0, 1, 1, 0, 1, 1, 1, 1};  // per point: x on the front square
  s.lo = 0, s.hi = 1;
  TempDir dir("surface-render");
  io::SurfaceView v;  // along -z, up +y
  v.width = 900, v.height = 600;
  const std::string front = dir / "front.png";
  io::write_surface_png(front, s, v);
  ASSERT_TRUE(std::filesystem::exists(front));
  // The layout of write_surface_png: plot area [20, 730] x [50, 580], the
  // extent (2 x 2) fitted at 0.95 of the smaller side: 503.5 px per unit,
  // centred at (375, 315); x = 0.5 at the centre.
  const double scale = 0.95 * std::min(710.0, 530.0) / 2, cx = 375, cy = 315;
  auto px = [&](double x, double y) { return std::array<int, 2>{int(cx + scale * (x - 0.5)), int(cy - scale * (y - 0.5))}; };
  // The canvas write_surface_png writes (its pixels; the faces look straight
  // at the viewer, so the shading leaves the colour map's colours).
  const io::Canvas pixels = io::render_surface(s, v);
  auto at = [&](double x, double y) {
    const auto p = px(x, y);
    return pixels.pixel(p[0], p[1]);
  };
  for (double x : {0.1, 0.3, 0.5, 0.7, 0.9})
    EXPECT_LT(distance(at(x, 0.5), io::colour_map(x)), 6) << "front square at x = " << x;
  EXPECT_LT(distance(at(-0.3, 0.5), io::colour_map(1)), 6) << "the back square around the front one";
  EXPECT_LT(distance(at(0.5, 1.3), io::colour_map(1)), 6);
  const auto corner = pixels.pixel(25, 55);  // outside both squares' projection
  EXPECT_EQ(corner, (std::array<int, 3>{255, 255, 255}));
  // From behind: the back square (value 1) everywhere the front one was.
  v.direction = {0, 0, 1};
  const auto behind = io::render_surface(s, v);
  const auto mirrored = [&](double x, double y) {  // right is -x seen from behind
    const auto p = px(1 - x, y);
    return behind.pixel(p[0], p[1]);
  };
  for (double x : {0.1, 0.5, 0.9}) EXPECT_LT(distance(mirrored(x, 0.5), io::colour_map(1)), 6) << x;
}

// Strokes over a grey backdrop (a unit square at z = 0, values NaN), the
// viewer along -z: one in front (z = 0.1) in its value's colour, one behind
// (z = -0.5) hidden, the same behind within the depth slack shown, and an
// edge (no value) dark grey blended over the square.
TEST(SurfaceRender, SegmentsShowTheirColourWhereNoSurfaceHidesThem) {
  io::SurfaceScene s;
  s.points = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  s.triangles = {{0, 1, 2}, {0, 2, 3}};
  s.values = {NAN, NAN};
  s.lo = 0, s.hi = 1;
  s.segments = {{{0.2, 0.5, 0.1}, {0.8, 0.5, 0.1}, 1.0},
                {{0.2, 0.2, -0.5}, {0.8, 0.2, -0.5}, 0.0},
                {{0.5, 0.1, 0}, {0.5, 0.3, 0}, NAN}};
  io::SurfaceView v;
  v.width = 900, v.height = 600;
  // The layout of PixelsShowTheNearestSurfaceWithItsValue: a 1 x 1 extent.
  const double scale = 0.95 * std::min(710.0, 530.0), cx = 375, cy = 315;
  auto at = [&](const io::Canvas& c, double x, double y) {
    return c.pixel(int(cx + scale * (x - 0.5)), int(cy - scale * (y - 0.5)));
  };
  const io::Canvas hidden = io::render_surface(s, v);
  EXPECT_LT(distance(at(hidden, 0.5, 0.5), io::colour_map(1)), 6) << "the stroke in front";
  EXPECT_LT(distance(at(hidden, 0.35, 0.2), io::colour_map(NAN)), 6) << "the stroke behind is hidden";
  EXPECT_LT(distance(at(hidden, 0.7, 0.7), io::colour_map(NAN)), 6) << "a NaN triangle is the grey backdrop";
  const auto edge = at(hidden, 0.5, 0.2);  // 60 % dark grey over the backdrop
  EXPECT_NEAR(edge[0], 255 * (0.6 * 0.15 + 0.4 * 0.75), 6) << "an edge stroke";
  s.segment_depth_slack = 1;
  const io::Canvas shown = io::render_surface(s, v);
  EXPECT_LT(distance(at(shown, 0.35, 0.2), io::colour_map(0)), 6) << "within the slack: shown";
}

TEST(SurfaceRender, AResultsStepBecomesTheMovedSurfaceOfItsRegion) {
  TempDir dir("surface-render-results");
  // Two tetrahedra sharing the face (1, 2, 3): region 1 and region 2.
  const std::vector<double> xyz = {0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 1, 1, 1};
  const std::vector<std::int64_t> cells = {0, 1, 2, 3, 4, 3, 2, 1};
  {
    io::XdmfWriter w(dir / "results");
    w.write_mesh({xyz.data(), 5, 0}, {cells.data(), 2, 0});
    const std::vector<double> region = {1, 2};
    w.write_static("region", io::Center::kCell, 1, {region.data(), 2, 0});
    for (int k = 0; k < 2; ++k) {
      w.begin_step(0.1 * k);
      std::vector<double> u(15, 0.0);
      for (int i = 0; i < 5; ++i) u[size_t(3 * i + 2)] = 0.01 * k * (i + 1);  // z-displacement
      const std::vector<double> vm = {10.0 + k, 20.0 + k};
      w.write_field("displacement", io::Center::kNode, 3, {u.data(), 5, 0});
      w.write_field("von_mises", io::Center::kCell, 1, {vm.data(), 2, 0});
      w.end_step();
    }
  }
  io::ResultsView view;
  view.xdmf = dir / "results.xdmf";
  view.time = 0.09;  // the nearest step: t = 0.1
  view.region = 2;
  view.warp = 10;
  double t = -1;
  const io::SurfaceScene s = io::results_scene(view, &t);
  EXPECT_DOUBLE_EQ(t, 0.1);
  for (double past : {1e30, std::numeric_limits<double>::infinity()}) {  // make's RENDER_TIME, the tool's default
    io::ResultsView last = view;
    last.time = past;
    double shown = -1;
    io::results_scene(last, &shown);
    EXPECT_DOUBLE_EQ(shown, 0.1) << "a time past the end shows the last step: " << past;
  }
  ASSERT_EQ(s.triangles.size(), 4u) << "region 2 alone: one tetrahedron";
  ASSERT_EQ(s.values.size(), 4u);
  for (double v : s.values) EXPECT_EQ(v, 21.0);
  EXPECT_NEAR(s.points[4].z(), 1 + 10 * 0.01 * 5, 1e-14) << "warp times the displacement";
  EXPECT_FALSE(s.outline.empty()) << "a tetrahedron's edges are all feature edges";
  view.region = 0;
  EXPECT_EQ(io::results_scene(view).triangles.size(), 6u) << "both: the shared face is inside";
  // A section by x = 0.9 crosses both tetrahedra, each piece its own value;
  // a plane past the mesh is refused.
  io::ResultsView cut = view;
  cut.slice = true;
  cut.slice_point = {0.9, 0, 0};
  cut.slice_normal = {1, 0, 0};
  const io::SurfaceScene section = io::results_scene(cut);
  ASSERT_EQ(section.values.size(), section.triangles.size());
  EXPECT_EQ(std::set<double>(section.values.begin(), section.values.end()), (std::set<double>{11.0, 21.0}));
  for (const auto& x : section.points) EXPECT_NEAR(x.x(), 0.9, 1e-14);
  cut.slice_point = {3, 0, 0};
  EXPECT_THROW(io::results_scene(cut), InputError);
  view.field = "nope";
  EXPECT_THROW(io::results_scene(view), InputError);
  view.field = "von_mises";
  view.region = 7;
  EXPECT_THROW(io::results_scene(view), InputError);
}

}  // namespace
}  // namespace tunica::testing
