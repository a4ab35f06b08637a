// The stability suite (issue 9, ctest label `hard`): cases where a solver
// is known to struggle, each run through tunica-solve at a coarse size. Every
// case must finish with finite, bounded fields and a converged last step, or
// stop with exit code 2 and a message naming the step, leaving only complete
// steps in results.h5 (never a NaN). Each prints its iteration counts in a
// `stability:` line, tabulated in docs/stability.md.
#include <gmsh.h>
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <set>

#include "../scene/wave_case.hpp"
#include "../solver/lumen_meshes.hpp"
#include "../solver/solver_testing.hpp"
#include "mesh/fsi_mesher.hpp"

namespace tunica::testing {
namespace {

constexpr double k200mmHg = 26664.4;  // dyn/cm^2

struct Outcome {
  int code = -1;
  std::string status, output;
  int steps = 0, newton = 0, linear = 0, cutbacks = 0;
  bool finite = true;
  double largest = 0;  ///< largest |value| of the checked field over the output steps
};

// Runs tunica-solve and reads what it left: solver-log.json and the last
// output steps of `field` (every component checked for NaN/Inf).
Outcome solve_and_read(const std::string& case_file, const std::string& mesh, const std::string& out,
                       const std::string& field, const std::string& extra_args = "") {
  Outcome o;
  const RunResult r = run(bin("tunica-solve") + " --case " + case_file + " --mesh " + mesh + " --out " + out + " " +
                          extra_args);
  o.code = r.code, o.output = r.output;
  std::ifstream in(out + "/solver-log.json");
  if (!in) return o;
  const auto log = nlohmann::json::parse(in);
  o.status = log.value("status", "");
  for (const auto& s : log["steps"]) {
    ++o.steps;
    o.newton += s["newton_iterations"].get<int>();
    o.linear += s["linear_iterations"].get<int>();
    o.cutbacks += s["cutbacks"].get<int>();
  }
  if (!std::filesystem::exists(out + "/results.xdmf")) return o;
  const auto steps = io::read_xdmf_steps(out + "/results.xdmf");
  for (size_t k = 0; k < steps.size(); ++k) {
    for (const double x : io::read_h5_dataset(out + "/results.h5", "/" + field + "/" + std::to_string(k))) {
      if (!std::isfinite(x)) o.finite = false;
      o.largest = std::max(o.largest, std::abs(x));
    }
  }
  return o;
}

void report(const std::string& name, const Outcome& o) {
  std::printf("stability: %s | exit %d | %s | %d steps | %d Newton | %d linear | %d cutbacks | max %.4g\n",
              name.c_str(), o.code, o.status.c_str(), o.steps, o.newton, o.linear, o.cutbacks, o.largest);
}

// A run that must succeed: exit 0, completed, finite, bounded.
void expect_solved(const Outcome& o, double bound) {
  EXPECT_EQ(o.code, 0) << o.output;
  EXPECT_EQ(o.status, "completed");
  EXPECT_TRUE(o.finite) << "a non-finite value in results.h5";
  EXPECT_GT(o.largest, 0.0);
  EXPECT_LT(o.largest, bound);
}

// A run that cannot be solved: exit 2 with the step named, nothing non-finite written.
void expect_clear_failure(const Outcome& o) {
  EXPECT_EQ(o.code, 2) << o.output;
  EXPECT_EQ(o.status, "failed");
  EXPECT_NE(o.output.find("step 1"), std::string::npos) << o.output;
  EXPECT_NE(o.output.find("residual"), std::string::npos) << o.output;
  EXPECT_TRUE(o.finite);
}

const std::string kPlainNewton = "solver: {newton: {line_search: false}, max_cutbacks: 0}\n";

// ---- The wall: the quarter tube of solver_testing.hpp, inflated ----------------

class StabilityWall : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new TempDir("stability-wall");
    write_quarter_tube(mesh(), TubeWall{}, 0.04);
  }
  static void TearDownTestSuite() { delete dir_; }
  static std::string mesh() { return *dir_ / "quarter.msh"; }
  static Outcome inflate(const std::string& name, const std::string& material, double pressure, int steps,
                         const std::string& extra = "", const std::string& args = "",
                         const std::string& mesh_file = "") {
    write_file(*dir_ / (name + ".yaml"), inflation_case(material, pressure, steps, extra));
    const Outcome o = solve_and_read(*dir_ / (name + ".yaml"), mesh_file.empty() ? mesh() : mesh_file,
                                     *dir_ / name, "displacement", args);
    report(name, o);
    return o;
  }
  static TempDir* dir_;
};
TempDir* StabilityWall::dir_ = nullptr;

