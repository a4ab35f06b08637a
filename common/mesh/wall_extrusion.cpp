#include "mesh/wall_extrusion.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>
#include <stdexcept>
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

// Column extrusion constants (see the header): a ray that runs off along
// the wall past kRunOff times the distance to the exterior; smoothing gives
// up after kStall rounds without fewer failing columns; a bridge region is
// widened by kBridgeRings rings, and columns are absorbed into one up to
// kAbsorb times.
constexpr double kRunOff = 2.0;
constexpr int kStall = 8;
constexpr int kBridgeRings = 2;
constexpr int kAbsorb = 4;

long count_set(const std::vector<char>& set) { return long(std::count(set.begin(), set.end(), 1)); }

// The columns over the interface and what they are built from: directions
// and lengths per interface node, the bridge region's nodes.
class Columns {
 public:
  explicit Columns(const WallExtrusionInput& in);
  WallExtrusion run();

 private:
  const WallExtrusionInput& in_;
  const int n_;    // layers
  const size_t nv_;
  data::PolyData surface_;  // the interface, local numbering
  const std::vector<Vector3d>& X_ = surface_.points;
  const std::vector<std::array<int, 3>>& T_ = surface_.triangles;
  std::vector<std::vector<int>> ring_;
  std::vector<Edge> rim_;
  std::vector<int> rim_cap_;  // per node: its cap on a rim, else -1
  std::vector<std::vector<std::array<Vector3d, 2>>> exterior_rims_;  // per cap
  std::map<Edge, std::vector<size_t>> edge_triangles_;
  std::vector<Vector3d> dir_, nearest_;
  std::vector<double> length_;
  double thickness_ = 0;
  long reentries_ = 0;
  std::vector<char> bridge_;  // no column here (WallExtrusionInput::bridges)
  // The exterior's and the lumen's AABB trees, once for every round of casts.
  const geometry::SurfaceProjector exterior_, lumen_;
  WallExtrusion out_;

  void topology();
  bool measure_thickness();
  void turn_to_caps(size_t v);
  void cast(const std::vector<int>& which);
  bool in_bridge(const std::array<int, 3>& t) const {
    return bridge_[size_t(t[0])] || bridge_[size_t(t[1])] || bridge_[size_t(t[2])];
  }
  std::vector<char> with_rings(std::vector<char> set, int rings) const;
  void widen_bridge(const std::vector<char>& seed, int rings);
  long tag(int v, int k) const { return k == 0 ? in_.node_tags[size_t(v)] : in_.first_tag + long(v) * n_ + (k - 1); }
  // Level k's share of the column: k/n, or the given levels (a layered wall's).
  double level(int k) const { return in_.levels.empty() ? double(k) / n_ : in_.levels[size_t(k)]; }
  Vector3d position(int v, int k) const { return X_[size_t(v)] + level(k) * length_[size_t(v)] * dir_[size_t(v)]; }
  bool column_prisms(const std::array<int, 3>& t, bool keep, std::string* first_bad, double threshold, double& worst);
  std::vector<char> build(bool keep, std::string* first_bad, double threshold);
  std::pair<std::vector<char>, std::vector<char>> check();
  std::vector<char> without_length() const;
  bool every_group_near_bridge(const std::vector<char>& failed) const;
  bool repair();
  void average_directions(const std::vector<int>& moved);
  void relax_ends(const std::vector<int>& moved);
  bool write_columns();
  void write_bridge_shell();
};

Columns::Columns(const WallExtrusionInput& in)
    : in_(in),
      n_(std::max(1, in.layers)),
      nv_(in.node_tags.size()),
      length_(nv_, INFINITY),
      bridge_(nv_, 0),
      exterior_(*in.exterior),
      lumen_(*in.lumen) {
  if (!in.levels.empty() && in.levels.size() != size_t(n_) + 1)
    throw std::invalid_argument("extrude_wall: need layers + 1 levels");
  std::unordered_map<long, int> local;
  for (size_t i = 0; i < nv_; ++i) local[in.node_tags[i]] = int(i);
  surface_.points = in.node_xyz;
  for (const auto& t : in.triangles) surface_.triangles.push_back({local.at(t[0]), local.at(t[1]), local.at(t[2])});
  topology();
}

