// Helpers of bench/fiber-evaluation.sh and the speed line of
// docs/benchmarks.md (reports, not tests: disabled, run explicitly):
//   fiber_bench.DISABLED_throughput   quadrature points per second of the
//       morphology method on 1 and 2 threads, for the run folders listed in
//       TUNICA_BENCH_RUNS ("case=folder ..." with mesh.msh, centerlines.vtp)
//   fiber_bench.DISABLED_evaluation   per quadrature point of a run folder's
//       fibres (TUNICA_BENCH_RUN, TUNICA_BENCH_CASE, TUNICA_BENCH_CASE_FILE
//       (default cases/<case>/case.yaml), TUNICA_BENCH_FIBERS =
//       "method=fibers.h5 ..."): the angle of e_a to the analytic axis, the
//       junction-region flag, the wrong-branch flag, the neighbour smoothness;
//       writes CSV files into TUNICA_BENCH_DIR.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <set>
#include <sstream>

#include "fem/quadrature.hpp"
#include "fiber/generator.hpp"
#include "fiber_testing.hpp"
#include "io/fiber_file.hpp"
#include "io/xdmf.hpp"

namespace tunica::testing {
namespace {

std::string env(const char* name, const std::string& fallback = "") {
  const char* v = std::getenv(name);
  return v ? v : fallback;
}

std::vector<std::pair<std::string, std::string>> pairs(const std::string& text) {
  std::vector<std::pair<std::string, std::string>> out;
  std::istringstream in(text);
  for (std::string item; in >> item;) {
    const auto eq = item.find('=');
    if (eq != std::string::npos) out.push_back({item.substr(0, eq), item.substr(eq + 1)});
  }
  return out;
}

TEST(fiber_bench, DISABLED_throughput) {
  for (const auto& [name, dir] : pairs(env("TUNICA_BENCH_RUNS"))) {
    const auto mesh = io::read_msh(dir + "/mesh.msh", {{"wall"}, {"interface", "exterior"}});
    const auto lines = centerline::centerlines_from_polydata(io::read_vtp(dir + "/centerlines.vtp"));
    for (int threads : {1, 2}) {
      fiber::FiberSettings s;
      s.threads = threads;
      double best = 1e300, cpu = 1e300;
      long n = 0;
      for (int rep = 0; rep < 3; ++rep) {  // best of 3: the machine is shared
        const auto f = fiber::generate_fibers(mesh, lines, s, dir + "/centerlines.vtp");
        best = std::min(best, f.seconds), cpu = std::min(cpu, f.cpu_seconds), n = f.n_points();
      }
      // Points per CPU second: what one core does when it is not shared.
      std::printf("throughput,%s,%zu,%zu,%d,%ld,%.4f,%.4g,%.4g\n", name.c_str(), mesh.tets.size(), lines.size(), threads,
                  n, best, double(n) / best, double(n) / cpu);
    }
  }
}

double angle_deg(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::atan2(a.cross(b).norm(), std::abs(a.dot(b))) * 180 / 3.14159265358979323846;  // sign-free
}

TEST(fiber_bench, DISABLED_evaluation) {
  const std::string run_dir = env("TUNICA_BENCH_RUN"), kind = env("TUNICA_BENCH_CASE"), out = env("TUNICA_BENCH_DIR", ".");
  ASSERT_FALSE(run_dir.empty() || kind.empty());
  FiberCase c;
  c.kind = kind;
  c.case_file = env("TUNICA_BENCH_CASE_FILE", "cases/" + kind + "/case.yaml");
  c.mesh_file = run_dir + "/mesh.msh";
  c.centerlines_file = run_dir + "/centerlines.vtp";
  c.mesh = io::read_msh(c.mesh_file, {{"wall"}, {"interface", "exterior"}});
  c.lines = centerline::centerlines_from_polydata(io::read_vtp(c.centerlines_file));
  const TrueGeometry g(c);
  // Face neighbours of the wall tetrahedra, for the smoothness.
  std::map<std::array<int, 3>, std::vector<int>> faces;
  for (size_t e = 0; e < c.mesh.tets.size(); ++e)
    for (int k = 0; k < 4; ++k) {
      const auto& t = c.mesh.tets[e];
      std::array<int, 3> f = {t[size_t((k + 1) % 4)], t[size_t((k + 2) % 4)], t[size_t((k + 3) % 4)]};
      std::sort(f.begin(), f.end());
      faces[f].push_back(int(e));
    }
  for (const auto& [method, file] : pairs(env("TUNICA_BENCH_FIBERS"))) {
    const auto e_a = io::read_h5_dataset(file, "/e_a"), pts = io::read_h5_dataset(file, "/quadrature_points");
    const size_t n = pts.size() / 3, nq = fem::kWallQuadraturePoints;
    auto vec = [](const std::vector<double>& v, size_t i) { return Eigen::Vector3d(v[3 * i], v[3 * i + 1], v[3 * i + 2]); };
    // The association is recomputed with the same method (the file holds no line ids).
    fiber::FiberSettings s;
    const bool stress = method == "stress";
    s.method = stress ? fiber::Method::kMorphology : fiber::method_from_name(method);
    const fiber::MorphologyBasis basis(c.mesh, c.lines, s.method, s.phi);
    std::ofstream csv(out + "/" + kind + "-" + method + ".csv");
    csv << "x,y,z,branch,junction,axis_angle_deg,wrong_branch,smoothness_deg\n";
    for (size_t i = 0; i < n; ++i) {
      const Eigen::Vector3d x = vec(pts, i), a = vec(e_a, i);
      const int strict = g.wall_branch(x), b = strict >= 0 ? strict : g.nearest_branch(x), j = g.junction(x);
      double axis = NAN;
      int wrong = -1;
      if (b >= 0) {
        axis = angle_deg(a, g.axis_tangent(size_t(b), x));
        if (!stress) {
          const auto as = basis.at(x).association;
          wrong = g.point_branch(c.lines[size_t(as.line)].points[size_t(as.point)]) != b;
        }
      }
      // Smoothness: mean angle to e_a at the other points of the tetrahedron
      // and at the centroids of its face neighbours.
      const size_t tet = i / nq;
      double sum = 0;
      int count = 0;
      for (size_t q = 0; q < nq; ++q)
        if (tet * nq + q != i) sum += angle_deg(a, vec(e_a, tet * nq + q)), ++count;
      const auto& t = c.mesh.tets[tet];
      for (int k = 0; k < 4; ++k) {
        std::array<int, 3> f = {t[size_t((k + 1) % 4)], t[size_t((k + 2) % 4)], t[size_t((k + 3) % 4)]};
        std::sort(f.begin(), f.end());
        for (int o : faces[f])
          if (size_t(o) != tet) sum += angle_deg(a, vec(e_a, size_t(o) * nq)), ++count;
      }
      char buf[256];
      std::snprintf(buf, sizeof buf, "%.6g,%.6g,%.6g,%d,%d,%.6g,%d,%.6g\n", x.x(), x.y(), x.z(), b, j, axis, wrong,
                    sum / std::max(count, 1));
      csv << buf;
    }
    std::printf("evaluation,%s,%s,%zu points -> %s/%s-%s.csv\n", kind.c_str(), method.c_str(), n, out.c_str(),
                kind.c_str(), method.c_str());
  }
  // The junction balls, for the report.
  std::ofstream j(out + "/" + kind + "-junctions.csv");
  j << "branch,cx,cy,cz,radius\n";
  for (size_t b = 1; b < g.n_branches(); ++b) {
    const auto& [centre, radius] = g.junction_ball_of(b);
    j << g.name(b) << "," << centre.x() << "," << centre.y() << "," << centre.z() << "," << radius << "\n";
  }
}

}  // namespace
}  // namespace tunica::testing

