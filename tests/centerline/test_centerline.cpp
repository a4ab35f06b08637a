// tunica-centerline on idealized cases against their analytic axes, the tube
// function against analytic values, and the refusal of bad input (issue 5).
#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <random>

#include "../support/testing.hpp"
#include "centerline/centerlines.hpp"
#include "centerline/tube_function.hpp"
#include "core/config.hpp"
#include "geometry/idealized.hpp"
#include "geometry/surface_ops.hpp"
#include "io/vtk_io.hpp"

using namespace tunica;
using namespace tunica::testing;
namespace fs = std::filesystem;

namespace {

struct Case {
  std::string kind;
  std::map<std::string, double> parameters;
  double delta = 0;
  data::PolyData exterior, centerlines;
};

// tunica-case, -spline, -wall, -centerline into <dir>/out.
Case build(const std::string& kind, const TempDir& dir, const std::string& extra = "") {
  Case c;
  c.kind = kind;
  auto r = run(bin("tunica-case") + " --kind " + kind + " --out " + dir.str());
  EXPECT_EQ(r.code, 0) << r.output;
  for (const std::string tool : {"tunica-spline", "tunica-wall"}) {
    r = run(bin(tool) + " --case " + dir / "case.yaml" + " --out " + dir / "out");
    EXPECT_EQ(r.code, 0) << r.output;
  }
  r = run(bin("tunica-centerline") + " --case " + dir / "case.yaml" + " --out " + dir / "out" + extra);
  EXPECT_EQ(r.code, 0) << r.output;
  std::cout << r.output;
  const auto config = CaseConfig::load(dir / "case.yaml");
  c.parameters = geometry::case_parameters(config.section("geometry"), kind);
  c.delta = geometry::idealized_wall_delta(kind, c.parameters);
  c.exterior = io::read_vtp(dir / "out/exterior.vtp");
  if (fs::exists(dir / "out/centerlines.vtp")) c.centerlines = io::read_vtp(dir / "out/centerlines.vtp");
  return c;
}

// Worst distance to the analytic axis and worst radius error (relative to
// r_ext), over the points of line k at more than `from` of arc from the
// inlet and `to_end` from the outlet.
struct Errors {
  double axis = 0, radius = 0;
  size_t points = 0;
};
Errors measure(const Case& c, size_t k, const std::string& branch, double r_ext, double from, double to_end) {
  Errors e;
  const auto& s = c.centerlines.point_data.at("Abscissa").values;
  const auto& R = c.centerlines.point_data.at("MaximumInscribedSphereRadius").values;
  const auto& line = c.centerlines.lines.at(k);
  const double length = s[size_t(line.back())];
  for (int i : line) {
    if (s[size_t(i)] < from || s[size_t(i)] > length - to_end) continue;
    e.axis = std::max(e.axis, geometry::distance_to_axis(c.kind, c.parameters, branch, c.centerlines.points[size_t(i)]));
    e.radius = std::max(e.radius, std::abs(R[size_t(i)] - r_ext) / r_ext);
    ++e.points;
  }
  return e;
}

void expect_well_formed(const data::PolyData& p) {
  ASSERT_TRUE(p.point_data.count("MaximumInscribedSphereRadius") && p.point_data.count("Abscissa") &&
              p.point_data.count("Tangent") && p.cell_data.count("CenterlineId") && p.field_data.count("OutletNames"));
  EXPECT_EQ(p.field_data.at("OutletNames").size(), p.lines.size());
  const auto& t = p.point_data.at("Tangent").values;
  const auto& s = p.point_data.at("Abscissa").values;
  for (const auto& line : p.lines) {
    EXPECT_GE(line.size(), 3u);
    for (size_t j = 0; j < line.size(); ++j) {
      const size_t i = size_t(line[j]);
      EXPECT_NEAR(Eigen::Vector3d(t[3 * i], t[3 * i + 1], t[3 * i + 2]).norm(), 1.0, 1e-9);
      if (j) EXPECT_GT(s[i], s[size_t(line[j - 1])]);
    }
  }
}

}  // namespace

