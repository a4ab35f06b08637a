// B-spline fit, section preparation and its input checks (paper Sec. 2.1.1 step 1).
#include <Eigen/Dense>
#include <gmsh.h>
#include <gtest/gtest.h>
#include <vtkKochanekSpline.h>
#include <vtkNew.h>

#include <cmath>

#include "core/error.hpp"
#include "geometry/bspline.hpp"
#include "geometry/loft.hpp"
#include "geometry/section.hpp"

using namespace tunica;
using namespace tunica::geometry;
using Eigen::Vector3d;

namespace {

// An ellipse-like wobbly closed curve in the plane z = z0.
std::vector<Vector3d> wobbly(int n, double z0, double phase = 0) {
  std::vector<Vector3d> p;
  for (int i = 0; i < n; ++i) {
    const double t = 2 * M_PI * i / n + phase;
    const double r = 1.0 + 0.2 * std::cos(3 * t);
    p.emplace_back(r * std::cos(t), 0.7 * r * std::sin(t), z0);
  }
  return p;
}

data::Branch tube_branch(int n_contours, double spacing, int n_points = 60) {
  data::Branch b;
  b.name = "tube";
  b.ctgr_file = "tube.ctgr";
  for (int k = 0; k < n_contours; ++k) {
    data::Contour c;
    c.id = k;
    c.path_point.pos = Vector3d(0, 0, k * spacing);
    c.path_point.tangent = Vector3d(0, 0, 1);
    c.contour_points = wobbly(n_points, k * spacing);
    b.contours.contours.push_back(c);
  }
  return b;
}

}  // namespace

TEST(BSpline, InterpolatesItsPoints) {
  const auto q = wobbly(40, 0.0);
  const auto c = interpolate_periodic(q);
  for (size_t i = 0; i < q.size(); ++i)
    EXPECT_LT((c.evaluate(double(i) / q.size()) - q[i]).norm(), 1e-12);
}

TEST(BSpline, ConvergesToTheSmoothCurveAtFourthOrder) {
  // Interpolation error of a cubic spline at mid-spans: O(h^4).
  std::vector<double> errors;
  for (int n : {16, 32, 64}) {
    const auto c = interpolate_periodic(wobbly(n, 0.0));
    double e = 0;
    for (int i = 0; i < n; ++i) {
      const double t = (i + 0.5) / n;
      const auto exact = wobbly(1, 0.0, 2 * M_PI * t)[0];
      e = std::max(e, (c.evaluate(t) - exact).norm());
    }
    errors.push_back(e);
  }
  EXPECT_GT(std::log2(errors[0] / errors[1]), 3.5);
  EXPECT_GT(std::log2(errors[1] / errors[2]), 3.5);
}

TEST(BSpline, GmshPeriodicBSplineIsTheSameCurve) {
  // Our poles handed to gmsh's OpenCASCADE addBSpline (first == last tag) must
  // give the very curve we evaluate: check our mid-span points lie on it.
  const auto c = interpolate_periodic(wobbly(24, 0.3));
  gmsh::initialize(0, nullptr, false);
  gmsh::option::setNumber("General.Terminal", 0);
  std::vector<int> tags;
  for (const auto& p : c.poles) tags.push_back(gmsh::model::occ::addPoint(p.x(), p.y(), p.z()));
  tags.push_back(tags.front());
  const int curve = add_periodic_bspline(tags, 3);
  gmsh::model::occ::synchronize();
  std::vector<double> lo, hi;
  gmsh::model::getParametrizationBounds(1, curve, lo, hi);
  auto on_gmsh = [&](double t) {
    std::vector<double> v;
    gmsh::model::getValue(1, curve, {lo[0] + t * (hi[0] - lo[0])}, v);
    return Vector3d(v[0], v[1], v[2]);
  };
  // OpenCASCADE may start the period at another span: find the shift at t = 0,
  // then the two curves must agree everywhere, mid-spans included.
  int shift = 0;
  for (int k = 1; k < 24; ++k)
    if ((on_gmsh(0) - c.evaluate(k / 24.0)).norm() < (on_gmsh(0) - c.evaluate(shift / 24.0)).norm()) shift = k;
  double worst = 0;
  for (int i = 0; i < 96; ++i)
    worst = std::max(worst, (on_gmsh(i / 96.0) - c.evaluate(i / 96.0 + shift / 24.0)).norm());
  gmsh::finalize();
  EXPECT_LT(worst, 1e-10);
}

