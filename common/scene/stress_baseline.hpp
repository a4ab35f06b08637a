// The stress-based local basis of the fibre stage (paper Sec. 3.1, after
// Alastrue et al. 2010 and Misiulis et al. 2019), composed above the fibre
// library and the solver: a static elastic inflation of the wall with a
// Robin (spring) support on its exterior, solved as an in-memory solid
// problem (scene/solid_scene.hpp), whose Cauchy stress per tetrahedron
// fiber::principal_basis turns into e_c, e_a, e_r.
//
// The wall is compressible neo-Hookean, mu = E / (2 (1 + nu)),
// K = E / (3 (1 - 2 nu)), at a load so small (pressure / E = 1e-4 by
// default, strains ~1e-3) that it answers as the linear-elastic wall with
// (E, nu) to O(strain): the directions do not depend on E; nu and the
// spring stiffness k = robin E / r_ref (r_ref: the median centerline
// radius) shape them. Tests: tests/fiber/test_fiber_tool.cpp (the stress method
// end to end), tests/fiber/test_fiber_unit.cpp (principal_basis).
#pragma once
#include <Eigen/Core>

#include <vector>

#include "data/tet_mesh.hpp"
#include "fiber/stress_basis.hpp"

namespace tunica::scene {

/// The Cauchy stress of every tetrahedron of `wall` (a wall-only mesh with
/// faces `interface` and `exterior`, read_msh order) under the inflation of
/// `settings`. PETSc must be initialized; the solve is serial
/// (PETSC_COMM_SELF). InputError naming the mesh if a face is missing,
/// NumericalError if the solve fails.
std::vector<Eigen::Matrix3d> wall_stress(const data::TetMesh& wall, const fiber::StressSettings& settings,
                                         double reference_radius);

}  // namespace tunica::scene
