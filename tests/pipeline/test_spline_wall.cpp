// tunica-spline and tunica-wall on every idealized case and the SimVascular
// demo project: valid surfaces, fidelity to the contours, wall thickness,
// and the refusal of bad input (issue: segment-to-spline and tissue-wall builder).
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "../support/testing.hpp"
#include "core/config.hpp"
#include "geometry/tissue_wall.hpp"
#include "geometry/vessel_surface.hpp"
#include "io/case_input.hpp"
#include "surface_checks.hpp"

using namespace tunica;
using namespace tunica::testing;
namespace fs = std::filesystem;

namespace {

struct Built {
  std::vector<io::Branch> lumen_branches, exterior_branches;
  io::PolyData lumen, exterior;
  nlohmann::json lumen_faces;
};

// Runs spline and wall on a case folder; the outputs go to <dir>/out.
Built build_case(const std::string& case_yaml, const std::string& out, const std::string& input = "") {
  const std::string in = input.empty() ? "" : " --input " + input;
  auto r = run(bin("tunica-spline") + " --case " + case_yaml + in + " --out " + out);
  EXPECT_EQ(r.code, 0) << r.output;
  r = run(bin("tunica-wall") + " --case " + case_yaml + in + " --out " + out + " --lumen " + out + "/lumen.vtp");
  EXPECT_EQ(r.code, 0) << r.output;
  Built b;
  const auto config = CaseConfig::load(case_yaml);
  b.lumen_branches = io::read_case_branches(config, input);
  b.exterior_branches = io::read_project(out + "/exterior-contours/Paths", out + "/exterior-contours/Segmentations");
  b.lumen = io::read_vtp(out + "/lumen.vtp");
  b.exterior = io::read_vtp(out + "/exterior.vtp");
  std::ifstream f(out + "/lumen.faces.json");
  b.lumen_faces = nlohmann::json::parse(f);
  return b;
}

void generate(const std::string& kind, const std::string& dir) {
  const auto r = run(bin("tunica-case") + " --kind " + kind + " --out " + dir);
  ASSERT_EQ(r.code, 0) << r.output;
}

class IdealizedCase : public ::testing::TestWithParam<std::string> {};

}  // namespace

TEST_P(IdealizedCase, LumenAndExteriorAreValidFaithfulAndApart) {
  const std::string kind = GetParam();
  TempDir dir(kind);
  generate(kind, dir.str());
  const Built b = build_case(dir / "case.yaml", dir / "out");
  if (HasFailure()) return;

  expect_valid_surface(b.lumen, kind + " lumen");
  expect_valid_surface(b.exterior, kind + " exterior");

  // Faces: wall, inlet, one outlet per branch.
  std::set<std::string> names;
  for (const auto& f : b.lumen_faces["faces"]) names.insert(f["name"].get<std::string>());
  EXPECT_TRUE(names.count("wall") && names.count("inlet")) << kind;
  for (const auto& br : b.lumen_branches) EXPECT_TRUE(names.count("outlet_" + br.name)) << br.name;
  EXPECT_EQ(names.size(), b.lumen_branches.size() + 2) << kind;

  // Fidelity: contour points within 1 % of the local radius of the surface.
  size_t n = 0;
  const double lumen_err = worst_fidelity(b.lumen, b.lumen_branches, &n);
  std::cout << kind << ": lumen fidelity " << lumen_err * 100 << " % of r over " << n << " points\n";
  EXPECT_LT(lumen_err, 0.01);
  EXPECT_GT(n, 0u);
  const double ext_err = worst_fidelity(b.exterior, b.exterior_branches, &n);
  std::cout << kind << ": exterior fidelity " << ext_err * 100 << " % of r over " << n << " points\n";
  EXPECT_LT(ext_err, 0.01);

  // Wall thickness: exterior contour points lie delta*r from the lumen (circles).
  const auto config = CaseConfig::load(dir / "case.yaml");
  const auto delta = geometry::read_thickness_ratio(config.section("wall"));
  const auto ext_pts = contour_points(b.exterior_branches);
  const auto lum_pts = contour_points(b.lumen_branches);
  std::vector<Eigen::Vector3d> xs;
  for (const auto& p : ext_pts) xs.push_back(p.x);
  const auto d = geometry::distances_to_surface(b.lumen, xs);
  const auto smoothed = smoothed_vertices(b.lumen);
  std::vector<double> ds;
  if (!smoothed.empty()) ds = geometry::nearest_distances(smoothed, xs);
  double worst = 0;
  for (size_t i = 0; i < ext_pts.size(); ++i) {
    const double r = lum_pts[i].radius;  // same order: same contours, same points
    const double dl = delta.of(ext_pts[i].branch, ext_pts[i].contour);
    if (!smoothed.empty() && ds[i] < (1 + dl) * r) continue;
    if (inside_other_branch(b.exterior_branches, ext_pts[i].branch, ext_pts[i].x, 0.05)) continue;
    worst = std::max(worst, std::abs(d[i] - dl * r) / (dl * r));
  }
  std::cout << kind << ": wall thickness worst deviation " << worst * 100 << " % of delta*r\n";
  EXPECT_LT(worst, 0.03);

  // The exterior never touches the lumen.
  EXPECT_FALSE(geometry::surfaces_intersect(b.lumen, b.exterior));
  const auto gap = geometry::distances_to_surface(b.lumen, b.exterior.points);
  EXPECT_GT(*std::min_element(gap.begin(), gap.end()), 0.0);
}

