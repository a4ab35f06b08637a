// The rigid-wall fluid scene of tunica-solve (issue 8): steady Poiseuille
// flow in a straight tube r = 0.3 cm, L = 3 cm, mu = 0.04 P, rho = 1.06
// (Re ~ 17): the inflow flux equals Q to round-off, the outflow equals the
// inflow (the mass equation tested with q = 1 is exact), and the pressure
// drop between the inlet and outlet mean pressures against Hagen-Poiseuille
// 8 mu L Q / (pi r^4) on the pipeline's own straight-tube meshes (boundary
// layer, HXT core: the meshes a user gets); bad input.
#include <gmsh.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "../support/testing.hpp"
#include "../solver/lumen_meshes.hpp"

namespace tunica::testing {
namespace {

constexpr double kR = 0.3, kL = 3.0, kMu = 0.04, kRho = 1.06, kQ = 0.3;

// Volume `fluid`; faces inlet (z = 0), outlet (z = L), interface (r = R).
void write_tube(const std::string& file, double h, double ry = kR) { lumen::write_tube(file, h, kR, kL, ry); }

std::string fluid_case(const std::string& extra = "") {
  std::ostringstream s;
  s << "material:\n  fluid: {density: " << kRho << ", viscosity: " << kMu << "}\n"
    << "fluid:\n  inlet: {face: inlet, flow: " << kQ << "}\n  walls: [interface]\n"
    << "  outlets:\n    outlet: {type: pressure, value: 0}\n"
    << "time: {dt: 1, steps: 1, quasi_static: true}\n"
    << "solver:\n  newton: {rtol: 1e-10, atol: 1e-12}\n"
    << extra;
  return s.str();
}

struct PoiseuilleRun {
  double inlet_flow = 0, outlet_flow = 0, drop = 0, area = 0;
};

PoiseuilleRun solve_poiseuille(const std::string& mesh, const std::string& out, const std::string& outlet) {
  std::string text = fluid_case();
  text.replace(text.find("    outlet:"), 11, "    " + outlet + ":");
  write_file(out + ".yaml", text);
  const RunResult r = run(bin("tunica-solve") + " --scene fluid --case " + out + ".yaml --mesh " + mesh + " --out " + out);
  EXPECT_EQ(r.code, 0) << r.output;
  auto row = last_row(out + "/outlets.csv");
  return {row["inlet_flow"], row[outlet + "_flow"], row["inlet_pressure"] - row[outlet + "_pressure"],
          row["inlet_area"]};
}

PoiseuilleRun poiseuille(const TempDir& dir, double h, double ry = kR) {
  const std::string tag = "h" + std::to_string(int(std::lround(h * 1000))) + (ry != kR ? "e" : "");
  write_tube(dir / (tag + ".msh"), h, ry);
  return solve_poiseuille(dir / (tag + ".msh"), dir / tag, "outlet");
}

TEST(FluidScene, PoiseuillePressureDropOnStraightTubeLevels) {
  const TempDir dir("fluid-poiseuille");
  const double exact = 8 * kMu * kL * kQ / (M_PI * std::pow(kR, 4));
  for (const std::string level : {"coarse", "medium"}) {
    const PoiseuilleRun p = solve_poiseuille(lumen::straight_tube_case_mesh(dir.str(), level), dir / level, "outlet_tube");
    const double err = (p.drop - exact) / exact;
    // The polygonal section is smaller than pi r^2: with the mesh's own area
    // the Hagen-Poiseuille drop is exact * (pi r^2 / A)^2 (the geometric part
    // of the error; the rest is the discretization's).
    const double exact_area = exact * std::pow(M_PI * kR * kR / p.area, 2);
    std::printf("%s: inlet flux %.12g (Q = %g), outlet flux %.12g, dP = %.6g (Hagen-Poiseuille %.6g: "
                "rel. error %+.4f; with the meshed area %.6g cm^2: %+.4f)\n",
                level.c_str(), -p.inlet_flow, kQ, p.outlet_flow, p.drop, exact, err, p.area,
                (p.drop - exact_area) / exact_area);
    EXPECT_NEAR(-p.inlet_flow, kQ, 1e-8 * kQ);  // flow = int v . n_out: negative at the inlet
    EXPECT_NEAR(p.outlet_flow, kQ, 1e-8 * kQ);
    // Acceptance: 2 % at level medium (measured -1.4 % coarse, -1.9 % medium,
    // docs/verification.md; the three-level table: bench/poiseuille-levels.sh).
    if (level == "medium") EXPECT_LT(std::abs(err), 0.02);
  }
}

TEST(FluidScene, EllipticInletFluxIsExact) {
  const TempDir dir("fluid-ellipse");
  const PoiseuilleRun p = poiseuille(dir, 0.12, 0.2);
  EXPECT_NEAR(-p.inlet_flow, kQ, 1e-8 * kQ);
}

TEST(FluidScene, BadInputExitsOne) {
  const TempDir dir("fluid-bad");
  const std::string mesh = dir / "m.msh";
  write_tube(mesh, 0.2);
  auto code = [&](const std::string& text) {
    write_file(dir / "c.yaml", text);
    return run(bin("tunica-solve") + " --scene fluid --case " + (dir / "c.yaml") + " --mesh " + mesh + " --out " +
               (dir / "o"))
        .code;
  };
  std::string no_inlet = fluid_case();
  no_inlet.replace(no_inlet.find("face: inlet"), 11, "face: nope");
  EXPECT_EQ(code(no_inlet), 1);
  std::string bad_dt = fluid_case();
  bad_dt.replace(bad_dt.find("dt: 1"), 5, "dt: -1");
  EXPECT_EQ(code(bad_dt), 1);
}

}  // namespace
}  // namespace tunica::testing
