// tunica-prestress (paper Algorithm 3; common/scene/prestress_scene.hpp) on
// the quarter tube wall of the inflation tests, plane strain, lumen
// pressure P:
// - the fixed point is reached and sigma0 balances the load exactly in the
//   discrete sense: with the admissible virtual displacement w = (x, y, 0),
//   int_V sigma0 : grad w dV = int_V (sigma0_xx + sigma0_yy) dV must equal
//   the work of the pressure on the faceted interface, P sum_f (w . a_f),
//   computed here from the mesh alone;
// - sigma0 is near Lame's thick-cylinder stress (an independent closed form);
// - tunica-solve --prestress under the same pressure leaves the wall where it
//   was imaged, where without it the wall inflates;
// - one and two ranks give the same sigma0; bad input exit 1 with no file,
//   too few iterations exit 2 with no file.
#include <gtest/gtest.h>
#include <cstdlib>
#include <thread>
#include <chrono>

#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "io/prestress_file.hpp"
#include "../solver/solver_testing.hpp"

namespace tunica::testing {
namespace {
namespace fs = std::filesystem;

const TubeWall kTube;  // R_i 0.3, R_o 0.45, L 0.1 cm
constexpr double kP = 1.0e4;  // dyn/cm^2 (7.5 mmHg: strains ~ 1e-2 with mu 1e6)
const char* kWall = "{model: neo-hookean, mu: 1e6, bulk_modulus: 1e7}";

std::string prestress_case(const std::string& material, const std::string& prestress) {
  return "material:\n  wall: " + material + "\n" + quarter_tube_constraints() + "prestress: " + prestress + "\n";
}

RunResult prestress(const std::string& case_file, const std::string& mesh, const std::string& out,
                    const std::string& extra = "", int ranks = 1) {
  return run((ranks > 1 ? mpirun(ranks) : std::string()) + bin("tunica-prestress") + " --case " + case_file +
             " --mesh " + mesh + " --out " + out + " " + extra);
}

struct Wall {
  data::TetMesh mesh;
  std::vector<Eigen::Vector3d> points;  // quadrature points, tetrahedron-major
  std::vector<double> weights;          // their volume weights
};

Wall wall_points(const std::string& mesh_file) {
  Wall w;
  w.mesh = io::read_msh(mesh_file, {{"wall"}, {}});
  const fem::TetQuadrature& quad = fem::wall_quadrature();
  for (const auto& t : w.mesh.tets) {
    fem::TetNodes X;
    for (int a = 0; a < 4; ++a) X.col(a) = w.mesh.nodes[size_t(t[size_t(a)])];
    const double V = std::abs((X.col(1) - X.col(0)).dot((X.col(2) - X.col(0)).cross(X.col(3) - X.col(0)))) / 6;
    for (int q = 0; q < quad.n_points; ++q) {
      w.points.push_back(X * quad.shape[size_t(q)]);
      w.weights.push_back(6 * V * quad.weight[size_t(q)]);
    }
  }
  return w;
}

// int_V (sigma0_xx + sigma0_yy) dV against the pressure's virtual work on
// the faceted interface for w = (x, y, 0), which the constraints admit (w
// linear: exact at the centroid of each flat triangle; the area vector
// points into the wall).
void expect_balance(const std::string& mesh_file, const std::string& prestress_file, double P, double tol) {
  const Wall w = wall_points(mesh_file);
  const auto sigma0 = io::read_prestress_file(prestress_file, w.mesh);
  ASSERT_EQ(sigma0.size(), w.points.size());
  double internal = 0;
  for (size_t i = 0; i < sigma0.size(); ++i) internal += w.weights[i] * (sigma0[i](0, 0) + sigma0[i](1, 1));
  double external = 0;
  for (const auto& t : w.mesh.faces.at("interface")) {
    const Eigen::Vector3d a = w.mesh.nodes[size_t(t[0])], b = w.mesh.nodes[size_t(t[1])], c = w.mesh.nodes[size_t(t[2])];
    Eigen::Vector3d area = 0.5 * (b - a).cross(c - a);
    const Eigen::Vector3d x = (a + b + c) / 3;
    const Eigen::Vector3d radial(x.x(), x.y(), 0);
    if (area.dot(radial) < 0) area = -area;
    external += P * radial.dot(area);
  }
  std::printf("  int (sigma0_xx + sigma0_yy) dV = %.9e, pressure work %.9e (pi P Ri^2 L / 2 = %.6e)\n", internal,
              external, M_PI * P * kTube.Ri * kTube.Ri * kTube.L / 2);
  EXPECT_NEAR(internal, external, tol * external);
}

void print_iterations(const nlohmann::json& its) {
  std::printf("  |u|_inf per iteration:");
  for (const auto& it : its) std::printf(" %.2e", it["displacement_inf"].get<double>());
  std::printf(" cm\n");
}

class solver_prestress : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new TempDir("prestress");
    write_quarter_tube(*dir_ / "tube.msh", kTube, 0.03);
    write_file(*dir_ / "case.yaml", prestress_case(kWall, "{pressure: " + std::to_string(kP) + ", tolerance: 1e-9 cm}"));
    result_ = new RunResult(prestress(*dir_ / "case.yaml", *dir_ / "tube.msh", *dir_ / "prestress.h5"));
  }
  static void TearDownTestSuite() {
    delete result_;
    delete dir_;
  }
  static TempDir* dir_;
  static RunResult* result_;
};
TempDir* solver_prestress::dir_ = nullptr;
RunResult* solver_prestress::result_ = nullptr;

