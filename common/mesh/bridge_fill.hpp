// The wall at a bridge between two lumens (a bifurcation's divider), where
// the columns of wall_extrusion.hpp cannot go: the region they leave is
// closed on the exterior and meshed by Delaunay, so the wall is columns
// everywhere else and still conforms to the fixed interface mesh.
//
// The region's shell comes from the extrusion (its interface triangles and
// the columns' lateral faces); its open rims run along the column tops on the
// exterior. The exterior the columns leave is taken from the input exterior
// surface (its triangles farther than half a rim edge from every column
// top), each rim is zipped to the piece's rim beside it, and the new faces are
// evened out by CGAL's isotropic remeshing (the shell kept) and projected back
// onto the exterior. Gmsh's HXT then meshes the closed shell, its triangles
// kept as they are.
#pragma once
#include <Eigen/Core>

#include <array>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "data/poly_data.hpp"

namespace tunica::mesh {

struct BridgeFillInput {
  std::vector<std::array<long, 3>> shell;      ///< node tags; normals into the region; open along the exterior
  const std::map<size_t, Eigen::Vector3d>* position = nullptr;  ///< xyz of every shell node tag
  std::vector<std::array<long, 3>> tops;       ///< the columns' top triangles (on the exterior)
  const data::PolyData* exterior = nullptr;      ///< exterior wall faces, normals out of the wall
  std::function<double(const Eigen::Vector3d&)> size;  ///< element size in the region
  long first_tag = 0;                          ///< ids of new nodes start here
};

struct BridgeFill {
  std::vector<long> new_tags;                  ///< nodes added (on the exterior patches and inside)
  std::vector<Eigen::Vector3d> new_xyz;
  std::vector<std::array<long, 4>> tets;       ///< orientation not normalized
  std::vector<std::array<long, 3>> exterior;   ///< the patches' triangles
  int rims = 0;                                ///< open rims closed (one per patch)
  std::string failure;                         ///< empty when the fill is valid
};

/// Needs an initialized gmsh; leaves the current gmsh model as it was.
BridgeFill fill_bridge(const BridgeFillInput& in);

}  // namespace tunica::mesh
