// FSI mesher (paper Sec. 2.1.2 "Volumetric mesh generation", issue 4):
// boundary layer extruded inward from the lumen surface, planar caps closing
// the core, lumen volume mesh, planar annular caps between the lumen and
// exterior rims, and the wall volume meshed against the fixed lumen surface
// mesh, in one gmsh model so that both volumes share the interface nodes.
// Linear tetrahedra only: the boundary-layer prisms are split by the
// lowest-node-number diagonal rule, so neighbours split shared quads alike.
#pragma once
#include <Eigen/Core>

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "core/config.hpp"
#include "io/vtk_io.hpp"
#include "mesh/size_field.hpp"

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

struct MeshOptions {
  double size = 0;            ///< element size, cm; <= 0: relative_size x the local radius
  double relative_size = 0.2; ///< fluid element size / local radius (when size <= 0)
  double min_size = 0, max_size = 0;  ///< > 0: the relative size clamped to these (cm)
  double wall_elements = 0;   ///< > 0: elements across the wall thickness (extruded wall layers; 0: automatic)
  int layers = 3;           ///< boundary layers
  double ratio = 0.75;      ///< each layer, toward the wall, is `ratio` times the one inside it
  double bl_thickness = 0;  ///< total boundary-layer thickness, cm (uniform); <= 0: bl_relative x the local radius
  double bl_relative = 0;   ///< <= 0: max(0.15, enough for h_1 >= 0.2 x the element size)
  bool lumen_only = false;  ///< rigid wall: fluid only, no wall.* groups
  std::int64_t max_memory = 0;  ///< bytes; past it the mesher stops, exit 2 (0: 80 % of the machine's)
};

/// The `mesh` section of case.yaml (keys size, layers, ratio, bl_thickness,
/// wall_elements; each may be a map over levels). InputError names the key.
MeshOptions read_mesh_options(const ConfigNode& mesh);

/// Heights of the layers from the wall inward: h_1 (at the wall) ... h_n,
/// h_{k} = ratio * h_{k+1}, summing to `thickness`.
std::vector<double> layer_heights(int layers, double ratio, double thickness);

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
  double wall_elements = 0;              ///< requested elements across the wall (0: not asked)
  std::string wall_mesh;                 ///< "layers" (extruded, wall_extrusion.hpp), "layers+bridge" (and a
                                         ///< Delaunay fill at a wall bridge, bridge_fill.hpp), "delaunay", "" (no wall)
  long bridge_tets = 0;                  ///< tetrahedra of the bridge fill
  int wall_layers = 0;                   ///< layers of an extruded wall
};

/// Runs the mesher. `exterior` is ignored with options.lumen_only.
/// Throws InputError (bad surfaces, naming the file and face) or
/// NumericalError (gmsh failure, inverted element).
FsiMesh build_fsi_mesh(const data::PolyData& lumen, const std::vector<SurfaceFace>& lumen_faces,
                       const std::string& lumen_file, const data::PolyData& exterior,
                       const std::vector<SurfaceFace>& exterior_faces,
                       const std::string& exterior_file, const MeshOptions& options);

/// Writers: gmsh 4.1 .msh with physical groups (volumes fluid, wall; the
/// surfaces of face_names); .vtu with cell data Region; .vtp of the tagged
/// faces with cell data FaceTag (field data FaceNames); quality .json.
void write_msh(const std::string& file, const FsiMesh& mesh);
void write_vtu(const std::string& file, const FsiMesh& mesh);
void write_faces_vtp(const std::string& file, const FsiMesh& mesh);
void write_quality_json(const std::string& file, const FsiMesh& mesh);

/// Smallest of the six dihedral angles of a tet, degrees.
double min_dihedral_deg(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c,
                        const Eigen::Vector3d& d);
/// min_dihedral_deg of tet (a, b, c, d) if its volume is positive, else -1:
/// the quality a local mesh change may not lower.
double oriented_min_dihedral_deg(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c,
                                 const Eigen::Vector3d& d);

/// Splits prism (a,b,c bottom; d,e,f top, d over a) into 3 tets whose quad
/// faces are cut by the diagonal through their lowest node id.
std::array<std::array<long, 4>, 3> split_prism(const std::array<long, 6>& p);

/// Quad (p, q, r, s), in cyclic order, cut by the diagonal through its
/// lowest node: the cut split_prism makes of a prism's quad faces.
std::array<std::array<long, 3>, 2> split_quad(const std::array<long, 4>& q);

/// The cap whose plane and disk are nearest to `p` (distance to the plane plus
/// the excess over 1.5 radii); `distance` (optional) receives that score.
size_t nearest_cap(const std::vector<SurfaceFace>& caps, const Eigen::Vector3d& p, double* distance = nullptr);

}  // namespace tunica::mesh