// Rings, rim nodes and their caps (lumen rims lie on the cap planes), the
// exterior's rims per cap (for the columns of the rim nodes).
void Columns::topology() {
  ring_.resize(nv_);
  for (const auto& t : T_)
    for (int k = 0; k < 3; ++k) ring_[size_t(t[size_t(k)])].push_back(t[size_t((k + 1) % 3)]);
  for (auto& r : ring_) {
    std::sort(r.begin(), r.end());
    r.erase(std::unique(r.begin(), r.end()), r.end());
  }
  rim_ = boundary_edges(T_);
  rim_cap_.assign(nv_, -1);
  for (const auto& [a, b] : rim_) rim_cap_[size_t(a)] = rim_cap_[size_t(b)] = int(nearest_cap(in_.caps, X_[size_t(a)]));
  exterior_rims_.resize(in_.caps.size());
  const auto& E = *in_.exterior;
  for (const auto& [a, b] : boundary_edges(E.triangles)) {
    const Vector3d &p = E.points[size_t(a)], &q = E.points[size_t(b)];
    exterior_rims_[nearest_cap(in_.caps, 0.5 * (p + q))].push_back({p, q});
  }
  for (size_t i = 0; i < T_.size(); ++i)
    for (int k = 0; k < 3; ++k) edge_triangles_[edge_key(T_[i][size_t(k)], T_[i][size_t((k + 1) % 3)])].push_back(i);
}

// Directions: the area-weighted normals (those along which quality.cpp
// counts the elements across); the wall's median thickness along them.
bool Columns::measure_thickness() {
  dir_ = vertex_normals(surface_);
  std::vector<double> finite;
  for (size_t v = 0; v < nv_; ++v)
    if (const double t = exterior_.ray_hit(X_[v], dir_[v], 0); std::isfinite(t)) finite.push_back(t);
  if (finite.empty()) {
    out_.failure = "no interface normal meets the exterior";
    return false;
  }
  std::nth_element(finite.begin(), finite.begin() + long(finite.size() / 2), finite.end());
  thickness_ = finite[finite.size() / 2];
  return true;
}

// A direction turned into the cap plane near a cap (a rim node's into it).
void Columns::turn_to_caps(size_t v) {
  if (rim_cap_[v] >= 0) {
    const Vector3d& c = in_.caps[size_t(rim_cap_[v])].normal;
    dir_[v] = (dir_[v] - dir_[v].dot(c) * c).normalized();
    return;
  }
  for (const auto& cap : in_.caps) {
    const double axial = std::abs((X_[v] - cap.center).dot(cap.normal));
    const double radial = ((X_[v] - cap.center) - (X_[v] - cap.center).dot(cap.normal) * cap.normal).norm();
    if (radial > 1.5 * cap.radius + 2 * thickness_) continue;
    const double w = std::max(0.0, 1.0 - axial / (2 * thickness_));
    if (w > 0) dir_[v] = (dir_[v] - w * dir_[v].dot(cap.normal) * cap.normal).normalized();
  }
}

// Column lengths: to the exterior along each direction (a rim node's to the
// exterior's rim in the cap plane). A ray that runs off along the wall
// (more than kRunOff times the distance to the exterior: past a junction's
// crease) or meets the lumen again first takes the column to the nearest
// exterior point instead.
void Columns::cast(const std::vector<int>& which) {
  for (int i : which) {
    const auto v = size_t(i);
    if (rim_cap_[v] >= 0) {
      const auto cap = size_t(rim_cap_[v]);
      length_[v] = ray_to_segments(X_[v], dir_[v], in_.caps[cap].normal, exterior_rims_[cap]);
      continue;
    }
    const double hit = exterior_.ray_hit(X_[v], dir_[v], 0);
    const double back = lumen_.ray_hit(X_[v], dir_[v], 0.05 * thickness_);
    const double closest = (nearest_[v] - X_[v]).norm();
    reentries_ += back < hit;
    if (back < hit && in_.bridges) bridge_[v] = 1;
    if (back < hit || !(hit <= kRunOff * closest)) {
      dir_[v] = (nearest_[v] - X_[v]) / closest;
      length_[v] = closest;
    } else {
      length_[v] = hit;
    }
  }
}

std::vector<char> Columns::with_rings(std::vector<char> set, int rings) const {
  for (int r = 0; r < rings; ++r) {
    std::vector<char> next = set;
    for (size_t v = 0; v < nv_; ++v)
      if (set[v])
        for (int w : ring_[v]) next[size_t(w)] = 1;
    set.swap(next);
  }
  return set;
}

