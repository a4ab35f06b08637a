// Idealized geometries (tunica-case): exact circles on planes normal to the
// path, continuous frames, branches starting inside their parent, the
// parallel-branches wall gap, parameter checks and a file round trip.
#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>

#include <unistd.h>

#include "core/error.hpp"
#include "geometry/idealized.hpp"
#include "io/simvascular.hpp"
#include "material/wall_models.hpp"

namespace fs = std::filesystem;
using tunica::geometry::distance_to_axis;
using tunica::geometry::idealized_axis;
using tunica::geometry::idealized_kinds;
using tunica::geometry::make_idealized;
using Vec3 = Eigen::Vector3d;

namespace {

double radius_of(const tunica::data::Contour& c) { return (c.control_points[1] - c.control_points[0]).norm(); }

fs::path temp_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("tunica_idealized_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

}  // namespace

TEST(Idealized, ContoursAreCirclesOnNormalPlanes) {
  for (const auto& kind : idealized_kinds()) {
    SCOPED_TRACE(kind);
    for (const auto& b : make_idealized(kind, {})) {
      SCOPED_TRACE(b.name);
      const auto& pts = b.path.points;
      ASSERT_GE(pts.size(), 10u);
      for (size_t i = 0; i < pts.size(); ++i) {
        EXPECT_NEAR(pts[i].tangent.norm(), 1, 1e-12);
        EXPECT_NEAR(pts[i].rotation.norm(), 1, 1e-12);
        EXPECT_NEAR(pts[i].rotation.dot(pts[i].tangent), 0, 1e-12);
        EXPECT_EQ(pts[i].id, static_cast<int>(i));
        if (i > 0) {  // continuous: consecutive tangents (and frames) turn only a little
          EXPECT_GT(pts[i].tangent.dot(pts[i - 1].tangent), std::cos(0.05));
          EXPECT_GT(pts[i].rotation.dot(pts[i - 1].rotation), std::cos(0.05));
        }
      }
      const auto& cs = b.contours.contours;
      ASSERT_GE(cs.size(), 2u);
      EXPECT_EQ(cs.front().path_point.id, pts.front().id);
      EXPECT_EQ(cs.back().path_point.id, pts.back().id);
      EXPECT_EQ(b.contours.path_name(), b.path.name);
      for (const auto& c : cs) {
        EXPECT_EQ(c.type(), "Circle");
        ASSERT_EQ(c.contour_points.size(), 64u);
        const auto& pp = pts.at(c.path_point.id);
        EXPECT_EQ(c.path_point.pos, pp.pos);
        EXPECT_EQ(c.path_point.tangent, pp.tangent);
        EXPECT_EQ(c.path_point.rotation, pp.rotation);
        EXPECT_EQ(c.control_points[0], pp.pos);
        const double r = radius_of(c);
        for (const Vec3& p : c.contour_points) {
          EXPECT_NEAR((p - pp.pos).norm(), r, 1e-12);
          EXPECT_NEAR((p - pp.pos).dot(pp.tangent), 0, 1e-12);
        }
        // Starts along the rotation vector, counter-clockwise about the tangent.
        EXPECT_NEAR(((c.contour_points[0] - pp.pos) / r - pp.rotation).norm(), 0, 1e-12);
        EXPECT_GT((c.contour_points[0] - pp.pos).cross(c.contour_points[1] - pp.pos).dot(pp.tangent), 0);
        EXPECT_GT((c.contour_points[0] - c.contour_points.back()).norm(), 0.5 * 2 * M_PI * r / 64);
      }
    }
  }
}

TEST(Idealized, DocumentedRadii) {
  const auto radii = [](const std::string& kind) {
    std::map<std::string, std::pair<double, double>> out;  // first, last contour
    for (const auto& b : make_idealized(kind, {}))
      out[b.name] = {radius_of(b.contours.contours.front()), radius_of(b.contours.contours.back())};
    return out;
  };
  auto r = radii("straight-tube");
  EXPECT_NEAR(r["tube"].first, 0.3, 1e-12);
  r = radii("curved-tube");
  EXPECT_NEAR(r["vessel"].second, 0.15, 1e-12);
  r = radii("t-junction");
  EXPECT_NEAR(r["main"].first, 0.3, 1e-12);
  EXPECT_NEAR(r["side"].first, 0.2, 1e-12);
  r = radii("abdominal-aorta");
  EXPECT_NEAR(r["aorta"].first, 1.0, 1e-12);
  EXPECT_NEAR(r["aorta"].second, 0.8, 1e-12);
  EXPECT_NEAR(r["left_renal"].first, 0.28, 1e-12);
  EXPECT_NEAR(r["sma"].second, 0.35, 1e-12);
  r = radii("parallel-branches");
  EXPECT_NEAR(r["large"].first, 0.4, 1e-12);
  EXPECT_NEAR(r["large"].second, 0.3, 1e-12);
  EXPECT_NEAR(r["small"].first, 0.15, 1e-12);
  // Overrides with units were converted by the caller: CGS here.
  const auto b = make_idealized("straight-tube", {{"radius", 0.5}, {"length", 2.0}});
  EXPECT_NEAR(radius_of(b[0].contours.contours[0]), 0.5, 1e-12);
  EXPECT_NEAR(b[0].path.points.back().pos.z(), 2.0, 1e-12);
}

TEST(Idealized, CurvedTubeFollowsTheAnalyticArc) {
  // Documented layout: inlet along +x from the origin (1 cm), arc of radius
  // 1.5 cm about (1, 1.5, 0) turning 90 deg toward +y, outlet along +y (1 cm).
  const auto residual = [](const Vec3& p) {
    const double inlet = p.x() <= 1 ? std::hypot(p.y(), p.z()) : 1e9;
    const double outlet = p.y() >= 1.5 ? std::hypot(p.x() - 2.5, p.z()) : 1e9;
    const double arc = (p.x() >= 1 && p.y() <= 1.5) ? std::abs((p - Vec3(1, 1.5, 0)).norm() - 1.5) : 1e9;
    return std::min({inlet, outlet, arc});
  };
  const auto b = make_idealized("curved-tube", {});
  for (const auto& pp : b[0].path.points) {
    EXPECT_LT(residual(pp.pos), 1e-12);
    EXPECT_LT(distance_to_axis("curved-tube", {}, "vessel", pp.pos), 1e-12);
  }
  EXPECT_NEAR((b[0].path.points.back().pos - Vec3(2.5, 2.5, 0)).norm(), 0, 1e-12);
  const auto axis = idealized_axis("curved-tube", {}, "", 0.01);
  for (const Vec3& p : axis) EXPECT_LT(residual(p), 1e-12);
  EXPECT_NEAR((axis.front() - Vec3::Zero()).norm(), 0, 1e-15);
  EXPECT_NEAR((axis.back() - Vec3(2.5, 2.5, 0)).norm(), 0, 1e-12);
  // Off the axis: the distance is exact (a point 0.1 outside the arc's middle).
  const Vec3 mid = Vec3(1, 1.5, 0) + 1.5 * Vec3(std::sin(M_PI / 4), -std::cos(M_PI / 4), 0);
  const Vec3 out = Vec3(1, 1.5, 0) + 1.6 * Vec3(std::sin(M_PI / 4), -std::cos(M_PI / 4), 0);
  EXPECT_LT(distance_to_axis("curved-tube", {}, "", mid), 1e-12);
  EXPECT_NEAR(distance_to_axis("curved-tube", {}, "", out), 0.1, 1e-12);
  for (const Vec3& p : idealized_axis("straight-tube", {}, "tube", 0.1)) {
    EXPECT_LT(std::hypot(p.x(), p.y()), 1e-15);
  }
}

TEST(Idealized, BranchesStartInsideTheirParent) {
  for (const std::string kind : {"t-junction", "abdominal-aorta", "parallel-branches"}) {
    SCOPED_TRACE(kind);
    const auto branches = make_idealized(kind, {});
    ASSERT_GE(branches.size(), 2u);
    const auto& parent = branches[0];
    double parent_r = 1e9;
    for (const auto& c : parent.contours.contours) parent_r = std::min(parent_r, radius_of(c));
    for (size_t k = 1; k < branches.size(); ++k) {
      SCOPED_TRACE(branches[k].name);
      const auto& first = branches[k].contours.contours.front();
      EXPECT_LT(distance_to_axis(kind, {}, parent.name, first.path_point.pos), 1e-12);
      for (const Vec3& p : first.contour_points)
        EXPECT_LT(distance_to_axis(kind, {}, parent.name, p), parent_r);
      // ... and leaves it: the last contour is outside the parent's lumen.
      const auto& last = branches[k].contours.contours.back();
      for (const Vec3& p : last.contour_points)
        EXPECT_GT(distance_to_axis(kind, {}, parent.name, p), parent_r);
    }
  }
}

TEST(Idealized, ParallelBranchesExteriorGap) {
  for (const double delta : {0.2, 0.1, 0.3}) {
    SCOPED_TRACE(delta);
    const std::map<std::string, double> ov{{"delta", delta}};
    const auto b = make_idealized("parallel-branches", ov);
    ASSERT_EQ(b[0].name, "large");
    ASSERT_EQ(b[1].name, "small");
    const double rl = radius_of(b[0].contours.contours.back());
    const double rs = radius_of(b[1].contours.contours.front());
    EXPECT_NEAR(rs / rl, 0.5, 1e-12);
    int parallel = 0;
    bool separated = false;
    for (const auto& c : b[1].contours.contours) {
      const Vec3 centre = c.path_point.pos;
      double gap = 1e9;  // between the exterior walls (lumen radius times 1 + delta)
      for (const Vec3& p : c.contour_points) {
        const Vec3 q = centre + (1 + delta) * (p - centre);
        gap = std::min(gap, distance_to_axis("parallel-branches", ov, "large", q) - rl * (1 + delta));
      }
      if (separated) {  // once apart, never touching
        EXPECT_GT(gap, 0) << "contour " << c.id;
      }
      separated = separated || gap > 0;
      if (c.path_point.tangent.dot(Vec3::UnitZ()) > 1 - 1e-12) {  // the side-by-side run
        ++parallel;
        EXPECT_GE(gap, 0.25 * rs) << "contour " << c.id;
        EXPECT_LE(gap, 0.75 * rs) << "contour " << c.id;
      }
    }
    EXPECT_GE(parallel, 10);
    // The large branch is a straight cylinder of radius rl along the run.
    for (const auto& c : b[0].contours.contours)
      if (c.path_point.pos.z() > b[0].path.points.back().pos.z() - 4.0) {
        EXPECT_NEAR(radius_of(c), rl, 1e-12);
      }
  }
}

TEST(Idealized, UnknownParameterOrKindRefused) {
  try {
    make_idealized("curved-tube", {{"raduis", 0.1}});
    FAIL() << "no error";
  } catch (const tunica::InputError& e) {
    EXPECT_EQ(e.record(), "parameter raduis");
    EXPECT_NE(std::string(e.what()).find("valid: radius"), std::string::npos) << e.what();
  }
  EXPECT_THROW(make_idealized("torus", {}), tunica::InputError);
  EXPECT_THROW(make_idealized("straight-tube", {{"radius", -1}}), tunica::InputError);
  EXPECT_THROW(make_idealized("straight-tube", {{"contour_points", 10.5}}), tunica::InputError);
  EXPECT_THROW(make_idealized("t-junction", {{"side_position", 5.0}}), tunica::InputError);
  EXPECT_THROW(make_idealized("parallel-branches", {{"taper_length", 3.0}}), tunica::InputError);
}

TEST(Idealized, WriteReadRoundTrip) {
  const fs::path dir = temp_dir("roundtrip");
  const auto branches = make_idealized("abdominal-aorta", {{"contour_points", 32}});
  tunica::OutputSet out;
  tunica::geometry::write_branches(dir.string(), branches, out);
  out.commit();
  const auto back = tunica::io::read_project((dir / "Paths").string(), (dir / "Segmentations").string(),
                                             {"aorta", "celiac", "sma", "left_renal", "right_renal"});
  ASSERT_EQ(back.size(), branches.size());
  for (size_t k = 0; k < back.size(); ++k) {
    const auto &a = branches[k], &r = back[k];
    SCOPED_TRACE(a.name);
    EXPECT_EQ(r.name, a.name);
    EXPECT_EQ(r.path.attributes, a.path.attributes);
    EXPECT_EQ(r.path.element_attributes, a.path.element_attributes);
    EXPECT_EQ(r.path.control_points, a.path.control_points);
    ASSERT_EQ(r.path.points.size(), a.path.points.size());
    for (size_t i = 0; i < a.path.points.size(); ++i) {
      EXPECT_EQ(r.path.points[i].pos, a.path.points[i].pos);
      EXPECT_EQ(r.path.points[i].tangent, a.path.points[i].tangent);
      EXPECT_EQ(r.path.points[i].rotation, a.path.points[i].rotation);
    }
    EXPECT_EQ(r.contours.attributes, a.contours.attributes);
    EXPECT_EQ(r.contours.lofting_parameters, a.contours.lofting_parameters);
    ASSERT_EQ(r.contours.contours.size(), a.contours.contours.size());
    for (size_t i = 0; i < a.contours.contours.size(); ++i) {
      const auto &ca = a.contours.contours[i], &cr = r.contours.contours[i];
      EXPECT_EQ(cr.attributes, ca.attributes);
      EXPECT_EQ(cr.path_point.id, ca.path_point.id);
      EXPECT_EQ(cr.control_points, ca.control_points);
      EXPECT_EQ(cr.contour_points, ca.contour_points);
    }
  }
  fs::remove_all(dir);
}

TEST(Idealized, CaseYamlLoadsBack) {
  const fs::path dir = temp_dir("case");
  const std::map<std::string, double> ov{{"radius", 0.2}, {"bend_angle", M_PI / 3}};
  {
    std::ofstream(dir / "case.yaml") << tunica::geometry::idealized_case_yaml("curved-tube", ov);
  }
  const auto config = tunica::CaseConfig::load((dir / "case.yaml").string());
  EXPECT_EQ(tunica::material::read_scene_wall(config), "goh");
  const auto params = tunica::geometry::case_parameters(config.section("geometry"), "curved-tube");
  EXPECT_NEAR(params.at("radius"), 0.2, 1e-12);
  EXPECT_NEAR(params.at("bend_angle"), M_PI / 3, 1e-12);
  const auto branches = tunica::geometry::load_case_branches(config);
  ASSERT_EQ(branches.size(), 1u);
  EXPECT_NEAR(radius_of(branches[0].contours.contours[0]), 0.2, 1e-12);
  fs::remove_all(dir);
}

TEST(Idealized, ToolWritesCaseAndRegenerates) {
  const std::string bin = std::string(TUNICA_BIN_DIR) + "/tunica-case";
  if (!fs::exists(bin)) GTEST_SKIP() << bin << " not built";
  const fs::path dir = temp_dir("tool");
  const std::string cmd = bin + " --kind t-junction --set 'side_radius=1.5 mm' --out " + (dir / "c").string() +
                          " > /dev/null";
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  EXPECT_TRUE(fs::exists(dir / "c/case.yaml"));
  EXPECT_TRUE(fs::exists(dir / "c/Paths/side.pth"));
  EXPECT_TRUE(fs::exists(dir / "c/Segmentations/main.ctgr"));
  ASSERT_EQ(std::system((bin + " --from-case " + (dir / "c/case.yaml").string() + " --out " +
                         (dir / "r").string() + " > /dev/null").c_str()),
            0);
  const auto side = tunica::io::read_ctgr((dir / "r/Segmentations/side.ctgr").string());
  EXPECT_NEAR(radius_of(side.contours[0]), 0.15, 1e-12);
  EXPECT_FALSE(fs::exists(dir / "r/case.yaml"));
  EXPECT_NE(std::system((bin + " --kind t-junction --set bogus=1 --out " + (dir / "x").string() +
                         " 2> /dev/null").c_str()),
            0);
  EXPECT_FALSE(fs::exists(dir / "x"));
  fs::remove_all(dir);
}

// Issue 24, Deliver 5: the many-branch case has what patient anatomy has.
TEST(Idealized, VisceralAortaSpansTheRadiiWithCloseOriginsAndBranchesOfBranches) {
  const auto branches = make_idealized("visceral-aorta", {});
  ASSERT_GE(branches.size(), 12u);
  double r_min = 1e9, r_max = 0;
  std::map<std::string, Vec3> origin;
  for (const auto& b : branches) {
    for (const auto& c : b.contours.contours) r_min = std::min(r_min, radius_of(c)), r_max = std::max(r_max, radius_of(c));
    origin[b.name] = b.contours.contours.front().path_point.pos;
  }
  EXPECT_NEAR(r_min, 0.12, 1e-9);
  EXPECT_NEAR(r_max, 1.4, 1e-9);
  // The renal origins within 3 mm of each other.
  EXPECT_LT((origin["left_renal"] - origin["right_renal"]).norm(), 0.3);
  // Branches of branches: the splenic and hepatic arteries start on the
  // celiac trunk's axis, an internal iliac on the left common iliac's.
  for (const std::string& b : {"splenic", "hepatic"})
    EXPECT_LT(distance_to_axis("visceral-aorta", {}, "celiac", origin[b]), 1e-12) << b;
  EXPECT_LT(distance_to_axis("visceral-aorta", {}, "left_iliac", origin["left_internal_iliac"]), 1e-12);
  EXPECT_THROW(make_idealized("visceral-aorta", {{"tight_bend", 1.2}}), tunica::InputError);
}
