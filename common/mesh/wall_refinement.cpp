#include "mesh/wall_refinement.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <numeric>
#include <set>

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

// What work a round does: the mesh, its adjacency, the tets cut this round
// (their rays wait for the next), the interface's tag and the angle floor.
struct Round {
  FsiMesh& m;
  Adjacency adj;
  std::vector<char> touched;
  int interface_tag;
  double floor_deg;
};

// Edge ad as a cut: refused (worst -1) on the interface, next to a fluid or
// already cut tet, or where a half would be worse than min(floor, the worst
// tet it replaces).
Cut candidate(const Round& r, int a, int d) {
  const FsiMesh& m = r.m;
  for (int f : r.adj.faces[size_t(a)])
    if (m.face_tag[size_t(f)] == r.interface_tag && has(m.faces[size_t(f)], d)) return {};
  Cut c{a, d, {}, 180};
  for (int s : r.adj.tets[size_t(a)])
    if (has(m.tets[size_t(s)], d)) {
      if (m.region[size_t(s)] != 2 || r.touched[size_t(s)]) return {};
      c.around.push_back(s);
    }
  double old_worst = 180;
  const Vector3d mid = 0.5 * (m.nodes[size_t(a)] + m.nodes[size_t(d)]);
  for (int s : c.around) {
    old_worst = std::min(old_worst, quality(m, m.tets[size_t(s)]));
    c.worst = std::min({c.worst, quality(m, m.tets[size_t(s)], d, &mid), quality(m, m.tets[size_t(s)], a, &mid)});
  }
  if (!(c.worst >= std::min(r.floor_deg, old_worst))) return {};
  return c;
}

// The best cut for a ray: in its longest piece that has one (the roomiest
// tet), the edge from the feature the ray enters by to the one it leaves by.
Cut best_cut(const Round& r, const WallRay& ray) {
  const FsiMesh& m = r.m;
  const WallCrossing& w = ray.crossing;
  std::vector<size_t> order(w.path.size());
  std::iota(order.begin(), order.end(), 0);
  auto piece = [&](size_t k) { return w.ends[k] - (k > 0 ? w.ends[k - 1] : 0.0); };
  std::sort(order.begin(), order.end(), [&](size_t i, size_t j) { return piece(i) > piece(j); });
  const Vector3d& origin = m.nodes[size_t(ray.node)];
  Cut best;
  for (size_t k : order) {
    const int e = w.path[k];
    if (r.touched[size_t(e)]) continue;
    const auto& t = m.tets[size_t(e)];
    const auto in = feature(m, t, origin + (k > 0 ? w.ends[k - 1] : 0.0) * ray.direction);
    const auto out = feature(m, t, origin + w.ends[k] * ray.direction);
    for (int a : in)
      for (int d : out)
        if (!std::count(out.begin(), out.end(), a) && !std::count(in.begin(), in.end(), d)) {
          Cut c = candidate(r, a, d);
          if (c.worst > best.worst) best = std::move(c);
        }
    if (best.a >= 0) break;
  }
  return best;
}

// Edge ad cut at its midpoint: each tet and triangle on it into the half
// with d moved to the midpoint and the half with a moved there.
void bisect(Round& r, const Cut& cut) {
  FsiMesh& m = r.m;
  const int mid = int(m.nodes.size());
  m.nodes.push_back(0.5 * (m.nodes[size_t(cut.a)] + m.nodes[size_t(cut.d)]));
  r.adj.tets.emplace_back(), r.adj.faces.emplace_back();
  for (int s : cut.around) {
    const auto t = m.tets[size_t(s)];
    const int half = int(m.tets.size());
    m.tets[size_t(s)] = replaced(t, cut.d, mid);
    m.tets.push_back(replaced(t, cut.a, mid));
    m.region.push_back(m.region[size_t(s)]);
    if (!m.from_prism.empty()) m.from_prism.push_back(m.from_prism[size_t(s)]);
    if (!m.tissue_layer.empty()) m.tissue_layer.push_back(m.tissue_layer[size_t(s)]);
    r.touched[size_t(s)] = 1, r.touched.push_back(1);
    auto& at_d = r.adj.tets[size_t(cut.d)];
    std::replace(at_d.begin(), at_d.end(), s, half);
    r.adj.tets[size_t(mid)].push_back(s), r.adj.tets[size_t(mid)].push_back(half);
    for (int v : t)
      if (v != cut.a && v != cut.d) r.adj.tets[size_t(v)].push_back(half);
  }
  std::vector<int> faces;
  for (int f : r.adj.faces[size_t(cut.a)])
    if (has(m.faces[size_t(f)], cut.d)) faces.push_back(f);
  for (int f : faces) {
    const auto tri = m.faces[size_t(f)];
    const int half = int(m.faces.size());
    m.faces[size_t(f)] = replaced(tri, cut.d, mid);
    m.faces.push_back(replaced(tri, cut.a, mid));
    m.face_tag.push_back(m.face_tag[size_t(f)]);
    auto& at_d = r.adj.faces[size_t(cut.d)];
    std::replace(at_d.begin(), at_d.end(), f, half);
    r.adj.faces[size_t(mid)].push_back(f), r.adj.faces[size_t(mid)].push_back(half);
    for (int v : tri)
      if (v != cut.a && v != cut.d) r.adj.faces[size_t(v)].push_back(half);
  }
}

