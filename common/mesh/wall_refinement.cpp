#include "mesh/wall_refinement.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <numeric>

#include "mesh/quality.hpp"

namespace tunica::mesh {

using Eigen::Vector3d;

namespace {

// The tets and tagged triangles around each node, kept up to date as edges are cut.
struct Adjacency {
  std::vector<std::vector<int>> tets, faces;
  explicit Adjacency(const FsiMesh& m) : tets(m.nodes.size()), faces(m.nodes.size()) {
    for (size_t e = 0; e < m.tets.size(); ++e)
      for (int v : m.tets[e]) tets[size_t(v)].push_back(int(e));
    for (size_t f = 0; f < m.faces.size(); ++f)
      for (int v : m.faces[f]) faces[size_t(v)].push_back(int(f));
  }
};

template <size_t N>
bool has(const std::array<int, N>& a, int v) {
  return std::find(a.begin(), a.end(), v) != a.end();
}

template <size_t N>
std::array<int, N> replaced(std::array<int, N> a, int from, int to) {
  for (int& v : a)
    if (v == from) v = to;
  return a;
}

// The smallest dihedral angle of tet t, with node `moved` (if any) at `at`; -1 if not positive.
double quality(const FsiMesh& m, const std::array<int, 4>& t, int moved = -1, const Vector3d* at = nullptr) {
  auto x = [&](int v) -> const Vector3d& { return v == moved ? *at : m.nodes[size_t(v)]; };
  return oriented_min_dihedral_deg(x(t[0]), x(t[1]), x(t[2]), x(t[3]));
}

// The vertices of tet t whose barycentric coordinate at p is positive: the
// feature (vertex, edge, face or interior) p lies in.
std::vector<int> feature(const FsiMesh& m, const std::array<int, 4>& t, const Vector3d& p) {
  const Vector3d& o = m.nodes[size_t(t[0])];
  Eigen::Matrix3d A;
  for (int k = 0; k < 3; ++k) A.col(k) = m.nodes[size_t(t[size_t(k + 1)])] - o;
  const Vector3d l = A.partialPivLu().solve(p - o);
  const double lambda[4] = {1 - l.sum(), l[0], l[1], l[2]};
  std::vector<int> out;
  for (int k = 0; k < 4; ++k)
    if (lambda[k] > 1e-7) out.push_back(t[size_t(k)]);
  return out;
}

struct Cut {
  int a = -1, d = -1;
  std::vector<int> around;  // the tets holding edge ad
  double worst = -1;        // the smallest dihedral angle of their halves
};

}  // namespace

WallRefinementReport refine_wall_across(FsiMesh& m, int n, double floor_deg, int max_rounds) {
  WallRefinementReport report;
  auto short_rays = [&] {
    std::vector<WallRay> out;
    for (auto& r : interface_rays(m))
      if (r.crossing.reached && r.crossing.steps > 0 && r.crossing.steps < n) out.push_back(std::move(r));
    return out;
  };
  const auto names = m.face_names;
  const int interface_tag = int(std::find(names.begin(), names.end(), "interface") - names.begin()) + 1;
  std::vector<WallRay> rays = short_rays();
  report.rays_under_before = long(rays.size());
  while (!rays.empty() && report.rounds < max_rounds) {
    ++report.rounds;
    Adjacency adj(m);
    std::vector<char> touched(m.tets.size(), 0);  // cut this round: their rays wait for the next
    long cuts = 0;
    for (const WallRay& ray : rays) {
      const WallCrossing& w = ray.crossing;
      // The ray's pieces, longest first: the roomiest tet to cut.
      std::vector<size_t> order(w.path.size());
      std::iota(order.begin(), order.end(), 0);
      auto piece = [&](size_t k) { return w.ends[k] - (k > 0 ? w.ends[k - 1] : 0.0); };
      std::sort(order.begin(), order.end(), [&](size_t i, size_t j) { return piece(i) > piece(j); });
      const Vector3d& origin = m.nodes[size_t(ray.node)];
      Cut best;
      for (size_t k : order) {
        const int e = w.path[k];
        if (touched[size_t(e)]) continue;
        const auto& t = m.tets[size_t(e)];
        const auto in = feature(m, t, origin + (k > 0 ? w.ends[k - 1] : 0.0) * ray.direction);
        const auto out = feature(m, t, origin + w.ends[k] * ray.direction);
        for (int a : in) {
          if (std::count(out.begin(), out.end(), a)) continue;
          for (int d : out) {
            if (std::count(in.begin(), in.end(), d)) continue;
            bool on_interface = false;
            for (int f : adj.faces[size_t(a)])
              on_interface = on_interface || (m.face_tag[size_t(f)] == interface_tag && has(m.faces[size_t(f)], d));
            if (on_interface) continue;
            Cut c{a, d, {}, 180};
            double old_worst = 180;
            bool free = true;
            for (int s : adj.tets[size_t(a)])
              if (has(m.tets[size_t(s)], d)) {
                free = free && m.region[size_t(s)] == 2 && !touched[size_t(s)];
                c.around.push_back(s);
              }
            if (!free) continue;
            const Vector3d mid = 0.5 * (m.nodes[size_t(a)] + m.nodes[size_t(d)]);
            for (int s : c.around) {
              old_worst = std::min(old_worst, quality(m, m.tets[size_t(s)]));
              c.worst = std::min({c.worst, quality(m, m.tets[size_t(s)], d, &mid), quality(m, m.tets[size_t(s)], a, &mid)});
            }
            if (c.worst >= std::min(floor_deg, old_worst) && c.worst > best.worst) best = c;
          }
        }
        if (best.a >= 0) break;
      }
      if (best.a < 0) continue;
      // Cut edge ad at its midpoint: each tet and triangle on it into the half
      // with d moved to the midpoint and the half with a moved there.
      const int mid = int(m.nodes.size());
      m.nodes.push_back(0.5 * (m.nodes[size_t(best.a)] + m.nodes[size_t(best.d)]));
      adj.tets.emplace_back(), adj.faces.emplace_back();
      for (int s : best.around) {
        const auto t = m.tets[size_t(s)];
        const int half = int(m.tets.size());
        m.tets[size_t(s)] = replaced(t, best.d, mid);
        m.tets.push_back(replaced(t, best.a, mid));
        m.region.push_back(m.region[size_t(s)]);
        if (!m.from_prism.empty()) m.from_prism.push_back(m.from_prism[size_t(s)]);
        touched[size_t(s)] = 1, touched.push_back(1);
        auto& at_d = adj.tets[size_t(best.d)];
        std::replace(at_d.begin(), at_d.end(), s, half);
        adj.tets[size_t(mid)].push_back(s), adj.tets[size_t(mid)].push_back(half);
        for (int v : t)
          if (v != best.a && v != best.d) adj.tets[size_t(v)].push_back(half);
      }
      std::vector<int> faces;
      for (int f : adj.faces[size_t(best.a)])
        if (has(m.faces[size_t(f)], best.d)) faces.push_back(f);
      for (int f : faces) {
        const auto tri = m.faces[size_t(f)];
        const int half = int(m.faces.size());
        m.faces[size_t(f)] = replaced(tri, best.d, mid);
        m.faces.push_back(replaced(tri, best.a, mid));
        m.face_tag.push_back(m.face_tag[size_t(f)]);
        auto& at_d = adj.faces[size_t(best.d)];
        std::replace(at_d.begin(), at_d.end(), f, half);
        adj.faces[size_t(mid)].push_back(f), adj.faces[size_t(mid)].push_back(half);
        for (int v : tri)
          if (v != best.a && v != best.d) adj.faces[size_t(v)].push_back(half);
      }
      ++cuts;
    }
    report.bisections += cuts;
    if (cuts == 0) break;
    rays = short_rays();
  }
  report.rays_under_after = long(rays.size());
  return report;
}

}  // namespace tunica::mesh