TEST(Sections, OrientedResampledAligned) {
  auto b = tube_branch(4, 0.5);
  // Reverse one contour and rotate another's start: preparation must undo both.
  auto& pts1 = b.contours.contours[1].contour_points;
  std::reverse(pts1.begin(), pts1.end());
  auto& pts2 = b.contours.contours[2].contour_points;
  std::rotate(pts2.begin(), pts2.begin() + 17, pts2.end());
  const auto s = prepare_sections(b, 40);
  ASSERT_EQ(s.size(), 4u);
  for (const auto& sec : s) {
    ASSERT_EQ(sec.points.size(), 40u);
    EXPECT_GT(sec.normal.z(), 0.999);  // along the flow
    // Counter-clockwise about +z.
    const auto a = (sec.points[0] - sec.centroid).cross(sec.points[1] - sec.centroid);
    EXPECT_GT(a.z(), 0);
    // Same start as the first section (identical shapes stacked along z).
    EXPECT_LT((sec.points[0] - sec.centroid - (s[0].points[0] - s[0].centroid)).norm(), 0.02);
  }
}

namespace {
void expect_input_error(const data::Branch& b, const std::string& fragment) {
  try {
    prepare_sections(b, 40);
    FAIL() << "no error for: " << fragment;
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("tube.ctgr"), std::string::npos) << e.what();
  }
}
}  // namespace

TEST(Sections, RefusesNonCoplanarPoints) {
  auto b = tube_branch(3, 0.5);
  b.contours.contours[1].contour_points[5].z() += 0.2;
  expect_input_error(b, "contour 1");
}

TEST(Sections, RefusesAPlaneThatMissesItsPathPoint) {
  auto b = tube_branch(3, 0.5);
  b.contours.contours[2].path_point.pos.z() += 0.3;
  expect_input_error(b, "misses its path point");
}

TEST(Sections, RefusesCrossingContours) {
  auto b = tube_branch(3, 0.5);
  // Tilt contour 1 by 60 degrees about x through its centre: it cuts contour 0's disc.
  for (auto* p : {&b.contours.contours[1].path_point.tangent}) *p = Vector3d(0, -std::sin(1.0), std::cos(1.0));
  for (auto& p : b.contours.contours[1].contour_points) {
    const double y = p.y(), z = p.z() - 0.5;
    p.y() = y * std::cos(1.0) - z * std::sin(1.0);
    p.z() = 0.5 + y * std::sin(1.0) + z * std::cos(1.0);
  }
  expect_input_error(b, "crosses contour 0");
}

TEST(Sections, RefusesAPathWithFewerThanTwoContours) {
  auto b = tube_branch(1, 0.5);
  expect_input_error(b, "at least 2");
}

TEST(Sections, RefusesAContourWithFewerThanThreePoints) {
  auto b = tube_branch(3, 0.5);
  b.contours.contours[1].contour_points.resize(2);
  expect_input_error(b, "contour 1");
}

TEST(BSpline, KnotInsertionKeepsTheCurve) {
  std::vector<Vector3d> q;
  std::vector<double> u;
  for (int k = 0; k < 7; ++k) {
    q.emplace_back(k, std::sin(k), 0.3 * k * k);
    u.push_back(k / 6.0);
  }
  const auto c = interpolate_clamped(q, u, averaged_knots(u, 2), 2);
  const auto d = insert_knot(c, 0.37);
  EXPECT_EQ(d.poles.size(), c.poles.size() + 1);
  for (int i = 0; i <= 100; ++i)
    EXPECT_LT((c.evaluate(i / 100.0) - d.evaluate(i / 100.0)).norm(), 1e-12) << i;
}

