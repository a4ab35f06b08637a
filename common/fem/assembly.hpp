// The one assembly loop of the unified continuum (formulation.md 3.4): every
// element of this rank with the kernel of its region, every loaded face with
// its face kernel, into a PETSc MPI matrix and vector of block size 4
// (v_x, v_y, v_z, p per node, solver numbering of PartitionedMesh). Nodal
// constraints are applied in each constrained node's basis (nodal_constraints.hpp).
//
// Interface twins (PartitionedMesh::velocity_node, fem/interface_split.hpp):
// a node's u, v, vdot (and vhat) are read from its velocity node and its
// pressure from itself; its element rows and columns go to the same places
// (velocity to the velocity node's block, pressure to its own), and the
// unused velocity slots of a twin get unit rows. Constraints are looked up
// at the velocity node.
//
// Inputs are the stage fields as ghosted vectors (ghosts up to date):
// u = u_{n+af} in slots 0-2 of each block, y = (v, p)_{n+af},
// ydot = (vdot, pdot)_{n+am}. Collective over the mesh's communicator.
//
// Flux-coupled faces (lumped-parameter outlets, formulation.md 5): the traction
// h = -P(Q) n depends on the flux of the whole face, Q = int v_{n+af} . n da,
// so every velocity of the face enters every row of it:
//   R_A += P int N_A n da  (the follower-pressure kernel with that P),
//   K   += delta dP/dQ b b^T,  b_A = int N_A n dA (reference geometry),
// a rank-one term per face. It is assembled as a dense block over the
// face's nodes, preallocated in create_matrix(), so that the tangent stays
// one AIJ matrix: Newton stays exact with any KSP/PC (MUMPS LU, ASM,
// field splits). The cost is (3m)^2 entries for a face of m nodes (m = 400:
// 1.4e6). With a moving face (FSI) b is the reference one: the residual is
// exact, the rank-one tangent then approximate. Verified against central
// differences of the assembled residual in tests/fem/test_coupled_face.cpp.
// A solver whose Krylov operator is the full Jacobian (a Jacobian-free
// Newton) may leave the block out of K (set_coupled_tangent(false)): the
// residual keeps the coupling exact, K stays as sparse as the mesh graph,
// and the Krylov solve makes up the rank-one terms (one iteration a face).
#pragma once
#include <functional>
#include <string>
#include <vector>

#include "fem/element_kernel.hpp"
#include "fem/nodal_constraints.hpp"
#include "fem/partitioned_mesh.hpp"
#include "fem/petsc.hpp"

namespace tunica::fem {

struct FaceLoad {
  std::string face;          ///< physical surface of the mesh
  const FaceKernel* kernel;  ///< lent
};

/// P(Q) of a flux-coupled face (see above), e.g. a resistance or RCR outlet.
class FluxCoupling {
 public:
  virtual ~FluxCoupling() = default;
  /// The face pressure P and dP/dQ at the stage flux Q and the stage time
  /// t_{n+af} (the same values on every rank; called once per assembly, the
  /// last call being at the current Newton iterate).
  virtual void pressure(double Q, double time, double& P, double& dP_dQ) const = 0;
};

struct CoupledFace {
  std::string face;             ///< physical surface of the mesh
  const FluxCoupling* coupling;  ///< lent
};

class DirectInsertion;

class Assembler {
 public:
  /// All arguments are lent and must outlive the assembler. `kernels` has one
  /// entry per mesh region (TetMesh::region_names); `fibers`, if not null,
  /// holds kWallQuadraturePoints pairs per tetrahedron (mesh order).
  Assembler(const PartitionedMesh& mesh, std::vector<const VolumeKernel*> kernels,
            std::vector<FaceLoad> loads, const NodalConstraints& constraints,
            const material::FiberPair* fibers, std::vector<CoupledFace> coupled = {});

  /// A ghosted vector of block size 4 over the solver numbering.
  PetscVec create_vector() const;
  /// A matrix preallocated from the mesh graph (and the coupled faces' blocks).
  PetscMat create_matrix() const;

  /// false: the flux-coupled faces' rank-one tangent is left out of K and of
  /// its preallocation (see above; call before create_matrix()). true: the default.
  void set_coupled_tangent(bool in_matrix) { coupled_tangent_ = in_matrix; }

