// The FSI mesh the mesher builds and writes: one node numbering for both
// regions, tagged boundary faces, and what the mesher did (layers, sizes);
// the faces of the input surfaces (<surface>.faces.json) and the writers of
// mesh.msh, mesh.vtu, mesh-faces.vtp and mesh-quality.json.
#pragma once
#include <Eigen/Core>

#include <array>
#include <string>
#include <vector>

#include "mesh/mesh_forecast.hpp"

namespace tunica::mesh {

/// A face of a `<surface>.faces.json`: id (ModelFaceID), name, and for caps
/// the plane (center, unit normal) and radius.
struct SurfaceFace {
  int id = 0;
  std::string name;
  bool cap = false;
  Eigen::Vector3d center = Eigen::Vector3d::Zero(), normal = Eigen::Vector3d::Zero();
  double radius = 0;
};

/// Reads `faces_json`; throws InputError naming the file on a malformed record.
std::vector<SurfaceFace> read_faces(const std::string& faces_json);

/// The cap whose plane and disk are nearest to `p` (distance to the plane plus
/// the excess over 1.5 radii); `distance` (optional) receives that score.
size_t nearest_cap(const std::vector<SurfaceFace>& caps, const Eigen::Vector3d& p, double* distance = nullptr);

/// The mesh, with one node numbering shared by both regions.
struct FsiMesh {
  std::vector<Eigen::Vector3d> nodes;
  std::vector<std::array<int, 4>> tets;  ///< 0-based node ids, positive volume
  std::vector<int> region;               ///< per tet: 1 fluid, 2 wall
  std::vector<char> from_prism;          ///< per tet: 1 when one of the 3 tets of a split prism (boundary layer, extruded wall)
  std::vector<std::array<int, 3>> faces; ///< tagged boundary triangles
  std::vector<int> face_tag;             ///< per face: index into face_names + 1
  std::vector<std::string> face_names;   ///< inlet, outlet_<b>, interface, exterior, wall_inlet, ...
  long prisms = 0;                       ///< boundary-layer prisms before splitting
  std::vector<double> heights;           ///< layer heights used, wall first (at bl_reference_radius if bl_scaled)
  bool bl_scaled = false;                ///< heights scale with the local radius / bl_reference_radius
  double bl_reference_radius = 0;
  double size = 0, bl_thickness = 0;     ///< size: the largest element size asked for
  double min_size = 0;                   ///< the smallest
  double min_local_radius = 0, max_local_radius = 0;
  std::string radius_source;  ///< "contours" (lumen.vtp's LocalRadius) or "rays"
  int wall_elements = 0;                 ///< requested elements across the wall (0: not asked)
  std::string wall_mesh;                 ///< "layers" (extruded, wall_extrusion.hpp), "layers+bridge" (and a
                                         ///< Delaunay fill at a wall bridge, bridge_fill.hpp), "delaunay", "" (no wall)
  std::string wall_fallback;             ///< why the columns were given up, "" when they were not
  long bridge_tets = 0;                  ///< tetrahedra of the bridge fill
  int wall_layers = 0;                   ///< layers of an extruded wall
  std::string volume_mesher = "delaunay";  ///< gmsh's mesher of the Delaunay volumes (MeshOptions)
  /// A layered tissue wall (tissue_layers.hpp), empty for one layer: the
  /// layers' names and fractions from the lumen out, and per tet its layer
  /// (-1 in the fluid). Written as physical volumes wall_<name> instead of wall.
  std::vector<std::string> tissue_layers;
  std::vector<double> tissue_fractions;
  std::vector<int> tissue_layer;
  MeshForecast forecast;  ///< the counts expected from the size field, before meshing
};

/// Writers: gmsh 4.1 .msh with physical groups (volumes fluid, wall or
/// wall_<layer> per tissue layer; the surfaces of face_names); .vtu with
/// cell data Region (and TissueLayer, 0-based, -1 in the fluid); .vtp of the tagged
/// faces with cell data FaceTag (field data FaceNames); quality .json.
void write_msh(const std::string& file, const FsiMesh& mesh);
void write_vtu(const std::string& file, const FsiMesh& mesh);
void write_faces_vtp(const std::string& file, const FsiMesh& mesh);
void write_quality_json(const std::string& file, const FsiMesh& mesh);

}  // namespace tunica::mesh
