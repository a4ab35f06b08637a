// Quadrature rules (common/fem/quadrature.hpp): every monomial x^a y^b z^c up
// to a rule's degree integrates exactly, on the reference tetrahedron (closed
// form a! b! c! / (a+b+c+3)!) and on a general mapped one (the monomial
// expanded exactly in reference coordinates); some monomial of degree + 1
// does not, so the stated degree is the true one. Same for the triangle.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <map>

#include "fem/quadrature.hpp"

using namespace tunica::fem;

namespace {

double factorial(int n) { return n <= 1 ? 1.0 : n * factorial(n - 1); }

// Polynomial in the reference coordinates: exponents -> coefficient.
using Exponents = std::array<int, 3>;
using Poly = std::map<Exponents, double>;

Poly multiply(const Poly& p, const Poly& q) {
  Poly r;
  for (const auto& [e, c] : p)
    for (const auto& [f, d] : q) r[{e[0] + f[0], e[1] + f[1], e[2] + f[2]}] += c * d;
  return r;
}

// int over the reference tet of sum c xi^a eta^b zeta^c.
double reference_integral(const Poly& p) {
  double s = 0;
  for (const auto& [e, c] : p)
    s += c * factorial(e[0]) * factorial(e[1]) * factorial(e[2]) / factorial(e[0] + e[1] + e[2] + 3);
  return s;
}

// Exact int over tet x of x^a y^b z^c: x_i = x0_i + sum_k J_ik xi_k, expanded.
double exact_integral(const TetNodes& x, const Exponents& power) {
  const Mat3 j = tet_jacobian(x);
  Poly p = {{{0, 0, 0}, 1.0}};
  for (int i = 0; i < 3; ++i) {
    const Poly coordinate = {{{0, 0, 0}, x(i, 0)}, {{1, 0, 0}, j(i, 0)}, {{0, 1, 0}, j(i, 1)}, {{0, 0, 1}, j(i, 2)}};
    for (int k = 0; k < power[size_t(i)]; ++k) p = multiply(p, coordinate);
  }
  return std::abs(j.determinant()) * reference_integral(p);
}

double rule_integral(const TetNodes& x, const TetQuadrature& q, const Exponents& power) {
  const auto points = tet_quadrature_points(x, q);
  const double det = std::abs(tet_jacobian(x).determinant());
  double s = 0;
  for (int i = 0; i < q.n_points; ++i) {
    const Vec3& p = points[size_t(i)];
    s += q.weight[size_t(i)] * std::pow(p.x(), power[0]) * std::pow(p.y(), power[1]) * std::pow(p.z(), power[2]);
  }
  return s * det;
}

TetNodes reference_tet() {
  TetNodes x;
  x << 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1;
  return x;
}

TetNodes mapped_tet() {
  TetNodes x;
  x.col(0) << 0.4, -0.3, 0.8;
  x.col(1) << 1.9, 0.2, 0.6;
  x.col(2) << 0.7, 1.3, 1.2;
  x.col(3) << 0.2, 0.1, 2.1;
  return x;
}

const std::array<TetRule, 4> kRules = {TetRule::kPoints1, TetRule::kPoints4, TetRule::kPoints5, TetRule::kPoints11};

// Largest relative error over all monomials of total degree `n`.
double worst_error(const TetNodes& x, const TetQuadrature& q, int n) {
  double worst = 0;
  for (int a = 0; a <= n; ++a)
    for (int b = 0; a + b <= n; ++b) {
      const Exponents e = {a, b, n - a - b};
      const double exact = exact_integral(x, e);
      worst = std::max(worst, std::abs(rule_integral(x, q, e) - exact) / std::abs(exact));
    }
  return worst;
}

}  // namespace

TEST(fem_quadrature, ClosedFormOnTheReferenceTet) {
  // Independent of the expansion: int x^2 y z = 2! 1! 1! / 7! on the reference tet.
  EXPECT_NEAR(exact_integral(reference_tet(), {2, 1, 1}), 2.0 / 5040.0, 1e-16);
  EXPECT_NEAR(exact_integral(reference_tet(), {0, 0, 0}), 1.0 / 6.0, 1e-16);
}

TEST(fem_quadrature, RulesAreExactUpToTheirDegreeOnReferenceAndMappedTets) {
  for (TetRule r : kRules) {
    const TetQuadrature& q = tet_quadrature(r);
    for (const TetNodes& x : {reference_tet(), mapped_tet()}) {
      for (int n = 0; n <= q.degree; ++n) EXPECT_LT(worst_error(x, q, n), 1e-13) << q.name << " degree " << n;
      EXPECT_GT(worst_error(x, q, q.degree + 1), 1e-6) << q.name << " is exact beyond degree " << q.degree;
    }
  }
}

