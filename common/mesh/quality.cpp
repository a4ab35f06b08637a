#include "mesh/quality.hpp"
#include "core/constants.hpp"
#include "fem/tetrahedron.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <set>
#include <stdexcept>

namespace tunica::mesh {
using Eigen::Vector3d;

namespace {

using Key = std::array<int, 3>;
Key key_of(int a, int b, int c) {
  Key k{a, b, c};
  std::sort(k.begin(), k.end());
  return k;
}

// Local faces of a tet: face i is opposite vertex i.
constexpr int kFace[4][3] = {{1, 2, 3}, {0, 2, 3}, {0, 1, 3}, {0, 1, 2}};

int tag_of_name(const FsiMesh& mesh, const std::string& name) {
  for (size_t i = 0; i < mesh.face_names.size(); ++i)
    if (mesh.face_names[i] == name) return int(i) + 1;
  return 0;
}

// Adjacency needed by the walks: tets per node, tagged faces per node, the
// tets on each side of every tagged face.
struct Topology {
  const FsiMesh& mesh;
  std::vector<std::vector<int>> node_tets, node_faces;
  std::map<Key, std::vector<int>> face_tets;  // tagged faces only
  double eps = 0;                              // length tolerance, cm

  explicit Topology(const FsiMesh& m) : mesh(m) {
    node_tets.resize(m.nodes.size());
    node_faces.resize(m.nodes.size());
    for (size_t e = 0; e < m.tets.size(); ++e)
      for (int v : m.tets[e]) node_tets[size_t(v)].push_back(int(e));
    for (size_t f = 0; f < m.faces.size(); ++f) {
      const auto& t = m.faces[f];
      for (int v : t) node_faces[size_t(v)].push_back(int(f));
      face_tets[key_of(t[0], t[1], t[2])];
    }
    for (size_t e = 0; e < m.tets.size(); ++e)
      for (const auto& lf : kFace) {
        const auto& t = m.tets[e];
        auto it = face_tets.find(key_of(t[size_t(lf[0])], t[size_t(lf[1])], t[size_t(lf[2])]));
        if (it != face_tets.end()) it->second.push_back(int(e));
      }
    Eigen::AlignedBox3d box;
    for (const auto& p : m.nodes) box.extend(p);
    eps = m.nodes.empty() ? 1e-12 : 1e-9 * std::max(box.diagonal().norm(), 1e-300);
  }
  int region(int e) const { return mesh.region.empty() ? 1 : mesh.region[size_t(e)]; }
};

// Cyrus-Beck clipping of the ray p0 + t d by tet e: the parameter interval
// [tin, tout] inside the closed tet (empty when tin > tout).
struct Interval {
  double tin = -INFINITY, tout = INFINITY;
};
Interval clip(const FsiMesh& mesh, int e, const Vector3d& p0, const Vector3d& d, double eps) {
  const auto& t = mesh.tets[size_t(e)];
  Interval iv;
  for (int i = 0; i < 4; ++i) {
    const Vector3d& xi = mesh.nodes[size_t(t[size_t(i)])];
    const Vector3d& xj = mesh.nodes[size_t(t[size_t(kFace[i][0])])];
    const Vector3d& xk = mesh.nodes[size_t(t[size_t(kFace[i][1])])];
    const Vector3d& xl = mesh.nodes[size_t(t[size_t(kFace[i][2])])];
    Vector3d m = (xk - xj).cross(xl - xj);
    const double norm = m.norm();
    if (!(norm > 0)) return {INFINITY, -INFINITY};  // degenerate face
    m /= norm;
    if (m.dot(xi - xj) > 0) m = -m;  // outward
    const double num = m.dot(xj - p0), den = m.dot(d);
    if (std::abs(den) < 1e-12) {
      if (num < -eps) return {INFINITY, -INFINITY};
      continue;
    }
    const double s = num / den;
    if (den > 0)
      iv.tout = std::min(iv.tout, s);
    else
      iv.tin = std::max(iv.tin, s);
  }
  return iv;
}

// Smallest distance from p to the face planes of tet e, positive inside.
double inside_distance(const FsiMesh& mesh, int e, const Vector3d& p) {
  const auto& t = mesh.tets[size_t(e)];
  double best = INFINITY;
  for (int i = 0; i < 4; ++i) {
    const Vector3d& xi = mesh.nodes[size_t(t[size_t(i)])];
    const Vector3d& xj = mesh.nodes[size_t(t[size_t(kFace[i][0])])];
    Vector3d m = (mesh.nodes[size_t(t[size_t(kFace[i][1])])] - xj).cross(mesh.nodes[size_t(t[size_t(kFace[i][2])])] - xj);
    if (!(m.norm() > 0)) return 0;
    m.normalize();
    if (m.dot(xi - xj) > 0) m = -m;
    best = std::min(best, m.dot(xj - p));
  }
  return best;
}

// Distance from p to triangle (a, b, c) small enough to say p lies on it.
bool on_triangle(const Vector3d& p, const Vector3d& a, const Vector3d& b, const Vector3d& c, double tol) {
  const Vector3d n = (b - a).cross(c - a);
  const double area2 = n.norm();
  if (!(area2 > 0)) return false;
  const Vector3d u = n / area2;
  if (std::abs(u.dot(p - a)) > tol) return false;
  // Barycentric coordinates, with the tolerance as a fraction of the edge length.
  const double la = (c - b).cross(p - b).dot(u), lb = (a - c).cross(p - c).dot(u), lc = (b - a).cross(p - a).dot(u);
  const double scale = std::max({(b - a).norm(), (c - b).norm(), (a - c).norm()});
  return la >= -tol * scale && lb >= -tol * scale && lc >= -tol * scale;
}

WallCrossing walk(const Topology& topo, int region, int start_node, const Vector3d& p0, const Vector3d& dir,
                  int max_steps) {
  const FsiMesh& mesh = topo.mesh;
  WallCrossing w;
  const Vector3d d = dir.normalized();
  const double eps = topo.eps;
  std::vector<int> candidates;
  if (start_node >= 0) {
    candidates = topo.node_tets[size_t(start_node)];
  } else {
    for (size_t e = 0; e < mesh.tets.size(); ++e) candidates.push_back(int(e));
  }
  double t = 0;
  int last = -1;
  for (int step = 0; step < max_steps; ++step) {
    int best = -1;
    double best_out = t + eps;
    for (int c : candidates) {
      if (topo.region(c) != region) continue;
      const Interval iv = clip(mesh, c, p0, d, eps);
      if (iv.tin <= t + eps && iv.tout > best_out) best = c, best_out = iv.tout;
    }
    if (best < 0) break;
    // Counted when the middle of the piece is inside (not on a face plane of) the tet.
    if (inside_distance(mesh, best, p0 + 0.5 * (t + best_out) * d) > eps) ++w.elements;
    ++w.steps;
    w.path.push_back(best), w.ends.push_back(best_out);
    last = best;
    t = best_out;
    // The exit point lies on a face of `best`: every tet that may continue the
    // ray shares a vertex with it.
    candidates.clear();
    for (int v : mesh.tets[size_t(best)])
      candidates.insert(candidates.end(), topo.node_tets[size_t(v)].begin(), topo.node_tets[size_t(v)].end());
    std::sort(candidates.begin(), candidates.end());
    candidates.erase(std::unique(candidates.begin(), candidates.end()), candidates.end());
  }
  if (last < 0) return w;
  w.length = t;
  // Where did it leave? On a tagged face through a vertex of the last tet.
  const Vector3d p = p0 + t * d;
  const int exterior = tag_of_name(mesh, "exterior");
  for (int v : mesh.tets[size_t(last)])
    for (int f : topo.node_faces[size_t(v)]) {
      if (mesh.face_tag[size_t(f)] != exterior) continue;
      const auto& tri = mesh.faces[size_t(f)];
      if (on_triangle(p, mesh.nodes[size_t(tri[0])], mesh.nodes[size_t(tri[1])], mesh.nodes[size_t(tri[2])], 10 * eps))
        w.reached = true;
    }
  return w;
}

std::vector<int> interface_nodes(const FsiMesh& mesh) {
  const int tag = tag_of_name(mesh, "interface");
  std::vector<int> nodes;
  for (size_t f = 0; f < mesh.faces.size(); ++f)
    if (mesh.face_tag[f] == tag) nodes.insert(nodes.end(), mesh.faces[f].begin(), mesh.faces[f].end());
  std::sort(nodes.begin(), nodes.end());
  nodes.erase(std::unique(nodes.begin(), nodes.end()), nodes.end());
  return nodes;
}

std::vector<Vector3d> normals(const Topology& topo) {
  const FsiMesh& mesh = topo.mesh;
  std::vector<Vector3d> n(mesh.nodes.size(), Vector3d::Zero());
  const int tag = tag_of_name(mesh, "interface");
  for (size_t f = 0; f < mesh.faces.size(); ++f) {
    if (mesh.face_tag[f] != tag) continue;
    const auto& tri = mesh.faces[f];
    const Vector3d& a = mesh.nodes[size_t(tri[0])];
    Vector3d m = (mesh.nodes[size_t(tri[1])] - a).cross(mesh.nodes[size_t(tri[2])] - a);  // |m| = 2 area
    // Away from the fluid tet, or toward the wall tet.
    int fluid = -1, wall = -1;
    for (int e : topo.face_tets.at(key_of(tri[0], tri[1], tri[2]))) (topo.region(e) == 1 ? fluid : wall) = e;
    const int e = fluid >= 0 ? fluid : wall;
    if (e < 0) continue;
    Vector3d centroid = Vector3d::Zero();
    for (int v : mesh.tets[size_t(e)]) centroid += mesh.nodes[size_t(v)] / 4.0;
    const double side = m.dot(centroid - a);
    if ((fluid >= 0 && side > 0) || (fluid < 0 && side < 0)) m = -m;
    for (int v : tri) n[size_t(v)] += m;
  }
  for (auto& x : n)
    if (x.norm() > 0) x.normalize();
  return n;
}

}  // namespace

double scaled_jacobian(const Vector3d& a, const Vector3d& b, const Vector3d& c, const Vector3d& d) {
  const double jacobian = (b - a).dot((c - a).cross(d - a));
  const double ab = (b - a).norm(), ac = (c - a).norm(), ad = (d - a).norm();
  const double bc = (c - b).norm(), bd = (d - b).norm(), cd = (d - c).norm();
  double product = std::max({ab * ac * ad, ab * bc * bd, ac * bc * cd, ad * bd * cd});
  product = std::max(product, std::abs(jacobian));
  if (!(product > std::numeric_limits<double>::min())) return 0;
  return std::sqrt(2.0) * jacobian / product;
}

void Histogram::add(double x) {
  if (counts.empty()) return;
  const double k = std::floor((x - lo) / width);
  const size_t bin = !(k > 0) ? 0 : std::min(counts.size() - 1, size_t(k));
  ++counts[bin];
}

nlohmann::json Histogram::to_json() const { return {{"lo", lo}, {"width", width}, {"counts", counts}}; }

RegionQuality region_quality(const std::vector<Vector3d>& nodes, const std::vector<std::array<int, 4>>& tets,
                             const std::vector<int>& region_of, int region) {
  RegionQuality q;
  q.region = region;
  std::vector<char> used(nodes.size(), 0);
  for (size_t e = 0; e < tets.size(); ++e) {
    if (region != 0 && !region_of.empty() && region_of[e] != region) continue;
    const auto& t = tets[e];
    const Vector3d &a = nodes[size_t(t[0])], &b = nodes[size_t(t[1])], &c = nodes[size_t(t[2])], &d = nodes[size_t(t[3])];
    ++q.tets;
    for (int v : t) used[size_t(v)] = 1;
    q.volume += fem::tet_volume(a, b, c, d);
    const double angle = min_dihedral_deg(a, b, c, d);
    q.min_dihedral_deg = std::min(q.min_dihedral_deg, angle);
    q.dihedral.add(angle);
    const double sj = scaled_jacobian(a, b, c, d);
    q.min_scaled_jacobian = std::min(q.min_scaled_jacobian, sj);
    q.scaled_jacobian.add(sj);
  }
  q.nodes = std::count(used.begin(), used.end(), 1);
  return q;
}

std::vector<Vector3d> interface_normals(const FsiMesh& mesh) { return normals(Topology(mesh)); }

WallCrossing walk_ray(const FsiMesh& mesh, int region, int start_node, const Vector3d& origin,
                      const Vector3d& direction, int max_steps) {
  return walk(Topology(mesh), region, start_node, origin, direction, max_steps);
}

std::vector<WallRay> interface_rays(const FsiMesh& mesh, int stride) {
  if (stride < 1) throw std::invalid_argument("interface_rays: stride must be >= 1");
  const Topology topo(mesh);
  const auto n = normals(topo);
  const auto nodes = interface_nodes(mesh);
  std::vector<WallRay> rays;
  for (size_t i = 0; i < nodes.size(); i += size_t(stride)) {
    WallRay r;
    r.node = nodes[i];
    r.direction = n[size_t(r.node)];
    if (r.direction.norm() > 0) r.crossing = walk(topo, 2, r.node, mesh.nodes[size_t(r.node)], r.direction, 100000);
    rays.push_back(std::move(r));
  }
  return rays;
}

WallAcross wall_elements_across(const FsiMesh& mesh, int stride) {
  WallAcross r;
  long total = 0;
  double length = 0;
  r.thickness_min = INFINITY;
  r.min = std::numeric_limits<int>::max();
  for (const WallRay& ray : interface_rays(mesh, stride)) {
    const int v = ray.node;
    const WallCrossing& w = ray.crossing;
    // Counted: the pieces the tets cut the ray into (a column of an extruded
    // wall runs along tet edges: its n pieces are n elements across).
    if (!w.reached || w.steps == 0) {
      ++r.rejected;
      continue;
    }
    ++r.samples;
    total += w.steps;
    length += w.length;
    if (w.steps < r.min) r.min = w.steps, r.min_at = mesh.nodes[size_t(v)];
    if (w.steps < mesh.wall_elements) {
      ++r.under_requested;
      if (r.under_at.size() < 20) r.under_at.push_back(mesh.nodes[size_t(v)]);
    }
    r.max = std::max(r.max, w.steps);
    r.thickness_min = std::min(r.thickness_min, w.length);
    r.thickness_max = std::max(r.thickness_max, w.length);
    if (r.histogram.size() <= size_t(w.steps)) r.histogram.resize(size_t(w.steps) + 1, 0);
    ++r.histogram[size_t(w.steps)];
  }
  if (r.samples > 0) {
    r.mean = double(total) / double(r.samples);
    r.thickness_mean = length / double(r.samples);
  } else {
    r.min = 0;
    r.thickness_min = 0;
  }
  return r;
}

BoundaryLayerMeasure boundary_layer_measure(const FsiMesh& mesh, int stride, double min_cos, size_t keep) {
  if (stride < 1) throw std::invalid_argument("boundary_layer_measure: stride must be >= 1");
  BoundaryLayerMeasure r;
  r.requested = mesh.heights;
  const size_t layers = mesh.heights.size();
  r.mean_steps.assign(layers, 0.0);
  r.mean_ratios.assign(layers > 0 ? layers - 1 : 0, 0.0);
  if (layers == 0) return r;
  const Topology topo(mesh);
  const auto n = normals(topo);
  // Fluid edges per node.
  std::vector<std::vector<int>> neighbours(mesh.nodes.size());
  for (size_t e = 0; e < mesh.tets.size(); ++e) {
    if (topo.region(int(e)) != 1) continue;
    for (int a : mesh.tets[e])
      for (int b : mesh.tets[e])
        if (a != b) neighbours[size_t(a)].push_back(b);
  }
  for (auto& x : neighbours) {
    std::sort(x.begin(), x.end());
    x.erase(std::unique(x.begin(), x.end()), x.end());
  }
  const auto nodes = interface_nodes(mesh);
  double deviation_sum = 0;
  for (size_t i = 0; i < nodes.size(); i += size_t(stride)) {
    const int v = nodes[i];
    const Vector3d inward = -n[size_t(v)];
    if (!(inward.norm() > 0)) {
      ++r.rejected;
      continue;
    }
    std::vector<double> steps;
    int cur = v;
    for (size_t k = 0; k < layers; ++k) {
      double best = -2;
      int next = -1;
      for (int q : neighbours[size_t(cur)]) {
        const Vector3d e = mesh.nodes[size_t(q)] - mesh.nodes[size_t(cur)];
        const double c = e.normalized().dot(inward);
        if (c > best) best = c, next = q;
      }
      if (next < 0 || best < min_cos) break;
      steps.push_back((mesh.nodes[size_t(next)] - mesh.nodes[size_t(cur)]).norm());
      cur = next;
    }
    if (steps.size() != layers) {
      ++r.rejected;
      continue;
    }
    ++r.samples;
    // A layer scaled with the local radius is compared in shape: the steps
    // against the requested heights rescaled to the measured total.
    double scale = 1;
    if (mesh.bl_scaled) {
      double total = 0, requested = 0;
      for (size_t k = 0; k < layers; ++k) total += steps[k], requested += mesh.heights[k];
      scale = total / requested;
    }
    double worst = 0;
    for (size_t k = 0; k < layers; ++k) {
      r.mean_steps[k] += steps[k];
      if (k + 1 < layers) r.mean_ratios[k] += steps[k] / steps[k + 1];
      const double dev = std::abs(steps[k] / (scale * mesh.heights[k]) - 1);
      deviation_sum += dev;
      worst = std::max(worst, dev);
    }
    r.max_relative_deviation = std::max(r.max_relative_deviation, worst);
    r.over_10_percent += worst > 0.1;
    if (r.steps.size() < keep) r.steps.push_back(steps);
  }
  if (r.samples > 0) {
    for (auto& x : r.mean_steps) x /= double(r.samples);
    for (auto& x : r.mean_ratios) x /= double(r.samples);
    r.mean_relative_deviation = deviation_sum / double(r.samples * long(layers));
  }
  return r;
}

std::vector<WorstTet> worst_tetrahedra(const FsiMesh& mesh, size_t count) {
  const auto& N = mesh.nodes;
  std::vector<std::pair<double, int>> angle;
  for (size_t e = 0; e < mesh.tets.size(); ++e) {
    const auto& t = mesh.tets[e];
    angle.push_back({min_dihedral_deg(N[size_t(t[0])], N[size_t(t[1])], N[size_t(t[2])], N[size_t(t[3])]), int(e)});
  }
  count = std::min(count, angle.size());
  std::partial_sort(angle.begin(), angle.begin() + long(count), angle.end());
  const bool marked = mesh.from_prism.size() == mesh.tets.size();
  std::vector<char> layer_node(N.size(), 0);
  std::vector<std::vector<int>> node_tags(N.size());
  if (marked)
    for (size_t e = 0; e < mesh.tets.size(); ++e)
      if (mesh.from_prism[e] && mesh.region[e] == 1)
        for (int v : mesh.tets[e]) layer_node[size_t(v)] = 1;
  for (size_t f = 0; f < mesh.faces.size(); ++f)
    for (int v : mesh.faces[f]) node_tags[size_t(v)].push_back(mesh.face_tag[f]);
  std::vector<WorstTet> worst;
  for (size_t i = 0; i < count; ++i) {
    WorstTet w;
    w.tet = angle[i].second;
    w.min_dihedral_deg = angle[i].first;
    w.region = mesh.region.empty() ? 1 : mesh.region[size_t(w.tet)];
    const bool prism = marked && mesh.from_prism[size_t(w.tet)];
    bool top = false;
    std::set<int> tags;
    for (int v : mesh.tets[size_t(w.tet)]) {
      w.centroid += N[size_t(v)] / 4.0;
      top = top || layer_node[size_t(v)];
      w.layer_nodes += layer_node[size_t(v)];
      tags.insert(node_tags[size_t(v)].begin(), node_tags[size_t(v)].end());
    }
    const auto& t = mesh.tets[size_t(w.tet)];
    for (int a = 0; a < 4; ++a)
      for (int b = 0; b < 4; ++b)
        for (int c = b + 1; c < 4; ++c) {
          if (b == a || c == a) continue;
          const Vector3d u = N[size_t(t[size_t(b)])] - N[size_t(t[size_t(a)])], v = N[size_t(t[size_t(c)])] - N[size_t(t[size_t(a)])];
          const double cosine = std::clamp(u.dot(v) / (u.norm() * v.norm()), -1.0, 1.0);
          w.min_face_angle_deg = std::min(w.min_face_angle_deg, std::acos(cosine) * 180 / kPi);
        }
    w.part = w.region == 2 ? (prism ? "wall layer" : "wall") : prism ? "layer" : top ? "layer top" : "core";
    for (int t : tags) w.touches.push_back(mesh.face_names[size_t(t - 1)]);
    worst.push_back(w);
  }
  return worst;
}

nlohmann::json quality_report(const FsiMesh& mesh, const QualityOptions& options) {
  nlohmann::json j;
  bool wall = false;
  for (int region : {1, 2}) {
    const auto q = region_quality(mesh.nodes, mesh.tets, mesh.region, region);
    if (q.tets == 0) continue;
    wall = wall || region == 2;
    auto& r = j["regions"][region == 1 ? "fluid" : "wall"];
    r["nodes"] = q.nodes;
    r["tetrahedra"] = q.tets;
    r["volume"] = q.volume;
    r["min_dihedral_deg"] = q.min_dihedral_deg;
    r["dihedral_histogram_10deg"] = q.dihedral.counts;
    r["min_scaled_jacobian"] = q.min_scaled_jacobian;
    r["scaled_jacobian_histogram"] = q.scaled_jacobian.to_json();
  }
  if (!mesh.tissue_layers.empty()) {  // each tissue layer as a region of its own
    std::vector<int> layer_of(mesh.tissue_layer.size());
    for (size_t e = 0; e < layer_of.size(); ++e) layer_of[e] = mesh.tissue_layer[e] + 1;  // 0: the fluid
    for (size_t l = 0; l < mesh.tissue_layers.size(); ++l) {
      const auto q = region_quality(mesh.nodes, mesh.tets, layer_of, int(l) + 1);
      auto& r = j["tissue_layers"][mesh.tissue_layers[l]];
      r["order"] = l;
      r["fraction"] = mesh.tissue_fractions[l];
      r["tetrahedra"] = q.tets;
      r["volume"] = q.volume;
      r["min_dihedral_deg"] = q.min_dihedral_deg;
      r["dihedral_histogram_10deg"] = q.dihedral.counts;
      r["min_scaled_jacobian"] = q.min_scaled_jacobian;
    }
  }
  if (wall) {
    const auto w = wall_elements_across(mesh, options.wall_stride);
    const std::string every = options.wall_stride == 1 ? "every interface node"
                                                        : "every " + std::to_string(options.wall_stride) +
                                                              "-th interface node";
    j["wall_elements_across"] = {{"sampling", every + ", ray along the outward lumen normal"},
                                 {"samples", w.samples},
                                 {"rejected", w.rejected},
                                 {"min", w.min},
                                 {"mean", w.mean},
                                 {"max", w.max},
                                 {"histogram", w.histogram},
                                 {"thickness_min", w.thickness_min},
                                 {"thickness_mean", w.thickness_mean},
                                 {"thickness_max", w.thickness_max}};
    auto& across = j["wall_elements_across"];
    if (w.samples > 0) across["min_at"] = {w.min_at.x(), w.min_at.y(), w.min_at.z()};
    if (mesh.wall_elements > 0) {
      across["requested"] = mesh.wall_elements;
      across["under_requested"] = w.under_requested;
      auto& at = across["under_requested_at"] = nlohmann::json::array();
      for (const auto& x : w.under_at) at.push_back({x.x(), x.y(), x.z()});
    }
  }
  const auto bl = boundary_layer_measure(mesh, options.bl_stride, options.bl_min_cos);
  j["boundary_layer"] = {{"layers", mesh.heights.size()},
                         {"heights_wall_first", mesh.heights},
                         {"thickness", mesh.bl_thickness},
                         {"prisms_split", mesh.prisms},
                         {"measured",
                          {{"samples", bl.samples},
                           {"rejected", bl.rejected},
                           {"min_cos", options.bl_min_cos},
                           {"mean_steps_wall_first", bl.mean_steps},
                           {"mean_ratios", bl.mean_ratios},
                           {"mean_relative_deviation", bl.mean_relative_deviation},
                           {"max_relative_deviation", bl.max_relative_deviation},
                           {"samples_over_10_percent", bl.over_10_percent}}}};
  j["size"] = mesh.size;
  auto& worst = j["worst_tetrahedra"] = nlohmann::json::array();
  for (const auto& w : worst_tetrahedra(mesh, options.worst))
    worst.push_back({{"tet", w.tet},
                     {"region", w.region == 2 ? "wall" : "fluid"},
                     {"part", w.part},
                     {"min_dihedral_deg", w.min_dihedral_deg},
                     {"centroid", {w.centroid.x(), w.centroid.y(), w.centroid.z()}},
                     {"touches", w.touches},
                     {"nodes", mesh.tets[size_t(w.tet)]},
                     {"layer_nodes", w.layer_nodes},
                     {"min_face_angle_deg", w.min_face_angle_deg}});
  return j;
}

}  // namespace tunica::mesh
