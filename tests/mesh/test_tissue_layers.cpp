// A layered tissue wall (issue 28 D1; mesh/tissue_layers.hpp) on
// straight-tube: media 2/3 and adventitia 1/3 of the thickness. Physical
// volumes wall_<layer> read back as the one region "wall" with each tet's
// layer; the internal face layer_media_adventitia conforms (each of its
// triangles one face of a media tet and of an adventitia tet, and no other
// face between them); it lies at R + 2t/3; the layers' volumes are the
// analytic annuli's; the case's bad layer lists are refused naming the key.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>

#include "../support/testing.hpp"
#include "core/error.hpp"
#include "fem/tetrahedron.hpp"
#include "io/msh_reader.hpp"
#include "mesh/tissue_layers.hpp"

using namespace tunica;
using namespace tunica::testing;
using Eigen::Vector3d;

namespace {

constexpr double kRadius = 0.3, kDelta = 0.1;  // tunica-case straight-tube
constexpr double kThickness = kDelta * kRadius;
using Face = std::array<int, 3>;

Face sorted(Face f) {
  std::sort(f.begin(), f.end());
  return f;
}

class LayeredTube : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new TempDir("layers");
    auto r = run(bin("tunica-case") + " --kind straight-tube --out " + dir_->str());
    ASSERT_EQ(r.code, 0) << r.output;
    std::string text = file_text(*dir_ / "case.yaml");
    const size_t at = text.find("\nwall:\n");
    ASSERT_NE(at, std::string::npos) << text;
    text.insert(at + 7, "  layers: [{name: media, fraction: 2/3}, {name: adventitia, fraction: 1/3}]\n");
    write_file(*dir_ / "case.yaml", text);
    for (const std::string tool : {"tunica-spline", "tunica-wall"}) {
      r = run(bin(tool) + " --case " + (*dir_ / "case.yaml") + " --out " + (*dir_ / "out"));
      ASSERT_EQ(r.code, 0) << r.output;
    }
    r = run(bin("tunica-mesh") + " --case " + (*dir_ / "case.yaml") + " --lumen " + (*dir_ / "out/lumen.vtp") +
            " --exterior " + (*dir_ / "out/exterior.vtp") + " --out " + (*dir_ / "out"));
    ASSERT_EQ(r.code, 0) << r.output;
    std::cout << r.output.substr(r.output.rfind("[tunica] wrote")) << "\n";
    mesh_ = new data::TetMesh(io::read_msh(*dir_ / "out/mesh.msh"));
  }
  static void TearDownTestSuite() {
    delete mesh_;
    delete dir_;
  }
  static int layer_of(size_t e) { return mesh_->tet_layer[e]; }
  static TempDir* dir_;
  static data::TetMesh* mesh_;
};
TempDir* LayeredTube::dir_ = nullptr;
data::TetMesh* LayeredTube::mesh_ = nullptr;

TEST_F(LayeredTube, TheWallIsOneRegionWhoseTetsKnowTheirLayer) {
  const data::TetMesh& m = *mesh_;
  EXPECT_EQ(m.region_names, (std::vector<std::string>{"fluid", "wall"}));
  EXPECT_EQ(m.layer_names, (std::vector<std::string>{"media", "adventitia"}));
  ASSERT_EQ(m.tet_layer.size(), m.tets.size());
  std::map<int, long> count;
  const int wall = m.region_index("wall");
  for (size_t e = 0; e < m.tets.size(); ++e) {
    EXPECT_EQ(m.tet_layer[e] >= 0, m.tet_region[e] == wall) << e;
    ++count[m.tet_layer[e]];
  }
  EXPECT_GT(count[0], 0);
  EXPECT_GT(count[1], 0);
  // The wall read alone: the same layers, tet for tet.
  const data::TetMesh w = io::read_msh(*dir_ / "out/mesh.msh", {{"wall"}, {}});
  EXPECT_EQ(w.layer_names, m.layer_names);
  EXPECT_EQ(long(w.tets.size()), count[0] + count[1]);
  // mesh-quality.json reports each layer.
  const auto q = nlohmann::json::parse(std::ifstream(*dir_ / "out/mesh-quality.json"));
  EXPECT_EQ(q.at("tissue_layers").at("media").at("tetrahedra").get<long>(), count[0]);
  EXPECT_EQ(q.at("tissue_layers").at("adventitia").at("tetrahedra").get<long>(), count[1]);
  EXPECT_GT(q.at("tissue_layers").at("adventitia").at("min_dihedral_deg").get<double>(), 5.0);
  // vtu cell data for ParaView.
  EXPECT_NE(file_text(*dir_ / "out/mesh.vtu").find("TissueLayer"), std::string::npos);
}

TEST_F(LayeredTube, TheLayerFaceConformsAndIsTheOnlyFaceBetweenTheLayers) {
  const data::TetMesh& m = *mesh_;
  ASSERT_TRUE(m.faces.count("layer_media_adventitia"));
  std::map<Face, std::array<int, 2>> per_layer;  // media, adventitia tets on each face
  for (size_t e = 0; e < m.tets.size(); ++e) {
    if (layer_of(e) < 0) continue;
    const auto& t = m.tets[e];
    for (int k = 0; k < 4; ++k)
      ++per_layer[sorted({t[size_t((k + 1) % 4)], t[size_t((k + 2) % 4)], t[size_t((k + 3) % 4)]})][size_t(layer_of(e))];
  }
  std::set<Face> tagged;
  for (const auto& tri : m.faces.at("layer_media_adventitia")) {
    const auto c = per_layer[sorted(tri)];
    EXPECT_EQ(c[0], 1);
    EXPECT_EQ(c[1], 1);
    tagged.insert(sorted(tri));
  }
  long between = 0;
  for (const auto& [f, c] : per_layer)
    if (c[0] == 1 && c[1] == 1) {
      ++between;
      EXPECT_TRUE(tagged.count(f));
    }
  EXPECT_EQ(between, long(tagged.size()));
  EXPECT_GT(between, 1000);
}