TEST(Centerline, StraightTubeFollowsTheAxisWithTheExteriorRadius) {
  TempDir dir("cl-straight");
  const Case c = build("straight-tube", dir);
  if (HasFailure()) return;
  expect_well_formed(c.centerlines);
  ASSERT_EQ(c.centerlines.lines.size(), 1u);
  const double r = c.parameters.at("radius"), r_ext = r * (1 + c.delta);
  const auto e = measure(c, 0, "", r_ext, r_ext, r_ext);
  std::cout << "straight-tube: " << e.points << " points > 1 radius from the caps: distance to the axis <= "
            << 100 * e.axis / r << " % of r, radius within " << 100 * e.radius << " % of r_ext = " << r_ext << "\n";
  EXPECT_GT(e.points, 50u);
  EXPECT_LE(e.axis, 0.02 * r);
  EXPECT_LE(e.radius, 0.02);
  // The ends are the cap centres, so the line spans the tube.
  const auto& s = c.centerlines.point_data.at("Abscissa").values;
  EXPECT_NEAR(s[size_t(c.centerlines.lines[0].back())], c.parameters.at("length"), 0.01 * r);
}

TEST(Centerline, StraightTubeEikonalGraphError) {
  // Dijkstra on the Voronoi graph against the exact travel time along the
  // axis, T(z) = z / r_ext, in the middle of the tube (two radii from the caps).
  TempDir dir("cl-eikonal");
  const Case c = build("straight-tube", dir);
  if (HasFailure()) return;
  const std::string faces = dir / "out/exterior.faces.json";
  const auto inlet = centerline::read_caps(faces, c.exterior, {"inlet"}).front();
  const auto v = centerline::internal_voronoi(c.exterior);
  const auto eik = centerline::solve_eikonal(v, centerline::seed_vertex(v, inlet));
  const double r = c.parameters.at("radius"), r_ext = r * (1 + c.delta), L = c.parameters.at("length");
  const Eigen::Vector3d axis = -inlet.normal;  // the inlet normal points out of the tube
  double lo_t = 0, lo_z = 0, hi_t = 0, hi_z = 0;
  int n = 0;
  for (size_t i = 0; i < v.vertices.size(); ++i) {
    const double z = (v.vertices[i] - inlet.center).dot(axis);
    const double off = ((v.vertices[i] - inlet.center) - z * axis).norm();
    if (off > 0.02 * r || z < 2 * r_ext || z > L - 2 * r_ext) continue;
    ++n;
    if (!lo_t || z < lo_z) lo_z = z, lo_t = eik.time[i];
    if (!hi_t || z > hi_z) hi_z = z, hi_t = eik.time[i];
  }
  ASSERT_GT(n, 10);
  const double exact = (hi_z - lo_z) / r_ext, error = (hi_t - lo_t) / exact - 1;
  std::cout << "straight-tube: Dijkstra travel time over " << hi_z - lo_z << " cm of axis: " << hi_t - lo_t
            << " against exact " << exact << ": relative error " << 100 * error << " % (" << v.vertices.size()
            << " Voronoi vertices, " << v.edges.size() << " edges)\n";
  // Circumradii slightly exceed the distance to the faceted wall, so the
  // error may have either sign.
  EXPECT_LT(std::abs(error), 0.01);
}

TEST(Centerline, CurvedTubeFollowsTheArc) {
  TempDir dir("cl-curved");
  const Case c = build("curved-tube", dir);
  if (HasFailure()) return;
  expect_well_formed(c.centerlines);
  ASSERT_EQ(c.centerlines.lines.size(), 1u);
  const double r = c.parameters.at("radius"), r_ext = r * (1 + c.delta);
  const auto e = measure(c, 0, "", r_ext, r_ext, r_ext);
  std::cout << "curved-tube: " << e.points << " points > 1 radius from the caps: distance to the axis <= "
            << 100 * e.axis / r << " % of r, radius within " << 100 * e.radius << " % of r_ext\n";
  EXPECT_GT(e.points, 50u);
  EXPECT_LE(e.axis, 0.02 * r);
}