// The region left to the bridge fill grows by `seed` and rings around it,
// so that the columns beside it do not lean into it.
void Columns::widen_bridge(const std::vector<char>& seed, int rings) {
  const auto front = with_rings(seed, rings);
  for (size_t v = 0; v < nv_; ++v) bridge_[v] = bridge_[v] || front[v];
  // A column node where the region meets it in two fans (more than two of
  // its edges between a bridge and a column triangle) would pinch the
  // region's shell there: it joins the region, until none is left.
  for (bool changed = true; changed;) {
    changed = false;
    std::vector<int> mixed(nv_, 0);
    for (const auto& [e, tris] : edge_triangles_)
      if (tris.size() == 2 && in_bridge(T_[tris[0]]) != in_bridge(T_[tris[1]]))
        ++mixed[size_t(e.first)], ++mixed[size_t(e.second)];
    for (size_t v = 0; v < nv_; ++v)
      if (!bridge_[v] && mixed[v] > 2) bridge_[v] = 1, changed = true;
  }
}

// The n split prisms over triangle t, checked against `threshold` (the
// smallest dihedral angle; inverted counts as 0) and kept with `keep`;
// false at the first bad one, described in `first_bad` if still empty.
bool Columns::column_prisms(const std::array<int, 3>& t, bool keep, std::string* first_bad, double threshold,
                            double& worst) {
  // The sign each split tet has in a straight prism over this triangle.
  const Vector3d up = (X_[size_t(t[1])] - X_[size_t(t[0])]).cross(X_[size_t(t[2])] - X_[size_t(t[0])]);
  const double h = std::sqrt(up.norm());
  for (int k = 0; k < n_; ++k) {
    // Prism slots: bottom 0-2, top 3-5 (tags p, ideal and actual positions).
    std::array<long, 6> p;
    std::array<Vector3d, 6> ideal, actual;
    for (int i = 0; i < 3; ++i) {
      const int v = t[size_t(i)];
      p[size_t(i)] = tag(v, k), p[size_t(i + 3)] = tag(v, k + 1);
      ideal[size_t(i)] = X_[size_t(v)], ideal[size_t(i + 3)] = X_[size_t(v)] + h * up.normalized();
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
        if (first_bad && first_bad->empty()) {
          std::ostringstream m;
          const Vector3d centroid = 0.25 * (actual[a] + actual[b] + actual[c] + actual[d]);
          m << (vol > 0 ? "a tet of " + std::to_string(angle) + " degrees" : std::string("an inverted tet")) << " at ("
            << centroid.x() << ", " << centroid.y() << ", " << centroid.z() << ")";
          *first_bad = m.str();
        }
        return false;
      }
      if (keep) {
        if (sign < 0) std::swap(tet[2], tet[3]);
        out_.tets.push_back(tet);
        out_.tet_step.push_back(k);
      }
    }
  }
  return true;
}

// The column nodes off the bridge whose cast found no length.
std::vector<char> Columns::without_length() const {
  std::vector<char> none(nv_, 0);
  for (size_t v = 0; v < nv_; ++v)
    if (!bridge_[v] && (!std::isfinite(length_[v]) || !(length_[v] > 0))) none[v] = 1;
  return none;
}

// Builds (or only checks) the columns off the bridge; the nodes of bad ones.
std::vector<char> Columns::build(bool keep, std::string* first_bad, double threshold) {
  std::vector<char> bad = without_length();
  double worst = 180;
  for (const auto& t : T_) {
    if (in_bridge(t)) continue;
    if (bad[size_t(t[0])] || bad[size_t(t[1])] || bad[size_t(t[2])] ||
        !column_prisms(t, keep, first_bad, threshold, worst))
      for (int v : t) bad[size_t(v)] = 1;
  }
  out_.min_dihedral_deg = worst;
  return bad;
}

// build(false, nullptr, t) for t = the target and the floor, in one pass
// over the prisms (each triangle's split tets measured once).
std::pair<std::vector<char>, std::vector<char>> Columns::check() {
  std::vector<char> target = without_length(), floor = target;
  double worst = 180;
  auto any = [](const std::vector<char>& set, const std::array<int, 3>& t) {
    return set[size_t(t[0])] || set[size_t(t[1])] || set[size_t(t[2])];
  };
  for (const auto& t : T_) {
    if (in_bridge(t)) continue;
    const bool to_target = any(target, t), to_floor = any(floor, t);
    double mine = 180;
    const bool above_floor = (to_target && to_floor) || column_prisms(t, false, nullptr, in_.min_dihedral_deg, mine);
    worst = std::min(worst, mine);
    if (to_target || !above_floor || mine < in_.target_dihedral_deg)
      for (int v : t) target[size_t(v)] = 1;
    if (to_floor || !above_floor)
      for (int v : t) floor[size_t(v)] = 1;
  }
  out_.min_dihedral_deg = worst;
  return {target, floor};
}