std::string neo_hookean(double mu_kpa, double k_over_mu) {
  return "{model: neo-hookean, mu: " + std::to_string(mu_kpa) + " kPa, bulk_modulus: " +
         std::to_string(k_over_mu * mu_kpa) + " kPa}";
}

// A soft neo-Hookean wall (K = 50 mu) loaded by 200 mmHg in one step. The
// ladder measured here (0.04 cm tetrahedra): plain Newton (no line search, no
// cut-back) converges down to mu = 10 kPa (5 iterations) and fails at 8 kPa;
// line search with cut-backs carries 8 kPa through (3 cut-backs); at 6 kPa
// (p/mu = 4.4, a stretch of several times the radius) both stop with exit 2.
TEST_F(StabilityWall, SoftNeoHookeanNeedsLineSearchAndCutbacks) {
  const Outcome plain10 = inflate("nh10-plain", neo_hookean(10, 50), k200mmHg, 1, kPlainNewton);
  expect_solved(plain10, 1.0);
  const Outcome plain8 = inflate("nh8-plain", neo_hookean(8, 50), k200mmHg, 1, kPlainNewton);
  expect_clear_failure(plain8);
  const Outcome robust8 = inflate("nh8-default", neo_hookean(8, 50), k200mmHg, 1);
  expect_solved(robust8, 1.0);
  EXPECT_GT(robust8.cutbacks, 0) << "the cut-back was not needed: the case no longer tests it";
  const Outcome robust6 = inflate("nh6-default", neo_hookean(6, 50), k200mmHg, 1);
  expect_clear_failure(robust6);
}

// Near incompressibility: K / mu = 1e4 (the paper's case-1 mu) at 200 mmHg.
TEST_F(StabilityWall, NearlyIncompressibleNeoHookean) {
  const Outcome o = inflate("nh-k1e4", neo_hookean(127.52, 1e4), k200mmHg, 2);
  expect_solved(o, 0.1);
}

// GOH with fibres at full strength (kappa = 0, k2 = 20: the exponential
// stiffening) at 200 mmHg, the paper's case-3 constants.
TEST_F(StabilityWall, StiffeningGohAt200mmHg) {
  write_tube_fibers(*dir_ / "fibers.h5", mesh(), 47 * M_PI / 180);
  const Outcome o = inflate("goh-k2-20", "{model: goh, mu: 21.4 kPa, k1: 1018.8 kPa, k2: 20, kappa: 0, theta: 47 deg, bulk_modulus: 207.1 kPa}",
                            k200mmHg, 2, "", "--fibers " + (*dir_ / "fibers.h5"));
  expect_solved(o, 1.0);
}

