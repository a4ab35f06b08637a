// The `boundary_conditions` section of case.yaml for the solid (docs/solver.md):
// one entry per face name of mesh.msh; faces not listed are traction-free.
//
//   boundary_conditions:
//     wall_inlet:  {type: fixed}
//     wall_outlet: {type: fixed_axial, radial_line: [0, 1, 0]}  # axis: the face normal
//     sym_x:       {type: fixed_axial, axis: [1, 0, 0]}
//     ends:        {type: radial_only, axis: [0, 0, 1], origin: [0, 0, 0]}
//     interface:   {type: pressure, value: 120 mmHg, ramp: 0.1 s, ramp_shape: cosine}
//     exterior:    {type: robin, stiffness: 1e5, damping: 10}   # dyn/cm^3, dyn s/cm^3
//
// fixed: v = 0; fixed_axial: v . a = 0 (the axis a given, or the normal of
// the planar face), and with `radial_line` (a direction) the face's nodes on
// that ray from its centroid move radially only (the curved-tube
// benchmark's marked line, paper Sec. 3.2: it stops the rigid motions the
// axial constraints leave free); radial_only: v parallel to the radial direction from
// the axis (a line through `origin` along `axis`; default: through the
// face's area centroid along its normal), nodes on the axis fixed (the
// curved-tube benchmark's ring constraint, paper Sec. 3.2); pressure: a
// follower pressure pushing on the face (into the body); robin: springs
// and dashpots per unit reference area. Validation: InputError naming the
// file and key, exit 1.
#pragma once
#include <Eigen/Core>

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/config.hpp"
#include "fem/assembly.hpp"
#include "fem/face_kernels.hpp"
#include "fem/nodal_constraints.hpp"
#include "data/tet_mesh.hpp"

namespace tunica::solver {

enum class BoundaryType { kTractionFree, kFixed, kFixedAxial, kRadialOnly, kPressure, kRobin };

struct BoundaryCondition {
  std::string face;
  BoundaryType type = BoundaryType::kTractionFree;
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();  ///< unit; fixed_axial, radial_only
  Eigen::Vector3d origin = Eigen::Vector3d::Zero(); ///< radial_only; fixed_axial's radial line: the face centroid
  std::vector<int> line_nodes;  ///< fixed_axial's radial line (mesh ids), empty without
  double pressure = 0;      ///< dyn/cm^2
  double ramp = 0;          ///< s; 0: applied at once
  bool cosine_ramp = false;
  double stiffness = 0, damping = 0;
};

/// Reads and checks every entry against the faces of `mesh` (axes and
/// origins not given are taken from the face geometry).
std::vector<BoundaryCondition> read_boundary_conditions(const ConfigNode& section, const data::TetMesh& mesh);

/// The nodal constraints of the fixed, fixed_axial and radial_only faces.
fem::NodalConstraints build_constraints(const std::vector<BoundaryCondition>& bcs, const data::TetMesh& mesh);

/// The face kernels of the pressure and robin faces.
struct FaceLoads {
  std::vector<std::unique_ptr<fem::FaceKernel>> kernels;
  std::vector<fem::FaceLoad> loads;  ///< kernels lent from above
};
FaceLoads build_face_loads(const std::vector<BoundaryCondition>& bcs);

/// The 3-vector `key` of `n`, given as [x, y, z] (plain numbers, CGS);
/// InputError naming the key otherwise.
Eigen::Vector3d read_vector(const ConfigNode& n, const std::string& key);

}  // namespace tunica::solver
