// --export-simvascular (common/mesh/export_simvascular.hpp): the straight-tube
// FSI mesh written as fluid/ and solid/ mesh-complete folders and read back
// with VTK: GlobalNodeID 1..N (Int32, as svMultiPhysics reads them), every
// surface triangle a face of the element its GlobalElementID names (and
// oriented out of it), identical interface coordinates in both folders, face
// areas summing to the boundary areas of the volumes; the lumen-only case.
#include <gtest/gtest.h>

#include <vtkCellData.h>
#include <vtkIntArray.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLPolyDataReader.h>
#include <vtkXMLUnstructuredGridReader.h>

#include <Eigen/Geometry>
#include <filesystem>
#include <map>
#include <set>

#include "core/error.hpp"
#include "fem/tetrahedron.hpp"
#include "mesh/export_simvascular.hpp"
#include "tube_mesh.hpp"

using namespace tunica;
using namespace tunica::testing;
namespace fs = std::filesystem;
using Eigen::Vector3d;

namespace {

double area(const data::PolyData& p) {
  double a = 0;
  for (const auto& t : p.triangles)
    a += 0.5 * (p.points[size_t(t[1])] - p.points[size_t(t[0])]).cross(p.points[size_t(t[2])] - p.points[size_t(t[0])]).norm();
  return a;
}

// Area of the triangles that belong to one tet only.
double boundary_area(const data::UnstructuredGrid& g) {
  const auto count = face_counts(g.tetrahedra);
  double a = 0;
  for (const auto& [f, c] : count)
    if (c == 1)
      a += 0.5 * (g.points[size_t(f[1])] - g.points[size_t(f[0])]).cross(g.points[size_t(f[2])] - g.points[size_t(f[0])]).norm();
  return a;
}

// Checks one surface against its volume; returns the number of problems.
long check_surface(const data::PolyData& s, const data::UnstructuredGrid& g, const std::string& name) {
  long bad = 0;
  const auto& gn = s.point_data.at("GlobalNodeID");
  const auto& ge = s.cell_data.at("GlobalElementID");
  EXPECT_TRUE(gn.integer && ge.integer) << name;
  EXPECT_TRUE(s.cell_data.count("ModelFaceID")) << name;
  for (size_t i = 0; i < s.points.size(); ++i) {
    const int v = int(gn.values[i]) - 1;
    if (v < 0 || size_t(v) >= g.points.size() || s.points[i] != g.points[size_t(v)]) ++bad;
  }
  for (size_t i = 0; i < s.triangles.size(); ++i) {
    const int e = int(ge.values[i]) - 1;
    if (e < 0 || size_t(e) >= g.tetrahedra.size()) {
      ++bad;
      continue;
    }
    const auto& tet = g.tetrahedra[size_t(e)];
    std::set<int> tri, el(tet.begin(), tet.end());
    for (int p : s.triangles[i]) tri.insert(int(gn.values[size_t(p)]) - 1);
    bool face = tri.size() == 3;
    for (int v : tri) face = face && el.count(v);
    if (!face) {
      ++bad;
      continue;
    }
    // Outward: the element's fourth node lies behind the triangle.
    int opposite = -1;
    for (int v : tet)
      if (!tri.count(v)) opposite = v;
    const auto& t = s.triangles[i];
    const Vector3d n = (s.points[size_t(t[1])] - s.points[size_t(t[0])]).cross(s.points[size_t(t[2])] - s.points[size_t(t[0])]);
    if (!(n.dot(g.points[size_t(opposite)] - s.points[size_t(t[0])]) < 0)) ++bad;
  }
  return bad;
}

template <class Reader>
bool int32(const std::string& file, bool point, const char* name) {
  auto r = vtkSmartPointer<Reader>::New();
  r->SetFileName(file.c_str());
  r->Update();
  auto* data = r->GetOutput();
  auto* a = point ? data->GetPointData()->GetArray(name) : data->GetCellData()->GetArray(name);
  return vtkIntArray::SafeDownCast(a) != nullptr;
}

std::vector<Vector3d> sorted_points(const data::PolyData& p) {
  auto v = p.points;
  std::sort(v.begin(), v.end(), [](const Vector3d& a, const Vector3d& b) {
    return std::lexicographical_compare(a.data(), a.data() + 3, b.data(), b.data() + 3);
  });
  return v;
}

}  // namespace

