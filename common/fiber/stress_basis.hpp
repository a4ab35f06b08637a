// The stress-based local basis, the baseline of paper Sec. 3.1 (after
// Alastrue et al. 2010, Misiulis et al. 2019): the directions of the
// maximum, middle and minimum principal Cauchy stress of a static inflation
// of the wall give e_c, e_a, e_r. The inflation is solved above this library
// (scene/stress_baseline.hpp: the fibre library does not depend on the
// solver); here are its settings and the basis from a stress. Stress is
// constant on a P1 tetrahedron, so all its quadrature points share one
// basis. Tests: tests/fiber/test_stress_basis.cpp.
#pragma once
#include <Eigen/Core>

#include <string>
#include <vector>

#include "fiber/local_basis.hpp"

namespace tunica::fiber {

using Mat3 = Eigen::Matrix3d;

struct StressSettings {
  double poisson_ratio = 0.45;  ///< nu of the linear-elastic wall, in (-1, 0.5)
  double robin = 0.1;           ///< spring stiffness k = robin E / r_ref on `exterior`
  double pressure = 1e-4;       ///< internal pressure / E on `interface`
};

/// The principal directions of `sigma` as a basis: e_c (max), e_a (mid),
/// e_r (min), signs taken from `reference` (e_r outward, e_a in the flow
/// direction), right-handed (e_c = e_a x e_r).
LocalBasis principal_basis(const Mat3& sigma, const LocalBasis& reference);

}  // namespace tunica::fiber
