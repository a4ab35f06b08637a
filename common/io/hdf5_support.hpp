// What every HDF5 writer and reader of Tunica's shares. HDF5 stamps every
// object it creates with the time of day unless told not to, so two runs on
// the same inputs would write different bytes: every dataset Tunica writes
// is created with UntimedDatasetPlist. Tunica reports HDF5 failures itself
// (the file and the dataset): HDF5's own error stack is silenced meanwhile.
#pragma once
#include <hdf5.h>

namespace tunica::io {

/// A dataset creation property list without object times (closed with it).
class UntimedDatasetPlist {
 public:
  UntimedDatasetPlist() : id(H5Pcreate(H5P_DATASET_CREATE)) { H5Pset_obj_track_times(id, 0); }
  ~UntimedDatasetPlist() { H5Pclose(id); }
  UntimedDatasetPlist(const UntimedDatasetPlist&) = delete;
  UntimedDatasetPlist& operator=(const UntimedDatasetPlist&) = delete;
  const hid_t id;
};

/// An HDF5 handle closed on scope exit by its close function
/// (`H5Handle f{H5Fopen(...), H5Fclose};`); a negative id is left alone.
struct H5Handle {
  hid_t id;
  herr_t (*close)(hid_t);
  ~H5Handle() {
    if (id >= 0) close(id);
  }
};

/// HDF5's automatic error printing off for the object's lifetime.
class QuietHdf5 {
 public:
  QuietHdf5() {
    H5Eget_auto2(H5E_DEFAULT, &func_, &data_);
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  }
  ~QuietHdf5() { H5Eset_auto2(H5E_DEFAULT, func_, data_); }
  QuietHdf5(const QuietHdf5&) = delete;
  QuietHdf5& operator=(const QuietHdf5&) = delete;

 private:
  H5E_auto2_t func_ = nullptr;
  void* data_ = nullptr;
};

}  // namespace tunica::io