TEST(ExportSimVascular, FaceNames) {
  EXPECT_EQ(mesh::simvascular_face_name("interface", 1), "wall");
  EXPECT_EQ(mesh::simvascular_face_name("interface", 2), "wall_inner");
  EXPECT_EQ(mesh::simvascular_face_name("exterior", 2), "wall_outer");
  EXPECT_EQ(mesh::simvascular_face_name("inlet", 1), "inlet");
  EXPECT_EQ(mesh::simvascular_face_name("outlet_tube", 1), "outlet_tube");
  EXPECT_EQ(mesh::simvascular_face_name("wall_outlet_tube", 2), "wall_outlet_tube");
}

TEST(ExportSimVascular, StraightTubeFoldersReadBack) {
  const auto& tube = straight_tube();
  ASSERT_TRUE(tube.error.empty()) << tube.error;
  const auto& m = tube.mesh;
  TempDir d("meshq-sv");
  const std::string dir = d / "sv";
  const auto files = mesh::export_simvascular(m, dir);
  for (const auto& f : files) EXPECT_TRUE(fs::is_regular_file(f)) << f;
  const std::map<std::string, std::vector<std::string>> expected = {
      {"fluid", {"inlet", "outlet_tube", "wall"}},
      {"solid", {"wall_inner", "wall_outer", "wall_inlet", "wall_outlet_tube"}}};
  std::set<std::string> all_names;
  std::map<std::string, data::PolyData> interface;
  for (const auto& [folder, names] : expected) {
    SCOPED_TRACE(folder);
    const std::string base = dir + "/" + folder;
    const auto grid = io::read_vtu(base + "/mesh-complete.mesh.vtu");
    const long tets = std::count(m.region.begin(), m.region.end(), folder == "fluid" ? 1 : 2);
    ASSERT_EQ(long(grid.tetrahedra.size()), tets);
    // GlobalNodeID 1..N in point order, GlobalElementID 1..M; Int32; every node used.
    const auto& gn = grid.point_data.at("GlobalNodeID").values;
    const auto& ge = grid.cell_data.at("GlobalElementID").values;
    ASSERT_EQ(gn.size(), grid.points.size());
    for (size_t i = 0; i < gn.size(); ++i) ASSERT_EQ(gn[i], double(i + 1));
    for (size_t i = 0; i < ge.size(); ++i) ASSERT_EQ(ge[i], double(i + 1));
    EXPECT_TRUE(int32<vtkXMLUnstructuredGridReader>(base + "/mesh-complete.mesh.vtu", true, "GlobalNodeID"));
    EXPECT_TRUE(int32<vtkXMLUnstructuredGridReader>(base + "/mesh-complete.mesh.vtu", false, "GlobalElementID"));
    std::vector<char> used(grid.points.size(), 0);
    for (const auto& t : grid.tetrahedra) {
      for (int v : t) used[size_t(v)] = 1;
      EXPECT_GT(fem::tet_volume(grid.points[size_t(t[0])], grid.points[size_t(t[1])], grid.points[size_t(t[2])],
                                 grid.points[size_t(t[3])]), 0);
    }
    EXPECT_EQ(std::count(used.begin(), used.end(), 0), 0);

    const auto exterior = io::read_vtp(base + "/mesh-complete.exterior.vtp");
    EXPECT_EQ(check_surface(exterior, grid, "exterior"), 0);
    const double boundary = boundary_area(grid);
    EXPECT_NEAR(area(exterior), boundary, 1e-12 * boundary);
    double faces = 0;
    size_t triangles = 0;
    for (const auto& name : names) {
      const std::string file = base + "/mesh-surfaces/" + name + ".vtp";
      ASSERT_TRUE(fs::is_regular_file(file)) << file;
      EXPECT_TRUE(all_names.insert(name).second) << name << " is in both folders";
      const auto s = io::read_vtp(file);
      EXPECT_EQ(check_surface(s, grid, name), 0) << name;
      EXPECT_TRUE(int32<vtkXMLPolyDataReader>(file, true, "GlobalNodeID")) << name;
      EXPECT_TRUE(int32<vtkXMLPolyDataReader>(file, false, "GlobalElementID")) << name;
      std::set<double> ids(s.cell_data.at("ModelFaceID").values.begin(), s.cell_data.at("ModelFaceID").values.end());
      EXPECT_EQ(ids.size(), 1u) << name;
      faces += area(s);
      triangles += s.triangles.size();
      if (name == "wall" || name == "wall_inner") interface[folder] = s;
    }
    EXPECT_EQ(size_t(std::distance(fs::directory_iterator(base + "/mesh-surfaces"), fs::directory_iterator())),
              names.size());
    EXPECT_EQ(triangles, exterior.triangles.size());
    std::cout << folder << ": " << grid.points.size() << " nodes, " << grid.tetrahedra.size()
              << " tets, boundary area " << boundary << ", faces " << faces << "\n";
    EXPECT_NEAR(faces, boundary, 1e-12 * boundary);
  }
  // The lumen wall, analytic 2 pi r L (chords: a little less).
  EXPECT_NEAR(area(interface["fluid"]) / (2 * M_PI * kTubeRadius * kTubeLength), 1.0, 0.01);
  // Interface: the same points (coordinates) in both folders.
  const auto a = sorted_points(interface["fluid"]), b = sorted_points(interface["solid"]);
  ASSERT_EQ(a.size(), b.size());
  double worst = 0;
  for (size_t i = 0; i < a.size(); ++i) worst = std::max(worst, (a[i] - b[i]).norm());
  EXPECT_LE(worst, 1e-12);
  EXPECT_EQ(interface["fluid"].triangles.size(), interface["solid"].triangles.size());
  // walls_combined.vtp is the lumen wall.
  EXPECT_EQ(io::read_vtp(dir + "/fluid/walls_combined.vtp").triangles.size(), interface["fluid"].triangles.size());
}

