#include "geometry/idealized.hpp"
#include "core/constants.hpp"

#include <Eigen/Geometry>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <functional>
#include <limits>
#include <sstream>

#include "core/error.hpp"
#include "io/simvascular.hpp"

namespace tunica::geometry {
namespace {

namespace fs = std::filesystem;
using Vec3 = Eigen::Vector3d;
using Values = std::map<std::string, double>;

// ---- analytic centre curves: straight pieces and exact circular arcs ----------

// A straight piece (bend == 0) or an arc of radius `bend` turning `dir` toward
// `normal` (the unit vector from the start to the centre of curvature).
struct Piece {
  Vec3 start, dir, normal;
  double length = 0, bend = 0;

  Vec3 point(double s) const {
    if (bend == 0) return start + s * dir;
    const double phi = s / bend;
    return start + bend * (std::sin(phi) * dir + (1 - std::cos(phi)) * normal);
  }
  Vec3 tangent(double s) const {
    if (bend == 0) return dir;
    const double phi = s / bend;
    return (std::cos(phi) * dir + std::sin(phi) * normal).normalized();
  }
  double distance(const Vec3& p) const {
    if (bend == 0) return (p - point(std::clamp((p - start).dot(dir), 0.0, length))).norm();
    const Vec3 q = p - (start + bend * normal);  // relative to the centre of curvature
    const Vec3 binormal = dir.cross(normal);
    const double h = q.dot(binormal);
    const Vec3 in_plane = q - h * binormal;
    // The start is at angle 0 (direction -normal), the arc runs toward +dir.
    double phi = std::atan2(in_plane.dot(dir), -in_plane.dot(normal));
    const double sweep = length / bend;
    if (phi < 0 && phi + 2 * kPi <= sweep) phi += 2 * kPi;
    if (phi >= 0 && phi <= sweep) return std::hypot(h, in_plane.norm() - bend);
    // Outside the sweep the distance grows with the angle: an end point is closest.
    return std::min((p - start).norm(), (p - point(length)).norm());
  }
};

// A tangent-continuous chain of pieces, built like a turtle walk.
class Curve {
 public:
  Curve(const Vec3& start, const Vec3& dir) : start_(start), end_(start), dir_(dir.normalized()) {}
  Curve& line(double length) {
    if (length > 0) add({end_, dir_, Vec3::Zero(), length, 0});
    return *this;
  }
  // Turns by `angle` toward `toward` (its part perpendicular to the current direction).
  Curve& arc(double radius, double angle, const Vec3& toward) {
    if (angle > 0) add({end_, dir_, (toward - toward.dot(dir_) * dir_).normalized(), radius * angle, radius});
    return *this;
  }
  double length() const { return total_; }
  Vec3 point(double s) const {
    const auto [i, t] = locate(s);
    return pieces_[i].point(t);
  }
  Vec3 tangent(double s) const {
    const auto [i, t] = locate(s);
    return pieces_[i].tangent(t);
  }
  double distance(const Vec3& p) const {
    double d = (p - start_).norm();
    for (const Piece& piece : pieces_) d = std::min(d, piece.distance(p));
    return d;
  }
  // SimVascular-like control points: the joints and the middle of each arc.
  std::vector<Vec3> control_points() const {
    std::vector<Vec3> out{start_};
    for (const Piece& p : pieces_) {
      if (p.bend > 0) out.push_back(p.point(p.length / 2));
      out.push_back(p.point(p.length));
    }
    return out;
  }