INSTANTIATE_TEST_SUITE_P(Cases, IdealizedCase,
                         ::testing::Values("straight-tube", "curved-tube", "t-junction",
                                           "abdominal-aorta", "parallel-branches"),
                         [](const auto& info) {
                           std::string n = info.param;
                           std::replace(n.begin(), n.end(), '-', '_');
                           return n;
                         });

TEST(Smoothing, MovesNoVertexOutsideItsNeighbourhood) {
  TempDir dir("smoothing");
  generate("t-junction", dir.str());
  const auto config = CaseConfig::load(dir / "case.yaml");
  const auto branches = io::read_case_branches(config);
  auto settings = geometry::read_surface_settings(config.section("lumen"));
  const auto smooth = geometry::build_vessel_surface(branches, settings, "");
  settings.smoothing.method = "none";
  const auto raw = geometry::build_vessel_surface(branches, settings, "");
  ASSERT_EQ(raw.united.surface.points.size(), smooth.united.surface.points.size());
  size_t moved = 0, flagged = 0;
  for (size_t i = 0; i < raw.united.surface.points.size(); ++i) {
    const double m = (raw.united.surface.points[i] - smooth.united.surface.points[i]).norm();
    if (!smooth.smoothed[i]) EXPECT_EQ(m, 0.0) << "vertex " << i << " outside the neighbourhood moved";
    flagged += smooth.smoothed[i];
    moved += m > 0;
  }
  EXPECT_GT(flagged, 0u);
  EXPECT_GT(moved, flagged / 2);  // smoothing did act inside
}

// ---- the SimVascular demo project -------------------------------------------

TEST(DemoProject, AortaAndIliacLumenAndExterior) {
  if (!have_demo()) GTEST_SKIP() << "no SimVascular demo at " << demo_dir();
  TempDir dir("demo");
  write_file(dir / "case.yaml", "name: demo\ngeometry:\n  project: " + demo_dir() +
                                    "\n  branches: [aorta, right_iliac]\n");
  const Built b = build_case(dir / "case.yaml", dir / "out");
  if (HasFailure()) return;
  expect_valid_surface(b.lumen, "demo lumen");
  expect_valid_surface(b.exterior, "demo exterior");
  size_t n = 0;
  const double err = worst_fidelity(b.lumen, b.lumen_branches, &n);
  std::cout << "demo: lumen fidelity " << err * 100 << " % of r over " << n << " points\n";
  EXPECT_LT(err, 0.01);
  const double ext = worst_fidelity(b.exterior, b.exterior_branches, &n);
  std::cout << "demo: exterior fidelity " << ext * 100 << " % of r over " << n << " points\n";
  EXPECT_LT(ext, 0.01);
  EXPECT_FALSE(geometry::surfaces_intersect(b.lumen, b.exterior));
}

TEST(DemoProject, AortaLoftMatchesSimVascularsLoft) {
  if (!have_demo()) GTEST_SKIP() << "no SimVascular demo at " << demo_dir();
  const auto branches = io::read_project(demo_dir() + "/Paths", demo_dir() + "/Segmentations", {"aorta"});
  geometry::SurfaceSettings settings;
  const auto ours = geometry::build_vessel_surface(branches, settings, "");
  // SimVascular's loft has no caps: compare against our wall face only.
  io::PolyData wall;
  wall.points = ours.united.surface.points;
  const auto& ids = ours.united.surface.cell_data.at("ModelFaceID").values;
  for (size_t t = 0; t < ids.size(); ++t)
    if (ids[t] == 1) wall.triangles.push_back(ours.united.surface.triangles[t]);
  const auto sv = io::read_vtp(demo_dir() + "/Segmentations/lofted-aorta.vtp");
  double mean_r = 0;
  size_t n = 0;
  for (const auto& s : ours.branches[0].sections) mean_r += s.radius, ++n;
  mean_r /= n;
  const double h = geometry::hausdorff_distance(wall, sv);
  std::cout << "demo aorta: Hausdorff distance to SimVascular's loft " << h << " cm = "
            << 100 * h / mean_r << " % of the mean radius " << mean_r << " cm\n";
  EXPECT_LT(h, 0.03 * mean_r);
}
