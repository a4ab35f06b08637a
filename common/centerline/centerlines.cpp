#include "centerline/centerlines.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <fstream>
#include <functional>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <numeric>
#include <queue>

#include "centerline/voronoi.hpp"
#include "core/error.hpp"
#include "core/progress.hpp"

namespace tunica::centerline {
namespace {

nlohmann::json load_faces(const std::string& faces_json) {
  std::ifstream in(faces_json);
  if (!in) throw InputError(faces_json, "", "cannot open the faces file");
  try {
    auto j = nlohmann::json::parse(in);
    if (!j.contains("faces") || !j["faces"].is_array()) throw InputError(faces_json, "faces", "no 'faces' array");
    return j;
  } catch (const nlohmann::json::exception& e) {
    throw InputError(faces_json, "", std::string("not valid JSON: ") + e.what());
  }
}

Eigen::Vector3d vec3(const nlohmann::json& a) { return {a.at(0).get<double>(), a.at(1).get<double>(), a.at(2).get<double>()}; }

int find_root(std::vector<int>& parent, int i) {
  while (parent[size_t(i)] != i) i = parent[size_t(i)] = parent[size_t(parent[size_t(i)])];
  return i;
}

// Connected component (by shared vertices) of every point.
std::vector<int> point_components(const data::PolyData& s) {
  std::vector<int> parent(s.points.size());
  std::iota(parent.begin(), parent.end(), 0);
  for (const auto& t : s.triangles)
    for (int k = 1; k < 3; ++k) parent[size_t(find_root(parent, t[0]))] = find_root(parent, t[k]);
  for (size_t i = 0; i < parent.size(); ++i) parent[i] = find_root(parent, int(i));
  return parent;
}

// Arc length of a polyline at each point.
std::vector<double> abscissa(const std::vector<Eigen::Vector3d>& p) {
  std::vector<double> s(p.size(), 0.0);
  for (size_t i = 1; i < p.size(); ++i) s[i] = s[i - 1] + (p[i] - p[i - 1]).norm();
  return s;
}

// Resamples (p, r) by arc length with a spacing of `fraction` x the local
// radius, both ends kept; positions and radii are interpolated linearly.
void resample(std::vector<Eigen::Vector3d>& p, std::vector<double>& r, double fraction) {
  const auto s = abscissa(p);
  const double length = s.back();
  std::vector<Eigen::Vector3d> q{p.front()};
  std::vector<double> qr{r.front()};
  size_t seg = 0;
  double at = 0;
  while (true) {
    at += fraction * std::max(qr.back(), 1e-12 * length);
    // Stop when the end is nearer than half a step: the end point closes the line.
    if (at > length - 0.5 * fraction * r.back()) break;
    while (seg + 2 < s.size() && s[seg + 1] < at) ++seg;
    const double h = s[seg + 1] - s[seg], t = h > 0 ? (at - s[seg]) / h : 0.0;
    q.push_back((1 - t) * p[seg] + t * p[seg + 1]);
    qr.push_back((1 - t) * r[seg] + t * r[seg + 1]);
  }
  q.push_back(p.back());
  qr.push_back(r.back());
  p = std::move(q);
  r = std::move(qr);
}

}  // namespace

void check_closed(const data::PolyData& surface, const std::string& file) {
  if (surface.triangles.empty()) throw InputError(file, "triangles", "the surface has no triangles");
  std::map<std::pair<int, int>, int> uses;
  for (const auto& t : surface.triangles)
    for (int k = 0; k < 3; ++k) {
      const int a = t[size_t(k)], b = t[size_t((k + 1) % 3)];
      ++uses[{std::min(a, b), std::max(a, b)}];
    }
  size_t open = 0, nonmanifold = 0;
  std::pair<int, int> example{-1, -1};
  for (const auto& [e, n] : uses) {
    if (n == 1 && open++ == 0) example = e;
    if (n > 2) ++nonmanifold;
  }
  if (open)
    throw InputError(file, "triangles", "the surface is not closed: " + std::to_string(open) +
                                            " boundary edges (e.g. between points " + std::to_string(example.first) +
                                            " and " + std::to_string(example.second) + ")");
  if (nonmanifold)
    throw InputError(file, "triangles", "the surface is not manifold: " + std::to_string(nonmanifold) +
                                            " edges shared by more than two triangles");
}

std::vector<std::string> outlet_names(const std::string& faces_json) {
  std::vector<std::string> names;
  const auto faces = load_faces(faces_json);  // kept alive: the loop reads into it
  for (const auto& f : faces["faces"]) {
    const auto n = f.value("name", std::string());
    if (n.rfind("outlet", 0) == 0) names.push_back(n);
  }
  return names;
}

std::vector<Cap> read_caps(const std::string& faces_json, const data::PolyData& surface,
                           const std::vector<std::string>& names) {
  const auto faces = load_faces(faces_json)["faces"];
  const auto ids = surface.cell_data.find("ModelFaceID");
  if (ids == surface.cell_data.end())
    throw InputError(faces_json, "ModelFaceID", "the surface has no cell data ModelFaceID to locate the caps");
  std::vector<Cap> caps;
  for (const auto& name : names) {
    const auto f = std::find_if(faces.begin(), faces.end(), [&](const auto& x) { return x.value("name", "") == name; });
    if (f == faces.end()) {
      std::string known;
      for (const auto& x : faces) known += (known.empty() ? "" : ", ") + x.value("name", std::string("?"));
      throw InputError(faces_json, "faces", "no cap named '" + name + "' (faces: " + known + ")");
    }
    Cap c;
    c.name = name;
    c.id = f->value("id", 0);
    // The cap's points: centroid, area-weighted normal and mean rim distance
    // stand in for whatever faces.json does not give.
    std::vector<int> pts;
    Eigen::Vector3d area_normal = Eigen::Vector3d::Zero();
    const size_t lines = surface.lines.size();  // cell data: lines first, then triangles
    for (size_t t = 0; t < surface.triangles.size(); ++t)
      if (int(ids->second.values.at(lines + t)) == c.id) {
        const auto& tri = surface.triangles[t];
        for (int v : tri) pts.push_back(v);
        const auto &a = surface.points[size_t(tri[0])], &b = surface.points[size_t(tri[1])],
                   &d = surface.points[size_t(tri[2])];
        area_normal += (b - a).cross(d - a);
      }
    if (pts.empty()) throw InputError(faces_json, "face " + name, "the surface has no triangle with ModelFaceID " + std::to_string(c.id));
    std::sort(pts.begin(), pts.end());
    pts.erase(std::unique(pts.begin(), pts.end()), pts.end());
    Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
    for (int v : pts) centroid += surface.points[size_t(v)] / double(pts.size());
    c.center = f->contains("center") ? vec3((*f)["center"]) : centroid;
    c.normal = f->contains("normal") ? vec3((*f)["normal"]).normalized() : area_normal.normalized();
    double rim = 0;
    for (int v : pts) rim = std::max(rim, (surface.points[size_t(v)] - c.center).norm());
    c.radius = f->contains("radius") ? (*f)["radius"].get<double>() : rim;
    caps.push_back(c);
  }
  return caps;
}

int seed_vertex(const VoronoiDiagram& v, const Cap& c) {
  // Inward normal: Voronoi vertices exist only inside, so the side of the cap
  // plane holding most of those within one cap radius is the inside (the
  // faces file's normal is not trusted for its sign).
  long balance = 0;
  for (const auto& x : v.vertices)
    if ((x - c.center).squaredNorm() < c.radius * c.radius) balance += (x - c.center).dot(c.normal) < 0 ? 1 : -1;
  const Eigen::Vector3d inward = balance >= 0 ? -c.normal : c.normal;
  // The target is one cap radius inside along the normal, not the cap centre:
  // next to a flat cap the medial axis is the cone R = distance to the plane,
  // so the sphere of radius >= R/2 nearest the centre sits half a radius off
  // the axis (measured: a 26 % r detour at each end of the straight tube).
  // One radius in, the cone closes on the axis. Spheres below half the cap
  // radius are near the rim or the wall, not on the axis.
  const Eigen::Vector3d target = c.center + c.radius * inward;
  int best = -1;
  double dist = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < v.vertices.size(); ++i)
    if (v.radii[i] >= 0.5 * c.radius && (v.vertices[i] - target).squaredNorm() < dist)
      dist = (v.vertices[i] - target).squaredNorm(), best = int(i);
  if (best < 0)
    throw NumericalError("seed", c.radius, "no Voronoi vertex with radius >= half the radius of cap '" + c.name + "'",
                         "check the cap's radius in the faces file");
  return best;
}

