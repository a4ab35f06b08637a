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

// Splits `in` along the nodes shared by tets of side 1 and of side 0 (side
// -1: neither): the side-1 tets and the faces of side-1 tets only move to
// the twins; each twin's velocity node is its original's.
InterfaceSplit split_pressure(InterfaceSplit in, const std::vector<int>& side) {
  const data::TetMesh mesh = in.mesh;
  const int n = int(mesh.nodes.size());
  std::vector<char> on_one(size_t(n), 0), on_zero(size_t(n), 0);
  for (size_t t = 0; t < mesh.tets.size(); ++t)
    if (side[t] >= 0)
      for (int v : mesh.tets[t]) (side[t] == 1 ? on_one : on_zero)[size_t(v)] = 1;
  std::vector<int> twin(size_t(n), -1);
  for (int v = 0; v < n; ++v)
    if (on_one[size_t(v)] && on_zero[size_t(v)]) {
      twin[size_t(v)] = int(in.mesh.nodes.size());
      in.mesh.nodes.push_back(mesh.nodes[size_t(v)]);
      in.mesh.original_node.push_back(mesh.original_node.empty() ? v : mesh.original_node[size_t(v)]);
      if (!mesh.node_tags.empty()) in.mesh.node_tags.push_back(mesh.node_tags[size_t(v)]);
      in.velocity_node.push_back(in.velocity_node[size_t(v)]);
      ++in.n_twins;
    }
  if (std::none_of(twin.begin(), twin.end(), [](int t) { return t >= 0; })) return in;
  auto to_twin = [&](int v) { return twin[size_t(v)] >= 0 ? twin[size_t(v)] : v; };
  std::set<Triangle> one_faces, other_faces;
  for (size_t t = 0; t < mesh.tets.size(); ++t)
    for (const Triangle& f : tet_faces(mesh.tets[t])) (side[t] == 1 ? one_faces : other_faces).insert(f);
  for (size_t t = 0; t < mesh.tets.size(); ++t)
    if (side[t] == 1)
      for (int& v : in.mesh.tets[t]) v = to_twin(v);
  for (auto& [name, tris] : in.mesh.faces)
    for (Triangle& tri : tris) {
      const Triangle key = sorted(tri);
      if (one_faces.count(key) && !other_faces.count(key))
        for (int& v : tri) v = to_twin(v);
    }
  return in;
}

}  // namespace

InterfaceSplit unsplit(const data::TetMesh& mesh) {
  InterfaceSplit out;
  out.mesh = mesh;
  out.velocity_node.resize(mesh.nodes.size());
  for (size_t v = 0; v < mesh.nodes.size(); ++v) out.velocity_node[v] = int(v);
  return out;
}

InterfaceSplit split_interface_pressure(const data::TetMesh& mesh, const std::string& solid) {
  const int s = mesh.region_index(solid);
  if (s < 0) return unsplit(mesh);
  std::vector<int> side(mesh.tets.size());
  for (size_t t = 0; t < mesh.tets.size(); ++t) side[t] = mesh.tet_region[t] == s ? 1 : 0;
  return split_pressure(unsplit(mesh), side);
}

InterfaceSplit split_layer_pressure(InterfaceSplit split) {
  const auto& layer = split.mesh.tet_layer;
  for (int l = 1; l < int(split.mesh.layer_names.size()); ++l) {
    std::vector<int> side(layer.size());
    for (size_t t = 0; t < layer.size(); ++t) side[t] = layer[t] < 0 ? -1 : layer[t] >= l ? 1 : 0;
    split = split_pressure(std::move(split), side);
  }
  return split;
}

void constrain_at_velocity_nodes(const NodalConstraints& on_split, const std::vector<int>& velocity_node,
                                 NodalConstraints& into) {
  for (int v = 0; v < on_split.n_nodes(); ++v)
    if (const NodeBasis* b = on_split.basis(v))
      for (int k = 0; k < b->n_constrained; ++k) into.constrain(velocity_node[size_t(v)], b->Q.col(k));
}

}  // namespace tunica::fem
