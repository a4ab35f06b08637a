#include "fiber/stress_basis.hpp"

#include <petscsys.h>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "core/error.hpp"
#include "io/xdmf.hpp"
#include "solver/solid_mode.hpp"

namespace tunica::fiber {

std::vector<Mat3> wall_stress(const std::string& mesh_file, const StressSettings& s, double reference_radius,
                              const std::string& work_dir) {
  PetscBool initialized = PETSC_FALSE;
  PetscInitialized(&initialized);
  if (!initialized) throw std::logic_error("wall_stress: PETSc is not initialized");
  if (!(reference_radius > 0)) throw std::invalid_argument("wall_stress: reference radius must be > 0");
  // Directions do not depend on E in the linear regime: E = 1 (CGS) scales everything.
  const double E = 1e6, nu = s.poisson_ratio;
  const double mu = E / (2 * (1 + nu)), K = E / (3 * (1 - 2 * nu));
  std::filesystem::create_directories(work_dir);
  const std::string case_file = work_dir + "/stress-case.yaml";
  {
    std::ofstream y(case_file);
    char buf[1024];
    std::snprintf(buf, sizeof buf,
                  "# tunica-fiber --method stress: static inflation for the principal stress directions\n"
                  "material:\n  wall: {model: neo-hookean, mu: %.17g, bulk_modulus: %.17g}\n"
                  "boundary_conditions:\n"
                  "  interface: {type: pressure, value: %.17g}\n"
                  "  exterior: {type: robin, stiffness: %.17g}\n"
                  "time: {dt: 1, steps: 1, quasi_static: true}\n",
                  mu, K, s.pressure * E, s.robin * E / reference_radius);
    y << buf;
    if (!y) throw InputError(case_file, "", "cannot write the solver case of the stress method");
  }
  solver::SolidRunInputs in;
  in.case_file = case_file;
  in.mesh_file = mesh_file;
  in.out_dir = work_dir + "/solve";
  solver::run_solid(in, PETSC_COMM_WORLD);
  std::vector<std::size_t> dims;
  const auto v = io::read_h5_dataset(in.out_dir + "/results.h5", "/cauchy_stress/1", &dims);
  std::vector<Mat3> out(v.size() / 9);
  for (size_t e = 0; e < out.size(); ++e)
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) out[e](i, j) = v[9 * e + 3 * size_t(i) + size_t(j)];  // row-major
  return out;
}

LocalBasis principal_basis(const Mat3& sigma, const LocalBasis& reference) {
  const Eigen::SelfAdjointEigenSolver<Mat3> eig(0.5 * (sigma + sigma.transpose()));
  const Mat3 v = eig.eigenvectors();  // columns, eigenvalues ascending: min, mid, max
  LocalBasis b;
  b.e_r = v.col(0).normalized();
  if (b.e_r.dot(reference.e_r) < 0) b.e_r = -b.e_r;
  b.e_a = v.col(1).normalized();
  if (b.e_a.dot(reference.e_a) < 0) b.e_a = -b.e_a;
  b.e_a = (b.e_a - b.e_a.dot(b.e_r) * b.e_r).normalized();  // orthogonal to round-off
  b.e_c = b.e_a.cross(b.e_r);
  return b;
}

}  // namespace tunica::fiber
