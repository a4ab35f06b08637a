#include "material/material_config.hpp"

#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

#include "core/error.hpp"
#include "material/goh.hpp"
#include "material/neo_hookean.hpp"

namespace tunica::material {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kInf = std::numeric_limits<double>::infinity();

std::string show(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

// Where a value must lie (open ends where the flags say); `text` says it.
struct Range {
  double lo, hi;
  bool lo_open = false, hi_open = false;
  const char* text;  // "> 0", "in [0, 1/3]", ...
};

// `v`, the value of `key`, or an InputError naming the key; `unit` is the CGS
// unit the message shows `v` in.
double checked(const ConfigNode& n, const std::string& key, double v, const Range& r,
               const char* unit = "") {
  const bool ok = (r.lo_open ? v > r.lo : v >= r.lo) && (r.hi_open ? v < r.hi : v <= r.hi);
  if (!ok)
    throw InputError(n.file(), "key " + n.key_path(key),
                     key + " must be " + r.text + " (got " + show(v) + unit + ")");
  return v;
}

const Range kPositive{0, kInf, true, true, "> 0"};
const Range kNonNegative{0, kInf, false, true, ">= 0"};

double positive(const ConfigNode& n, const std::string& key, Dimension dim, const char* unit) {
  return checked(n, key, n.quantity(key, dim), kPositive, unit);
}
double positive(const ConfigNode& n, const std::string& key, Dimension dim, double fallback,
                const char* unit) {
  return checked(n, key, n.quantity(key, dim, fallback), kPositive, unit);
}

const std::vector<std::string>& goh_keys() {
  static const std::vector<std::string> k = {"model", "density", "mu", "k1", "k2", "kappa",
                                             "theta", "gamma", "bulk_modulus", "incompressible"};
  return k;
}
const std::vector<std::string>& neo_hookean_keys() {
  static const std::vector<std::string> k = {"model", "density", "mu", "bulk_modulus",
                                             "incompressible"};
  return k;
}

std::string wall_model(const ConfigNode& wall) {
  if (!wall.has("model"))
    throw InputError(wall.file(), "key " + wall.key_path("model"),
                     "missing (required: neo-hookean or goh)");
  return wall.choice("model", {"neo-hookean", "goh"}, "");
}

std::unique_ptr<IsochoricModel> read_isochoric(const ConfigNode& wall, const std::string& model) {
  const double mu = positive(wall, "mu", Dimension::kPressure, " dyn/cm^2");
  if (model == "neo-hookean") return std::make_unique<NeoHookean>(mu);
  const double k1 = checked(wall, "k1", wall.quantity("k1", Dimension::kPressure), kNonNegative,
                            " dyn/cm^2");
  const double k2 = positive(wall, "k2", Dimension::kDimensionless, "");
  const double kappa = checked(wall, "kappa", wall.number("kappa", 0.0),
                               {0, 1.0 / 3.0, false, false, "in [0, 1/3]"});
  return std::make_unique<GOH>(mu, k1, k2, kappa);
}

std::unique_ptr<VolumetricModel> read_volumetric(const ConfigNode& wall) {
  const double rho0 = positive(wall, "density", Dimension::kDensity, 1.0, " g/cm^3");
  if (wall.flag("incompressible", false)) {
    // A bulk modulus next to `incompressible: true` would be silently unused.
    if (wall.has("bulk_modulus"))
      throw InputError(wall.file(), "key " + wall.key_path("bulk_modulus"),
                       "bulk_modulus is unused when incompressible is true: remove one of them");
    return std::make_unique<IncompressibleVolumetric>(rho0);
  }
  if (!wall.has("bulk_modulus"))
    throw InputError(wall.file(), "key " + wall.key_path("bulk_modulus"),
                     "missing (required: a pressure, unless incompressible: true)");
  const double K = positive(wall, "bulk_modulus", Dimension::kPressure, " dyn/cm^2");
  return std::make_unique<SimoTaylorVolumetric>(rho0, K);
}

}  // namespace

MixedSolid read_wall_material(const ConfigNode& wall) {
  const std::string model = wall_model(wall);
  wall.allow_only(model == "goh" ? goh_keys() : neo_hookean_keys());
  if (model == "goh") read_fiber_angles(wall);  // checked here too: one pass finds every error
  return MixedSolid(read_isochoric(wall, model), read_volumetric(wall));
}

FiberAngles read_fiber_angles(const ConfigNode& wall) {
  FiberAngles a;
  a.theta = checked(wall, "theta", wall.quantity("theta", Dimension::kAngle),
                    {0, kPi, false, false, "in [0, 180] deg"}, " rad");
  a.gamma = checked(wall, "gamma", wall.quantity("gamma", Dimension::kAngle, 0.0),
                    {-kPi / 2, kPi / 2, false, false, "in [-90, 90] deg"}, " rad");
  return a;
}

NewtonianFluid read_fluid_material(const ConfigNode& fluid) {
  fluid.allow_only({"density", "viscosity"});
  return {positive(fluid, "density", Dimension::kDensity, kBloodDensity, " g/cm^3"),
          positive(fluid, "viscosity", Dimension::kViscosity, kBloodViscosity, " P")};
}

LinearElastic read_linear_elastic(const ConfigNode& node) {
  node.allow_only({"lambda", "mu", "youngs_modulus", "poisson_ratio"});
  const bool lame = node.has("lambda") || node.has("mu");
  const bool young = node.has("youngs_modulus") || node.has("poisson_ratio");
  if (lame == young)
    throw InputError(node.file(), "key " + node.path(),
                     "give either lambda and mu or youngs_modulus and poisson_ratio");
  if (young) {
    const double E = positive(node, "youngs_modulus", Dimension::kPressure, " dyn/cm^2");
    const double nu = checked(node, "poisson_ratio", node.quantity("poisson_ratio",
                              Dimension::kDimensionless),
                              {-1, 0.5, true, true, "in (-1, 1/2)"});
    return LinearElastic::from_young_poisson(E, nu);
  }
  const double mu = positive(node, "mu", Dimension::kPressure, " dyn/cm^2");
  // Positive bulk modulus lambda + 2 mu/3 keeps the energy positive definite.
  const double lambda = checked(node, "lambda", node.quantity("lambda", Dimension::kPressure),
                                {-2 * mu / 3, kInf, true, true, "> -2 mu/3"}, " dyn/cm^2");
  return {lambda, mu};
}

Materials read_materials(const ConfigNode& material) {
  material.allow_only({"wall", "fluid"});
  Materials m;
  const ConfigNode wall = material.child("wall");
  if (wall.defined()) {
    m.wall = std::make_unique<MixedSolid>(read_wall_material(wall));
    if (m.wall->uses_fibers()) m.fiber_angles = read_fiber_angles(wall);
  }
  m.fluid = read_fluid_material(material.child("fluid"));
  return m;
}

}  // namespace tunica::material
