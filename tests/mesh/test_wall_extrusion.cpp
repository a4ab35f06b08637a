// The extruded wall (common/mesh/wall_extrusion.hpp) on hand-built planar
// surfaces with known answers: a flat interface under a flat or tilted
// exterior (every column ends on the exterior, n equal steps, 3n tets per
// triangle filling the slab's volume exactly, planar side faces), and a
// second lumen sheet between them (a wall bridge: refused, or with `bridges`
// left to a Delaunay fill). Then the
// straight tube through build_fsi_mesh with wall_elements 3: the count
// across at every sampled node, the analytic wall volume.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <set>

#include <gmsh.h>

#include "mesh/bridge_fill.hpp"
#include "fem/tetrahedron.hpp"
#include "mesh/quality.hpp"
#include "mesh/wall_extrusion.hpp"
#include "tube_mesh.hpp"

using namespace tunica;
using namespace tunica::testing;
using Eigen::Vector3d;

namespace {

// A grid of n x n squares on [0, L]^2 at height z(x, y), each cut along a
// diagonal, triangles turned so their normals point to +z (or -z when `down`).
data::PolyData grid(int n, double L, const std::function<double(double, double)>& z, bool down = false, double margin = 0) {
  data::PolyData s;
  const double h = (L + 2 * margin) / n;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) {
      const double x = -margin + i * h, y = -margin + j * h;
      s.points.push_back(Vector3d(x, y, z(x, y)));
    }
  auto id = [&](int i, int j) { return j * (n + 1) + i; };
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      std::array<int, 3> a = {id(i, j), id(i + 1, j), id(i + 1, j + 1)}, b = {id(i, j), id(i + 1, j + 1), id(i, j + 1)};
      if (down) std::swap(a[1], a[2]), std::swap(b[1], b[2]);
      s.triangles.push_back(a), s.triangles.push_back(b);
    }
  return s;
}

// The four side planes of the unit square as caps.
std::vector<mesh::SurfaceFace> square_caps(double L) {
  std::vector<mesh::SurfaceFace> caps;
  const std::vector<std::pair<Vector3d, Vector3d>> planes = {{{0, L / 2, 0}, {-1, 0, 0}}, {{L, L / 2, 0}, {1, 0, 0}},
                                                              {{L / 2, 0, 0}, {0, -1, 0}}, {{L / 2, L, 0}, {0, 1, 0}}};
  for (const auto& [c, n] : planes) {
    mesh::SurfaceFace f;
    f.cap = true, f.center = c, f.normal = n, f.radius = L / 2, f.name = "side";
    caps.push_back(f);
  }
  return caps;
}

mesh::WallExtrusionInput slab_input(const data::PolyData& interface, const data::PolyData* exterior,
                                    const data::PolyData* lumen, int layers) {
  mesh::WallExtrusionInput in;
  for (size_t v = 0; v < interface.points.size(); ++v) in.node_tags.push_back(long(v) + 1), in.node_xyz.push_back(interface.points[v]);
  for (const auto& t : interface.triangles) in.triangles.push_back({long(t[0]) + 1, long(t[1]) + 1, long(t[2]) + 1});
  in.exterior = exterior;
  in.lumen = lumen;
  in.caps = square_caps(1.0);
  in.layers = layers;
  in.first_tag = long(interface.points.size()) + 1;
  return in;
}

}  // namespace