// Slivers on purpose: interior nodes of `in` moved toward the plane of the
// opposite face of one of their tetrahedra until that tetrahedron's
// smallest dihedral angle is `target` degrees (bisection), keeping every
// other tetrahedron of the node above it; up to `count` nodes, none
// sharing a tetrahedron. Returns the nodes moved and the smallest dihedral
// angle of `out`.
std::pair<int, double> write_with_slivers(const std::string& in, const std::string& out, double target, int count) {
  gmsh::initialize();
  gmsh::option::setNumber("General.Terminal", 0);
  gmsh::open(in);
  std::vector<size_t> tags;
  std::vector<double> xyz, param;
  gmsh::model::mesh::getNodes(tags, xyz, param, -1, -1, true, false);
  std::map<size_t, Eigen::Vector3d> x;
  for (size_t i = 0; i < tags.size(); ++i) x[tags[i]] = Eigen::Vector3d(xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2]);
  std::vector<size_t> interior;
  {
    std::vector<size_t> t3;
    std::vector<double> c3, p3;
    gmsh::model::mesh::getNodes(t3, c3, p3, 3, -1, false, false);  // nodes classified on volumes only
    interior = t3;
  }
  std::vector<int> types;
  std::vector<std::vector<size_t>> etags, enodes;
  gmsh::model::mesh::getElements(types, etags, enodes, 3, -1);
  std::vector<std::array<size_t, 4>> tets;
  for (size_t i = 0; i < types.size(); ++i)
    if (types[i] == 4)
      for (size_t e = 0; e + 3 < enodes[i].size(); e += 4)
        tets.push_back({enodes[i][e], enodes[i][e + 1], enodes[i][e + 2], enodes[i][e + 3]});
  std::map<size_t, std::vector<size_t>> star;
  for (size_t t = 0; t < tets.size(); ++t)
    for (size_t n : tets[t]) star[n].push_back(t);
  auto dihedral = [&](size_t t) {
    const auto& k = tets[t];
    return mesh::min_dihedral_deg(x[k[0]], x[k[1]], x[k[2]], x[k[3]]);
  };
  std::set<size_t> locked;  // nodes of tets already made slivers
  int made = 0;
  for (size_t n : interior) {
    if (made == count) break;
    if (locked.count(n)) continue;
    const Eigen::Vector3d x0 = x[n];
    bool done = false;
    for (size_t t : star[n]) {
      std::vector<Eigen::Vector3d> face;
      for (size_t m : tets[t])
        if (m != n) face.push_back(x[m]);
      const Eigen::Vector3d normal = (face[1] - face[0]).cross(face[2] - face[0]).normalized();
      const Eigen::Vector3d foot = x0 - normal * normal.dot(x0 - face[0]);
      auto others_ok = [&]() {
        for (size_t u : star[n])
          if (u != t && dihedral(u) < target + 0.5) return false;
        return true;
      };
      double lo = 0, hi = 1;  // fraction of the way to the face plane
      for (int it = 0; it < 50; ++it) {
        const double mid = 0.5 * (lo + hi);
        x[n] = x0 + mid * (foot - x0);
        (dihedral(t) > target ? lo : hi) = mid;
      }
      x[n] = x0 + lo * (foot - x0);
      if (std::abs(dihedral(t) - target) < 0.05 && others_ok()) {
        for (size_t m : tets[t]) locked.insert(m);
        for (size_t u : star[n])
          for (size_t m : tets[u]) locked.insert(m);
        gmsh::model::mesh::setNode(n, {x[n].x(), x[n].y(), x[n].z()}, {});
        ++made, done = true;
        break;
      }
      x[n] = x0;
    }
    (void)done;
  }
  double worst = 180;
  for (size_t t = 0; t < tets.size(); ++t) worst = std::min(worst, dihedral(t));
  gmsh::option::setNumber("Mesh.MshFileVersion", 4.1);
  gmsh::write(out);
  gmsh::finalize();
  std::printf("slivers: %d nodes moved, smallest dihedral angle %.2f deg\n", made, worst);
  return {made, worst};
}

// The paper's case-1 neo-Hookean wall at 200 mmHg on a mesh with slivers
// (smallest dihedral angle 5 degrees, as the mesher's floor allows).
TEST_F(StabilityWall, MeshWithSlivers) {
  const std::string slivered = *dir_ / "slivers.msh";
  const auto [slivers, worst] = write_with_slivers(mesh(), slivered, 5.0, 8);
  EXPECT_GE(slivers, 4);
  EXPECT_NEAR(worst, 5.0, 0.1);
  const Outcome o = inflate("nh-slivers", neo_hookean(127.52, 6333.3 / 127.52), k200mmHg, 2, "", "", slivered);
  expect_solved(o, 0.1);
}

// ---- The flow: a rigid gmsh tube r = 0.3, L = 1.5, h = 0.08 -------------------

