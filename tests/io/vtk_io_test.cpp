#include "io/vtk_io.hpp"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLPolyDataReader.h>
#include <vtkXMLPolyDataWriter.h>
#include <vtkXMLUnstructuredGridWriter.h>

#include <cmath>

#include "core/error.hpp"
#include "io_test_util.hpp"

namespace tunica::io::test {
using namespace tunica::data;  // the types these files read and write
namespace {

using Eigen::Vector3d;

class VtkIoTest : public ScratchTest {};

// Coordinates that only survive a double-precision, bit-exact path.
std::vector<Vector3d> awkward_points() {
  return {{0.1, 1.0 / 3.0, -2.2452609793141599},
          {1e-300, std::nextafter(1.0, 2.0), 5e-324},
          {-0.0, 123456789.123456789, M_PI},
          {1, 0, 0},
          {0, 1, 1}};
}

void expect_same(const DataArrays& a, const DataArrays& b) {
  ASSERT_EQ(a.size(), b.size());
  for (const auto& [name, x] : a) {
    ASSERT_TRUE(b.count(name)) << name;
    const DataArray& y = b.at(name);
    EXPECT_EQ(x.components, y.components) << name;
    EXPECT_EQ(x.integer, y.integer) << name;
    EXPECT_EQ(x.values, y.values) << name;
  }
}

TEST_F(VtkIoTest, PolyDataRoundTrips) {
  PolyData p;
  p.points = awkward_points();
  p.triangles = {{0, 1, 2}, {2, 3, 4}};
  p.lines = {{0, 3, 4}, {1, 2}};
  p.point_data["Pressure"] = {1, {0.5, 1.0 / 7.0, -3, 1e10, 2}, false};
  p.point_data["Region"] = {1, {0, 1, 2, -5, 7}, true};
  p.point_data["Fiber"] = {3, std::vector<double>(15, 0.25), false};
  // Cells: lines first (ids 0, 1), then triangles (2, 3).
  p.cell_data["ModelFaceID"] = {1, {10, 11, 1, 2}, true};
  p.cell_data["Area"] = {1, {0, 0, 0.5, 1.0 / 3.0}, false};
  p.field_data["FaceNames"] = {"wall", "inlet", "outlet with space"};
  write_vtp(at("s.vtp"), p);

  const PolyData q = read_vtp(at("s.vtp"));
  EXPECT_EQ(q.points, p.points);  // bitwise: Eigen == compares exactly
  EXPECT_EQ(std::signbit(q.points[2].x()), true);
  EXPECT_EQ(q.triangles, p.triangles);
  EXPECT_EQ(q.lines, p.lines);
  expect_same(p.point_data, q.point_data);
  expect_same(p.cell_data, q.cell_data);
  EXPECT_EQ(q.field_data, p.field_data);

  // VTK itself must see the lines as cells 0 and 1 with their cell data.
  vtkNew<vtkXMLPolyDataReader> reader;
  reader->SetFileName(at("s.vtp").c_str());
  reader->Update();
  vtkPolyData* vtk = reader->GetOutput();
  EXPECT_EQ(vtk->GetPoints()->GetDataType(), VTK_DOUBLE);
  EXPECT_EQ(vtk->GetCellType(0), VTK_POLY_LINE);
  EXPECT_EQ(vtk->GetCellType(1), VTK_LINE);
  EXPECT_EQ(vtk->GetCellType(2), VTK_TRIANGLE);
  vtkDataArray* ids = vtk->GetCellData()->GetArray("ModelFaceID");
  ASSERT_NE(ids, nullptr);
  EXPECT_EQ(ids->GetDataType(), VTK_INT);
  EXPECT_EQ(ids->GetComponent(0, 0), 10);
  EXPECT_EQ(ids->GetComponent(2, 0), 1);
}

TEST_F(VtkIoTest, UnstructuredGridRoundTrips) {
  UnstructuredGrid g;
  g.points = awkward_points();
  g.tetrahedra = {{0, 1, 2, 3}, {1, 2, 3, 4}};
  g.point_data["Displacement"] = {3, {}, false};
  for (int i = 0; i < 15; ++i) g.point_data["Displacement"].values.push_back(std::sqrt(i + 0.5));
  g.cell_data["Region"] = {1, {1, 2}, true};
  g.cell_data["Stress"] = {6, std::vector<double>(12, 1.0 / 3.0), false};
  write_vtu(at("m.vtu"), g);

  const UnstructuredGrid h = read_vtu(at("m.vtu"));
  EXPECT_EQ(h.points, g.points);
  EXPECT_EQ(h.tetrahedra, g.tetrahedra);
  expect_same(g.point_data, h.point_data);
  expect_same(g.cell_data, h.cell_data);
}

TEST_F(VtkIoTest, WriterRejectsInconsistentData) {
  PolyData p;
  p.points = awkward_points();
  p.triangles = {{0, 1, 5}};
  EXPECT_THROW(write_vtp(at("bad.vtp"), p), std::invalid_argument);
  p.triangles = {{0, 1, 2}};
  p.cell_data["Region"] = {1, {1, 2}, true};  // one cell, two values
  EXPECT_THROW(write_vtp(at("bad.vtp"), p), std::invalid_argument);
}

TEST_F(VtkIoTest, MissingOrGarbageFilesThrowInputError) {
  for (const std::string& f : {at("none.vtp"), at("none.vtu")}) {
    try {
      f.back() == 'p' ? (void)read_vtp(f) : (void)read_vtu(f);
      ADD_FAILURE() << "no InputError for " << f;
    } catch (const InputError& e) {
      EXPECT_EQ(e.file(), f);
      EXPECT_NE(std::string(e.what()).find(f), std::string::npos);
    }
  }
  spit(at("garbage.vtp"), "this is not XML\n");
  EXPECT_THROW(read_vtp(at("garbage.vtp")), InputError);
  // A vtu is not a vtp.
  UnstructuredGrid g;
  g.points = awkward_points();
  g.tetrahedra = {{0, 1, 2, 3}};
  write_vtu(at("m.vtu"), g);
  EXPECT_THROW(read_vtp(at("m.vtu")), InputError);
  // Truncated file.
  const std::string text = slurp(at("m.vtu"));
  spit(at("cut.vtu"), text.substr(0, text.size() / 2));
  EXPECT_THROW(read_vtu(at("cut.vtu")), InputError);
}

TEST_F(VtkIoTest, OtherCellTypesThrowInputError) {
  vtkNew<vtkPoints> points;
  for (const Vector3d& p : awkward_points()) points->InsertNextPoint(p.data());

  vtkNew<vtkPolyData> quad;
  quad->SetPoints(points);
  vtkNew<vtkCellArray> polys;
  const vtkIdType q[4] = {0, 1, 2, 3};
  polys->InsertNextCell(4, q);
  quad->SetPolys(polys);
  vtkNew<vtkXMLPolyDataWriter> pw;
  pw->SetFileName(at("quad.vtp").c_str());
  pw->SetInputData(quad);
  ASSERT_EQ(pw->Write(), 1);
  try {
    read_vtp(at("quad.vtp"));
    ADD_FAILURE() << "quad accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.record(), "cell 0");
  }

  vtkNew<vtkUnstructuredGrid> tri;
  tri->SetPoints(points);
  const vtkIdType t[3] = {0, 1, 2};
  tri->InsertNextCell(VTK_TRIANGLE, 3, t);
  vtkNew<vtkXMLUnstructuredGridWriter> uw;
  uw->SetFileName(at("tri.vtu").c_str());
  uw->SetInputData(tri);
  ASSERT_EQ(uw->Write(), 1);
  EXPECT_THROW(read_vtu(at("tri.vtu")), InputError);
}

TEST(VtkIoDemo, ReadsSimVascularLoftedSurface) {
  const std::string file = kDemo + "/Segmentations/lofted-aorta.vtp";
  const PolyData p = read_vtp(file);
  EXPECT_EQ(p.points.size(), 28080u);
  EXPECT_EQ(p.triangles.size(), 56040u);
  EXPECT_TRUE(p.lines.empty());
  ASSERT_TRUE(p.cell_data.count("Normals"));
  EXPECT_EQ(p.cell_data.at("Normals").components, 3);
  EXPECT_FALSE(p.cell_data.at("Normals").integer);
  EXPECT_EQ(p.cell_data.at("Normals").values.size(), 3 * 56040u);
}

}  // namespace
}  // namespace tunica::io::test
