// Unit tests of common/fiber on hand-built inputs with exact answers: the
// basis completion, the radial weighting on a slab with a tilted exterior
// (planar surfaces: exact normals and distances), a structured thick tube,
// the scaling function, Algorithm 1 on two parallel lines (the paper's
// misidentification figure), Algorithm 2 on a T of lines, and the principal
// stress basis.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <algorithm>
#include <functional>
#include <map>
#include <random>

#include "fiber/association.hpp"
#include "fiber/local_basis.hpp"
#include "fiber/stress_basis.hpp"

namespace tunica::fiber {
namespace {

constexpr double kPi = 3.14159265358979323846;
using Vec = Eigen::Vector3d;

double angle_deg(const Vec& a, const Vec& b) { return std::atan2(a.cross(b).norm(), a.dot(b)) * 180 / kPi; }

// A structured wall: the unit cube [0,1]^3 in (u, v, w) cut into n^3 hexes of
// 6 Kuhn tetrahedra each, mapped by `map`; faces w = 0 -> interface, w = 1 ->
// exterior. `periodic_u` glues u = 1 to u = 0 (a closed tube).
data::TetMesh structured_wall(int nu, int nv, int nw, bool periodic_u, const std::function<Vec(double, double, double)>& map) {
  data::TetMesh m;
  m.file = "structured";
  const int mu = periodic_u ? nu : nu + 1;
  auto id = [&](int i, int j, int k) { return ((k * (nv + 1)) + j) * mu + (i % mu); };
  for (int k = 0; k <= nw; ++k)
    for (int j = 0; j <= nv; ++j)
      for (int i = 0; i < mu; ++i) m.nodes.push_back(map(double(i) / nu, double(j) / nv, double(k) / nw));
  const int perms[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
  std::map<std::array<int, 3>, std::pair<int, std::array<int, 3>>> faces;  // sorted -> count, oriented
  for (int k = 0; k < nw; ++k)
    for (int j = 0; j < nv; ++j)
      for (int i = 0; i < nu; ++i)
        for (const auto& p : perms) {
          int o[3] = {0, 0, 0};
          std::array<int, 4> t;
          t[0] = id(i, j, k);
          for (int s = 0; s < 3; ++s) {
            ++o[p[s]];
            t[size_t(s + 1)] = id(i + o[0], j + o[1], k + o[2]);
          }
          const Vec a = m.nodes[size_t(t[0])];
          if ((m.nodes[size_t(t[1])] - a).cross(m.nodes[size_t(t[2])] - a).dot(m.nodes[size_t(t[3])] - a) < 0)
            std::swap(t[2], t[3]);
          m.tets.push_back(t);
          m.tet_region.push_back(0);
          for (int f = 0; f < 4; ++f) {
            std::array<int, 3> tri = {t[size_t((f + 1) % 4)], t[size_t((f + 2) % 4)], t[size_t((f + 3) % 4)]};
            auto key = tri;
            std::sort(key.begin(), key.end());
            auto& e = faces[key];
            ++e.first, e.second = tri;
          }
        }
  for (const auto& [key, e] : faces) {
    if (e.first != 1) continue;
    auto level = [&](int n) { return n / ((nv + 1) * mu); };
    const int k0 = level(key[0]), k1 = level(key[1]), k2 = level(key[2]);
    if (k0 == 0 && k1 == 0 && k2 == 0) m.faces["interface"].push_back(e.second);
    if (k0 == nw && k1 == nw && k2 == nw) m.faces["exterior"].push_back(e.second);
  }
  m.region_names = {"wall"};
  m.region_tags = {2};
  m.n_original_nodes = m.nodes.size();
  for (size_t i = 0; i < m.nodes.size(); ++i) m.original_node.push_back(int(i)), m.node_tags.push_back(i + 1);
  return m;
}

TEST(FiberUnit, CompleteBasisIsOrthonormalRightHandedAndFollowsThePseudoAxis) {
  std::mt19937 rng(7);
  std::normal_distribution<double> g;
  for (int n = 0; n < 1000; ++n) {
    const Vec r = Vec(g(rng), g(rng), g(rng)).normalized(), a = Vec(g(rng), g(rng), g(rng));
    LocalBasis b;
    ASSERT_TRUE(complete_basis(r, a, b));
    EXPECT_NEAR(b.e_c.norm(), 1, 1e-14);
    EXPECT_NEAR(b.e_a.norm(), 1, 1e-14);
    EXPECT_NEAR(b.e_r.dot(b.e_c), 0, 1e-14);
    EXPECT_NEAR(b.e_r.dot(b.e_a), 0, 1e-14);
    EXPECT_NEAR(b.e_c.dot(b.e_a), 0, 1e-14);
    EXPECT_GT(b.e_r.cross(b.e_c).dot(b.e_a), 0.999999);
    // e_a is the part of e_a' normal to e_r: the same direction.
    const Vec proj = (a - a.dot(r) * r).normalized();
    EXPECT_NEAR(b.e_a.dot(proj), 1, 1e-12);
  }
  LocalBasis b;
  EXPECT_FALSE(complete_basis(Vec::UnitZ(), Vec(0, 0, -2), b));
}

// Interface z = 0, exterior the tilted plane z = 1 + x tan(alpha): planar, so
// the normals and closest points are exact and e_r must equal the paper's
// weighted sum to round-off, in both closest-point modes at the nodes.
TEST(FiberUnit, RadialFieldIsThePapersDistanceWeightedSum) {
  const double alpha = 20 * kPi / 180, ta = std::tan(alpha);
  const auto mesh = structured_wall(6, 6, 4, false, [&](double u, double v, double w) {
    const double x = -1 + 2 * u;
    return Vec(x, -1 + 2 * v, w * (1 + x * ta));
  });
  const RadialField field(mesh);
  const Vec n_in = Vec::UnitZ(), n_ex = Vec(-std::sin(alpha), 0, std::cos(alpha));
  double worst = 0;
  for (double x : {-0.3, 0.0, 0.25})
    for (double s : {0.1, 0.5, 0.8}) {
      const Vec p(x, 0.1, s * (1 + x * ta));
      const double d_in = p.z(), d_ex = std::abs((p - Vec(0, 0, 1)).dot(n_ex));
      const Vec expected = ((d_in * n_ex + d_ex * n_in) / (d_in + d_ex)).normalized();
      worst = std::max(worst, (field.at(p) - expected).norm());
    }
  EXPECT_LE(worst, 1e-12);
  // At a surface node the node's own normal.
  EXPECT_LE((field.at(Vec(0, 0, 0)) - n_in).norm(), 1e-12);
  EXPECT_LE((field.at(Vec(0, 0, 1)) - n_ex).norm(), 1e-12);
}

// A structured thick tube (r 0.3-0.33, 24 nodes around): e_r radial to well
// under a degree with the closest points; the paper's closest nodes are off
// by up to half the angular spacing (7.5 degrees).
TEST(FiberUnit, RadialFieldOnAStructuredTube) {
  const int n_theta = 24;
  const auto mesh = structured_wall(n_theta, 10, 2, true, [](double u, double v, double w) {
    const double t = 2 * kPi * u, r = 0.3 + 0.03 * w;
    return Vec(r * std::cos(t), r * std::sin(t), 1.0 * v);
  });
  for (auto mode : {ClosestOnSurface::kPoint, ClosestOnSurface::kNode}) {
    const RadialField field(mesh, {mode});
    double worst = 0;
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> t(0, 2 * kPi), s(0.3, 0.33), z(0.1, 0.9);
    for (int n = 0; n < 2000; ++n) {
      const double th = t(rng), r = s(rng);
      const Vec p(r * std::cos(th), r * std::sin(th), z(rng));
      worst = std::max(worst, angle_deg(field.at(p), Vec(p.x(), p.y(), 0).normalized()));
    }
    std::printf("structured tube, %d nodes around: max e_r error %.3f deg (%s)\n", n_theta, worst,
                mode == ClosestOnSurface::kPoint ? "closest points" : "closest nodes");
    if (mode == ClosestOnSurface::kPoint) EXPECT_LE(worst, 0.5);
    else EXPECT_GT(worst, 3.0);  // why the default refines the paper's nodes
  }
}

TEST(FiberUnit, ScalingFunctionIsSmoothIncreasingFromEpsilonToOne) {
  for (auto form : {ScalingFunction::Form::kPower, ScalingFunction::Form::kSmoothstep}) {
    ScalingFunction phi;
    phi.form = form;
    phi.epsilon = 1e-3;
    EXPECT_DOUBLE_EQ(phi(0), 1e-3);
    EXPECT_DOUBLE_EQ(phi(1), 1.0);
    double last = phi(0);
    for (int i = 1; i <= 100; ++i) {
      const double v = phi(i / 100.0);
      EXPECT_GT(v, last);
      last = v;
    }
  }
  ScalingFunction p;  // default: power 2
  EXPECT_NEAR(p(0.5), 1e-3 + (1 - 1e-3) * 0.25, 1e-15);
}

centerline::Centerline polyline(const std::string& name, const std::vector<Vec>& corners, double step,
                                const std::function<double(const Vec&)>& radius) {
  centerline::Centerline c;
  c.outlet = name;
  for (size_t s = 0; s + 1 < corners.size(); ++s) {
    const int n = int(std::ceil((corners[s + 1] - corners[s]).norm() / step));
    for (int i = 0; i < n; ++i) c.points.push_back(corners[s] + (corners[s + 1] - corners[s]) * (double(i) / n));
  }
  c.points.push_back(corners.back());
  for (const auto& p : c.points) c.radii.push_back(radius(p));
  return c;
}

// The paper's Fig. (misidentification): two parallel lines whose exterior
// walls are 0.075 apart; a point on the large branch's exterior facing the
// small one is nearer the small line (0.255 < 0.36) but relatively nearer its
// own (1.0 < 1.42).
TEST(FiberUnit, RelativeDistanceFixesTheAbsoluteMisidentification) {
  const auto large = polyline("outlet_large", {{0, 0, 0}, {0, 0, 4}}, 0.03, [](const Vec&) { return 0.36; });
  const auto small = polyline("outlet_small", {{0.615, 0, 0}, {0.615, 0, 4}}, 0.03, [](const Vec&) { return 0.18; });
  const CenterlineNetwork net({large, small});
  const Vec x(0.36, 0, 2.0);
  const auto abs = net.associate(x, Metric::kAbsolute), rel = net.associate(x, Metric::kRelative);
  EXPECT_EQ(abs.line, 1);
  EXPECT_NEAR(abs.distance, 0.255, 1e-12);
  EXPECT_EQ(rel.line, 0);
  EXPECT_NEAR(rel.ratio, 1.0, 1e-12);
  EXPECT_EQ(net.associate(x, Metric::kRelative, 0).line, 1);  // exclusion gives the other
  EXPECT_NEAR(net.tangent(0, rel.point).dot(Vec::UnitZ()), 1, 1e-12);  // flow direction
}

// A T of inlet-to-outlet lines: main along x (radius 0.33), side sharing the
// trunk up to x = 2 (0.01 above it, as the smoothing of two backtracked paths
// leaves them) and turning up +y, its radius falling from 0.33 to 0.22 over
// y in [0, 0.5]. Main is the parent; Algorithm 2 scales the side's points
// with t = d/r_main < 1 by phi(t), nothing else.
TEST(FiberUnit, Algorithm2ScalesTheChildInsideTheParentCanal) {
  auto side_r = [](const Vec& p) { return 0.33 - 0.11 * std::clamp(p.y() - 0.01, 0.0, 0.5) / 0.5; };
  const auto main = polyline("outlet_main", {{0, 0, 0}, {4, 0, 0}}, 0.025, [](const Vec&) { return 0.33; });
  const auto side = polyline("outlet_side", {{0, 0.01, 0}, {2, 0.01, 0}, {2, 2, 0}}, 0.025, side_r);
  const auto bif = find_bifurcations({main, side});
  ASSERT_EQ(bif.size(), 1u);
  EXPECT_EQ(bif[0].parent, 0);
  EXPECT_EQ(bif[0].child, 1);
  EXPECT_NEAR(bif[0].parent_radius, 0.33, 1e-12);  // main's radius where it leaves the side's canal
  EXPECT_LT(bif[0].child_radius, 0.27);            // the side's, past the main's canal (y > 0.33)
  ScalingFunction phi;
  const auto r = scaled_radii({main, side}, bif, phi);
  for (size_t j = 0; j < main.points.size(); ++j) EXPECT_EQ(r[0][j], main.radii[j]);
  for (size_t j = 0; j < side.points.size(); ++j) {
    const Vec& p = side.points[j];
    double d = INFINITY;  // to the nearest main point, by a scan
    for (const auto& q : main.points) d = std::min(d, (p - q).norm());
    const double t = d / 0.33;
    const double expected = t < 1 ? side.radii[j] * (1e-3 + (1 - 1e-3) * t * t) : side.radii[j];
    EXPECT_NEAR(r[1][j], expected, 1e-14) << "side point " << j << " at y = " << p.y();
  }
  // A parent-wall point on the trunk's upper side: relative distance alone
  // takes the side line (0.29/0.33 < 0.30/0.33), Algorithm 2 the main line.
  const Vec top(1.0, 0.3, 0);
  const auto alone = CenterlineNetwork({main, side}).associate(top, Metric::kRelative);
  const auto with2 = CenterlineNetwork({main, side}, r).associate(top, Metric::kRelative);
  EXPECT_EQ(alone.line, 1) << "ratio " << alone.ratio;
  EXPECT_NEAR(alone.ratio, 0.29 / 0.33, 1e-12);
  EXPECT_EQ(with2.line, 0) << "ratio " << with2.ratio;
  EXPECT_NEAR(with2.ratio, 0.30 / 0.33, 1e-12);
  // Up the side branch, past the main's canal, the side keeps its points.
  EXPECT_EQ(CenterlineNetwork({main, side}, r).associate(Vec(2.2, 1.0, 0), Metric::kRelative).line, 1);
}

// The pruned search (chunk bounds, lines in bound order) against a scan of
// every point of every line, on a T with Algorithm 2's radii and a third,
// parallel line: the same line, point and ratio, ties to the lower index.
TEST(FiberUnit, AssociationEqualsTheScanOfAllPoints) {
  auto side_r = [](const Vec& p) { return 0.33 - 0.11 * std::clamp(p.y() - 0.01, 0.0, 0.5) / 0.5; };
  const auto main = polyline("outlet_main", {{0, 0, 0}, {4, 0, 0}}, 0.025, [](const Vec&) { return 0.33; });
  const auto side = polyline("outlet_side", {{0, 0.01, 0}, {2, 0.01, 0}, {2, 2, 0}}, 0.025, side_r);
  const auto other = polyline("outlet_other", {{0, 0, 0.8}, {4, 0, 0.8}}, 0.05, [](const Vec&) { return 0.2; });
  const std::vector<centerline::Centerline> lines = {main, side, other};
  const auto radii = scaled_radii(lines, find_bifurcations(lines), ScalingFunction{});
  for (const auto& r : {std::vector<std::vector<double>>{}, radii}) {
    const CenterlineNetwork net(lines, r);
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> u(-0.5, 4.5), v(-0.6, 2.2), w(-0.5, 1.2);
    for (int n = 0; n < 5000; ++n) {
      const Vec x(u(rng), v(rng), w(rng));
      for (auto metric : {Metric::kRelative, Metric::kAbsolute}) {
        int best_line = -1, best_point = -1;
        double best_key = INFINITY, min_ratio = INFINITY;
        for (size_t k = 0; k < lines.size(); ++k) {
          int i_k = 0;
          for (size_t i = 1; i < lines[k].points.size(); ++i)
            if ((x - lines[k].points[i]).norm() < (x - lines[k].points[size_t(i_k)]).norm()) i_k = int(i);
          const double d = (x - lines[k].points[size_t(i_k)]).norm(), ratio = d / net.radius(int(k), i_k);
          min_ratio = std::min(min_ratio, ratio);
          const double key = metric == Metric::kRelative ? ratio : d;
          if (key < best_key) best_key = key, best_line = int(k), best_point = i_k;
        }
        const auto a = net.associate(x, metric);
        ASSERT_EQ(a.line, best_line) << "x = " << x.transpose();
        ASSERT_EQ(a.point, best_point) << "x = " << x.transpose();
        ASSERT_NEAR(a.min_ratio, min_ratio, 1e-12 * min_ratio);
      }
    }
  }
}

TEST(FiberUnit, PrincipalBasisOrdersMaxMidMinAsCircumferentialAxialRadial) {
  const Eigen::Matrix3d Q = Eigen::AngleAxisd(0.7, Vec(1, 2, 3).normalized()).toRotationMatrix();
  const Eigen::Matrix3d sigma = Q * Vec(-1.0, 0.2, 5.0).asDiagonal() * Q.transpose();  // e_r, e_a, e_c columns
  LocalBasis ref;
  ref.e_r = Q.col(0), ref.e_a = -Q.col(1), ref.e_c = Q.col(2);  // e_a reversed: the sign follows the reference
  const LocalBasis b = principal_basis(sigma, ref);
  EXPECT_NEAR(b.e_r.dot(Q.col(0)), 1, 1e-12);
  EXPECT_NEAR(b.e_a.dot(-Q.col(1)), 1, 1e-12);
  EXPECT_NEAR(std::abs(b.e_c.dot(Q.col(2))), 1, 1e-12);
  EXPECT_NEAR(b.e_r.cross(b.e_c).dot(b.e_a), 1, 1e-12);
}

}  // namespace
}  // namespace tunica::fiber