 private:
  void add(const Piece& p) {
    pieces_.push_back(p);
    total_ += p.length;
    end_ = p.point(p.length);
    dir_ = p.tangent(p.length);
  }
  std::pair<size_t, double> locate(double s) const {
    s = std::clamp(s, 0.0, total_);
    for (size_t i = 0; i + 1 < pieces_.size(); ++i) {
      if (s <= pieces_[i].length) return {i, s};
      s -= pieces_[i].length;
    }
    return {pieces_.size() - 1, std::min(s, pieces_.back().length)};
  }
  std::vector<Piece> pieces_;
  Vec3 start_, end_, dir_;
  double total_ = 0;
};

struct BranchSpec {
  std::string name;
  Curve axis;
  std::function<double(double)> radius;  // lumen radius at arc length s
};

std::function<double(double)> constant(double r) {
  return [r](double) { return r; };
}

InputError bad(const std::string& name, const std::string& what) {
  return InputError("", "parameter " + name, what);
}

std::string fmt(double v) {
  std::ostringstream s;
  s.precision(12);
  s << v;
  return s.str();
}

// ---- the kinds -------------------------------------------------------------------

const Vec3 kX = Vec3::UnitX(), kY = Vec3::UnitY(), kZ = Vec3::UnitZ();

std::vector<BranchSpec> straight_tube(const Values& v) {
  return {{"tube", Curve(Vec3::Zero(), kZ).line(v.at("length")), constant(v.at("radius"))}};
}

std::vector<BranchSpec> curved_tube(const Values& v) {
  if (v.at("bend_radius") <= v.at("radius"))
    throw bad("bend_radius", "must exceed the lumen radius (the tube would fold onto itself)");
  Curve c(Vec3::Zero(), kX);
  c.line(v.at("inlet_length")).arc(v.at("bend_radius"), v.at("bend_angle"), kY).line(v.at("outlet_length"));
  return {{"vessel", c, constant(v.at("radius"))}};
}

std::vector<BranchSpec> t_junction(const Values& v) {
  const double at = v.at("side_position");
  if (at >= v.at("main_length")) throw bad("side_position", "must be less than main_length");
  if (v.at("side_length") <= v.at("main_radius"))
    throw bad("side_length", "must exceed main_radius (the side branch would not leave the main tube)");
  if (v.at("side_radius") >= v.at("main_radius"))
    throw bad("side_radius", "must be less than main_radius (the side branch starts inside the main tube)");
  return {{"main", Curve(Vec3::Zero(), kX).line(v.at("main_length")), constant(v.at("main_radius"))},
          {"side", Curve(Vec3(at, 0, 0), kY).line(v.at("side_length")), constant(v.at("side_radius"))}};
}

std::vector<BranchSpec> abdominal_aorta(const Values& v) {
  const double length = v.at("aorta_length"), r0 = v.at("aorta_inlet_radius"),
               r1 = v.at("aorta_outlet_radius");
  const auto aorta_radius = [=](double s) { return r0 + (r1 - r0) * s / length; };
  std::vector<BranchSpec> out{{"aorta", Curve(Vec3::Zero(), -kZ).line(length), aorta_radius}};
  // A side branch: a straight stem from the aorta axis, then a bend downward.
  const auto side = [&](const std::string& name, const std::string& p, const std::string& position,
                        const Vec3& dir) {
    const double at = v.at(position), stem = v.at(p + "_stem"), bend = v.at(p + "_bend_radius"),
                 angle = v.at(p + "_angle"), r = v.at(p + "_radius");
    if (at >= length) throw bad(position, "must be less than aorta_length");
    if (stem <= aorta_radius(at) + r)
      throw bad(p + "_stem", "must exceed the local aorta radius plus the branch radius (" +
                                 fmt(aorta_radius(at) + r) + " cm), so the bend lies outside the aorta");
    if (r >= aorta_radius(at)) throw bad(p + "_radius", "must be less than the local aorta radius");
    const double rest = v.at(p + "_length") - stem - bend * angle;
    if (rest < 0)
      throw bad(p + "_length", "must be at least stem + bend arc (" + fmt(stem + bend * angle) + " cm)");
    Curve c(Vec3(0, 0, -at), dir);
    c.line(stem).arc(bend, angle, -kZ).line(rest);
    out.push_back({name, c, constant(r)});
  };
  side("celiac", "celiac", "celiac_position", kY);
  side("sma", "sma", "sma_position", kY);
  side("left_renal", "renal", "left_renal_position", kX);
  side("right_renal", "renal", "right_renal_position", -kX);
  return out;
}

std::vector<BranchSpec> parallel_branches(const Values& v) {
  const double rp = v.at("parent_radius"), rl = v.at("large_radius"), rs = v.at("small_radius"),
               lp = v.at("parent_length"), lt = v.at("taper_length"), a = v.at("branch_angle"),
               bend = v.at("bend_radius");
  if (rs >= rl) throw bad("small_radius", "must be less than large_radius");
  if (rl > rp) throw bad("large_radius", "must not exceed parent_radius");
  if (a >= kPi / 2) throw bad("branch_angle", "must be less than 90 deg");
  // Axis separation along the parallel run that leaves `gap` small radii
  // between the exterior walls (lumen radius times 1 + delta).
  const double separation = (rl + rs) * (1 + v.at("delta")) + v.at("gap") * rs;
  const double stem = (separation - bend * (1 - std::cos(a))) / std::sin(a);
  if (stem < 0) throw bad("bend_radius", "too large: the bend alone moves the small branch past the parallel run");
  const double run_start = lp + stem * std::cos(a) + bend * std::sin(a);
  if (lp + lt > run_start)
    throw bad("taper_length", "must end before the parallel run starts (" + fmt(run_start - lp) +
                                  " cm past the split)");
  Curve small(Vec3(0, 0, lp), Vec3(std::sin(a), 0, std::cos(a)));
  small.line(stem).arc(bend, a, kZ).line(v.at("parallel_length"));
  // The large branch tapers from the parent radius with a C1 smoothstep.
  const auto large_radius = [=](double s) {
    const double t = std::clamp((s - lp) / lt, 0.0, 1.0);
    return rp + (rl - rp) * t * t * (3 - 2 * t);
  };
  return {{"large", Curve(Vec3::Zero(), kZ).line(run_start + v.at("parallel_length")), large_radius},
          {"small", small, constant(rs)}};
}

// A side branch: from the point at arc length `at` on its parent's axis, a
// straight stem along `dir`, an arc of radius `bend` turning `angle` toward
// `toward`, then straight to `length` in all.
struct SideBranch {
  std::string name, parent;
  double at;
  Vec3 dir;
  double radius, stem, bend, angle;
  Vec3 toward;
  double length;
};

// A many-branch abdominal tree at patient scale (issue 24): radii from the
// aorta's inlet to a lumbar artery span more than 10x, the renal origins lie
// `renal_gap` apart, the splenic and hepatic arteries leave the celiac trunk
// at one point (branches of a branch), the bends of the small arteries have
// radii of `tight_bend` vessel radii, and the aorta turns into the right
// common iliac at the bifurcation.
std::vector<BranchSpec> visceral_aorta(const Values& v) {
  const double L = v.at("aorta_length"), r0 = v.at("aorta_inlet_radius"), r1 = v.at("aorta_outlet_radius"),
               ri = v.at("iliac_radius"), tight = v.at("tight_bend"), deg = kDegree;
  if (r1 >= r0) throw bad("aorta_outlet_radius", "must be less than aorta_inlet_radius (the aorta tapers)");
  if (ri >= r1) throw bad("iliac_radius", "must be less than aorta_outlet_radius");
  if (tight <= 1.5) throw bad("tight_bend", "must exceed 1.5 vessel radii (the wall would fold inside the bend)");
  // The aorta, then a 30-degree turn (radius 3 iliac radii) into the right
  // common iliac; the radius tapers to the iliac's over the turn and the
  // iliac's first half (a gentle taper: the wall stays delta r thick).
  const double turn = 30 * deg, bend = 3 * ri, iliac = v.at("iliac_length");
  const auto aorta_radius = [=](double s) {
    if (s <= L) return r0 + (r1 - r0) * s / L;
    const double t = std::clamp((s - L) / (bend * turn + 0.5 * (iliac - bend * turn)), 0.0, 1.0);
    return r1 + (ri - r1) * t * t * (3 - 2 * t);
  };
  Curve aorta(Vec3::Zero(), -kZ);
  aorta.line(L).arc(bend, turn, -kX).line(iliac - bend * turn);
  std::vector<BranchSpec> out{{"aorta", aorta, aorta_radius}};
  const Vec3 down = -kZ, left_iliac_dir(std::sin(turn), 0, -std::cos(turn));
  const double renal = v.at("renal_position"), gap = v.at("renal_gap"), small = v.at("smallest_radius");
  const double right_internal_at = L + bend * turn + 0.5 * (iliac - bend * turn);
  const std::vector<SideBranch> sides = {
      // name, parent, at, dir, radius, stem, bend, angle, toward, length
      {"celiac", "aorta", 3.0, kY, 0.35, 2.8, 0, 0, down, 2.8},
      {"splenic", "celiac", 2.2, kX, 0.25, 0.8, tight * 0.25, 90 * deg, down, 3.5},
      {"hepatic", "celiac", 2.2, -kX, 0.22, 0.8, tight * 0.22, 60 * deg, down, 3.0},
      {"sma", "aorta", 4.5, kY, 0.35, 1.8, 1.0, 90 * deg, down, 7.0},
      {"left_renal", "aorta", renal, kX, 0.28, 1.8, 3.0, 20 * deg, down, 4.0},
      {"right_renal", "aorta", renal + gap, -kX, 0.28, 1.8, 3.0, 20 * deg, down, 4.0},
      {"lumbar", "aorta", 9.0, -kY, small, 1.6, 0, 0, down, 2.0},
      {"ima", "aorta", 0.75 * L, kY, 0.15, 1.4, tight * 0.15, 60 * deg, down, 3.0},
      {"left_iliac", "aorta", L, left_iliac_dir, ri, iliac, 0, 0, down, iliac},
      {"left_internal_iliac", "left_iliac", 0.5 * iliac, -kY, 0.2, 0.8, tight * 0.2, 60 * deg, down, 2.5},
      {"right_internal_iliac", "aorta", right_internal_at, -kY, 0.2, 0.8, tight * 0.2, 60 * deg, down, 2.5},
  };
  for (const SideBranch& b : sides) {
    const auto parent = std::find_if(out.begin(), out.end(), [&](const BranchSpec& s) { return s.name == b.parent; });
    // A bend inside the parent's lumen would fold the loft.
    if (b.bend > 0 && b.stem <= parent->radius(b.at) + b.radius)
      throw bad("tight_bend", "the " + b.name + " would bend inside the " + b.parent);
    Curve c(parent->axis.point(b.at), b.dir);
    c.line(b.stem).arc(b.bend, b.angle, b.toward).line(b.length - b.stem - b.bend * b.angle);
    out.push_back({b.name, c, constant(b.radius)});
  }
  return out;
}

struct Kind {
  std::string name, description, wall;
  double delta;  // wall.delta of a new case (parallel-branches: its parameter)
  std::vector<IdealizedParameter> parameters;
  std::function<std::vector<BranchSpec>(const Values&)> build;
};

const std::vector<Kind>& kinds() {
  using D = Dimension;
  const D L = D::kLength, A = D::kAngle, N = D::kDimensionless;
  const double deg = kDegree;
  static const std::vector<IdealizedParameter> sampling{
      {"contour_points", 64, N, "points per contour"},
      {"contour_spacing", 1.0, N, "contour spacing along the path, in smallest branch radii"},
      {"path_spacing", 0.1, N, "path point spacing, in smallest branch radii"}};
  const auto with_sampling = [](std::vector<IdealizedParameter> p) {
    p.insert(p.end(), sampling.begin(), sampling.end());
    return p;
  };
  static const std::vector<Kind> all{
      {"straight-tube", "straight tube along +z", "neo-hookean", 0.1,
       with_sampling({{"radius", 0.3, L, "lumen radius"}, {"length", 3.0, L, "tube length"}}),
       straight_tube},
      {"curved-tube", "idealized coronary artery (curved tube benchmark, Balzani et al. 2016)", "goh",
       0.4,
       with_sampling({{"radius", 0.15, L, "lumen radius"},
                      {"inlet_length", 1.0, L, "straight inlet segment, along +x"},
                      {"bend_radius", 1.5, L, "radius of curvature of the centreline arc"},
                      {"bend_angle", 90 * deg, A, "angle of the arc (turning toward +y)"},
                      {"outlet_length", 1.0, L, "straight outlet segment"}}),
       curved_tube},
      {"t-junction", "main tube with a perpendicular side branch", "goh", 0.1,
       with_sampling({{"main_radius", 0.3, L, "main tube lumen radius"},
                      {"main_length", 4.0, L, "main tube length, along +x"},
                      {"side_radius", 0.2, L, "side branch lumen radius"},
                      {"side_length", 2.0, L, "side branch length from the main axis, along +y"},
                      {"side_position", 2.0, L, "where the side branch leaves the main axis"}}),
       t_junction},
      {"abdominal-aorta", "abdominal aorta with celiac, SMA and renal arteries", "goh", 0.15,
       with_sampling({
           {"aorta_length", 15.0, L, "aorta length, along -z from the inlet"},
           {"aorta_inlet_radius", 1.0, L, "aorta lumen radius at the inlet (top)"},
           {"aorta_outlet_radius", 0.8, L, "aorta lumen radius at the infrarenal outlet"},
           {"celiac_position", 3.0, L, "celiac origin below the aorta inlet"},
           {"celiac_radius", 0.35, L, "celiac trunk lumen radius"},
           {"celiac_length", 3.0, L, "celiac path length from the aorta axis"},
           {"celiac_stem", 1.5, L, "straight anterior (+y) part from the aorta axis"},
           {"celiac_bend_radius", 2.0, L, "radius of the downward bend"},
           {"celiac_angle", 30 * deg, A, "downward turn of the bend"},
           {"sma_position", 4.5, L, "superior mesenteric origin below the aorta inlet"},
           {"sma_radius", 0.35, L, "superior mesenteric lumen radius"},
           {"sma_length", 6.0, L, "superior mesenteric path length from the aorta axis"},
           {"sma_stem", 1.4, L, "straight anterior (+y) part from the aorta axis"},
           {"sma_bend_radius", 1.0, L, "radius of the downward bend"},
           {"sma_angle", 90 * deg, A, "downward turn of the bend (90 deg: runs parallel to the aorta)"},
           {"left_renal_position", 6.2, L, "left renal origin below the aorta inlet (+x side)"},
           {"right_renal_position", 6.0, L, "right renal origin below the aorta inlet (-x side)"},
           {"renal_radius", 0.28, L, "renal artery lumen radius"},
           {"renal_length", 4.0, L, "renal path length from the aorta axis"},
           {"renal_stem", 1.5, L, "straight lateral part from the aorta axis"},
           {"renal_bend_radius", 3.0, L, "radius of the downward bend"},
           {"renal_angle", 20 * deg, A, "downward turn of the bend"}}),
       abdominal_aorta},
      {"visceral-aorta",
       "many-branch abdominal tree at patient scale: 12 branches, radii 0.12-1.4 cm, close renal origins, "
       "branches of branches, tight bends (issue 24)",
       "goh", 0.2,
       with_sampling({{"aorta_length", 16.0, L, "aorta length, along -z from the inlet to the bifurcation"},
                      {"aorta_inlet_radius", 1.4, L, "aorta lumen radius at the inlet (top)"},
                      {"aorta_outlet_radius", 0.9, L, "aorta lumen radius at the bifurcation"},
                      {"iliac_radius", 0.5, L, "common iliac lumen radius"},
                      {"iliac_length", 5.0, L, "common iliac path length"},
                      {"renal_position", 6.2, L, "left renal origin below the aorta inlet (+x side)"},
                      {"renal_gap", 0.25, L, "the right renal origin lies this far below the left"},
                      {"smallest_radius", 0.12, L, "lumbar artery lumen radius (the smallest branch)"},
                      {"tight_bend", 2.5, N, "bend radius of the splenic, hepatic, IMA and internal iliac arteries, in their radii"}}),
       visceral_aorta},
      {"parallel-branches",
       "parent splitting into a large and a small branch that run side by side (centerline "
       "misidentification test)",
       "goh", 0.2,
       with_sampling({{"parent_radius", 0.4, L, "parent lumen radius"},
                      {"parent_length", 3.0, L, "parent length, along +z, up to the split"},
                      {"large_radius", 0.3, L, "large branch lumen radius after the taper"},
                      {"taper_length", 1.0, L, "smooth taper from parent to large radius, after the split"},
                      {"small_radius", 0.15, L, "small branch lumen radius"},
                      {"branch_angle", 30 * deg, A, "small branch divergence from the parent axis"},
                      {"bend_radius", 1.0, L, "radius of the bend back to parallel"},
                      {"parallel_length", 4.0, L, "length of the side-by-side run"},
                      {"delta", 0.2, N, "wall thickness ratio: exterior wall = (1 + delta) lumen radius"},
                      {"gap", 0.5, N, "exterior wall gap along the run, in small radii"}}),
       parallel_branches},
  };
  return all;
}

const Kind& find_kind(const std::string& name) {
  for (const Kind& k : kinds())
    if (k.name == name) return k;
  std::string valid;
  for (const Kind& k : kinds()) valid += (valid.empty() ? "" : ", ") + k.name;
  throw InputError("", "kind " + name, "unknown kind (valid: " + valid + ")");
}

// Defaults with overrides, checked; `file`/`record` locate errors.
Values values_of(const Kind& kind, const Values& overrides, const std::string& file,
                 const std::string& record) {
  Values v;
  std::string valid;
  for (const auto& p : kind.parameters) {
    v[p.name] = p.value;
    valid += (valid.empty() ? "" : ", ") + p.name;
  }
  for (const auto& entry : overrides) {
    const std::string& name = entry.first;  // not a structured binding: lambdas capture it (clang)
    const double value = entry.second;
    const auto error = [&](const std::string& what) { return InputError(file, record + name, what); };
    auto it = std::find_if(kind.parameters.begin(), kind.parameters.end(),
                           [&](const IdealizedParameter& p) { return p.name == name; });
    if (it == kind.parameters.end())
      throw error("unknown parameter for " + kind.name + " (valid: " + valid + ")");
    if (!std::isfinite(value)) throw error("must be a finite number");
    if (it->dimension == Dimension::kAngle ? (value < 0 || value > kPi) : value <= 0)
      throw error(it->dimension == Dimension::kAngle ? "must be between 0 and 180 deg" : "must be > 0");
    if (name == "contour_points" && (value != std::floor(value) || value < 8))
      throw error("must be an integer >= 8");
    if (name == "path_spacing" && value > 1) throw error("must be <= 1 (path points every radius at most)");
    v[name] = value;
  }
  return v;
}

const BranchSpec& find_branch(const std::vector<BranchSpec>& specs, const std::string& name) {
  if (name.empty()) return specs.front();
  for (const auto& s : specs)
    if (s.name == name) return s;
  throw InputError("", "branch " + name, "no such branch");
}

// ---- sampling into SimVascular paths and contours --------------------------------

// A unit vector perpendicular to t, from the world axis least aligned with it.
Vec3 perpendicular(const Vec3& t) {
  int k = 0;
  for (int i = 1; i < 3; ++i)
    if (std::abs(t[i]) < std::abs(t[k])) k = i;
  const Vec3 e = Vec3::Unit(k);
  return (e - e.dot(t) * t).normalized();
}

// Parallel transport of u from tangent t0 to t1 (rotation about t0 x t1).
Vec3 transport(const Vec3& u, const Vec3& t0, const Vec3& t1) {
  const Vec3 k = t0.cross(t1);
  const double s = k.norm(), c = t0.dot(t1);
  Vec3 r = u;
  if (s > 0) {
    const Vec3 a = k / s;
    r = u * c + a.cross(u) * s + a * a.dot(u) * (1 - c);
  }
  r -= r.dot(t1) * t1;
  return r.normalized();
}

data::Branch sample(const BranchSpec& spec, int path_id, const Values& v) {
  const double length = spec.axis.length();
  double r_min = std::numeric_limits<double>::max(), r_max = 0;
  for (int k = 0; k <= 200; ++k) {
    const double r = spec.radius(length * k / 200);
    r_min = std::min(r_min, r);
    r_max = std::max(r_max, r);
  }
  const int n = std::max(2, static_cast<int>(std::ceil(length / (v.at("path_spacing") * r_min))) + 1);
  const double h = length / (n - 1);

  data::Branch b;
  b.name = spec.name;
  b.path_file = "Paths/" + spec.name + ".pth";
  b.ctgr_file = "Segmentations/" + spec.name + ".ctgr";
  data::Path& path = b.path;
  path.name = spec.name;
  path.header = data::HeaderStyle::kFormatElement;
  path.attributes = {{"id", std::to_string(path_id)}, {"method", "2"}, {"calculation_number", "0"},
                     {"spacing", fmt(h)}, {"reslice_size", "5"}};
  path.element_attributes = {{"id", "0"}, {"method", "2"}, {"calculation_number", "0"},
                             {"spacing", fmt(h)}};
  path.control_points = spec.axis.control_points();
  for (size_t i = 0; i < path.control_points.size(); ++i) path.control_ids.push_back(static_cast<int>(i));
  for (int i = 0; i < n; ++i) {
    data::PathPoint p;
    p.id = i;
    p.pos = spec.axis.point(i * h);
    p.tangent = spec.axis.tangent(i * h);
    p.rotation = i == 0 ? perpendicular(p.tangent)
                        : transport(path.points.back().rotation, path.points.back().tangent, p.tangent);
    path.points.push_back(p);
  }

  data::ContourGroup& group = b.contours;
  group.name = spec.name;
  group.header = data::HeaderStyle::kFormatElement;
  group.attributes = {{"path_name", spec.name}, {"path_id", std::to_string(path_id)},
                      {"reslice_size", "5"}, {"point_2D_display_size", ""}, {"point_size", ""}};
  // As SimVascular writes them (Segmentations/circle.ctgr of the demo project).
  group.lofting_parameters = {
      {"method", "nurbs"}, {"sampling", "60"}, {"sample_per_seg", "12"}, {"use_linear_sample", "1"},
      {"linear_multiplier", "10"}, {"use_fft", "0"}, {"num_modes", "20"}, {"u_degree", "2"},
      {"v_degree", "2"}, {"u_knot_type", "derivative"}, {"v_knot_type", "average"},
      {"u_parametric_type", "centripetal"}, {"v_parametric_type", "chord"}};
  const int points = static_cast<int>(v.at("contour_points"));
  const int m = std::clamp(static_cast<int>(std::lround(length / (v.at("contour_spacing") * r_min))) + 1, 2, n);
  for (int j = 0; j < m; ++j) {
    const int at = static_cast<int>(std::lround(static_cast<double>(j) * (n - 1) / (m - 1)));
    const data::PathPoint& pp = path.points[at];
    const double r = spec.radius(at * h);
    data::Contour c;
    c.id = j;
    c.attributes = {{"id", std::to_string(j)}, {"type", "Circle"}, {"method", "Manual"},
                    {"closed", "true"}, {"min_control_number", "2"}, {"max_control_number", "2"},
                    {"subdivision_type", "0"}, {"subdivision_number", std::to_string(points)},
                    {"subdivision_spacing", fmt(2 * kPi * r / points)}};
    c.path_point = pp;
    // Counter-clockwise about the tangent, starting along the rotation vector.
    const Vec3 u = pp.rotation, w = pp.tangent.cross(u).normalized();
    for (int k = 0; k < points; ++k) {
      const double t = 2 * kPi * k / points;
      c.contour_points.push_back(pp.pos + r * (std::cos(t) * u + std::sin(t) * w));
      c.contour_ids.push_back(k);
    }
    c.control_points = {pp.pos, c.contour_points.front()};  // centre, a point on the circle
    c.control_ids = {0, 1};
    group.contours.push_back(std::move(c));
  }
  return b;
}

std::string with_unit(double value, Dimension d) {
  if (d == Dimension::kLength) return fmt(value) + " cm";
  if (d == Dimension::kAngle) return fmt(value * 180 / kPi) + " deg";
  return fmt(value);
}

}  // namespace

const std::vector<std::string>& idealized_kinds() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n;
    for (const Kind& k : kinds()) n.push_back(k.name);
    return n;
  }();
  return names;
}

