// tunica-mesh on straight-tube (issue 4, first part): positive volumes,
// analytic volumes, interface conformity read back from mesh.msh, the
// boundary-layer count and ratio along the inward normal, the prism split
// rule, the rigid-wall mode, and refusals of bad input.
#include <gtest/gtest.h>

#include <gmsh.h>

#include <Eigen/Geometry>
#include <cmath>
#include <filesystem>
#include <map>
#include <set>

#include "../support/testing.hpp"
#include "fem/tetrahedron.hpp"
#include "io/vtk_io.hpp"
#include "mesh/fsi_mesher.hpp"

#include <fstream>
#include <nlohmann/json.hpp>

using namespace tunica;
using namespace tunica::testing;
namespace fs = std::filesystem;
using Eigen::Vector3d;

namespace {

constexpr double kRadius = 0.3, kLength = 3.0, kDelta = 0.1;  // tunica-case straight-tube defaults
constexpr double kSize = 0.06, kThickness = 0.045, kRatio = 0.75;
constexpr int kLayers = 3;

// A mesh read back from mesh.msh through its physical groups.
struct Msh {
  std::map<size_t, Vector3d> nodes;
  std::map<std::string, std::vector<std::array<size_t, 4>>> volumes;
  std::map<std::string, std::vector<std::array<size_t, 3>>> surfaces;
};

Msh read_msh(const std::string& file) {
  Msh m;
  gmsh::initialize(0, nullptr, false);
  gmsh::option::setNumber("General.Terminal", 0);
  gmsh::open(file);
  std::vector<size_t> tags;
  std::vector<double> xyz, par;
  gmsh::model::mesh::getNodes(tags, xyz, par, -1, -1, false, false);
  for (size_t i = 0; i < tags.size(); ++i) m.nodes[tags[i]] = Vector3d(xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2]);
  gmsh::vectorpair groups;
  gmsh::model::getPhysicalGroups(groups);
  for (auto [dim, tag] : groups) {
    std::string name;
    gmsh::model::getPhysicalName(dim, tag, name);
    std::vector<int> entities;
    gmsh::model::getEntitiesForPhysicalGroup(dim, tag, entities);
    for (int e : entities) {
      std::vector<size_t> et, en;
      gmsh::model::mesh::getElementsByType(dim == 3 ? 4 : 2, et, en, e);
      if (dim == 3)
        for (size_t i = 0; i + 3 < en.size(); i += 4) m.volumes[name].push_back({en[i], en[i + 1], en[i + 2], en[i + 3]});
      else
        for (size_t i = 0; i + 2 < en.size(); i += 3) m.surfaces[name].push_back({en[i], en[i + 1], en[i + 2]});
    }
  }
  gmsh::finalize();
  return m;
}

double volume(const Msh& m, const std::array<size_t, 4>& t) {
  return fem::tet_volume(m.nodes.at(t[0]), m.nodes.at(t[1]), m.nodes.at(t[2]), m.nodes.at(t[3]));
}

class StraightTube : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new TempDir("mesh");
    auto r = run(bin("tunica-case") + " --kind straight-tube --out " + dir_->str());
    ASSERT_EQ(r.code, 0) << r.output;
    for (const std::string tool : {"tunica-spline", "tunica-wall"}) {
      r = run(bin(tool) + " --case " + (*dir_ / "case.yaml") + " --out " + (*dir_ / "out"));
      ASSERT_EQ(r.code, 0) << r.output;
    }
    r = run(bin("tunica-mesh") + " --lumen " + (*dir_ / "out/lumen.vtp") + " --exterior " +
            (*dir_ / "out/exterior.vtp") + " --out " + (*dir_ / "out") + " --size " + std::to_string(kSize) +
            " --layers " + std::to_string(kLayers) + " --ratio " + std::to_string(kRatio) + " --bl-thickness " +
            std::to_string(kThickness));
    std::cout << r.output;
    ASSERT_EQ(r.code, 0) << r.output;
    msh_ = new Msh(read_msh(*dir_ / "out/mesh.msh"));
  }
  static void TearDownTestSuite() {
    delete msh_;
    delete dir_;
  }
  static TempDir* dir_;
  static Msh* msh_;
};
TempDir* StraightTube::dir_ = nullptr;
Msh* StraightTube::msh_ = nullptr;

}  // namespace

