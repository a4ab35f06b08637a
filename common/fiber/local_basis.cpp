#include "fiber/local_basis.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "core/error.hpp"
#include "mesh/size_field.hpp"

namespace tunica::fiber {

namespace {

using Face = std::array<int, 3>;

Face sorted(Face f) {
  std::sort(f.begin(), f.end());
  return f;
}

// Closest point of triangle (a, b, c) to p as barycentric weights (Ericson,
// Real-Time Collision Detection 5.1.5: Voronoi regions of vertices, edges, face).
Vec3 closest_barycentric(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return {1, 0, 0};
  const Vec3 bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return {0, 1, 0};
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) {
    const double v = d1 / (d1 - d3);
    return {1 - v, v, 0};
  }
  const Vec3 cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return {0, 0, 1};
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) {
    const double w = d2 / (d2 - d6);
    return {1 - w, 0, w};
  }
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) {
    const double w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
    return {0, 1 - w, w};
  }
  const double denom = 1.0 / (va + vb + vc);
  const double v = vb * denom, w = vc * denom;
  return {1 - v - w, v, w};
}

// Vertex normals from a least-squares quadratic (a degree-2 jet, Cazals and
// Pouget 2005) over each vertex's 2-ring, in the frame of its area-weighted
// normal n0: h = a x^2 + b xy + c y^2 + d x + e y through the vertex, normal
// n0 - d t1 - e t2. Exact on quadrics; on the mesher's coarse straight tube
// (25 nodes around) it is off the radial direction by 0.07 deg on average,
// 0.33 deg at most inside, 1 deg at the rims, where the area-weighted normal
// of the irregular fans is off by up to 3.2 deg. Fewer than 7 neighbours
// (5 unknowns): n0.
std::vector<Vec3> jet_normals(const std::vector<Vec3>& p, const std::vector<std::array<int, 3>>& tris,
                              const std::vector<std::vector<int>>& incident, const std::vector<Vec3>& n0) {
  std::vector<Vec3> out(n0);
  std::vector<int> ring;
  for (size_t v = 0; v < p.size(); ++v) {
    ring.clear();
    for (int t : incident[v])
      for (int w : tris[size_t(t)])
        for (int t2 : incident[size_t(w)]) ring.insert(ring.end(), tris[size_t(t2)].begin(), tris[size_t(t2)].end());
    std::sort(ring.begin(), ring.end());
    ring.erase(std::unique(ring.begin(), ring.end()), ring.end());
    if (ring.size() < 8 || n0[v].squaredNorm() == 0) continue;  // v itself is in the ring
    const Vec3 n = n0[v];
    const Vec3 t1 = n.unitOrthogonal(), t2 = n.cross(t1);
    double scale = 0;
    for (int w : ring) scale += (p[size_t(w)] - p[v]).squaredNorm();
    scale = std::sqrt(scale / double(ring.size() - 1));
    Eigen::Matrix<double, 5, 5> AtA = Eigen::Matrix<double, 5, 5>::Zero();
    Eigen::Matrix<double, 5, 1> Atb = Eigen::Matrix<double, 5, 1>::Zero();
    for (int w : ring) {
      if (size_t(w) == v) continue;
      const Vec3 d = (p[size_t(w)] - p[v]) / scale;
      const double x = d.dot(t1), y = d.dot(t2), h = d.dot(n);
      const Eigen::Matrix<double, 5, 1> row(x, y, x * x, x * y, y * y);
      AtA += row * row.transpose(), Atb += h * row;
    }
    const Eigen::LDLT<Eigen::Matrix<double, 5, 5>> ldlt(AtA);
    if (ldlt.info() != Eigen::Success || !(ldlt.rcond() > 1e-10)) continue;
    const Eigen::Matrix<double, 5, 1> c = ldlt.solve(Atb);
    const Vec3 m = n - c[0] * t1 - c[1] * t2;
    if (m.allFinite() && m.norm() > 0) out[v] = m.normalized();
  }
  return out;
}

}  // namespace

bool complete_basis(const Vec3& e_r, const Vec3& pseudo_axial, LocalBasis& basis) {
  const Vec3 c = pseudo_axial.cross(e_r);
  const double n = c.norm();
  if (!(n > 1e-6 * pseudo_axial.norm())) return false;
  basis.e_r = e_r;
  basis.e_c = c / n;
  basis.e_a = e_r.cross(basis.e_c).normalized();
  return true;
}

