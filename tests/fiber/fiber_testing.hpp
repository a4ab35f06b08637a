// Shared by the tests of tests/fiber: the idealized cases run through the
// pipeline up to mesh.msh and centerlines.vtp (coarse, built once per test
// binary), and the ground truth the fibres are judged against, taken from
// the analytic geometry of tunica-case (geometry/idealized.hpp), never from
// the centerlines or the code under test:
//  - true branch of a wall point: the branch whose wall shell
//    r <= d <= r (1 + delta) (with 5% of r tolerance) holds it, d the
//    distance to that branch's analytic axis (sampled every 2e-3 cm), r the lumen radius of its
//    nearest contour; points in no shell or in several are unknown;
//  - branch of an associated (centerline) point: argmin_b d_b / r_b (the
//    inlet branch on ties);
//  - junction region of a child branch: the ball about its origin on the
//    parent axis whose radius is the arc length at which the exterior walls
//    separate (d_parent > r_p,ext + r_c,ext along the child's axis) plus one
//    child exterior diameter.
#pragma once
#include <Eigen/Core>

#include <cmath>
#include <map>
#include <memory>
#include <regex>
#include <string>
#include <vector>

#include "../support/testing.hpp"
#include "centerline/tube_function.hpp"
#include "core/config.hpp"
#include "geometry/idealized.hpp"
#include "geometry/surface_ops.hpp"
#include "io/msh_reader.hpp"
#include "io/vtk_io.hpp"

namespace tunica::testing {

struct FiberCase {
  std::string kind, error;  // error: non-empty when a stage failed
  std::unique_ptr<TempDir> dir;
  std::string mesh_file, centerlines_file, case_file;
  data::TetMesh mesh;  // wall region, faces interface and exterior
  std::vector<centerline::Centerline> lines;
};

/// tunica-case, -spline, -wall, -mesh, -centerline for `kind` at level
/// coarse, once per test binary. Except for straight-tube (the case's own
/// coarse level), the surfaces and the mesh are coarser than the case's
/// coarse level, for the test time (the mesher alone takes 10-40 s): 24
/// edges per circumference, elements of 0.4 local radii, one boundary layer
/// in the fluid (which the fibres do not see).
inline const FiberCase& fiber_case(const std::string& kind) {
  static std::map<std::string, std::unique_ptr<FiberCase>> cache;
  auto& slot = cache[kind];
  if (slot) return *slot;
  slot = std::make_unique<FiberCase>();
  FiberCase& c = *slot;
  c.kind = kind;
  c.dir = std::make_unique<TempDir>("fiber-" + kind);
  const std::string d = c.dir->str(), out = d + "/out";
  c.case_file = d + "/case.yaml";
  {
    const RunResult r = run(bin("tunica-case") + " --kind " + kind + " --out " + d);
    if (r.code != 0) {
      c.error = r.output;
      return c;
    }
  }
  if (kind != "straight-tube") {
    std::ifstream in(c.case_file);
    std::string text((std::istreambuf_iterator<char>(in)), {});
    text = std::regex_replace(text, std::regex("\nlumen:[^\n]*(\n  [^\n]*)*"), "\nlumen: {elements_per_circle: 24}");
    text = std::regex_replace(text, std::regex("\nmesh:[^\n]*(\n  [^\n]*)*"), "");
    write_file(c.case_file, text + "\nmesh: {size: {relative: 0.4}, layers: 1}\n");
  }
  const std::string cmds[] = {
      bin("tunica-spline") + " --case " + c.case_file + " --out " + out,
      bin("tunica-wall") + " --case " + c.case_file + " --out " + out,
      bin("tunica-mesh") + " --case " + c.case_file + " --lumen " + out + "/lumen.vtp --exterior " + out +
          "/exterior.vtp --out " + out,
      bin("tunica-centerline") + " --case " + c.case_file + " --out " + out};
  for (const auto& cmd : cmds) {
    const RunResult r = run(cmd);
    if (r.code != 0) {
      c.error = cmd + "\n" + r.output;
      return c;
    }
  }
  c.mesh_file = out + "/mesh.msh";
  c.centerlines_file = out + "/centerlines.vtp";
  c.mesh = io::read_msh(c.mesh_file, {{"wall"}, {"interface", "exterior"}});
  c.lines = centerline::centerlines_from_polydata(io::read_vtp(c.centerlines_file));
  return c;
}

/// The analytic geometry of an idealized case (see the header comment).
class TrueGeometry {
 public:
  explicit TrueGeometry(const FiberCase& c) : kind_(c.kind) {
    const auto config = CaseConfig::load(c.case_file);
    values_ = geometry::case_parameters(config.section("geometry"), kind_);
    delta_ = config.section("wall").number("delta", 0.1);
    for (const auto& b : geometry::make_idealized(kind_, values_)) {
      Branch br;
      br.name = b.name;
      for (const auto& ct : b.contours.contours) {
        double r = 0;
        for (const auto& p : ct.contour_points) r += (p - ct.path_point.pos).norm();
        br.centres.push_back(ct.path_point.pos);
        br.radii.push_back(r / double(ct.contour_points.size()));
      }
      // The exact axis sampled every 2e-3 cm: the nearest sample is within
      // 2e-6 cm of the exact distance for wall points (sqrt(r^2 + 1e-6) - r).
      br.path = geometry::idealized_axis(kind_, values_, b.name, 2e-3);
      br.axis = std::make_shared<geometry::PointLocator>(br.path);
      br.contours = std::make_shared<geometry::PointLocator>(br.centres);
      branches_.push_back(br);
    }
    for (size_t b = 1; b < branches_.size(); ++b) junction_.push_back(junction_ball(b));
  }

