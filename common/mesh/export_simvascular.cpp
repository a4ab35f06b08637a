#include "mesh/export_simvascular.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <map>

#include "core/error.hpp"
#include "io/vtk_io.hpp"

namespace tunica::mesh {
using Eigen::Vector3d;

namespace {

using Key = std::array<int, 3>;
Key key_of(const std::array<int, 3>& t) {
  Key k = t;
  std::sort(k.begin(), k.end());
  return k;
}

constexpr int kFace[4][3] = {{1, 2, 3}, {0, 2, 3}, {0, 1, 3}, {0, 1, 2}};

// A boundary triangle of one volume: nodes in the volume's numbering (0-based),
// oriented out of element `element` (0-based in the volume), and its face tag.
struct BoundaryTri {
  std::array<int, 3> nodes;
  int element = 0, tag = 0;
};

data::DataArray int_array(std::vector<double> values) {
  data::DataArray a;
  a.integer = true;
  a.values = std::move(values);
  return a;
}

// A surface of the volume holding only its own points.
data::PolyData surface(const std::vector<Vector3d>& points, const std::vector<const BoundaryTri*>& tris) {
  data::PolyData p;
  std::map<int, int> local;
  for (const auto* t : tris)
    for (int v : t->nodes) local.emplace(v, 0);
  std::vector<double> node_ids, element_ids, face_ids;
  for (auto& [v, i] : local) {
    i = int(p.points.size());
    p.points.push_back(points[size_t(v)]);
    node_ids.push_back(v + 1);
  }
  for (const auto* t : tris) {
    p.triangles.push_back({local.at(t->nodes[0]), local.at(t->nodes[1]), local.at(t->nodes[2])});
    element_ids.push_back(t->element + 1);
    face_ids.push_back(t->tag);
  }
  p.point_data["GlobalNodeID"] = int_array(node_ids);
  p.cell_data["GlobalElementID"] = int_array(element_ids);
  p.cell_data["ModelFaceID"] = int_array(face_ids);
  return p;
}

}  // namespace

std::string simvascular_face_name(const std::string& name, int region) {
  if (region == 1 && name == "interface") return "wall";
  if (region == 2 && name == "interface") return "wall_inner";
  if (region == 2 && name == "exterior") return "wall_outer";
  return name;
}

std::vector<std::string> export_simvascular(const FsiMesh& mesh, const std::string& dir, OutputSet& out) {
  std::vector<std::string> written;
  for (int region : {1, 2}) {
    const std::string folder = dir + (region == 1 ? "/fluid" : "/solid");
    const std::string what = region == 1 ? "fluid" : "wall";
    // Elements and compact node numbering.
    std::vector<int> elements;
    for (size_t e = 0; e < mesh.tets.size(); ++e)
      if (mesh.region[e] == region) elements.push_back(int(e));
    if (elements.empty()) {
      if (region == 1) throw NumericalError("SimVascular export", 0, "the mesh has no fluid tetrahedra");
      continue;
    }
    std::vector<int> local(mesh.nodes.size(), -1);
    for (int e : elements)
      for (int v : mesh.tets[size_t(e)]) local[size_t(v)] = 0;
    data::UnstructuredGrid grid;
    std::vector<double> node_ids;
    for (size_t v = 0; v < mesh.nodes.size(); ++v)
      if (local[v] == 0) {
        local[v] = int(grid.points.size());
        grid.points.push_back(mesh.nodes[v]);
        node_ids.push_back(double(grid.points.size()));
      }
    std::vector<double> element_ids, region_ids;
    // Faces of the volume: count and the outward-oriented copy of the last one seen.
    std::map<Key, std::pair<int, BoundaryTri>> faces;
    for (size_t i = 0; i < elements.size(); ++i) {
      const auto& t = mesh.tets[size_t(elements[i])];
      std::array<int, 4> n;
      for (int k = 0; k < 4; ++k) n[size_t(k)] = local[size_t(t[size_t(k)])];
      grid.tetrahedra.push_back(n);
      element_ids.push_back(double(i + 1));
      region_ids.push_back(region);
      for (int k = 0; k < 4; ++k) {
        BoundaryTri b;
        b.element = int(i);
        b.nodes = {n[size_t(kFace[k][0])], n[size_t(kFace[k][1])], n[size_t(kFace[k][2])]};
        const Vector3d &a = grid.points[size_t(b.nodes[0])], &p = grid.points[size_t(n[size_t(k)])];
        const Vector3d normal = (grid.points[size_t(b.nodes[1])] - a).cross(grid.points[size_t(b.nodes[2])] - a);
        if (normal.dot(p - a) > 0) std::swap(b.nodes[1], b.nodes[2]);  // away from the opposite vertex
        auto& f = faces[key_of(b.nodes)];
        ++f.first;
        f.second = b;
      }
    }
    grid.point_data["GlobalNodeID"] = int_array(node_ids);
    grid.cell_data["GlobalElementID"] = int_array(element_ids);
    grid.cell_data["ModelRegionID"] = int_array(region_ids);

    // The tagged triangles of this volume's boundary, in FsiMesh face order.
    std::vector<BoundaryTri> boundary;
    long claimed = 0;
    for (size_t f = 0; f < mesh.faces.size(); ++f) {
      const auto& tri = mesh.faces[f];
      if (local[size_t(tri[0])] < 0 || local[size_t(tri[1])] < 0 || local[size_t(tri[2])] < 0) continue;
      const auto it = faces.find(key_of({local[size_t(tri[0])], local[size_t(tri[1])], local[size_t(tri[2])]}));
      if (it == faces.end()) continue;  // nodes of this volume, but no face of it
      if (it->second.first != 1)
        throw NumericalError("SimVascular export", double(f),
                             "tagged triangle " + std::to_string(f) + " lies inside the " + what + " volume");
      BoundaryTri b = it->second.second;
      b.tag = mesh.face_tag[f];
      boundary.push_back(b);
      ++claimed;
    }
    long total = 0;
    for (const auto& [k, f] : faces) total += f.first == 1;
    if (claimed != total)
      throw NumericalError("SimVascular export", double(total - claimed),
                           std::to_string(total - claimed) + " boundary triangles of the " + what +
                               " volume carry no face tag");

    io::write_vtu(out.add(folder + "/mesh-complete.mesh.vtu"), grid);
    written.push_back(folder + "/mesh-complete.mesh.vtu");
    std::vector<const BoundaryTri*> all;
    for (const auto& b : boundary) all.push_back(&b);
    io::write_vtp(out.add(folder + "/mesh-complete.exterior.vtp"), surface(grid.points, all));
    written.push_back(folder + "/mesh-complete.exterior.vtp");
    for (size_t i = 0; i < mesh.face_names.size(); ++i) {
      std::vector<const BoundaryTri*> tris;
      for (const auto& b : boundary)
        if (b.tag == int(i) + 1) tris.push_back(&b);
      if (tris.empty()) continue;
      const std::string name = simvascular_face_name(mesh.face_names[i], region);
      const auto poly = surface(grid.points, tris);
      const std::string file = folder + "/mesh-surfaces/" + name + ".vtp";
      io::write_vtp(out.add(file), poly);
      written.push_back(file);
      if (region == 1 && name == "wall") {
        io::write_vtp(out.add(folder + "/walls_combined.vtp"), poly);
        written.push_back(folder + "/walls_combined.vtp");
      }
    }
  }
  return written;
}

std::vector<std::string> export_simvascular(const FsiMesh& mesh, const std::string& dir) {
  OutputSet out;
  auto files = export_simvascular(mesh, dir, out);
  out.commit();
  return files;
}

}  // namespace tunica::mesh
