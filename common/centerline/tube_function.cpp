#include "centerline/tube_function.hpp"

#include <algorithm>
#include <limits>
#include <map>

#include "core/error.hpp"

namespace tunica::centerline {

double tube_function(const Centerline& line, const Eigen::Vector3d& x) {
  const auto& c = line.points;
  const auto& r = line.radii;
  if (c.empty() || r.size() != c.size())
    throw NumericalError("tube function", NAN, "centerline '" + line.outlet + "' has no points or no radii");
  if (c.size() == 1) return (x - c[0]).squaredNorm() - r[0] * r[0];
  double best = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i + 1 < c.size(); ++i) {
    // f(t) = |w - t d|^2 - (r0 + t dr)^2 = a t^2 + b t + k, a quadratic in t.
    const Eigen::Vector3d w = x - c[i], d = c[i + 1] - c[i];
    const double r0 = r[i], dr = r[i + 1] - r[i];
    const double a = d.squaredNorm() - dr * dr, b = -2 * (w.dot(d) + r0 * dr), k = w.squaredNorm() - r0 * r0;
    double f = std::min(k, a + b + k);                      // the two ends
    if (a > 0) {                                            // convex: interior minimum may be lower
      const double t = -b / (2 * a);
      if (t > 0 && t < 1) f = std::min(f, k - b * b / (4 * a));
    }
    best = std::min(best, f);
  }
  return best;
}

bool inside_canal_surface(const Centerline& line, const Eigen::Vector3d& x) {
  return tube_function(line, x) < 0;
}

namespace {
// Distance from x to the polyline of `line`.
double distance_to_line(const Centerline& line, const Eigen::Vector3d& x) {
  double best = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i + 1 < line.points.size(); ++i) {
    const Eigen::Vector3d d = line.points[i + 1] - line.points[i];
    const double t = std::clamp((x - line.points[i]).dot(d) / std::max(d.squaredNorm(), 1e-300), 0.0, 1.0);
    best = std::min(best, (x - line.points[i] - t * d).norm());
  }
  return best;
}
}  // namespace

BranchSplit split_branches(const std::vector<Centerline>& lines, double tolerance) {
  BranchSplit out;
  std::map<std::pair<std::vector<size_t>, int>, int> ids;  // (lines on, blanking) -> group
  for (size_t k = 0; k < lines.size(); ++k) {
    std::vector<int> group, blank, tract;
    for (size_t i = 0; i < lines[k].points.size(); ++i) {
      const auto& x = lines[k].points[i];
      std::vector<size_t> on;
      int b = 0;
      for (size_t j = 0; j < lines.size(); ++j) {
        if (j == k || distance_to_line(lines[j], x) < tolerance * lines[k].radii[i]) on.push_back(j);
        else if (inside_canal_surface(lines[j], x)) b = 1;
      }
      const auto key = std::make_pair(on, b);
      const auto it = ids.emplace(key, int(ids.size())).first;
      group.push_back(it->second);
      blank.push_back(b);
      tract.push_back(i == 0 ? 0 : tract.back() + (group[i] != group[i - 1] ? 1 : 0));
    }
    out.group.push_back(group);
    out.blanking.push_back(blank);
    out.tract.push_back(tract);
  }
  return out;
}

std::vector<Centerline> centerlines_from_polydata(const data::PolyData& poly) {
  const auto radius = poly.point_data.find("MaximumInscribedSphereRadius");
  if (radius == poly.point_data.end())
    throw InputError("centerlines", "point data", "no MaximumInscribedSphereRadius array");
  const auto names = poly.field_data.find("OutletNames");
  std::vector<Centerline> lines;
  for (size_t k = 0; k < poly.lines.size(); ++k) {
    Centerline l;
    if (names != poly.field_data.end() && k < names->second.size()) l.outlet = names->second[k];
    for (int i : poly.lines[k]) {
      l.points.push_back(poly.points.at(size_t(i)));
      l.radii.push_back(radius->second.values.at(size_t(i)));
    }
    lines.push_back(std::move(l));
  }
  return lines;
}

}  // namespace tunica::centerline