EikonalSolution solve_eikonal(const VoronoiDiagram& v, int source) {
  // Dijkstra: a monotone graph approximation of |grad T| = 1/R, edge cost =
  // length / mean end radius; tests/centerline measure its error.
  const size_t n = v.vertices.size();
  std::vector<std::vector<std::pair<int, double>>> adjacency(n);
  for (const auto& e : v.edges) {
    const double cost = (v.vertices[size_t(e[0])] - v.vertices[size_t(e[1])]).norm() /
                        (0.5 * (v.radii[size_t(e[0])] + v.radii[size_t(e[1])]));
    adjacency[size_t(e[0])].push_back({e[1], cost});
    adjacency[size_t(e[1])].push_back({e[0], cost});
  }
  EikonalSolution s;
  s.time.assign(n, std::numeric_limits<double>::infinity());
  s.previous.assign(n, -1);
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> queue;
  s.time[size_t(source)] = 0;
  queue.push({0.0, source});
  while (!queue.empty()) {
    const auto [t, i] = queue.top();
    queue.pop();
    if (t > s.time[size_t(i)]) continue;
    for (const auto& [j, c] : adjacency[size_t(i)])
      if (t + c < s.time[size_t(j)]) s.time[size_t(j)] = t + c, s.previous[size_t(j)] = i, queue.push({t + c, j});
  }
  return s;
}

