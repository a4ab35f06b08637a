// Step 5 of the mesher (mesher_steps.hpp): the tetrahedra numbered and
// oriented, every boundary triangle tagged by the face it lies on.
#include <gmsh.h>

#include <cmath>
#include <set>
#include <sstream>

#include "core/error.hpp"
#include "fem/tetrahedron.hpp"
#include "mesh/mesher_steps.hpp"
#include "mesh/tet_primitives.hpp"

namespace tunica::mesh {
using Eigen::Vector3d;

namespace {

struct Numbering {
  std::map<size_t, int> index;                   // gmsh node tag -> node id
  std::map<Tri, std::array<int, 2>> face_count;  // per sorted face: fluid and wall tets
};

// Nodes numbered in the order the tets use them; each tet turned to a
// positive volume.
Numbering number_tets(const RawMesh& raw, FsiMesh& result) {
  Numbering out;
  auto node = [&](long tag) {
    auto [it, fresh] = out.index.emplace(size_t(tag), int(result.nodes.size()));
    if (fresh) result.nodes.push_back(raw.position.at(size_t(tag)));
    return it->second;
  };
  const double scale = std::pow(result.min_size, 3);
  static const int faces[4][3] = {{1, 2, 3}, {0, 2, 3}, {0, 1, 3}, {0, 1, 2}};
  for (const auto& [t, region, prism, layer] : raw.tets) {
    std::array<int, 4> ids;
    for (int k = 0; k < 4; ++k) ids[size_t(k)] = node(t[size_t(k)]);
    const auto& N = result.nodes;
    double vol = fem::tet_volume(N[size_t(ids[0])], N[size_t(ids[1])], N[size_t(ids[2])], N[size_t(ids[3])]);
    if (vol < 0) std::swap(ids[2], ids[3]), vol = -vol;
    if (!(vol > 1e-12 * scale))
      throw NumericalError("volume meshing", vol, "a zero-volume tetrahedron in region " + std::to_string(region),
                           "try a smaller --size or a thinner boundary layer");
    result.tets.push_back(ids);
    result.region.push_back(region);
    result.from_prism.push_back(char(prism));
    if (!result.tissue_layers.empty()) result.tissue_layer.push_back(region == 2 ? layer : -1);
    for (const auto& f : faces)
      ++out.face_count[sorted({t[size_t(f[0])], t[size_t(f[1])], t[size_t(f[2])]})][size_t(region - 1)];
  }
  return out;
}

// The tag (1-based index into face_names) of face `name`, added if new.
int name_tag(FsiMesh& result, const std::string& name) {
  auto it = std::find(result.face_names.begin(), result.face_names.end(), name);
  if (it != result.face_names.end()) return int(it - result.face_names.begin()) + 1;
  result.face_names.push_back(name);
  return int(result.face_names.size());
}

// Every triangle (and split quad) of gmsh surface `s` tagged `tag`.
void tag_entity(int s, int tag, std::map<Tri, int>& tag_of) {
  std::vector<int> types;
  std::vector<std::vector<size_t>> etags, enodes;
  gmsh::model::mesh::getElements(types, etags, enodes, 2, s);
  for (size_t i = 0; i < types.size(); ++i) {
    const auto& n = enodes[i];
    if (types[i] == 2)
      for (size_t e = 0; e + 2 < n.size(); e += 3) tag_of[sorted({long(n[e]), long(n[e + 1]), long(n[e + 2])})] = tag;
    if (types[i] == 3)
      for (size_t e = 0; e + 3 < n.size(); e += 4)
        for (const auto& t : split_quad({long(n[e]), long(n[e + 1]), long(n[e + 2]), long(n[e + 3])}))
          tag_of[sorted(t)] = tag;
  }
}

// The face tag of every triangle on a named surface: the caps, interface,
// exterior and wall caps in this order of names; the core's caps and the
// layer's lateral faces take the fluid cap nearest each.
std::map<Tri, int> face_tags(const RawMesh& raw, const ModelEntities& model, const MesherInput& in, FsiMesh& result) {
  const auto& caps = in.caps();
  for (const auto& c : caps) name_tag(result, c.name);
  name_tag(result, "interface");
  if (in.wall) {
    name_tag(result, "exterior");
    for (const auto& c : caps) name_tag(result, "wall_" + c.name);
  }
  std::map<Tri, int> tag_of;
  for (int s : model.lumen_surfaces) tag_entity(s, name_tag(result, "interface"), tag_of);
  for (int s : model.exterior_surfaces) tag_entity(s, name_tag(result, "exterior"), tag_of);
  if (model.gmsh_wall)
    for (size_t k = 0; k < caps.size(); ++k) tag_entity(model.annular[k], name_tag(result, "wall_" + caps[k].name), tag_of);
  for (const auto& [t, name] : raw.named_faces) tag_of[sorted(t)] = name_tag(result, name);
  std::set<int> known(model.lumen_surfaces.begin(), model.lumen_surfaces.end());
  known.insert(model.layer_top.begin(), model.layer_top.end());
  known.insert(model.exterior_surfaces.begin(), model.exterior_surfaces.end());
  known.insert(model.annular.begin(), model.annular.end());
  gmsh::vectorpair surfaces;
  gmsh::model::getEntities(surfaces, 2);
  for (auto [d, s] : surfaces)
    if (!known.count(s)) tag_entity(s, name_tag(result, caps[nearest_cap(caps, entity_centroid(2, s))].name), tag_of);
  return tag_of;
}

}  // namespace

void number_and_tag(const RawMesh& raw, const ModelEntities& model, const MesherInput& in, FsiMesh& result) {
  const Numbering numbering = number_tets(raw, result);
  const std::map<Tri, int> tag_of = face_tags(raw, model, in, result);
  for (const auto& [f, count] : numbering.face_count) {
    const bool fluid_bnd = count[0] == 1, wall_bnd = count[1] == 1;
    if (count[0] > 2 || count[1] > 2 || (count[0] == 2 && count[1] > 0) || (count[1] == 2 && count[0] > 0))
      throw NumericalError("volume meshing", NAN, "a triangle is shared by more than two tetrahedra");
    if (!fluid_bnd && !wall_bnd) continue;
    const auto it = tag_of.find(f);
    if (it == tag_of.end()) {
      const auto& x = raw.position;
      const Vector3d c = (x.at(size_t(f[0])) + x.at(size_t(f[1])) + x.at(size_t(f[2]))) / 3;
      std::ostringstream where;
      where << " (at " << c.x() << ", " << c.y() << ", " << c.z() << ")";
      throw NumericalError("face tagging", NAN, "a boundary triangle of the " + std::string(fluid_bnd ? "fluid" : "wall") +
                                                    " lies on no tagged surface" + where.str());
    }
    const std::string& name = result.face_names[size_t(it->second - 1)];
    if (name == "interface" && in.wall && !(fluid_bnd && wall_bnd))
      throw NumericalError("conformity", NAN, "an interface triangle is not shared by one fluid and one wall tetrahedron");
    if (fluid_bnd && wall_bnd && name != "interface")
      throw NumericalError("conformity", NAN, "a fluid-wall triangle is tagged " + name);
    const auto& index = numbering.index;
    result.faces.push_back({index.at(size_t(f[0])), index.at(size_t(f[1])), index.at(size_t(f[2]))});
    result.face_tag.push_back(it->second);
  }
}

}  // namespace tunica::mesh
