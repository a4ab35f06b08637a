#include "fem/interface_split.hpp"

#include <algorithm>
#include <set>

namespace tunica::fem {

namespace {
using Triangle = std::array<int, 3>;
Triangle sorted(Triangle t) {
  std::sort(t.begin(), t.end());
  return t;
}
// The four faces of a tetrahedron, node ids sorted.
std::array<Triangle, 4> tet_faces(const std::array<int, 4>& t) {
  return {sorted({t[1], t[2], t[3]}), sorted({t[0], t[2], t[3]}), sorted({t[0], t[1], t[3]}),
          sorted({t[0], t[1], t[2]})};
}
}  // namespace

InterfaceSplit split_interface_pressure(const data::TetMesh& mesh, const std::string& solid) {
  InterfaceSplit out;
  out.mesh = mesh;
  const int n = int(mesh.nodes.size());
  out.velocity_node.resize(size_t(n));
  for (int v = 0; v < n; ++v) out.velocity_node[size_t(v)] = v;
  const int s = mesh.region_index(solid);
  if (s < 0) return out;

  // Interface nodes: on a solid and on a non-solid tetrahedron.
  std::vector<char> on_solid(size_t(n), 0), on_other(size_t(n), 0);
  for (size_t t = 0; t < mesh.tets.size(); ++t)
    for (int v : mesh.tets[t]) (mesh.tet_region[t] == s ? on_solid : on_other)[size_t(v)] = 1;
  std::vector<int> twin(size_t(n), -1);
  for (int v = 0; v < n; ++v)
    if (on_solid[size_t(v)] && on_other[size_t(v)]) {
      twin[size_t(v)] = int(out.mesh.nodes.size());
      out.mesh.nodes.push_back(mesh.nodes[size_t(v)]);
      out.mesh.original_node.push_back(mesh.original_node.empty() ? v : mesh.original_node[size_t(v)]);
      if (!mesh.node_tags.empty()) out.mesh.node_tags.push_back(mesh.node_tags[size_t(v)]);
      out.velocity_node.push_back(v);
      ++out.n_twins;
    }
  if (out.n_twins == 0) return out;
  auto to_twin = [&](int v) { return twin[size_t(v)] >= 0 ? twin[size_t(v)] : v; };

  // Faces of solid and of other tetrahedra (original numbering), for the surfaces.
  std::set<Triangle> solid_faces, other_faces;
  for (size_t t = 0; t < mesh.tets.size(); ++t)
    for (const Triangle& f : tet_faces(mesh.tets[t])) (mesh.tet_region[t] == s ? solid_faces : other_faces).insert(f);
  for (size_t t = 0; t < mesh.tets.size(); ++t)
    if (mesh.tet_region[t] == s)
      for (int& v : out.mesh.tets[t]) v = to_twin(v);
  for (auto& [name, tris] : out.mesh.faces)
    for (Triangle& tri : tris) {
      const Triangle key = sorted(tri);
      if (solid_faces.count(key) && !other_faces.count(key))
        for (int& v : tri) v = to_twin(v);
    }
  return out;
}

}  // namespace tunica::fem
