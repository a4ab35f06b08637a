// The internal Voronoi diagram of a closed surface (Piccinelli et al. 2009,
// as in VMTK): the Delaunay tetrahedralization of the surface points, the
// tetrahedra whose circumcentre lies inside the surface, their circumcentres
// (Voronoi vertices) with the circumradius as the radius of the maximal
// inscribed sphere, and the dual edges joining adjacent kept tetrahedra.
// CGAL stays inside voronoi.cpp (slow to compile).
#pragma once
#include <Eigen/Core>

#include <array>
#include <vector>

#include "data/poly_data.hpp"

namespace tunica::centerline {

struct VoronoiDiagram {
  std::vector<Eigen::Vector3d> vertices;  // circumcentres inside the surface
  std::vector<double> radii;              // circumradii (MaximumInscribedSphereRadius)
  std::vector<std::array<int, 2>> edges;  // dual edges: tetrahedra sharing a facet
};

/// `surface` must be a closed triangle mesh (checked by the caller).
VoronoiDiagram internal_voronoi(const data::PolyData& surface);

}  // namespace tunica::centerline
