#include "geometry/section.hpp"

#include <Eigen/Dense>
#include <cmath>
#include <sstream>

#include "core/error.hpp"

namespace tunica::geometry {

void fit_plane(const std::vector<Vec3>& points, Vec3& centroid, Vec3& normal) {
  centroid = Vec3::Zero();
  for (const auto& p : points) centroid += p;
  centroid /= double(points.size());
  Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
  for (const auto& p : points) scatter += (p - centroid) * (p - centroid).transpose();
  // The eigenvector of the smallest eigenvalue is the normal of the best-fit plane.
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(scatter);
  normal = eig.eigenvectors().col(0).normalized();
}

std::vector<Vec3> resample_closed(const std::vector<Vec3>& polygon, int n) {
  const size_t m = polygon.size();
  std::vector<double> s(m + 1, 0.0);  // cumulative arc length, s[m] = perimeter
  for (size_t i = 0; i < m; ++i) s[i + 1] = s[i] + (polygon[(i + 1) % m] - polygon[i]).norm();
  std::vector<Vec3> out;
  out.reserve(n);
  size_t seg = 0;
  for (int k = 0; k < n; ++k) {
    const double t = s[m] * k / n;
    while (seg + 1 < m && s[seg + 1] <= t) ++seg;
    const double len = s[seg + 1] - s[seg];
    const double a = len > 0 ? (t - s[seg]) / len : 0.0;
    out.push_back((1 - a) * polygon[seg] + a * polygon[(seg + 1) % m]);
  }
  return out;
}

namespace {

double mean_radius(const std::vector<Vec3>& pts, const Vec3& c) {
  double r = 0;
  for (const auto& p : pts) r += (p - c).norm();
  return r / pts.size();
}

// Sum of squared differences of the centred, radius-scaled point sets, `b` shifted by `shift`.
double misfit(const std::vector<Vec3>& a, const Vec3& ca, double ra, const std::vector<Vec3>& b,
              const Vec3& cb, double rb, size_t shift, size_t stride) {
  double e = 0;
  const size_t n = a.size();
  for (size_t i = 0; i < n; ++i)
    e += ((a[i] - ca) / ra - (b[(i * stride + shift) % b.size()] - cb) / rb).squaredNorm();
  return e;
}

std::string contour_record(const data::Contour& c) { return "contour " + std::to_string(c.id); }

}  // namespace

std::vector<Section> prepare_sections(const data::Branch& branch, int samples,
                                      const SectionChecks& checks) {
  const auto& contours = branch.contours.contours;
  const std::string& file = branch.ctgr_file.empty() ? branch.name : branch.ctgr_file;
  if (contours.size() < 2)
    throw InputError(file, "path " + branch.contours.path_name(),
                     "has " + std::to_string(contours.size()) +
                         " contour(s); a branch needs at least 2 to loft");
  std::vector<Section> sections;
  for (const auto& c : contours) {
    if (c.contour_points.size() < 3)
      throw InputError(file, contour_record(c), "has fewer than 3 contour points");
    Section s;
    s.contour_id = c.id;
    Vec3 plane_c;
    fit_plane(c.contour_points, plane_c, s.normal);
    s.centroid = plane_c;  // mean of the contour points, as the paper's centroid
    const double r = mean_radius(c.contour_points, plane_c);
    double off = 0;
    for (const auto& p : c.contour_points) off = std::max(off, std::abs((p - plane_c).dot(s.normal)));
    if (off > checks.coplanar * r) {
      std::ostringstream m;
      m << "points are not coplanar: one lies " << off << " cm from their best-fit plane (tolerance "
        << checks.coplanar * r << " cm)";
      throw InputError(file, contour_record(c), m.str());
    }
    const double miss = std::abs((c.path_point.pos - plane_c).dot(s.normal));
    if (miss > checks.on_path_plane * r) {
      std::ostringstream m;
      m << "the contour's plane misses its path point (id " << c.path_point.id << ") by " << miss
        << " cm (tolerance " << checks.on_path_plane * r << " cm)";
      throw InputError(file, contour_record(c), m.str());
    }
    // Flow direction: along the path tangent (or, lacking one, from the previous contour).
    Vec3 flow = c.path_point.tangent;
    if (flow.norm() < 1e-12 && !sections.empty()) flow = plane_c - sections.back().centroid;
    if (s.normal.dot(flow) < 0) s.normal = -s.normal;
    // Project onto the plane, then orient counter-clockwise about the normal.
    std::vector<Vec3> flat;
    for (const auto& p : c.contour_points) flat.push_back(p - (p - plane_c).dot(s.normal) * s.normal);
    Vec3 area = Vec3::Zero();
    for (size_t i = 0; i < flat.size(); ++i)
      area += (flat[i] - plane_c).cross(flat[(i + 1) % flat.size()] - plane_c);
    if (area.dot(s.normal) < 0) std::reverse(flat.begin(), flat.end());
    // Resample finely now; align_start picks the start among these, then decimates.
    s.points = resample_closed(flat, samples * 8);
    s.radius = mean_radius(s.points, s.centroid);
    sections.push_back(std::move(s));
  }
  // Start point: the first section starts where its polygon starts; each next one
  // is shifted to match its predecessor.
  auto decimate = [samples](Section& s) {
    std::vector<Vec3> out;
    for (int i = 0; i < samples; ++i) out.push_back(s.points[size_t(i) * 8]);
    s.points.swap(out);
  };
  decimate(sections[0]);
  for (size_t k = 1; k < sections.size(); ++k) {
    align_start(sections[k - 1], sections[k]);
    decimate(sections[k]);
    if (sections_cross(sections[k - 1], sections[k]))
      throw InputError(file, contour_record(contours[k]),
                       "crosses contour " + std::to_string(contours[k - 1].id) +
                           " (consecutive contours must not intersect)");
  }
  return sections;
}

void align_start(const Section& prev, Section& next) {
  // `next` may hold more points than `prev` (an integer multiple): the shift is
  // searched at its resolution.
  const size_t stride = next.points.size() / prev.points.size();
  size_t best = 0;
  double best_e = INFINITY;
  for (size_t shift = 0; shift < next.points.size(); ++shift) {
    const double e = misfit(prev.points, prev.centroid, prev.radius, next.points, next.centroid,
                            next.radius, shift, stride);
    if (e < best_e) best_e = e, best = shift;
  }
  std::rotate(next.points.begin(), next.points.begin() + best, next.points.end());
}

namespace {

// Does polyline `b` (closed) cross the planar region bounded by `a`?
bool pierces(const Section& a, const Section& b) {
  Vec3 u = (a.points[0] - a.centroid).normalized();
  Vec3 v = a.normal.cross(u);
  auto inside = [&](const Vec3& x) {  // 2D even-odd test in a's plane
    const double px = (x - a.centroid).dot(u), py = (x - a.centroid).dot(v);
    bool in = false;
    for (size_t i = 0, n = a.points.size(), j = n - 1; i < n; j = i++) {
      const double xi = (a.points[i] - a.centroid).dot(u), yi = (a.points[i] - a.centroid).dot(v);
      const double xj = (a.points[j] - a.centroid).dot(u), yj = (a.points[j] - a.centroid).dot(v);
      if ((yi > py) != (yj > py) && px < (xj - xi) * (py - yi) / (yj - yi) + xi) in = !in;
    }
    return in;
  };
  for (size_t i = 0, n = b.points.size(); i < n; ++i) {
    const Vec3& p = b.points[i];
    const Vec3& q = b.points[(i + 1) % n];
    const double dp = (p - a.centroid).dot(a.normal), dq = (q - a.centroid).dot(a.normal);
    if ((dp > 0) == (dq > 0) || dp == dq) continue;
    const Vec3 x = p + (dp / (dp - dq)) * (q - p);
    if (inside(x)) return true;
  }
  return false;
}

}  // namespace

bool sections_cross(const Section& a, const Section& b) { return pierces(a, b) || pierces(b, a); }

}  // namespace tunica::geometry
