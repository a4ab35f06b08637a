// Shared by test_quality.cpp and test_export_simvascular.cpp: the
// straight-tube FSI mesh built once per test binary (tunica-case,
// tunica-spline, tunica-wall, then build_fsi_mesh in process), and
// hand-built structured blocks of tetrahedra with known geometry.
#pragma once
#include <Eigen/Core>

#include <algorithm>
#include <array>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "../support/testing.hpp"
#include "fem/tetrahedron.hpp"
#include "io/vtk_io.hpp"
#include "mesh/fsi_mesher.hpp"

namespace tunica::testing {

// tunica-case straight-tube defaults (r 0.3, L 3, wall delta 0.1 r) and the
// mesher settings of tests/mesh/test_mesh.cpp.
constexpr double kTubeRadius = 0.3, kTubeLength = 3.0, kTubeDelta = 0.1;
constexpr double kTubeSize = 0.06, kTubeThickness = 0.045, kTubeRatio = 0.75;
constexpr int kTubeLayers = 3;

struct TubeFixture {
  std::unique_ptr<TempDir> dir;
  mesh::FsiMesh mesh;
  std::string error;  // non-empty when a tool failed
};

/// Built on first use; the same object for every test of the binary.
inline const TubeFixture& straight_tube() {
  static TubeFixture f = [] {
    TubeFixture t;
    t.dir = std::make_unique<TempDir>("meshq");
    auto r = run(bin("tunica-case") + " --kind straight-tube --out " + t.dir->str());
    if (r.code != 0) {
      t.error = r.output;
      return t;
    }
    for (const std::string tool : {"tunica-spline", "tunica-wall"}) {
      r = run(bin(tool) + " --case " + (*t.dir / "case.yaml") + " --out " + (*t.dir / "out"));
      if (r.code != 0) {
        t.error = tool + ": " + r.output;
        return t;
      }
    }
    const std::string lumen = *t.dir / "out/lumen.vtp", exterior = *t.dir / "out/exterior.vtp";
    mesh::MeshOptions o;
    o.size = kTubeSize;
    o.layers = kTubeLayers;
    o.ratio = kTubeRatio;
    o.bl_thickness = kTubeThickness;
    t.mesh = mesh::build_fsi_mesh(io::read_vtp(lumen), mesh::read_faces(*t.dir / "out/lumen.faces.json"), lumen,
                                  io::read_vtp(exterior), mesh::read_faces(*t.dir / "out/exterior.faces.json"),
                                  exterior, o);
    return t;
  }();
  return f;
}

/// Every triangle of the tets (sorted node ids) with the number of tets it bounds.
inline std::map<std::array<int, 3>, int> face_counts(const std::vector<std::array<int, 4>>& tets) {
  std::map<std::array<int, 3>, int> count;
  for (const auto& t : tets)
    for (int skip = 0; skip < 4; ++skip) {
      std::array<int, 3> f;
      int n = 0;
      for (int k = 0; k < 4; ++k)
        if (k != skip) f[size_t(n++)] = t[size_t(k)];
      std::sort(f.begin(), f.end());
      ++count[f];
    }
  return count;
}

/// A block of (nx x ny) columns of boxes between the z levels, each box split
/// into the 6 Kuhn tetrahedra around its main diagonal (conforming across
/// boxes), node (i, j, k) at (i + shear_x z, j + shear_y z, z_k). Every tet
/// gets `region`; boundary triangles are tagged by `tag(side)` with side one
/// of "bottom", "top", "side" (a face name, or "" for no tag).
inline mesh::FsiMesh kuhn_block(int nx, int ny, const std::vector<double>& z, int region, double shear_x,
                                double shear_y, const std::function<std::string(const std::string&)>& tag) {
  mesh::FsiMesh m;
  const int nz = int(z.size()) - 1;
  auto id = [&](int i, int j, int k) { return (k * (ny + 1) + j) * (nx + 1) + i; };
  for (int k = 0; k <= nz; ++k)
    for (int j = 0; j <= ny; ++j)
      for (int i = 0; i <= nx; ++i)
        m.nodes.push_back(Eigen::Vector3d(i + shear_x * z[size_t(k)], j + shear_y * z[size_t(k)], z[size_t(k)]));
  const std::array<std::array<int, 3>, 6> perms = {{{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}}};
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i)
        for (const auto& p : perms) {
          std::array<int, 3> c = {0, 0, 0};
          std::array<int, 4> t;
          t[0] = id(i, j, k);
          for (int s = 0; s < 3; ++s) {
            c[size_t(p[size_t(s)])] = 1;
            t[size_t(s) + 1] = id(i + c[0], j + c[1], k + c[2]);
          }
          const auto& N = m.nodes;
          if (fem::tet_volume(N[size_t(t[0])], N[size_t(t[1])], N[size_t(t[2])], N[size_t(t[3])]) < 0)
            std::swap(t[2], t[3]);
          m.tets.push_back(t);
          m.region.push_back(region);
        }
  std::map<std::array<int, 3>, std::pair<int, std::array<int, 3>>> count;
  for (const auto& t : m.tets)
    for (int skip = 0; skip < 4; ++skip) {
      std::array<int, 3> f;
      int n = 0;
      for (int v = 0; v < 4; ++v)
        if (v != skip) f[size_t(n++)] = t[size_t(v)];
      auto key = f;
      std::sort(key.begin(), key.end());
      auto& c = count[key];
      ++c.first;
      c.second = f;
    }
  for (const auto& [key, c] : count) {
    if (c.first != 1) continue;
    // Side of the block: all three nodes on the bottom or top level, or else a side.
    auto level = [&](int v) { return v / ((nx + 1) * (ny + 1)); };
    std::string side = "side";
    if (level(key[0]) == 0 && level(key[1]) == 0 && level(key[2]) == 0) side = "bottom";
    if (level(key[0]) == nz && level(key[1]) == nz && level(key[2]) == nz) side = "top";
    const std::string name = tag(side);
    if (name.empty()) continue;
    auto it = std::find(m.face_names.begin(), m.face_names.end(), name);
    if (it == m.face_names.end()) it = m.face_names.insert(m.face_names.end(), name);
    m.faces.push_back(c.second);
    m.face_tag.push_back(int(it - m.face_names.begin()) + 1);
  }
  return m;
}

}  // namespace tunica::testing
