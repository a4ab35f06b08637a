// tunica-solve as a user runs it: 2 MPI ranks give the 1-rank displacement
// to solver tolerance; the XDMF outputs (fields, values against the
// analytic strain and fibre invariant); bad input exits 1 with a message
// naming the key and writes nothing; a numerical failure exits 2 naming the
// step and leaves the completed steps readable; the dynamic mode.
#include <gtest/gtest.h>

#include <chrono>
#include <regex>

#include <nlohmann/json.hpp>

#include <Eigen/Geometry>
#include <cmath>
#include <filesystem>
#include <fstream>

#include "../solver/solver_testing.hpp"

namespace tunica::testing {
namespace {

namespace fs = std::filesystem;
const TubeWall kTube;
const char* kNeoHookean = "{model: neo-hookean, mu: 1e6, incompressible: true}";
const char* kGoh = "{model: goh, mu: 41.4 kPa, k1: 2018.8 kPa, k2: 20, kappa: 0.226, theta: 47 deg, incompressible: true}";


double max_abs(const std::vector<double>& v) {
  double m = 0;
  for (double x : v) m = std::max(m, std::abs(x));
  return m;
}

// One mesh and fibres for the whole binary.
struct Fixture {
  TempDir dir{"solve-tool"};
  std::string mesh = dir / "tube.msh", fibers = dir / "fibers.h5";
  Fixture() {
    write_quarter_tube(mesh, kTube, 0.05);
    write_tube_fibers(fibers, mesh, 47 * M_PI / 180);
  }
};
const Fixture& fixture() {
  static Fixture f;
  return f;
}

TEST(solver_tool, two_ranks_give_the_one_rank_displacement) {
  if (!have_mpirun()) GTEST_SKIP() << "mpirun not found";
  const Fixture& f = fixture();
  TempDir dir("solve-np");
  write_file(dir / "case.yaml", inflation_case(kGoh, 1.6e5, 3, "solver: {newton: {rtol: 1e-10}}\n"));
  std::vector<std::vector<double>> u;
  for (int n : {1, 2}) {
    const std::string out = dir / ("np" + std::to_string(n));
    const RunResult r = run(mpirun(n) + bin("tunica-solve") + " --case " + (dir / "case.yaml") + " --mesh " + f.mesh +
                            " --fibers " + f.fibers + " --out " + out);
    ASSERT_EQ(r.code, 0) << r.output;
    nlohmann::json log;
    std::ifstream(out + "/solver-log.json") >> log;
    EXPECT_EQ(int(log["ranks"]), n);
    for (int tets : log["tetrahedra_per_rank"]) EXPECT_GT(tets, 0) << "an empty partition";
    u.push_back(io::read_h5_dataset(out + "/results.h5", "/displacement/3"));
  }
  ASSERT_EQ(u[0].size(), u[1].size());
  double diff = 0;
  for (size_t i = 0; i < u[0].size(); ++i) diff = std::max(diff, std::abs(u[0][i] - u[1][i]));
  std::printf("1 vs 2 ranks: max |u1 - u2| = %.2e cm, max |u| = %.2e cm\n", diff, max_abs(u[0]));
  EXPECT_LE(diff, 1e-8 * max_abs(u[0]));
}

// A failure on two ranks ends both, with exit 2, one message and the steps
// done kept (issue 27, Deliver 4; fem/rank_failure.hpp): on one rank alone
// (TUNICA_INJECT_FAULT: the other rank waits in the next assembly), and on
// both (a load no step can carry: every rank has the same error).
TEST(solver_tool, a_failure_on_one_rank_or_on_both_ends_both_with_one_message) {
  if (!have_mpirun()) GTEST_SKIP() << "mpirun not found";
  const Fixture& f = fixture();
  TempDir dir("solve-np-fail");
  auto count = [](const std::string& text, const std::string& what) {
    int n = 0;
    for (size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
    return n;
  };
  write_file(dir / "case.yaml", inflation_case(kNeoHookean, 2e5, 4, ""));
  const auto t0 = std::chrono::steady_clock::now();
  const RunResult alone = run("TUNICA_INJECT_FAULT=1:2 " + mpirun(2) + bin("tunica-solve") + " --case " +
                              (dir / "case.yaml") + " --mesh " + f.mesh + " --out " + (dir / "alone"));
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_EQ(alone.code, 2) << alone.output;
  EXPECT_LT(seconds, 10.0) << alone.output;
  EXPECT_EQ(count(alone.output, "a fault injected on rank 1"), 1) << alone.output;
  EXPECT_EQ(io::read_xdmf_steps(dir / "alone/results.xdmf").size(), 2u);  // t = 0 and the one step done
  write_file(dir / "heavy.yaml", inflation_case(kNeoHookean, 2e9, 4, "solver: {max_cutbacks: 2}\n"));
  const RunResult both = run(mpirun(2) + bin("tunica-solve") + " --case " + (dir / "heavy.yaml") + " --mesh " + f.mesh +
                             " --out " + (dir / "both"));
  EXPECT_EQ(both.code, 2) << both.output;
  EXPECT_EQ(count(both.output, "numerical error"), 1) << both.output;
  EXPECT_TRUE(fs::exists(dir / "both/solver-log.json"));
}

// Every field of every step, and two of them against the analytic solution
// at each cell centroid: with c = r_i^2 - R_i^2 of the run, the hoop stretch
// l^2 = (R^2 + c)/R^2 gives E_max = (l^2 - 1)/2 (neo-Hookean) and the GOH
// invariant kappa (l^2 + l^-2 + 1) + (1 - 3 kappa)(cos^2 t + sin^2 t l^2) - 1.
TEST(solver_tool, xdmf_outputs) {
  const Fixture& f = fixture();
  TempDir dir("solve-out");
  write_file(dir / "case.yaml",
             "material:\n  wall: " + std::string(kGoh) +
                 "\nboundary_conditions:\n  wall_inlet: {type: fixed_axial}\n  wall_outlet: {type: fixed_axial}\n"
                 "  sym_x: {type: fixed_axial}\n  sym_y: {type: fixed_axial}\n"
                 "  interface: {type: pressure, value: 120 mmHg, ramp: 1 s}\n"
                 "time: {dt: 0.25 s, steps: 4, quasi_static: true, output_every: 2}\n");
  const RunResult r = solve(dir / "case.yaml", f.mesh, dir / "out", "--fibers " + f.fibers);
  ASSERT_EQ(r.code, 0) << r.output;
  // The log's progress: each step of all, its time, the wall time and the time left.
  for (int k = 1; k <= 4; ++k) {
    const std::regex line("step " + std::to_string(k) + "/4 t = " + (k == 4 ? std::string("1") : "0\\.[257]+") +
                          " s, [0-9.]+ s elapsed, [0-9.]+ s left: [0-9]+ Newton iterations");
    EXPECT_TRUE(std::regex_search(r.output, line)) << "no progress line for step " << k << ":\n" << r.output;
  }
  EXPECT_NE(r.output.find("step 4/4 t = 1 s, "), std::string::npos);
  EXPECT_NE(r.output.find("0.0 s left: "), std::string::npos) << "nothing left after the last step";
  EXPECT_EQ(r.output.find("\x1b["), std::string::npos) << "terminal codes in a log file";
  const auto steps = io::read_xdmf_steps(dir / "out/results.xdmf");
  ASSERT_EQ(steps.size(), 3u);  // t = 0, 0.5, 1
  EXPECT_DOUBLE_EQ(steps[2].time, 1.0);
  for (const char* name : {"displacement", "velocity", "pressure", "cauchy_stress", "von_mises",
                           "max_principal_strain", "J", "fiber_invariant_a0", "fiber_invariant_b0"})
    EXPECT_TRUE(steps[2].attributes.count(name)) << name;

  const data::TetMesh mesh = io::read_msh(f.mesh, {{"wall"}, {}});
  const Inflation inf = inner_radius(dir / "out", f.mesh, "interface");
  const double c = inf.mean_radius[2] * inf.mean_radius[2] - kTube.Ri * kTube.Ri;
  std::vector<size_t> dims;
  const auto strain = io::read_h5_dataset(dir / "out/results.h5", "/max_principal_strain/2", &dims);
  ASSERT_EQ(dims[0], mesh.tets.size());
  const auto Ia = io::read_h5_dataset(dir / "out/results.h5", "/fiber_invariant_a0/2");
  const auto Ib = io::read_h5_dataset(dir / "out/results.h5", "/fiber_invariant_b0/2");
  const auto sigma = io::read_h5_dataset(dir / "out/results.h5", "/cauchy_stress/2", &dims);
  ASSERT_EQ(dims[1], 9u);
  const double kappa = 0.226, s2 = std::pow(std::sin(47 * M_PI / 180), 2);
  double strain_err = 0, inv_err = 0, strain_max = 0, inv_max = 0, strain_mean_err = 0, inv_mean_err = 0;
  double volume = 0, strain_fe = 0, strain_an = 0, inv_fe = 0, inv_an = 0;
  for (size_t e = 0; e < mesh.tets.size(); ++e) {
    Eigen::Vector3d x = Eigen::Vector3d::Zero();
    for (int v : mesh.tets[e]) x += mesh.nodes[size_t(v)] / 4;
    const double R = std::hypot(x.x(), x.y()), l2 = (R * R + c) / (R * R);
    const double E = (l2 - 1) / 2, I = kappa * (l2 + 1 / l2 + 1) + (1 - 3 * kappa) * ((1 - s2) + s2 * l2) - 1;
    strain_err = std::max(strain_err, std::abs(strain[e] - E)), strain_max = std::max(strain_max, E);
    strain_mean_err += std::abs(strain[e] - E) / double(mesh.tets.size());
    const auto& t = mesh.tets[e];
    const double V = (mesh.nodes[size_t(t[1])] - mesh.nodes[size_t(t[0])])
                         .dot((mesh.nodes[size_t(t[2])] - mesh.nodes[size_t(t[0])])
                                  .cross(mesh.nodes[size_t(t[3])] - mesh.nodes[size_t(t[0])])) / 6;
    volume += V, strain_fe += V * strain[e], strain_an += V * E, inv_fe += V * 0.5 * (Ia[e] + Ib[e]), inv_an += V * I;
    inv_mean_err += 0.5 * (std::abs(Ia[e] - I) + std::abs(Ib[e] - I)) / double(mesh.tets.size());
    inv_err = std::max(inv_err, std::max(std::abs(Ia[e] - I), std::abs(Ib[e] - I))), inv_max = std::max(inv_max, I);
    // Symmetric Cauchy stress.
    EXPECT_NEAR(sigma[9 * e + 1], sigma[9 * e + 3], 1e-6 * std::abs(sigma[9 * e]) + 1e-6);
  }
  std::printf("cells: max principal strain error mean %.2e max %.2e (largest value %.3e), fibre invariant error mean %.2e max %.2e (largest %.3e)\n",
              strain_mean_err, strain_err, strain_max, inv_mean_err, inv_err, inv_max);
  std::printf("volume averages: max principal strain %.5f (analytic %.5f), fibre invariant %.5f (analytic %.5f)\n",
              strain_fe / volume, strain_an / volume, inv_fe / volume, inv_an / volume);
  // P1 strains are constant per element: pointwise O(h) (3 elements across
  // the wall here), their volume averages much closer.
  EXPECT_LE(std::abs(strain_fe - strain_an), 0.02 * strain_an);
  EXPECT_LE(std::abs(inv_fe - inv_an), 0.02 * inv_an);
  EXPECT_LE(strain_mean_err, 0.1 * strain_max);
  EXPECT_LE(inv_mean_err, 0.15 * inv_max);
}

// A bad input exits 1, names the file and key, and writes nothing.
struct BadCase {
  const char* name;
  std::string material;    // material.wall
  std::string extra;       // appended to the case
  std::string args;        // "fibers" -> the fixture's fibres, "other" -> fibres of another mesh, "" none
  std::string expect;      // in the message
  bool replace_bcs = false;
};

void PrintTo(const BadCase& b, std::ostream* os) { *os << b.name; }

class solver_tool_bad_input : public ::testing::TestWithParam<BadCase> {};

// On a terminal (a pseudo-terminal from util-linux's `script`) the step line
// is one line rewritten in place: each step's line starts with a carriage
// return and an erase, no newline between one step's and the next, and the
// run's last line ends with one (issue 29, Deliver 4).
TEST(solver_tool, on_a_terminal_the_step_line_is_updated_in_place) {
  const Fixture& f = fixture();
  TempDir dir("solve-terminal");
  write_file(dir / "case.yaml", inflation_case(kNeoHookean, 2e5, 4));
  const std::string command = bin("tunica-solve") + " --case " + (dir / "case.yaml") + " --mesh " + f.mesh +
                              " --out " + (dir / "out");
  const RunResult r = run("script -qec '" + command + "' /dev/null");
  ASSERT_EQ(r.code, 0) << r.output;
  std::vector<size_t> at;
  for (int k = 1; k <= 4; ++k) {
    at.push_back(r.output.find("\r\x1b[K[tunica] step " + std::to_string(k) + "/4 t = "));
    ASSERT_NE(at.back(), std::string::npos) << "step " << k << " not drawn in place:\n" << r.output;
  }
  for (int k = 0; k + 1 < 4; ++k)
    EXPECT_EQ(r.output.substr(at[size_t(k)], at[size_t(k) + 1] - at[size_t(k)]).find('\n'), std::string::npos)
        << "a new line between steps " << k + 1 << " and " << k + 2;
  EXPECT_NE(r.output.find("load steps 4/4, "), std::string::npos) << r.output;
  ASSERT_FALSE(r.output.empty());
  EXPECT_EQ(r.output.back(), '\n');
}

TEST_P(solver_tool_bad_input, exits_1_without_output) {
  const BadCase& b = GetParam();
  const Fixture& f = fixture();
  TempDir dir("solve-bad");
  std::string text = inflation_case(b.material, 1e5, 2, b.extra);
  if (b.replace_bcs) text = "material:\n  wall: " + b.material + "\n" + b.extra;
  write_file(dir / "case.yaml", text);
  std::string args;
  if (b.args == "fibers") args = "--fibers " + f.fibers;
  if (b.args == "other") {
    const std::string other = dir / "other.msh";
    write_quarter_tube(other, kTube, 0.06);
    write_tube_fibers(dir / "other.h5", other, 0.8);
    args = "--fibers " + (dir / "other.h5");
  }
  if (b.args.rfind("--", 0) == 0) args = b.args;  // options as given
  const RunResult r = solve(dir / "case.yaml", f.mesh, dir / "out", args);
  EXPECT_EQ(r.code, 1) << r.output;
  EXPECT_NE(r.output.find(b.expect), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir / "out")) << "output written for bad input";
}

const std::string kTime = "time: {dt: 0.5, steps: 2, quasi_static: true}\n";
const std::string kBcs = "boundary_conditions:\n  wall_inlet: {type: fixed}\n";

INSTANTIATE_TEST_SUITE_P(
    cases, solver_tool_bad_input,
    ::testing::Values(
        BadCase{"goh_without_fibres", kGoh, "", "", "--fibers"},
        BadCase{"fibres_for_another_mesh", kGoh, "", "other", "another mesh"},
        BadCase{"negative_mu", "{model: neo-hookean, mu: -1e6, incompressible: true}", "", "", "material.wall.mu"},
        BadCase{"negative_bulk_modulus", "{model: neo-hookean, mu: 1e6, bulk_modulus: -5}", "", "",
                "material.wall.bulk_modulus"},
        BadCase{"negative_k1", "{model: goh, mu: 41.4 kPa, k1: -1 kPa, k2: 20, theta: 47 deg, incompressible: true}",
                "", "fibers", "material.wall.k1"},
        BadCase{"kappa_above_one_third",
                "{model: goh, mu: 41.4 kPa, k1: 1 kPa, k2: 20, kappa: 0.4, theta: 47 deg, incompressible: true}", "",
                "fibers", "material.wall.kappa"},
        BadCase{"negative_kappa",
                "{model: goh, mu: 41.4 kPa, k1: 1 kPa, k2: 20, kappa: -0.1, theta: 47 deg, incompressible: true}", "",
                "fibers", "material.wall.kappa"},
        BadCase{"unknown_face", kNeoHookean, "boundary_conditions:\n  wall_inlett: {type: fixed}\n" + kTime, "",
                "did you mean 'wall_inlet'", true},
        BadCase{"unknown_condition", kNeoHookean, "boundary_conditions:\n  wall_inlet: {type: clamped}\n" + kTime, "",
                "boundary_conditions.wall_inlet.type", true},
        BadCase{"pressure_without_value", kNeoHookean, "boundary_conditions:\n  interface: {type: pressure}\n" + kTime,
                "", "boundary_conditions.interface.value", true},
        BadCase{"pressure_wrong_unit", kNeoHookean,
                "boundary_conditions:\n  interface: {type: pressure, value: 3 mm}\n" + kTime, "",
                "boundary_conditions.interface.value", true},
        BadCase{"bad_axis", kNeoHookean, "boundary_conditions:\n  wall_inlet: {type: fixed_axial, axis: [0, 0]}\n" + kTime,
                "", "boundary_conditions.wall_inlet.axis", true},
        BadCase{"non_planar_face_without_axis", kNeoHookean,
                "boundary_conditions:\n  interface: {type: fixed_axial}\n" + kTime, "", "not planar", true},
        BadCase{"missing_dt", kNeoHookean, kBcs + "time: {steps: 3}\n", "", "time.dt", true},
        BadCase{"steps_and_end_time", kNeoHookean, kBcs + "time: {dt: 0.1, steps: 3, end_time: 1}\n", "",
                "either steps or end_time", true},
        BadCase{"rho_inf_out_of_range", kNeoHookean, kBcs + "time: {dt: 0.1, steps: 3, rho_inf: 2}\n", "",
                "time.rho_inf", true},
        BadCase{"unknown_solver_key", kNeoHookean, "solver: {newton: {rtoll: 1e-6}}\n", "", "solver.newton.rtoll"},
        BadCase{"bad_petsc_options", kNeoHookean, "solver: {petsc_options: \"ksp_type gmres\"}\n", "",
                "solver.petsc_options"},
        // The initialization's options belong to their scenes (the fluid's flow, the FSI's start).
        BadCase{"initial_flow_outside_fsi", kNeoHookean, "", "--initial-flow flow/results.xdmf", "--scene fsi"},
        BadCase{"initialization_outside_fluid", kNeoHookean, "", "--initialization", "--scene fluid"},
        BadCase{"initialization_without_prestress_flow", kNeoHookean, "", "--scene fluid --initialization",
                "prestress.flow"}),
    [](const auto& info) { return std::string(info.param.name); });

TEST(solver_tool, missing_mesh_exits_1) {
  TempDir dir("solve-nomesh");
  write_file(dir / "case.yaml", inflation_case(kNeoHookean, 1e5, 2));
  const RunResult r = solve(dir / "case.yaml", dir / "absent.msh", dir / "out");
  EXPECT_EQ(r.code, 1) << r.output;
  EXPECT_NE(r.output.find("absent.msh"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir / "out"));
}

// Past the limit pressure of the incompressible neo-Hookean tube,
// P_max = mu ln(R_o/R_i) = 0.405 mu, there is no equilibrium: exit 2 naming
// the step and a hint, the steps before it readable in results.xdmf.
TEST(solver_tool, numerical_failure_exits_2_and_keeps_the_completed_steps) {
  const Fixture& f = fixture();
  TempDir dir("solve-fail");
  write_file(dir / "case.yaml",
             inflation_case(kNeoHookean, 6e5, 10, "solver: {max_cutbacks: 2, newton: {max_iterations: 12}}\n"));
  const RunResult r = solve(dir / "case.yaml", f.mesh, dir / "out");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("numerical error: step "), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("hint:"), std::string::npos) << r.output;
  const auto steps = io::read_xdmf_steps(dir / "out/results.xdmf");
  EXPECT_GE(steps.size(), 5u);   // t = 0 .. 0.4 at least (P <= 2.4e5 < P_max)
  EXPECT_LE(steps.size(), 7u);   // not past P_max = 4.05e5 (t = 0.675)
  const auto u = io::read_h5_dataset(dir / "out/results.h5", "/displacement/" + std::to_string(steps.size() - 1));
  EXPECT_GT(max_abs(u), 0.0);
  nlohmann::json log;
  std::ifstream(dir / "out/solver-log.json") >> log;
  EXPECT_EQ(log["status"], "failed");
}

// Dynamic generalized-alpha: a cosine ramp over many wall periods
// (T ~ 2 pi R/c, c = sqrt(mu/rho0) = 1000 cm/s: ~2 ms) gives the quasi-static
// inflation; Newton keeps converging quadratically with the inertia terms.
TEST(solver_tool, dynamic_slow_ramp_matches_quasi_static) {
  const Fixture& f = fixture();
  TempDir dir("solve-dyn");
  const std::string bcs =
      "boundary_conditions:\n  wall_inlet: {type: fixed_axial}\n  wall_outlet: {type: fixed_axial}\n"
      "  sym_x: {type: fixed_axial}\n  sym_y: {type: fixed_axial}\n"
      "  interface: {type: pressure, value: 1e5, ramp: 0.05 s, ramp_shape: cosine}\n";
  write_file(dir / "dyn.yaml", "material:\n  wall: " + std::string(kNeoHookean) + "\n" + bcs +
                                   "time: {dt: 1 ms, steps: 60, rho_inf: 0.5}\n");
  write_file(dir / "qs.yaml", "material:\n  wall: " + std::string(kNeoHookean) + "\n" + bcs +
                                  "time: {dt: 5 ms, steps: 12, quasi_static: true}\n");
  ASSERT_EQ(solve(dir / "dyn.yaml", f.mesh, dir / "dyn").code, 0);
  ASSERT_EQ(solve(dir / "qs.yaml", f.mesh, dir / "qs").code, 0);
  const Inflation dyn = inner_radius(dir / "dyn", f.mesh, "interface");
  const Inflation qs = inner_radius(dir / "qs", f.mesh, "interface");
  const double u_dyn = dyn.mean_radius.back() - kTube.Ri, u_qs = qs.mean_radius.back() - kTube.Ri;
  std::printf("t = 60 ms: u_r dynamic %.6f, quasi-static %.6f cm (%.3f%%)\n", u_dyn, u_qs,
              100 * std::abs(u_dyn - u_qs) / u_qs);
  EXPECT_LE(std::abs(u_dyn - u_qs), 0.01 * u_qs);
  nlohmann::json log;
  std::ifstream(dir / "dyn/solver-log.json") >> log;
  for (const auto& s : log["steps"]) EXPECT_LE(int(s["newton"][0]["iterations"]), 6);
}

// radial_only on both annular ends (about the z axis) instead of fixed_axial,
// with the symmetry planes (on the rims both constraints combine, the
// circumferential direction there being the plane's normal): the
// plane-strain solution satisfies both, so the inflation agrees, and the end
// nodes move radially only.
TEST(solver_tool, radial_only_ends) {
  const Fixture& f = fixture();
  TempDir dir("solve-radial");
  const std::string head = "material:\n  wall: " + std::string(kNeoHookean) + "\nboundary_conditions:\n";
  const std::string load = "  interface: {type: pressure, value: 1e5, ramp: 1}\ntime: {dt: 0.25, steps: 4, quasi_static: true}\n";
  write_file(dir / "sym.yaml", head + "  wall_inlet: {type: fixed_axial}\n  wall_outlet: {type: fixed_axial}\n"
                                      "  sym_x: {type: fixed_axial}\n  sym_y: {type: fixed_axial}\n" + load);
  write_file(dir / "radial.yaml", head + "  wall_inlet: {type: radial_only, axis: [0, 0, 1], origin: [0, 0, 0]}\n"
                                         "  wall_outlet: {type: radial_only, axis: [0, 0, 1], origin: [0, 0, 0]}\n"
                                         "  sym_x: {type: fixed_axial}\n  sym_y: {type: fixed_axial}\n" + load);
  for (const char* c : {"sym", "radial"}) {
    const RunResult r = solve(dir / (std::string(c) + ".yaml"), f.mesh, dir / c);
    ASSERT_EQ(r.code, 0) << r.output;
  }
  const Inflation sym = inner_radius(dir / "sym", f.mesh, "interface");
  const Inflation radial = inner_radius(dir / "radial", f.mesh, "interface");
  const double u_sym = sym.mean_radius.back() - kTube.Ri, u_radial = radial.mean_radius.back() - kTube.Ri;
  std::printf("u_r: symmetry planes %.6f, radial_only ends %.6f cm\n", u_sym, u_radial);
  EXPECT_NEAR(u_radial, u_sym, 0.005 * u_sym);
  const data::TetMesh mesh = io::read_msh(f.mesh, {{"wall"}, {}});
  const auto u = io::read_h5_dataset(dir / "radial/results.h5", "/displacement/4");
  double off = 0, along = 0;
  for (const char* face : {"wall_inlet", "wall_outlet"})
    for (const auto& t : mesh.faces.at(face))
      for (int v : t) {
        const Eigen::Vector3d X = mesh.nodes[size_t(v)], U(u[3 * size_t(v)], u[3 * size_t(v) + 1], u[3 * size_t(v) + 2]);
        const Eigen::Vector3d e_r = Eigen::Vector3d(X.x(), X.y(), 0).normalized();
        off = std::max(off, (U - U.dot(e_r) * e_r).norm()), along = std::max(along, U.dot(e_r));
      }
  std::printf("end nodes: radial displacement up to %.3e, off-radial %.2e cm\n", along, off);
  EXPECT_LE(off, 1e-12);
}

// Robin springs on the exterior, traction -k u per reference area: the
// outer Cauchy stress is sigma_rr(r_o) = -k (r_o - R_o) R_o/r_o, so
// P = int (sigma_tt - sigma_rr)/r dr + k (r_o - R_o) R_o/r_o.
TEST(solver_tool, robin_exterior_against_analytic) {
  TempDir dir("solve-robin");
  const std::string mesh = dir / "m.msh";
  write_quarter_tube(mesh, kTube, 0.035);
  const double k = 2e6, P = 1.5e5, mu = 1e6;
  write_file(dir / "c.yaml",
             "material:\n  wall: " + std::string(kNeoHookean) +
                 "\nboundary_conditions:\n  wall_inlet: {type: fixed_axial}\n  wall_outlet: {type: fixed_axial}\n"
                 "  sym_x: {type: fixed_axial}\n  sym_y: {type: fixed_axial}\n"
                 "  interface: {type: pressure, value: 1.5e5, ramp: 1}\n  exterior: {type: robin, stiffness: 2e6}\n"
                 "time: {dt: 0.05, steps: 20, quasi_static: true}\n");
  const RunResult r = solve(dir / "c.yaml", mesh, dir / "out");
  ASSERT_EQ(r.code, 0) << r.output;
  const Inflation inf = inner_radius(dir / "out", mesh, "interface");
  auto total = [&](double c) {
    const double ro = std::sqrt(kTube.Ro * kTube.Ro + c);
    return inflation_pressure(neo_hookean_difference(mu), kTube.Ri, kTube.Ro, c) + k * (ro - kTube.Ro) * kTube.Ro / ro;
  };
  double lo = 0, hi = 0.1;
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    (total(mid) < P ? lo : hi) = mid;
  }
  const double exact = std::sqrt(kTube.Ri * kTube.Ri + lo), free_ri = inflated_radius(neo_hookean_difference(mu), kTube.Ri, kTube.Ro, P);
  const double u_fe = inf.mean_radius.back() - kTube.Ri, u_exact = exact - kTube.Ri;
  std::printf("u_r with springs: %.6f (analytic %.6f, %.3f%%), without: %.6f cm\n", u_fe, u_exact,
              100 * std::abs(u_fe - u_exact) / u_exact, free_ri - kTube.Ri);
  EXPECT_LE(std::abs(u_fe - u_exact), 0.015 * u_exact);
  EXPECT_LT(u_exact, 0.8 * (free_ri - kTube.Ri));  // the springs matter
}