TEST_F(solver_prestress, converges_and_balances_the_pressure_exactly) {
  ASSERT_EQ(result_->code, 0) << result_->output;
  nlohmann::json log;
  std::ifstream(*dir_ / "prestress-log.json") >> log;
  const auto& its = log["iterations"];
  ASSERT_GE(its.size(), 2u);
  print_iterations(its);
  EXPECT_TRUE(log["converged"].get<bool>());
  EXPECT_LE(its.back()["displacement_inf"].get<double>(), 1e-9);
  // Each iteration moves the wall less (a contraction: the first moves it by
  // the inflation, ~1e-3 cm here).
  for (size_t m = 1; m < its.size(); ++m)
    EXPECT_LT(its[m]["displacement_inf"].get<double>(), 0.5 * its[m - 1]["displacement_inf"].get<double>()) << m;
  // From the second iteration on, the log says how many are left at the
  // rate of the last two: ceil(log(tol / u_2) / log(u_2 / u_1)) after the second.
  if (its.size() > 2) {
    const double u1 = its[0]["displacement_inf"].get<double>(), u2 = its[1]["displacement_inf"].get<double>();
    const long more = long(std::ceil(std::log(log["tolerance"].get<double>() / u2) / std::log(u2 / u1)));
    EXPECT_NE(result_->output.find("prestress iteration 2: "), std::string::npos) << result_->output;
    EXPECT_NE(result_->output.find("; about " + std::to_string(more) + " more ("), std::string::npos)
        << "expected about " << more << " more after iteration 2:\n" << result_->output;
  }

  expect_balance(*dir_ / "tube.msh", *dir_ / "prestress.h5", kP, 1e-6);
}

TEST_F(solver_prestress, is_near_the_lame_stress) {
  ASSERT_EQ(result_->code, 0) << result_->output;
  const Wall w = wall_points(*dir_ / "tube.msh");
  const auto sigma0 = io::read_prestress_file(*dir_ / "prestress.h5", w.mesh);
  // Lame, plane strain: sigma_rr = A (1 - Ro^2/r^2), sigma_tt = A (1 + Ro^2/r^2),
  // sigma_zz = 2 nu A, sigma_rt = 0, A = P Ri^2/(Ro^2 - Ri^2).
  const double Ri = kTube.Ri, Ro = kTube.Ro, A = kP * Ri * Ri / (Ro * Ro - Ri * Ri);
  const double mu = 1e6, K = 1e7, nu = (3 * K - 2 * mu) / (2 * (3 * K + mu));
  double err[4] = {0, 0, 0, 0}, norm[4] = {0, 0, 0, 0};
  for (size_t i = 0; i < sigma0.size(); ++i) {
    const Eigen::Vector3d& x = w.points[i];
    const double r2 = x.x() * x.x() + x.y() * x.y();
    const Eigen::Vector3d er = Eigen::Vector3d(x.x(), x.y(), 0) / std::sqrt(r2), et(-er.y(), er.x(), 0);
    const double got[4] = {er.dot(sigma0[i] * er), et.dot(sigma0[i] * et), sigma0[i](2, 2), er.dot(sigma0[i] * et)};
    const double exact[4] = {A * (1 - Ro * Ro / r2), A * (1 + Ro * Ro / r2), 2 * nu * A, 0};
    for (int k = 0; k < 4; ++k) {
      err[k] += w.weights[i] * std::pow(got[k] - exact[k], 2);
      norm[k] += w.weights[i] * std::pow(k == 3 ? exact[1] : exact[k], 2);  // shear against the hoop stress
    }
  }
  const char* names[4] = {"rr", "tt", "zz", "rt"};
  double rel[4];
  for (int k = 0; k < 4; ++k) {
    rel[k] = std::sqrt(err[k] / norm[k]);
    std::printf("  sigma0_%s: relative L2 difference from Lame %.4f\n", names[k], rel[k]);
  }
  // P1 stresses at h = 0.03 across a 0.15 cm wall, and strains of 1e-2 (the
  // fixed point is the nonlinear one): a few per cent.
  EXPECT_LT(rel[1], 0.03);  // the hoop stress carries the load
  EXPECT_LT(rel[0], 0.15);  // sigma_rr runs from -P to 0: a small quantity
  EXPECT_LT(rel[2], 0.05);
  EXPECT_LT(rel[3], 0.03);
}

