#include "mesh/size_field.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

namespace tunica::mesh {
using Eigen::Vector3d;

std::vector<Vector3d> vertex_normals(const data::PolyData& s) {
  std::vector<Vector3d> n(s.points.size(), Vector3d::Zero());
  for (const auto& t : s.triangles) {
    const Vector3d a = (s.points[size_t(t[1])] - s.points[size_t(t[0])])
                           .cross(s.points[size_t(t[2])] - s.points[size_t(t[0])]);
    for (int v : t) n[size_t(v)] += a;
  }
  for (auto& v : n)
    if (v.norm() > 0) v.normalize();
  return n;
}

namespace {

// A few Jacobi passes of neighbour averaging: the ray lengths are noisy where a
// ray grazes a junction, the size they give should not be.
void smooth_on_surface(const data::PolyData& s, std::vector<double>& f, int passes) {
  std::vector<std::vector<int>> ring(s.points.size());
  for (const auto& t : s.triangles)
    for (int k = 0; k < 3; ++k) ring[size_t(t[k])].push_back(t[(k + 1) % 3]);
  for (int p = 0; p < passes; ++p) {
    std::vector<double> g = f;
    for (size_t v = 0; v < f.size(); ++v) {
      if (ring[v].empty()) continue;
      double sum = f[v];
      for (int w : ring[v]) sum += f[size_t(w)];
      g[v] = sum / double(ring[v].size() + 1);
    }
    f.swap(g);
  }
}

// Limits the slope of f along the surface: f(v) <= f(w) + slope |v - w| for
// neighbours, by relaxation. A branch joining a much larger vessel then gets a
// size and a layer thickness that change gradually, not within one element
// (the layer's prisms shear into slivers where its thickness jumps).
void limit_gradient(const data::PolyData& s, std::vector<double>& f, double slope) {
  for (int pass = 0; pass < 200; ++pass) {
    bool changed = false;
    for (const auto& t : s.triangles)
      for (int k = 0; k < 3; ++k) {
        const auto a = size_t(t[k]), b = size_t(t[(k + 1) % 3]);
        const double d = slope * (s.points[a] - s.points[b]).norm();
        if (f[a] > f[b] + d) f[a] = f[b] + d, changed = true;
        if (f[b] > f[a] + d) f[b] = f[a] + d, changed = true;
      }
    if (!changed) break;
  }
}

}  // namespace

SizeField::SizeField(const data::PolyData& lumen, const data::PolyData& exterior, const SizeRule& rule)
    : rule_(rule), locator_(std::make_unique<geometry::PointLocator>(lumen.points)) {
  const auto normals = vertex_normals(lumen);
  measure_radius(lumen, normals);
  thickness_.assign(lumen.points.size(), 0);
  if (!exterior.triangles.empty()) {
    thickness_ = geometry::ray_hit_distances(exterior, lumen.points, normals, 0);
    for (double& t : thickness_)
      if (!std::isfinite(t)) t = INFINITY;
    // A ray leaving at a rim can miss the exterior: it takes its neighbours' value.
    std::vector<double> known;
    for (double t : thickness_)
      if (std::isfinite(t)) known.push_back(t);
    std::nth_element(known.begin(), known.begin() + long(known.size() / 2), known.end());
    for (double& t : thickness_)
      if (!std::isfinite(t)) t = known.empty() ? 0 : known[known.size() / 2];
    // Across a wall bridge (a bifurcation's divider) the wall ends at the other lumen.
    const double skip = known.empty() ? 0 : 0.05 * known[known.size() / 2];
    const auto back = geometry::ray_hit_distances(lumen, lumen.points, normals, skip);
    for (size_t v = 0; v < thickness_.size(); ++v) thickness_[v] = std::min(thickness_[v], back[v]);
    smooth_on_surface(lumen, thickness_, 3);
  }
  // An extruded wall with no count asked gets layers about one element size
  // thick (split prisms are best near height = side), at least one.
  layers_ = rule_.wall_elements;
  if (rule_.wall_layers && layers_ <= 0 && !exterior.triangles.empty()) {
    std::vector<double> per_size;
    for (size_t v = 0; v < radius_.size(); ++v) per_size.push_back(thickness_[v] / fluid_size(v));
    std::nth_element(per_size.begin(), per_size.begin() + long(per_size.size() / 2), per_size.end());
    layers_ = std::max(1, int(std::lround(per_size[per_size.size() / 2])));
  }
  min_size_ = INFINITY, max_size_ = 0;
  for (size_t v = 0; v < radius_.size(); ++v) {
    const double h = std::min(fluid_size(v), exterior.triangles.empty() ? INFINITY : wall_size(v));
    min_size_ = std::min(min_size_, h), max_size_ = std::max(max_size_, h);
  }
}

void SizeField::measure_radius(const data::PolyData& lumen, const std::vector<Vector3d>& normals) {
  // The contours' radius, when the surface stage wrote it (geometry::RadiusField):
  // exact on a tube and at a flow divider, where a ray misreads.
  if (const auto it = lumen.point_data.find("LocalRadius"); it != lumen.point_data.end()) {
    radius_ = it->second.values;
    if (radius_.size() == lumen.points.size() &&
        std::all_of(radius_.begin(), radius_.end(), [](double r) { return r > 0 && std::isfinite(r); })) {
      limit_gradient(lumen, radius_, kRadiusSlope);
      radius_from_contours_ = true;
      return;
    }
  }
  std::vector<Vector3d> inward(normals.size());
  for (size_t v = 0; v < normals.size(); ++v) inward[v] = -normals[v];
  double extent = 0;
  for (const auto& p : lumen.points) extent = std::max(extent, (p - lumen.points[0]).norm());
  const double skip = 1e-6 * extent;
  // An open wall (caps dropped) lets rays near a rim escape: those take the
  // median radius, then the smoothing blends them in.
  radius_ = geometry::ray_hit_distances(lumen, lumen.points, inward, skip);
  std::vector<double> finite;
  for (double& d : radius_)
    if (std::isfinite(d)) finite.push_back(d *= 0.5);
  std::nth_element(finite.begin(), finite.begin() + long(finite.size() / 2), finite.end());
  const double median = finite.empty() ? extent : finite[finite.size() / 2];
  for (double& d : radius_)
    if (!std::isfinite(d)) d = median;
  // The ray misreads a flow divider (its inward ray runs far up the parent
  // vessel): the radius is also bounded by the smallest radius of curvature,
  // |x_v - x_w| / |n_v - n_w| over the edges at v, which on a tube is r.
  for (const auto& t : lumen.triangles)
    for (int k = 0; k < 3; ++k) {
      const auto a = size_t(t[k]), b = size_t(t[(k + 1) % 3]);
      const double turn = (normals[a] - normals[b]).norm();
      if (!(turn > 0)) continue;
      const double curvature_radius = (lumen.points[a] - lumen.points[b]).norm() / turn;
      radius_[a] = std::min(radius_[a], curvature_radius);
      radius_[b] = std::min(radius_[b], curvature_radius);
    }
  smooth_on_surface(lumen, radius_, 5);
  limit_gradient(lumen, radius_, kRadiusSlope);
}

double SizeField::fluid_size(size_t v) const {
  if (rule_.absolute > 0) return rule_.absolute;
  return std::clamp(rule_.relative * radius_[v], rule_.min > 0 ? rule_.min : 0.0, rule_.max > 0 ? rule_.max : INFINITY);
}

double SizeField::wall_size(size_t v) const {
  const double fluid = fluid_size(v);
  if (thickness_[v] <= 0) return fluid;
  if (rule_.wall_layers) return std::min(fluid, rule_.thinnest_layer * thickness_[v] / (layers_ * rule_.layer_aspect));
  if (rule_.wall_elements <= 0) return fluid;
  // A Delaunay wall is sized for one element across: the bisection of
  // wall_refinement.hpp makes the count asked. Sized for n across instead
  // (1.5 t / n), the interface and the layer on it took that size too:
  // visceral-aorta at coarse, 2 asked, 1.28 M tetrahedra in 2 min 16 s
  // (7.06 / 8.18 deg); sized for one, 0.49 M in 59 s (7.19 / 10.17 deg),
  // 2 across at every ray either way.
  return std::min(fluid, kAcross * thickness_[v]);
}

double SizeField::size(const Vector3d& x, SizeRegion region) const {
  const auto v = size_t(locator_->nearest(x));
  switch (region) {
    case SizeRegion::fluid: return fluid_size(v);
    case SizeRegion::wall:
    case SizeRegion::interface: return wall_size(v);
    case SizeRegion::bridge:
      // No coarser than the interface beside it: a thin fill meshed on its
      // boundary nodes alone is all slivers.
      return thickness_[v] > 0 && layers_ > 0 ? std::min(wall_size(v), kAcross * thickness_[v] / layers_) : wall_size(v);
  }
  return fluid_size(v);
}

}  // namespace tunica::mesh