// Whether every edge-connected group of failed nodes comes within two
// rings of the bridge region.
bool Columns::every_group_near_bridge(const std::vector<char>& failed) const {
  const auto near = with_rings(bridge_, 2);
  std::vector<int> group(nv_, -1);
  for (size_t v0 = 0; v0 < nv_; ++v0) {
    if (!failed[v0] || group[v0] >= 0) continue;
    bool touches = false;
    std::vector<int> stack = {int(v0)};
    group[v0] = int(v0);
    while (!stack.empty()) {
      const auto v = size_t(stack.back());
      stack.pop_back();
      for (int w : ring_[v]) {
        touches = touches || near[size_t(w)];
        if (failed[size_t(w)] && group[size_t(w)] < 0) group[size_t(w)] = int(v0), stack.push_back(w);
      }
    }
    if (!touches) return false;
  }
  return true;
}

// Moved columns' directions averaged with their neighbours', cast again.
void Columns::average_directions(const std::vector<int>& moved) {
  std::vector<Vector3d> next = dir_;
  for (int v : moved) {
    Vector3d sum = dir_[size_t(v)];
    for (int w : ring_[size_t(v)]) sum += dir_[size_t(w)];
    next[size_t(v)] = sum.normalized();
  }
  dir_ = next;
  for (int v : moved) turn_to_caps(size_t(v));
  cast(moved);
}

// Each moved column's end to the exterior point nearest the mean of its
// neighbours' ends (rim ends stay on the exterior rim).
void Columns::relax_ends(const std::vector<int>& moved) {
  std::vector<Vector3d> mean;
  std::vector<int> free_nodes;
  for (int v : moved) {
    if (rim_cap_[size_t(v)] >= 0) continue;
    Vector3d sum = Vector3d::Zero();
    int count = 0;
    for (int w : ring_[size_t(v)])
      if (std::isfinite(length_[size_t(w)])) sum += position(w, n_), ++count;
    if (std::isfinite(length_[size_t(v)])) sum += position(v, n_), ++count;
    if (count == 0) continue;
    mean.push_back(sum / double(count));
    free_nodes.push_back(v);
  }
  for (size_t i = 0; i < free_nodes.size(); ++i) {
    const auto v = size_t(free_nodes[i]);
    const Vector3d end = exterior_.closest(mean[i]);
    const double l = (end - X_[v]).norm();
    if (!(l > 0)) continue;
    length_[v] = l;
    dir_[v] = (end - X_[v]) / l;
  }
}

// Where columns cross or flatten: first average their directions with
// their neighbours' and cast again; then (converging columns in a concave
// crease of the exterior, which averaging does not separate) relax their
// ends over the exterior. The region widens by one ring each round. Gives
// up early when the columns below min_dihedral_deg stop decreasing (a wall
// bridge between two lumens at a bifurcation: columns from both sides meet
// inside it, which no smoothing undoes). With bridges, columns that stay
// invalid join the bridge region instead (a ring around them too), up to
// kAbsorb times; false (out_.failure) when they stay invalid.
bool Columns::repair() {
  std::vector<char> smoothed(nv_, 0);
  std::vector<Vector3d> best_dir;
  std::vector<double> best_length;
  long fewest = long(nv_) + 1;
  int stalled = 0, absorbed = 0, creases = 0;
  for (int round = 0;; ++round) {
    const auto [bad, under_floor] = check();
    if (count_set(bad) == 0) break;
    const long failing = count_set(under_floor);
    if (failing < fewest) fewest = failing, stalled = 0, best_dir = dir_, best_length = length_;
    else if (failing > 0) ++stalled;
    if (round == in_.smoothing_rounds || stalled == kStall) {
      // The rounds' best state is the one to judge (smoothing can undo some).
      dir_ = best_dir, length_ = best_length;
      std::string where;
      const auto failed = build(false, &where, in_.min_dihedral_deg);
      if (count_set(failed) == 0) break;
      // Beside a bridge: into its region. Elsewhere (two branch origins
      // close together, a tight crease) only in a region of their own, wider
      // (kBridgeRings), so that its fill is not a thin strip of slivers: the
      // Delaunay fill stays local instead of the whole wall being meshed again.
      const bool beside = in_.bridges && absorbed < kAbsorb && every_group_near_bridge(failed);
      if (beside || (in_.bridges && creases < kAbsorb)) {
        widen_bridge(failed, beside ? 1 : kBridgeRings);
        ++(beside ? absorbed : creases), fewest = long(nv_) + 1, stalled = 0, round = -1;
        continue;
      }
      out_.failure = std::to_string(count_set(failed)) + " of " + std::to_string(nv_) +
                     " wall columns stay invalid after " + std::to_string(round) + " rounds of smoothing" +
                     (where.empty() ? "" : ", e.g. " + where);
      return false;
    }
    std::vector<int> moved;
    const auto grown = with_rings(bad, 1);
    for (size_t v = 0; v < nv_; ++v)
      if (grown[v] && !bridge_[v]) moved.push_back(int(v)), smoothed[v] = 1;
    if (round < in_.smoothing_rounds / 2) average_directions(moved);
    else relax_ends(moved);
  }
  out_.smoothed_columns = int(count_set(smoothed));
  return true;
}

