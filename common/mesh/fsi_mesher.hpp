// FSI mesher (paper Sec. 2.1.2 "Volumetric mesh generation", issue 4):
// boundary layer extruded inward from the lumen surface, planar caps closing
// the core, lumen volume mesh, planar annular caps between the lumen and
// exterior rims, and the wall volume meshed against the fixed lumen surface
// mesh, in one gmsh model so that both volumes share the interface nodes.
// Linear tetrahedra only: the boundary-layer prisms are split by the
// lowest-node-number diagonal rule, so neighbours split shared quads alike.
#pragma once
#include <stdexcept>
#include <string>
#include <vector>

#include "data/poly_data.hpp"
#include "mesh/fsi_mesh.hpp"
#include "mesh/mesh_options.hpp"
#include "mesh/size_field.hpp"
#include "mesh/tet_primitives.hpp"

namespace tunica::mesh {

/// The columns across the wall failed and options.restart_for_delaunay_wall
/// asked for no second mesh in this process; what() says why.
struct WallColumnsFailed : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// Runs the mesher. `exterior` is ignored with options.lumen_only.
/// Throws InputError (bad surfaces, naming the file and face) or
/// NumericalError (gmsh failure, inverted element).
FsiMesh build_fsi_mesh(const data::PolyData& lumen, const std::vector<SurfaceFace>& lumen_faces,
                       const std::string& lumen_file, const data::PolyData& exterior,
                       const std::vector<SurfaceFace>& exterior_faces,
                       const std::string& exterior_file, const MeshOptions& options);

}  // namespace tunica::mesh
