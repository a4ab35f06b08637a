#include "mesh/tissue_layers.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "core/error.hpp"
#include "geometry/surface_ops.hpp"

namespace tunica::mesh {

std::vector<TissueLayer> read_tissue_layers(const ConfigNode& wall) {
  const ConfigNode list = wall.child("layers");
  if (!list.defined()) return {};
  const std::string where = wall.key_path("layers");
  if (!list.yaml().IsSequence() || list.yaml().size() < 2)
    throw InputError(wall.file(), "key " + where,
                     "expected a list of at least two layers from the lumen out, e.g. "
                     "[{name: media, fraction: 2/3}, {name: adventitia, fraction: 1/3}]");
  std::vector<TissueLayer> layers;
  std::set<std::string> names;
  double sum = 0;
  for (size_t i = 0; i < list.yaml().size(); ++i) {
    const std::string path = where + "[" + std::to_string(i) + "]";
    const ConfigNode item(list.yaml()[i], wall.file(), path, wall.level());
    if (!item.yaml().IsMap()) throw InputError(wall.file(), "key " + path, "expected {name: .., fraction: ..}");
    item.allow_only({"name", "fraction"});
    TissueLayer l{item.text("name"), item.number("fraction", 0.0)};
    const bool word = !l.name.empty() && std::all_of(l.name.begin(), l.name.end(), [](char c) {
      return (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_';
    });
    if (!word) throw InputError(wall.file(), "key " + path + ".name", "a lowercase word (a-z, 0-9, _), got '" + l.name + "'");
    if (!names.insert(l.name).second) throw InputError(wall.file(), "key " + path + ".name", "layer '" + l.name + "' twice");
    if (!(l.fraction > 0 && l.fraction < 1))
      throw InputError(wall.file(), "key " + path + ".fraction", "must be in (0, 1) (got " + std::to_string(l.fraction) + ")");
    sum += l.fraction;
    layers.push_back(l);
  }
  if (std::abs(sum - 1) > 1e-9)
    throw InputError(wall.file(), "key " + where, "the fractions sum to " + std::to_string(sum) + ", not 1");
  return layers;
}

ColumnLevels column_levels(const std::vector<TissueLayer>& layers, int per_layer) {
  ColumnLevels c{{0.0}, {}};
  double base = 0;
  for (size_t i = 0; i < layers.size(); ++i) {
    const double top = i + 1 == layers.size() ? 1.0 : base + layers[i].fraction;
    for (int k = 1; k <= per_layer; ++k) {
      c.level.push_back(k == per_layer ? top : base + (top - base) * k / per_layer);
      c.layer.push_back(int(i));
    }
    base = top;
  }
  return c;
}

void layer_by_depth(const std::vector<double>& fractions, const data::PolyData& lumen, const data::PolyData& exterior,
                    FsiMesh& mesh) {
  std::vector<size_t> which;
  std::vector<Eigen::Vector3d> centroids;
  for (size_t e = 0; e < mesh.tets.size(); ++e)
    if (mesh.region[e] == 2 && mesh.tissue_layer[e] < 0) {
      Eigen::Vector3d c = Eigen::Vector3d::Zero();
      for (int n : mesh.tets[e]) c += 0.25 * mesh.nodes[size_t(n)];
      which.push_back(e), centroids.push_back(c);
    }
  if (which.empty()) return;
  const auto in = geometry::closest_points(lumen, centroids), out = geometry::closest_points(exterior, centroids);
  for (size_t i = 0; i < which.size(); ++i) {
    const double a = (centroids[i] - in[i]).norm(), b = (centroids[i] - out[i]).norm();
    const double depth = a / std::max(a + b, 1e-300);
    double top = 0;
    int layer = int(fractions.size()) - 1;
    for (size_t l = 0; l + 1 < fractions.size(); ++l)
      if (depth < (top += fractions[l])) {
        layer = int(l);
        break;
      }
    mesh.tissue_layer[which[i]] = layer;
  }
}

long tag_layer_interfaces(FsiMesh& mesh) {
  // Each wall face with the layers of the (at most two) wall tets on it.
  std::map<std::array<int, 3>, std::pair<std::array<int, 3>, std::vector<int>>> faces;
  static const int kFaces[4][3] = {{1, 2, 3}, {0, 3, 2}, {0, 1, 3}, {0, 2, 1}};
  for (size_t e = 0; e < mesh.tets.size(); ++e) {
    if (mesh.region[e] != 2) continue;
    const auto& t = mesh.tets[e];
    for (const auto& f : kFaces) {
      std::array<int, 3> tri = {t[size_t(f[0])], t[size_t(f[1])], t[size_t(f[2])]}, key = tri;
      std::sort(key.begin(), key.end());
      auto& slot = faces[key];
      if (slot.second.empty()) slot.first = tri;  // outward from the first tet
      slot.second.push_back(mesh.tissue_layer[e]);
    }
  }
  long count = 0;
  for (const auto& [key, entry] : faces) {
    const auto& [tri, layers] = entry;
    if (layers.size() != 2 || layers[0] == layers[1]) continue;
    const int a = std::min(layers[0], layers[1]), b = std::max(layers[0], layers[1]);
    const std::string name = "layer_" + mesh.tissue_layers[size_t(a)] + "_" + mesh.tissue_layers[size_t(b)];
    auto it = std::find(mesh.face_names.begin(), mesh.face_names.end(), name);
    if (it == mesh.face_names.end()) mesh.face_names.push_back(name), it = mesh.face_names.end() - 1;
    // Oriented from the inner layer a toward b: the first tet's outward
    // normal when that tet is in a, reversed otherwise.
    std::array<int, 3> oriented = tri;
    if (layers[0] != a) std::swap(oriented[1], oriented[2]);
    mesh.faces.push_back(oriented);
    mesh.face_tag.push_back(int(it - mesh.face_names.begin()) + 1);
    ++count;
  }
  return count;
}

}  // namespace tunica::mesh
