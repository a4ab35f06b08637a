// Small helpers around PETSc: error codes to exceptions, owning handles.
// PETSc must be initialized by the executable (tools/solve/main.cpp) or the
// test before any of these is used.
#pragma once
#include <petscksp.h>

#include <stdexcept>
#include <string>

namespace tunica::fem {

/// Throws std::runtime_error (an internal error, exit 3) naming the call.
inline void petsc_check(PetscErrorCode ierr, const char* call) {
  if (ierr) throw std::runtime_error(std::string("PETSc error ") + std::to_string(int(ierr)) + " in " + call);
}
#define TUNICA_PETSC(call) ::tunica::fem::petsc_check((call), #call)

/// Owns one PETSc object (Vec, Mat, KSP, IS, ...): destroys it at the end.
template <class T, PetscErrorCode (*Destroy)(T*)>
class PetscHandle {
 public:
  PetscHandle() = default;
  explicit PetscHandle(T obj) : obj_(obj) {}
  PetscHandle(const PetscHandle&) = delete;
  PetscHandle& operator=(const PetscHandle&) = delete;
  PetscHandle(PetscHandle&& o) noexcept : obj_(o.obj_) { o.obj_ = nullptr; }
  PetscHandle& operator=(PetscHandle&& o) noexcept {
    if (this != &o) {
      reset();
      obj_ = o.obj_;
      o.obj_ = nullptr;
    }
    return *this;
  }
  ~PetscHandle() { reset(); }
  void reset() {
    if (obj_) Destroy(&obj_);
    obj_ = nullptr;
  }
  T get() const { return obj_; }
  operator T() const { return obj_; }
  T* out() {  // for PETSc's create functions
    reset();
    return &obj_;
  }

 private:
  T obj_ = nullptr;
};

using PetscVec = PetscHandle<Vec, VecDestroy>;
using PetscMat = PetscHandle<Mat, MatDestroy>;
using PetscKsp = PetscHandle<KSP, KSPDestroy>;
using PetscIs = PetscHandle<IS, ISDestroy>;

/// Read access to the local (owned + ghost) values of a ghosted vector.
class GhostedRead {
 public:
  explicit GhostedRead(Vec v) : v_(v) {
    TUNICA_PETSC(VecGhostGetLocalForm(v_, &local_));
    TUNICA_PETSC(VecGetArrayRead(local_, &data_));
  }
  ~GhostedRead() {
    VecRestoreArrayRead(local_, &data_);
    VecGhostRestoreLocalForm(v_, &local_);
  }
  GhostedRead(const GhostedRead&) = delete;
  GhostedRead& operator=(const GhostedRead&) = delete;
  const PetscScalar* data() const { return data_; }

 private:
  Vec v_, local_ = nullptr;
  const PetscScalar* data_ = nullptr;
};

/// Copies the owners' values into the ghost slots of a ghosted vector.
inline void update_ghosts(Vec v) {
  TUNICA_PETSC(VecGhostUpdateBegin(v, INSERT_VALUES, SCATTER_FORWARD));
  TUNICA_PETSC(VecGhostUpdateEnd(v, INSERT_VALUES, SCATTER_FORWARD));
}

}  // namespace tunica::fem