// solver.petsc_options reach the KSP (GMRES + ASM/ILU: many linear
// iterations per solve), the command line wins over them (back to one LU
// solve per iteration), and both give the same displacement.
TEST(solver_tool, petsc_options_from_the_case_and_the_command_line) {
  const Fixture& f = fixture();
  TempDir dir("solve-ksp");
  write_file(dir / "case.yaml",
             inflation_case(kNeoHookean, 1e5, 2,
                            "solver: {petsc_options: \"-ksp_type gmres -pc_type asm -sub_pc_type ilu -ksp_rtol 1e-12 "
                            "-ksp_max_it 1000\"}\n"));
  std::vector<std::vector<double>> u;
  std::vector<int> linear;
  for (const std::string args : {"", "-ksp_type preonly -pc_type lu -pc_factor_mat_solver_type mumps"}) {
    const std::string out = dir / (args.empty() ? "case" : "cli");
    const RunResult r = solve(dir / "case.yaml", f.mesh, out, args);
    ASSERT_EQ(r.code, 0) << r.output;
    nlohmann::json log;
    std::ifstream(out + "/solver-log.json") >> log;
    linear.push_back(0);
    for (const auto& s : log["steps"])
      for (int its : s["newton"][0]["linear_iterations"]) linear.back() = std::max(linear.back(), its);
    u.push_back(io::read_h5_dataset(out + "/results.h5", "/displacement/2"));
  }
  std::printf("largest linear iterations per solve: GMRES+ASM %d, LU %d\n", linear[0], linear[1]);
  EXPECT_GT(linear[0], 5);
  EXPECT_EQ(linear[1], 1);
  double diff = 0;
  for (size_t i = 0; i < u[0].size(); ++i) diff = std::max(diff, std::abs(u[0][i] - u[1][i]));
  EXPECT_LE(diff, 1e-7 * max_abs(u[1]));
}