TEST_F(solver_prestress, keeps_the_wall_in_place_under_the_same_pressure) {
  ASSERT_EQ(result_->code, 0) << result_->output;
  // Quasi-static, one load step to kP.
  write_file(*dir_ / "load.yaml", inflation_case(kWall, kP, 1));
  const RunResult with = solve(*dir_ / "load.yaml", *dir_ / "tube.msh", *dir_ / "with",
                               "--prestress " + (*dir_ / "prestress.h5"));
  ASSERT_EQ(with.code, 0) << with.output;
  const RunResult without = solve(*dir_ / "load.yaml", *dir_ / "tube.msh", *dir_ / "without");
  ASSERT_EQ(without.code, 0) << without.output;
  const auto last = [&](const std::string& out) {
    const auto steps = io::read_xdmf_steps(out + "/results.xdmf");
    const auto u = io::read_h5_dataset(out + "/results.h5", "/displacement/" + std::to_string(steps.size() - 1));
    double m = 0;
    for (double x : u) m = std::max(m, std::abs(x));
    return m;
  };
  const double u_with = last(*dir_ / "with"), u_without = last(*dir_ / "without");
  std::printf("  |u|_inf at full pressure: %.3e cm with sigma0, %.3e cm without\n", u_with, u_without);
  EXPECT_GT(u_without, 5e-4);
  EXPECT_LT(u_with, 1e-6 * u_without);  // the prestress's tolerance was 1e-9 cm
  nlohmann::json log;
  std::ifstream(*dir_ / "with/solver-log.json") >> log;
  EXPECT_TRUE(log["physics"]["prestress"].get<bool>());
}

// The paper's GOH case 3 (Sec. 3.2.1) at 80 mmHg with fibres at +-47 deg: the
// stiffening exponential wall reaches the fixed point too.
TEST_F(solver_prestress, goh_wall_at_80_mmhg) {
  const TempDir& d = *dir_;
  write_tube_fibers(d / "fibers.h5", d / "tube.msh", 47 * M_PI / 180);
  write_file(d / "goh-case.yaml",
             prestress_case("{model: goh, mu: 21.4 kPa, k1: 1018.8 kPa, k2: 20, kappa: 0, theta: 47 deg, "
                            "bulk_modulus: 207.1 kPa}",
                            "{pressure: 80 mmHg, tolerance: 1e-7 cm}"));
  const RunResult r = prestress(d / "goh-case.yaml", d / "tube.msh", d / "goh-prestress.h5", "--fibers " + (d / "fibers.h5"));
  ASSERT_EQ(r.code, 0) << r.output;
  nlohmann::json log;
  std::ifstream(d / "goh-prestress-log.json") >> log;
  print_iterations(log["iterations"]);
  EXPECT_TRUE(log["converged"].get<bool>());
  expect_balance(d / "tube.msh", d / "goh-prestress.h5", 80 * 1333.22368, 1e-5);
}

// Under-relaxation (prestress.relaxation omega < 1): slower, the same
// balance; the limit differs from omega = 1 only by the path's
// nonlinearity (any self-equilibrated field could be added to a fixed
// point; the increments of a linear response span none).
TEST_F(solver_prestress, relaxation_keeps_the_balance) {
  ASSERT_EQ(result_->code, 0) << result_->output;
  const TempDir& d = *dir_;
  write_file(d / "relaxed.yaml",
             prestress_case(kWall, "{pressure: " + std::to_string(kP) + ", tolerance: 1e-9 cm, relaxation: 0.5}"));
  const RunResult r = prestress(d / "relaxed.yaml", d / "tube.msh", d / "relaxed.h5");
  ASSERT_EQ(r.code, 0) << r.output;
  nlohmann::json log, plain;
  std::ifstream(d / "relaxed-log.json") >> log;
  std::ifstream(d / "prestress-log.json") >> plain;
  print_iterations(log["iterations"]);
  EXPECT_GT(log["iterations"].size(), plain["iterations"].size());
  expect_balance(d / "tube.msh", d / "relaxed.h5", kP, 1e-6);
  const data::TetMesh mesh = io::read_msh(d / "tube.msh", {{"wall"}, {}});
  const auto a = io::read_prestress_file(d / "prestress.h5", mesh), b = io::read_prestress_file(d / "relaxed.h5", mesh);
  double diff = 0, scale = 0;
  for (size_t i = 0; i < a.size(); ++i) diff = std::max(diff, (a[i] - b[i]).norm()), scale = std::max(scale, a[i].norm());
  std::printf("  max |sigma0(omega 0.5) - sigma0(omega 1)| = %.2e of max |sigma0|\n", diff / scale);
  EXPECT_LT(diff, 1e-2 * scale);
}