TEST_F(StraightTube, HasTheGroupsOfDesignSection1) {
  for (const std::string g : {"fluid", "wall"}) EXPECT_FALSE(msh_->volumes[g].empty()) << g;
  for (const std::string g : {"inlet", "outlet_tube", "interface", "exterior", "wall_inlet", "wall_outlet_tube"})
    EXPECT_FALSE(msh_->surfaces[g].empty()) << g;
}

TEST_F(StraightTube, EveryTetrahedronHasPositiveVolume) {
  long bad = 0;
  double smallest = INFINITY;
  for (const auto& [name, tets] : msh_->volumes)
    for (const auto& t : tets) {
      const double v = volume(*msh_, t);
      smallest = std::min(smallest, v);
      bad += v <= 0;
    }
  std::cout << "smallest tet volume " << smallest << " cm^3\n";
  EXPECT_EQ(bad, 0);
  // The .vtu holds the same tetrahedra, positive too, with Region 1/2.
  const auto grid = io::read_vtu(*dir_ / "out/mesh.vtu");
  ASSERT_EQ(grid.tetrahedra.size(), msh_->volumes["fluid"].size() + msh_->volumes["wall"].size());
  const auto& region = grid.cell_data.at("Region").values;
  long fluid = 0;
  for (size_t e = 0; e < grid.tetrahedra.size(); ++e) {
    const auto& t = grid.tetrahedra[e];
    EXPECT_GT(fem::tet_volume(grid.points[size_t(t[0])], grid.points[size_t(t[1])], grid.points[size_t(t[2])],
                               grid.points[size_t(t[3])]), 0);
    fluid += region[e] == 1;
  }
  EXPECT_EQ(size_t(fluid), msh_->volumes["fluid"].size());
}

TEST_F(StraightTube, VolumesMatchTheAnalyticTube) {
  double fluid = 0, wall = 0;
  for (const auto& t : msh_->volumes["fluid"]) fluid += volume(*msh_, t);
  for (const auto& t : msh_->volumes["wall"]) wall += volume(*msh_, t);
  const double fluid_exact = M_PI * kRadius * kRadius * kLength;
  const double wall_exact = M_PI * ((1 + kDelta) * (1 + kDelta) - 1) * kRadius * kRadius * kLength;
  std::cout << "fluid volume " << fluid << " (exact " << fluid_exact << ", " << 100 * (fluid / fluid_exact - 1)
            << " %), wall volume " << wall << " (exact " << wall_exact << ", " << 100 * (wall / wall_exact - 1)
            << " %)\n";
  EXPECT_NEAR(fluid / fluid_exact, 1.0, 0.02);
  EXPECT_NEAR(wall / wall_exact, 1.0, 0.02);
}

TEST_F(StraightTube, InterfaceTrianglesAreSharedByOneFluidAndOneWallTet) {
  std::map<std::array<size_t, 3>, std::array<int, 2>> count;
  auto key = [](std::array<size_t, 3> f) {
    std::sort(f.begin(), f.end());
    return f;
  };
  int r = 0;
  for (const std::string g : {"fluid", "wall"}) {
    for (const auto& t : msh_->volumes[g])
      for (int skip = 0; skip < 4; ++skip) {
        std::array<size_t, 3> f;
        int k = 0;
        for (int i = 0; i < 4; ++i)
          if (i != skip) f[size_t(k++)] = t[size_t(i)];
        ++count[key(f)][size_t(r)];
      }
    ++r;
  }
  const auto& interface = msh_->surfaces["interface"];
  ASSERT_FALSE(interface.empty());
  long bad = 0;
  for (const auto& f : interface) {
    const auto it = count.find(key(f));
    bad += it == count.end() || it->second[0] != 1 || it->second[1] != 1;
  }
  std::cout << interface.size() << " interface triangles, " << bad << " not shared by one fluid and one wall tet\n";
  EXPECT_EQ(bad, 0);
  // Every fluid-wall contact triangle is tagged interface.
  long contacts = 0;
  for (const auto& [f, c] : count) contacts += c[0] == 1 && c[1] == 1;
  EXPECT_EQ(size_t(contacts), interface.size());
}

