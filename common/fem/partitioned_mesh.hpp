// The mesh distributed over MPI ranks for assembly (architecture.md 4: an existing
// partitioner, never by hand).
//
// Every rank holds the whole TetMesh. The elements are split by PETSc's
// MatPartitioning (PT-Scotch by default; -mat_partitioning_type overrides) of
// the dual graph (tetrahedra adjacent through a face, MatCreateMPIAdj). A
// node belongs to the lowest rank among its elements; nodes are renumbered
// so that each rank owns a contiguous block (rank 0's first, each block in
// mesh order): the "solver numbering" of the PETSc vectors (block size 4).
// A rank's local vectors hold its owned nodes, then the ghost nodes its
// elements touch. The matrix preallocation comes from the mesh graph.
// On one rank nothing is partitioned and the solver numbering is the mesh's.
#pragma once
#include <mpi.h>
#include <petscsys.h>

#include <array>
#include <map>
#include <string>
#include <vector>

#include "data/tet_mesh.hpp"

namespace tunica::fem {

/// A boundary triangle, its nodes ordered so that the normal
/// (x1 - x0) x (x2 - x0) points out of its tetrahedron.
struct BoundaryFace {
  std::array<int, 3> nodes;
  int tet = -1;
};

class PartitionedMesh {
 public:
  /// Collective over `comm`. `mesh` is lent and must outlive this object.
  /// `velocity_node` (optional, per node): the node whose velocity and
  /// displacement a node shares (an interface twin's fluid-side original,
  /// fem/interface_split.hpp; itself otherwise). Tied nodes count as
  /// neighbours for the partition, the ghosts and the preallocation.
  PartitionedMesh(const data::TetMesh& mesh, MPI_Comm comm, std::vector<int> velocity_node = {});

  const data::TetMesh& mesh() const { return *mesh_; }
  MPI_Comm comm() const { return comm_; }
  int rank() const { return rank_; }
  int n_ranks() const { return n_ranks_; }

  int n_nodes() const { return int(mesh_->nodes.size()); }
  int n_tets() const { return int(mesh_->tets.size()); }
  /// Tetrahedra assembled by this rank (mesh ids, ascending).
  const std::vector<int>& local_tets() const { return local_tets_; }
  int tet_owner(int tet) const { return tet_owner_[size_t(tet)]; }

  /// Owned nodes: solver ids [first_owned, first_owned + n_owned).
  PetscInt n_owned() const { return n_owned_; }
  PetscInt first_owned() const { return first_owned_; }
  /// Mesh id of the owned node at local index i < n_owned (solver order).
  const std::vector<int>& owned_nodes() const { return owned_nodes_; }
  /// Solver ids of the ghost nodes, in local order after the owned ones.
  const std::vector<PetscInt>& ghost_solver_ids() const { return ghost_solver_ids_; }
  /// Per mesh node: its solver id.
  PetscInt solver_id(int node) const { return solver_id_[size_t(node)]; }
  /// Per mesh node: its index in this rank's local (owned + ghost) vectors,
  /// -1 if this rank's elements do not touch it.
  int local_index(int node) const { return local_index_[size_t(node)]; }
  bool owns(int node) const { return node_owner_[size_t(node)] == rank_; }
  /// The node carrying `node`'s velocity and displacement (itself unless tied).
  int velocity_node(int node) const { return velocity_node_[size_t(node)]; }
  bool has_ties() const { return has_ties_; }

  /// Per owned node (solver order): numbers of neighbouring nodes (itself
  /// included) owned by this rank and by others, for block preallocation.
  const std::vector<PetscInt>& diagonal_counts() const { return d_nnz_; }
  const std::vector<PetscInt>& off_diagonal_counts() const { return o_nnz_; }

  /// The faces of a physical surface, oriented outward; all of them, or
  /// those whose tetrahedron this rank assembles.
  const std::vector<BoundaryFace>& faces(const std::string& name) const;
  std::vector<BoundaryFace> local_faces(const std::string& name) const;

 private:
  void partition_elements();
  void number_nodes();
  void count_neighbours();
  void orient_faces();

  const data::TetMesh* mesh_;
  MPI_Comm comm_;
  int rank_ = 0, n_ranks_ = 1;
  std::vector<int> tet_owner_, local_tets_, node_owner_, owned_nodes_, local_index_, velocity_node_;
  bool has_ties_ = false;
  std::vector<PetscInt> solver_id_, ghost_solver_ids_, d_nnz_, o_nnz_;
  PetscInt n_owned_ = 0, first_owned_ = 0;
  std::map<std::string, std::vector<BoundaryFace>> faces_;
};

}  // namespace tunica::fem
