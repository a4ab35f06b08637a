#include "io/vtk_io.hpp"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkCommand.h>
#include <vtkDoubleArray.h>
#include <vtkExecutive.h>
#include <vtkFieldData.h>
#include <vtkIdList.h>
#include <vtkIntArray.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkStringArray.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLPolyDataReader.h>
#include <vtkXMLPolyDataWriter.h>
#include <vtkXMLUnstructuredGridReader.h>
#include <vtkXMLUnstructuredGridWriter.h>
#include <vtkErrorCode.h>

#include <cctype>
#include <cerrno>
#include <cmath>
#include <filesystem>
#include <stdexcept>

#include "core/atomic_output.hpp"
#include "core/error.hpp"

namespace tunica::io {

using data::DataArrays;
using data::DataArray;
using data::PolyData;
using data::UnstructuredGrid;
namespace {

template <class T>
using Ptr = vtkSmartPointer<T>;

// Collects a VTK reader's first error instead of letting VTK print it.
class ErrorCatcher : public vtkCommand {
 public:
  static ErrorCatcher* New() { return new ErrorCatcher; }
  void Execute(vtkObject*, unsigned long, void* data) override {
    if (!message.empty()) return;
    // VTK's text is "ERROR: In <source>, line N\n<class> (<address>): <message>\n\n".
    std::string text = data ? static_cast<const char*>(data) : "";
    const size_t at = text.rfind("): ");
    if (at != std::string::npos) text = text.substr(at + 3);
    while (!text.empty() && std::isspace(static_cast<unsigned char>(text.back()))) text.pop_back();
    message = text.empty() ? "VTK error" : text;
  }
  std::string message;
};

Ptr<vtkPoints> to_vtk(const std::vector<Eigen::Vector3d>& points) {
  auto p = Ptr<vtkPoints>::New();
  p->SetDataTypeToDouble();
  p->SetNumberOfPoints(static_cast<vtkIdType>(points.size()));
  for (size_t i = 0; i < points.size(); ++i)
    p->SetPoint(static_cast<vtkIdType>(i), points[i].data());
  return p;
}

std::vector<Eigen::Vector3d> from_vtk(vtkPoints* p) {
  std::vector<Eigen::Vector3d> points(p ? p->GetNumberOfPoints() : 0);
  for (size_t i = 0; i < points.size(); ++i) p->GetPoint(static_cast<vtkIdType>(i), points[i].data());
  return points;
}

// Adds `arrays` to `target`, each with `tuples` tuples (a mismatch is a caller bug).
void add_arrays(vtkDataSetAttributes* target, const DataArrays& arrays, size_t tuples,
                const char* where) {
  for (const auto& [name, a] : arrays) {
    if (a.components < 1 || a.values.size() != tuples * a.components)
      throw std::invalid_argument(std::string(where) + " array " + name + " has " +
                                  std::to_string(a.values.size()) + " values for " +
                                  std::to_string(tuples) + " tuples of " +
                                  std::to_string(a.components));
    Ptr<vtkDataArray> out;
    if (a.integer)
      out = Ptr<vtkIntArray>::New();
    else
      out = Ptr<vtkDoubleArray>::New();
    out->SetName(name.c_str());
    out->SetNumberOfComponents(a.components);
    out->SetNumberOfTuples(static_cast<vtkIdType>(tuples));
    for (size_t i = 0; i < a.values.size(); ++i) {
      const double v = a.integer ? std::round(a.values[i]) : a.values[i];
      out->SetComponent(static_cast<vtkIdType>(i / a.components),
                        static_cast<int>(i % a.components), v);
    }
    target->AddArray(out);
  }
}

DataArrays read_arrays(vtkDataSetAttributes* source) {
  DataArrays arrays;
  for (int k = 0; k < source->GetNumberOfArrays(); ++k) {
    vtkDataArray* in = source->GetArray(k);  // null for non-numeric arrays: skipped
    if (!in || !in->GetName()) continue;
    DataArray a;
    a.components = in->GetNumberOfComponents();
    a.integer = in->GetDataType() != VTK_FLOAT && in->GetDataType() != VTK_DOUBLE;
    a.values.reserve(static_cast<size_t>(in->GetNumberOfTuples()) * a.components);
    for (vtkIdType t = 0; t < in->GetNumberOfTuples(); ++t)
      for (int c = 0; c < a.components; ++c) a.values.push_back(in->GetComponent(t, c));
    arrays[in->GetName()] = std::move(a);
  }
  return arrays;
}

void check_index(int i, size_t n, const char* what) {
  if (i < 0 || static_cast<size_t>(i) >= n)
    throw std::invalid_argument(std::string(what) + " refers to point " + std::to_string(i) +
                                " of " + std::to_string(n));
}

template <class Writer>
void write_xml(Writer* writer, vtkDataObject* data, const std::string& file) {
  writer->SetFileName(file.c_str());
  writer->SetInputData(data);
  writer->SetDataModeToAppended();
  // VTK reports a full disk in the error code, not always in Write()'s value.
  errno = 0;
  const int ok = writer->Write();
  const unsigned long code = writer->GetErrorCode();
  if (code == vtkErrorCode::OutOfDiskSpaceError) write_error(file, "out of disk space");
  if (ok != 1 || code != vtkErrorCode::NoError) write_error(file, "the VTK writer failed");
}

// Runs `reader` on `file`; InputError if the file is missing or VTK reports an error.
template <class Reader>
void read_xml(Reader* reader, const std::string& file, const char* kind) {
  if (!std::filesystem::is_regular_file(file)) throw InputError(file, "", "file not found");
  if (!reader->CanReadFile(file.c_str()))
    throw InputError(file, "", std::string("is not a VTK XML ") + kind + " file");
  auto catcher = Ptr<ErrorCatcher>::New();
  reader->AddObserver(vtkCommand::ErrorEvent, catcher);
  reader->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, catcher);
  reader->SetFileName(file.c_str());
  reader->Update();
  if (!catcher->message.empty()) throw InputError(file, "", "unreadable: " + catcher->message);
  if (reader->GetErrorCode() != 0) throw InputError(file, "", "unreadable");
}

}  // namespace

