// Gmsh's mesh generation with its errors raised once it has finished.
//
// With the API's default (General.AbortOnError 2) an error inside a mesher
// throws from within gmsh's generator and leaves it locked: every later
// generate() of the session only logs "I'm busy! Ask me that later..." and
// meshes nothing, so a retry after a failed attempt (HXT's boundary recovery
// giving up) would silently come back empty.
#pragma once

namespace tunica::mesh {

/// gmsh::model::mesh::generate(dim) on the current model; throws the first
/// error gmsh logged (a std::string, as gmsh's own exceptions) after it.
void generate_mesh(int dim);

}  // namespace tunica::mesh
