// tunica-spline and tunica-wall on every idealized case and the SimVascular
// demo project: valid surfaces, fidelity to the contours, wall thickness,
// and the refusal of bad input (issue: segment-to-spline and tissue-wall builder).
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "../support/testing.hpp"
#include "centerline/centerlines.hpp"
#include "core/config.hpp"
#include "geometry/surface_ops.hpp"
#include "geometry/tissue_wall.hpp"
#include "geometry/vessel_surface.hpp"
#include "io/case_input.hpp"
#include "surface_checks.hpp"
#include "io/vtk_io.hpp"
#include "io/simvascular.hpp"

using namespace tunica;
using namespace tunica::testing;
namespace fs = std::filesystem;

namespace {

struct Built {
  std::vector<data::Branch> lumen_branches, exterior_branches;
  data::PolyData lumen, exterior;
  nlohmann::json lumen_faces;
};

// Runs spline and wall on a case folder; the outputs go to <dir>/out.
Built build_case(const std::string& case_yaml, const std::string& out, const std::string& input = "",
                 const std::string& level = "") {
  const std::string in = (input.empty() ? "" : " --input " + input) + (level.empty() ? "" : " --level " + level);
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

  // Wall thickness: every exterior wall vertex (gmsh puts them on the exterior
  // B-Rep) lies delta*r from the lumen B-Rep, away from smoothing neighbourhoods
  // and from the walls of other branches (junction regions).
  const auto config = CaseConfig::load(dir / "case.yaml");
  const auto delta = geometry::read_thickness_ratio(config.section("wall"));
  const auto sections = contour_sections(b.lumen_branches);
  std::vector<bool> on_wall(b.exterior.points.size(), false);
  const auto& ext_ids = b.exterior.cell_data.at("ModelFaceID").values;
  for (size_t t = 0; t < ext_ids.size(); ++t)
    if (ext_ids[t] == 1)
      for (int v : b.exterior.triangles[t]) on_wall[size_t(v)] = true;
  const auto& smoothed = b.exterior.point_data.at("Smoothed").values;
  const auto lumen_smoothed = smoothed_vertices(b.lumen);
  std::vector<Eigen::Vector3d> candidates, xs;
  for (size_t i = 0; i < b.exterior.points.size(); ++i)
    if (on_wall[i] && smoothed[i] < 0.5) candidates.push_back(b.exterior.points[i]);
  // At most ~3000 vertices, evenly picked: the exact B-Rep projection is slow.
  const size_t stride = 1 + candidates.size() / 3000;
  for (size_t i = 0, j = 0; i < candidates.size(); i += stride) candidates[j++] = candidates[i];
  candidates.resize((candidates.size() + stride - 1) / stride);
  std::vector<double> to_smoothed(candidates.size(), INFINITY);
  if (!lumen_smoothed.empty()) to_smoothed = geometry::nearest_distances(lumen_smoothed, candidates);
  std::vector<double> expected;
  auto delta_of = [&](const std::string& br, int c) { return delta.of(br, c); };
  for (size_t i = 0; i < candidates.size(); ++i) {
    const auto& x = candidates[i];
    const auto w = local_wall(sections, x, delta_of);
    if (w.radius == 0) continue;  // beyond the end planes (never on the wall face)
    if (near_other_branch(b.exterior_branches, w.branch, x, 2 * w.delta * w.radius)) continue;
    if (to_smoothed[i] < (1 + 2 * w.delta) * w.radius) continue;
    xs.push_back(x);
    expected.push_back(w.delta * w.radius);
  }
  const auto d = distances_to_brep_walls(dir / "out/lumen.brep", xs);
  double worst = 0;
  size_t at = 0;
  for (size_t i = 0; i < xs.size(); ++i)
    if (std::abs(d[i] - expected[i]) / expected[i] > worst) worst = std::abs(d[i] - expected[i]) / expected[i], at = i;
  if (!xs.empty())
    std::cout << kind << ": worst at (" << xs[at].transpose() << "): distance " << d[at] << " cm, expected " << expected[at] << " cm\n";
  std::cout << kind << ": wall thickness worst deviation " << worst * 100 << " % of delta*r over "
            << xs.size() << " exterior vertices\n";
  EXPECT_GT(xs.size(), 100u);
  EXPECT_LT(worst, 0.03);

  // The exterior never touches the lumen.
  EXPECT_FALSE(geometry::surfaces_intersect(geometry::face_subset(b.lumen, 1),
                                            geometry::face_subset(b.exterior, 1)));
  const auto gap = geometry::distances_to_surface(geometry::face_subset(b.lumen, 1), wall_vertices(b.exterior));
  EXPECT_GT(*std::min_element(gap.begin(), gap.end()), 0.0);
}

INSTANTIATE_TEST_SUITE_P(Cases, IdealizedCase,
                         ::testing::Values("straight-tube", "curved-tube", "t-junction",
                                           "abdominal-aorta", "parallel-branches", "visceral-aorta"), param_name);

namespace {

// The t-junction case's branches and lumen settings, generated in `dir`.
struct TJunction {
  std::vector<data::Branch> branches;
  geometry::SurfaceSettings settings;
  explicit TJunction(const TempDir& dir) {
    generate("t-junction", dir.str());
    const auto config = CaseConfig::load(dir / "case.yaml");
    branches = io::read_case_branches(config);
    settings = geometry::read_surface_settings(config.section("lumen"));
  }
};

}  // namespace

TEST(Smoothing, MovesNoVertexOutsideItsNeighbourhood) {
  TempDir dir("smoothing");
  auto [branches, settings] = TJunction(dir);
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

// SimVascular's other loft method across the sections (lumen.loft: spline),
// through the union of two branches.
TEST(SplineLoft, TJunctionIsValidAndFaithful) {
  TempDir dir("spline-loft");
  auto [branches, settings] = TJunction(dir);
  settings.loft = "spline";
  geometry::write_vessel_surface(geometry::build_vessel_surface(branches, settings, ""),
                                 dir / "lumen.vtp", dir / "lumen.faces.json");
  const auto lumen = io::read_vtp(dir / "lumen.vtp");
  expect_valid_surface(lumen, "t-junction spline-loft lumen");
  size_t n = 0;
  const double err = worst_fidelity(lumen, branches, &n);
  std::cout << "t-junction, spline loft: lumen fidelity " << err * 100 << " % of r over " << n << " points\n";
  EXPECT_LT(err, 0.01);
  EXPECT_GT(n, 0u);
}

// ---- the SimVascular demo project -------------------------------------------

// The shipped case at medium (issue 24: the radius-adapted surfaces, 64
// edges per circle and edges of 0.15 radii, keep every contour point within
// 1 % of its radius).
TEST(DemoProject, AortaAndIliacLumenAndExterior) {
  TempDir dir("demo");
  const Built b = build_case(demo_dir() + "/case.yaml", dir / "out", demo_dir(), "medium");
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
  EXPECT_FALSE(geometry::surfaces_intersect(geometry::face_subset(b.lumen, 1),
                                            geometry::face_subset(b.exterior, 1)));
  // Its centerlines (the agreement kept at medium): one per outlet, from the
  // inlet's centre to its cap's, the inscribed radius the distance to the
  // exterior.
  const auto r = run(bin("tunica-centerline") + " --case " + demo_dir() + "/case.yaml --level medium --out " +
                     dir / "out");
  ASSERT_EQ(r.code, 0) << r.output;
  const auto exterior = io::read_vtp(dir / "out/exterior.vtp");
  const auto lines = io::read_vtp(dir / "out/centerlines.vtp");
  const std::string faces = dir / "out/exterior.faces.json";
  const auto outlets = centerline::outlet_names(faces);
  ASSERT_EQ(outlets.size(), 2u);
  ASSERT_EQ(lines.lines.size(), 2u);
  const auto caps = centerline::read_caps(faces, exterior, outlets);
  const auto inlet = centerline::read_caps(faces, exterior, {"inlet"})[0];
  const auto& R = lines.point_data.at("MaximumInscribedSphereRadius").values;
  for (size_t k = 0; k < caps.size(); ++k) {
    const auto& line = lines.lines[k];
    const double start = (lines.points[size_t(line.front())] - inlet.center).norm();
    const double end = (lines.points[size_t(line.back())] - caps[k].center).norm();
    std::cout << "demo " << caps[k].name << ": " << line.size() << " points, starts " << start
              << " cm from the inlet centre, ends " << end << " cm from its cap centre\n";
    EXPECT_LE(start, inlet.radius);
    EXPECT_LE(end, caps[k].radius);
    // The maximum inscribed sphere touches the surface: its radius is the
    // distance from the centre to the exterior (measured independently, AABB
    // tree), away from the caps where the sphere is cut by the cap plane.
    std::vector<Eigen::Vector3d> inner;
    std::vector<double> radius;
    const auto& s = lines.point_data.at("Abscissa").values;
    const double length = s[size_t(line.back())];
    for (int i : line)
      if (s[size_t(i)] > 2 * inlet.radius && s[size_t(i)] < length - 2 * caps[k].radius)
        inner.push_back(lines.points[size_t(i)]), radius.push_back(R[size_t(i)]);
    const auto d = geometry::distances_to_surface(exterior, inner);
    double worst = 0;
    for (size_t i = 0; i < d.size(); ++i) worst = std::max(worst, std::abs(radius[i] - d[i]) / d[i]);
    std::cout << "demo " << caps[k].name << ": radius vs distance to the exterior, worst " << 100 * worst
              << " % over " << d.size() << " points\n";
    EXPECT_GT(d.size(), 100u);
    EXPECT_LT(worst, 0.05);
  }
}

// The stored lofted-aorta.vtp is SimVascular's spline loft (the Kochanek
// spline on the contour index, 12 samples per span, 60 around): a
// re-implementation of that method reproduces the file to 1e-5 cm
// (bench/simvascular-loft-reference.py), so it is compared with our loft by
// the same method. SimVascular's NURBS method is 6.5 % of the radius from it.
TEST(DemoProject, AortaLoftMatchesSimVascularsLoft) {
  const auto branches = io::read_project(demo_dir() + "/Paths", demo_dir() + "/Segmentations", {"aorta"});
  geometry::SurfaceSettings settings;
  settings.loft = "spline";
  const auto ours = geometry::build_vessel_surface(branches, settings, "");
  // SimVascular's loft has no caps: compare against our wall face only.
  const data::PolyData wall = geometry::face_subset(ours.united.surface, 1);
  const auto sv = io::read_vtp(demo_dir() + "/Segmentations/lofted-aorta.vtp");
  double mean_r = 0;
  size_t n = 0;
  for (const auto& s : ours.branches[0].sections) mean_r += s.radius, ++n;
  mean_r /= n;
  const double h = geometry::hausdorff_distance(wall, sv);
  const auto d = geometry::distances_to_surface(wall, sv.points);
  double mean = 0;
  for (double x : d) mean += x / d.size();
  std::cout << "demo aorta: Hausdorff distance to SimVascular's loft " << h << " cm = "
            << 100 * h / mean_r << " % of the mean radius " << mean_r << " cm; mean distance "
            << mean << " cm = " << 100 * mean / mean_r << " %\n";
  EXPECT_LT(h, 0.03 * mean_r);
  EXPECT_LT(mean, 0.005 * mean_r);
}
