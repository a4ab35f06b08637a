// Mesh motion of the fluid region for the FSI scene (formulation.md 6): the
// fluid mesh displacement u^ is the harmonic extension of the displacement
// given on the region's boundary (the solid's on `interface`, zero or
// sliding on the caps), solved on the reference mesh. The operator is
// constant: it is assembled and its preconditioner set up once; each call
// is one correction solve from the current u^, exact for this linear
// problem (PERIGEE solves it once per Newton iteration, after the (v, p)
// update). The mesh velocity follows from u^ through the time scheme.
//
// The system reuses the unified continuum's layout and Assembler (block 4,
// the pressure slot decoupled): u^ is read from and written into the
// state's displacement vector, and the given directions are NodalConstraints
// in their node basis, as the velocity constraints of the solid are.
// Linear solver, options prefix `mesh_`: a direct LU (MUMPS) of the
// constant operator, factored once (MeshSolver::kLu); or conjugate gradients
// with a smoothed-aggregation V-cycle (GAMG) set up once (kAmg, the `block`
// linear solver's: memory linear in the mesh), to 1e-8 relative: each
// extension is a correction from the current u^, so its error is 1e-8 of the
// change, the size of the Jacobian-free products' own (sqrt(eps)). On the
// curved tube (coarse) GAMG took 15 iterations an extension and 0.22 s,
// BoomerAMG 8 and 0.52 s.
#pragma once
#include <Eigen/Core>

#include <utility>
#include <vector>

#include "fem/assembly.hpp"
#include "fem/mesh_kernel.hpp"
#include "fem/nodal_constraints.hpp"
#include "fem/partitioned_mesh.hpp"
#include "fem/petsc.hpp"

namespace tunica::solver {

struct MeshBoundary {
  /// Nodes whose whole displacement is given (the interface, and the
  /// caps' rims where they meet it). Nodes outside the moving region are
  /// given too, always (they keep the values they have).
  std::vector<int> prescribed;
  /// Nodes that slide in a plane: the displacement along `normal` is given
  /// (zero for a fixed cap plane), the two in-plane components are free.
  std::vector<std::pair<int, Eigen::Vector3d>> sliding;
};

enum class MeshSolver { kLu, kAmg };

class MeshMotion {
 public:
  /// Moves the nodes of mesh region `region`. Collective; `pm` lent.
  MeshMotion(const fem::PartitionedMesh& pm, int region, const MeshBoundary& boundary,
             MeshSolver solver = MeshSolver::kLu);

  /// `u`: a ghosted vector of the Assembler layout holding, on entry, the
  /// given values (prescribed nodes whole, sliding nodes along their
  /// normal); on exit, the harmonic extension at every other component of
  /// the region (ghosts updated). Returns the linear iterations.
  int extend(Vec u);

  const fem::NodalConstraints& constraints() const { return constraints_; }
  /// Wall time spent in extend() so far (its assembly and solve).
  double seconds() const { return seconds_; }
  /// A vector of the layout `extend` takes (the unified continuum's).
  fem::PetscVec create_vector() const { return assembler_.create_vector(); }

 private:
  fem::NodalConstraints constraints_;
  fem::MeshLaplacianKernel kernel_;
  fem::Assembler assembler_;
  fem::PetscMat K_;
  fem::PetscVec R_, x_, zero_;
  fem::PetscKsp ksp_;
  double seconds_ = 0;
};

}  // namespace tunica::solver
