#include "scene/stress_baseline.hpp"

#include <petscsys.h>

#include <memory>
#include <stdexcept>

#include "core/error.hpp"
#include "material/neo_hookean.hpp"
#include "material/volumetric.hpp"
#include "scene/solid_scene.hpp"

namespace tunica::scene {

namespace {

// The inflation as a solid problem: one quasi-static load step, the
// solver's defaults.
SolidProblem inflation(const data::TetMesh& wall, const fiber::StressSettings& s, double reference_radius) {
  for (const char* face : {"interface", "exterior"})
    if (!wall.faces.count(face))
      throw InputError(wall.file, std::string("surface ") + face, "missing: the stress method loads the interface and supports the exterior");
  // Directions do not depend on E in the linear regime: E = 1e6 (CGS) scales everything.
  const double E = 1e6, nu = s.poisson_ratio;
  const double mu = E / (2 * (1 + nu)), K = E / (3 * (1 - 2 * nu));
  SolidProblem p;
  p.mesh = wall;
  p.wall = std::make_shared<material::MixedSolid>(std::make_unique<material::NeoHookean>(mu),
                                                  std::make_unique<material::SimoTaylorVolumetric>(1.0, K));
  solver::BoundaryCondition load, support;
  load.face = "interface", load.type = solver::BoundaryType::kPressure, load.pressure = s.pressure * E;
  support.face = "exterior", support.type = solver::BoundaryType::kRobin, support.stiffness = s.robin * E / reference_radius;
  p.bcs = {load, support};
  p.time.dt = 1, p.time.steps = 1, p.time.quasi_static = true;
  solver::add_default_petsc_options(p.settings.petsc_options, wall.file, "the stress method's solver");
  return p;
}

}  // namespace

std::vector<Eigen::Matrix3d> wall_stress(const data::TetMesh& wall, const fiber::StressSettings& settings,
                                         double reference_radius) {
  PetscBool initialized = PETSC_FALSE;
  PetscInitialized(&initialized);
  if (!initialized) throw std::logic_error("wall_stress: PETSc is not initialized");
  if (!(reference_radius > 0)) throw std::invalid_argument("wall_stress: reference radius must be > 0");
  const SolidProblem problem = inflation(wall, settings, reference_radius);
  SolidSystem system(problem, PETSC_COMM_SELF);
  solver::TimeStepper stepper(system.assembler, system.state, problem.time, problem.settings.newton,
                              problem.settings.max_cutbacks, system.ksp);
  stepper.run([](const solver::StepRecord&) {});
  std::vector<Eigen::Matrix3d> sigma(wall.tets.size(), Eigen::Matrix3d::Zero());
  for (const auto& [tet, s] : cauchy_stress(system)) sigma[size_t(tet)] = s;
  return sigma;
}

}  // namespace tunica::scene
