// The make-driven case pipeline (Makefile.cases): every idealized case runs
// what its scene needs and stops cleanly; a second run does nothing; a change
// in one section re-runs only the stages that read it; a missing CASE folder
// is refused before anything is written.
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <thread>

#include "../support/testing.hpp"
#include "make_testing.hpp"
#include "report_testing.hpp"
#include "core/provenance.hpp"
#include "io/msh_reader.hpp"

#include <Eigen/Geometry>
#include <array>
#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>
#include <set>
#include <sstream>

using namespace tunica::testing;
namespace fs = std::filesystem;

namespace {

std::map<std::string, fs::file_time_type> stamps(const std::string& dir) {
  std::map<std::string, fs::file_time_type> m;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.is_regular_file()) m[e.path().string()] = e.last_write_time();
  return m;
}

class MakeCase : public ::testing::TestWithParam<std::string> {};

// Every interface triangle is a face of exactly one fluid and one wall tet,
// every other boundary triangle of its region is tagged, and no tet is flat.
// A layered case (curved-tube-layered) has the layers media and adventitia,
// each layer_media_adventitia triangle one face of each layer's tets.
void expect_conforming_mesh(const tunica::data::TetMesh& m, bool rigid, bool layered) {
  using Face = std::array<int, 3>;
  std::map<Face, std::array<int, 2>> count, per_layer;  // fluid, wall tets; first, second layer's tets
  const int fluid = int(std::find(m.region_names.begin(), m.region_names.end(), "fluid") - m.region_names.begin());
  for (size_t e = 0; e < m.tets.size(); ++e) {
    const auto& t = m.tets[e];
    const Eigen::Vector3d a = m.nodes[size_t(t[0])];
    EXPECT_GT(std::abs((m.nodes[size_t(t[1])] - a).cross(m.nodes[size_t(t[2])] - a).dot(m.nodes[size_t(t[3])] - a)), 0);
    for (int k = 0; k < 4; ++k) {
      Face f = {t[size_t((k + 1) % 4)], t[size_t((k + 2) % 4)], t[size_t((k + 3) % 4)]};
      std::sort(f.begin(), f.end());
      ++count[f][m.tet_region[e] == fluid ? 0 : 1];
      if (layered && m.tet_layer[e] >= 0) ++per_layer[f][size_t(m.tet_layer[e])];
    }
  }
  EXPECT_EQ(m.region_names.size(), rigid ? 1u : 2u);
  if (layered) {
    EXPECT_EQ(m.layer_names, (std::vector<std::string>{"media", "adventitia"}));
    ASSERT_EQ(m.tet_layer.size(), m.tets.size());
    ASSERT_TRUE(m.faces.count("layer_media_adventitia"));
    std::set<Face> between;
    for (auto tri : m.faces.at("layer_media_adventitia")) {
      std::sort(tri.begin(), tri.end());
      const Face f = {tri[0], tri[1], tri[2]};
      between.insert(f);
      EXPECT_EQ(per_layer[f], (std::array<int, 2>{1, 1})) << "a layer face not between the layers";
    }
    for (const auto& [f, c] : per_layer)  // conforming: every shared face is tagged
      if (c[0] == 1 && c[1] == 1) EXPECT_TRUE(between.count(f)) << "an untagged face between the layers";
  } else {  // one tissue layer: no layer volumes or faces
    EXPECT_TRUE(m.layer_names.empty());
    EXPECT_TRUE(m.tet_layer.empty());
  }
  std::set<Face> tagged;
  for (const auto& [name, tris] : m.faces) {
    if (!layered) EXPECT_NE(name.rfind("layer_", 0), 0u) << "a one-layer wall with the face " << name;
    if (rigid) EXPECT_TRUE(name.rfind("wall_", 0) != 0 && name != "exterior") << "rigid wall mesh has " << name;
    for (const auto& tri : tris) {
      Face f = {tri[0], tri[1], tri[2]};
      std::sort(f.begin(), f.end());
      tagged.insert(f);
      if (name == "interface" && !rigid) {
        EXPECT_EQ(count[f][0], 1);
        EXPECT_EQ(count[f][1], 1);
      }
    }
  }
  long untagged = 0;
  for (const auto& [f, c] : count)
    if ((c[0] + c[1] == 1) && !tagged.count(f)) ++untagged;
  EXPECT_EQ(untagged, 0) << "boundary triangles without a tag";
  if (!rigid) EXPECT_FALSE(m.faces.at("interface").empty());
}

}  // namespace