// Generalized-alpha is second order in time with inertia: the wall ringing
// after a 1 ms cosine pressure ramp (period ~2 ms), u at t = 3 ms with dt,
// dt/2, dt/4: successive differences shrink by ~4.
TEST(solver_tool, dynamic_second_order_in_time) {
  const Fixture& f = fixture();
  TempDir dir("solve-dt");
  std::vector<std::vector<double>> u;
  for (int n : {15, 30, 60}) {
    const std::string name = "n" + std::to_string(n);
    write_file(dir / (name + ".yaml"),
               "material:\n  wall: " + std::string(kNeoHookean) +
                   "\nboundary_conditions:\n  wall_inlet: {type: fixed_axial}\n  wall_outlet: {type: fixed_axial}\n"
                   "  sym_x: {type: fixed_axial}\n  sym_y: {type: fixed_axial}\n"
                   "  interface: {type: pressure, value: 1e5, ramp: 1 ms, ramp_shape: cosine}\n"
                   "time: {dt: " + std::to_string(3e-3 / n) + ", steps: " + std::to_string(n) +
                   ", rho_inf: 0.5, output_every: " + std::to_string(n) + "}\n"
                   "solver: {newton: {rtol: 1e-12}}\n");
    const RunResult r = solve(dir / (name + ".yaml"), f.mesh, dir / name);
    ASSERT_EQ(r.code, 0) << r.output;
    u.push_back(io::read_h5_dataset(dir / (name + "/results.h5"), "/displacement/1"));
  }
  double d1 = 0, d2 = 0;
  for (size_t i = 0; i < u[0].size(); ++i)
    d1 = std::max(d1, std::abs(u[0][i] - u[1][i])), d2 = std::max(d2, std::abs(u[1][i] - u[2][i]));
  std::printf("dynamic, t = 3 ms: max |u(dt) - u(dt/2)| = %.3e, max |u(dt/2) - u(dt/4)| = %.3e cm, ratio %.2f (order %.2f)\n",
              d1, d2, d1 / d2, std::log2(d1 / d2));
  EXPECT_GE(std::log2(d1 / d2), 1.7);
}

