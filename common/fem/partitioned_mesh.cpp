#include "fem/partitioned_mesh.hpp"

#include <Eigen/Geometry>
#include <petscmat.h>

#include <algorithm>
#include <numeric>
#include <set>
#include <stdexcept>

#include "fem/petsc.hpp"

namespace tunica::fem {

namespace {

using FaceKey = std::array<int, 3>;

FaceKey sorted_key(int a, int b, int c) {
  FaceKey k{a, b, c};
  std::sort(k.begin(), k.end());
  return k;
}

// Every face of every tetrahedron, sorted by its node set: a face shared by
// two tetrahedra appears twice in a row.
struct TetFace {
  FaceKey key;
  int tet, opposite;  // the tetrahedron and its node off the face
  bool operator<(const TetFace& o) const { return key < o.key || (key == o.key && tet < o.tet); }
};

// With `through` (per node), faces are keyed by those nodes instead: tied
// twins then join the elements of both sides of the interface.
std::vector<TetFace> tet_faces(const data::TetMesh& mesh, const std::vector<int>* through = nullptr) {
  std::vector<TetFace> f;
  f.reserve(4 * mesh.tets.size());
  for (size_t e = 0; e < mesh.tets.size(); ++e) {
    std::array<int, 4> t = mesh.tets[e];
    if (through)
      for (int& v : t) v = (*through)[size_t(v)];
    for (int skip = 0; skip < 4; ++skip) {
      int n[3], k = 0;
      for (int v = 0; v < 4; ++v)
        if (v != skip) n[k++] = t[size_t(v)];
      f.push_back({sorted_key(n[0], n[1], n[2]), int(e), t[size_t(skip)]});
    }
  }
  std::sort(f.begin(), f.end());
  return f;
}

}  // namespace

PartitionedMesh::PartitionedMesh(const data::TetMesh& mesh, MPI_Comm comm, std::vector<int> velocity_node)
    : mesh_(&mesh), comm_(comm), velocity_node_(std::move(velocity_node)) {
  if (velocity_node_.empty()) {
    velocity_node_.resize(mesh.nodes.size());
    std::iota(velocity_node_.begin(), velocity_node_.end(), 0);
  }
  if (velocity_node_.size() != mesh.nodes.size()) throw std::logic_error("velocity_node: one entry per node");
  for (size_t v = 0; v < velocity_node_.size(); ++v) has_ties_ = has_ties_ || velocity_node_[v] != int(v);
  MPI_Comm_rank(comm_, &rank_);
  MPI_Comm_size(comm_, &n_ranks_);
  partition_elements();
  number_nodes();
  count_neighbours();
  orient_faces();
}

// The dual graph rows of this rank's initial block go to MatPartitioning;
// every rank then learns every element's part.
void PartitionedMesh::partition_elements() {
  const int n = n_tets();
  tet_owner_.assign(size_t(n), 0);
  if (n_ranks_ > 1) {
    const std::vector<TetFace> faces = tet_faces(*mesh_, &velocity_node_);
    std::vector<std::vector<int>> neighbours(static_cast<size_t>(n));
    for (size_t i = 0; i + 1 < faces.size(); ++i)
      if (faces[i].key == faces[i + 1].key) {
        neighbours[size_t(faces[i].tet)].push_back(faces[i + 1].tet);
        neighbours[size_t(faces[i + 1].tet)].push_back(faces[i].tet);
      }
    const PetscInt begin = PetscInt(std::int64_t(n) * rank_ / n_ranks_);
    const PetscInt end = PetscInt(std::int64_t(n) * (rank_ + 1) / n_ranks_);
    PetscInt nnz = 0;
    for (PetscInt e = begin; e < end; ++e) nnz += PetscInt(neighbours[size_t(e)].size());
    PetscInt *ia, *ja;  // owned by the MPIAdj matrix from here on
    TUNICA_PETSC(PetscMalloc1(end - begin + 1, &ia));
    TUNICA_PETSC(PetscMalloc1(std::max<PetscInt>(nnz, 1), &ja));
    ia[0] = 0;
    for (PetscInt e = begin; e < end; ++e) {
      auto& nb = neighbours[size_t(e)];
      std::sort(nb.begin(), nb.end());
      PetscInt k = ia[e - begin];
      for (int m : nb) ja[k++] = m;
      ia[e - begin + 1] = k;
    }
    PetscMat adjacency;
    TUNICA_PETSC(MatCreateMPIAdj(comm_, end - begin, n, ia, ja, nullptr, adjacency.out()));
    MatPartitioning part;
    TUNICA_PETSC(MatPartitioningCreate(comm_, &part));
    TUNICA_PETSC(MatPartitioningSetAdjacency(part, adjacency));
    TUNICA_PETSC(MatPartitioningSetNParts(part, n_ranks_));
    TUNICA_PETSC(MatPartitioningSetType(part, MATPARTITIONINGPTSCOTCH));
    TUNICA_PETSC(MatPartitioningSetFromOptions(part));
    PetscIs local_parts, all_parts;
    TUNICA_PETSC(MatPartitioningApply(part, local_parts.out()));
    TUNICA_PETSC(MatPartitioningDestroy(&part));
    TUNICA_PETSC(ISAllGather(local_parts, all_parts.out()));
    const PetscInt* idx;
    TUNICA_PETSC(ISGetIndices(all_parts, &idx));
    for (int e = 0; e < n; ++e) tet_owner_[size_t(e)] = int(idx[e]);
    TUNICA_PETSC(ISRestoreIndices(all_parts, &idx));
  }
  for (int e = 0; e < n; ++e)
    if (tet_owner_[size_t(e)] == rank_) local_tets_.push_back(e);
}

void PartitionedMesh::number_nodes() {
  const int n = n_nodes();
  node_owner_.assign(size_t(n), n_ranks_);
  for (int e = 0; e < n_tets(); ++e)
    for (int v : mesh_->tets[size_t(e)]) node_owner_[size_t(v)] = std::min(node_owner_[size_t(v)], tet_owner_[size_t(e)]);
  std::vector<PetscInt> count(size_t(n_ranks_) + 1, 0);
  for (int v = 0; v < n; ++v) ++count[size_t(node_owner_[size_t(v)]) + 1];
  std::partial_sum(count.begin(), count.end(), count.begin());  // first solver id per rank
  first_owned_ = count[size_t(rank_)];
  n_owned_ = count[size_t(rank_) + 1] - first_owned_;
  solver_id_.assign(size_t(n), -1);
  std::vector<PetscInt> next(count.begin(), count.end() - 1);
  local_index_.assign(size_t(n), -1);
  for (int v = 0; v < n; ++v) {
    const int owner = node_owner_[size_t(v)];
    solver_id_[size_t(v)] = next[size_t(owner)]++;
    if (owner == rank_) {
      local_index_[size_t(v)] = int(owned_nodes_.size());
      owned_nodes_.push_back(v);
    }
  }
  std::set<int> ghosts;
  for (int e : local_tets_)
    for (int v : mesh_->tets[size_t(e)])
      for (int w : {v, velocity_node_[size_t(v)]})
        if (node_owner_[size_t(w)] != rank_) ghosts.insert(w);
  for (int v : ghosts) {
    local_index_[size_t(v)] = int(n_owned_) + int(ghost_solver_ids_.size());
    ghost_solver_ids_.push_back(solver_id_[size_t(v)]);
  }
}

void PartitionedMesh::count_neighbours() {
  std::vector<std::vector<int>> node_tets(static_cast<size_t>(n_nodes()));
  // A node's rows also receive the elements of its twins (their velocity
  // rows are its own), and couple to the velocity nodes of every node.
  for (int e = 0; e < n_tets(); ++e)
    for (int v : mesh_->tets[size_t(e)]) {
      if (node_owner_[size_t(v)] == rank_) node_tets[size_t(v)].push_back(e);
      const int w = velocity_node_[size_t(v)];
      if (w != v && node_owner_[size_t(w)] == rank_) node_tets[size_t(w)].push_back(e);
    }
  d_nnz_.assign(size_t(n_owned_), 0);
  o_nnz_.assign(size_t(n_owned_), 0);
  std::vector<int> nb;
  for (size_t i = 0; i < owned_nodes_.size(); ++i) {
    nb.clear();
    for (int e : node_tets[size_t(owned_nodes_[i])])
      for (int v : mesh_->tets[size_t(e)]) nb.push_back(v), nb.push_back(velocity_node_[size_t(v)]);
    std::sort(nb.begin(), nb.end());
    nb.erase(std::unique(nb.begin(), nb.end()), nb.end());
    for (int v : nb) ++(node_owner_[size_t(v)] == rank_ ? d_nnz_[i] : o_nnz_[i]);
  }
}

void PartitionedMesh::orient_faces() {
  const std::vector<TetFace> all = tet_faces(*mesh_);
  for (const auto& [name, triangles] : mesh_->faces) {
    auto& out = faces_[name];
    out.reserve(triangles.size());
    for (const auto& t : triangles) {
      const FaceKey key = sorted_key(t[0], t[1], t[2]);
      auto it = std::lower_bound(all.begin(), all.end(), TetFace{key, -1, -1});
      if (it == all.end() || it->key != key)  // read_msh guarantees it
        throw std::logic_error("face of " + name + " is not a face of a tetrahedron");
      const auto& X = mesh_->nodes;
      const Eigen::Vector3d n = (X[size_t(t[1])] - X[size_t(t[0])]).cross(X[size_t(t[2])] - X[size_t(t[0])]);
      BoundaryFace f{t, it->tet};
      if (n.dot(X[size_t(it->opposite)] - X[size_t(t[0])]) > 0) std::swap(f.nodes[1], f.nodes[2]);
      out.push_back(f);
    }
  }
}

const std::vector<BoundaryFace>& PartitionedMesh::faces(const std::string& name) const {
  static const std::vector<BoundaryFace> none;
  auto it = faces_.find(name);
  return it == faces_.end() ? none : it->second;
}

std::vector<BoundaryFace> PartitionedMesh::local_faces(const std::string& name) const {
  std::vector<BoundaryFace> mine;
  for (const auto& f : faces(name))
    if (tet_owner_[size_t(f.tet)] == rank_) mine.push_back(f);
  return mine;
}

}  // namespace tunica::fem
