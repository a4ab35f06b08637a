#include "mesh/node_relocation.hpp"

#include <algorithm>
#include <cmath>

#include "mesh/fsi_mesh.hpp"
#include "mesh/tet_primitives.hpp"

namespace tunica::mesh {

using Eigen::Vector3d;

namespace {

struct Star {  // the tets around each node
  std::vector<std::vector<int>> of;
  Star(size_t n_nodes, const std::vector<std::array<int, 4>>& tets) : of(n_nodes) {
    for (size_t t = 0; t < tets.size(); ++t)
      for (int v : tets[t]) of[size_t(v)].push_back(int(t));
  }
};

double quality(const std::vector<Vector3d>& x, const std::array<int, 4>& t) {
  // Inverted or flat: -1, never accepted.
  return oriented_min_dihedral_deg(x[size_t(t[0])], x[size_t(t[1])], x[size_t(t[2])], x[size_t(t[3])]);
}

double worst_around(const std::vector<Vector3d>& x, const std::vector<std::array<int, 4>>& tets,
                    const std::vector<int>& star) {
  double q = 180;
  for (int t : star) q = std::min(q, quality(x, tets[size_t(t)]));
  return q;
}

// Trial positions for node v: toward the centroid of its neighbours, away from
// the nearest other node of the bad tet (a short edge), along the axes; each
// at a few fractions of the mean edge length around v.
std::vector<Vector3d> trials(const std::vector<Vector3d>& x, const std::vector<std::array<int, 4>>& tets,
                             const std::vector<int>& star, int v, const std::array<int, 4>& bad) {
  const Vector3d& p = x[size_t(v)];
  Vector3d centroid = Vector3d::Zero();
  double length = 0;
  int n = 0;
  for (int t : star)
    for (int w : tets[size_t(t)])
      if (w != v) centroid += x[size_t(w)], length += (x[size_t(w)] - p).norm(), ++n;
  centroid /= n, length /= n;
  std::vector<Vector3d> dirs = {centroid - p, Vector3d::UnitX(), -Vector3d::UnitX(), Vector3d::UnitY(),
                                -Vector3d::UnitY(), Vector3d::UnitZ(), -Vector3d::UnitZ()};
  int near = -1;
  for (int w : bad)
    if (w != v && (near < 0 || (x[size_t(w)] - p).norm() < (x[size_t(near)] - p).norm())) near = w;
  dirs.push_back(p - x[size_t(near)]);
  std::vector<Vector3d> out;
  for (Vector3d d : dirs) {
    if (d.norm() == 0) continue;
    d.normalize();
    for (double f : {0.3, 0.15, 0.07, 0.03}) out.push_back(p + f * length * d);
  }
  return out;
}

}  // namespace

RelocationReport relocate_nodes(std::vector<Vector3d>& x, const std::vector<std::array<int, 4>>& tets,
                                const std::vector<NodeFreedom>& freedom,
                                const std::function<Vector3d(int, const Vector3d&)>& project,
                                const RelocationOptions& options) {
  RelocationReport report;
  const Star star(x.size(), tets);
  auto count_bad = [&] {
    int bad = 0;
    double worst = 180;
    for (const auto& t : tets) {
      const double q = quality(x, t);
      worst = std::min(worst, q), bad += q < options.target_deg;
    }
    return std::pair(bad, worst);
  };
  std::tie(report.bad_before, report.before_deg) = count_bad();
  for (int sweep = 0; sweep < options.sweeps; ++sweep) {
    int moved = 0;
    for (const auto& t : tets) {
      if (quality(x, t) >= options.target_deg) continue;
      for (int v : t) {
        if (freedom[size_t(v)] == NodeFreedom::fixed) continue;
        const auto& around = star.of[size_t(v)];
        const Vector3d start = x[size_t(v)];
        double best = worst_around(x, tets, around);
        Vector3d best_at = start;
        for (Vector3d trial : trials(x, tets, around, v, t)) {
          if (freedom[size_t(v)] == NodeFreedom::on_surface) trial = project(v, trial);
          x[size_t(v)] = trial;
          const double q = worst_around(x, tets, around);
          if (q > best + 1e-9) best = q, best_at = trial;
        }
        x[size_t(v)] = best_at;
        moved += best_at != start;
      }
    }
    report.moves += moved;
    if (moved == 0) break;
  }
  std::tie(report.bad_after, report.after_deg) = count_bad();
  return report;
}

}  // namespace tunica::mesh