WallSurface::WallSurface(const std::vector<Vec3>& nodes, const std::vector<std::array<int, 4>>& wall_tets,
                         const std::vector<std::array<int, 3>>& triangles, bool into_wall) {
  // Each triangle's wall tetrahedron: the vertex opposite the face tells the side.
  std::vector<std::pair<Face, int>> opposite;
  opposite.reserve(4 * wall_tets.size());
  for (const auto& t : wall_tets)
    for (int k = 0; k < 4; ++k)
      opposite.push_back({sorted({t[size_t((k + 1) % 4)], t[size_t((k + 2) % 4)], t[size_t((k + 3) % 4)]}), t[size_t(k)]});
  std::sort(opposite.begin(), opposite.end());
  std::vector<int> local(nodes.size(), -1);
  data::PolyData surface;
  for (Face tri : triangles) {
    const Face key = sorted(tri);
    const auto it = std::lower_bound(opposite.begin(), opposite.end(), std::make_pair(key, -1));
    if (it == opposite.end() || it->first != key)
      throw std::invalid_argument("WallSurface: a triangle is not a face of a wall tetrahedron");
    const Vec3 &a = nodes[size_t(tri[0])], &b = nodes[size_t(tri[1])], &c = nodes[size_t(tri[2])];
    const double side = (b - a).cross(c - a).dot(nodes[size_t(it->second)] - a);  // > 0: normal into the tet
    if ((side > 0) != into_wall) std::swap(tri[1], tri[2]);
    for (int& v : tri) {
      if (local[size_t(v)] < 0) local[size_t(v)] = int(points_.size()), points_.push_back(nodes[size_t(v)]);
      v = local[size_t(v)];
    }
    triangles_.push_back(tri);
  }
  surface.points = points_;
  surface.triangles = triangles_;
  incident_.resize(points_.size());
  for (size_t t = 0; t < triangles_.size(); ++t)
    for (int v : triangles_[t]) incident_[size_t(v)].push_back(int(t));
  normals_ = jet_normals(points_, triangles_, incident_, mesh::vertex_normals(surface));
  across_.assign(triangles_.size(), {-1, -1, -1});
  std::vector<std::pair<std::array<int, 2>, std::pair<int, int>>> edges;  // sorted edge -> (triangle, opposite slot)
  for (size_t t = 0; t < triangles_.size(); ++t)
    for (int i = 0; i < 3; ++i) {
      std::array<int, 2> e = {triangles_[t][size_t((i + 1) % 3)], triangles_[t][size_t((i + 2) % 3)]};
      if (e[0] > e[1]) std::swap(e[0], e[1]);
      edges.push_back({e, {int(t), i}});
    }
  std::sort(edges.begin(), edges.end());
  for (size_t k = 0; k + 1 < edges.size(); ++k)
    if (edges[k].first == edges[k + 1].first) {
      const auto [t0, i0] = edges[k].second;
      const auto [t1, i1] = edges[k + 1].second;
      across_[size_t(t0)][size_t(i0)] = t1, across_[size_t(t1)][size_t(i1)] = t0;
    }
  locator_ = std::make_unique<geometry::PointLocator>(points_);
}

WallSurface::~WallSurface() = default;

