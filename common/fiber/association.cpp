#include "fiber/association.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace tunica::fiber {

double ScalingFunction::operator()(double t) const {
  t = std::clamp(t, 0.0, 1.0);
  const double s = form == Form::kPower ? std::pow(t, exponent) : t * t * (3 - 2 * t);
  return epsilon + (1 - epsilon) * s;
}

namespace {

// Index of the point where `line` crosses the canal surface of `other`: after
// a first run inside it from the start, the first point outside; a line
// entering it from outside, the last point before. -1 if it never enters or
// never leaves.
int canal_exit(const centerline::Centerline& line, const centerline::Centerline& other) {
  const int n = int(line.points.size());
  int i = 0;
  while (i < n && !centerline::inside_canal_surface(other, line.points[size_t(i)])) ++i;
  if (i == n) return -1;  // never inside
  if (i > 0) return i - 1;
  while (i < n && centerline::inside_canal_surface(other, line.points[size_t(i)])) ++i;
  return i < n ? i : -1;
}

std::vector<Vec3> unit_tangents(const std::vector<Vec3>& p) {
  const size_t n = p.size();
  std::vector<Vec3> t(n);
  for (size_t i = 0; i < n; ++i) {
    // Central differences, widened over repeated points; one-sided at the ends.
    size_t a = i, b = i;
    Vec3 d = Vec3::Zero();
    while (d.norm() <= 1e-14 && (a > 0 || b + 1 < n)) {
      if (a > 0) --a;
      if (b + 1 < n) ++b;
      d = p[b] - p[a];
    }
    t[i] = d.norm() > 1e-14 ? Vec3(d.normalized()) : Vec3::UnitZ();
  }
  return t;
}

}  // namespace

std::vector<Bifurcation> find_bifurcations(const std::vector<centerline::Centerline>& lines) {
  std::vector<Bifurcation> out;
  for (size_t k = 0; k < lines.size(); ++k)
    for (size_t l = k + 1; l < lines.size(); ++l) {
      const int exit_l = canal_exit(lines[l], lines[k]), exit_k = canal_exit(lines[k], lines[l]);
      if (exit_l < 0 || exit_k < 0) continue;
      const double r_k = lines[k].radii[size_t(exit_k)], r_l = lines[l].radii[size_t(exit_l)];
      Bifurcation b;
      // Ties go to the earlier line (the inlet branch comes first).
      const bool k_parent = r_k >= r_l;
      b.parent = int(k_parent ? k : l), b.child = int(k_parent ? l : k);
      b.parent_exit = k_parent ? exit_k : exit_l, b.child_exit = k_parent ? exit_l : exit_k;
      b.parent_radius = std::max(r_k, r_l), b.child_radius = std::min(r_k, r_l);
      out.push_back(b);
    }
  return out;
}

std::vector<std::vector<double>> scaled_radii(const std::vector<centerline::Centerline>& lines,
                                              const std::vector<Bifurcation>& bifurcations,
                                              const ScalingFunction& phi) {
  std::vector<std::vector<double>> factor(lines.size());
  for (size_t k = 0; k < lines.size(); ++k) factor[k].assign(lines[k].points.size(), 1.0);
  std::vector<std::unique_ptr<geometry::PointLocator>> locators(lines.size());
  for (const auto& b : bifurcations) {
    auto& locator = locators[size_t(b.parent)];
    if (!locator) locator = std::make_unique<geometry::PointLocator>(lines[size_t(b.parent)].points);
    const auto& parent = lines[size_t(b.parent)];
    const auto& child = lines[size_t(b.child)];
    for (size_t j = 0; j < child.points.size(); ++j) {
      double d = 0;
      const int i = locator->nearest(child.points[j], &d);
      const double t = d / parent.radii[size_t(i)];
      if (t < 1.0) factor[size_t(b.child)][j] = std::min(factor[size_t(b.child)][j], phi(t));
    }
  }
  std::vector<std::vector<double>> radii(lines.size());
  for (size_t k = 0; k < lines.size(); ++k) {
    radii[k] = lines[k].radii;
    for (size_t j = 0; j < radii[k].size(); ++j) radii[k][j] *= factor[k][j];
  }
  return radii;
}