TEST(BSpline, EndDerivativeInterpolation) {
  std::vector<Vector3d> q;
  std::vector<double> u;
  for (int k = 0; k < 6; ++k) {
    const double t = k / 5.0;
    q.emplace_back(std::cos(t), std::sin(2 * t), t);
    u.push_back(t * t * (3 - 2 * t));  // non-uniform parameters
  }
  const auto c = interpolate_with_end_derivatives(q, u, 2);
  EXPECT_EQ(c.poles.size(), q.size() + 2);
  for (size_t k = 0; k < q.size(); ++k) EXPECT_LT((c.evaluate(u[k]) - q[k]).norm(), 1e-12);
  // End derivatives: finite differences of the data (checked by differencing the curve).
  const double h = 1e-6;
  const Vector3d d0 = (c.evaluate(h) - c.evaluate(0)) / h;
  EXPECT_LT((d0 - (q[1] - q[0]) / (u[1] - u[0])).norm(), 1e-4);
  const Vector3d d1 = (c.evaluate(1) - c.evaluate(1 - h)) / h;
  EXPECT_LT((d1 - (q[5] - q[4]) / (u[5] - u[4])).norm(), 1e-4);
}

// SimVascular's spline loft fits, along the vessel, VTK's Kochanek spline with
// zero tension, bias and continuity on the contour index. Ours is the same
// cubic on every span that does not touch an end (VTK's ends have zero slope,
// ours the difference to the neighbour, so that the surface is regular there).
TEST(BSpline, CatmullRomIsVtksKochanekSplineAwayFromTheEnds) {
  std::vector<Vector3d> q;
  const int K = 8;
  for (int k = 0; k < K; ++k) q.emplace_back(k + 0.3 * std::sin(2.0 * k), std::cos(k), 0.1 * k * k);
  const auto c = interpolate_catmull_rom(q);
  EXPECT_EQ(c.poles.size(), size_t(2 * K));
  for (int k = 0; k < K; ++k) EXPECT_LT((c.evaluate(k / double(K - 1)) - q[size_t(k)]).norm(), 1e-12) << k;
  vtkNew<vtkKochanekSpline> vtk[3];
  for (int a = 0; a < 3; ++a) {
    vtk[a]->SetDefaultTension(0), vtk[a]->SetDefaultBias(0), vtk[a]->SetDefaultContinuity(0);
    for (int k = 0; k < K; ++k) vtk[a]->AddPoint(k, q[size_t(k)][a]);
  }
  double worst = 0;
  for (int i = 0; i <= 400; ++i) {
    const double t = 1.0 + (K - 3.0) * i / 400.0;  // spans 1 .. K-3
    const Vector3d ref(vtk[0]->Evaluate(t), vtk[1]->Evaluate(t), vtk[2]->Evaluate(t));
    worst = std::max(worst, (c.evaluate(t / (K - 1)) - ref).norm());
  }
  EXPECT_LT(worst, 1e-12);
  // C1 everywhere, and the end slopes are the end differences (per unit index).
  const double h = 1e-7;
  for (int k = 1; k + 1 < K; ++k) {
    const double t = k / double(K - 1);
    const Vector3d left = (c.evaluate(t) - c.evaluate(t - h)) / h, right = (c.evaluate(t + h) - c.evaluate(t)) / h;
    EXPECT_LT((left - right).norm(), 1e-4 * right.norm()) << k;
    EXPECT_LT((right / (K - 1) - 0.5 * (q[size_t(k + 1)] - q[size_t(k - 1)])).norm(), 1e-5) << k;
  }
  EXPECT_LT(((c.evaluate(h) - c.evaluate(0)) / h / (K - 1) - (q[1] - q[0])).norm(), 1e-5);
  EXPECT_LT(((c.evaluate(1) - c.evaluate(1 - h)) / h / (K - 1) - (q[K - 1] - q[K - 2])).norm(), 1e-5);
}