namespace tunica::testing {
namespace {

// Where the time of one quadrature point goes: the kd-tree query alone, the
// radial field, the association (on a run folder, TUNICA_BENCH_RUN).
TEST(fiber_bench, DISABLED_components) {
  const std::string dir = env("TUNICA_BENCH_RUN");
  ASSERT_FALSE(dir.empty());
  const auto mesh = io::read_msh(dir + "/mesh.msh", {{"wall"}, {"interface", "exterior"}});
  const auto lines = centerline::centerlines_from_polydata(io::read_vtp(dir + "/centerlines.vtp"));
  std::vector<Eigen::Vector3d> x;
  for (const auto& t : mesh.tets) {
    fem::TetNodes X;
    for (int a = 0; a < 4; ++a) X.col(a) = mesh.nodes[size_t(t[size_t(a)])];
    const auto q = fem::tet_quadrature_points(X, fem::wall_quadrature());
    x.insert(x.end(), q.begin(), q.begin() + fem::kWallQuadraturePoints);
  }
  auto time = [&](const char* what, const auto& f) {
    const auto t0 = std::chrono::steady_clock::now();
    double sink = 0;
    for (const auto& p : x) sink += f(p);
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::printf("component,%s,%.3g us/point (%g)\n", what, 1e6 * s / double(x.size()), sink);
  };
  const geometry::PointLocator nodes(mesh.nodes);
  time("PointLocator over the wall nodes", [&](const Eigen::Vector3d& p) { return double(nodes.nearest(p)); });
  const fiber::RadialField radial(mesh);
  time("radial field", [&](const Eigen::Vector3d& p) { return radial.at(p).x(); });
  const fiber::CenterlineNetwork net(lines);
  time("association", [&](const Eigen::Vector3d& p) { return net.associate(p, fiber::Metric::kRelative).ratio; });
  const fiber::MorphologyBasis basis(mesh, lines, fiber::Method::kMorphology, {});
  time("whole basis", [&](const Eigen::Vector3d& p) { return basis.at(p).basis.e_a.x(); });
}

}  // namespace
}  // namespace tunica::testing