TEST(fem_quadrature, PointsCountsWeightsAndShapes) {
  const std::array<int, 4> points = {1, 4, 5, 11};
  const std::array<int, 4> degrees = {1, 2, 3, 4};
  for (size_t i = 0; i < kRules.size(); ++i) {
    const TetQuadrature& q = tet_quadrature(kRules[i]);
    EXPECT_EQ(q.n_points, points[i]) << q.name;
    EXPECT_EQ(q.degree, degrees[i]) << q.name;
    double sum = 0;
    for (int k = 0; k < q.n_points; ++k) {
      sum += q.weight[size_t(k)];
      const TetShape& n = q.shape[size_t(k)];
      EXPECT_NEAR(n.sum(), 1.0, 1e-15);
      EXPECT_GE(n.minCoeff(), 0.0) << q.name << ": point outside the element";
      EXPECT_LT((n - tet_shape(q.xi[size_t(k)])).norm(), 1e-15);
    }
    EXPECT_NEAR(sum, 1.0 / 6.0, 1e-15) << q.name;
  }
  for (int d = 0; d <= 4; ++d) EXPECT_GE(tet_quadrature_for_degree(d).degree, d);
  EXPECT_EQ(tet_quadrature_for_degree(3).n_points, 5);
  EXPECT_THROW(tet_quadrature_for_degree(5), std::out_of_range);
}

TEST(fem_quadrature, WallRuleIsTheSolverVolumeRule) {
  // formulation.md 2.1: volume integrals with 5 points, degree 3, centroid weight -0.8/6.
  const TetQuadrature& q = wall_quadrature();
  EXPECT_EQ(&q, &tet_quadrature(kWallQuadrature));
  EXPECT_EQ(q.n_points, kWallQuadraturePoints);
  EXPECT_EQ(q.degree, 3);
  EXPECT_NEAR(q.weight[0], -0.8 / 6.0, 1e-16);
  EXPECT_LT((q.xi[0] - Vec3::Constant(0.25)).norm(), 1e-16);
}

TEST(fem_quadrature, PhysicalPointsAreTheMappedReferencePoints) {
  const TetNodes x = mapped_tet();
  const TetQuadrature& q = tet_quadrature(TetRule::kPoints11);
  const auto p = tet_quadrature_points(x, q);
  const Mat3 j = tet_jacobian(x);
  for (int k = 0; k < q.n_points; ++k) EXPECT_LT((p[size_t(k)] - (x.col(0) + j * q.xi[size_t(k)])).norm(), 1e-14);
}

TEST(fem_quadrature, TriangleRulesAreExactUpToTheirDegree) {
  // int over the reference triangle of xi^a eta^b = a! b! / (a+b+2)!.
  for (TriRule r : {TriRule::kPoints1, TriRule::kPoints3}) {
    const TriQuadrature& q = tri_quadrature(r);
    double sum = 0;
    for (int k = 0; k < q.n_points; ++k) sum += q.weight[size_t(k)];
    EXPECT_NEAR(sum, 0.5, 1e-15);
    for (int n = 0; n <= q.degree + 1; ++n) {
      double worst = 0;
      for (int a = 0; a <= n; ++a) {
        const int b = n - a;
        const double exact = factorial(a) * factorial(b) / factorial(n + 2);
        double s = 0;
        for (int k = 0; k < q.n_points; ++k)
          s += q.weight[size_t(k)] * std::pow(q.xi[size_t(k)].x(), a) * std::pow(q.xi[size_t(k)].y(), b);
        worst = std::max(worst, std::abs(s - exact) / exact);
      }
      if (n <= q.degree) EXPECT_LT(worst, 1e-14) << q.name << " degree " << n;
      else EXPECT_GT(worst, 1e-6) << q.name << " is exact beyond degree " << q.degree;
    }
  }
}

TEST(fem_quadrature, TriangleRuleOnAPhysicalFace) {
  // int over a face of a linear function = area x its value at the centroid.
  TriNodes x;
  x.col(0) << 1, 0, 0;
  x.col(1) << 0, 2, 0;
  x.col(2) << 0, 0, 3;
  const TriQuadrature& q = tri_quadrature(TriRule::kPoints3);
  const auto p = tri_quadrature_points(x, q);
  auto f = [](const Vec3& y) { return 2.0 * y.x() - y.y() + 0.5 * y.z() + 1.0; };
  double s = 0;
  for (int k = 0; k < q.n_points; ++k) s += q.weight[size_t(k)] * f(p[size_t(k)]);
  s *= 2.0 * tri_area(x);  // |dx/dxi x dx/deta| = 2 A
  const Vec3 centroid = x.rowwise().mean();
  EXPECT_NEAR(s, tri_area(x) * f(centroid), 1e-13);
}