TEST(ExportSimVascular, LumenOnlyWritesTheFluidFolder) {
  auto m = kuhn_block(2, 2, {0, 1, 2}, 1, 0, 0, [](const std::string& side) {
    return side == "bottom" ? std::string("inlet") : side == "top" ? std::string("outlet_a") : std::string("interface");
  });
  TempDir d("meshq-sv-rigid");
  mesh::export_simvascular(m, d.str());
  EXPECT_FALSE(fs::exists(d / "solid"));
  for (const std::string f : {"inlet", "outlet_a", "wall"}) EXPECT_TRUE(fs::exists(d / ("fluid/mesh-surfaces/" + f + ".vtp"))) << f;
  const auto grid = io::read_vtu(d / "fluid/mesh-complete.mesh.vtu");
  EXPECT_EQ(grid.points.size(), 27u);
  EXPECT_EQ(grid.tetrahedra.size(), 48u);
  const auto wall = io::read_vtp(d / "fluid/mesh-surfaces/wall.vtp");
  EXPECT_EQ(check_surface(wall, grid, "wall"), 0);
  EXPECT_NEAR(area(wall), 4 * 2 * 2, 1e-12);  // 4 sides of 2 x 2
  EXPECT_NEAR(area(io::read_vtp(d / "fluid/mesh-complete.exterior.vtp")), 4 * 2 * 2 + 2 * 4, 1e-12);
}

TEST(ExportSimVascular, RefusesAnUntaggedBoundaryAndLeavesNothing) {
  auto m = kuhn_block(1, 1, {0, 1}, 1, 0, 0, [](const std::string& side) {
    return side == "side" ? std::string("") : std::string("inlet");
  });
  TempDir d("meshq-sv-bad");
  EXPECT_THROW(mesh::export_simvascular(m, d / "sv"), NumericalError);
  EXPECT_FALSE(fs::exists(d / "sv/fluid/mesh-complete.mesh.vtu"));
}
