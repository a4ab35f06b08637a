#include "mesh/fsi_mesh.hpp"

#include <gmsh.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>

#include "core/atomic_output.hpp"
#include "core/error.hpp"
#include "core/gmsh_session.hpp"
#include "core/progress.hpp"
#include "io/vtk_io.hpp"
#include "mesh/quality.hpp"

namespace tunica::mesh {

using Eigen::Vector3d;

namespace {

Vector3d vec(const nlohmann::json& a) { return {a.at(0).get<double>(), a.at(1).get<double>(), a.at(2).get<double>()}; }

}  // namespace

std::vector<SurfaceFace> read_faces(const std::string& faces_json) {
  std::ifstream in(faces_json);
  if (!in) throw InputError(faces_json, "", "cannot open the faces file");
  nlohmann::json j;
  try {
    in >> j;
  } catch (const std::exception& e) {
    throw InputError(faces_json, "", std::string("not JSON: ") + e.what());
  }
  std::vector<SurfaceFace> faces;
  if (!j.contains("faces") || !j["faces"].is_array()) throw InputError(faces_json, "faces", "no faces array");
  for (size_t i = 0; i < j["faces"].size(); ++i) {
    const auto& r = j["faces"][i];
    const std::string rec = "faces[" + std::to_string(i) + "]";
    SurfaceFace f;
    try {
      f.id = r.at("id").get<int>();
      f.name = r.value("name", "");
      if (r.contains("center")) {
        f.cap = true;
        f.center = vec(r.at("center"));
        f.normal = vec(r.at("normal")).normalized();
        f.radius = r.at("radius").get<double>();
      }
    } catch (const std::exception& e) {
      throw InputError(faces_json, rec, std::string("malformed face: ") + e.what());
    }
    if (f.name.empty()) throw InputError(faces_json, rec, "face " + std::to_string(f.id) + " has no name");
    if (f.cap && !(f.radius > 0)) throw InputError(faces_json, rec, "cap " + f.name + " has no positive radius");
    faces.push_back(f);
  }
  return faces;
}

// The cap whose plane and disk are nearest to `p` (distance to the plane plus
// the excess over the radius).
size_t nearest_cap(const std::vector<SurfaceFace>& caps, const Vector3d& p, double* distance) {
  size_t best = 0;
  double bd = INFINITY, b_ratio = INFINITY;
  for (size_t k = 0; k < caps.size(); ++k) {
    const Vector3d d = p - caps[k].center;
    const double axial = std::abs(d.dot(caps[k].normal));
    const double radial = (d - d.dot(caps[k].normal) * caps[k].normal).norm();
    const double score = axial + std::max(0.0, radial - 1.5 * caps[k].radius);
    // Two coplanar caps side by side both score 0 between them (an outlet's
    // exterior rim within 1.5 radii of its neighbour's centre): the one the
    // point is nearer in radii wins.
    const double ratio = radial / caps[k].radius;
    if (score < bd || (score == bd && ratio < b_ratio)) bd = score, best = k, b_ratio = ratio;
  }
  if (distance) *distance = bd;
  return best;
}

void write_msh(const std::string& file, const FsiMesh& mesh) {
  core::GmshSession session;
  try {
    gmsh::model::add("tunica-mesh");
    // Volume entities: 1 the fluid, 2 the wall or 2 + l its tissue layer l.
    const bool layered = !mesh.tissue_layers.empty();
    auto entity = [&](size_t e) { return mesh.region[e] == 1 ? 1 : layered ? 2 + mesh.tissue_layer[e] : 2; };
    const int entities = std::count(mesh.region.begin(), mesh.region.end(), 2) == 0 ? 1
                         : layered ? 1 + int(mesh.tissue_layers.size())
                                   : 2;
    for (int v = 1; v <= entities; ++v) gmsh::model::addDiscreteEntity(3, v);
    std::vector<int> owner(mesh.nodes.size(), entities + 1);  // the lowest entity using a node
    for (size_t e = 0; e < mesh.tets.size(); ++e)
      for (int n : mesh.tets[e]) owner[size_t(n)] = std::min(owner[size_t(n)], entity(e));
    for (int v = 1; v <= entities; ++v) {
      std::vector<size_t> tags;
      std::vector<double> xyz;
      for (size_t n = 0; n < mesh.nodes.size(); ++n)
        if (owner[n] == v) {
          tags.push_back(n + 1);
          for (int k = 0; k < 3; ++k) xyz.push_back(mesh.nodes[n][k]);
        }
      gmsh::model::mesh::addNodes(3, v, tags, xyz);
      std::vector<size_t> conn;
      for (size_t e = 0; e < mesh.tets.size(); ++e)
        if (entity(e) == v)
          for (int n : mesh.tets[e]) conn.push_back(size_t(n) + 1);
      gmsh::model::mesh::addElementsByType(v, 4, {}, conn);
      const std::string name = v == 1 ? "fluid" : layered ? "wall_" + mesh.tissue_layers[size_t(v - 2)] : "wall";
      gmsh::model::setPhysicalName(3, gmsh::model::addPhysicalGroup(3, {v}, v), name);
    }
    for (size_t i = 0; i < mesh.face_names.size(); ++i) {
      const int tag = int(i) + 1;
      gmsh::model::addDiscreteEntity(2, tag);
      std::vector<size_t> conn;
      for (size_t f = 0; f < mesh.faces.size(); ++f)
        if (mesh.face_tag[f] == tag)
          for (int n : mesh.faces[f]) conn.push_back(size_t(n) + 1);
      gmsh::model::mesh::addElementsByType(tag, 2, {}, conn);
      gmsh::model::setPhysicalName(2, gmsh::model::addPhysicalGroup(2, {tag}, tag), mesh.face_names[i]);
    }
    gmsh::option::setNumber("Mesh.MshFileVersion", 4.1);
    gmsh::option::setNumber("Mesh.Binary", 0);
    gmsh::write(file);
  } catch (const std::string& e) {
    throw NumericalError("writing " + file, NAN, e);
  }
}

namespace {
data::DataArray integer_array(const std::vector<int>& values) {
  data::DataArray a;
  a.integer = true;
  a.values.assign(values.begin(), values.end());
  return a;
}
}  // namespace

void write_vtu(const std::string& file, const FsiMesh& mesh) {
  data::UnstructuredGrid g;
  g.points = mesh.nodes;
  g.tetrahedra = mesh.tets;
  g.cell_data["Region"] = integer_array(mesh.region);
  if (!mesh.tissue_layers.empty()) g.cell_data["TissueLayer"] = integer_array(mesh.tissue_layer);
  io::write_vtu(file, g);
}

void write_faces_vtp(const std::string& file, const FsiMesh& mesh) {
  data::PolyData p;
  p.points = mesh.nodes;
  p.triangles = mesh.faces;
  p.cell_data["FaceTag"] = integer_array(mesh.face_tag);
  p.field_data["FaceNames"] = mesh.face_names;
  io::write_vtp(file, p);
}

void write_quality_json(const std::string& file, const FsiMesh& mesh) {
  nlohmann::json j = quality_report(mesh);
  j["size_min"] = mesh.min_size;
  j["boundary_layer"]["scaled_with_local_radius"] = mesh.bl_scaled;
  if (mesh.bl_scaled) j["boundary_layer"]["reference_radius"] = mesh.bl_reference_radius;
  j["local_radius"] = {{"min", mesh.min_local_radius}, {"max", mesh.max_local_radius}, {"source", mesh.radius_source}};
  if (mesh.wall_elements > 0) {
    // A Delaunay wall (where the extrusion gives up) is sized for the count
    // but does not guarantee it: say so rather than let it pass unseen.
    const auto& across = j["wall_elements_across"];
    if (across.contains("min") && across["min"].get<double>() < mesh.wall_elements) {
      const auto at = across["min_at"].get<std::vector<double>>();
      std::ostringstream where;
      where << " (" << across["under_requested"].get<long>() << " of " << across["samples"].get<long>()
            << " rays fewer, e.g. from (" << at[0] << ", " << at[1] << ", " << at[2] << "))";
      log_warning(std::to_string(mesh.wall_elements) + " elements across the wall were asked; the " +
               mesh.wall_mesh + " wall has at least " + std::to_string(across["min"].get<int>()) +
               " along the lumen normals, mean " + std::to_string(across["mean"].get<double>()) + where.str());
    }
  }
  if (!mesh.wall_mesh.empty()) j["wall_mesh"] = mesh.wall_mesh;
  if (!mesh.wall_fallback.empty()) j["wall_fallback"] = mesh.wall_fallback;
  if (mesh.bridge_tets > 0) j["bridge_tetrahedra"] = mesh.bridge_tets;
  if (mesh.wall_layers > 0) j["wall_layers"] = mesh.wall_layers;
  j["volume_mesher"] = mesh.volume_mesher;
  // What the size field foretold (mesh_forecast.hpp), beside what came.
  j["forecast"] = {{"lumen_triangles", mesh.forecast.lumen_triangles},
                   {"exterior_triangles", mesh.forecast.exterior_triangles},
                   {"extruded_wall", mesh.forecast.extruded_wall},
                   {"interface_triangles", std::lround(mesh.forecast.interface_triangles)},
                   {"fluid_tetrahedra", std::lround(mesh.forecast.fluid_tetrahedra)},
                   {"wall_tetrahedra", std::lround(mesh.forecast.wall_tetrahedra)}};
  write_text_file(file, j.dump(2) + "\n");
}

}  // namespace tunica::mesh
