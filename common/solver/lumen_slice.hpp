// The lumen's cross-section area at planes given in case.yaml (paper Sec.
// 3.3: the area change at a slice against PC-MRI), measured on the moving
// mesh of the FSI scene each step (fsi.csv) and summed up over the last
// cycle (slices.json).
//
//   outputs:
//     slices:
//       infrarenal: {point: [0, 0, -11], normal: [0, 0, 1]}   # cm; the normal need not be unit
//
// The section is the plane's cut through the fluid region, on x = X + u,
// the part of it connected to `point` (which must lie in the lumen): found
// once on the reference mesh (the cut tetrahedra joined through their
// faces), then kept to a disc of 1.5 times its largest reach about the
// point, so that another vessel the plane crosses does not count.
#pragma once
#include <Eigen/Core>
#include <petscvec.h>

#include <string>
#include <vector>

#include "core/config.hpp"
#include "data/tet_mesh.hpp"
#include "fem/partitioned_mesh.hpp"

namespace tunica::solver {

struct SlicePlane {
  std::string name;
  Eigen::Vector3d point, normal;  ///< normal unit
  double reach = 0;               ///< the disc's radius about point (cm)
  double reference_area = 0;      ///< on the reference mesh (cm^2)
};

/// `outputs.slices` of the case (none if absent), checked against `mesh`'s
/// region `fluid`: InputError naming the key when the point is not in the
/// lumen or the normal is zero.
std::vector<SlicePlane> read_slices(const ConfigNode& outputs, const data::TetMesh& mesh, int fluid);

/// The area of the plane's cut through tetrahedron `x` (4 vertices) with
/// centroid within `reach` of `point` (0 when the plane misses it).
double cut_area(const Eigen::Vector3d (&x)[4], const SlicePlane& plane, double reach);

/// slices.json: per slice its plane, reference area and, over the steps
/// from `window_start` on (the last cycle), the smallest and largest area
/// and the relative change (max - min)/min. `areas[k]`: per slice at times[k].
void write_slice_summary(const std::string& file, const std::vector<SlicePlane>& slices,
                         const std::vector<double>& times, const std::vector<std::vector<double>>& areas,
                         double window_start);

/// Each slice's area on x = X + u (u: the displacement, block-4, ghosted;
/// pm's velocity-node numbering). Collective.
std::vector<double> slice_areas(const fem::PartitionedMesh& pm, const std::vector<SlicePlane>& slices, int fluid,
                                Vec u);

}  // namespace tunica::solver
