// A case as an svMultiPhysics run (issue 29 Deliver 1): `tunica-export --to
// svmultiphysics` writes a folder that svMultiPhysics reads as it is:
//
//   DIR/solver.xml                     the case's scene: fluid (rigid walls) or FSI
//   DIR/mesh/fluid, DIR/mesh/solid     SimVascular mesh-complete folders (mesh/export_simvascular.hpp)
//   DIR/mesh/solid/fibers_a0.vtu, fibers_b0.vtu   GOH fibres per wall element (cell data FIB_DIR:
//                                      the mean of fibers.h5's quadrature points, normalized)
//   DIR/<face>.flow                    each flow cap's Q(t) over the run, SimVascular's sign
//                                      (along the outward normal: an inflow is negative)
//   DIR/<face>.pressure                a pressure face's P(t) over the run
//   DIR/README.md                      what was carried over, and what could not be
//
// Carried: time step, step count, rho_inf, output interval; blood; the wall
// as svMultiPhysics' neoHookean or HGO (E and nu from K and mu; a4 = a6 =
// k1, b4 = b6 = k2, kappa); flow caps as Dirichlet parabolic profiles with
// the flux imposed; pressure, resistance (P_d = 0) and RCR outlets with
// their backflow coefficient; fixed and fixed-axial rings. What svMultiPhysics
// lacks or treats otherwise (prestress, the initial flow, a resistance's
// distal pressure or earlier values, radial lines, the full-invariant GOH
// fibre term, caps that slide in their planes) is listed in README.md, never
// dropped silently. Covered by tests/interop/test_svmultiphysics.cpp.
#pragma once
#include <string>
#include <vector>

#include "core/config.hpp"
#include "data/tet_mesh.hpp"

namespace tunica::interop {

struct SvMultiPhysicsCase {
  std::vector<std::string> files;        ///< every file written
  std::vector<std::string> not_carried;  ///< README.md's list
};

/// Writes `dir` (all or nothing) for `config` on `mesh_file` (mesh.msh of
/// the pipeline) with `fibers_file` (fibers.h5; "" for a neo-Hookean or
/// rigid wall) and, when given, a prestress that cannot be carried
/// (`prestress_file`, listed). InputError naming the key for a case
/// svMultiPhysics cannot run at all (a solid-only scene).
SvMultiPhysicsCase export_svmultiphysics(const CaseConfig& config, const std::string& mesh_file,
                                         const std::string& fibers_file, const std::string& prestress_file,
                                         const std::string& dir);

}  // namespace tunica::interop
