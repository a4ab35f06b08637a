#include "report/figures.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <set>

#include "core/constants.hpp"
#include "mesh/tet_primitives.hpp"

namespace tunica::report {

using Eigen::Vector3d;
using Segment = std::array<Vector3d, 2>;

namespace {

const data::DataArray* find_array(const data::DataArrays& arrays, const std::string& name, size_t tuples) {
  const auto it = arrays.find(name);
  if (it == arrays.end() || it->second.values.size() != tuples * size_t(it->second.components)) return nullptr;
  return &it->second;
}

// A triangle's cell tuple: VTK numbers a polydata's lines before its polygons.
double triangle_cell_value(const data::PolyData& p, const data::DataArray& a, size_t t) {
  return a.values[(p.lines.size() + t) * size_t(a.components)];
}

// A field that hardly varies (a straight tube's radius) shown as one
// colour, mid-bar, with 5 % either side, not its round-off stretched over
// the bar.
void widen_narrow_range(io::SurfaceScene& scene) {
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  auto add = [&](double v) {
    if (std::isfinite(v)) lo = std::min(lo, v), hi = std::max(hi, v);
  };
  for (double v : scene.values) add(v);
  for (const auto& s : scene.segments) add(s.value);
  if (!(hi >= lo) || hi - lo > 0.01 * std::max(std::abs(lo), std::abs(hi))) return;
  const double mid = 0.5 * (lo + hi), half = std::max(0.05 * std::abs(mid), 1e-12);
  scene.lo = mid - half, scene.hi = mid + half;
}

}  // namespace

std::vector<Segment> face_rims(const data::PolyData& surface, const std::string& cell_array) {
  const data::DataArray* ids =
      find_array(surface.cell_data, cell_array, surface.lines.size() + surface.triangles.size());
  std::map<std::pair<int, int>, std::vector<double>> sides;  // edge -> its triangles' ids
  for (size_t t = 0; t < surface.triangles.size(); ++t) {
    const auto& tri = surface.triangles[t];
    const double id = ids ? triangle_cell_value(surface, *ids, t) : 0;
    for (int j = 0; j < 3; ++j) sides[std::minmax(tri[size_t(j)], tri[size_t((j + 1) % 3)])].push_back(id);
  }
  std::vector<Segment> rims;
  for (const auto& [e, id] : sides)
    if (id.size() != 2 || id[0] != id[1]) rims.push_back({surface.points[size_t(e.first)], surface.points[size_t(e.second)]});
  return rims;
}

io::SurfaceScene surface_figure(const data::PolyData& surface, const std::string& array) {
  io::SurfaceScene scene;
  scene.points = surface.points;
  scene.triangles = surface.triangles;
  const data::DataArray* a = find_array(surface.point_data, array, surface.points.size());
  scene.values.assign(surface.points.size(), std::numeric_limits<double>::quiet_NaN());
  if (a)
    for (size_t i = 0; i < surface.points.size(); ++i) scene.values[i] = a->values[i * size_t(a->components)];
  scene.outline = face_rims(surface, "ModelFaceID");
  scene.label = a ? array + " (cm)" : "";
  widen_narrow_range(scene);
  return scene;
}

io::SurfaceScene centerline_figure(const data::PolyData& centerlines, const data::PolyData& surface) {
  io::SurfaceScene scene;
  const data::DataArray* r =
      find_array(centerlines.point_data, "MaximumInscribedSphereRadius", centerlines.points.size());
  for (const auto& line : centerlines.lines)
    for (size_t k = 0; k + 1 < line.size(); ++k) {
      const size_t a = size_t(line[k]), b = size_t(line[k + 1]);
      const double value = r ? 0.5 * (r->values[a] + r->values[b]) : std::numeric_limits<double>::quiet_NaN();
      scene.segments.push_back({centerlines.points[a], centerlines.points[b], value});
    }
  scene.segment_width = 3;
  scene.outline = face_rims(surface, "ModelFaceID");
  for (const auto& s : scene.outline) scene.points.push_back(s[0]), scene.points.push_back(s[1]);  // the view's extent
  scene.label = "radius (cm)";
  widen_narrow_range(scene);
  return scene;
}

io::SurfaceScene mesh_surface_figure(const data::PolyData& faces) {
  io::SurfaceScene scene;
  scene.points = faces.points;
  scene.triangles = faces.triangles;
  const data::DataArray* tag = find_array(faces.cell_data, "FaceTag", faces.lines.size() + faces.triangles.size());
  for (size_t t = 0; t < faces.triangles.size(); ++t)
    scene.values.push_back(tag ? triangle_cell_value(faces, *tag, t) : std::numeric_limits<double>::quiet_NaN());
  std::set<std::pair<int, int>> edges;
  for (const auto& tri : faces.triangles)
    for (int j = 0; j < 3; ++j) edges.insert(std::minmax(tri[size_t(j)], tri[size_t((j + 1) % 3)]));
  // Depth-tested strokes (an outline would show the hidden side's edges too).
  for (const auto& [a, b] : edges)
    scene.segments.push_back({faces.points[size_t(a)], faces.points[size_t(b)], std::numeric_limits<double>::quiet_NaN()});
  scene.segment_width = 1;
  Eigen::AlignedBox3d box;
  for (const auto& p : faces.points) box.extend(p);
  scene.segment_depth_slack = 2e-3 * box.diagonal().norm();
  scene.lo = 1, scene.hi = std::max(2.0, *std::max_element(scene.values.begin(), scene.values.end()));
  if (!std::isfinite(scene.hi)) scene.lo = scene.hi = std::numeric_limits<double>::quiet_NaN();
  scene.label = "face tag";
  return scene;
}

io::SurfaceScene mesh_section_figure(const data::UnstructuredGrid& mesh, const Vector3d& point, const Vector3d& normal,
                                     double radius) {
  const io::PlaneSection cut = io::plane_section(mesh.tetrahedra, mesh.points, point, normal, radius);
  io::SurfaceScene scene;
  scene.triangles = cut.triangles;
  for (size_t i = 0; i < cut.edge.size(); ++i)
    scene.points.push_back((1 - cut.t[i]) * mesh.points[size_t(cut.edge[i][0])] +
                           cut.t[i] * mesh.points[size_t(cut.edge[i][1])]);
  std::map<int, double> quality;  // per cut tet
  for (int e : cut.tet_of)
    if (!quality.count(e)) {
      const auto& t = mesh.tetrahedra[size_t(e)];
      quality[e] = mesh::min_dihedral_deg(mesh.points[size_t(t[0])], mesh.points[size_t(t[1])],
                                          mesh.points[size_t(t[2])], mesh.points[size_t(t[3])]);
    }
  for (int e : cut.tet_of) scene.values.push_back(quality[e]);
  // Each tet's polygon: the edges of its triangles but the diagonal its two share.
  std::map<std::pair<int, int>, std::vector<int>> owners;
  for (size_t t = 0; t < cut.triangles.size(); ++t)
    for (int j = 0; j < 3; ++j)
      owners[std::minmax(cut.triangles[t][size_t(j)], cut.triangles[t][size_t((j + 1) % 3)])].push_back(cut.tet_of[t]);
  for (const auto& [e, tets] : owners)
    if (!(tets.size() == 2 && tets[0] == tets[1]))
      scene.outline.push_back({scene.points[size_t(e.first)], scene.points[size_t(e.second)]});
  scene.lo = 0, scene.hi = 70.53;  // 0 to the regular tetrahedron's angle
  scene.label = "min dihedral (deg)";
  return scene;
}

io::SurfaceScene fiber_figure(const data::UnstructuredGrid& fibres, int count) {
  io::SurfaceScene scene;
  scene.points = fibres.points;
  scene.triangles = io::boundary_faces(fibres.tetrahedra, fibres.points);
  scene.values.assign(scene.points.size(), std::numeric_limits<double>::quiet_NaN());
  const data::DataArray* a0 = find_array(fibres.point_data, "fiber_a0", fibres.points.size());
  const data::DataArray* ea = find_array(fibres.point_data, "e_a", fibres.points.size());
  std::vector<int> nodes;
  double area = 0;
  for (const auto& t : scene.triangles) {
    area += 0.5 * (scene.points[size_t(t[1])] - scene.points[size_t(t[0])])
                      .cross(scene.points[size_t(t[2])] - scene.points[size_t(t[0])])
                      .norm();
    nodes.insert(nodes.end(), t.begin(), t.end());
  }
  std::sort(nodes.begin(), nodes.end());
  nodes.erase(std::unique(nodes.begin(), nodes.end()), nodes.end());
  if (!a0 || !ea || nodes.empty() || count <= 0) return scene;
  // Every stride-th boundary node (in id order: the same nodes each run), a
  // stroke as long as their spacing on the surface.
  const size_t stride = std::max<size_t>(1, nodes.size() / size_t(count));
  const double length = 0.8 * std::sqrt(area / double((nodes.size() + stride - 1) / stride));
  auto vec = [](const data::DataArray& a, size_t i) { return Vector3d(a.values[3 * i], a.values[3 * i + 1], a.values[3 * i + 2]); };
  for (size_t k = 0; k < nodes.size(); k += stride) {
    const size_t i = size_t(nodes[k]);
    const Vector3d f = vec(*a0, i).normalized(), axis = vec(*ea, i).normalized();
    if (!f.allFinite() || !axis.allFinite()) continue;
    const double theta = std::acos(std::min(1.0, std::abs(f.dot(axis)))) * 180 / kPi;
    scene.segments.push_back({fibres.points[i] - 0.5 * length * f, fibres.points[i] + 0.5 * length * f, theta});
  }
  scene.segment_width = 2;
  scene.segment_depth_slack = 0.5 * length;
  scene.lo = 0, scene.hi = 90;
  scene.label = "fibre angle to axis (deg)";
  return scene;
}

}  // namespace tunica::report
