// What a mesh will be before gmsh makes it (issue 29, Deliver 4): its counts
// from the size field, and from them the expected time of each of the
// mesher's steps, so that a long run shows the time left.
#pragma once
#include <string>
#include <utility>
#include <vector>

namespace tunica::mesh {

/// The mesher's steps by name, as its log shows them (mesh-log.json).
namespace steps {
inline constexpr const char* read = "read the surfaces";
inline constexpr const char* checks = "checks of the input surfaces";
inline constexpr const char* size_field = "size field (local radius, wall thickness)";
inline constexpr const char* classification = "surface classification (gmsh)";
inline constexpr const char* volumes = "boundary layer, core and volume meshes (gmsh)";
inline constexpr const char* columns = "wall columns";
inline constexpr const char* tags = "tetrahedra and face tags";
inline constexpr const char* quality = "elements across the wall, node relocation";
inline constexpr const char* tissue_layers = "tissue layers";
inline constexpr const char* write = "write the mesh";
}  // namespace steps

/// Expected counts: the lumen wall at the interface size, the boundary
/// layer's split prisms, the Delaunay core and the wall.
struct MeshForecast {
  long lumen_triangles = 0, exterior_triangles = 0;  ///< of the surfaces read
  double interface_triangles = 0;   ///< the lumen wall meshed at the interface size
  double fluid_tetrahedra = 0;      ///< layer and core
  double wall_tetrahedra = 0;       ///< extruded columns or Delaunay
  bool extruded_wall = false;       ///< the wall as columns (the step "wall columns")
};

/// The mesher's steps with their expected seconds on the reference machine
/// (2 cores; bench/mesh-cost.sh measured the rates): the StepLog scales them
/// by how fast this machine ran the steps before.
std::vector<std::pair<std::string, double>> forecast_step_seconds(const MeshForecast& forecast);

}  // namespace tunica::mesh