CenterlineNetwork::CenterlineNetwork(std::vector<centerline::Centerline> lines, std::vector<std::vector<double>> radii)
    : lines_(std::move(lines)), radii_(std::move(radii)) {
  if (radii_.empty())
    for (const auto& l : lines_) radii_.push_back(l.radii);
  if (radii_.size() != lines_.size()) throw std::invalid_argument("CenterlineNetwork: one radius list per line");
  for (size_t k = 0; k < lines_.size(); ++k) {
    if (lines_[k].points.size() < 2 || radii_[k].size() != lines_[k].points.size())
      throw std::invalid_argument("CenterlineNetwork: a line needs >= 2 points and one radius per point");
    tangents_.push_back(unit_tangents(lines_[k].points));
    locators_.push_back(std::make_unique<geometry::PointLocator>(lines_[k].points));
    constexpr size_t kChunk = 24;
    std::vector<Chunk> chunks;
    for (size_t b = 0; b < lines_[k].points.size(); b += kChunk) {
      Chunk c;
      c.lo = c.hi = lines_[k].points[b];
      for (size_t i = b; i < std::min(b + kChunk, lines_[k].points.size()); ++i) {
        c.lo = c.lo.cwiseMin(lines_[k].points[i]), c.hi = c.hi.cwiseMax(lines_[k].points[i]);
        c.max_radius = std::max(c.max_radius, radii_[k][i]);
      }
      chunks.push_back(c);
    }
    chunks_.push_back(chunks);
  }
}

CenterlineNetwork::~CenterlineNetwork() = default;

Association CenterlineNetwork::associate(const Vec3& x, Metric metric, int exclude) const {
  // Lower bounds of d^k / r^k per line (relative metric; d^k for the
  // absolute one, only to order the lines); lines in increasing bound, so
  // that the first searches set a best that prunes the others.
  const size_t n = lines_.size();
  constexpr size_t kMaxLines = 64;
  std::array<std::pair<double, int>, kMaxLines> order_store;
  std::vector<std::pair<double, int>> order_heap;
  std::pair<double, int>* order = n <= kMaxLines ? order_store.data() : (order_heap.resize(n), order_heap.data());
  size_t m = 0;
  for (size_t k = 0; k < n; ++k) {
    if (int(k) == exclude) continue;
    double ratio = std::numeric_limits<double>::infinity(), d = ratio;
    for (const auto& c : chunks_[k]) {
      const double box = (x.cwiseMax(c.lo).cwiseMin(c.hi) - x).norm();
      d = std::min(d, box), ratio = std::min(ratio, box / c.max_radius);
    }
    order[m++] = {metric == Metric::kRelative ? ratio : d, int(k)};
  }
  std::sort(order, order + m);
  Association best;
  double best_key = std::numeric_limits<double>::infinity(), min_ratio = best_key;
  for (size_t j = 0; j < m; ++j) {
    const int k = order[j].second;
    // Skip a line that cannot be strictly better, nor equal with a lower index
    // (ties go to the lower index, as in a plain loop over the lines).
    // The absolute metric visits every line: min_ratio must stay exact there.
    const double bound = order[j].first;
    if (metric == Metric::kRelative && best.line >= 0 && (bound > best_key || (bound == best_key && k > best.line)))
      break;  // sorted by (bound, index): no later line can do better
    double d = 0;
    const int i = locators_[size_t(k)]->nearest(x, &d);
    const double ratio = d / radii_[size_t(k)][size_t(i)];
    const double key = metric == Metric::kRelative ? ratio : d;
    min_ratio = std::min(min_ratio, ratio);
    if (best.line < 0 || key < best_key || (key == best_key && k < best.line)) best_key = key, best = {k, i, d, ratio, 0};
  }
  best.min_ratio = metric == Metric::kRelative ? best.ratio : min_ratio;
  return best;
}

}  // namespace tunica::fiber
