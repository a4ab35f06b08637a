// The case report's pictures of each stage's output (issue 29 D3), as
// scenes for io::render_surface: the lumen and the wall by their local
// radius, the mesh's boundary with its triangles and a section through it
// coloured by element quality, the centerlines by their inscribed radius,
// the fibres on the wall by their angle to the vessel's axis.
#pragma once
#include <Eigen/Core>

#include <string>

#include "data/poly_data.hpp"
#include "io/surface_render.hpp"

namespace tunica::report {

/// A stage's surface (lumen.vtp, exterior.vtp) coloured by its point array
/// `array` (grey without it), with the rims between its faces
/// (ModelFaceID: the caps' edges) drawn.
io::SurfaceScene surface_figure(const data::PolyData& surface, const std::string& array);

/// The edges between triangles of different `cell_array` values (and the
/// open edges), as segments; none without the array.
std::vector<std::array<Eigen::Vector3d, 2>> face_rims(const data::PolyData& surface, const std::string& cell_array);

/// centerlines.vtp's lines coloured by MaximumInscribedSphereRadius, with
/// `surface`'s face rims (where the vessel's caps are).
io::SurfaceScene centerline_figure(const data::PolyData& centerlines, const data::PolyData& surface);

/// The mesh's boundary (mesh-faces.vtp) coloured by FaceTag, every
/// triangle's edges drawn.
io::SurfaceScene mesh_surface_figure(const data::PolyData& faces);

/// The section of the mesh (mesh.vtu) by the plane through `point` normal
/// to `normal`, of the tetrahedra within `radius` of the point: each cut
/// tetrahedron's polygon, coloured by its smallest dihedral angle (deg),
/// its edges drawn.
io::SurfaceScene mesh_section_figure(const data::UnstructuredGrid& mesh, const Eigen::Vector3d& point,
                                     const Eigen::Vector3d& normal, double radius);

/// The wall (fibers.vtu's tetrahedra) in grey, and at about `count` of
/// its boundary nodes a short stroke along the fibre a0, coloured by its
/// angle to the local axis e_a (deg): the paper's helix angle theta.
io::SurfaceScene fiber_figure(const data::UnstructuredGrid& fibres, int count);

}  // namespace tunica::report
