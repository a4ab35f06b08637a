// HDF5 stamps every object it creates with the time of day unless told not
// to, so two runs on the same inputs would write different bytes. Every
// dataset Tunica writes is created with this property list: no times.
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

}  // namespace tunica::io