TEST(Centerline, TJunctionGivesTwoLinesSharingTheMainTube) {
  TempDir dir("cl-tjunction");
  const Case c = build("t-junction", dir);
  if (HasFailure()) return;
  expect_well_formed(c.centerlines);
  ASSERT_EQ(c.centerlines.lines.size(), 2u);
  const auto& names = c.centerlines.field_data.at("OutletNames");
  std::cout << "t-junction: lines to " << names[0] << ", " << names[1] << "\n";
  const double r = c.parameters.at("main_radius"), r_ext = r * (1 + c.delta);
  const double side_at = c.parameters.at("side_position"), side_r = c.parameters.at("side_radius");
  const auto& s = c.centerlines.point_data.at("Abscissa").values;
  for (size_t k = 0; k < 2; ++k) {
    // Before the junction (one side radius upstream of the side branch's
    // wall) both lines lie on the main axis.
    double worst = 0;
    for (int i : c.centerlines.lines[k]) {
      const double si = s[size_t(i)];
      if (si < r_ext || si > side_at - side_r * (1 + c.delta) - r_ext) continue;
      worst = std::max(worst, geometry::distance_to_axis(c.kind, c.parameters, "main", c.centerlines.points[size_t(i)]));
    }
    const std::string branch = names[k].substr(std::string("outlet_").size());
    // Past the junction (one radius of each tube beyond the side branch's
    // axis for the side line) each line follows its own branch.
    const double own_r = branch == "side" ? side_r : r, own_ext = own_r * (1 + c.delta);
    const auto own = measure(c, k, branch, own_ext, branch == "side" ? side_at + r_ext + own_ext : r_ext, own_ext);
    const auto& end = c.centerlines.points[size_t(c.centerlines.lines[k].back())];
    const double end_gap = geometry::distance_to_axis(c.kind, c.parameters, branch, end);
    std::cout << "t-junction " << names[k] << ": shared part <= " << 100 * worst / r
              << " % of r from the main axis; own part (" << own.points << " points) <= " << 100 * own.axis / own_r
              << " % of its r from the " << branch << " axis, radius within " << 100 * own.radius
              << " % of its r_ext; end point " << end_gap << " cm from the " << branch << " axis\n";
    EXPECT_GT(own.points, 20u);
    EXPECT_LE(own.axis, 0.02 * own_r);
    EXPECT_LE(worst, 0.02 * r);
    EXPECT_LT(end_gap, 1e-6 + 0.01 * r);
  }
}

TEST(TubeFunction, AnalyticValuesOnAStraightLine) {
  // c(s) = (s, 0, 0), r(s) = 1 + s/10 on [0, 10] as three uneven segments.
  centerline::Centerline line;
  for (double s : {0.0, 2.0, 7.0, 10.0}) line.points.push_back({s, 0, 0}), line.radii.push_back(1 + s / 10);
  // theta(x) = min_s ((x-s)^2 + y^2 + z^2 - (1 + s/10)^2); interior minimum at
  // s* = (x + 0.1) / 0.99 where d/ds = 0, clamped to [0, 10].
  auto exact = [](const Eigen::Vector3d& p) {
    const double s = std::clamp((p.x() + 0.1) / 0.99, 0.0, 10.0);
    return std::pow(p.x() - s, 2) + p.y() * p.y() + p.z() * p.z() - std::pow(1 + s / 10, 2);
  };
  for (const Eigen::Vector3d p : {Eigen::Vector3d(5, 0.5, 0), Eigen::Vector3d(5, 2, 1), Eigen::Vector3d(2, 0, 0),
                                  Eigen::Vector3d(-3, 1, 0), Eigen::Vector3d(12, 0, 1), Eigen::Vector3d(8.3, 1.5, -0.4)})
    EXPECT_NEAR(centerline::tube_function(line, p), exact(p), 1e-12) << p.transpose();
  // On the axis at s = 5: theta = -r^2 minus the small gain from looking back.
  EXPECT_TRUE(centerline::inside_canal_surface(line, {5, 1.4, 0}));   // r(5) = 1.5
  EXPECT_FALSE(centerline::inside_canal_surface(line, {5, 1.6, 0}));
  EXPECT_FALSE(centerline::inside_canal_surface(line, {-1.1, 0, 0}));  // beyond the inlet sphere
}

