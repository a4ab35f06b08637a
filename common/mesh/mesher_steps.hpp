// The FSI mesher's steps, in the order build_fsi_mesh (fsi_mesher.cpp) runs
// them (docs/mesh.md): the input and the sizes, the gmsh model (classified
// surfaces, boundary layer, core, wall volume; gmsh_model.cpp), the extruded
// wall (wall_columns.cpp), the numbered and tagged mesh (face_tagging.cpp).
// Until the tetrahedra are numbered, nodes are gmsh's node tags.
#pragma once
#include <Eigen/Core>

#include <algorithm>
#include <array>
#include <map>
#include <string>
#include <vector>

#include "data/poly_data.hpp"
#include "mesh/fsi_mesh.hpp"
#include "mesh/input_surfaces.hpp"
#include "mesh/mesh_forecast.hpp"
#include "mesh/mesh_options.hpp"
#include "mesh/size_field.hpp"

namespace tunica::mesh {

using Tri = std::array<long, 3>;
inline Tri sorted(Tri t) {
  std::sort(t.begin(), t.end());
  return t;
}

/// Step 1: the checked input surfaces and their wall faces, oriented outward.
struct MesherInput {
  const data::PolyData& lumen;
  const std::vector<SurfaceFace>& lumen_faces;
  const std::string& lumen_file;
  const data::PolyData& exterior;
  const std::vector<SurfaceFace>& exterior_faces;
  const std::string& exterior_file;
  bool wall = true;  ///< false: the rigid-wall (lumen-only) mesh
  InputSurfaces surfaces;
  double sign_lumen = 1, sign_exterior = 1;  ///< -1 where a surface's normals point in
  data::PolyData lumen_wall, exterior_wall;  ///< the faces `wall`, outward (exterior: empty without a wall)
  const std::vector<SurfaceFace>& caps() const { return surfaces.caps; }
};

/// Step 2: the boundary layer's thickness and heights (uniform, or scaled by
/// the local radius) into `plan`; InputError where it leaves no core.
void plan_boundary_layer(const MeshOptions& options, const SizeField& sizes, const MesherInput& in, FsiMesh& plan);

/// The gmsh entities of the model (step 3).
struct ModelEntities {
  bool gmsh_wall = false;                       ///< the wall is a gmsh volume (Delaunay), not extruded
  std::vector<int> lumen_surfaces, exterior_surfaces;  ///< classified patches
  std::vector<std::vector<int>> lumen_rims, exterior_rims;  ///< per cap: the rim curves
  std::vector<int> layer_volumes, layer_top;    ///< the boundary layer and its top surfaces
  int core = -1, wall_volume = -1;
  std::vector<int> annular;                     ///< per cap: the wall's annular cap (gmsh wall)
};

/// Step 2b: the counts the plan will give (the wall extruded or not), from
/// the size field over the lumen wall (mesh_forecast.cpp).
MeshForecast forecast_mesh(const MesherInput& in, const SizeField& sizes, const FsiMesh& plan, bool extrude);

/// Step 3a: a fresh gmsh model of the wall faces, classified into patches,
/// with the rims of every cap; tries feature angles 40, 20, 60, 80 deg.
ModelEntities classify_surfaces(const MesherInput& in, bool gmsh_wall);
/// Step 3b: the boundary layer extruded inward, the core closed by planar
/// caps, and (gmsh wall) the annular caps and the wall volume.
void add_volumes(const MesherInput& in, const FsiMesh& plan, const std::vector<double>& radii, ModelEntities& model);
/// Step 3c: the volume meshes, sized by `sizes` (the interface at the wall's
/// size), then gmsh's optimizer over the Delaunay volumes.
void mesh_volumes(const ModelEntities& model, const SizeField& sizes, const FsiMesh& plan, int interface_algorithm);

struct RawTet {
  std::array<long, 4> n;  ///< gmsh node tags
  int region;             ///< 1 fluid, 2 wall
  bool prism;             ///< one of the 3 tets of a split prism
  int tissue_layer = -1;  ///< an extruded wall tet's tissue layer (tissue_layers.hpp); -1: none or not known
};
/// The volume elements before numbering.
struct RawMesh {
  std::map<size_t, Eigen::Vector3d> position;  ///< by node tag: gmsh's nodes and those added
  std::vector<RawTet> tets;
  std::vector<std::pair<Tri, std::string>> named_faces;  ///< faces the gmsh model lacks (extruded wall)
  long prisms = 0;
  long next_tag() const { return long(position.rbegin()->first) + 1; }
};
/// Step 3d: gmsh's tetrahedra and (split) prisms of the fluid and gmsh wall.
RawMesh collect_tets(const ModelEntities& model);

/// The centroid of a gmsh entity's nodes.
Eigen::Vector3d entity_centroid(int dim, int tag);

/// Step 4: the wall as columns over the interface (wall_extrusion.hpp), a
/// bridge between two lumens filled by Delaunay (bridge_fill.hpp). Adds to
/// `raw` and records in `result`; returns why it failed ("" when it did not:
/// after a failure `raw` is left half done, for the caller to mesh anew).
std::string add_wall_columns(const ModelEntities& model, const MesherInput& in, const SizeField& sizes, RawMesh& raw,
                             FsiMesh& result);

/// Step 5: the tetrahedra numbered and oriented, the boundary triangles
/// tagged by face name; NumericalError on a zero volume, a non-conforming
/// interface or an untagged boundary triangle.
void number_and_tag(const RawMesh& raw, const ModelEntities& model, const MesherInput& in, FsiMesh& result);

}  // namespace tunica::mesh