// The mesh of the pipeline: tunica-case straight-tube (r 0.3, wall 0.3-0.33,
// L 3 cm), tunica-spline, tunica-wall, tunica-mesh (fluid + wall); the solid
// scene reads its wall region and the mesher's face names. Ends fixed,
// 40 mmHg inside (the incompressible neo-Hookean tube's limit pressure is
// mu ln(1.1) = 91 mmHg): away from the ends the wall is in plane strain, so
// the mid-length inner radius follows the analytic relation.
TEST(solver_tool, pipeline_straight_tube_mesh) {
  TempDir dir("solve-pipeline");
  const std::string d = dir.str();
  for (const std::string cmd :
       {bin("tunica-case") + " --kind straight-tube --out " + d,
        bin("tunica-spline") + " --case " + d + "/case.yaml --out " + d + "/out",
        bin("tunica-wall") + " --case " + d + "/case.yaml --out " + d + "/out",
        bin("tunica-mesh") + " --lumen " + d + "/out/lumen.vtp --exterior " + d + "/out/exterior.vtp --out " + d +
            "/out --size 0.06"}) {
    const RunResult r = run(cmd);
    ASSERT_EQ(r.code, 0) << cmd << "\n" << r.output;
  }
  const double mu = 1.2752e6, P = 40 * 1333.22387415;
  write_file(dir / "solid.yaml",
             "material:\n  wall: {model: neo-hookean, mu: 127.52 kPa, incompressible: true}\n"
             "boundary_conditions:\n  wall_inlet: {type: fixed}\n  wall_outlet_tube: {type: fixed}\n"
             "  interface: {type: pressure, value: 40 mmHg, ramp: 1 s}\n"
             "time: {dt: 0.2 s, steps: 5, quasi_static: true}\n");
  const std::string mesh_file = d + "/out/mesh.msh";
  const RunResult r = solve(dir / "solid.yaml", mesh_file, dir / "res");
  ASSERT_EQ(r.code, 0) << r.output;
  const data::TetMesh mesh = io::read_msh(mesh_file, {{"wall"}, {}});
  const auto u = io::read_h5_dataset(dir / "res/results.h5", "/displacement/5");
  std::vector<int> nodes;
  for (const auto& t : mesh.faces.at("interface")) nodes.insert(nodes.end(), t.begin(), t.end());
  std::sort(nodes.begin(), nodes.end());
  nodes.erase(std::unique(nodes.begin(), nodes.end()), nodes.end());
  double r_sum = 0, R_sum = 0, n = 0;
  for (int v : nodes) {
    const Eigen::Vector3d X = mesh.nodes[size_t(v)];
    if (std::abs(X.z() - 1.5) > 0.3) continue;  // mid-length: 5 radii from the fixed ends
    const Eigen::Vector3d x = X + Eigen::Vector3d(u[3 * size_t(v)], u[3 * size_t(v) + 1], u[3 * size_t(v) + 2]);
    r_sum += std::hypot(x.x(), x.y()), R_sum += std::hypot(X.x(), X.y()), ++n;
  }
  const double exact = inflated_radius(neo_hookean_difference(mu), 0.3, 0.33, P);
  const double u_fe = (r_sum - R_sum) / n, u_exact = exact - 0.3;
  std::printf("mesher's tube, %zu wall nodes: mid-length u_r %.5f cm, analytic %.5f cm (%.2f%%)\n", mesh.nodes.size(),
              u_fe, u_exact, 100 * (u_fe - u_exact) / u_exact);
  EXPECT_LE(std::abs(u_fe - u_exact), 0.03 * u_exact);
}

}  // namespace
}  // namespace tunica::testing
