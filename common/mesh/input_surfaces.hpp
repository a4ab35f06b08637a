// The checks of the mesher's input surfaces (step 1 of build_fsi_mesh):
// closed, manifold, one piece, every triangle's ModelFaceID named in its
// faces file, a lumen face `wall` and caps with planes (an `inlet` among
// them), the exterior with the same caps and enclosing the lumen. Each
// failure is an InputError naming the file and the record.
#pragma once
#include <string>
#include <vector>

#include "data/poly_data.hpp"
#include "mesh/fsi_mesh.hpp"

namespace tunica::mesh {

struct InputSurfaces {
  std::vector<int> lumen_ids, exterior_ids;  ///< ModelFaceID per triangle (exterior: empty without a wall)
  const SurfaceFace* lumen_wall = nullptr;   ///< the lumen's face `wall` (in the caller's lumen_faces)
  std::vector<SurfaceFace> caps;             ///< the lumen's other faces: planar caps
};

/// The checks above; `wall` false (a rigid wall) skips the exterior.
InputSurfaces check_input_surfaces(const data::PolyData& lumen, const std::vector<SurfaceFace>& lumen_faces,
                                   const std::string& lumen_file, const data::PolyData& exterior,
                                   const std::vector<SurfaceFace>& exterior_faces, const std::string& exterior_file,
                                   bool wall);

/// The face called `name`, or null.
const SurfaceFace* find_face(const std::vector<SurfaceFace>& faces, const std::string& name);

/// The volume a closed surface encloses, signed by its orientation.
double enclosed_volume(const data::PolyData& s);

}  // namespace tunica::mesh