TEST(TubeFunction, RoundTripThroughCenterlinesVtp) {
  centerline::Centerline a{"outlet_a", {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}}, {0.5, 0.5, 0.5}};
  const auto poly = centerline::centerlines_polydata({a});
  const auto back = centerline::centerlines_from_polydata(poly);
  ASSERT_EQ(back.size(), 1u);
  EXPECT_EQ(back[0].outlet, "outlet_a");
  EXPECT_NEAR(centerline::tube_function(back[0], {1, 0.3, 0}), 0.09 - 0.25, 1e-12);
}

TEST(Centerline, RefusesBadInput) {
  TempDir dir("cl-bad");
  auto r = run(bin("tunica-case") + " --kind straight-tube --out " + dir.str());
  ASSERT_EQ(r.code, 0) << r.output;
  for (const std::string tool : {"tunica-spline", "tunica-wall"}) {
    r = run(bin(tool) + " --case " + dir / "case.yaml" + " --out " + dir / "out");
    ASSERT_EQ(r.code, 0) << r.output;
  }
  // A cap name that does not exist.
  r = run(bin("tunica-centerline") + " --out " + dir / "out" + " --outlets outlet_nowhere");
  std::cout << "unknown cap: exit " << r.code << ": " << r.output;
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.output.find("outlet_nowhere"), std::string::npos);
  EXPECT_FALSE(fs::exists(dir / "out/centerlines.vtp"));
  // An open surface: the exterior without its outlet cap.
  auto open = io::read_vtp(dir / "out/exterior.vtp");
  auto& ids = open.cell_data.at("ModelFaceID");
  data::PolyData cut = open;
  cut.triangles.clear();
  cut.cell_data.clear();  // only ModelFaceID is rebuilt: other cell arrays would no longer fit
  auto& cut_ids = cut.cell_data["ModelFaceID"];
  cut_ids.integer = true;
  for (size_t t = 0; t < open.triangles.size(); ++t)
    if (ids.values[t] != 3) cut.triangles.push_back(open.triangles[t]), cut_ids.values.push_back(ids.values[t]);
  fs::create_directories(dir / "open");
  io::write_vtp(dir / "open/exterior.vtp", cut);
  fs::copy_file(dir / "out/exterior.faces.json", dir / "open/exterior.faces.json");
  r = run(bin("tunica-centerline") + " --out " + dir / "open");
  std::cout << "open surface: exit " << r.code << ": " << r.output;
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.output.find("not closed"), std::string::npos);
  EXPECT_FALSE(fs::exists(dir / "open/centerlines.vtp"));
  // Two disconnected tubes: the outlet of the second is unreachable.
  const auto closed = io::read_vtp(dir / "out/exterior.vtp");
  data::PolyData two = closed;
  const size_t offset = two.points.size();
  for (size_t i = 0; i < offset; ++i) two.points.push_back(closed.points[i] + Eigen::Vector3d(0, 5, 0));
  for (size_t t = 0; t < closed.triangles.size(); ++t) {
    auto tri = closed.triangles[t];
    for (int& v : tri) v += int(offset);
    two.triangles.push_back(tri);
    two.cell_data["ModelFaceID"].values.push_back(ids.values[t] + 10);
  }
  for (auto it = two.cell_data.begin(); it != two.cell_data.end();)
    it = it->first == "ModelFaceID" ? std::next(it) : two.cell_data.erase(it);
  two.point_data.clear();
  fs::create_directories(dir / "two");
  io::write_vtp(dir / "two/exterior.vtp", two);
  std::ifstream in(dir / "out/exterior.faces.json");
  auto faces = nlohmann::json::parse(in);
  auto far = faces["faces"].back();
  far["id"] = far["id"].get<int>() + 10, far["name"] = "outlet_far";
  far["center"] = {far["center"][0], far["center"][1].get<double>() + 5, far["center"][2]};
  faces["faces"].push_back(far);
  std::ofstream(dir / "two/exterior.faces.json") << faces.dump(2);
  r = run(bin("tunica-centerline") + " --out " + dir / "two" + " --outlets outlet_tube,outlet_far");
  std::cout << "disconnected outlet: exit " << r.code << ": " << r.output;
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.output.find("'outlet_far'"), std::string::npos);
  EXPECT_NE(r.output.find("unreachable"), std::string::npos);
  EXPECT_FALSE(fs::exists(dir / "two/centerlines.vtp"));
}