CenterlineResult extract_centerlines(const data::PolyData& surface, const Cap& inlet,
                                     const std::vector<Cap>& outlets, const CenterlineOptions& options,
                                     const std::string& file) {
  if (outlets.empty()) throw InputError(file, "caps", "no outlet cap to extract a centerline to");
  check_closed(surface, file);
  if (!(options.step > 0 && options.step <= 2)) throw InputError(file, "--step", "the step must be in (0, 2] (fraction of the radius)");
  // A cap on another connected piece of surface can never be reached: say so
  // as bad input rather than as a numerical failure.
  const auto component = point_components(surface);
  auto component_of = [&](const Cap& c) {
    const size_t lines = surface.lines.size();
    const auto& ids = surface.cell_data.at("ModelFaceID").values;
    for (size_t t = 0; t < surface.triangles.size(); ++t)
      if (int(ids[lines + t]) == c.id) return component[size_t(surface.triangles[t][0])];
    return -1;
  };
  const int inlet_component = component_of(inlet);
  for (const auto& o : outlets)
    if (component_of(o) != inlet_component)
      throw InputError(file, "cap " + o.name, "outlet '" + o.name + "' is on a part of the surface not connected to '" + inlet.name + "': unreachable");

  Progress progress("voronoi diagram and eikonal", 2);
  const VoronoiDiagram v = internal_voronoi(surface);
  progress.step();
  const size_t n = v.vertices.size();
  if (n == 0) throw NumericalError("voronoi", NAN, "no Delaunay circumcentre lies inside the surface " + file);

  const int source = seed_vertex(v, inlet);
  const auto eikonal = solve_eikonal(v, source);
  const auto& T = eikonal.time;
  const auto& previous = eikonal.previous;
  progress.step();
  progress.done();

  CenterlineResult result;
  result.voronoi_vertices = n;
  result.voronoi_edges = v.edges.size();
  for (const auto& o : outlets) {
    const int target = seed_vertex(v, o);
    if (!std::isfinite(T[size_t(target)]))
      throw NumericalError("backtracking", NAN, "outlet '" + o.name + "' is unreachable from '" + inlet.name + "' on the Voronoi graph",
                           "the surface may pinch off between them");
    if (target == source)
      throw NumericalError("backtracking", 0, "outlet '" + o.name + "' and '" + inlet.name + "' have the same seed",
                           "the caps are too close for a centerline");
    // Backtrack along the predecessor tree (steepest descent of T on the
    // graph), then run inlet -> outlet. The cap centres close both ends: they
    // lie on the cap planes, so each line runs from cap centre to cap centre.
    Centerline line;
    line.outlet = o.name;
    for (int i = target; i >= 0; i = previous[size_t(i)]) {
      line.points.push_back(v.vertices[size_t(i)]);
      line.radii.push_back(v.radii[size_t(i)]);
    }
    std::reverse(line.points.begin(), line.points.end());
    std::reverse(line.radii.begin(), line.radii.end());
    line.points.insert(line.points.begin(), inlet.center);
    line.radii.insert(line.radii.begin(), inlet.radius);
    line.points.push_back(o.center);
    line.radii.push_back(o.radius);
    result.raw_length.push_back(abscissa(line.points).back());
    result.travel_time.push_back(T[size_t(target)]);

    // Smoothing at a fixed fine spacing (0.05 R) so that its reach does not
    // depend on --step: each pass is the [1/4 1/2 1/4] average, ends fixed;
    // it removes the zig-zag of the graph path, shrinking a bend of radius
    // rho by only about passes * (0.05 R)^2 / (4 rho).
    resample(line.points, line.radii, 0.05);
    for (int pass = 0; pass < options.smoothing_passes; ++pass) {
      auto p = line.points;
      for (size_t i = 1; i + 1 < p.size(); ++i)
        p[i] = 0.25 * line.points[i - 1] + 0.5 * line.points[i] + 0.25 * line.points[i + 1];
      line.points = std::move(p);
    }
    resample(line.points, line.radii, options.step);
    if (line.points.size() < 3 || abscissa(line.points).back() <= 0)
      throw NumericalError("resampling", double(line.points.size()),
                           "the centerline to '" + o.name + "' has fewer than 3 points", "decrease --step");
    result.lines.push_back(std::move(line));
  }
  return result;
}

