// GOH fibre directions from the local basis (paper Sec. 2.3).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "material/fibers.hpp"
#include "material_testing.hpp"

using namespace tunica::material;

namespace {

constexpr double kDeg = 3.14159265358979323846 / 180;

// A random right-handed orthonormal (e_c, e_a, e_r).
struct Basis {
  Vec3 c, a, r;
};
Basis random_basis(std::mt19937& rng) {
  const Mat3 R = tunica::material::testing::random_rotation(rng);
  return {R.col(0), R.col(1), R.col(2)};
}

}  // namespace

TEST(GohFiberPair, InPlaneAtPlusMinusThetaFromAxial) {
  std::mt19937 rng(71);
  const Basis e = random_basis(rng);
  const FiberPair f = goh_fiber_pair(e.c, e.a, e.r, 47 * kDeg);
  EXPECT_NEAR(f.a0.norm(), 1.0, 1e-15);
  EXPECT_NEAR(f.b0.norm(), 1.0, 1e-15);
  EXPECT_NEAR(f.a0.dot(e.a), std::cos(47 * kDeg), 1e-15);
  EXPECT_NEAR(f.a0.dot(e.c), std::sin(47 * kDeg), 1e-15);
  EXPECT_NEAR(f.b0.dot(e.a), std::cos(47 * kDeg), 1e-15);
  EXPECT_NEAR(f.b0.dot(e.c), -std::sin(47 * kDeg), 1e-15);
  EXPECT_NEAR(f.a0.dot(e.r), 0.0, 1e-15);
  EXPECT_NEAR(f.b0.dot(e.r), 0.0, 1e-15);
}

TEST(GohFiberPair, LimitingAngles) {
  std::mt19937 rng(72);
  const Basis e = random_basis(rng);
  FiberPair f = goh_fiber_pair(e.c, e.a, e.r, 0.0);  // axial fibres
  EXPECT_NEAR((f.a0 - e.a).norm(), 0.0, 1e-15);
  EXPECT_NEAR((f.b0 - e.a).norm(), 0.0, 1e-15);
  f = goh_fiber_pair(e.c, e.a, e.r, 90 * kDeg);  // circumferential
  EXPECT_NEAR((f.a0 - e.c).norm(), 0.0, 1e-15);
  EXPECT_NEAR((f.b0 + e.c).norm(), 0.0, 1e-15);
  f = goh_fiber_pair(e.c, e.a, e.r, 30 * kDeg, 90 * kDeg);  // radial
  EXPECT_NEAR((f.a0 - e.r).norm(), 0.0, 1e-15);
  EXPECT_NEAR((f.b0 - e.r).norm(), 0.0, 1e-15);
}

TEST(GohFiberPair, OutOfPlaneAngleIsThePapersComplement) {
  // The paper's printed a0 = cos(t) sin(g') e_a + sin(t) sin(g') e_c + cos(g') e_r
  // with g' = 90 deg - gamma.
  std::mt19937 rng(73);
  const Basis e = random_basis(rng);
  const double t = 40 * kDeg, g = 20 * kDeg, gp = 90 * kDeg - g;
  const FiberPair f = goh_fiber_pair(e.c, e.a, e.r, t, g);
  const Vec3 a0 = std::cos(t) * std::sin(gp) * e.a + std::sin(t) * std::sin(gp) * e.c +
                  std::cos(gp) * e.r;
  const Vec3 b0 = std::cos(t) * std::sin(gp) * e.a - std::sin(t) * std::sin(gp) * e.c +
                  std::cos(gp) * e.r;
  EXPECT_NEAR((f.a0 - a0).norm(), 0.0, 1e-15);
  EXPECT_NEAR((f.b0 - b0).norm(), 0.0, 1e-15);
  EXPECT_NEAR(f.a0.dot(e.r), std::sin(g), 1e-15);
}