std::vector<IdealizedParameter> idealized_parameters(const std::string& kind) {
  return find_kind(kind).parameters;
}

std::map<std::string, double> idealized_values(const std::string& kind,
                                               const std::map<std::string, double>& overrides) {
  return values_of(find_kind(kind), overrides, "", "parameter ");
}

std::vector<data::Branch> make_idealized(const std::string& kind,
                                       const std::map<std::string, double>& overrides) {
  const Kind& k = find_kind(kind);
  const Values v = values_of(k, overrides, "", "parameter ");
  std::vector<data::Branch> out;
  int id = 1;
  for (const BranchSpec& spec : k.build(v)) out.push_back(sample(spec, id++, v));
  return out;
}

std::vector<Eigen::Vector3d> idealized_axis(const std::string& kind,
                                            const std::map<std::string, double>& overrides,
                                            const std::string& branch, double step) {
  const Kind& k = find_kind(kind);
  const auto specs = k.build(values_of(k, overrides, "", "parameter "));
  const Curve& axis = find_branch(specs, branch).axis;
  const int n = std::max(2, static_cast<int>(std::ceil(axis.length() / step)) + 1);
  std::vector<Vec3> out;
  for (int i = 0; i < n; ++i) out.push_back(axis.point(axis.length() * i / (n - 1)));
  return out;
}