int interface_tag(const FsiMesh& m) {
  const auto& names = m.face_names;
  return int(std::find(names.begin(), names.end(), "interface") - names.begin()) + 1;
}

}  // namespace

WallRefinementReport refine_wall_across(FsiMesh& m, int n, double floor_deg, int max_rounds) {
  WallRefinementReport report;
  auto short_rays = [&] {
    std::vector<WallRay> out;
    for (auto& r : interface_rays(m))
      if (r.crossing.reached && r.crossing.steps > 0 && r.crossing.steps < n) out.push_back(std::move(r));
    return out;
  };
  std::vector<WallRay> rays = short_rays();
  report.rays_under_before = long(rays.size());
  while (!rays.empty() && report.rounds < max_rounds) {
    ++report.rounds;
    Round round{m, Adjacency(m), std::vector<char>(m.tets.size(), 0), interface_tag(m), floor_deg};
    long cuts = 0;
    for (const WallRay& ray : rays) {
      const Cut cut = best_cut(round, ray);
      if (cut.a < 0) continue;
      bisect(round, cut);
      ++cuts;
    }
    report.bisections += cuts;
    if (cuts == 0) break;
    rays = short_rays();
  }
  report.rays_under_after = long(rays.size());
  return report;
}

long split_pinned_slivers(FsiMesh& m, double below_deg) {
  std::vector<char> pinned(m.nodes.size(), 0);
  for (size_t t = 0; t < m.tets.size(); ++t)
    if (m.region[t] != 2)
      for (int v : m.tets[t]) pinned[size_t(v)] = 1;
  std::set<std::pair<int, int>> on_face;
  for (size_t f = 0; f < m.faces.size(); ++f) {
    const auto& tri = m.faces[f];
    const bool exterior = m.face_names[size_t(m.face_tag[f] - 1)] == "exterior";
    for (int k = 0; k < 3; ++k) {
      if (!exterior) pinned[size_t(tri[size_t(k)])] = 1;
      on_face.insert(std::minmax(tri[size_t(k)], tri[size_t((k + 1) % 3)]));
    }
  }
  // A cut needs only valid halves (floor 0): they are no flatter than the
  // sliver, and the relocation lifts them.
  Round round{m, Adjacency(m), std::vector<char>(m.tets.size(), 0), interface_tag(m), 0.0};
  long cuts = 0;
  const size_t tets = m.tets.size();
  for (size_t t = 0; t < tets; ++t) {
    const auto e = m.tets[t];
    if (m.region[t] != 2 || round.touched[t] || !(quality(m, e) < below_deg)) continue;
    if (!std::all_of(e.begin(), e.end(), [&](int v) { return pinned[size_t(v)]; })) continue;
    Cut best;
    double longest = 0;
    for (int i = 0; i < 4; ++i)
      for (int j = i + 1; j < 4; ++j) {
        const int a = e[size_t(i)], d = e[size_t(j)];
        const double length = (m.nodes[size_t(a)] - m.nodes[size_t(d)]).norm();
        if (on_face.count(std::minmax(a, d)) || length <= longest) continue;
        Cut c = candidate(round, a, d);
        if (c.a >= 0) best = std::move(c), longest = length;
      }
    if (best.a < 0) continue;
    bisect(round, best);
    ++cuts;
  }
  return cuts;
}

}  // namespace tunica::mesh