void write_vtp(const std::string& file, const PolyData& poly) {
  auto data = Ptr<vtkPolyData>::New();
  data->SetPoints(to_vtk(poly.points));
  const size_t n = poly.points.size();
  auto lines = Ptr<vtkCellArray>::New();
  for (const auto& line : poly.lines) {
    lines->InsertNextCell(static_cast<int>(line.size()));
    for (int i : line) {
      check_index(i, n, "a line");
      lines->InsertCellPoint(i);
    }
  }
  auto tris = Ptr<vtkCellArray>::New();
  for (const auto& t : poly.triangles) {
    tris->InsertNextCell(3);
    for (int i : t) {
      check_index(i, n, "a triangle");
      tris->InsertCellPoint(i);
    }
  }
  data->SetLines(lines);
  data->SetPolys(tris);
  add_arrays(data->GetPointData(), poly.point_data, n, "point data");
  add_arrays(data->GetCellData(), poly.cell_data, poly.lines.size() + poly.triangles.size(),
             "cell data");
  for (const auto& [name, strings] : poly.field_data) {
    auto a = Ptr<vtkStringArray>::New();
    a->SetName(name.c_str());
    for (const std::string& s : strings) a->InsertNextValue(s);
    data->GetFieldData()->AddArray(a);
  }
  auto writer = Ptr<vtkXMLPolyDataWriter>::New();
  write_xml(writer.Get(), data, file);
}