TEST_F(StraightTube, BoundaryLayersAlongTheInwardNormal) {
  std::map<size_t, std::set<size_t>> neighbours;
  for (const auto& t : msh_->volumes["fluid"])
    for (size_t a : t)
      for (size_t b : t)
        if (a != b) neighbours[a].insert(b);
  std::set<size_t> interface_nodes;
  for (const auto& f : msh_->surfaces["interface"]) interface_nodes.insert(f.begin(), f.end());
  const auto h = mesh::layer_heights(kLayers, kRatio, kThickness);
  int sampled = 0;
  for (size_t n : interface_nodes) {
    const Vector3d p0 = msh_->nodes.at(n);
    if (p0.z() < 0.5 * kLength - 0.5 || p0.z() > 0.5 * kLength + 0.5 || sampled >= 12) continue;
    if (n % 7 != 0) continue;  // a spread-out sample
    ++sampled;
    const Vector3d inward = -Vector3d(p0.x(), p0.y(), 0).normalized();
    size_t cur = n;
    for (int k = 0; k < kLayers; ++k) {
      double best = -1;
      size_t next = cur;
      for (size_t q : neighbours[cur]) {
        const double c = (msh_->nodes.at(q) - msh_->nodes.at(cur)).normalized().dot(inward);
        if (c > best) best = c, next = q;
      }
      const double step = (msh_->nodes.at(next) - msh_->nodes.at(cur)).norm();
      EXPECT_GT(best, 0.95) << "node " << n << " layer " << k + 1;
      EXPECT_NEAR(step / h[size_t(k)], 1.0, 0.10) << "node " << n << " layer " << k + 1 << ": " << step;
      if (sampled == 1) std::cout << "layer " << k + 1 << ": " << step << " cm (requested " << h[size_t(k)] << ")\n";
      cur = next;
    }
  }
  EXPECT_GE(sampled, 5);
}

TEST(PrismSplit, NeighboursCutTheirSharedQuadAlikeAndFillThePrism) {
  // Two prisms sharing the quad (1, 2, 5, 4) in either orientation.
  const std::array<long, 6> p = {0, 1, 2, 3, 4, 5}, q = {2, 1, 6, 5, 4, 7};
  auto quad_diagonal = [](const std::array<std::array<long, 4>, 3>& tets) {
    std::set<std::pair<long, long>> edges;
    for (const auto& t : tets)
      for (long a : t)
        for (long b : t)
          if (a < b) edges.insert({a, b});
    return std::make_pair(edges.count({1, 5}) > 0, edges.count({2, 4}) > 0);
  };
  const auto dp = quad_diagonal(mesh::split_prism(p)), dq = quad_diagonal(mesh::split_prism(q));
  EXPECT_EQ(dp, dq);
  EXPECT_NE(dp.first, dp.second);
  // The three tets of a unit right prism fill it: |volumes| sum to 1/2.
  const std::vector<Vector3d> x = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {0, 1, 1}};
  for (const auto& perm : std::vector<std::array<long, 6>>{{0, 1, 2, 3, 4, 5}, {4, 5, 3, 1, 2, 0}, {5, 3, 4, 2, 0, 1}}) {
    double sum = 0;
    for (const auto& t : mesh::split_prism(perm))
      sum += std::abs(fem::tet_volume(x[size_t(t[0])], x[size_t(t[1])], x[size_t(t[2])], x[size_t(t[3])]));
    EXPECT_NEAR(sum, 0.5, 1e-12);
  }
}

TEST(LayerHeights, DecreaseTowardTheWallByTheRatio) {
  const auto h = mesh::layer_heights(3, 0.75, 1.0);
  EXPECT_NEAR(h[0] + h[1] + h[2], 1.0, 1e-14);
  EXPECT_NEAR(h[0] / h[1], 0.75, 1e-14);
  EXPECT_NEAR(h[1] / h[2], 0.75, 1e-14);
}

TEST_F(StraightTube, RigidWallMeshesTheLumenOnly) {
  const std::string out = *dir_ / "rigid";
  const auto r = run(bin("tunica-mesh") + " --lumen " + (*dir_ / "out/lumen.vtp") + " --lumen-only --out " + out +
                     " --size " + std::to_string(kSize));
  ASSERT_EQ(r.code, 0) << r.output;
  auto m = read_msh(out + "/mesh.msh");
  EXPECT_TRUE(m.volumes["wall"].empty());
  for (const std::string g : {"wall_inlet", "wall_outlet_tube", "exterior"}) EXPECT_TRUE(m.surfaces[g].empty()) << g;
  for (const std::string g : {"inlet", "outlet_tube", "interface"}) EXPECT_FALSE(m.surfaces[g].empty()) << g;
  double fluid = 0;
  for (const auto& t : m.volumes["fluid"]) {
    const double v = volume(m, t);
    EXPECT_GT(v, 0);
    fluid += v;
  }
  EXPECT_NEAR(fluid / (M_PI * kRadius * kRadius * kLength), 1.0, 0.02);
}

