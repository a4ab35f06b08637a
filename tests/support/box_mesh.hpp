// A structured box mesh for unit tests: nx x ny x nz cubes of side h, six
// Kuhn tetrahedra each (positively oriented), the region of a tetrahedron
// given by its cube's layer k; the caller adds the faces it needs.
#pragma once
#include <array>
#include <functional>
#include <string>
#include <vector>

#include "data/tet_mesh.hpp"

namespace tunica::testing {

struct KuhnBox {
  int nx, ny, nz;
  int id(int i, int j, int k) const { return i + (nx + 1) * (j + (ny + 1) * k); }
};

inline data::TetMesh kuhn_box(const KuhnBox& b, double h, const std::vector<std::string>& regions,
                            const std::function<int(int k)>& region_of_layer) {
  data::TetMesh m;
  m.file = "kuhn-box";
  for (int k = 0; k <= b.nz; ++k)
    for (int j = 0; j <= b.ny; ++j)
      for (int i = 0; i <= b.nx; ++i) m.nodes.emplace_back(h * i, h * j, h * k);
  const int perms[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
  for (int k = 0; k < b.nz; ++k)
    for (int j = 0; j < b.ny; ++j)
      for (int i = 0; i < b.nx; ++i)
        for (const auto& p : perms) {
          int c[3] = {i, j, k};
          std::array<int, 4> t;
          t[0] = b.id(c[0], c[1], c[2]);
          for (int s = 0; s < 3; ++s) {
            ++c[p[s]];
            t[size_t(s + 1)] = b.id(c[0], c[1], c[2]);
          }
          const auto& X = m.nodes;
          if ((X[size_t(t[1])] - X[size_t(t[0])]).cross(X[size_t(t[2])] - X[size_t(t[0])]).dot(X[size_t(t[3])] - X[size_t(t[0])]) < 0)
            std::swap(t[2], t[3]);  // positive volume
          m.tets.push_back(t);
          m.tet_region.push_back(region_of_layer(k));
        }
  m.region_names = regions;
  for (size_t r = 0; r < regions.size(); ++r) m.region_tags.push_back(int(r) + 1);
  for (size_t v = 0; v < m.nodes.size(); ++v) m.original_node.push_back(int(v)), m.node_tags.push_back(v + 1);
  m.n_original_nodes = m.nodes.size();
  return m;
}

}  // namespace tunica::testing
