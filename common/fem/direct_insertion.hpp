// Element blocks added straight into an assembled AIJ matrix's value arrays
// (issue 30, Deliver 4). MatSetValues looks up every one of an element's
// 256 entries in its row; the assembly's matrices have a fixed pattern of
// 4x4 node blocks (preallocated from the mesh graph, new nonzeros refused),
// and a node's 4 rows share one column pattern, so one search per pair of
// nodes finds where the 16 entries of their block go. Rows this rank does
// not own (elements on a partition boundary) and nodes whose rows differ
// still go through MatSetValuesBlocked (and PETSc's stash).
#pragma once
#include <petscmat.h>

#include <vector>

namespace tunica::fem {

class DirectInsertion {
 public:
  /// Takes K's arrays if K is assembled AIJ of block size 4; otherwise
  /// active() is false and nothing is taken. `first_block`: the first block
  /// row this rank owns. Nodes whose rows differ in pattern (an interface
  /// twin's unit velocity rows) keep MatSetValuesBlocked.
  DirectInsertion(Mat K, PetscInt first_block, PetscInt n_owned_blocks);
  ~DirectInsertion();
  DirectInsertion(const DirectInsertion&) = delete;
  DirectInsertion& operator=(const DirectInsertion&) = delete;

  bool active() const { return active_; }
  /// Adds the row-major (4n x 4n) block matrix Ke of the block indices
  /// `blocks` (solver ids): owned rows in place, the others by MatSetValuesBlocked.
  void add(int n, const PetscInt* blocks, const double* Ke);

 private:
  struct Part {  // the diagonal or off-diagonal SeqAIJ of this rank's rows
    Mat A = nullptr;
    const PetscInt *i = nullptr, *j = nullptr;
    PetscScalar* a = nullptr;
  };
  // Position of block column `column` (a scalar column of `part`) in block row `row`.
  PetscInt find(const Part& part, PetscInt row, PetscInt column) const;

  Mat K_;
  PetscInt first_, n_owned_;
  bool active_ = false;
  Part diag_, off_;
  const PetscInt* colmap_ = nullptr;  // off-diagonal local column -> global column
  std::vector<char> alike_;           // per owned node: its rows share one column pattern
  PetscInt n_colmap_ = 0;
};

}  // namespace tunica::fem
