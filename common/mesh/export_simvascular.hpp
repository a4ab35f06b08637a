// --export-simvascular DIR: the fluid and the wall volumes of an FsiMesh as
// SimVascular "mesh-complete" folders, the form svMultiPhysics (svFSI) reads
// through <Mesh_file_path> and <Face_file_path> (docs/mesh-quality.md):
//
//   DIR/fluid/mesh-complete.mesh.vtu        tetrahedra of region 1
//   DIR/fluid/mesh-complete.exterior.vtp    every boundary triangle of it
//   DIR/fluid/walls_combined.vtp            the lumen wall (= mesh-surfaces/wall.vtp)
//   DIR/fluid/mesh-surfaces/inlet.vtp, outlet_<b>.vtp, wall.vtp
//   DIR/solid/mesh-complete.mesh.vtu        tetrahedra of region 2 (absent when lumen-only)
//   DIR/solid/mesh-complete.exterior.vtp
//   DIR/solid/mesh-surfaces/wall_inner.vtp (interface), wall_outer.vtp
//                           (exterior), wall_inlet.vtp, wall_outlet_<b>.vtp
//
// Each volume is numbered on its own: its nodes compactly (in the order of
// the FsiMesh node ids), point data GlobalNodeID 1..N (Int32), cell data
// GlobalElementID 1..M (Int32, in FsiMesh tet order) and ModelRegionID (1
// fluid, 2 solid). Each surface keeps only its own points, with point data
// GlobalNodeID (the volume's ids) and cell data GlobalElementID (the volume
// element the triangle is a face of) and ModelFaceID (the FsiMesh face tag),
// triangles oriented with the normal pointing out of that element.
// Tetrahedra keep the FsiMesh orientation (positive volume, VTK's
// convention); svMultiPhysics' check_tet_conn reorders them on reading.
#pragma once
#include <string>
#include <vector>

#include "core/atomic_output.hpp"
#include "mesh/fsi_mesh.hpp"
#include "mesh/tet_primitives.hpp"

namespace tunica::mesh {

/// File name (without .vtp) in mesh-surfaces of FsiMesh face `name` seen
/// from `region` (1 fluid, 2 wall): fluid interface -> "wall"; wall
/// interface -> "wall_inner", exterior -> "wall_outer"; every other name
/// (inlet, outlet_<b>, wall_inlet, wall_outlet_<b>) unchanged. The names of
/// the two folders never coincide (svMultiPhysics wants unique face names).
std::string simvascular_face_name(const std::string& name, int region);

/// Writes the folders under `dir`, registering every file with `out` (the
/// caller commits, so the export is all or nothing with the other outputs).
/// Returns the final paths. Throws NumericalError if a boundary triangle of
/// a volume carries no face tag or a tagged triangle is no face of it.
std::vector<std::string> export_simvascular(const FsiMesh& mesh, const std::string& dir, OutputSet& out);

/// The same with its own OutputSet, committed at the end.
std::vector<std::string> export_simvascular(const FsiMesh& mesh, const std::string& dir);

}  // namespace tunica::mesh
