#include "mesh/wall_extrusion.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>
#include <unordered_map>

#include "geometry/surface_ops.hpp"
#include "mesh/size_field.hpp"
#include "fem/tetrahedron.hpp"

namespace tunica::mesh {
using Eigen::Vector3d;

namespace {

using Edge = std::pair<int, int>;
Edge edge_key(int a, int b) { return {std::min(a, b), std::max(a, b)}; }

// Boundary edges (in one triangle only) of a triangle set.
std::vector<Edge> boundary_edges(const std::vector<std::array<int, 3>>& tris) {
  std::map<Edge, int> count;
  for (const auto& t : tris)
    for (int k = 0; k < 3; ++k) ++count[edge_key(t[size_t(k)], t[size_t((k + 1) % 3)])];
  std::vector<Edge> rim;
  for (const auto& [e, n] : count)
    if (n == 1) rim.push_back(e);
  return rim;
}

// Distance along the in-plane ray x + s d to the nearest of the segments
// (projected on the plane of unit normal n); +inf when it meets none.
double ray_to_segments(const Vector3d& x, const Vector3d& d, const Vector3d& n,
                       const std::vector<std::array<Vector3d, 2>>& segments) {
  const Vector3d e1 = d.normalized(), e2 = n.cross(e1).normalized();
  double best = INFINITY;
  for (const auto& [p, q] : segments) {
    // In (e1, e2) coordinates from x: the ray is the positive e1 axis.
    const double p1 = (p - x).dot(e1), p2 = (p - x).dot(e2), q1 = (q - x).dot(e1), q2 = (q - x).dot(e2);
    if ((p2 > 0 && q2 > 0) || (p2 < 0 && q2 < 0) || p2 == q2) continue;
    const double u = p2 / (p2 - q2);
    const double s = p1 + u * (q1 - p1);
    if (s > 0) best = std::min(best, s);
  }
  return best;
}

}  // namespace

WallExtrusion extrude_wall(const WallExtrusionInput& in) {
  WallExtrusion out;
  const int n = std::max(1, in.layers);
  const size_t nv = in.node_tags.size();
  std::unordered_map<long, int> local;
  for (size_t i = 0; i < nv; ++i) local[in.node_tags[i]] = int(i);
  data::PolyData surface;
  surface.points = in.node_xyz;
  for (const auto& t : in.triangles) surface.triangles.push_back({local.at(t[0]), local.at(t[1]), local.at(t[2])});
  const auto& X = surface.points;
  const auto& T = surface.triangles;

  // Rings, rim nodes and their caps (lumen rims lie on the cap planes).
  std::vector<std::vector<int>> ring(nv);
  for (const auto& t : T)
    for (int k = 0; k < 3; ++k) ring[size_t(t[size_t(k)])].push_back(t[size_t((k + 1) % 3)]);
  for (auto& r : ring) {
    std::sort(r.begin(), r.end());
    r.erase(std::unique(r.begin(), r.end()), r.end());
  }
  const auto rim = boundary_edges(T);
  std::vector<int> rim_cap(nv, -1);
  for (const auto& [a, b] : rim) rim_cap[size_t(a)] = rim_cap[size_t(b)] = int(nearest_cap(in.caps, X[size_t(a)]));
  // The exterior's rims per cap, for the columns of the rim nodes.
  std::vector<std::vector<std::array<Vector3d, 2>>> ext_rims(in.caps.size());
  {
    const auto& E = *in.exterior;
    for (const auto& [a, b] : boundary_edges(E.triangles)) {
      const Vector3d &p = E.points[size_t(a)], &q = E.points[size_t(b)];
      ext_rims[nearest_cap(in.caps, 0.5 * (p + q))].push_back({p, q});
    }
  }

  // Directions: the area-weighted normals (those along which quality.cpp
  // counts the elements across), turned into the cap plane near a cap.
  std::vector<Vector3d> dir = vertex_normals(surface);
  std::vector<double> length(nv, INFINITY);
  double thickness = 0;
  {
    const auto first = geometry::ray_hit_distances(*in.exterior, X, dir, 0);
    std::vector<double> finite;
    for (double t : first)
      if (std::isfinite(t)) finite.push_back(t);
    if (finite.empty()) {
      out.failure = "no interface normal meets the exterior";
      return out;
    }
    std::nth_element(finite.begin(), finite.begin() + long(finite.size() / 2), finite.end());
    thickness = finite[finite.size() / 2];
  }
  auto turn_to_caps = [&](size_t v) {
    if (rim_cap[v] >= 0) {
      const Vector3d& c = in.caps[size_t(rim_cap[v])].normal;
      dir[v] = (dir[v] - dir[v].dot(c) * c).normalized();
      return;
    }
    for (const auto& cap : in.caps) {
      const double axial = std::abs((X[v] - cap.center).dot(cap.normal));
      const double radial = ((X[v] - cap.center) - (X[v] - cap.center).dot(cap.normal) * cap.normal).norm();
      if (radial > 1.5 * cap.radius + 2 * thickness) continue;
      const double w = std::max(0.0, 1.0 - axial / (2 * thickness));
      if (w > 0) dir[v] = (dir[v] - w * dir[v].dot(cap.normal) * cap.normal).normalized();
    }
  };
  for (size_t v = 0; v < nv; ++v) turn_to_caps(v);

  // Column lengths: to the exterior along each direction. A ray that runs
  // off along the wall (more than kRunOff times the distance to the
  // exterior: past a junction's crease) or meets the lumen again first takes
  // the column to the nearest exterior point instead.
  constexpr double kRunOff = 2.0;
  constexpr int kStall = 8;
  const data::PolyData& lumen = *in.lumen;
  const auto nearest = geometry::closest_points(*in.exterior, X);
  long reentries = 0;
  std::vector<char> bridge(nv, 0);  // no column here (WallExtrusionInput::bridges)
  auto cast = [&](const std::vector<int>& which) {
    std::vector<Vector3d> o, d;
    std::vector<int> free_nodes;
    for (int v : which) {
      if (rim_cap[size_t(v)] >= 0) {
        const auto& cap = in.caps[size_t(rim_cap[size_t(v)])];
        length[size_t(v)] = ray_to_segments(X[size_t(v)], dir[size_t(v)], cap.normal, ext_rims[size_t(rim_cap[size_t(v)])]);
      } else {
        o.push_back(X[size_t(v)]), d.push_back(dir[size_t(v)]), free_nodes.push_back(v);
      }
    }
    if (free_nodes.empty()) return;
    const auto hit = geometry::ray_hit_distances(*in.exterior, o, d, 0);
    const auto back = geometry::ray_hit_distances(lumen, o, d, 0.05 * thickness);
    for (size_t i = 0; i < free_nodes.size(); ++i) {
      const auto v = size_t(free_nodes[i]);
      const double closest = (nearest[v] - X[v]).norm();
      reentries += back[i] < hit[i];
      if (back[i] < hit[i] && in.bridges) bridge[v] = 1;
      if (back[i] < hit[i] || !(hit[i] <= kRunOff * closest)) {
        dir[v] = (nearest[v] - X[v]) / closest;
        length[v] = closest;
      } else {
        length[v] = hit[i];
      }
    }
  };
  std::vector<int> all(nv);
  for (size_t v = 0; v < nv; ++v) all[v] = int(v);
  cast(all);
  // A column meeting the lumen again crosses a wall bridge between two lumens
  // (the divider of a bifurcation): columns from both sides would meet in it.
  if (reentries > 0 && !in.bridges) {
    out.failure = std::to_string(reentries) + " of " + std::to_string(nv) +
                  " wall columns meet the lumen again (a wall bridge between two lumens)";
    return out;
  }
  auto in_bridge = [&](const std::array<int, 3>& t) {
    return bridge[size_t(t[0])] || bridge[size_t(t[1])] || bridge[size_t(t[2])];
  };
  std::map<Edge, std::vector<size_t>> edge_triangles;
  for (size_t i = 0; i < T.size(); ++i)
    for (int k = 0; k < 3; ++k) edge_triangles[edge_key(T[i][size_t(k)], T[i][size_t((k + 1) % 3)])].push_back(i);
  auto with_rings = [&](std::vector<char> set, int rings) {
    for (int r = 0; r < rings; ++r) {
      std::vector<char> next = set;
      for (size_t v = 0; v < nv; ++v)
        if (set[v])
          for (int w : ring[v]) next[size_t(w)] = 1;
      set.swap(next);
    }
    return set;
  };
  // The region left to the bridge fill: the re-entering columns and rings
  // around them, so that the columns beside it do not lean into it.
  auto widen_bridge = [&](const std::vector<char>& seed, int rings) {
    const auto front = with_rings(seed, rings);
    for (size_t v = 0; v < nv; ++v) bridge[v] = bridge[v] || front[v];
    // A column node where the region meets it in two fans (more than two of
    // its edges between a bridge and a column triangle) would pinch the
    // region's shell there: it joins the region, until none is left.
    for (bool changed = true; changed;) {
      changed = false;
      std::vector<int> mixed(nv, 0);
      for (const auto& [e, tris] : edge_triangles)
        if (tris.size() == 2 && in_bridge(T[tris[0]]) != in_bridge(T[tris[1]])) ++mixed[size_t(e.first)], ++mixed[size_t(e.second)];
      for (size_t v = 0; v < nv; ++v)
        if (!bridge[v] && mixed[v] > 2) bridge[v] = 1, changed = true;
    }
  };
  constexpr int kBridgeRings = 2;
  if (reentries > 0) widen_bridge(bridge, kBridgeRings);

  auto tag = [&](int v, int k) { return k == 0 ? in.node_tags[size_t(v)] : in.first_tag + long(v) * n + (k - 1); };
  auto position = [&](int v, int k) -> Vector3d { return X[size_t(v)] + (double(k) / n) * length[size_t(v)] * dir[size_t(v)]; };

  // Builds (or only checks) the split prisms; returns the nodes of bad ones.
  auto build = [&](bool keep, std::string* first_bad, double threshold) {
    std::vector<char> bad(nv, 0);
    double worst = 180;
    for (size_t v = 0; v < nv; ++v)
      if (!bridge[v] && (!std::isfinite(length[v]) || !(length[v] > 0))) bad[v] = 1;
    for (const auto& t : T) {
      if (in_bridge(t)) continue;
      if (bad[size_t(t[0])] || bad[size_t(t[1])] || bad[size_t(t[2])]) {
        for (int v : t) bad[size_t(v)] = 1;
        continue;
      }
      // The sign each split tet has in a straight prism over this triangle.
      const Vector3d up = (X[size_t(t[1])] - X[size_t(t[0])]).cross(X[size_t(t[2])] - X[size_t(t[0])]);
      const double h = std::sqrt(up.norm());
      bool ok = true;
      for (int k = 0; k < n && ok; ++k) {
        // Prism slots: bottom 0-2, top 3-5 (tags p, ideal and actual positions).
        std::array<long, 6> p;
        std::array<Vector3d, 6> ideal, actual;
        for (int i = 0; i < 3; ++i) {
          const int v = t[size_t(i)];
          p[size_t(i)] = tag(v, k), p[size_t(i + 3)] = tag(v, k + 1);
          ideal[size_t(i)] = X[size_t(v)], ideal[size_t(i + 3)] = X[size_t(v)] + h * up.normalized();
          actual[size_t(i)] = position(v, k), actual[size_t(i + 3)] = position(v, k + 1);
        }
        auto slot = [&](long id) { return size_t(std::find(p.begin(), p.end(), id) - p.begin()); };
        for (auto tet : split_prism(p)) {
          const size_t a = slot(tet[0]), b = slot(tet[1]), c = slot(tet[2]), d = slot(tet[3]);
          const double sign = fem::tet_volume(ideal[a], ideal[b], ideal[c], ideal[d]) > 0 ? 1 : -1;
          const double vol = sign * fem::tet_volume(actual[a], actual[b], actual[c], actual[d]);
          const double angle = vol > 0 ? min_dihedral_deg(actual[a], actual[b], actual[c], actual[d]) : 0;
          worst = std::min(worst, angle);
          if (angle < threshold) {
            ok = false;
            if (first_bad && first_bad->empty()) {
              std::ostringstream m;
              const Vector3d centroid = 0.25 * (actual[a] + actual[b] + actual[c] + actual[d]);
              m << (vol > 0 ? "a tet of " + std::to_string(angle) + " degrees" : std::string("an inverted tet")) << " at ("
                << centroid.x() << ", " << centroid.y() << ", " << centroid.z() << ")";
              *first_bad = m.str();
            }
            break;
          }
          if (keep) {
            if (sign < 0) std::swap(tet[2], tet[3]);
            out.tets.push_back(tet);
          }
        }
      }
      if (!ok)
        for (int v : t) bad[size_t(v)] = 1;
    }
    out.min_dihedral_deg = worst;
    return bad;
  };

  // Where columns cross or flatten: first average their directions with
  // their neighbours' and cast again; then (converging columns in a concave
  // crease of the exterior, which averaging does not separate) relax their
  // ends over the exterior: each end moves to the exterior point nearest the
  // mean of its neighbours' ends. The region widens by one ring each round.
  // Gives up early when the columns below min_dihedral_deg stop decreasing
  // (a wall bridge between two lumens at a bifurcation: columns from both
  // sides meet inside it, which no smoothing undoes).
  // With bridges, columns that stay invalid join the bridge region instead
  // (a ring around them too), up to kAbsorb times.
  std::vector<char> smoothed(nv, 0);
  long fewest = long(nv) + 1;
  int stalled = 0, absorbed = 0;
  int creases = 0;
  constexpr int kAbsorb = 4;
  for (int round = 0;; ++round) {
    const auto bad = build(false, nullptr, in.target_dihedral_deg);
    std::vector<int> region;
    for (size_t v = 0; v < nv; ++v)
      if (bad[v]) region.push_back(int(v));
    if (region.empty()) break;
    const auto below = build(false, nullptr, in.min_dihedral_deg);
    const long failing = long(std::count(below.begin(), below.end(), 1));
    if (failing < fewest) fewest = failing, stalled = 0;
    else if (failing > 0) ++stalled;
    if (round == in.smoothing_rounds || stalled == kStall) {
      std::string where;
      const auto failed = build(false, &where, in.min_dihedral_deg);
      if (std::count(failed.begin(), failed.end(), 1) == 0) break;
      // Only when every edge-connected group of them comes within two rings
      // of the bridge region: elsewhere (along a crease of the exterior) the
      // region would be a thin strip, its fill all slivers.
      bool beside = in.bridges && absorbed < kAbsorb;
      const auto near = with_rings(bridge, 2);
      std::vector<int> group(nv, -1);
      for (size_t v0 = 0; v0 < nv && beside; ++v0) {
        if (!failed[v0] || group[v0] >= 0) continue;
        bool touches = false;
        std::vector<int> stack = {int(v0)};
        group[v0] = int(v0);
        while (!stack.empty()) {
          const auto v = size_t(stack.back());
          stack.pop_back();
          for (int w : ring[v]) {
            touches = touches || near[size_t(w)];
            if (failed[size_t(w)] && group[size_t(w)] < 0) group[size_t(w)] = int(v0), stack.push_back(w);
          }
        }
        beside = touches;
      }
      if (beside) {
        widen_bridge(failed, 1);
        ++absorbed, fewest = long(nv) + 1, stalled = 0, round = -1;
        continue;
      }
      // Elsewhere (two branch origins close together, a tight crease) a
      // region of their own, wider (kBridgeRings), so that its fill is not a
      // thin strip: the Delaunay fill stays local instead of the whole wall
      // being meshed again. Up to kAbsorb times too.
      if (in.bridges && creases < kAbsorb) {
        widen_bridge(failed, kBridgeRings);
        ++creases, fewest = long(nv) + 1, stalled = 0, round = -1;
        continue;
      }
      out.failure = std::to_string(std::count(failed.begin(), failed.end(), 1)) + " of " + std::to_string(nv) + " wall columns stay invalid after " +
                    std::to_string(round) + " rounds of smoothing" + (where.empty() ? "" : ", e.g. " + where);
      return out;
    }
    std::vector<char> grow(nv, 0);
    for (int v : region) {
      grow[size_t(v)] = 1;
      for (int w : ring[size_t(v)]) grow[size_t(w)] = 1;
    }
    std::vector<int> moved;
    for (size_t v = 0; v < nv; ++v)
      if (grow[v] && !bridge[v]) moved.push_back(int(v)), smoothed[v] = 1;
    if (round < in.smoothing_rounds / 2) {
      std::vector<Vector3d> next = dir;
      for (int v : moved) {
        Vector3d sum = dir[size_t(v)];
        for (int w : ring[size_t(v)]) sum += dir[size_t(w)];
        next[size_t(v)] = sum.normalized();
      }
      dir = next;
      for (int v : moved) turn_to_caps(size_t(v));
      cast(moved);
    } else {
      std::vector<Vector3d> mean;
      std::vector<int> free_nodes;
      for (int v : moved) {
        if (rim_cap[size_t(v)] >= 0) continue;  // rim ends stay on the exterior rim
        Vector3d sum = Vector3d::Zero();
        int count = 0;
        for (int w : ring[size_t(v)])
          if (std::isfinite(length[size_t(w)])) sum += position(w, n), ++count;
        if (std::isfinite(length[size_t(v)])) sum += position(v, n), ++count;
        if (count == 0) continue;
        mean.push_back(sum / double(count));
        free_nodes.push_back(v);
      }
      const auto ends = geometry::closest_points(*in.exterior, mean);
      for (size_t i = 0; i < free_nodes.size(); ++i) {
        const auto v = size_t(free_nodes[i]);
        const double l = (ends[i] - X[v]).norm();
        if (!(l > 0)) continue;
        length[v] = l;
        dir[v] = (ends[i] - X[v]) / l;
      }
    }
  }
  out.smoothed_columns = int(std::count(smoothed.begin(), smoothed.end(), 1));

  build(true, nullptr, in.min_dihedral_deg);
  std::vector<char> column(nv, 0);
  for (const auto& t : T)
    if (!in_bridge(t))
      for (int v : t) column[size_t(v)] = 1;
  for (size_t v = 0; v < nv; ++v)
    if (column[v])
      for (int k = 1; k <= n; ++k) out.new_tags.push_back(tag(int(v), k)), out.new_xyz.push_back(position(int(v), k));
  for (const auto& t : T)
    if (!in_bridge(t)) out.exterior.push_back({tag(t[0], n), tag(t[1], n), tag(t[2], n)});
  out.cap_faces.resize(in.caps.size());
  for (const auto& [a, b] : rim) {
    const auto cap = size_t(nearest_cap(in.caps, 0.5 * (X[size_t(a)] + X[size_t(b)])));
    if (bridge[size_t(a)] || bridge[size_t(b)]) {
      out.failure = "the wall bridge reaches the rim of cap " + in.caps[cap].name;
      return out;
    }
    for (int k = 0; k < n; ++k)
      for (const auto& tri : split_quad({tag(a, k), tag(b, k), tag(b, k + 1), tag(a, k + 1)}))
        out.cap_faces[cap].push_back(tri);
  }
  // The bridge region's shell: its interface triangles (normals into the
  // wall), and along each edge it shares with a column triangle that
  // column pair's lateral quads, traversed so as to match the triangle.
  for (size_t i = 0; i < T.size(); ++i) {
    const auto& t = T[i];
    if (!in_bridge(t)) continue;
    out.bridge_shell.push_back({tag(t[0], 0), tag(t[1], 0), tag(t[2], 0)});
    for (int k = 0; k < 3; ++k) {
      const int a = t[size_t(k)], b = t[size_t((k + 1) % 3)];
      for (size_t j : edge_triangles.at(edge_key(a, b)))
        if (j != i && !in_bridge(T[j]))
          for (int layer = 0; layer < n; ++layer)
            for (const auto& tri : split_quad({tag(b, layer), tag(a, layer), tag(a, layer + 1), tag(b, layer + 1)}))
              out.bridge_shell.push_back(tri);
    }
  }
  out.bridge_nodes = int(std::count(bridge.begin(), bridge.end(), 1));
  return out;
}

}  // namespace tunica::mesh
