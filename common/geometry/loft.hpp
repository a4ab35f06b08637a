// Lofting and union of vessel branches with gmsh's OpenCASCADE kernel
// (paper Sec. 2.1.1, steps 2-4): each branch's compatible closed B-spline
// sections are lofted into a capped solid; the solids are united by a boolean
// fuse; the union is tessellated at a target size. Cap faces are identified
// on the first/last contour planes, and the junction curves between branches
// are returned for the local smoothing (smoothing.hpp).
#pragma once
#include <functional>
#include <string>
#include <vector>

#include "geometry/section.hpp"
#include "data/poly_data.hpp"

namespace tunica::geometry {

struct LoftBranch {
  std::string name;
  std::string file;  // the .ctgr the sections came from (for messages)
  std::vector<Section> sections;
};

struct LoftOptions {
  double max_size = 0.1;          // largest triangle edge (cm)
  // Edge length at a point (cm; gmsh takes the smaller of it and the
  // curvature size); empty: max_size everywhere.
  std::function<double(const Vec3&)> size_at;
  int elements_per_circle = 32;   // size from curvature: edges per 2*pi*radius
  // Across the sections, as SimVascular's two loft methods: "nurbs" (degree
  // max_degree, centripetal parameters, end derivatives from the data) or
  // "spline" (C1 cubic Catmull-Rom on the section index).
  std::string method = "nurbs";
  int max_degree = 2;             // of the "nurbs" loft across sections (SimVascular's u degree)
  std::string brep_file;          // where the united B-Rep is written ("" = not written)
};

/// A closed triangulated surface with named faces.
struct UnitedSurface {
  data::PolyData surface;                 // cell data "ModelFaceID" (1-based)
  std::vector<std::string> face_names;  // face_names[id - 1]: "wall", "inlet", "outlet_<branch>"
  std::vector<int> junction_vertices;   // vertices on curves where branches meet
  double cad_area = 0;                  // area of the B-Rep union's faces
};

/// Adds to the current gmsh model the uniform periodic B-spline on `pole_tags`
/// (gmsh points; the last tag repeats the first). Returns the curve tag.
int add_periodic_bspline(const std::vector<int>& pole_tags, int degree);

/// Lofts, unites and tessellates. InputError when a branch's loft does not
/// meet the others (the union falls apart), NumericalError when OpenCASCADE
/// returns an implausible loft.
UnitedSurface loft_and_unite(const std::vector<LoftBranch>& branches, const LoftOptions& options);

}  // namespace tunica::geometry