class StabilityFlow : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new TempDir("stability-flow");
    lumen::write_tube(mesh(), 0.08, 0.3, 1.5);
  }
  static void TearDownTestSuite() { delete dir_; }
  static std::string mesh() { return *dir_ / "tube.msh"; }
  static Outcome flow(const std::string& name, const std::string& inflow, const std::string& outlet,
                      const std::string& time) {
    write_file(*dir_ / (name + ".yaml"), "material:\n  fluid: {density: 1.06, viscosity: 0.04}\n"
                                         "fluid:\n  inlet: {face: inlet, flow: " + inflow + "}\n"
                                         "  walls: [interface]\n  outlets:\n    outlet: " + outlet + "\n"
                                         "time: " + time + "\n");
    const Outcome o = solve_and_read(*dir_ / (name + ".yaml"), mesh(), *dir_ / name, "velocity", "--scene fluid");
    report(name, o);
    return o;
  }
  static TempDir* dir_;
};
TempDir* StabilityFlow::dir_ = nullptr;

// Strong reversed flow: Q = 0.5 + 4 sin(2 pi t) mL/s (reversed for 46 % of
// the cycle, mean velocity -12..+16 cm/s, Re up to ~250) into a resistance
// outlet with backflow stabilization (0.2), two cycles.
TEST_F(StabilityFlow, StronglyReversedOutletFlow) {
  const Outcome o = flow("reversed", "{type: fourier, a0: 0.5, b: [4.0], period: 1 s}",
                         "{type: resistance, R: 100, backflow: 0.2}", "{dt: 0.05, steps: 40, output_every: 5}");
  expect_solved(o, 200.0);  // cm/s: ten times the largest mean velocity
}

// A step ten times the Womersley verification's (T/4 instead of T/40) with
// rho_inf = 0, two cycles of an oscillating flow.
TEST_F(StabilityFlow, LargeStepWithRhoInfZero) {
  const Outcome o = flow("large-step", "{type: fourier, a0: 0, b: [1.0, -0.5], period: 1 s}",
                         "{type: pressure, value: 0}", "{dt: 0.25, steps: 8, rho_inf: 0, output_every: 1}");
  expect_solved(o, 50.0);
}

// ---- FSI: the pressure-wave tube (tests/scene/wave_case.hpp) -------------

class StabilityFsi : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new TempDir("stability-fsi");
    ASSERT_FALSE(make_wave_mesh(dir_->str()).empty());
  }
  static void TearDownTestSuite() { delete dir_; }
  static Outcome fsi(const std::string& name, const WaveTube& w) {
    write_file(*dir_ / (name + ".yaml"), wave_case(w));
    const Outcome o = solve_and_read(*dir_ / (name + ".yaml"), *dir_ / "runs/wave/coarse/mesh.msh", *dir_ / name,
                                     "velocity", "--scene fsi");
    report(name, o);
    return o;
  }
  static TempDir* dir_;
};
TempDir* StabilityFsi::dir_ = nullptr;

// The wall as dense as the blood (rho_w = rho): the added-mass ratio that
// makes partitioned (Dirichlet-Neumann) coupling diverge; monolithic here.
TEST_F(StabilityFsi, WallAsDenseAsBlood) {
  WaveTube w;
  w.steps = 20, w.wall_density = 1.0;
  expect_solved(fsi("fsi-added-mass", w), 500.0);  // cm/s
}

// A wall thirty times softer (E = 1e5 dyn/cm^2): the pulse's 1.3e4 dyn/cm^2
// widens the lumen by tens of percent within 2 ms.
TEST_F(StabilityFsi, SoftNeoHookeanWall) {
  WaveTube w;
  w.steps = 20, w.E = 1e5;
  expect_solved(fsi("fsi-soft-wall", w), 500.0);
}

// Ten times the wave test's step (dt = 1 ms, a third of the pulse) with
// rho_inf = 0 (the default): the step is cut back twice on the pulse's rise.
TEST_F(StabilityFsi, LargeStepWithRhoInfZero) {
  WaveTube w;
  w.steps = 6, w.dt = 1e-3;
  const Outcome o = fsi("fsi-large-step", w);
  expect_solved(o, 500.0);
}

}  // namespace
}  // namespace tunica::testing
