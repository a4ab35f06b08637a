// Assembly throughput (issue 30, Deliver 4; run by bench/assembly-throughput.sh,
// disabled in the test suite: --gtest_also_run_disabled_tests). It reports, it
// does not fail on time.
//   assembly_bench.DISABLED_tangent_throughput  on a Kuhn box of $TUNICA_BENCH_N^3
//       cubes (6 tets each; default 24), the lower half fluid (ALE VMS), the upper
//       half wall (GOH with fibres, or neo-Hookean): quadrature-point evaluations
//       per second of each kernel alone over the mesh's elements, and of
//       Assembler::assemble() with the tangent and without, per region.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <memory>

#include "../support/box_mesh.hpp"
#include "../support/fsi_testing.hpp"
#include "fem/assembly.hpp"
#include "fem/fluid_kernel.hpp"
#include "fem/quadrature.hpp"
#include "fem/solid_kernel.hpp"
#include "material/goh.hpp"
#include "material/neo_hookean.hpp"
#include "material/volumetric.hpp"

namespace tunica::testing {
namespace {

using namespace tunica::fem;
using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

// One region's mesh: the box's lower half (fluid) or upper half (wall).
data::TetMesh half_box(int n, bool wall) {
  const KuhnBox b{n, n, n};
  return kuhn_box(b, 1.0 / n, {"fluid", "wall"}, [&](int k) { return 2 * k >= n ? 1 : 0; });
}

struct Region {
  std::string name;
  const VolumeKernel* kernel;
  bool fibres;
};

void run(const data::TetMesh& mesh, const Region& region, const material::FiberPair* fibers) {
  const PartitionedMesh pm(mesh, PETSC_COMM_SELF);
  std::vector<const VolumeKernel*> kernels(mesh.region_names.size(), nullptr);
  const int id = int(std::find(mesh.region_names.begin(), mesh.region_names.end(), region.name) -
                     mesh.region_names.begin());
  kernels[size_t(id)] = region.kernel;
  const NodalConstraints none(int(mesh.nodes.size()));
  const Assembler A(pm, kernels, {}, none, fibers);
  PetscVec U = A.create_vector(), Y = A.create_vector(), D = A.create_vector(), R = A.create_vector();
  PetscMat K = A.create_matrix();
  const StageValues v = random_stage(int(mesh.nodes.size()), 3, 1e-3 / std::cbrt(double(mesh.tets.size())));
  fill(U, v.u), fill(Y, v.y), fill(D, v.ydot);
  const StageCoefficients c{1.5, 1e-3, 1e-6 / 1.5, true, 1e-3};

  long elements = 0;
  for (size_t t = 0; t < mesh.tets.size(); ++t) elements += mesh.tet_region[t] == id ? 1 : 0;
  const double qp = double(elements) * kWallQuadraturePoints;
  // The kernel alone over the region's elements (the state gathered by visit_elements).
  ElementVector Re;
  ElementMatrix Ke;
  double kernel_s = 0, sink = 0;
  A.visit_elements(U, Y, D, [&](int, const ElementState& s, const VolumeKernel& k) {
    const auto t0 = Clock::now();
    k.evaluate(s, c, Re, &Ke);
    kernel_s += seconds_since(t0);
    sink += Ke(0, 0);
  });
  const int repeats = 3;
  ASSERT_TRUE(A.assemble(U, Y, D, c, 0.0, R, K));  // sets K's pattern, as a Newton solve's first assembly
  auto t0 = Clock::now();
  for (int i = 0; i < repeats; ++i) ASSERT_TRUE(A.assemble(U, Y, D, c, 0.0, R, K));
  const double tangent_s = seconds_since(t0) / repeats;
  t0 = Clock::now();
  for (int i = 0; i < repeats; ++i) ASSERT_TRUE(A.assemble(U, Y, D, c, 0.0, R, nullptr));
  const double residual_s = seconds_since(t0) / repeats;
  std::printf("assembly %s: %ld tets, kernel with tangent %.3g qp/s, assemble() with tangent %.3g qp/s (%.3f s), "
              "residual only %.3g qp/s (%.3f s)%s\n",
              region.name.c_str(), elements, qp / kernel_s, qp / tangent_s, tangent_s, qp / residual_s, residual_s,
              sink == 0.123 ? "!" : "");
}

TEST(assembly_bench, DISABLED_tangent_throughput) {
  use_petsc();
  const int n = std::getenv("TUNICA_BENCH_N") ? std::atoi(std::getenv("TUNICA_BENCH_N")) : 24;
  const data::TetMesh mesh = half_box(n, false);
  const material::NewtonianFluid blood(1.06, 0.04);
  const FluidKernel fluid(blood);
  const material::MixedSolid goh(std::make_unique<material::GOH>(4.14e4, 2.0188e6, 20, 0.226),
                                 std::make_unique<material::SimoTaylorVolumetric>(1.0, 5e6));
  const material::MixedSolid nh(std::make_unique<material::NeoHookean>(4e5),
                                std::make_unique<material::SimoTaylorVolumetric>(1.0, 5e6));
  const SolidKernel goh_kernel(goh), nh_kernel(nh);
  std::vector<material::FiberPair> fibers(mesh.tets.size() * kWallQuadraturePoints,
                                          material::goh_fiber_pair(Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitZ(),
                                                         Eigen::Vector3d::UnitX(), 0.8));
  run(mesh, {"fluid", &fluid, false}, nullptr);
  run(mesh, {"wall", &goh_kernel, true}, fibers.data());
  run(mesh, {"wall", &nh_kernel, false}, nullptr);
}

}  // namespace
}  // namespace tunica::testing