TEST(Centerline, ScaleAndNoise) {
  // The curved-tube exterior (1) scaled by 10 (cm -> mm): radii scale by 10;
  // (2) with its wall vertices moved along the normal by uniform noise of
  // +-2 % of r: the line stays near the arc (issue 5: within 5 % of r).
  TempDir dir("cl-scale");
  const Case c = build("curved-tube", dir);
  if (HasFailure()) return;
  const std::string faces = dir / "out/exterior.faces.json";
  const double r = c.parameters.at("radius"), r_ext = r * (1 + c.delta);
  auto caps = centerline::read_caps(faces, c.exterior, {"inlet", "outlet_vessel"});
  const centerline::CenterlineOptions options;
  const auto base = centerline::extract_centerlines(c.exterior, caps[0], {caps[1]}, options, faces);

  data::PolyData scaled = c.exterior;
  for (auto& p : scaled.points) p *= 10;
  auto scaled_caps = caps;
  for (auto& cap : scaled_caps) cap.center *= 10, cap.radius *= 10;
  const auto big = centerline::extract_centerlines(scaled, scaled_caps[0], {scaled_caps[1]}, options, faces);
  // Compare the radius profiles at the same fractions of arc length.
  auto radius_at = [](const centerline::Centerline& l, double fraction) {
    std::vector<double> s{0};
    for (size_t i = 1; i < l.points.size(); ++i) s.push_back(s.back() + (l.points[i] - l.points[i - 1]).norm());
    const double at = fraction * s.back();
    size_t i = 1;
    while (i + 1 < s.size() && s[i] < at) ++i;
    const double t = (at - s[i - 1]) / (s[i] - s[i - 1]);
    return (1 - t) * l.radii[i - 1] + t * l.radii[i];
  };
  double worst_scale = 0;
  for (double f = 0.1; f < 0.91; f += 0.05)
    worst_scale = std::max(worst_scale, std::abs(radius_at(big.lines[0], f) / (10 * radius_at(base.lines[0], f)) - 1));
  std::cout << "curved-tube scaled by 10: radii scaled by 10 within " << 100 * worst_scale << " %\n";
  EXPECT_LE(worst_scale, 0.005);

  // Noise along area-weighted vertex normals, wall vertices only (the caps
  // stay planar, as a segmentation's caps would).
  data::PolyData noisy = c.exterior;
  std::vector<Eigen::Vector3d> normal(noisy.points.size(), Eigen::Vector3d::Zero());
  std::vector<bool> on_cap(noisy.points.size(), false);
  const auto& ids = noisy.cell_data.at("ModelFaceID").values;
  for (size_t t = 0; t < noisy.triangles.size(); ++t) {
    const auto& tri = noisy.triangles[t];
    const Eigen::Vector3d n = (noisy.points[size_t(tri[1])] - noisy.points[size_t(tri[0])])
                                  .cross(noisy.points[size_t(tri[2])] - noisy.points[size_t(tri[0])]);
    for (int v : tri) normal[size_t(v)] += n, on_cap[size_t(v)] = on_cap[size_t(v)] || ids[t] != 1;
  }
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> noise(-0.02 * r, 0.02 * r);
  for (size_t i = 0; i < noisy.points.size(); ++i)
    if (!on_cap[i]) noisy.points[i] += noise(rng) * normal[i].normalized();
  const auto rough = centerline::extract_centerlines(noisy, caps[0], {caps[1]}, options, faces);
  const auto& l = rough.lines[0];
  double worst = 0, s = 0, length = 0;
  for (size_t i = 1; i < l.points.size(); ++i) length += (l.points[i] - l.points[i - 1]).norm();
  for (size_t i = 0; i < l.points.size(); ++i) {
    if (i) s += (l.points[i] - l.points[i - 1]).norm();
    if (s > r_ext && s < length - r_ext)
      worst = std::max(worst, geometry::distance_to_axis(c.kind, c.parameters, "", l.points[i]));
  }
  std::cout << "curved-tube with +-2 % r normal noise: distance to the arc <= " << 100 * worst / r << " % of r\n";
  EXPECT_LE(worst, 0.05 * r);
}

