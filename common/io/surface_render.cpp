#include "io/surface_render.hpp"
#include "core/constants.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <stdexcept>

#include "core/error.hpp"
#include "io/xdmf.hpp"

namespace tunica::io {

using Eigen::Vector3d;

Color colour_map(double s) {
  // Anchors of a perceptually ordered blue-green-yellow map, linearly between.
  static const Color kAnchors[] = {{0.27, 0.00, 0.33}, {0.23, 0.32, 0.55}, {0.13, 0.57, 0.55},
                                   {0.37, 0.79, 0.38}, {0.99, 0.91, 0.14}};
  constexpr int n = sizeof kAnchors / sizeof kAnchors[0];
  if (!std::isfinite(s)) return {0.75, 0.75, 0.75};
  const double x = std::clamp(s, 0.0, 1.0) * (n - 1);
  const int i = std::min(int(x), n - 2);
  const double f = x - i;
  Color c;
  for (int k = 0; k < 3; ++k) c[size_t(k)] = (1 - f) * kAnchors[i][size_t(k)] + f * kAnchors[i + 1][size_t(k)];
  return c;
}

std::vector<std::array<int, 3>> boundary_faces(const std::vector<std::array<int, 4>>& tets,
                                               const std::vector<Vector3d>& points, std::vector<int>* tet_of) {
  static const int kFace[4][3] = {{1, 2, 3}, {0, 3, 2}, {0, 1, 3}, {0, 2, 1}};  // opposite each vertex
  std::map<std::array<int, 3>, std::pair<int, int>> seen;                       // sorted face -> (tet, local face), -1: shared
  for (size_t t = 0; t < tets.size(); ++t)
    for (int f = 0; f < 4; ++f) {
      std::array<int, 3> key{tets[t][size_t(kFace[f][0])], tets[t][size_t(kFace[f][1])], tets[t][size_t(kFace[f][2])]};
      std::sort(key.begin(), key.end());
      auto [it, fresh] = seen.emplace(key, std::make_pair(int(t), f));
      if (!fresh) it->second.first = -1;
    }
  std::vector<std::array<int, 3>> faces;
  if (tet_of) tet_of->clear();
  for (const auto& [key, owner] : seen) {
    if (owner.first < 0) continue;
    const auto& tet = tets[size_t(owner.first)];
    std::array<int, 3> tri{tet[size_t(kFace[owner.second][0])], tet[size_t(kFace[owner.second][1])],
                           tet[size_t(kFace[owner.second][2])]};
    // Outward: away from the opposite vertex (whatever the tet's own orientation).
    const Vector3d& a = points[size_t(tri[0])];
    const Vector3d n = (points[size_t(tri[1])] - a).cross(points[size_t(tri[2])] - a);
    if (n.dot(a - points[size_t(tet[size_t(owner.second)])]) < 0) std::swap(tri[1], tri[2]);
    faces.push_back(tri);
    if (tet_of) tet_of->push_back(owner.first);
  }
  return faces;
}

void write_surface_png(const std::string& file, const SurfaceScene& scene, const SurfaceView& view) {
  render_surface(scene, view).write(file);
}

namespace {

// The colour bar's range: the scene's, or the 1st and 99th percentiles of
// the finite values (triangles' and segments'): a few extreme cells clipped.
std::array<double, 2> colour_range(const SurfaceScene& scene) {
  double lo = scene.lo, hi = scene.hi;
  if (!std::isfinite(lo) || !std::isfinite(hi)) {
    std::vector<double> sorted;
    for (double v : scene.values)
      if (std::isfinite(v)) sorted.push_back(v);
    for (const auto& s : scene.segments)
      if (std::isfinite(s.value)) sorted.push_back(s.value);
    std::sort(sorted.begin(), sorted.end());
    auto quantile = [&](double q) { return sorted.empty() ? 0.0 : sorted[size_t(q * double(sorted.size() - 1))]; };
    if (!std::isfinite(lo)) lo = quantile(0.01);
    if (!std::isfinite(hi)) hi = quantile(0.99);
  }
  if (!(hi > lo)) hi = lo + (lo == 0 ? 1 : 1e-6 * std::abs(lo));  // a constant field
  return {lo, hi};
}

// The orthographic projection of the view onto the plot area
// [left, right] x [top, bottom], the scene's extent fitted with equal scales.
struct Projection {
  Vector3d d, e1, e2;  // towards the scene; image right, image up
  double scale = 1, cu = 0, cv = 0, cx = 0, cy = 0;
  double X(const Vector3d& p) const { return cx + scale * (p.dot(e1) - cu); }
  double Y(const Vector3d& p) const { return cy - scale * (p.dot(e2) - cv); }
};

Projection fit_projection(const SurfaceScene& scene, const SurfaceView& view, int left, int top, int right,
                          int bottom) {
  Projection P;
  P.d = view.direction.normalized();
  Vector3d e2 = view.up - view.up.dot(P.d) * P.d;
  if (!(P.d.allFinite() && e2.norm() > 1e-12)) throw std::invalid_argument("write_surface_png: degenerate view");
  P.e2 = e2.normalized();
  P.e1 = P.d.cross(P.e2);  // (right, up, toward the viewer) right-handed
  double u0 = 1e300, u1 = -1e300, v0 = 1e300, v1 = -1e300;
  auto extend = [&](const Vector3d& p) {
    u0 = std::min(u0, p.dot(P.e1)), u1 = std::max(u1, p.dot(P.e1));
    v0 = std::min(v0, p.dot(P.e2)), v1 = std::max(v1, p.dot(P.e2));
  };
  for (const auto& p : scene.points) extend(p);
  for (const auto& s : scene.segments) extend(s.a), extend(s.b);
  if (!(u1 >= u0)) u0 = v0 = 0, u1 = v1 = 1;
  P.scale = 0.95 * std::min((right - left) / std::max(u1 - u0, 1e-300), (bottom - top) / std::max(v1 - v0, 1e-300));
  P.cu = 0.5 * (u0 + u1), P.cv = 0.5 * (v0 + v1), P.cx = 0.5 * (left + right), P.cy = 0.5 * (top + bottom);
  return P;
}

// Supersampled colour and depth buffers over the plot area (pixel (x, y)
// of the canvas is samples (x - left) * kSs ... + kSs - 1).
constexpr int kSs = 2;
struct Raster {
  int left, top, W, H;
  std::vector<double> depth;
  std::vector<Color> colour;
  Raster(int left_, int top_, int w, int h)
      : left(left_), top(top_), W(w * kSs), H(h * kSs), depth(size_t(W) * size_t(H), 1e300),
        colour(size_t(W) * size_t(H), Color{1, 1, 1}) {}
};

// Each triangle with a depth test, Lambert-shaded from the viewer (two-sided),
// its value interpolated from its points' or constant.
void fill_triangles(const SurfaceScene& scene, const Projection& P, std::array<double, 2> range, Raster& R) {
  const bool per_point = scene.values.size() == scene.points.size() && scene.values.size() != scene.triangles.size();
  auto level = [&](double v) { return (v - range[0]) / (range[1] - range[0]); };
  for (size_t t = 0; t < scene.triangles.size(); ++t) {
    const auto& tri = scene.triangles[t];
    Vector3d p[3];
    double sx[3], sy[3], z[3], val[3];
    for (int k = 0; k < 3; ++k) {
      p[k] = scene.points[size_t(tri[size_t(k)])];
      sx[k] = (P.X(p[k]) - R.left) * kSs, sy[k] = (P.Y(p[k]) - R.top) * kSs, z[k] = p[k].dot(P.d);
      val[k] = per_point ? scene.values[size_t(tri[size_t(k)])] : scene.values[t];
    }
    const Vector3d n = (p[1] - p[0]).cross(p[2] - p[0]);
    if (!(n.norm() > 0)) continue;
    const double shade = 0.35 + 0.65 * std::abs(n.normalized().dot(P.d));
    const double area = (sx[1] - sx[0]) * (sy[2] - sy[0]) - (sx[2] - sx[0]) * (sy[1] - sy[0]);
    if (std::abs(area) < 1e-12) continue;  // edge-on
    const int xa = std::max(0, int(std::floor(std::min({sx[0], sx[1], sx[2]})))),
              xb = std::min(R.W - 1, int(std::ceil(std::max({sx[0], sx[1], sx[2]}))));
    const int ya = std::max(0, int(std::floor(std::min({sy[0], sy[1], sy[2]})))),
              yb = std::min(R.H - 1, int(std::ceil(std::max({sy[0], sy[1], sy[2]}))));
    for (int y = ya; y <= yb; ++y)
      for (int x = xa; x <= xb; ++x) {
        const double px = x + 0.5, py = y + 0.5;
        double b[3];
        for (int k = 0; k < 3; ++k) {  // barycentric weight of vertex k: the sub-triangle opposite it
          const int i = (k + 1) % 3, j = (k + 2) % 3;
          b[k] = ((sx[j] - sx[i]) * (py - sy[i]) - (sy[j] - sy[i]) * (px - sx[i])) / area;
        }
        if (b[0] < 0 || b[1] < 0 || b[2] < 0) continue;
        const double zz = b[0] * z[0] + b[1] * z[1] + b[2] * z[2];
        const size_t at = size_t(y) * size_t(R.W) + size_t(x);
        if (zz >= R.depth[at]) continue;
        R.depth[at] = zz;
        const Color c = colour_map(level(b[0] * val[0] + b[1] * val[1] + b[2] * val[2]));
        for (int k = 0; k < 3; ++k) R.colour[at][size_t(k)] = shade * c[size_t(k)];
      }
  }
}

// Each segment as a round-ended stroke of its value's colour, its samples
// hidden where the surface is nearer by more than the scene's slack.
constexpr Color kEdge{0.15, 0.15, 0.15};  // a segment without a value (a mesh edge)

void draw_segments(const SurfaceScene& scene, const Projection& P, std::array<double, 2> range, Raster& R) {
  const double r = 0.5 * scene.segment_width * kSs;
  std::vector<int> drawn(R.colour.size(), -1);  // the last segment that drew each sample: once each
  for (size_t id = 0; id < scene.segments.size(); ++id) {
    const auto& s = scene.segments[id];
    const bool edge = !std::isfinite(s.value);
    const Color c = edge ? kEdge : colour_map((s.value - range[0]) / (range[1] - range[0]));
    const double alpha = edge ? 0.6 : 1;  // a mesh's edges let its colours through
    const double ax = (P.X(s.a) - R.left) * kSs, ay = (P.Y(s.a) - R.top) * kSs, bx = (P.X(s.b) - R.left) * kSs,
                 by = (P.Y(s.b) - R.top) * kSs, za = s.a.dot(P.d), zb = s.b.dot(P.d);
    const int steps = std::max(1, int(std::ceil(std::hypot(bx - ax, by - ay) / 0.5)));
    for (int k = 0; k <= steps; ++k) {
      const double f = double(k) / steps, x0 = ax + f * (bx - ax), y0 = ay + f * (by - ay), z = za + f * (zb - za);
      for (int y = std::max(0, int(y0 - r)); y <= std::min(R.H - 1, int(y0 + r)); ++y)
        for (int x = std::max(0, int(x0 - r)); x <= std::min(R.W - 1, int(x0 + r)); ++x) {
          if (std::hypot(x + 0.5 - x0, y + 0.5 - y0) > r) continue;
          const size_t at = size_t(y) * size_t(R.W) + size_t(x);
          if (z > R.depth[at] + scene.segment_depth_slack || drawn[at] == int(id)) continue;
          drawn[at] = int(id);
          for (int j = 0; j < 3; ++j) R.colour[at][size_t(j)] = alpha * c[size_t(j)] + (1 - alpha) * R.colour[at][size_t(j)];
        }
    }
  }
}

void draw_colour_bar(Canvas& canvas, const SurfaceScene& scene, std::array<double, 2> range, int right, int top,
                     int bottom) {
  const double lo = range[0], hi = range[1];
  double tick_lo = lo, tick_hi = hi;  // widened to round values; only those inside are drawn
  const std::vector<double> tick_values = ticks(tick_lo, tick_hi);
  const int bx = right + 30, bw = 22, by0 = top + 20, by1 = bottom - 40;
  for (int y = by0; y <= by1; ++y) {
    const Color c = colour_map(double(by1 - y) / double(by1 - by0));
    for (int x = bx; x < bx + bw; ++x) canvas.blend(x, y, c, 1);
  }
  canvas.line(bx, by0, bx + bw, by0, kBlack, 1);
  canvas.line(bx, by1, bx + bw, by1, kBlack, 1);
  canvas.line(bx, by0, bx, by1, kBlack, 1);
  canvas.line(bx + bw, by0, bx + bw, by1, kBlack, 1);
  for (double t : tick_values) {
    if (t < lo - 1e-12 * (hi - lo) || t > hi + 1e-12 * (hi - lo)) continue;
    const double y = by1 - (t - lo) / (hi - lo) * (by1 - by0);
    canvas.line(bx + bw, y, bx + bw + 5, y, kBlack, 1);
    canvas.text(tick_label(t, hi - lo), bx + bw + 8, y, Align::kStart, Align::kCenter, 12);
  }
  canvas.text(scene.label, bx + 0.5 * bw, by0 - 8, Align::kCenter, Align::kEnd, 13);
}

}  // namespace

Canvas render_surface(const SurfaceScene& scene, const SurfaceView& view) {
  const bool per_point = scene.values.size() == scene.points.size() && scene.values.size() != scene.triangles.size();
  if (!per_point && scene.values.size() != scene.triangles.size())
    throw std::invalid_argument("write_surface_png: " + std::to_string(scene.values.size()) + " values for " +
                                std::to_string(scene.triangles.size()) + " triangles and " +
                                std::to_string(scene.points.size()) + " points");
  Canvas canvas(view.width, view.height);
  const int left = 20, top = 50, right = view.width - 170, bottom = view.height - 20;
  const Projection P = fit_projection(scene, view, left, top, right, bottom);
  const std::array<double, 2> range = colour_range(scene);
  Raster R(left, top, right - left, bottom - top);
  fill_triangles(scene, P, range, R);
  draw_segments(scene, P, range, R);
  for (int y = 0; y < R.H / kSs; ++y)  // the supersamples' mean
    for (int x = 0; x < R.W / kSs; ++x) {
      Color c{0, 0, 0};
      for (int j = 0; j < kSs; ++j)
        for (int i = 0; i < kSs; ++i)
          for (int k = 0; k < 3; ++k) c[size_t(k)] += R.colour[size_t(y * kSs + j) * size_t(R.W) + size_t(x * kSs + i)][size_t(k)];
      for (auto& ck : c) ck /= kSs * kSs;
      canvas.blend(left + x, top + y, c, 1);
    }
  for (const auto& s : scene.outline) canvas.line(P.X(s[0]), P.Y(s[0]), P.X(s[1]), P.Y(s[1]), kBlack, 1.2);
  canvas.text(scene.title, 0.5 * (left + right), 14, Align::kCenter, Align::kStart, 15);
  draw_colour_bar(canvas, scene, range, right, top, bottom);
  return canvas;
}

PlaneSection plane_section(const std::vector<std::array<int, 4>>& tets, const std::vector<Vector3d>& points,
                           const Vector3d& point, const Vector3d& normal, double radius) {
  const Vector3d n = normal.normalized();
  PlaneSection s;
  std::map<std::pair<int, int>, int> on_edge;  // each cut edge's point, shared by its tets
  auto cut = [&](int a, int b, double da, double db) {
    if (a > b) std::swap(a, b), std::swap(da, db);
    const auto [it, added] = on_edge.emplace(std::make_pair(a, b), int(s.edge.size()));
    if (added) s.edge.push_back({a, b}), s.t.push_back(da / (da - db));
    return it->second;
  };
  for (size_t e = 0; e < tets.size(); ++e) {
    const auto& tet = tets[e];
    std::array<double, 4> d;
    bool near = false;
    for (int k = 0; k < 4; ++k) {
      const Vector3d& x = points[size_t(tet[size_t(k)])];
      d[size_t(k)] = (x - point).dot(n);
      near = near || (x - point).norm() <= radius;
    }
    if (!near) continue;
    std::vector<int> poly;  // the cut points, 3 or 4
    for (int a = 0; a < 4; ++a)
      for (int b = a + 1; b < 4; ++b)
        if ((d[size_t(a)] < 0) != (d[size_t(b)] < 0))
          poly.push_back(cut(tet[size_t(a)], tet[size_t(b)], d[size_t(a)], d[size_t(b)]));
    if (poly.size() < 3) continue;
    // A quadrilateral's points in order around their centroid, in the plane.
    auto at = [&](int i) {
      const auto& [a, b] = s.edge[size_t(i)];
      return Vector3d((1 - s.t[size_t(i)]) * points[size_t(a)] + s.t[size_t(i)] * points[size_t(b)]);
    };
    Vector3d c = Vector3d::Zero();
    for (int i : poly) c += at(i);
    c /= double(poly.size());
    const Vector3d u = (at(poly[0]) - c).normalized(), v = n.cross(u);
    std::sort(poly.begin(), poly.end(), [&](int i, int j) {
      return std::atan2((at(i) - c).dot(v), (at(i) - c).dot(u)) < std::atan2((at(j) - c).dot(v), (at(j) - c).dot(u));
    });
    for (size_t k = 1; k + 1 < poly.size(); ++k) {
      s.triangles.push_back({poly[0], poly[k], poly[k + 1]});
      s.tet_of.push_back(int(e));
    }
  }
  return s;
}

SurfaceScene results_scene(const ResultsView& view, double* step_time) {
  const std::vector<XdmfStep> steps = read_xdmf_steps(view.xdmf);
  if (steps.empty()) throw InputError(view.xdmf, "", "no complete step");
  // The nearest step, the later one of a tie: a time past the end (make's
  // RENDER_TIME 1e30, infinity) is the last step, though its distance to
  // every step rounds to the same number.
  size_t k = 0;
  for (size_t i = 1; i < steps.size(); ++i)
    if (std::abs(steps[i].time - view.time) <= std::abs(steps[k].time - view.time)) k = i;
  const XdmfStep& step = steps[k];
  if (step_time) *step_time = step.time;
  const std::string h5 = (std::filesystem::path(view.xdmf).parent_path() /
                          std::filesystem::path(view.xdmf).filename().replace_extension(".h5"))
                             .string();
  std::vector<size_t> gd, td;
  const std::vector<double> xyz = read_h5_dataset(h5, "/mesh/geometry", &gd);
  const std::vector<double> topo = read_h5_dataset(h5, "/mesh/topology", &td);
  if (gd.size() != 2 || gd[1] != 3 || td.size() != 2 || td[1] != 4)
    throw InputError(h5, "/mesh", "expected n x 3 points and n x 4 tetrahedra");
  const size_t n_points = gd[0], n_cells = td[0];
  auto dataset = [&](const std::string& name, std::vector<size_t>* dims) {
    return read_xdmf_field(view.xdmf, step, name, dims);
  };
  std::vector<char> keep(n_cells, 1);
  if (view.region != 0) {
    std::vector<size_t> rd;
    const std::vector<double> region = dataset("region", &rd);
    size_t kept = 0;
    for (size_t e = 0; e < n_cells; ++e) kept += keep[e] = region[e] == view.region;
    if (kept == 0) throw InputError(view.xdmf, "field region", "no tetrahedron of region " + std::to_string(view.region));
  }
  std::vector<Vector3d> reference(n_points), moved(n_points);
  for (size_t i = 0; i < n_points; ++i) reference[i] = moved[i] = Vector3d(xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2]);
  if (step.attributes.count("displacement")) {
    std::vector<size_t> dd;
    const std::vector<double> u = dataset("displacement", &dd);
    for (size_t i = 0; i < n_points; ++i) moved[i] += view.warp * Vector3d(u[3 * i], u[3 * i + 1], u[3 * i + 2]);
  }
  std::vector<std::array<int, 4>> tets;
  std::vector<int> tet_id;
  for (size_t e = 0; e < n_cells; ++e)
    if (keep[e]) {
      tets.push_back({int(topo[4 * e]), int(topo[4 * e + 1]), int(topo[4 * e + 2]), int(topo[4 * e + 3])});
      tet_id.push_back(int(e));
    }
  std::vector<int> face_tet;
  SurfaceScene scene;
  PlaneSection section;
  if (view.slice) {
    section = plane_section(tets, reference, view.slice_point, view.slice_normal, view.slice_radius);
    if (section.triangles.empty()) throw InputError(view.xdmf, "--slice", "the plane cuts no tetrahedron shown");
    scene.triangles = section.triangles;
    face_tet = section.tet_of;
    for (size_t i = 0; i < section.edge.size(); ++i) {
      const auto& [a, b] = section.edge[i];
      scene.points.push_back((1 - section.t[i]) * moved[size_t(a)] + section.t[i] * moved[size_t(b)]);
    }
  } else {
    scene.triangles = boundary_faces(tets, reference, &face_tet);
    scene.points = moved;
  }
  std::vector<size_t> fd;
  const std::vector<double> f = dataset(view.field, &fd);
  const size_t c = fd.size() > 1 ? fd[1] : 1;
  auto value = [&](size_t row) {
    if (c == 1) return f[row];
    double s2 = 0;
    for (size_t j = 0; j < c; ++j) s2 += f[row * c + j] * f[row * c + j];
    return std::sqrt(s2);
  };
  if (fd[0] == n_cells && n_cells != n_points) {
    for (int t : face_tet) scene.values.push_back(value(size_t(tet_id[size_t(t)])));
  } else if (fd[0] == n_points && view.slice) {
    for (size_t i = 0; i < section.edge.size(); ++i)
      scene.values.push_back((1 - section.t[i]) * value(size_t(section.edge[i][0])) +
                             section.t[i] * value(size_t(section.edge[i][1])));
  } else if (fd[0] == n_points) {
    for (size_t i = 0; i < n_points; ++i) scene.values.push_back(value(i));
  } else {
    throw InputError(h5, "field " + view.field, "neither a node nor a cell field");
  }
  if (view.slice && view.outline)
    scene.outline = rim_edges(scene.triangles, scene.points);
  else if (view.outline)
    scene.outline = feature_edges(scene.triangles, reference);
  return scene;
}