  size_t n_branches() const { return branches_.size(); }
  const std::string& name(size_t b) const { return branches_[b].name; }
  double axis_distance(size_t b, const Eigen::Vector3d& x) const {
    double d = 0;
    branches_[b].axis->nearest(x, &d);
    return d;
  }
  /// Lumen radius of branch b at its contour nearest to x.
  double radius(size_t b, const Eigen::Vector3d& x) const {
    const auto& br = branches_[b];
    return br.radii[size_t(br.contours->nearest(x))];
  }
  /// The branch whose wall shell holds x, or -1 (none or several).
  int wall_branch(const Eigen::Vector3d& x) const {
    int found = -1;
    for (size_t b = 0; b < branches_.size(); ++b) {
      const double d = axis_distance(b, x), r = radius(b, x);
      if (d >= 0.95 * r && d <= r * (1 + delta_) + 0.05 * r) {
        if (found >= 0) return -1;
        found = int(b);
      }
    }
    return found;
  }
  /// For points in no shell or several: the branch whose wall mid-surface
  /// r (1 + delta/2) is relatively nearest.
  int nearest_branch(const Eigen::Vector3d& x) const {
    int best = 0;
    double key = INFINITY;
    for (size_t b = 0; b < branches_.size(); ++b) {
      const double r = radius(b, x), k = std::abs(axis_distance(b, x) - r * (1 + delta_ / 2)) / r;
      if (k < key) key = k, best = int(b);
    }
    return best;
  }
  /// The branch a centerline point lies on: argmin d_b / r_b.
  int point_branch(const Eigen::Vector3d& p) const {
    int best = 0;
    double key = INFINITY;
    for (size_t b = 0; b < branches_.size(); ++b) {
      const double k = axis_distance(b, p) / radius(b, p);
      if (k < key - 1e-12) key = k, best = int(b);
    }
    return best;
  }
  /// Index of the child branch whose junction region holds x, or -1.
  int junction(const Eigen::Vector3d& x) const {
    for (size_t j = 0; j < junction_.size(); ++j)
      if ((x - junction_[j].first).norm() < junction_[j].second) return int(j + 1);
    return -1;
  }
  /// Centre and radius of the junction ball of child b (b >= 1).
  const std::pair<Eigen::Vector3d, double>& junction_ball_of(size_t b) const { return junction_[b - 1]; }
  /// Unit tangent of the analytic axis of branch b nearest to x (flow direction).
  Eigen::Vector3d axis_tangent(size_t b, const Eigen::Vector3d& x) const {
    const auto& p = branches_[b].path;
    const size_t best = size_t(branches_[b].axis->nearest(x));
    const size_t a = best > 0 ? best - 1 : 0, c = std::min(best + 1, p.size() - 1);
    return (p[c] - p[a]).normalized();
  }
  double delta() const { return delta_; }

 private:
  struct Branch {
    std::string name;
    std::vector<Eigen::Vector3d> centres, path;
    std::vector<double> radii;
    std::shared_ptr<geometry::PointLocator> axis, contours;
  };
  std::pair<Eigen::Vector3d, double> junction_ball(size_t b) const {
    const auto& path = branches_[b].path;
    const Eigen::Vector3d origin = path.front();
    const double rc = radius(b, origin) * (1 + delta_);
    double s_sep = 0;
    for (const auto& p : path) {
      s_sep = (p - origin).norm();
      if (axis_distance(0, p) > radius(0, p) * (1 + delta_) + rc) break;
    }
    return {origin, s_sep + 2 * rc};
  }
  std::string kind_;
  std::map<std::string, double> values_;
  double delta_ = 0.1;
  std::vector<Branch> branches_;
  std::vector<std::pair<Eigen::Vector3d, double>> junction_;
};

}  // namespace tunica::testing