WallSurface::Hit WallSurface::closest(const Vec3& x, ClosestOnSurface mode, int seed, int* triangle) const {
  Hit hit;
  const bool seeded = seed >= 0 && mode == ClosestOnSurface::kPoint;
  const bool hinted = seeded && triangle && *triangle >= 0;
  const int node = hinted ? -1 : seeded ? seed : locator_->nearest(x, &hit.distance);
  if (hinted) seed = triangles_[size_t(*triangle)][0];
  if (seeded) hit.distance = (x - points_[size_t(seed)]).norm();
  hit.point = points_[size_t(seeded ? seed : node)];
  hit.normal = normals_[size_t(seeded ? seed : node)];
  if (mode == ClosestOnSurface::kNode) return hit;
  double best = hit.distance * hit.distance;
  int best_t = -1;
  Vec3 best_w(0, 0, 0);
  auto test = [&](int t) {
    const auto& tri = triangles_[size_t(t)];
    const Vec3 &a = points_[size_t(tri[0])], &b = points_[size_t(tri[1])], &c = points_[size_t(tri[2])];
    const Vec3 w = closest_barycentric(x, a, b, c);
    const double d2 = (x - (w[0] * a + w[1] * b + w[2] * c)).squaredNorm();
    if (d2 < best * (1 - 1e-14) || best_t < 0) best = d2, best_t = t, best_w = w;
    return d2;
  };
  if (hinted) test(*triangle);
  else for (int t : incident_[size_t(node)]) test(t);
  // Walk: a foot point on an edge may be bettered across it, one at a vertex
  // around that vertex; stop when nothing improves (a local minimum).
  for (int step = 0; step < 16 && best_t >= 0; ++step) {
    const int t = best_t;
    const int zeros = (best_w[0] == 0) + (best_w[1] == 0) + (best_w[2] == 0);
    if (zeros == 1) {
      const int i = best_w[0] == 0 ? 0 : best_w[1] == 0 ? 1 : 2;
      if (across_[size_t(t)][size_t(i)] >= 0) test(across_[size_t(t)][size_t(i)]);
    } else if (zeros == 2) {
      const int v = triangles_[size_t(t)][size_t(best_w[0] != 0 ? 0 : best_w[1] != 0 ? 1 : 2)];
      if (v != node) for (int u : incident_[size_t(v)]) test(u);
    }
    if (best_t == t) break;
  }
  const auto& tri = triangles_[size_t(best_t)];
  hit.point = best_w[0] * points_[size_t(tri[0])] + best_w[1] * points_[size_t(tri[1])] + best_w[2] * points_[size_t(tri[2])];
  hit.normal = (best_w[0] * normals_[size_t(tri[0])] + best_w[1] * normals_[size_t(tri[1])] +
                best_w[2] * normals_[size_t(tri[2])]).normalized();
  hit.distance = std::sqrt(best);
  if (triangle) *triangle = best_t;
  return hit;
}

RadialField::RadialField(const data::TetMesh& mesh, RadialOptions options) : options_(options) {
  const int wall = mesh.region_index("wall");
  if (wall < 0) throw InputError(mesh.file, "physical volumes", "no volume 'wall' (fibres live in the wall)");
  std::vector<std::array<int, 4>> tets;
  for (size_t e = 0; e < mesh.tets.size(); ++e)
    if (mesh.tet_region[e] == wall) tets.push_back(mesh.tets[e]);
  for (const char* face : {"interface", "exterior"})
    if (!mesh.faces.count(face) || mesh.faces.at(face).empty())
      throw InputError(mesh.file, std::string("physical surface ") + face,
                       "absent or empty: the radial direction needs the interior (interface) and exterior wall surfaces");
  interior_ = std::make_unique<WallSurface>(mesh.nodes, tets, mesh.faces.at("interface"), true);
  exterior_ = std::make_unique<WallSurface>(mesh.nodes, tets, mesh.faces.at("exterior"), false);
}

RadialField::Seed RadialField::seed(const Vec3& x) const {
  return {interior_->nearest_node(x), exterior_->nearest_node(x)};
}

Vec3 RadialField::at(const Vec3& x) const {
  Seed none;
  return at(x, none);
}

Vec3 RadialField::at(const Vec3& x, Seed& seed) const {
  const auto in = interior_->closest(x, options_.closest, seed.interior, &seed.interior_triangle);
  const auto ex = exterior_->closest(x, options_.closest, seed.exterior, &seed.exterior_triangle);
  const double sum = in.distance + ex.distance;
  if (!(sum > 0)) return in.normal;
  // w_ex = d_in / (d_ex + d_in): the nearer surface weighs more.
  const Vec3 r = (in.distance * ex.normal + ex.distance * in.normal) / sum;
  const double n = r.norm();
  // Opposite normals at equal distance (a wall thinner than its curvature
  // allows) would cancel; the nearer surface's normal then decides.
  return n > 1e-12 ? Vec3(r / n) : (in.distance <= ex.distance ? in.normal : ex.normal);
}

}  // namespace tunica::fiber
