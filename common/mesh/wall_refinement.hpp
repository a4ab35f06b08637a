// Elements across the wall, made good by edge bisection: where the ray of an
// interface node (its outward lumen normal, as mesh-quality.json measures
// it) crosses fewer than the requested n wall tets, one of the tets it
// crosses is cut in two by bisecting an edge from the feature the ray enters
// it by to the feature it leaves it by (say entry face abc, exit face bcd:
// edge ad). The two halves hold the entry and the exit: the ray crosses one
// tet more. Every tet around the edge is cut with it, and a tagged triangle
// on it too (an exterior or wall-cap triangle, the new node on its chord), so
// the mesh stays conforming and its surfaces stay where they were. An edge of
// the interface is never cut (the lumen surface mesh is fixed, and shared
// with the fluid).
//
// Why: a Delaunay wall, and the Delaunay fill of a wall bridge, are sized
// for n elements across, but where the wall is thinner than its surface
// triangles (a bridge's rim, a divider's crest) gmsh puts no node inside
// and a tet spans interface to exterior.
#pragma once
#include "mesh/fsi_mesh.hpp"
#include "mesh/tet_primitives.hpp"

namespace tunica::mesh {

struct WallRefinementReport {
  long rays_under_before = 0, rays_under_after = 0;  ///< rays crossing fewer than n wall tets
  long bisections = 0;                               ///< edges cut
  int rounds = 0;
};

/// Cuts wall edges of `mesh` until every accepted interface ray crosses at
/// least `elements` wall tets (or no cut is left that keeps every new tet's
/// smallest dihedral angle at or above min(floor_deg, the worst of the tets it
/// replaces)). Appends nodes, tets and triangles; the others keep their ids.
WallRefinementReport refine_wall_across(FsiMesh& mesh, int elements, double floor_deg = 8, int max_rounds = 12);

/// Wall tets under `below_deg` whose four nodes the wall's relocation may
/// not move (on the interface, a cap, or the fluid's: a bridge fill's tet
/// across a fold of the interface, at visceral-aorta's renal origins at
/// medium) get the longest of their edges that lies on no tagged triangle
/// cut at its midpoint: a node inside the wall, which the relocation then
/// moves off the fold. Returns the edges cut.
long split_pinned_slivers(FsiMesh& mesh, double below_deg);

}  // namespace tunica::mesh
