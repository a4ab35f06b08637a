#include "fem/assembly.hpp"

#include <algorithm>
#include <stdexcept>

#include "fem/direct_insertion.hpp"
#include "fem/face_kernels.hpp"
#include "fem/quadrature.hpp"

#include <optional>

namespace tunica::fem {

namespace {
template <int R, int C>
using RowMajor = Eigen::Matrix<double, R, C, Eigen::RowMajor>;

// After its first final assembly an AIJ matrix keeps the storage of its whole
// preallocation, which the mesh graph's 4x4 node blocks overestimate: an
// interface twin's three unused velocity slots (rows and columns; the wave
// tube at 0.1 cm: 27 % of the tangent's slots), the mesh motion's zero
// off-diagonal components (94 %). A copy at the size of the entries held
// takes its place; MatHeaderReplace keeps the handle, so a solver given K
// holds the copy. Every assembly inserts the same entries (whole element
// blocks, zeros too), so the later ones fit the copied pattern.
void store_at_pattern_size(Mat K) {
  MatInfo info;
  TUNICA_PETSC(MatGetInfo(K, MAT_GLOBAL_SUM, &info));
  if (info.nz_unneeded <= 0.02 * info.nz_allocated) return;
  Mat copy;
  TUNICA_PETSC(MatDuplicate(K, MAT_COPY_VALUES, &copy));
  TUNICA_PETSC(MatHeaderReplace(K, &copy));
}

}  // namespace

Assembler::Assembler(const PartitionedMesh& mesh, std::vector<const VolumeKernel*> kernels,
                     std::vector<FaceLoad> loads, const NodalConstraints& constraints,
                     const material::FiberPair* fibers, std::vector<CoupledFace> coupled)
    : mesh_(mesh), kernels_(std::move(kernels)), constraints_(constraints), fibers_(fibers) {
  for (const FaceLoad& load : loads) loads_.push_back({load.kernel, mesh_.local_faces(load.face)});
  for (const CoupledFace& cf : coupled) {
    Coupled c{cf.coupling, mesh_.local_faces(cf.face), {}, {}, {}};
    const auto& faces = mesh_.faces(cf.face);
    for (const BoundaryFace& f : faces) c.nodes.insert(c.nodes.end(), f.nodes.begin(), f.nodes.end());
    for (int node : c.nodes)
      if (mesh_.velocity_node(node) != node)  // a fluid face: the split keeps fluid-side nodes
        throw std::logic_error("flux-coupled face " + cf.face + " has an interface twin");
    std::sort(c.nodes.begin(), c.nodes.end());
    c.nodes.erase(std::unique(c.nodes.begin(), c.nodes.end()), c.nodes.end());
    c.b.assign(4 * c.nodes.size(), 0.0);
    for (const BoundaryFace& f : faces) {
      TriNodes X;
      for (int a = 0; a < 3; ++a) X.col(a) = mesh_.mesh().nodes[size_t(f.nodes[size_t(a)])];
      const Vec3 an = tri_area_normal(X) / 3.0;  // int N_A n dA, exact on a flat P1 face
      for (int node : f.nodes) {
        const size_t k = size_t(std::lower_bound(c.nodes.begin(), c.nodes.end(), node) - c.nodes.begin());
        for (int i = 0; i < 3; ++i) c.b[4 * k + size_t(i)] += an[i];
      }
    }
    for (size_t k = 0; k < c.nodes.size(); ++k) {
      c.solver_ids.push_back(mesh_.solver_id(c.nodes[k]));
      if (const NodeBasis* nb = constraints_.basis(c.nodes[k])) {  // the node's basis, as constrain() does
        Eigen::Map<Vec3> bk(c.b.data() + 4 * k);
        bk = nb->Q.transpose() * Vec3(bk);
        for (int i = 0; i < nb->n_constrained; ++i) bk[i] = 0;
      }
    }
    coupled_.push_back(std::move(c));
  }
}

PetscVec Assembler::create_vector() const {
  PetscVec v;
  const auto& ghosts = mesh_.ghost_solver_ids();
  TUNICA_PETSC(VecCreateGhostBlock(mesh_.comm(), kDofsPerNode, kDofsPerNode * mesh_.n_owned(), PETSC_DECIDE,
                                   PetscInt(ghosts.size()), ghosts.data(), v.out()));
  TUNICA_PETSC(VecZeroEntries(v));
  return v;
}

PetscMat Assembler::create_matrix() const {
  PetscMat K;
  const PetscInt n = kDofsPerNode * mesh_.n_owned();
  TUNICA_PETSC(MatCreate(mesh_.comm(), K.out()));
  TUNICA_PETSC(MatSetSizes(K, n, n, PETSC_DETERMINE, PETSC_DETERMINE));
  TUNICA_PETSC(MatSetBlockSize(K, kDofsPerNode));
  TUNICA_PETSC(MatSetType(K, MATAIJ));  // -mat_type baij also works (MUMPS, ASM/ILU; not hypre)
  TUNICA_PETSC(MatSetFromOptions(K));
  std::vector<PetscInt> d = mesh_.diagonal_counts(), o = mesh_.off_diagonal_counts();
  const PetscInt n_other = PetscInt(mesh_.n_nodes()) - mesh_.n_owned();
  for (const Coupled& c : coupled_) {
    if (!coupled_tangent_) break;
    // An upper bound: every node of the face, whether a mesh neighbour already or not.
    PetscInt mine = 0;
    for (int node : c.nodes) mine += mesh_.owns(node) ? 1 : 0;
    for (int node : c.nodes)
      if (mesh_.owns(node)) {
        const size_t i = size_t(mesh_.local_index(node));
        d[i] = std::min(d[i] + mine, mesh_.n_owned());
        o[i] = std::min(o[i] + PetscInt(c.nodes.size()) - mine, n_other);
      }
  }
  TUNICA_PETSC(MatXAIJSetPreallocation(K, kDofsPerNode, d.data(), o.data(), nullptr, nullptr));
  TUNICA_PETSC(MatSetOption(K, MAT_NEW_NONZERO_ALLOCATION_ERR, PETSC_TRUE));
  return K;
}

ElementState Assembler::gather(int tet, const PetscScalar* u, const PetscScalar* y, const PetscScalar* ydot,
                               const PetscScalar* vhat) const {
  ElementState s;
  const auto& t = mesh_.mesh().tets[size_t(tet)];
  for (int a = 0; a < 4; ++a) {
    const int node = t[size_t(a)];
    const int l = kDofsPerNode * mesh_.local_index(node);                       // pressure: the node's own
    const int lv = kDofsPerNode * mesh_.local_index(mesh_.velocity_node(node));  // kinematics: its velocity node's
    s.X.col(a) = mesh_.mesh().nodes[size_t(node)];
    for (int i = 0; i < 3; ++i) {
      s.u(i, a) = u[lv + i];
      s.v(i, a) = y[lv + i];
      s.vdot(i, a) = ydot[lv + i];
      if (vhat) s.vhat(i, a) = vhat[lv + i];
    }
    s.p[a] = y[l + 3];
    s.pdot[a] = ydot[l + 3];
  }
  s.fibers = fibers_ ? fibers_ + size_t(tet) * kWallQuadraturePoints : nullptr;
  s.prestress = prestress_ ? prestress_ + size_t(tet) * kWallQuadraturePoints : nullptr;
  const auto& layers = mesh_.mesh().tet_layer;
  if (!layers.empty()) s.layer = layers[size_t(tet)];
  return s;
}

// R <- T^T R, K <- T^T K T with T = diag(Q_a, 1), then the constrained
// components: zero residual, zero rows and columns (the unit diagonal is
// added once per node by its owner).
template <int N>
void Assembler::constrain(const std::array<int, N>& nodes, Eigen::Matrix<double, 4 * N, 1>& R,
                          Eigen::Matrix<double, 4 * N, 4 * N>* K) const {
  for (int a = 0; a < N; ++a) {
    const NodeBasis* b = constraints_.basis(mesh_.velocity_node(nodes[size_t(a)]));
    if (!b) continue;
    R.template segment<3>(4 * a) = b->Q.transpose() * R.template segment<3>(4 * a);
    if (K) {
      K->template middleRows<3>(4 * a) = b->Q.transpose() * K->template middleRows<3>(4 * a);
      K->template middleCols<3>(4 * a) = K->template middleCols<3>(4 * a) * b->Q;
    }
  }
  for (int a = 0; a < N; ++a) {
    const NodeBasis* b = constraints_.basis(mesh_.velocity_node(nodes[size_t(a)]));
    if (!b) continue;
    for (int c = 0; c < b->n_constrained; ++c) {
      R[4 * a + c] = 0;
      if (K) K->row(4 * a + c).setZero(), K->col(4 * a + c).setZero();
    }
  }
}

// Adds an element's (or face's) R and K. Untied nodes: whole 4-blocks. With
// an interface twin among the nodes (fem/interface_split.hpp) the velocity
// rows and columns go to the twin's velocity node, the pressure ones to
// the twin itself: scalar indices.
template <int N>
void Assembler::scatter(const std::array<int, N>& nodes, const Eigen::Matrix<double, 4 * N, 1>& Re,
                        const Eigen::Matrix<double, 4 * N, 4 * N>* Ke, Vec R, Mat K,
                        DirectInsertion* direct) const {
  bool tied = false;
  for (int n : nodes) tied = tied || mesh_.velocity_node(n) != n;
  if (!tied) {
    PetscInt rows[N];
    for (int a = 0; a < N; ++a) rows[a] = mesh_.solver_id(nodes[size_t(a)]);
    TUNICA_PETSC(VecSetValuesBlocked(R, N, rows, Re.data(), ADD_VALUES));
    if (Ke) {
      const RowMajor<4 * N, 4 * N> Kr = *Ke;
      if (direct && direct->active()) direct->add(N, rows, Kr.data());
      else TUNICA_PETSC(MatSetValuesBlocked(K, N, rows, N, rows, Kr.data(), ADD_VALUES));
    }
    return;
  }
  PetscInt idx[4 * N];
  for (int a = 0; a < N; ++a) {
    const int node = nodes[size_t(a)];
    const PetscInt pv = kDofsPerNode * mesh_.solver_id(mesh_.velocity_node(node));
    for (int c = 0; c < 3; ++c) idx[4 * a + c] = pv + c;
    idx[4 * a + 3] = kDofsPerNode * mesh_.solver_id(node) + 3;
  }
  TUNICA_PETSC(VecSetValues(R, 4 * N, idx, Re.data(), ADD_VALUES));
  if (Ke) {
    const RowMajor<4 * N, 4 * N> Kr = *Ke;
    TUNICA_PETSC(MatSetValues(K, 4 * N, idx, 4 * N, idx, Kr.data(), ADD_VALUES));
  }
}

bool Assembler::assemble(Vec u, Vec y, Vec ydot, const StageCoefficients& c, double time, Vec R, Mat K) const {
  const double start = MPI_Wtime();
  PetscBool was_assembled = PETSC_TRUE;
  if (K) TUNICA_PETSC(MatAssembled(K, &was_assembled));
  TUNICA_PETSC(VecZeroEntries(R));
  if (K) TUNICA_PETSC(MatZeroEntries(K));
  const GhostedRead U(u), Y(y), Ydot(ydot);
  std::optional<GhostedRead> W;
  if (mesh_velocity_) W.emplace(mesh_velocity_);
  bool ok = true;
  long evaluated = 0;

  ElementVector Re;
  ElementMatrix Ke;
  // The matrix's pattern is set by its first assembly: later ones add in place.
  std::optional<DirectInsertion> direct;
  if (K) direct.emplace(K, mesh_.first_owned(), mesh_.n_owned());
  for (int tet : mesh_.local_tets()) {
    const VolumeKernel* kernel = kernels_[size_t(mesh_.mesh().tet_region[size_t(tet)])];
    if (!kernel) continue;
    const ElementState s = gather(tet, U.data(), Y.data(), Ydot.data(), W ? W->data() : nullptr);
    ok = kernel->evaluate(s, c, Re, K ? &Ke : nullptr) && ok;
    ++evaluated;
    const auto& nodes = mesh_.mesh().tets[size_t(tet)];
    constrain<4>(nodes, Re, K ? &Ke : nullptr);
    scatter<4>(nodes, Re, K ? &Ke : nullptr, R, K, direct ? &*direct : nullptr);
  }
  direct.reset();  // K's arrays given back before MatSetValues below

  for (const auto& [kernel, faces] : loads_) assemble_faces(*kernel, faces, U.data(), Y.data(), c, time, R, K);

  std::vector<PetscScalar> row;
  for (const Coupled& cp : coupled_) {
    double P = 0, dP_dQ = 0;
    cp.coupling->pressure(face_flux(cp.local_faces, U.data(), Y.data()), time, P, dP_dQ);
    const FollowerPressure load(P, [](double) { return 1.0; }, false);  // a fluid face: no geometric tangent
    assemble_faces(load, cp.local_faces, U.data(), Y.data(), c, time, R, K);
    if (!K || !coupled_tangent_) continue;
    // delta dP/dQ b b^T: the rows this rank owns, each against every node of the face.
    const size_t m = cp.nodes.size();
    row.resize(16 * m);
    for (size_t a = 0; a < m; ++a) {
      if (!mesh_.owns(cp.nodes[a])) continue;
      for (size_t i = 0; i < 4; ++i)
        for (size_t k = 0; k < 4 * m; ++k) row[i * 4 * m + k] = c.delta * dP_dQ * cp.b[4 * a + i] * cp.b[k];
      TUNICA_PETSC(MatSetValuesBlocked(K, 1, &cp.solver_ids[a], PetscInt(m), cp.solver_ids.data(), row.data(),
                                       ADD_VALUES));
    }
  }

  if (K && mesh_.has_ties())  // a twin's velocity slots are never used: unit rows
    for (int node : mesh_.owned_nodes())
      if (mesh_.velocity_node(node) != node)
        for (int comp = 0; comp < 3; ++comp) {
          const PetscInt row = kDofsPerNode * mesh_.solver_id(node) + comp;
          TUNICA_PETSC(MatSetValue(K, row, row, 1.0, ADD_VALUES));
        }
  if (K)
    for (int node : mesh_.owned_nodes())
      if (const NodeBasis* b = constraints_.basis(node))
        for (int comp = 0; comp < b->n_constrained; ++comp) {
          const PetscInt row = kDofsPerNode * mesh_.solver_id(node) + comp;
          TUNICA_PETSC(MatSetValue(K, row, row, 1.0, ADD_VALUES));
        }

  TUNICA_PETSC(VecAssemblyBegin(R));
  TUNICA_PETSC(VecAssemblyEnd(R));
  if (K) {
    TUNICA_PETSC(MatAssemblyBegin(K, MAT_FINAL_ASSEMBLY));
    TUNICA_PETSC(MatAssemblyEnd(K, MAT_FINAL_ASSEMBLY));
    if (!was_assembled) store_at_pattern_size(K);
  }
  int local_ok = ok ? 1 : 0, all_ok = 0;
  MPI_Allreduce(&local_ok, &all_ok, 1, MPI_INT, MPI_MIN, mesh_.comm());
  (K ? stats_.tangent_assemblies : stats_.residual_assemblies) += 1;
  (K ? stats_.tangent_elements : stats_.residual_elements) += evaluated;
  (K ? stats_.tangent_seconds : stats_.residual_seconds) += MPI_Wtime() - start;
  return all_ok == 1;
}

void Assembler::assemble_faces(const FaceKernel& kernel, const std::vector<BoundaryFace>& faces,
                               const PetscScalar* u, const PetscScalar* y, const StageCoefficients& c, double time,
                               Vec R, Mat K) const {
  FaceVector Rf;
  FaceMatrix Kf;
  for (const BoundaryFace& f : faces) {
    FaceState s;
    s.time = time;
    for (int a = 0; a < 3; ++a) {
      const int node = f.nodes[size_t(a)];
      const int lv = kDofsPerNode * mesh_.local_index(mesh_.velocity_node(node));
      s.X.col(a) = mesh_.mesh().nodes[size_t(node)];
      s.nodes[size_t(a)] = node;
      for (int i = 0; i < 3; ++i) s.u(i, a) = u[lv + i], s.v(i, a) = y[lv + i];
    }
    Rf.setZero();
    if (K) Kf.setZero();
    kernel.evaluate(s, c, Rf, K ? &Kf : nullptr);
    constrain<3>(f.nodes, Rf, K ? &Kf : nullptr);
    scatter<3>(f.nodes, Rf, K ? &Kf : nullptr, R, K);
  }
}

double Assembler::face_flux(const std::vector<BoundaryFace>& local_faces, const PetscScalar* u,
                            const PetscScalar* y) const {
  double local = 0, all = 0;
  for (const BoundaryFace& f : local_faces) {
    TriNodes x;
    Vec3 v_sum = Vec3::Zero();
    for (int a = 0; a < 3; ++a) {
      const int node = f.nodes[size_t(a)];
      const int l = kDofsPerNode * mesh_.local_index(mesh_.velocity_node(node));
      x.col(a) = mesh_.mesh().nodes[size_t(node)] + Vec3(u[l], u[l + 1], u[l + 2]);
      v_sum += Vec3(y[l], y[l + 1], y[l + 2]);
    }
    local += v_sum.dot(tri_area_normal(x)) / 3.0;  // exact for P1 v on a flat face
  }
  MPI_Allreduce(&local, &all, 1, MPI_DOUBLE, MPI_SUM, mesh_.comm());
  return all;
}

void Assembler::to_cartesian(Vec x) const {
  PetscScalar* data;
  TUNICA_PETSC(VecGetArray(x, &data));
  for (size_t i = 0; i < mesh_.owned_nodes().size(); ++i)
    if (const NodeBasis* b = constraints_.basis(mesh_.owned_nodes()[i])) {
      Eigen::Map<Eigen::Vector3d> v(data + kDofsPerNode * i);
      v = b->Q * Eigen::Vector3d(v);
    }
  TUNICA_PETSC(VecRestoreArray(x, &data));
}

void Assembler::unit_rows(Vec mask) const {
  TUNICA_PETSC(VecSet(mask, 0.0));
  PetscScalar* data;
  TUNICA_PETSC(VecGetArray(mask, &data));
  for (size_t i = 0; i < mesh_.owned_nodes().size(); ++i) {
    const int node = mesh_.owned_nodes()[i];
    const NodeBasis* b = constraints_.basis(node);
    const int n = mesh_.velocity_node(node) != node ? 3 : b ? b->n_constrained : 0;
    for (int comp = 0; comp < n; ++comp) data[kDofsPerNode * i + size_t(comp)] = 1;
  }
  TUNICA_PETSC(VecRestoreArray(mask, &data));
}

void Assembler::visit_elements(
    Vec u, Vec y, Vec ydot,
    const std::function<void(int tet, const ElementState&, const VolumeKernel&)>& visit) const {
  const GhostedRead U(u), Y(y), Ydot(ydot);
  std::optional<GhostedRead> W;
  if (mesh_velocity_) W.emplace(mesh_velocity_);
  for (int tet : mesh_.local_tets())
    if (const VolumeKernel* kernel = kernels_[size_t(mesh_.mesh().tet_region[size_t(tet)])])
      visit(tet, gather(tet, U.data(), Y.data(), Ydot.data(), W ? W->data() : nullptr), *kernel);
}

}  // namespace tunica::fem