PolyData read_vtp(const std::string& file) {
  auto reader = Ptr<vtkXMLPolyDataReader>::New();
  read_xml(reader.Get(), file, "PolyData");
  vtkPolyData* data = reader->GetOutput();
  // Cell data is numbered verts, lines, polys, strips; only lines and polys are kept,
  // so files with verts or strips would misalign it.
  if (data->GetNumberOfVerts() > 0 || data->GetNumberOfStrips() > 0)
    throw InputError(file, "", "holds vertex or strip cells; only triangles and polylines are read");
  PolyData poly;
  poly.points = from_vtk(data->GetPoints());
  auto ids = Ptr<vtkIdList>::New();
  vtkCellArray* lines = data->GetLines();
  for (lines->InitTraversal(); lines->GetNextCell(ids);) {
    std::vector<int> line(ids->GetNumberOfIds());
    for (size_t i = 0; i < line.size(); ++i) line[i] = static_cast<int>(ids->GetId(i));
    poly.lines.push_back(std::move(line));
  }
  vtkCellArray* polys = data->GetPolys();
  for (polys->InitTraversal(); polys->GetNextCell(ids);) {
    if (ids->GetNumberOfIds() != 3)
      throw InputError(file, "cell " + std::to_string(poly.lines.size() + poly.triangles.size()),
                       "is a polygon of " + std::to_string(ids->GetNumberOfIds()) +
                           " points; only triangles are read");
    poly.triangles.push_back({static_cast<int>(ids->GetId(0)), static_cast<int>(ids->GetId(1)),
                              static_cast<int>(ids->GetId(2))});
  }
  poly.point_data = read_arrays(data->GetPointData());
  poly.cell_data = read_arrays(data->GetCellData());
  vtkFieldData* fd = data->GetFieldData();
  for (int k = 0; fd && k < fd->GetNumberOfArrays(); ++k) {
    auto* a = vtkStringArray::SafeDownCast(fd->GetAbstractArray(k));
    if (!a || !a->GetName()) continue;
    auto& strings = poly.field_data[a->GetName()];
    for (vtkIdType i = 0; i < a->GetNumberOfValues(); ++i) strings.push_back(a->GetValue(i));
  }
  return poly;
}

void write_vtu(const std::string& file, const UnstructuredGrid& grid) {
  auto data = Ptr<vtkUnstructuredGrid>::New();
  data->SetPoints(to_vtk(grid.points));
  data->Allocate(static_cast<vtkIdType>(grid.tetrahedra.size()));
  for (const auto& t : grid.tetrahedra) {
    vtkIdType ids[4];
    for (int k = 0; k < 4; ++k) {
      check_index(t[k], grid.points.size(), "a tetrahedron");
      ids[k] = t[k];
    }
    data->InsertNextCell(VTK_TETRA, 4, ids);
  }
  add_arrays(data->GetPointData(), grid.point_data, grid.points.size(), "point data");
  add_arrays(data->GetCellData(), grid.cell_data, grid.tetrahedra.size(), "cell data");
  auto writer = Ptr<vtkXMLUnstructuredGridWriter>::New();
  write_xml(writer.Get(), data, file);
}

UnstructuredGrid read_vtu(const std::string& file) {
  auto reader = Ptr<vtkXMLUnstructuredGridReader>::New();
  read_xml(reader.Get(), file, "UnstructuredGrid");
  vtkUnstructuredGrid* data = reader->GetOutput();
  UnstructuredGrid grid;
  grid.points = from_vtk(data->GetPoints());
  auto ids = Ptr<vtkIdList>::New();
  for (vtkIdType c = 0; c < data->GetNumberOfCells(); ++c) {
    if (data->GetCellType(c) != VTK_TETRA)
      throw InputError(file, "cell " + std::to_string(c),
                       "has VTK cell type " + std::to_string(data->GetCellType(c)) +
                           "; only tetrahedra are read");
    data->GetCellPoints(c, ids);
    grid.tetrahedra.push_back({static_cast<int>(ids->GetId(0)), static_cast<int>(ids->GetId(1)),
                               static_cast<int>(ids->GetId(2)), static_cast<int>(ids->GetId(3))});
  }
  grid.point_data = read_arrays(data->GetPointData());
  grid.cell_data = read_arrays(data->GetCellData());
  return grid;
}

}  // namespace tunica::io