// Issue 27 D1: a prestress killed (SIGKILL) between its iterations goes on
// with --resume from <stem>-checkpoint-<n>.h5 (prestress.checkpoint_interval,
// here after every iteration) and ends with the uninterrupted run's sigma0
// to 1e-12 relative and its iteration count (a kill between sigma0's file
// and the marks once gave one iteration fewer: the marks now name their
// file); a finished run leaves no checkpoint.
TEST_F(solver_prestress, a_killed_run_resumes_from_its_checkpoint) {
  ASSERT_EQ(result_->code, 0) << result_->output;
  const TempDir& d = *dir_;
  write_file(d / "resumable.yaml", prestress_case(kWall, "{pressure: " + std::to_string(kP) +
                                                             ", tolerance: 1e-9 cm, relaxation: 0.5, "
                                                             "checkpoint_interval: 1 ms}"));
  const RunResult whole = prestress(d / "resumable.yaml", d / "tube.msh", d / "whole.h5");
  ASSERT_EQ(whole.code, 0) << whole.output;
  auto checkpoints = [&](const std::string& stem) {
    int n = 0;
    for (const auto& e : fs::directory_iterator(d.str()))
      n += e.path().filename().string().rfind(stem + "-checkpoint", 0) == 0;
    return n;
  };
  EXPECT_EQ(checkpoints("whole"), 0);
  const std::string command = bin("tunica-prestress") + " --case " + (d / "resumable.yaml") + " --mesh " +
                              (d / "tube.msh") + " --out " + (d / "killed.h5") + " --resume";
  ASSERT_EQ(std::system(("setsid sh -c '" + command + " > " + (d / "killed.log") + " 2>&1' & echo $! > " +
                         (d / "killed.pid")).c_str()),
            0);
  size_t done = 0;
  for (int i = 0; i < 2400 && done < 3; ++i) {  // at most 120 s
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    if (std::ifstream in(d / "killed-checkpoint.json"); in) {
      const auto marks = nlohmann::json::parse(in, nullptr, false);
      if (marks.is_object() && marks.contains("iterations")) done = marks["iterations"].size();
    }
  }
  ASSERT_GE(done, 3u) << file_text(d / "killed.log");
  ASSERT_EQ(std::system(("kill -9 -$(cat " + (d / "killed.pid") + ")").c_str()), 0);
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  ASSERT_FALSE(fs::exists(d / "killed.h5")) << "the run ended before the kill";
  const RunResult resumed = run(command);
  ASSERT_EQ(resumed.code, 0) << resumed.output;
  EXPECT_NE(resumed.output.find("resuming an interrupted prestress after its iteration"), std::string::npos)
      << resumed.output;
  const data::TetMesh mesh = io::read_msh(d / "tube.msh", {{"wall"}, {}});
  const auto a = io::read_prestress_file(d / "whole.h5", mesh), b = io::read_prestress_file(d / "killed.h5", mesh);
  ASSERT_EQ(a.size(), b.size());
  // Not bit for bit (measured 2.5e-14 relative, the same at every try): the
  // resumed process's linear solver starts afresh where the uninterrupted
  // one has served the iterations before; within the 1e-12.
  double diff = 0, scale = 0;
  for (size_t i = 0; i < a.size(); ++i)
    diff = std::max(diff, (a[i] - b[i]).cwiseAbs().maxCoeff()), scale = std::max(scale, a[i].cwiseAbs().maxCoeff());
  std::printf("  resumed after iteration %zu: max |sigma0 - sigma0(uninterrupted)| = %.2e of max |sigma0|\n", done,
              diff / scale);
  EXPECT_LE(diff, 1e-12 * scale) << "the resumed prestress differs from the uninterrupted one";
  nlohmann::json wlog, klog;
  std::ifstream(d / "whole-log.json") >> wlog;
  std::ifstream(d / "killed-log.json") >> klog;
  EXPECT_EQ(klog["iterations"].size(), wlog["iterations"].size());
  EXPECT_EQ(checkpoints("killed"), 0);
}