TEST_F(StraightTube, RefusesBadInputWithoutOutput) {
  // An open lumen: drop one triangle.
  const std::string bad = *dir_ / "bad";
  fs::create_directories(bad);
  auto lumen = io::read_vtp(*dir_ / "out/lumen.vtp");
  lumen.triangles.pop_back();
  lumen.cell_data["ModelFaceID"].values.pop_back();
  io::write_vtp(bad + "/lumen.vtp", lumen);
  fs::copy_file(*dir_ / "out/lumen.faces.json", bad + "/lumen.faces.json");
  auto r = run(bin("tunica-mesh") + " --lumen " + bad + "/lumen.vtp --lumen-only --out " + bad);
  EXPECT_EQ(r.code, 1) << r.output;
  EXPECT_NE(r.output.find("not closed"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(bad + "/mesh.msh"));
  // A boundary layer thicker than half the radius.
  const std::string thick = *dir_ / "thick";
  r = run(bin("tunica-mesh") + " --lumen " + (*dir_ / "out/lumen.vtp") + " --exterior " + (*dir_ / "out/exterior.vtp") +
          " --out " + thick + " --bl-thickness 0.2");
  EXPECT_EQ(r.code, 1) << r.output;
  // The place and its cap (on a straight tube of one radius, any of the two).
  EXPECT_NE(r.output.find("nearest cap "), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("thicker than half the local radius"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(thick + "/mesh.msh"));
  // A wall mesher that is not one: the key and the choices named.
  r = run(bin("tunica-mesh") + " --lumen " + (*dir_ / "out/lumen.vtp") + " --exterior " + (*dir_ / "out/exterior.vtp") +
          " --out " + thick + " --wall-mesh columns");
  EXPECT_EQ(r.code, 1) << r.output;
  EXPECT_NE(r.output.find("'columns': layers (columns, the Delaunay wall where they fail) or delaunay"),
            std::string::npos)
      << r.output;
  EXPECT_FALSE(fs::exists(thick + "/mesh.msh"));
}

TEST_F(StraightTube, LogsEveryStepWithItsTimeAndPeakMemory) {
  const auto log = nlohmann::json::parse(std::ifstream(*dir_ / "out/mesh-log.json"));
  std::vector<std::string> names;
  for (const auto& s : log["steps"]) {
    names.push_back(s["step"]);
    EXPECT_GE(s["seconds"].get<double>(), 0);
    EXPECT_GT(s["peak_memory_mb"].get<double>(), 1);
  }
  for (const std::string step : {"read the surfaces", "checks of the input surfaces", "surface classification (gmsh)",
                                 "boundary layer, core and volume meshes (gmsh)", "wall columns", "write the mesh"})
    EXPECT_NE(std::find(names.begin(), names.end(), step), names.end()) << step;
  EXPECT_GE(log["peak_memory_mb"].get<double>(), log["steps"][0]["peak_memory_mb"].get<double>());
}

TEST_F(StraightTube, StopsWithExit2PastTheMemoryBound) {
  const std::string out = *dir_ / "bounded";
  const auto r = run(bin("tunica-mesh") + " --lumen " + (*dir_ / "out/lumen.vtp") + " --exterior " +
                     (*dir_ / "out/exterior.vtp") + " --out " + out + " --max-memory '40 MB'");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("past the bound of 40 MB"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(out + "/mesh.msh"));
  const auto bad = run(bin("tunica-mesh") + " --lumen " + (*dir_ / "out/lumen.vtp") + " --lumen-only --out " + out +
                       " --max-memory '40 TB'");
  EXPECT_EQ(bad.code, 1) << bad.output;
  EXPECT_NE(bad.output.find("--max-memory"), std::string::npos) << bad.output;
}

namespace {
// Runs tunica-mesh on (lumen, exterior) written into `dir`; returns the result.
RunResult mesh_bad(const std::string& dir, const data::PolyData& lumen, const nlohmann::json& lumen_faces,
                   const data::PolyData& exterior, const nlohmann::json& exterior_faces) {
  fs::create_directories(dir);
  io::write_vtp(dir + "/lumen.vtp", lumen);
  io::write_vtp(dir + "/exterior.vtp", exterior);
  std::ofstream(dir + "/lumen.faces.json") << lumen_faces.dump();
  std::ofstream(dir + "/exterior.faces.json") << exterior_faces.dump();
  return run(bin("tunica-mesh") + " --lumen " + dir + "/lumen.vtp --exterior " + dir + "/exterior.vtp --out " + dir +
             "/out");
}
nlohmann::json read_json(const std::string& file) { return nlohmann::json::parse(std::ifstream(file)); }
}  // namespace

// Each bad input of issue 4: exit 1, the message names the face or region, no output.
TEST_F(StraightTube, RefusesEachBadSurfaceNamingIt) {
  const auto lumen = io::read_vtp(*dir_ / "out/lumen.vtp");
  const auto exterior = io::read_vtp(*dir_ / "out/exterior.vtp");
  const auto lumen_faces = read_json(*dir_ / "out/lumen.faces.json");
  const auto exterior_faces = read_json(*dir_ / "out/exterior.faces.json");
  auto expect_refused = [&](const std::string& name, const RunResult& r, const std::string& words) {
    EXPECT_EQ(r.code, 1) << name << ":\n" << r.output;
    EXPECT_NE(r.output.find(words), std::string::npos) << name << ": message lacks '" << words << "':\n" << r.output;
    EXPECT_FALSE(fs::exists(*dir_ / ("bad-" + name + "/out/mesh.msh"))) << name;
  };
  {  // Self-intersecting: one wall vertex pushed through the opposite side of the tube.
    auto s = lumen;
    size_t v = 0;
    while (std::abs(s.points[v].z() - 1.5) > 0.2) ++v;
    s.points[v].x() *= -1.5, s.points[v].y() *= -1.5;
    expect_refused("self", mesh_bad(*dir_ / "bad-self", s, lumen_faces, exterior, exterior_faces), "self-intersecting");
  }
  {  // An exterior that does not enclose the lumen: shrunk toward the axis.
    auto s = exterior;
    for (auto& p : s.points) p.x() *= 0.8, p.y() *= 0.8;
    expect_refused("enclose", mesh_bad(*dir_ / "bad-enclose", lumen, lumen_faces, s, exterior_faces),
                   "does not enclose the lumen");
  }
  {  // A cap missing from the exterior's faces.
    auto f = exterior_faces;
    auto& faces = f["faces"];
    for (size_t i = 0; i < faces.size(); ++i)
      if (faces[i]["name"] == "outlet_tube") faces[i]["name"] = "outlet_other";
    expect_refused("missing", mesh_bad(*dir_ / "bad-missing", lumen, lumen_faces, exterior, f), "outlet_tube");
  }
  {  // A ModelFaceID with no name in faces.json.
    auto f = lumen_faces;
    auto& faces = f["faces"];
    for (size_t i = 0; i < faces.size(); ++i)
      if (faces[i]["name"] == "inlet") faces.erase(i);
    expect_refused("unnamed", mesh_bad(*dir_ / "bad-unnamed", lumen, f, exterior, exterior_faces), "ModelFaceID");
  }
}

// Acceptance: fluid pi r^2 L and wall pi ((1+delta)^2 - 1) r^2 L within 1 % at
// level medium, through the case pipeline (cases/straight-tube/case.yaml).
TEST(StraightTubeMedium, VolumesWithinOnePercent) {
  TempDir runs("mesh-medium");
  auto r = run("make --no-print-directory -C " TUNICA_SOURCE_DIR " -f Makefile.cases NO_BUILD=1 BUILD=" +
               fs::path(TUNICA_BIN_DIR).parent_path().string() + " RUNS=" + runs.str() + " CASE=straight-tube LEVEL=medium mesh");
  ASSERT_EQ(r.code, 0) << r.output;
  const auto q = read_json(runs / "straight-tube/medium/mesh-quality.json");
  const double r0 = 0.3, L = 3, delta = 0.1;
  const double fluid = q["regions"]["fluid"]["volume"], wall = q["regions"]["wall"]["volume"];
  const double fluid_exact = M_PI * r0 * r0 * L, wall_exact = M_PI * ((1 + delta) * (1 + delta) - 1) * r0 * r0 * L;
  std::cout << "medium: fluid " << fluid << " (" << 100 * (fluid / fluid_exact - 1) << " %), wall " << wall << " ("
            << 100 * (wall / wall_exact - 1) << " %), min dihedral fluid "
            << q["regions"]["fluid"]["min_dihedral_deg"] << ", wall " << q["regions"]["wall"]["min_dihedral_deg"] << "\n";
  EXPECT_NEAR(fluid / fluid_exact, 1.0, 0.01);
  EXPECT_NEAR(wall / wall_exact, 1.0, 0.01);
  EXPECT_GE(q["regions"]["fluid"]["min_dihedral_deg"].get<double>(), 5.0);
  EXPECT_GE(q["regions"]["wall"]["min_dihedral_deg"].get<double>(), 5.0);
}
