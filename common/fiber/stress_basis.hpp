// The stress-based local basis, the baseline of paper Sec. 3.1 (after
// Alastrue et al. 2010, Misiulis et al. 2019): a static elastic solve of the
// wall under internal pressure with a Robin (spring) support on the exterior
// surface that stops rigid motion; the directions of the maximum, middle and
// minimum principal Cauchy stress give e_c, e_a, e_r.
//
// The solve is tunica-solve's solid scene (solver::run_solid, quasi-static,
// one load step), not a second FE code: a compressible neo-Hookean wall
// (mu = E / (2 (1 + nu)), K = E / (3 (1 - 2 nu))) at a load so small
// (pressure / E = 1e-4 by default, strains ~1e-3) that it answers as the
// linear-elastic wall with (E, nu) to O(strain). The directions are then
// independent of E; what shapes them is nu and the spring stiffness relative
// to the wall, k = robin E / r_ref (r_ref: the median centerline radius).
// Stress is constant on a P1 tetrahedron, so all its quadrature points share
// one basis. Tests: tests/fiber/test_stress_basis.cpp.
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

/// The Cauchy stress per wall tetrahedron (read_msh order) of the static
/// solve on `mesh_file`. `work_dir` receives the solver's case and results.
/// PETSc must be initialized (PetscInitialize). NumericalError if the solve fails.
std::vector<Mat3> wall_stress(const std::string& mesh_file, const StressSettings& settings, double reference_radius,
                              const std::string& work_dir);

/// The principal directions of `sigma` as a basis: e_c (max), e_a (mid),
/// e_r (min), signs taken from `reference` (e_r outward, e_a in the flow
/// direction), right-handed (e_c = e_a x e_r).
LocalBasis principal_basis(const Mat3& sigma, const LocalBasis& reference);

}  // namespace tunica::fiber