double distance_to_axis(const std::string& kind, const std::map<std::string, double>& overrides,
                        const std::string& branch, const Eigen::Vector3d& point) {
  const Kind& k = find_kind(kind);
  const auto specs = k.build(values_of(k, overrides, "", "parameter "));
  return find_branch(specs, branch).axis.distance(point);
}

std::string idealized_scene_wall(const std::string& kind) { return find_kind(kind).wall; }

double idealized_wall_delta(const std::string& kind, const std::map<std::string, double>& values) {
  const auto it = values.find("delta");
  return it != values.end() ? it->second : find_kind(kind).delta;
}

std::string idealized_case_yaml(const std::string& kind,
                                const std::map<std::string, double>& overrides) {
  const Kind& k = find_kind(kind);
  const Values v = values_of(k, overrides, "", "parameter ");
  YAML::Emitter e;
  e << YAML::BeginMap << YAML::Key << "name" << YAML::Value << kind << YAML::Key << "description"
    << YAML::Value << k.description << YAML::Key << "scene" << YAML::Value << YAML::BeginMap
    << YAML::Key << "wall" << YAML::Value << k.wall << YAML::EndMap;
  e << YAML::Key << "geometry" << YAML::Value << YAML::BeginMap << YAML::Key << "generator"
    << YAML::Value << kind << YAML::Key << "parameters" << YAML::Value << YAML::BeginMap;
  for (const auto& p : k.parameters)
    e << YAML::Key << p.name << YAML::Value << with_unit(v.at(p.name), p.dimension);
  e << YAML::EndMap << YAML::Key << "branches" << YAML::Value << YAML::Flow << YAML::BeginSeq;
  for (const auto& s : k.build(v)) e << s.name;
  e << YAML::EndSeq << YAML::EndMap;
  e << YAML::Key << "lumen" << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::EndMap << YAML::Key << "wall"
    << YAML::Value << YAML::BeginMap << YAML::Key << "delta" << YAML::Value
    << fmt(idealized_wall_delta(kind, v)) << YAML::EndMap << YAML::EndMap;
  return "# Written by tunica-case --kind " + kind + " (docs/idealized-cases.md)\n" + e.c_str() + "\n";
}