TEST(WallExtrusion, FlatSlabUnderATiltedExterior) {
  const int n = 6, layers = 3;
  const auto lumen = grid(n, 1.0, [](double, double) { return 0.0; });
  auto top = [](double x, double y) { return 0.3 + 0.1 * x + 0.05 * y; };
  // The exterior overhangs the interface a little so that every normal ray meets it.
  const auto exterior = grid(10, 1.0, top, true, 0.0);
  const auto r = mesh::extrude_wall(slab_input(lumen, &exterior, &lumen, layers));
  ASSERT_TRUE(r.failure.empty()) << r.failure;
  EXPECT_EQ(r.tets.size(), lumen.triangles.size() * 3 * layers);
  EXPECT_EQ(r.new_tags.size(), lumen.points.size() * layers);
  std::map<long, Vector3d> x;
  for (size_t v = 0; v < lumen.points.size(); ++v) x[long(v) + 1] = lumen.points[v];
  for (size_t i = 0; i < r.new_tags.size(); ++i) x[r.new_tags[i]] = r.new_xyz[i];
  // Columns go straight up (the normal, in the side planes at the rim) in
  // equal steps, and end on the exterior.
  for (size_t v = 0; v < lumen.points.size(); ++v) {
    const Vector3d& p = lumen.points[v];
    for (int k = 1; k <= layers; ++k) {
      const Vector3d& q = x.at(long(lumen.points.size()) + 1 + long(v) * layers + (k - 1));
      EXPECT_NEAR((q - (p + Vector3d(0, 0, top(p.x(), p.y()) * k / layers))).norm(), 0, 1e-12) << v << " " << k;
    }
  }
  // Positive tets filling the slab: volume = integral of the top height.
  double volume = 0;
  for (const auto& t : r.tets) {
    const double v = fem::tet_volume(x[t[0]], x[t[1]], x[t[2]], x[t[3]]);
    EXPECT_GT(v, 0);
    volume += v;
  }
  EXPECT_NEAR(volume, 0.3 + 0.05 + 0.025, 1e-12);  // exterior planar over each cell
  EXPECT_GT(r.min_dihedral_deg, 10);
  EXPECT_EQ(r.smoothed_columns, 0);
  // Top triangles and side faces: 2 per rim edge and layer, all in the side planes.
  EXPECT_EQ(r.exterior.size(), lumen.triangles.size());
  ASSERT_EQ(r.cap_faces.size(), 4u);
  for (size_t c = 0; c < 4; ++c) {
    EXPECT_EQ(r.cap_faces[c].size(), size_t(2 * n * layers)) << c;
    const auto cap = square_caps(1.0)[c];
    for (const auto& t : r.cap_faces[c])
      for (long v : t) EXPECT_NEAR((x[v] - cap.center).dot(cap.normal), 0, 1e-12);
  }
  // Through the quality walk: every interface node sees `layers` elements.
  mesh::FsiMesh m;
  std::map<long, int> index;
  for (const auto& [tag, p] : x) index[tag] = int(m.nodes.size()), m.nodes.push_back(p);
  for (const auto& t : r.tets) m.tets.push_back({index[t[0]], index[t[1]], index[t[2]], index[t[3]]}), m.region.push_back(2);
  m.face_names = {"interface", "exterior"};
  for (const auto& t : lumen.triangles)
    m.faces.push_back({index[t[0] + 1], index[t[1] + 1], index[t[2] + 1]}), m.face_tag.push_back(1);
  for (const auto& t : r.exterior) m.faces.push_back({index[t[0]], index[t[1]], index[t[2]]}), m.face_tag.push_back(2);
  const auto across = mesh::wall_elements_across(m);
  EXPECT_EQ(across.samples, long(lumen.points.size()));
  EXPECT_EQ(across.min, layers);
  EXPECT_EQ(across.max, layers);
}

TEST(WallExtrusion, RefusesAWallBridgeBetweenTwoLumens) {
  // A second lumen sheet at z = 0.2 (facing down) under the exterior at z = 0.5:
  // the columns from the first would have to cross it.
  const auto interface = grid(4, 1.0, [](double, double) { return 0.0; });
  auto lumen = interface;
  const auto other = grid(4, 1.0, [](double, double) { return 0.2; }, true, 0.5);
  for (const auto& t : other.triangles)
    lumen.triangles.push_back({t[0] + int(interface.points.size()), t[1] + int(interface.points.size()),
                               t[2] + int(interface.points.size())});
  lumen.points.insert(lumen.points.end(), other.points.begin(), other.points.end());
  const auto exterior = grid(4, 1.0, [](double, double) { return 0.5; }, true, 0.5);
  const auto r = mesh::extrude_wall(slab_input(interface, &exterior, &lumen, 2));
  EXPECT_NE(r.failure.find("wall bridge"), std::string::npos) << r.failure;
  EXPECT_TRUE(r.tets.empty());
}