TEST_P(MakeCase, AllRunsOnceThenDoesNothing) {
  const std::string kind = GetParam();
  TempDir runs("make-" + kind);
  // abdominal-aorta's FSI (initial flow, prestress, two cycles) is patient
  // scale: here its stages up to the fibres; tests/pipeline/test_abdominal_aorta.cpp
  // runs its initial flow's first steps.
  const std::string target = kind == "abdominal-aorta" ? "fibers" : "all";
  // The mesher's status every half second (issue 29 D4): a plain line in a log.
  auto r = run("TUNICA_HEARTBEAT=0.5 " + make(runs.str(), "CASE=" + kind + " LEVEL=coarse " + target));
  ASSERT_EQ(r.code, 0) << r.output;
  const std::string first_run = r.output;
  const std::string run_dir = runs / (kind + "/coarse");
  EXPECT_TRUE(fs::exists(run_dir + "/lumen.vtp")) << r.output;
  std::ifstream scene_file(run_dir + "/scene.mk");  // the scene the pipeline read (tunica-config)
  const std::string scene{std::istreambuf_iterator<char>(scene_file), std::istreambuf_iterator<char>()};
  const bool rigid = scene.find("SCENE_WALL := rigid") != std::string::npos;
  EXPECT_EQ(fs::exists(run_dir + "/exterior.vtp"), !rigid) << r.output;
  // Centerlines serve the fibres: a GOH scene needs them, others do not build them.
  const bool goh = scene.find("SCENE_WALL := goh") != std::string::npos;
  EXPECT_EQ(fs::exists(run_dir + "/centerlines.vtp"), goh) << r.output;
  // ... and fibers.h5 (issue 6), for the mesh of the same run.
  EXPECT_EQ(fs::exists(run_dir + "/fibers.h5"), goh) << r.output;
  EXPECT_EQ(fs::exists(run_dir + "/fibers.vtu"), goh) << r.output;

  // The mesh: lumen only for a rigid wall; conforming, no sliver (issue 4), read
  // back from mesh.msh independently of the mesher's own checks.
  const auto mesh = tunica::io::read_msh(run_dir + "/mesh.msh");
  const bool layered = kind == "curved-tube-layered";
  expect_conforming_mesh(mesh, rigid, layered);
  const auto quality = nlohmann::json::parse(std::ifstream(run_dir + "/mesh-quality.json"));
  for (const auto& [region, q] : quality["regions"].items()) {
    std::cout << kind << " " << region << ": " << q["tetrahedra"] << " tets, min dihedral " << q["min_dihedral_deg"]
              << " deg, min scaled Jacobian " << q["min_scaled_jacobian"] << "\n";
    // Issue 4: at least 5 degrees on every generated case at every level.
    EXPECT_GE(q["min_dihedral_deg"].get<double>(), 5.0) << region << "\n" << quality["worst_tetrahedra"].dump(1);
    EXPECT_GT(q["min_scaled_jacobian"].get<double>(), 0.0) << region;
  }
  // The forecast the time left rests on (mesh_forecast.hpp): the counts the
  // size field gave before gmsh ran, against gmsh's.
  for (const char* region : {"fluid", "wall"}) {
    if (!quality["regions"].contains(region)) continue;
    const double made = quality["regions"][region]["tetrahedra"].get<double>();
    const double forecast = quality["forecast"][std::string(region) + "_tetrahedra"].get<double>();
    std::cout << kind << " " << region << ": " << forecast << " tetrahedra forecast, " << made << " made\n";
    EXPECT_NEAR(forecast / made, 1.0, 0.2) << region;  // 0.89-1.07 on the shipped cases
  }
  // While gmsh meshes the volumes (seconds on curved-tube and visceral-aorta),
  // the line says the time left in the step and in all.
  if (kind == "curved-tube" || kind == "visceral-aorta") {
    const std::string t = "([0-9.]+ s|[0-9]+ min [0-9]+ s|[0-9]+ h [0-9]+ min)";
    const std::regex running(".*tunica-mesh: boundary layer, core and volume meshes \\(gmsh\\): " + t + " \\(" + t +
                             " in all\\), (about " + t + " left of it|past the expected " + t + "), about " + t +
                             " left in all, memory .*");
    std::istringstream lines(first_run);
    int shown = 0;
    for (std::string line; std::getline(lines, line);)
      if (line.find("volume meshes (gmsh): ") != std::string::npos) shown += std::regex_match(line, running) ? 1 : -100;
    EXPECT_GT(shown, 0) << first_run;
  }
  // Issue 4, wall resolution: the requested elements across the wall, along
  // the normal from every interface node (rays leaving through a wall cap are
  // rejected: the rim nodes).
  if (quality.contains("wall_elements_across")) {
    const auto& w = quality["wall_elements_across"];
    std::cout << kind << " wall (" << quality.value("wall_mesh", "") << "): elements across min " << w["min"] << " mean "
              << w["mean"] << ", " << w["samples"] << " rays, " << w["rejected"] << " rejected\n";
    if (w.contains("requested")) EXPECT_GE(w["min"].get<double>(), w["requested"].get<double>());
    EXPECT_GT(w["samples"].get<long>(), 9 * w["rejected"].get<long>());
  }
  EXPECT_TRUE(fs::exists(run_dir + "/.sections/lumen.stamp")) << "section stamps deleted:\n" << r.output;
  const auto before = stamps(run_dir);
  r = run(make(runs.str(), "CASE=" + kind + " LEVEL=coarse " + target));
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_EQ(r.output.find("tunica-spline"), std::string::npos) << "re-ran the loft:\n" << r.output;
  EXPECT_EQ(r.output.find("tunica-wall"), std::string::npos) << "re-ran the wall:\n" << r.output;
  EXPECT_EQ(r.output.find("tunica-centerline"), std::string::npos) << "re-ran the centerlines:\n" << r.output;
  EXPECT_EQ(r.output.find("tunica-mesh"), std::string::npos) << "re-ran the mesher:\n" << r.output;
  EXPECT_EQ(r.output.find("tunica-fiber"), std::string::npos) << "re-ran the fibre generator:\n" << r.output;
  EXPECT_EQ(r.output.find("tunica-solve"), std::string::npos) << "re-ran the solver:\n" << r.output;
  EXPECT_EQ(stamps(run_dir), before) << "a second run changed files";
  // curved-tube has the FSI sections (the paper's benchmark; 5 ms at coarse):
  // its `all` ends with the FSI solve, GOH wall and fibres included; the
  // layered one (3 ms) with a law and fibre angles per layer.
  if (kind == "curved-tube" || layered) {
    const auto fsi = read_columns(run_dir + "/solve/fsi.csv");
    const size_t rows = layered ? 4 : 6;
    ASSERT_EQ(fsi.at("time").size(), rows);
    for (size_t k = 1; k < rows; ++k) {
      EXPECT_LT(fsi.at("interface_slip")[k], 1e-12);
      EXPECT_GT(fsi.at("min_J_wall")[k], 0.99);
      EXPECT_GT(fsi.at("net_inflow")[k], fsi.at("net_inflow")[k - 1]) << "the ramp's inflow fills the widening lumen";
    }
    const auto physics = nlohmann::json::parse(std::ifstream(run_dir + "/solve/solver-log.json"))["physics"];
    EXPECT_TRUE(physics["fibres"].get<bool>()) << physics.dump();
    EXPECT_TRUE(physics["mesh_motion"].get<bool>());
    if (layered) {
      const std::string wall = physics["regions"]["wall"].get<std::string>();
      EXPECT_NE(wall.find("media: goh"), std::string::npos) << wall;
      EXPECT_NE(wall.find("adventitia: goh"), std::string::npos) << wall;
      EXPECT_NE(first_run.find("adventitia: theta 28 deg"), std::string::npos) << first_run;
      EXPECT_NE(first_run.find("media: theta 61 deg"), std::string::npos) << first_run;
    }
  }
  // Deterministic outputs (issue 27 D6): the stages up to the fibres again, in
  // another folder, give the same bytes (the logs of times and the
  // provenance, which names the folders, aside). The solve's are checked by
  // the resume tests (FaultsInMake), bit for bit against an uninterrupted run.
  if (kind == "curved-tube") {
    TempDir again("make-again");
    r = run(make(again.str(), "CASE=" + kind + " LEVEL=coarse fibers"));
    ASSERT_EQ(r.code, 0) << r.output;
    const std::string again_dir = again / (kind + "/coarse");
    for (const char* file : {"lumen.vtp", "lumen.faces.json", "lumen.brep", "exterior.vtp", "exterior.faces.json",
                             "exterior.brep", "mesh.msh", "mesh.vtu", "mesh-faces.vtp", "mesh-quality.json",
                             "centerlines.vtp", "fibers.h5", "fibers.vtu"})
      EXPECT_EQ(tunica::file_sha256(run_dir + "/" + file), tunica::file_sha256(again_dir + "/" + file)) << file;
  }
  // The cases with close branch origins (issue 24): their column walls, with
  // the Delaunay fills local to the bridges and creases, the same across
  // processes.
  if (kind == "abdominal-aorta" || kind == "visceral-aorta") {
    EXPECT_EQ(quality.value("wall_mesh", ""), kind == "visceral-aorta" ? "layers+bridge" : "layers");
    TempDir again("mesh-again");
    r = run(bin("tunica-mesh") + " --case " TUNICA_SOURCE_DIR "/cases/" + kind + "/case.yaml --level coarse --lumen " +
            run_dir + "/lumen.vtp --exterior " + run_dir + "/exterior.vtp --out " + again.str());
    ASSERT_EQ(r.code, 0) << r.output;
    for (const char* file : {"mesh.msh", "mesh.vtu", "mesh-faces.vtp", "mesh-quality.json"})
      EXPECT_EQ(tunica::file_sha256(run_dir + "/" + file), tunica::file_sha256(again / file)) << file;
  }
  // Where the columns fail (on demand here: TUNICA_INJECT_FAULT) the mesher
  // starts itself again for the Delaunay wall, its reason in
  // mesh-quality.json, with the counts of a Delaunay wall asked for at once.
  // (Not its bytes: gmsh numbers the Delaunay wall's nodes in an order that
  // changes from run to run, and the relocation follows it,
  // docs/reliability.md.)
  if (kind == "straight-tube") {
    TempDir base("mesh-restart");
    const std::string mesh = bin("tunica-mesh") + " --case " TUNICA_SOURCE_DIR "/cases/" + kind +
                             "/case.yaml --level coarse --lumen " + run_dir + "/lumen.vtp --exterior " + run_dir +
                             "/exterior.vtp --out ";
    r = run("TUNICA_INJECT_FAULT=wall-columns " + mesh + (base / "restarted"));
    ASSERT_EQ(r.code, 0) << r.output;
    EXPECT_NE(r.output.find("meshing the wall by Delaunay, in a fresh process"), std::string::npos) << r.output;
    r = run(mesh + (base / "direct") + " --wall-mesh delaunay");
    ASSERT_EQ(r.code, 0) << r.output;
    const auto restarted = nlohmann::json::parse(file_text(base / "restarted/mesh-quality.json"));
    const auto direct = nlohmann::json::parse(file_text(base / "direct/mesh-quality.json"));
    EXPECT_NE(restarted.value("wall_fallback", "").find("on demand"), std::string::npos) << restarted.dump();
    EXPECT_EQ(restarted.value("wall_mesh", ""), "delaunay");
    for (const char* region : {"fluid", "wall"})
      for (const char* count : {"tetrahedra", "nodes"})
        EXPECT_EQ(restarted["regions"][region][count], direct["regions"][region][count]) << region << " " << count;
  }
  // The case report (issue 29 D3): `make report` after `all` runs no stage
  // again; its page names every stage that ran and opens in Chromium.
  if (kind == "curved-tube") {
    r = run(make(runs.str(), "CASE=" + kind + " LEVEL=coarse report"));
    ASSERT_EQ(r.code, 0) << r.output;
    EXPECT_EQ(r.output.find("tunica-solve"), std::string::npos) << "re-ran the solver:\n" << r.output;
    std::ifstream in(run_dir + "/report/index.html");
    const std::string html{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
    for (const char* tool : {"tunica-spline", "tunica-wall", "tunica-mesh", "tunica-centerline", "tunica-fiber",
                             "tunica-solve"})
      EXPECT_NE(html.find(std::string("<td>") + tool + "</td>"), std::string::npos) << tool << " not in the stages";
    expect_report_opens_in_chromium(run_dir + "/report", runs / "report.png");
    std::filesystem::remove_all(std::filesystem::temp_directory_path() / ("tunica-chromium-" + std::to_string(::getpid())));
  }
}

INSTANTIATE_TEST_SUITE_P(Cases, MakeCase,
                         ::testing::Values("straight-tube", "curved-tube", "curved-tube-layered", "t-junction",
                                           "abdominal-aorta", "parallel-branches", "visceral-aorta"), param_name);

TEST(Make, ASectionChangeReRunsOnlyTheStagesThatReadIt) {
  TempDir work("make-sections");
  // A private copy of a case, so its case.yaml can be edited.
  const std::string case_dir = work / "tube";
  fs::create_directories(case_dir);
  fs::copy_file(TUNICA_SOURCE_DIR "/cases/straight-tube/case.yaml", case_dir + "/case.yaml");
  const std::string runs = work / "runs";
  auto r = run(make(runs, "CASE=" + case_dir + " lumen wall"));
  ASSERT_EQ(r.code, 0) << r.output;
  // make compares modification times, which the kernel stamps with a coarse
  // clock: an edit within the same tick as the last stamp would look older.
  // A person never edits that fast; the test waits a little before each edit.
  auto pause = [] { std::this_thread::sleep_for(std::chrono::milliseconds(1100)); };
  // A solver setting (a section neither stage reads): nothing re-runs.
  pause();
  std::ofstream(case_dir + "/case.yaml", std::ios::app) << "\nsolver: {}\n";
  r = run(make(runs, "CASE=" + case_dir + " lumen wall"));
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_EQ(r.output.find("tunica-spline"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("tunica-wall"), std::string::npos) << r.output;
  // A wall setting: the wall re-runs, the loft of the lumen does not.
  pause();
  std::ifstream in(case_dir + "/case.yaml");
  std::string text((std::istreambuf_iterator<char>(in)), {});
  const auto pos = text.find("delta:");
  ASSERT_NE(pos, std::string::npos);
  text.replace(pos, text.find('\n', pos) - pos, "delta: 0.31");
  write_file(case_dir + "/case.yaml", text);
  r = run(make(runs, "CASE=" + case_dir + " lumen wall"));
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_EQ(r.output.find("tunica-spline"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("tunica-wall"), std::string::npos) << r.output;
}

// A case that extends another (`extends:`) runs from the merged sections,
// and an edit of the base re-runs the stages that read the edited section.
TEST(Make, AnEditOfTheCaseExtendedReRunsWhatItFeeds) {
  TempDir work("make-extends");
  const std::string base = work / "tube", derived = work / "thinner";
  fs::create_directories(base);
  fs::create_directories(derived);
  fs::copy_file(TUNICA_SOURCE_DIR "/cases/straight-tube/case.yaml", base + "/case.yaml");
  write_file(derived + "/case.yaml", "extends: ../tube   # the straight tube\nwall: {delta: 0.2}\n");
  const std::string runs = work / "runs";
  auto r = run(make(runs, "CASE=" + derived + " lumen wall"));
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_TRUE(fs::exists(runs + "/thinner/coarse/exterior.vtp")) << r.output;
  std::this_thread::sleep_for(std::chrono::milliseconds(1100));  // see the test above
  std::ifstream in(base + "/case.yaml");
  std::string text((std::istreambuf_iterator<char>(in)), {});
  const auto pos = text.find("\nlumen: {}");
  ASSERT_NE(pos, std::string::npos);
  write_file(base + "/case.yaml", text.replace(pos, 10, "\nlumen: {elements_per_circle: 20}"));
  r = run(make(runs, "CASE=" + derived + " lumen wall"));
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("tunica-spline"), std::string::npos) << "the base's lumen edit did not re-run the loft:\n"
                                                               << r.output;
}

TEST(Make, RefusesACaseFolderThatDoesNotExist) {
  TempDir runs("make-missing");
  const auto r = run(make(runs.str(), "CASE=/no/such/case all"));
  EXPECT_NE(r.code, 0);
  EXPECT_NE(r.output.find("/no/such/case"), std::string::npos) << r.output;
  EXPECT_TRUE(fs::is_empty(runs.str())) << "wrote output for a missing case";
}

TEST(Make, BadCaseYamlKeyIsRefusedWithTheClosestKey) {
  TempDir work("make-badkey");
  write_file(work / "c/case.yaml", "name: c\ngeomtry: {}\n");
  const auto r = run(bin("tunica-config") + " --case " + (work / "c/case.yaml") + " --scene-make " + (work / "scene.mk"));
  EXPECT_EQ(r.code, 1) << r.output;
  EXPECT_NE(r.output.find("geomtry"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("geometry"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("case.yaml"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(work / "scene.mk"));
}

// Issue 24, Deliver 6: every section a stage of the scene reads is checked
// before the first stage runs: a bad wall.delta stops `make all` at once, with
// nothing built.
TEST(Make, ABadSectionOfALaterStageStopsMakeBeforeTheFirstStage) {
  TempDir work("make-front");
  const std::string case_dir = work / "tube", runs = work / "runs";
  for (const auto& [key, bad] : std::vector<std::pair<std::string, std::string>>{
           {"wall.delta", "wall:\n  delta: -0.1\n"},
           {"mesh.layers", "mesh:\n  layers: 0\n"},
           {"mesh.max_memory", "mesh:\n  max_memory: lots\n"},
           {"lumen.surface_size", "lumen:\n  surface_size: {relative: 0.3, min: 2 mm, max: 1 mm}\n"}}) {
    std::string text = straight_tube_case_with_wall("neo-hookean");
    // Replace the section of the same name (the case's own, if any) by the bad one.
    const std::string section = key.substr(0, key.find('.'));
    const auto at = text.find("\n" + section + ":");
    if (at != std::string::npos) {
      auto end = text.find("\n", at + 1);
      while (end != std::string::npos && end + 1 < text.size() && (text[end + 1] == ' ' || text[end + 1] == '#'))
        end = text.find("\n", end + 1);
      text.erase(at + 1, end == std::string::npos ? std::string::npos : end - at);
    }
    write_file(case_dir + "/case.yaml", text + "\n" + bad);
    const auto r = run(make(runs, "CASE=" + case_dir + " all"));
    EXPECT_NE(r.code, 0) << key << "\n" << r.output;
    EXPECT_NE(r.output.find(key), std::string::npos) << key << "\n" << r.output;
    EXPECT_EQ(r.output.find("tunica-spline"), std::string::npos) << key << ": a stage ran\n" << r.output;
    EXPECT_FALSE(fs::exists(runs + "/tube/coarse/lumen.vtp")) << key;
  }
}

// `centerline.surface: lumen`: `make centerlines` builds the lumen, not the wall.
TEST(Make, CenterlinesOfTheLumenDoNotBuildTheWall) {
  TempDir work("make-cl-lumen");
  const std::string case_dir = work / "tube", runs = work / "runs";
  write_file(case_dir + "/case.yaml", straight_tube_case_with_wall("goh") + "\ncenterline:\n  surface: lumen\n");
  const auto r = run(make(runs, "CASE=" + case_dir + " centerlines"));
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_TRUE(fs::exists(runs + "/tube/coarse/centerlines.vtp")) << r.output;
  EXPECT_FALSE(fs::exists(runs + "/tube/coarse/exterior.vtp")) << r.output;
  EXPECT_EQ(r.output.find("tunica-wall"), std::string::npos) << r.output;
}
