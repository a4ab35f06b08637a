#include "fem/direct_insertion.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "fem/element_kernel.hpp"
#include "fem/petsc.hpp"

namespace tunica::fem {

namespace {

// Marks (0) the nodes whose kDofsPerNode rows of a CSR (i, j) differ in columns.
void mark_unlike_rows(const PetscInt* i, const PetscInt* j, PetscInt n_rows, std::vector<char>& alike) {
  for (PetscInt r = 0; r + kDofsPerNode <= n_rows; r += kDofsPerNode)
    for (PetscInt c = 1; c < kDofsPerNode; ++c)
      if (i[r + c + 1] - i[r + c] != i[r + 1] - i[r] || !std::equal(j + i[r], j + i[r + 1], j + i[r + c]))
        alike[size_t(r / kDofsPerNode)] = 0;
}

}  // namespace

DirectInsertion::DirectInsertion(Mat K, PetscInt first_block, PetscInt n_owned_blocks)
    : K_(K), first_(first_block), n_owned_(n_owned_blocks) {
  PetscBool assembled = PETSC_FALSE, seq = PETSC_FALSE, mpi = PETSC_FALSE;
  PetscInt bs = 0;
  TUNICA_PETSC(MatAssembled(K, &assembled));
  TUNICA_PETSC(MatGetBlockSize(K, &bs));
  TUNICA_PETSC(PetscObjectTypeCompare(reinterpret_cast<PetscObject>(K), MATSEQAIJ, &seq));
  TUNICA_PETSC(PetscObjectTypeCompare(reinterpret_cast<PetscObject>(K), MATMPIAIJ, &mpi));
  if (!assembled || bs != kDofsPerNode || !(seq || mpi)) return;
  if (seq) {
    diag_.A = K;
  } else {
    TUNICA_PETSC(MatMPIAIJGetSeqAIJ(K, &diag_.A, &off_.A, &colmap_));
    TUNICA_PETSC(MatGetSize(off_.A, nullptr, &n_colmap_));
  }
  for (Part* p : {&diag_, &off_}) {
    if (!p->A) continue;
    PetscInt n = 0;
    PetscBool done = PETSC_FALSE;
    TUNICA_PETSC(MatGetRowIJ(p->A, 0, PETSC_FALSE, PETSC_FALSE, &n, &p->i, &p->j, &done));
    if (!done || n != kDofsPerNode * n_owned_) {
      if (done) TUNICA_PETSC(MatRestoreRowIJ(p->A, 0, PETSC_FALSE, PETSC_FALSE, &n, &p->i, &p->j, &done));
      p->i = p->j = nullptr;
      return;  // the destructor gives back what was taken
    }
    TUNICA_PETSC(MatSeqAIJGetArray(p->A, &p->a));
  }
  alike_.assign(size_t(n_owned_), 1);
  for (const Part* p : {&diag_, &off_})
    if (p->A) mark_unlike_rows(p->i, p->j, kDofsPerNode * n_owned_, alike_);
  active_ = true;
}

DirectInsertion::~DirectInsertion() {
  for (Part* p : {&diag_, &off_}) {
    if (p->a) MatSeqAIJRestoreArray(p->A, &p->a);
    if (p->i) {
      PetscInt n = 0;
      PetscBool done = PETSC_FALSE;
      MatRestoreRowIJ(p->A, 0, PETSC_FALSE, PETSC_FALSE, &n, &p->i, &p->j, &done);
    }
  }
}

PetscInt DirectInsertion::find(const Part& part, PetscInt row, PetscInt column) const {
  const PetscInt* begin = part.j + part.i[kDofsPerNode * row];
  const PetscInt* end = part.j + part.i[kDofsPerNode * row + 1];
  const PetscInt* at = std::lower_bound(begin, end, column);
  if (at == end || *at != column)
    throw std::logic_error("DirectInsertion: block column " + std::to_string(column) + " not in row " +
                           std::to_string(row) + " of the preallocated pattern");
  return PetscInt(at - begin);
}

void DirectInsertion::add(int n, const PetscInt* blocks, const double* Ke) {
  const int width = kDofsPerNode * n;  // Ke's row length
  for (int A = 0; A < n; ++A) {
    const double* rows = Ke + size_t(kDofsPerNode * A) * size_t(width);
    const PetscInt row = blocks[A] - first_;
    if (row < 0 || row >= n_owned_ || !alike_[size_t(row)]) {  // another rank's row (the stash), or unlike rows
      TUNICA_PETSC(MatSetValuesBlocked(K_, 1, &blocks[A], n, blocks, rows, ADD_VALUES));
      continue;
    }
    for (int B = 0; B < n; ++B) {
      const PetscInt column = blocks[B] - first_;
      const bool own = column >= 0 && column < n_owned_;
      const Part& part = own ? diag_ : off_;
      PetscInt local = kDofsPerNode * column;
      if (!own) {
        const PetscInt global = kDofsPerNode * blocks[B];
        const PetscInt* at = std::lower_bound(colmap_, colmap_ + n_colmap_, global);
        if (at == colmap_ + n_colmap_ || *at != global)
          throw std::logic_error("DirectInsertion: column " + std::to_string(global) + " not in the off-diagonal part");
        local = PetscInt(at - colmap_);
      }
      const PetscInt offset = find(part, row, local);
      for (int c = 0; c < kDofsPerNode; ++c) {
        PetscScalar* dst = part.a + part.i[kDofsPerNode * row + c] + offset;
        const double* src = rows + size_t(c) * size_t(width) + size_t(kDofsPerNode * B);
        for (int k = 0; k < kDofsPerNode; ++k) dst[k] += src[k];
      }
    }
  }
}

}  // namespace tunica::fem
