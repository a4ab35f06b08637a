#include "mesh/input_surfaces.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <sstream>

#include "core/error.hpp"
#include "geometry/surface_ops.hpp"

namespace tunica::mesh {

using Eigen::Vector3d;

namespace {

// Every edge of a closed surface is shared by exactly two triangles.
void check_closed(const data::PolyData& s, const std::string& file) {
  std::map<std::pair<int, int>, int> edges;
  for (const auto& t : s.triangles)
    for (int k = 0; k < 3; ++k) {
      const int a = t[size_t(k)], b = t[size_t((k + 1) % 3)];
      ++edges[{std::min(a, b), std::max(a, b)}];
    }
  for (const auto& [e, n] : edges)
    if (n != 2) {
      std::ostringstream m;
      m << "the surface is not closed: edge (" << e.first << ", " << e.second << ") belongs to " << n
        << " triangle(s)";
      throw InputError(file, "edge " + std::to_string(e.first) + "-" + std::to_string(e.second), m.str());
    }
}

// Manifold, one piece, no self-intersection (CGAL): gmsh would fail on such a
// surface later with a message that names neither the file nor the problem.
void check_valid(const data::PolyData& s, const std::string& file) {
  std::string problems;
  try {
    problems = geometry::check_surface(s).problems();
  } catch (const NumericalError& e) {
    problems = e.what();
  }
  if (!problems.empty()) throw InputError(file, "surface", problems);
}


// ModelFaceID of every triangle, each one named in the faces file.
std::vector<int> face_ids(const data::PolyData& s, const std::vector<SurfaceFace>& faces, const std::string& file) {
  const auto it = s.cell_data.find("ModelFaceID");
  if (it == s.cell_data.end()) throw InputError(file, "cell data", "no ModelFaceID array");
  const size_t skip = s.lines.size();
  std::vector<int> ids;
  std::set<int> known;
  for (const auto& f : faces) known.insert(f.id);
  for (size_t i = 0; i < s.triangles.size(); ++i) {
    const int id = int(it->second.values.at(skip + i));
    if (!known.count(id))
      throw InputError(file, "triangle " + std::to_string(i),
                       "ModelFaceID " + std::to_string(id) + " is not named in the faces file");
    ids.push_back(id);
  }
  return ids;
}

}  // namespace

const SurfaceFace* find_face(const std::vector<SurfaceFace>& faces, const std::string& name) {
  for (const auto& f : faces)
    if (f.name == name) return &f;
  return nullptr;
}

double enclosed_volume(const data::PolyData& s) {
  double v = 0;
  for (const auto& t : s.triangles)
    v += s.points[size_t(t[0])].dot(s.points[size_t(t[1])].cross(s.points[size_t(t[2])])) / 6.0;
  return v;
}

InputSurfaces check_input_surfaces(const data::PolyData& lumen, const std::vector<SurfaceFace>& lumen_faces,
                                   const std::string& lumen_file, const data::PolyData& exterior,
                                   const std::vector<SurfaceFace>& exterior_faces, const std::string& exterior_file,
                                   bool wall) {
  check_closed(lumen, lumen_file);
  check_valid(lumen, lumen_file);
  InputSurfaces in;
  in.lumen_ids = face_ids(lumen, lumen_faces, lumen_file);
  in.lumen_wall = find_face(lumen_faces, "wall");
  if (!in.lumen_wall) throw InputError(lumen_file + " (faces.json)", "faces", "no face named wall");
  std::vector<SurfaceFace>& caps = in.caps;
  for (const auto& f : lumen_faces)
    if (f.name != "wall") {
      if (!f.cap) throw InputError(lumen_file + " (faces.json)", "face " + f.name, "cap " + f.name + " has no center/normal/radius");
      caps.push_back(f);
    }
  if (!find_face(caps, "inlet")) throw InputError(lumen_file + " (faces.json)", "faces", "no cap named inlet");
  if (wall) {
    check_closed(exterior, exterior_file);
    in.exterior_ids = face_ids(exterior, exterior_faces, exterior_file);
    if (!find_face(exterior_faces, "wall"))
      throw InputError(exterior_file + " (faces.json)", "faces", "no face named wall");
    for (const auto& c : caps)
      if (!find_face(exterior_faces, c.name))
        throw InputError(exterior_file + " (faces.json)", "face " + c.name,
                         "the exterior has no cap " + c.name + " matching the lumen's");
    check_valid(exterior, exterior_file);
    // The wall lies between the two: every lumen vertex inside the exterior
    // (rim vertices lie on the shared cap planes, which counts as inside).
    std::vector<Vector3d> off_caps;  // vertices on a cap plane are on the exterior's cap: no test
    std::vector<size_t> vertex_of;
    for (size_t v = 0; v < lumen.points.size(); ++v) {
      bool on_cap = false;
      for (const auto& c : caps) on_cap = on_cap || std::abs((lumen.points[v] - c.center).dot(c.normal)) < 1e-6 * c.radius;
      if (!on_cap) off_caps.push_back(lumen.points[v]), vertex_of.push_back(v);
    }
    const auto outside = geometry::points_outside(exterior, off_caps);
    if (!outside.empty()) {
      const Vector3d& x = off_caps[outside.front()];
      std::ostringstream where;
      where << "lumen vertex " << vertex_of[outside.front()] << " at (" << x.x() << ", " << x.y() << ", " << x.z() << ")";
      throw InputError(exterior_file, "wall", "the exterior does not enclose the lumen: " +
                                                  std::to_string(outside.size()) + " lumen vertices outside, first " +
                                                  where.str());
    }
  }
  return in;
}

}  // namespace tunica::mesh