// The same sheet over the middle only, with `bridges`: the columns under it
// are left out (with two rings), the region they leave is closed on the
// planar exterior and filled by Delaunay (bridge_fill.hpp). Columns and fill
// together: the slab's volume exactly, every face inside shared by two tets
// and every boundary face on the interface, the exterior or the side planes.
TEST(WallExtrusion, LeavesAWallBridgeToADelaunayFill) {
  const int n = 16, layers = 2;
  const double H = 0.3;
  const auto interface = grid(n, 1.0, [](double, double) { return 0.0; });
  data::PolyData lumen = interface;
  data::PolyData sheet = grid(2, 0.2, [](double, double) { return 0.15; }, true);
  for (auto& p : sheet.points) p += Vector3d(0.4, 0.4, 0);
  const int offset = int(lumen.points.size());
  for (const auto& t : sheet.triangles) lumen.triangles.push_back({t[0] + offset, t[1] + offset, t[2] + offset});
  lumen.points.insert(lumen.points.end(), sheet.points.begin(), sheet.points.end());
  const auto exterior = grid(8, 1.0, [&](double, double) { return H; }, true);
  auto in = slab_input(interface, &exterior, &lumen, layers);
  in.bridges = true;
  const auto r = mesh::extrude_wall(in);
  ASSERT_TRUE(r.failure.empty()) << r.failure;
  EXPECT_GT(r.bridge_nodes, 0);
  ASSERT_FALSE(r.bridge_shell.empty());
  // Nodes under the sheet have no column; the rest n steps of H / n.
  std::map<size_t, Vector3d> x;
  for (size_t v = 0; v < interface.points.size(); ++v) x[v + 1] = interface.points[v];
  for (size_t i = 0; i < r.new_tags.size(); ++i) x[size_t(r.new_tags[i])] = r.new_xyz[i];
  EXPECT_LT(r.new_tags.size(), interface.points.size() * layers);
  EXPECT_EQ(r.tets.size() % 3, 0u);

  gmsh::initialize(0, nullptr, false);
  gmsh::option::setNumber("General.Terminal", 0);
  gmsh::model::add("test");
  mesh::BridgeFillInput fill;
  fill.shell = r.bridge_shell;
  fill.tops = r.exterior;
  fill.position = &x;
  fill.exterior = &exterior;
  fill.size = [](const Vector3d&) { return 0.08; };
  fill.first_tag = long(x.rbegin()->first) + 1;
  const auto f = mesh::fill_bridge(fill);
  std::string current;
  gmsh::model::getCurrent(current);
  gmsh::finalize();
  ASSERT_TRUE(f.failure.empty()) << f.failure;
  EXPECT_EQ(current, "test");  // the caller's model is current again
  EXPECT_EQ(f.rims, 1);
  for (size_t i = 0; i < f.new_tags.size(); ++i) x[size_t(f.new_tags[i])] = f.new_xyz[i];
  for (const auto& t : f.exterior)
    for (long v : t) EXPECT_NEAR(x.at(size_t(v)).z(), H, 1e-12);

  std::vector<std::array<long, 4>> tets = r.tets;
  tets.insert(tets.end(), f.tets.begin(), f.tets.end());
  double volume = 0, worst = 180;
  std::map<std::array<long, 3>, int> faces;
  for (const auto& t : tets) {
    const auto& a = x.at(size_t(t[0])), &b = x.at(size_t(t[1])), &c = x.at(size_t(t[2])), &d = x.at(size_t(t[3]));
    const double v = std::abs(fem::tet_volume(a, b, c, d));
    EXPECT_GT(v, 1e-9);
    volume += v;
    worst = std::min(worst, mesh::min_dihedral_deg(a, b, c, d));
    for (int k = 0; k < 4; ++k) {
      std::array<long, 3> face = {t[size_t((k + 1) % 4)], t[size_t((k + 2) % 4)], t[size_t((k + 3) % 4)]};
      std::sort(face.begin(), face.end());
      ++faces[face];
    }
  }
  EXPECT_NEAR(volume, H, 1e-12);
  std::cout << r.tets.size() << " column tets, " << f.tets.size() << " fill tets, smallest dihedral " << worst << " deg\n";
  EXPECT_GT(worst, 5);
  for (const auto& [face, count] : faces) {
    ASSERT_LE(count, 2);
    if (count == 2) continue;
    // A boundary face lies on z = 0, z = H or a side plane x, y in {0, 1}.
    bool on = false;
    for (int axis = 0; axis < 3 && !on; ++axis)
      for (double level : axis == 2 ? std::vector<double>{0, H} : std::vector<double>{0, 1}) {
        bool all = true;
        for (long v : face) all = all && std::abs(x.at(size_t(v))[axis] - level) < 1e-12;
        on = on || all;
      }
    EXPECT_TRUE(on) << "an open face inside the slab";
  }
}

