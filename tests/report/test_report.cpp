// report/: the page's text escaped and its anchors; the pictures' scenes
// against geometry worked out here (the rims between two faces of a strip,
// a fibre's angle to the axis, a regular tetrahedron's dihedral angle);
// a run with only a lumen reported with what it lacks. The whole report of
// a real run opened in headless Chromium: tests/pipeline/test_make.cpp
// (MakeCase/curved_tube).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>

#include "../support/testing.hpp"
#include "core/error.hpp"
#include "io/vtk_io.hpp"
#include "report/case_report.hpp"
#include "report/figures.hpp"
#include "report/html.hpp"

namespace tunica::testing {
namespace {

using Eigen::Vector3d;
namespace fs = std::filesystem;

TEST(ReportPage, TextIsEscapedAndEverySectionIsLinkedFromTheTop) {
  EXPECT_EQ(report::escape_html("a < b & \"c\" > d"), "a &lt; b &amp; &quot;c&quot; &gt; d");
  report::HtmlPage page("R & D");
  page.heading("Lumen and wall");
  page.paragraph("<script>");
  page.table({"a"}, {{"1 < 2"}});
  page.figure("x.png", "the \"x\"");
  const std::string html = page.text();
  EXPECT_NE(html.find("<h1>R &amp; D</h1>"), std::string::npos) << html;
  EXPECT_NE(html.find("<h2 id=\"lumen-and-wall\">Lumen and wall</h2>"), std::string::npos) << html;
  EXPECT_NE(html.find("<a href=\"#lumen-and-wall\">"), std::string::npos) << html;
  EXPECT_NE(html.find("<p>&lt;script&gt;</p>"), std::string::npos) << html;
  EXPECT_EQ(html.find("<script>"), std::string::npos) << "a page without scripts";
  EXPECT_NE(html.find("<td>1 &lt; 2</td>"), std::string::npos);
  EXPECT_NE(html.find("<img src=\"x.png\" alt=\"the &quot;x&quot;\">"), std::string::npos);
}

// A strip of two unit squares, two triangles each, the left face 1 and the
// right face 2: the rims are the 6 outer edges and the edge x = 1 between
// the faces; the squares' diagonals are not.
TEST(ReportFigures, FaceRimsAreTheOpenEdgesAndThoseBetweenFaces) {
  data::PolyData strip;
  strip.points = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {0, 1, 0}, {1, 1, 0}, {2, 1, 0}};
  strip.triangles = {{0, 1, 4}, {0, 4, 3}, {1, 2, 5}, {1, 5, 4}};
  strip.cell_data["ModelFaceID"] = {1, {1, 1, 2, 2}, true};
  const auto rims = report::face_rims(strip, "ModelFaceID");
  ASSERT_EQ(rims.size(), 7u);
  int between = 0;
  for (const auto& r : rims) {
    const Vector3d d = r[1] - r[0];
    EXPECT_NEAR(std::abs(d.x()) + std::abs(d.y()), 1.0, 1e-15) << "a diagonal: " << d.transpose();
    between += r[0].x() == 1 && r[1].x() == 1;
  }
  EXPECT_EQ(between, 1);
  EXPECT_EQ(report::face_rims(strip, "none").size(), 6u) << "without the array: the open edges";
}

// The unit cube's 6 tetrahedra with the fibre at 30 degrees from the axis
// e_a = z in every node: every stroke 30 degrees, centred on a boundary
// node, along the fibre.
TEST(ReportFigures, FibreStrokesCarryTheirAngleToTheAxis) {
  data::UnstructuredGrid g;
  for (int k = 0; k < 8; ++k) g.points.emplace_back(k & 1, (k >> 1) & 1, (k >> 2) & 1);
  g.tetrahedra = {{0, 1, 3, 7}, {0, 3, 2, 7}, {0, 2, 6, 7}, {0, 6, 4, 7}, {0, 4, 5, 7}, {0, 5, 1, 7}};
  const double th = 30 * M_PI / 180;
  data::DataArray a0{3, {}, false}, ea{3, {}, false};
  for (size_t i = 0; i < g.points.size(); ++i) {
    a0.values.insert(a0.values.end(), {std::sin(th), 0, std::cos(th)});
    ea.values.insert(ea.values.end(), {0, 0, -1});  // the sign of the axis does not matter
  }
  g.point_data["fiber_a0"] = a0;
  g.point_data["e_a"] = ea;
  const io::SurfaceScene s = report::fiber_figure(g, 100);
  EXPECT_EQ(s.triangles.size(), 12u);
  ASSERT_EQ(s.segments.size(), 8u) << "every boundary node, fewer than asked";
  for (const auto& seg : s.segments) {
    EXPECT_NEAR(seg.value, 30, 1e-12);
    const Vector3d d = (seg.b - seg.a).normalized();
    EXPECT_NEAR(d.dot(Vector3d(std::sin(th), 0, std::cos(th))), 1, 1e-12);
    const Vector3d mid = 0.5 * (seg.a + seg.b);
    EXPECT_NEAR((mid - mid.array().round().matrix()).norm(), 0, 1e-12) << "centred on a cube corner";
  }
  EXPECT_EQ(report::fiber_figure(g, 2).segments.size(), 2u) << "every 4th of 8 nodes";
}

// A regular tetrahedron cut through its centroid: every piece coloured by
// its dihedral angle, acos(1/3) = 70.53 degrees.
TEST(ReportFigures, AMeshSectionColoursEachTetrahedronByItsSmallestDihedralAngle) {
  data::UnstructuredGrid g;
  g.points = {{1, 1, 1}, {1, -1, -1}, {-1, 1, -1}, {-1, -1, 1}};
  g.tetrahedra = {{0, 1, 2, 3}};
  const io::SurfaceScene s = report::mesh_section_figure(g, {0, 0, 0}, {0, 0, 1}, 10);
  ASSERT_EQ(s.triangles.size(), 2u) << "the square section, two triangles";
  for (double v : s.values) EXPECT_NEAR(v, std::acos(1.0 / 3) * 180 / M_PI, 1e-9);
  EXPECT_EQ(s.outline.size(), 4u) << "the square's sides, not its diagonal";
  EXPECT_TRUE(report::mesh_section_figure(g, {0, 0, 5}, {0, 0, 1}, 10).triangles.empty());
}

std::string read_text(const std::string& file) {
  std::ifstream in(file);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// A run that stopped after the lumen: the page has its picture and says,
// per stage, what is not there; every image it names exists; nothing is
// written for a run folder that does not exist.
TEST(CaseReport, ARunWithOnlyALumenSaysWhatItLacks) {
  TempDir dir("report-lumen");
  data::PolyData box;  // a closed box surface, its top a face of its own
  for (int k = 0; k < 8; ++k) box.points.emplace_back(k & 1, (k >> 1) & 1, 2.0 * ((k >> 2) & 1));
  box.triangles = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                   {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
  box.cell_data["ModelFaceID"] = {1, {1, 1, 2, 2, 1, 1, 1, 1, 1, 1, 1, 1}, true};
  box.point_data["LocalRadius"] = {1, {0.5, 0.5, 0.5, 0.5, 0.6, 0.6, 0.6, 0.6}, false};
  fs::create_directories(dir / "run");
  io::write_vtp(dir / "run/lumen.vtp", box);
  report::ReportRequest request;
  request.run = request.variant_run = dir / "run";
  request.out = dir / "run/report";
  request.title = "a lumen";
  request.width = 400;
  const auto files = report::write_case_report(request);
  const std::string html = read_text(dir / "run/report/index.html");
  EXPECT_NE(html.find("12 triangles"), std::string::npos) << html;
  for (const char* lacking : {"Not in this run: mesh.msh", "Not in this run: centerlines.vtp",
                              "Not in this run: fibers.vtu", "Not in this run: the solve"})
    EXPECT_NE(html.find(lacking), std::string::npos) << lacking;
  std::set<std::string> images;
  const std::regex img("<img src=\"([^\"]+)\"");
  for (auto it = std::sregex_iterator(html.begin(), html.end(), img); it != std::sregex_iterator(); ++it)
    images.insert((*it)[1]);
  EXPECT_EQ(images, (std::set<std::string>{"lumen.png"}));
  for (const auto& f : images) EXPECT_TRUE(fs::exists(dir / ("run/report/" + f))) << f;
  EXPECT_EQ(files.size(), 2u) << "the picture and the page";

  request.run = request.variant_run = dir / "nowhere";
  request.out = dir / "nowhere-report";
  EXPECT_THROW(report::write_case_report(request), InputError);
  EXPECT_FALSE(fs::exists(dir / "nowhere-report"));
}

}  // namespace
}  // namespace tunica::testing