TEST_F(solver_prestress, two_ranks_give_the_same_prestress) {
  ASSERT_EQ(result_->code, 0) << result_->output;
  if (!have_mpirun()) GTEST_SKIP() << "mpirun not found";
  const RunResult r = prestress(*dir_ / "case.yaml", *dir_ / "tube.msh", *dir_ / "two.h5", "", 2);
  ASSERT_EQ(r.code, 0) << r.output;
  const data::TetMesh mesh = io::read_msh(*dir_ / "tube.msh", {{"wall"}, {}});
  const auto a = io::read_prestress_file(*dir_ / "prestress.h5", mesh), b = io::read_prestress_file(*dir_ / "two.h5", mesh);
  double diff = 0, scale = 0;
  for (size_t i = 0; i < a.size(); ++i) diff = std::max(diff, (a[i] - b[i]).norm()), scale = std::max(scale, a[i].norm());
  std::printf("  max |sigma0(2 ranks) - sigma0(1 rank)| = %.2e of max |sigma0|\n", diff / scale);
  EXPECT_LT(diff, 1e-6 * scale);
}

TEST_F(solver_prestress, bad_input_and_non_convergence_write_nothing) {
  const TempDir& d = *dir_;
  const std::string mesh = d / "tube.msh";
  struct Bad {
    const char* name;
    std::string yaml;
    const char* message;
  };
  const Bad bad[] = {
      {"no-section", prestress_case(kWall, "{}"), "pressure"},
      {"negative", prestress_case(kWall, "{pressure: -80 mmHg}"), "must be > 0"},
      {"unknown-key", prestress_case(kWall, "{pressure: 80 mmHg, tol: 1}"), "tol"},
      {"relaxation", prestress_case(kWall, "{pressure: 80 mmHg, relaxation: 1.5}"), "(0, 1]"},
      {"no-wall", "boundary_conditions: {}\nprestress: {pressure: 80 mmHg}\n", "material"},
  };
  for (const Bad& b : bad) {
    write_file(d / (std::string(b.name) + ".yaml"), b.yaml);
    const std::string out = d / (std::string(b.name) + ".h5");
    const RunResult r = prestress(d / (std::string(b.name) + ".yaml"), mesh, out);
    EXPECT_EQ(r.code, 1) << b.name << "\n" << r.output;
    EXPECT_NE(r.output.find(b.message), std::string::npos) << b.name << "\n" << r.output;
    EXPECT_NE(r.output.find(b.name), std::string::npos) << "names the file: " << r.output;
    EXPECT_FALSE(std::filesystem::exists(out)) << b.name;
  }
  // A GOH wall without fibres.
  write_file(d / "goh.yaml", prestress_case("{model: goh, mu: 21.4 kPa, k1: 1018.8 kPa, k2: 20, kappa: 0, theta: 47 deg, bulk_modulus: 207.1 kPa}",
                                            "{pressure: 80 mmHg}"));
  RunResult r = prestress(d / "goh.yaml", mesh, d / "goh.h5");
  EXPECT_EQ(r.code, 1) << r.output;
  EXPECT_NE(r.output.find("--fibers"), std::string::npos) << r.output;
  // A prestress.h5 of another mesh given to the solver.
  write_quarter_tube(d / "other.msh", kTube, 0.05);
  write_file(d / "load.yaml", inflation_case(kWall, kP, 1));
  r = solve(d / "load.yaml", d / "other.msh", d / "other", "--prestress " + (d / "prestress.h5"));
  EXPECT_EQ(r.code, 1) << r.output;
  EXPECT_NE(r.output.find("written for another mesh"), std::string::npos) << r.output;
  EXPECT_FALSE(std::filesystem::exists(d / "other/results.h5"));
  // One iteration cannot reach 1e-9 cm: exit 2, the history, no file.
  write_file(d / "short.yaml", prestress_case(kWall, "{pressure: 1e4, tolerance: 1e-9 cm, max_iterations: 1}"));
  r = prestress(d / "short.yaml", mesh, d / "short.h5");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("max_iterations"), std::string::npos) << r.output;
  EXPECT_FALSE(std::filesystem::exists(d / "short.h5"));
  EXPECT_FALSE(std::filesystem::exists(d / "short-log.json"));
}

}  // namespace
}  // namespace tunica::testing