TEST(Centerline, AbdominalAortaOneLinePerOutlet) {
  TempDir dir("cl-aorta");
  const Case c = build("abdominal-aorta", dir);
  if (HasFailure()) return;
  expect_well_formed(c.centerlines);
  const std::string faces = dir / "out/exterior.faces.json";
  const auto outlets = centerline::outlet_names(faces);
  const auto caps = centerline::read_caps(faces, c.exterior, outlets);
  ASSERT_EQ(c.centerlines.lines.size(), outlets.size());
  const auto& names = c.centerlines.field_data.at("OutletNames");
  const auto& s = c.centerlines.point_data.at("Abscissa").values;
  for (size_t k = 0; k < caps.size(); ++k) {
    EXPECT_EQ(names[k], caps[k].name);
    const auto& line = c.centerlines.lines[k];
    const double gap = (c.centerlines.points[size_t(line.back())] - caps[k].center).norm();
    // Between one and three cap radii before the outlet: on the branch axis.
    const std::string branch = caps[k].name.substr(std::string("outlet_").size());
    const double length = s[size_t(line.back())], rc = caps[k].radius;
    double worst = 0;
    size_t n = 0;
    for (int i : line)
      if (s[size_t(i)] > length - 3 * rc && s[size_t(i)] < length - rc)
        worst = std::max(worst, geometry::distance_to_axis(c.kind, c.parameters, branch, c.centerlines.points[size_t(i)])), ++n;
    std::cout << "abdominal-aorta " << caps[k].name << ": " << line.size() << " points, end " << gap
              << " cm from the cap centre; last 1-3 radii (" << n << " points) <= " << 100 * worst / rc
              << " % of the exterior radius " << rc << " from the " << branch << " axis\n";
    EXPECT_LE(gap, rc);
    EXPECT_GT(n, 5u);
    EXPECT_LE(worst, 0.02 * rc);
  }
}

TEST(Centerline, BranchSplittingOfATJunction) {
  TempDir dir("cl-split");
  const Case c = build("t-junction", dir, " --split");
  if (HasFailure()) return;
  const auto& p = c.centerlines;
  ASSERT_TRUE(p.point_data.count("GroupIds") && p.point_data.count("Blanking") && p.point_data.count("TractIds"));
  ASSERT_EQ(p.lines.size(), 2u);
  const auto& g = p.point_data.at("GroupIds").values;
  const auto& b = p.point_data.at("Blanking").values;
  const auto& t = p.point_data.at("TractIds").values;
  // Both lines start in the same group (the shared main tube), both pass a
  // blanked stretch (the bifurcation), and end in groups of their own.
  const auto& l0 = p.lines[0];
  const auto& l1 = p.lines[1];
  EXPECT_EQ(g[size_t(l0.front())], g[size_t(l1.front())]);
  EXPECT_NE(g[size_t(l0.back())], g[size_t(l1.back())]);
  for (const auto* l : {&l0, &l1}) {
    double blanked = 0;
    for (int i : *l) blanked += b[size_t(i)];
    EXPECT_GT(blanked, 0) << "no bifurcation region";
    EXPECT_EQ(t[size_t(l->front())], 0);
    EXPECT_GE(t[size_t(l->back())], 2);  // trunk, bifurcation, own branch
    for (size_t j = 1; j < l->size(); ++j) EXPECT_GE(t[size_t((*l)[j])], t[size_t((*l)[j - 1])]);
  }
}