std::map<std::string, double> case_parameters(const ConfigNode& geometry, const std::string& kind) {
  const Kind& k = find_kind(kind);
  const ConfigNode params = geometry.child("parameters");
  std::vector<std::string> names;
  for (const auto& p : k.parameters) names.push_back(p.name);
  params.allow_only(names);
  Values overrides;
  for (const auto& p : k.parameters)
    if (params.has(p.name)) overrides[p.name] = params.quantity(p.name, p.dimension);
  values_of(k, overrides, geometry.file(), "key " + geometry.key_path("parameters") + ".");
  return overrides;
}

std::vector<data::Branch> load_case_branches(const CaseConfig& config) {
  const ConfigNode g = config.section("geometry");
  g.allow_only({"project", "paths", "segmentations", "branches", "generator", "parameters"});
  const std::vector<std::string> names = g.has("branches") ? g.texts("branches") : std::vector<std::string>{};
  if (!g.has("generator")) {
    const fs::path project = config.resolve(g.text("project", "."));
    return io::read_project((project / g.text("paths", "Paths")).string(),
                            (project / g.text("segmentations", "Segmentations")).string(), names);
  }
  const std::string kind = g.text("generator");
  try {
    find_kind(kind);
  } catch (const InputError& e) {
    throw InputError(config.file(), "key geometry.generator", e.what());
  }
  const Values overrides = case_parameters(g, kind);
  std::vector<data::Branch> all;
  try {
    all = make_idealized(kind, overrides);
  } catch (const InputError& e) {
    throw InputError(config.file(), "key geometry.parameters", e.what());
  }
  if (names.empty()) return all;
  std::vector<data::Branch> out;
  for (const auto& n : names) {
    auto it = std::find_if(all.begin(), all.end(), [&](const data::Branch& b) { return b.name == n; });
    if (it == all.end()) {
      std::string have;
      for (const auto& b : all) have += (have.empty() ? "" : ", ") + b.name;
      throw InputError(config.file(), "key geometry.branches",
                       "no branch '" + n + "' in " + kind + " (it has: " + have + ")");
    }
    out.push_back(*it);
  }
  return out;
}

void write_branches(const std::string& folder, const std::vector<data::Branch>& branches,
                    OutputSet& out) {
  for (const data::Branch& b : branches) {
    io::write_pth(out.add((fs::path(folder) / "Paths" / (b.path.name + ".pth")).string()), b.path);
    io::write_ctgr(out.add((fs::path(folder) / "Segmentations" / (b.contours.name + ".ctgr")).string()),
                   b.contours);
  }
}

}  // namespace tunica::geometry