  /// R (and K unless null) at the stage; `time` = t_{n+af} for the loads.
  /// Returns false on every rank if an element failed on any (J <= 0 or a
  /// non-finite value): the iterate is to be rejected.
  bool assemble(Vec u, Vec y, Vec ydot, const StageCoefficients& c, double time, Vec R, Mat K) const;

  /// x <- Q x~ at the constrained nodes this rank owns (the increment back
  /// in Cartesian components).
  void to_cartesian(Vec x) const;
  /// mask <- 1 at the rows K carries as unit rows (constrained components,
  /// the twins' unused velocity slots), 0 elsewhere.
  void unit_rows(Vec mask) const;

  /// Calls `visit` for each element of this rank with its stage state.
  void visit_elements(Vec u, Vec y, Vec ydot,
                      const std::function<void(int tet, const ElementState&, const VolumeKernel&)>& visit) const;

  const PartitionedMesh& mesh() const { return mesh_; }

  /// The mesh velocity vhat_{n+am} (a ghosted vector of this layout, lent,
  /// ghosts up to date) that ALE kernels convect against; null: the mesh
  /// is at rest (the default).
  void set_mesh_velocity(Vec vhat) { mesh_velocity_ = vhat; }

  /// The prestress sigma0, kWallQuadraturePoints tensors per tetrahedron
  /// (mesh order, as the fibres; lent), handed to the kernels; null: none
  /// (the default). tunica-prestress changes it between its iterations.
  void set_prestress(const Mat3* sigma0) { prestress_ = sigma0; }

  /// int v . n da over a face on the current geometry x = X + u, from
  /// ghosted local arrays; summed over the ranks (collective), each face
  /// counted by the rank that assembles its tetrahedron.
  double face_flux(const std::vector<BoundaryFace>& local_faces, const PetscScalar* u, const PetscScalar* y) const;

  /// Work done by this rank so far (for solver-log.json and the benchmarks).
  struct Stats {
    long tangent_assemblies = 0, residual_assemblies = 0;
    long tangent_elements = 0, residual_elements = 0;  ///< element kernel evaluations
    double tangent_seconds = 0, residual_seconds = 0;  ///< wall time of assemble(), communication included
  };
  const Stats& stats() const { return stats_; }

 private:
  ElementState gather(int tet, const PetscScalar* u, const PetscScalar* y, const PetscScalar* ydot,
                      const PetscScalar* vhat) const;
  void assemble_faces(const FaceKernel& kernel, const std::vector<BoundaryFace>& faces, const PetscScalar* u,
                      const PetscScalar* y, const StageCoefficients& c, double time, Vec R, Mat K) const;
  template <int N>
  void scatter(const std::array<int, N>& nodes, const Eigen::Matrix<double, 4 * N, 1>& Re,
               const Eigen::Matrix<double, 4 * N, 4 * N>* Ke, Vec R, Mat K,
               DirectInsertion* direct = nullptr) const;
  template <int N>
  void constrain(const std::array<int, N>& nodes, Eigen::Matrix<double, 4 * N, 1>& R,
                 Eigen::Matrix<double, 4 * N, 4 * N>* K) const;

  const PartitionedMesh& mesh_;
  std::vector<const VolumeKernel*> kernels_;
  std::vector<std::pair<const FaceKernel*, std::vector<BoundaryFace>>> loads_;  // this rank's faces
  const NodalConstraints& constraints_;
  const material::FiberPair* fibers_;
  Vec mesh_velocity_ = nullptr;
  const Mat3* prestress_ = nullptr;
  struct Coupled {
    const FluxCoupling* coupling;
    std::vector<BoundaryFace> local_faces;  // this rank's
    std::vector<int> nodes;                 // every node of the face, ascending
    std::vector<PetscInt> solver_ids;       // of `nodes`
    std::vector<double> b;                  // 4 per node: int N_A n dA in the node basis, constrained parts 0
  };
  std::vector<Coupled> coupled_;
  bool coupled_tangent_ = true;
  mutable Stats stats_;
};

}  // namespace tunica::fem