// The straight tube's FSI mesh with `wall_elements` asked and `wall_mesh`.
mesh::FsiMesh straight_tube_mesh(int wall_elements, const std::string& wall_mesh) {
  const auto& tube = straight_tube();
  EXPECT_TRUE(tube.error.empty()) << tube.error;
  const std::string lumen = *tube.dir / "out/lumen.vtp", exterior = *tube.dir / "out/exterior.vtp";
  mesh::MeshOptions o;
  o.size = kTubeSize;
  o.bl_thickness = kTubeThickness;
  o.wall_elements = wall_elements;
  o.wall_mesh = wall_mesh;
  return mesh::build_fsi_mesh(io::read_vtp(lumen), mesh::read_faces(*tube.dir / "out/lumen.faces.json"), lumen,
                              io::read_vtp(exterior), mesh::read_faces(*tube.dir / "out/exterior.faces.json"), exterior,
                              o);
}

struct WallSum {
  double volume = 0, worst_deg = 180;
  long tets = 0, from_prisms = 0;
};

// The wall's volume, smallest dihedral angle, tets and tets of split prisms.
WallSum wall_sum(const mesh::FsiMesh& m) {
  WallSum w;
  const auto& N = m.nodes;
  for (size_t e = 0; e < m.tets.size(); ++e) {
    if (m.region[e] != 2) continue;
    const auto& t = m.tets[e];
    w.volume += fem::tet_volume(N[size_t(t[0])], N[size_t(t[1])], N[size_t(t[2])], N[size_t(t[3])]);
    w.worst_deg =
        std::min(w.worst_deg, mesh::min_dihedral_deg(N[size_t(t[0])], N[size_t(t[1])], N[size_t(t[2])], N[size_t(t[3])]));
    ++w.tets, w.from_prisms += m.from_prism[e];
  }
  return w;
}

// mesh.wall_mesh: delaunay skips the columns: the Delaunay wall, bisected to
// the count asked (docs/mesh.md step 8), no prism in it, the same wall
// volume. (A second mesh in the same process differs from the first: see
// docs/reliability.md, "Deterministic outputs"; MakeCase/abdominal_aorta
// compares two processes' bytes.)
TEST(WallExtrusion, StraightTubeDelaunayWallAtOnce) {
  const auto m = straight_tube_mesh(2, "delaunay");
  EXPECT_EQ(m.wall_mesh, "delaunay");
  EXPECT_FALSE(m.forecast.extruded_wall);
  EXPECT_GE(mesh::wall_elements_across(m).min, 2);
  const WallSum w = wall_sum(m);
  EXPECT_EQ(w.from_prisms, 0);
  const double exact = M_PI * ((1 + kTubeDelta) * (1 + kTubeDelta) - 1) * kTubeRadius * kTubeRadius * kTubeLength;
  EXPECT_NEAR(w.volume / exact, 1.0, 0.01);
}

// Issue 4, wall resolution: at least the requested count across the wall at
// every sampled interface node, on the straight tube with 3 asked (the wall,
// 0.03 cm, is half the element size: a Delaunay wall gets 1).
TEST(WallExtrusion, StraightTubeWithThreeElementsAcross) {
  const auto m = straight_tube_mesh(3, "layers");
  EXPECT_EQ(m.wall_mesh, "layers");
  EXPECT_EQ(m.wall_layers, 3);
  const auto across = mesh::wall_elements_across(m);
  std::cout << "across: " << across.samples << " samples, " << across.rejected << " rejected, min " << across.min
            << " mean " << across.mean << " max " << across.max << "\n";
  EXPECT_GE(across.min, 3);
  EXPECT_GT(across.samples, 0.9 * (across.samples + across.rejected));
  const WallSum w = wall_sum(m);
  const double wall = w.volume, worst = w.worst_deg;
  EXPECT_EQ(w.from_prisms, w.tets);
  const double exact = M_PI * ((1 + kTubeDelta) * (1 + kTubeDelta) - 1) * kTubeRadius * kTubeRadius * kTubeLength;
  std::cout << "wall volume " << wall << " (exact " << exact << ", " << 100 * (wall / exact - 1) << " %), min dihedral "
            << worst << " deg\n";
  EXPECT_NEAR(wall / exact, 1.0, 0.01);
  EXPECT_GE(worst, 5.0);
}
