#include "io/msh_reader.hpp"

#include <gmsh.h>

#include <algorithm>
#include <map>
#include <filesystem>
#include <fstream>
#include <numeric>

#include "core/error.hpp"
#include "core/gmsh_session.hpp"

namespace tunica::io {

using data::TetMesh;
namespace {

constexpr int kTriangle = 2, kTetrahedron = 4;  // gmsh element types (linear)

using Face = std::array<int, 3>;
Face sorted(Face f) {
  std::sort(f.begin(), f.end());
  return f;
}

std::string join(const std::vector<std::string>& names) {
  std::string s;
  for (const auto& n : names) s += (s.empty() ? "" : ", ") + n;
  return s.empty() ? "(none)" : s;
}

// A physical group of the file: dimension, tag, name, entities.
struct Group {
  int dim = 0, tag = 0;
  std::string name;
  std::vector<int> entities;
};

std::vector<Group> physical_groups(int dim) {
  gmsh::vectorpair dim_tags;
  gmsh::model::getPhysicalGroups(dim_tags, dim);
  std::vector<Group> groups;
  for (const auto& [d, tag] : dim_tags) {
    Group g{d, tag, "", {}};
    gmsh::model::getPhysicalName(d, tag, g.name);
    if (g.name.empty()) g.name = (d == 3 ? "volume_" : "surface_") + std::to_string(tag);
    gmsh::model::getEntitiesForPhysicalGroup(d, tag, g.entities);
    groups.push_back(std::move(g));
  }
  std::sort(groups.begin(), groups.end(), [](const Group& a, const Group& b) { return a.tag < b.tag; });
  return groups;
}

std::vector<std::string> names_of(const std::vector<Group>& groups) {
  std::vector<std::string> n;
  for (const auto& g : groups) n.push_back(g.name);
  return n;
}

// A layered wall's physical volumes wall_<layer> (mesh/tissue_layers.hpp)
// read as the one region "wall", each entity's layer kept: every reader
// of the wall sees it whole. Unchanged when the file has a "wall" volume.
std::vector<Group> merge_tissue_layers(std::vector<Group> volumes, TetMesh& mesh, std::map<int, int>& entity_layer) {
  const auto is_layer = [](const Group& g) { return g.name.rfind("wall_", 0) == 0; };
  if (std::any_of(volumes.begin(), volumes.end(), [](const Group& g) { return g.name == "wall"; }) ||
      std::none_of(volumes.begin(), volumes.end(), is_layer))
    return volumes;
  std::vector<Group> out;
  Group wall{3, 0, "wall", {}};
  for (const Group& g : volumes) {
    if (!is_layer(g)) {
      out.push_back(g);
      continue;
    }
    if (wall.tag == 0) wall.tag = g.tag;
    for (int e : g.entities) entity_layer[e] = int(mesh.layer_names.size()), wall.entities.push_back(e);
    mesh.layer_names.push_back(g.name.substr(5));
  }
  out.push_back(wall);
  std::sort(out.begin(), out.end(), [](const Group& a, const Group& b) { return a.tag < b.tag; });
  return out;
}

// Requested names must all be present; empty request = all.
std::vector<const Group*> select(const std::vector<Group>& groups, const std::vector<std::string>& wanted,
                                 const std::string& file, const std::string& kind) {
  std::vector<const Group*> out;
  for (const auto& w : wanted)
    if (std::none_of(groups.begin(), groups.end(), [&](const Group& g) { return g.name == w; }))
      throw InputError(file, kind + " '" + w + "'", "absent; the file has " + join(names_of(groups)));
  for (const auto& g : groups)
    if (wanted.empty() || std::find(wanted.begin(), wanted.end(), g.name) != wanted.end()) out.push_back(&g);
  return out;
}

// Node tags of the linear elements of `type` on entity (dim, tag); refuses
// any other element of that dimension there.
std::vector<std::size_t> element_nodes(int dim, int entity, int type, const std::string& file,
                                       const std::string& group) {
  std::vector<int> types;
  gmsh::model::mesh::getElementTypes(types, dim, entity);
  for (int t : types)
    if (t != type) {
      std::string name;
      int d = 0, order = 0, n_nodes = 0, n_primary = 0;
      std::vector<double> local;
      gmsh::model::mesh::getElementProperties(t, name, d, order, n_nodes, local, n_primary);
      throw InputError(file, "physical " + std::string(dim == 3 ? "volume" : "surface") + " '" + group + "'",
                       "holds " + name + " elements: Tunica needs linear " +
                           (dim == 3 ? "tetrahedra" : "triangles"));
    }
  std::vector<std::size_t> element_tags, node_tags;
  gmsh::model::mesh::getElementsByType(type, element_tags, node_tags, entity);
  return node_tags;
}

void check_is_msh(const std::string& file) {
  if (!std::filesystem::is_regular_file(file)) throw InputError(file, "", "file not found");
  std::ifstream in(file, std::ios::binary);
  std::string first;
  std::getline(in, first);
  if (first.rfind("$MeshFormat", 0) != 0)
    throw InputError(file, "line 1", "not a gmsh mesh (no $MeshFormat header)");
}

// Volumes: the tetrahedra of the kept groups, with gmsh node tags.
struct RawTets {
  std::vector<std::array<std::size_t, 4>> tets;
  std::vector<int> region;
};

RawTets read_tets(const std::vector<Group>& volumes, const std::vector<const Group*>& kept,
                  const std::map<int, int>& entity_layer, const std::string& file, TetMesh& mesh) {
  // An entity in two physical volumes would make a tet both fluid and wall.
  std::map<int, std::string> owner;
  for (const auto& g : volumes)
    for (int e : g.entities) {
      auto [it, fresh] = owner.emplace(e, g.name);
      if (!fresh)
        throw InputError(file, "volume entity " + std::to_string(e),
                         "belongs to both '" + it->second + "' and '" + g.name + "'");
    }
  RawTets raw;
  for (const Group* g : kept) {
    const int index = int(mesh.region_names.size());
    mesh.region_names.push_back(g->name);
    mesh.region_tags.push_back(g->tag);
    for (int e : g->entities) {
      const auto n = element_nodes(3, e, kTetrahedron, file, g->name);
      const auto layer = entity_layer.find(e);
      for (std::size_t i = 0; i + 3 < n.size(); i += 4) {
        raw.tets.push_back({n[i], n[i + 1], n[i + 2], n[i + 3]});
        raw.region.push_back(index);
        if (!entity_layer.empty()) mesh.tet_layer.push_back(layer == entity_layer.end() ? -1 : layer->second);
      }
    }
  }
  if (raw.tets.empty()) throw InputError(file, "", "no tetrahedra in the physical volumes " + join(mesh.region_names));
  return raw;
}

// Every node tag of the kept tets and of all tets, ascending; coordinates.
struct NodeTable {
  std::vector<std::size_t> tags;  // ascending
  std::vector<double> xyz;        // per tag in `tags`
  int find(std::size_t tag) const {
    const auto it = std::lower_bound(tags.begin(), tags.end(), tag);
    return it != tags.end() && *it == tag ? int(it - tags.begin()) : -1;
  }
};

NodeTable node_table() {
  std::vector<std::size_t> tags;
  std::vector<double> xyz, par;
  gmsh::model::mesh::getNodes(tags, xyz, par, -1, -1, false, false);
  std::vector<std::size_t> order(tags.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return tags[a] < tags[b]; });
  NodeTable t;
  t.tags.reserve(tags.size());
  t.xyz.reserve(xyz.size());
  for (std::size_t i : order) {
    t.tags.push_back(tags[i]);
    for (int k = 0; k < 3; ++k) t.xyz.push_back(xyz[3 * i + std::size_t(k)]);
  }
  return t;
}

// Original numbering: the nodes of all tets of all physical volumes, ascending tag.
std::vector<std::size_t> all_tet_node_tags(const std::vector<Group>& volumes, const std::string& file) {
  std::vector<std::size_t> tags;
  for (const auto& g : volumes)
    for (int e : g.entities) {
      const auto n = element_nodes(3, e, kTetrahedron, file, g.name);
      tags.insert(tags.end(), n.begin(), n.end());
    }
  std::sort(tags.begin(), tags.end());
  tags.erase(std::unique(tags.begin(), tags.end()), tags.end());
  return tags;
}

void build_nodes(const RawTets& raw, const std::vector<Group>& volumes, const std::string& file,
                 TetMesh& mesh) {
  const NodeTable table = node_table();
  const auto original = all_tet_node_tags(volumes, file);
  mesh.n_original_nodes = original.size();
  std::vector<std::size_t> kept;
  for (const auto& t : raw.tets) kept.insert(kept.end(), t.begin(), t.end());
  std::sort(kept.begin(), kept.end());
  kept.erase(std::unique(kept.begin(), kept.end()), kept.end());
  for (std::size_t tag : kept) {
    const int row = table.find(tag);
    if (row < 0) throw InputError(file, "node " + std::to_string(tag), "used by a tetrahedron but not defined");
    mesh.nodes.emplace_back(table.xyz[3 * std::size_t(row)], table.xyz[3 * std::size_t(row) + 1],
                            table.xyz[3 * std::size_t(row) + 2]);
    mesh.node_tags.push_back(tag);
    mesh.original_node.push_back(int(std::lower_bound(original.begin(), original.end(), tag) - original.begin()));
  }
  auto local = [&](std::size_t tag) {
    return int(std::lower_bound(mesh.node_tags.begin(), mesh.node_tags.end(), tag) - mesh.node_tags.begin());
  };
  mesh.tets.reserve(raw.tets.size());
  for (const auto& t : raw.tets) mesh.tets.push_back({local(t[0]), local(t[1]), local(t[2]), local(t[3])});
  mesh.tet_region = raw.region;
}

// Surfaces: kept if their triangles are faces of kept tets (all or, unless
// requested, none: then silently dropped).
void read_faces(const std::vector<Group>& surfaces, const MshReadOptions& options, const std::string& file,
                TetMesh& mesh) {
  const auto wanted = select(surfaces, options.faces, file, "physical surface");
  std::vector<Face> tet_faces;
  tet_faces.reserve(4 * mesh.tets.size());
  for (const auto& t : mesh.tets)
    for (int skip = 0; skip < 4; ++skip) {
      Face f{};
      for (int i = 0, k = 0; i < 4; ++i)
        if (i != skip) f[std::size_t(k++)] = t[std::size_t(i)];
      tet_faces.push_back(sorted(f));
    }
  std::sort(tet_faces.begin(), tet_faces.end());
  const bool requested = !options.faces.empty();
  for (const Group* g : wanted) {
    std::vector<Face> tris;
    std::size_t off = 0;
    for (int e : g->entities) {
      const auto n = element_nodes(2, e, kTriangle, file, g->name);
      for (std::size_t i = 0; i + 2 < n.size(); i += 3) {
        Face f{};
        bool on = true;
        for (int k = 0; k < 3; ++k) {
          const auto it = std::lower_bound(mesh.node_tags.begin(), mesh.node_tags.end(), n[i + std::size_t(k)]);
          on = on && it != mesh.node_tags.end() && *it == n[i + std::size_t(k)];
          f[std::size_t(k)] = on ? int(it - mesh.node_tags.begin()) : -1;
        }
        on = on && std::binary_search(tet_faces.begin(), tet_faces.end(), sorted(f));
        if (on) tris.push_back(f);
        else ++off;
      }
    }
    const std::string record = "physical surface '" + g->name + "'";
    if (tris.empty() && off == 0) {
      if (requested) throw InputError(file, record, "has no triangles");
    } else if (off == 0) {
      mesh.faces[g->name] = std::move(tris);
    } else if (requested || !tris.empty()) {  // partly on the kept volumes, or asked for
      throw InputError(file, record,
                       std::to_string(off) + " of its " + std::to_string(off + tris.size()) +
                           " triangles are not faces of a tetrahedron of " + join(mesh.region_names));
    }
  }
}

}  // namespace

TetMesh read_msh(const std::string& file, const MshReadOptions& options) {
  check_is_msh(file);
  core::GmshSession session;
  TetMesh mesh;
  mesh.file = file;
  try {
    gmsh::open(file);
  } catch (const std::string& e) {
    throw InputError(file, "", "gmsh cannot read it: " + e);
  } catch (const std::exception& e) {
    throw InputError(file, "", std::string("gmsh cannot read it: ") + e.what());
  }
  try {
    std::map<int, int> entity_layer;
    const auto volumes = merge_tissue_layers(physical_groups(3), mesh, entity_layer);
    if (volumes.empty()) throw InputError(file, "", "no tetrahedra: the file has no physical volume");
    const auto kept = select(volumes, options.regions, file, "physical volume");
    const RawTets raw = read_tets(volumes, kept, entity_layer, file, mesh);
    build_nodes(raw, volumes, file, mesh);
    read_faces(physical_groups(2), options, file, mesh);
  } catch (const std::string& e) {
    throw InputError(file, "", "gmsh: " + e);
  }
  return mesh;
}

}  // namespace tunica::io