data::PolyData centerlines_polydata(const std::vector<Centerline>& lines) {
  data::PolyData poly;
  auto& radius = poly.point_data["MaximumInscribedSphereRadius"];
  auto& s = poly.point_data["Abscissa"];
  auto& tangent = poly.point_data["Tangent"];
  tangent.components = 3;
  auto& id = poly.cell_data["CenterlineId"];
  id.integer = true;
  auto& names = poly.field_data["OutletNames"];
  for (size_t k = 0; k < lines.size(); ++k) {
    const auto& l = lines[k];
    const auto a = abscissa(l.points);
    std::vector<int> cell;
    for (size_t i = 0; i < l.points.size(); ++i) {
      // Central differences inside, one-sided at the ends: flow direction.
      const size_t lo = i == 0 ? 0 : i - 1, hi = std::min(i + 1, l.points.size() - 1);
      const Eigen::Vector3d t = (l.points[hi] - l.points[lo]).normalized();
      cell.push_back(int(poly.points.size()));
      poly.points.push_back(l.points[i]);
      radius.values.push_back(l.radii[i]);
      s.values.push_back(a[i]);
      tangent.values.insert(tangent.values.end(), {t.x(), t.y(), t.z()});
    }
    poly.lines.push_back(std::move(cell));
    id.values.push_back(double(k));
    names.push_back(l.outlet);
  }
  return poly;
}

void add_branch_split(data::PolyData& poly, const BranchSplit& split) {
  auto& group = poly.point_data["GroupIds"];
  auto& blank = poly.point_data["Blanking"];
  auto& tract = poly.point_data["TractIds"];
  group.integer = blank.integer = tract.integer = true;
  for (size_t k = 0; k < poly.lines.size(); ++k)
    for (size_t i = 0; i < poly.lines[k].size(); ++i) {
      group.values.push_back(split.group[k][i]);
      blank.values.push_back(split.blanking[k][i]);
      tract.values.push_back(split.tract[k][i]);
    }
}

CenterlineSettings read_centerline_settings(const ConfigNode& section, CenterlineSettings s) {
  section.allow_only({"surface", "step", "smoothing", "split"});
  s.surface = section.choice("surface", {"exterior", "lumen"}, s.surface);
  s.options.step = section.number("step", s.options.step);
  if (!(s.options.step > 0)) throw InputError(section.file(), "key " + section.key_path("step"), "must be > 0");
  s.options.smoothing_passes = int(section.integer("smoothing", s.options.smoothing_passes));
  if (s.options.smoothing_passes < 0)
    throw InputError(section.file(), "key " + section.key_path("smoothing"), "must be >= 0");
  s.split = section.flag("split", s.split);
  return s;
}

}  // namespace tunica::centerline
