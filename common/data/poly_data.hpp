// The surfaces, polylines and tetrahedral grids every stage hands on, with
// named point and cell arrays: the data model of VTK's .vtp and .vtu files
// (io/vtk_io reads and writes them), kept as plain values.
#pragma once
#include <Eigen/Core>

#include <array>
#include <map>
#include <string>
#include <vector>

namespace tunica::data {

/// Named data arrays attached to points or cells. Each array has
/// `components` values per tuple, stored flat.
struct DataArray {
  int components = 1;
  std::vector<double> values;
  bool integer = false;  // written as Int32 (e.g. ModelFaceID, Region)
};
using DataArrays = std::map<std::string, DataArray>;

/// A triangulated surface (and optional polylines, for centerlines).
struct PolyData {
  std::vector<Eigen::Vector3d> points;
  std::vector<std::array<int, 3>> triangles;
  std::vector<std::vector<int>> lines;  // polylines
  // Cell data tuples: lines first, then triangles (VTK's order: vtkPolyData
  // numbers its cells verts, lines, polys, strips).
  DataArrays point_data, cell_data;
  std::map<std::string, std::vector<std::string>> field_data;  // string arrays
};

/// A tetrahedral volume mesh.
struct UnstructuredGrid {
  std::vector<Eigen::Vector3d> points;
  std::vector<std::array<int, 4>> tetrahedra;
  DataArrays point_data, cell_data;
};

}  // namespace tunica::data
