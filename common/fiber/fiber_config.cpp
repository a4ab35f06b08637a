#include "fiber/fiber_config.hpp"

#include <cmath>
#include <cstdio>

#include "core/error.hpp"

namespace tunica::fiber {

namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;

std::string degrees(double rad) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g deg", rad / kDeg);
  return buf;
}

material::FiberAngles read_angles(const ConfigNode& n, material::FiberAngles fallback) {
  material::FiberAngles a;
  a.theta = n.quantity("theta", Dimension::kAngle, fallback.theta);
  a.gamma = n.quantity("gamma", Dimension::kAngle, fallback.gamma);
  check_fiber_angles(a, n.file(), "key " + n.key_path("theta") + " / " + n.key_path("gamma"));
  return a;
}

double in_range(const ConfigNode& n, const std::string& key, double v, double lo, double hi, bool open,
                const char* text) {
  const bool ok = open ? (v > lo && v < hi) : (v >= lo && v <= hi);
  if (!ok) throw InputError(n.file(), "key " + n.key_path(key), key + " must be " + text + " (got " + std::to_string(v) + ")");
  return v;
}

}  // namespace

void check_fiber_angles(const material::FiberAngles& a, const std::string& file, const std::string& where) {
  // theta beyond 90 deg only swaps the roles of a0 and b0 with e_a reversed.
  if (!(a.theta >= 0 && a.theta <= 90 * kDeg + 1e-12))
    throw InputError(file, where, "theta must be in [0, 90] deg (got " + degrees(a.theta) + ")");
  if (!(a.gamma >= -90 * kDeg - 1e-12 && a.gamma <= 90 * kDeg + 1e-12))
    throw InputError(file, where, "gamma must be in [-90, 90] deg (got " + degrees(a.gamma) + ")");
}

FiberSettings read_fiber_settings(const CaseConfig& config) {
  FiberSettings s;
  const ConfigNode f = config.section("fiber");
  f.allow_only({"method", "theta", "gamma", "branches", "phi", "radial", "stress"});
  // The fibre angles: this section, else a goh wall's material section.
  const ConfigNode wall = config.section("material").child("wall");
  const bool goh = wall.defined() && wall.text("model", "") == "goh";
  if (goh && wall.has("theta")) {
    const material::FiberAngles m{wall.quantity("theta", Dimension::kAngle), wall.quantity("gamma", Dimension::kAngle, 0.0)};
    if (f.has("theta") && std::abs(f.quantity("theta", Dimension::kAngle) - m.theta) > 1e-12)
      throw InputError(config.file(), "key fiber.theta",
                       "disagrees with material.wall.theta (" + degrees(m.theta) + "): give it once");
    if (f.has("gamma") && std::abs(f.quantity("gamma", Dimension::kAngle) - m.gamma) > 1e-12)
      throw InputError(config.file(), "key fiber.gamma",
                       "disagrees with material.wall.gamma (" + degrees(m.gamma) + "): give it once");
    s.angles = m;
  }
  s.angles = read_angles(f, s.angles);
  const ConfigNode branches = f.child("branches");
  for (const auto& name : branches.keys()) {
    const ConfigNode b = branches.child(name);
    b.allow_only({"theta", "gamma"});
    s.branch_angles[name] = read_angles(b, s.angles);
  }
  s.method = method_from_name(f.choice("method", method_names(), method_name(s.method)));
  const ConfigNode phi = f.child("phi");
  phi.allow_only({"form", "exponent", "epsilon"});
  s.phi.form = phi.choice("form", {"power", "smoothstep"}, "power") == "power" ? ScalingFunction::Form::kPower
                                                                            : ScalingFunction::Form::kSmoothstep;
  s.phi.exponent = in_range(phi, "exponent", phi.number("exponent", s.phi.exponent), 0, 1e3, true, "in (0, 1000)");
  s.phi.epsilon = in_range(phi, "epsilon", phi.number("epsilon", s.phi.epsilon), 0, 1, true, "in (0, 1)");
  s.radial.closest = f.choice("radial", {"closest-point", "closest-node"}, "closest-point") == "closest-node"
                         ? ClosestOnSurface::kNode
                         : ClosestOnSurface::kPoint;
  const ConfigNode st = f.child("stress");
  st.allow_only({"poisson_ratio", "robin", "pressure"});
  s.stress.poisson_ratio =
      in_range(st, "poisson_ratio", st.number("poisson_ratio", s.stress.poisson_ratio), -1, 0.5, true, "in (-1, 0.5)");
  s.stress.robin = in_range(st, "robin", st.number("robin", s.stress.robin), 0, 1e6, true, "in (0, 1e6)");
  s.stress.pressure = in_range(st, "pressure", st.number("pressure", s.stress.pressure), 0, 1e-2, true, "in (0, 1e-2]");
  return s;
}

}  // namespace tunica::fiber