std::vector<std::array<Vector3d, 2>> rim_edges(const std::vector<std::array<int, 3>>& triangles,
                                               const std::vector<Vector3d>& points) {
  std::map<std::pair<int, int>, int> uses;
  for (const auto& t : triangles)
    for (int j = 0; j < 3; ++j) ++uses[std::minmax(t[size_t(j)], t[size_t((j + 1) % 3)])];
  std::vector<std::array<Vector3d, 2>> rims;
  for (const auto& [e, n] : uses)
    if (n == 1) rims.push_back({points[size_t(e.first)], points[size_t(e.second)]});
  return rims;
}

std::vector<std::array<Vector3d, 2>> feature_edges(const std::vector<std::array<int, 3>>& triangles,
                                                   const std::vector<Vector3d>& points, double angle_deg) {
  std::map<std::pair<int, int>, std::vector<Vector3d>> edge_normals;
  for (const auto& t : triangles) {
    const Vector3d n =
        (points[size_t(t[1])] - points[size_t(t[0])]).cross(points[size_t(t[2])] - points[size_t(t[0])]).normalized();
    for (int j = 0; j < 3; ++j) edge_normals[std::minmax(t[size_t(j)], t[size_t((j + 1) % 3)])].push_back(n);
  }
  std::vector<std::array<Vector3d, 2>> edges;
  for (const auto& [e, normals] : edge_normals)
    if (normals.size() != 2 || normals[0].dot(normals[1]) < std::cos(angle_deg * kPi / 180))
      edges.push_back({points[size_t(e.first)], points[size_t(e.second)]});
  return edges;
}

SurfaceView face_on_view(const std::vector<Vector3d>& points) {
  SurfaceView v;
  if (points.size() < 3) return v;
  Vector3d mean = Vector3d::Zero();
  for (const auto& p : points) mean += p;
  mean /= double(points.size());
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (const auto& p : points) cov += (p - mean) * (p - mean).transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov);  // ascending eigenvalues
  v.direction = -eig.eigenvectors().col(0);
  v.up = eig.eigenvectors().col(2);
  return v;
}

}  // namespace tunica::io