// The columns' nodes, their top triangles and the caps' lateral faces.
bool Columns::write_columns() {
  build(true, nullptr, in_.min_dihedral_deg);
  std::vector<char> column(nv_, 0);
  for (const auto& t : T_)
    if (!in_bridge(t))
      for (int v : t) column[size_t(v)] = 1;
  for (size_t v = 0; v < nv_; ++v)
    if (column[v])
      for (int k = 1; k <= n_; ++k) out_.new_tags.push_back(tag(int(v), k)), out_.new_xyz.push_back(position(int(v), k));
  for (const auto& t : T_)
    if (!in_bridge(t)) out_.exterior.push_back({tag(t[0], n_), tag(t[1], n_), tag(t[2], n_)});
  out_.cap_faces.resize(in_.caps.size());
  for (const auto& [a, b] : rim_) {
    const auto cap = size_t(nearest_cap(in_.caps, 0.5 * (X_[size_t(a)] + X_[size_t(b)])));
    if (bridge_[size_t(a)] || bridge_[size_t(b)]) {
      out_.failure = "the wall bridge reaches the rim of cap " + in_.caps[cap].name;
      return false;
    }
    for (int k = 0; k < n_; ++k)
      for (const auto& tri : split_quad({tag(a, k), tag(b, k), tag(b, k + 1), tag(a, k + 1)}))
        out_.cap_faces[cap].push_back(tri);
  }
  return true;
}

// The bridge region's shell: its interface triangles (normals into the
// wall), and along each edge it shares with a column triangle that column
// pair's lateral quads, traversed so as to match the triangle.
void Columns::write_bridge_shell() {
  for (size_t i = 0; i < T_.size(); ++i) {
    const auto& t = T_[i];
    if (!in_bridge(t)) continue;
    out_.bridge_shell.push_back({tag(t[0], 0), tag(t[1], 0), tag(t[2], 0)});
    for (int k = 0; k < 3; ++k) {
      const int a = t[size_t(k)], b = t[size_t((k + 1) % 3)];
      for (size_t j : edge_triangles_.at(edge_key(a, b)))
        if (j != i && !in_bridge(T_[j]))
          for (int layer = 0; layer < n_; ++layer)
            for (const auto& tri : split_quad({tag(b, layer), tag(a, layer), tag(a, layer + 1), tag(b, layer + 1)}))
              out_.bridge_shell.push_back(tri);
    }
  }
  out_.bridge_nodes = int(count_set(bridge_));
}

WallExtrusion Columns::run() {
  if (!measure_thickness()) return out_;
  for (size_t v = 0; v < nv_; ++v) turn_to_caps(v);
  nearest_.resize(nv_);
  for (size_t v = 0; v < nv_; ++v) nearest_[v] = exterior_.closest(X_[v]);
  std::vector<int> all(nv_);
  for (size_t v = 0; v < nv_; ++v) all[v] = int(v);
  cast(all);
  // A column meeting the lumen again crosses a wall bridge between two lumens
  // (the divider of a bifurcation): columns from both sides would meet in it.
  if (reentries_ > 0 && !in_.bridges) {
    out_.failure = std::to_string(reentries_) + " of " + std::to_string(nv_) +
                   " wall columns meet the lumen again (a wall bridge between two lumens)";
    return out_;
  }
  if (reentries_ > 0) widen_bridge(bridge_, kBridgeRings);
  if (!repair() || !write_columns()) return out_;
  write_bridge_shell();
  return out_;
}

}  // namespace

WallExtrusion extrude_wall(const WallExtrusionInput& in) { return Columns(in).run(); }

}  // namespace tunica::mesh