// The tube's axis is z through the origin (tunica-case straight-tube). The
// columns end on the exterior's facets, inside its circle (chords): the
// layer face is at 2/3 of the way from the interface's mean radius to the
// exterior face's, and within 2 % of t of the analytic R + 2t/3.
TEST_F(LayeredTube, TheLayerFaceLiesAtTwoThirdsOfTheThickness) {
  const data::TetMesh& m = *mesh_;
  auto mean_radius = [&](const std::string& face, double* worst_off = nullptr, double want = 0) {
    std::set<int> nodes;
    for (const auto& tri : m.faces.at(face)) nodes.insert(tri.begin(), tri.end());
    double sum = 0;
    for (int n : nodes) {
      const double r = std::hypot(m.nodes[size_t(n)].x(), m.nodes[size_t(n)].y());
      sum += r;
      if (worst_off) *worst_off = std::max(*worst_off, std::abs(r - want));
    }
    return sum / double(nodes.size());
  };
  const double inner = mean_radius("interface"), outer = mean_radius("exterior");
  double worst = 0;
  const double want = kRadius + 2.0 / 3.0 * kThickness;
  const double layer = mean_radius("layer_media_adventitia", &worst, want);
  std::printf("mean radii: interface %.6f, layer %.6f, exterior %.6f cm (analytic %.6f, %.6f, %.6f); worst %.2e\n",
              inner, layer, outer, kRadius, want, kRadius + kThickness, worst);
  EXPECT_NEAR(layer, inner + 2.0 / 3.0 * (outer - inner), 0.005 * kThickness);
  EXPECT_NEAR(layer, want, 0.02 * kThickness);
  EXPECT_LT(worst, 0.05 * kThickness);
}

// Media from R to R + 2t/3, adventitia to R + t: annuli of one length.
TEST_F(LayeredTube, TheLayersVolumesAreTheAnnulis) {
  const data::TetMesh& m = *mesh_;
  double v[2] = {0, 0};
  for (size_t e = 0; e < m.tets.size(); ++e)
    if (layer_of(e) >= 0) {
      const auto& t = m.tets[e];
      v[layer_of(e)] += std::abs(fem::tet_volume(m.nodes[size_t(t[0])], m.nodes[size_t(t[1])], m.nodes[size_t(t[2])],
                                                 m.nodes[size_t(t[3])]));
    }
  const double r1 = kRadius + 2.0 / 3.0 * kThickness, r2 = kRadius + kThickness;
  const double want = (r2 * r2 - r1 * r1) / (r1 * r1 - kRadius * kRadius);
  EXPECT_NEAR(v[1] / v[0], want, 0.01 * want) << v[0] << " " << v[1];
}

TEST(TissueLayers, ColumnLevelsPutALevelOnEveryBoundary) {
  const auto c = mesh::column_levels({{"media", 2.0 / 3.0}, {"adventitia", 1.0 / 3.0}}, 2);
  ASSERT_EQ(c.level.size(), 5u);
  EXPECT_DOUBLE_EQ(c.level[1], 1.0 / 3.0);
  EXPECT_DOUBLE_EQ(c.level[2], 2.0 / 3.0);
  EXPECT_DOUBLE_EQ(c.level[3], 5.0 / 6.0);
  EXPECT_EQ(c.level[4], 1.0);
  EXPECT_EQ(c.layer, (std::vector<int>{0, 0, 1, 1}));
  // One layer: k / n, as the unlayered extrusion.
  const auto one = mesh::column_levels({{"wall", 1.0}}, 3);
  for (int k = 0; k <= 3; ++k) EXPECT_EQ(one.level[size_t(k)], double(k) / 3);
}

TEST(TissueLayers, BadListsAreRefusedNamingTheKey) {
  auto read = [](const std::string& yaml) {
    return mesh::read_tissue_layers(ConfigNode(YAML::Load(yaml), "case.yaml", "wall", "coarse"));
  };
  EXPECT_TRUE(read("{delta: 0.1}").empty());
  EXPECT_EQ(read("{layers: [{name: media, fraction: 0.6}, {name: adventitia, fraction: 0.4}]}").size(), 2u);
  const std::pair<const char*, const char*> bad[] = {
      {"{layers: [{name: media, fraction: 1}]}", "key wall.layers"},
      {"{layers: [{name: media, fraction: 0.6}, {name: adventitia, fraction: 0.3}]}", "key wall.layers"},
      {"{layers: [{name: media, fraction: 0.6}, {name: media, fraction: 0.4}]}", "key wall.layers[1].name"},
      {"{layers: [{name: Media, fraction: 0.6}, {name: a, fraction: 0.4}]}", "key wall.layers[0].name"},
      {"{layers: [{name: m, fraction: 0}, {name: a, fraction: 1}]}", "key wall.layers[0].fraction"},
      {"{layers: [{name: m, fraction: 0.5, angle: 3}, {name: a, fraction: 0.5}]}", "key wall.layers[0].angle"},
  };
  for (const auto& [yaml, key] : bad) {
    try {
      read(yaml);
      ADD_FAILURE() << "accepted " << yaml;
    } catch (const InputError& e) {
      EXPECT_EQ(e.record(), key) << e.what();
    }
  }
}

}  // namespace
