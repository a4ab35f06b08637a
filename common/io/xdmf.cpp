#include "io/xdmf.hpp"

#include <hdf5.h>
#include <tinyxml2.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "core/atomic_output.hpp"
#include "core/error.hpp"
#include "io/hdf5_support.hpp"

namespace tunica::io {

namespace fs = std::filesystem;

namespace {

// `xdmf` loaded into `doc`, and its time series (Xdmf/Domain/Grid of
// CollectionType Temporal); InputError naming the file otherwise.
const tinyxml2::XMLElement* temporal_series(tinyxml2::XMLDocument& doc, const std::string& xdmf) {
  if (doc.LoadFile(xdmf.c_str()) != tinyxml2::XML_SUCCESS)
    throw InputError(xdmf, "", std::string("not XML: ") + doc.ErrorStr());
  const auto* root = doc.FirstChildElement("Xdmf");
  const auto* domain = root ? root->FirstChildElement("Domain") : nullptr;
  const auto* series = domain ? domain->FirstChildElement("Grid") : nullptr;
  if (!series || !series->Attribute("CollectionType", "Temporal"))
    throw InputError(xdmf, "Xdmf/Domain/Grid", "no temporal collection");
  return series;
}

template <class T>
struct H5Types;
template <>
struct H5Types<double> {
  static hid_t file() { return H5T_IEEE_F64LE; }
  static hid_t memory() { return H5T_NATIVE_DOUBLE; }
};
template <>
struct H5Types<std::int64_t> {
  static hid_t file() { return H5T_STD_I64LE; }
  static hid_t memory() { return H5T_NATIVE_INT64; }
};

const char* attribute_type(int components) {
  switch (components) {
    case 1: return "Scalar";
    case 3: return "Vector";
    case 6: return "Tensor6";
    case 9: return "Tensor";
  }
  throw std::invalid_argument("XDMF field with " + std::to_string(components) + " components (1, 3, 6 or 9)");
}

std::string dimensions(std::size_t n, int components) {
  return components == 1 ? std::to_string(n) : std::to_string(n) + " " + std::to_string(components);
}

std::string number(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", x);
  return buf;
}

void fail(const std::string& what) { throw std::runtime_error("HDF5: " + what); }

}  // namespace

XdmfWriter::XdmfWriter(const std::string& stem, MPI_Comm comm, XdmfResume resume)
    : stem_(stem), comm_(comm) {
  int initialized = 0, finalized = 0;
  MPI_Initialized(&initialized);
  MPI_Finalized(&finalized);
  if (initialized && !finalized && comm != MPI_COMM_NULL) {
    int size = 1;
    MPI_Comm_size(comm, &size);
    MPI_Comm_rank(comm, &rank_);
    parallel_ = size > 1;
  }
  if (resume.enabled) {
    this->resume(resume.up_to_time);
    return;
  }
  const fs::path dir = fs::path(stem).parent_path();
  if (rank_ == 0) {
    if (!dir.empty()) fs::create_directories(dir);
    std::error_code ec;
    fs::remove(xdmf_file(), ec);  // a stale one would point into the truncated .h5
  }
  if (parallel_) MPI_Barrier(comm_);
  QuietHdf5 quiet;
  H5Handle fapl{H5Pcreate(H5P_FILE_ACCESS), H5Pclose};
  if (parallel_) {
#ifdef H5_HAVE_PARALLEL
    H5Pset_fapl_mpio(fapl.id, comm_, MPI_INFO_NULL);
#else
    fail("this HDF5 is serial: cannot write " + h5_file() + " from several ranks");
#endif
  }
  file_ = H5Fcreate(h5_file().c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, fapl.id);
  if (file_ < 0) fail("cannot create " + h5_file());
}

// Every rank parses the .xdmf (read-only), so all agree on what is kept;
// then the datasets of later steps are deleted collectively, in the same order.
void XdmfWriter::resume(double up_to_time) {
  const std::string xdmf = xdmf_file();
  if (!fs::is_regular_file(xdmf) || !fs::is_regular_file(h5_file()))
    throw InputError(xdmf, "", "no results to resume (" + xdmf + " and " + h5_file() + " are needed)");
  tinyxml2::XMLDocument doc;
  const tinyxml2::XMLElement* series = temporal_series(doc, xdmf);
  auto dataset = [&](const tinyxml2::XMLElement* item, const std::string& where) {
    const char* text = item ? item->GetText() : nullptr;
    std::string t = text ? text : "";
    const auto colon = t.find(".h5:");
    if (colon == std::string::npos) throw InputError(xdmf, where, "DataItem is not '<file>.h5:/path'");
    t = t.substr(colon + 4);
    t.erase(t.find_last_not_of(" \t\n\r") + 1);
    return t;
  };
  auto rows = [&](const tinyxml2::XMLElement* item, const std::string& where) {
    const char* d = item ? item->Attribute("Dimensions") : nullptr;
    if (!d) throw InputError(xdmf, where, "DataItem without Dimensions");
    return std::size_t(std::strtoull(d, nullptr, 10));
  };
  bool first = true;
  for (const auto* g = series->FirstChildElement("Grid"); g; g = g->NextSiblingElement("Grid")) {
    const std::string where = "grid " + std::to_string(steps_.size());
    Step step{0, {}};
    const auto* t = g->FirstChildElement("Time");
    if (!t || t->QueryDoubleAttribute("Value", &step.time) != tinyxml2::XML_SUCCESS)
      throw InputError(xdmf, where, "no Time Value");
    if (first) {
      const auto* topo = g->FirstChildElement("Topology");
      const auto* geo = g->FirstChildElement("Geometry");
      if (!topo || !geo) throw InputError(xdmf, where, "no Topology or Geometry");
      shape_ = topo->Attribute("TopologyType", "Triangle") ? CellShape::kTriangle : CellShape::kTetrahedron;
      n_cells_ = rows(topo->FirstChildElement("DataItem"), where);
      n_nodes_ = rows(geo->FirstChildElement("DataItem"), where);
    }
    for (const auto* a = g->FirstChildElement("Attribute"); a; a = a->NextSiblingElement("Attribute")) {
      const char* name = a->Attribute("Name");
      const char* type = a->Attribute("AttributeType");
      if (!name || !type) throw InputError(xdmf, where, "attribute without Name or AttributeType");
      const std::string kind = type;
      const int components = kind == "Scalar" ? 1 : kind == "Vector" ? 3 : kind == "Tensor6" ? 6 : 9;
      Attribute attr{name, dataset(a->FirstChildElement("DataItem"), where),
                     a->Attribute("Center", "Cell") ? Center::kCell : Center::kNode, components};
      if (attr.path.rfind("/mesh/", 0) == 0) {
        if (first) static_.push_back(attr);
      } else {
        step.attributes.push_back(attr);
      }
    }
    first = false;
    if (step.time > up_to_time + 1e-12 * std::max(1.0, std::abs(up_to_time))) break;
    steps_.push_back(std::move(step));
  }
  if (n_nodes_ == 0) throw InputError(xdmf, "", "no step to resume from");

  QuietHdf5 quiet;
  H5Handle fapl{H5Pcreate(H5P_FILE_ACCESS), H5Pclose};
#ifdef H5_HAVE_PARALLEL
  if (parallel_) H5Pset_fapl_mpio(fapl.id, comm_, MPI_INFO_NULL);
#endif
  file_ = H5Fopen(h5_file().c_str(), H5F_ACC_RDWR, fapl.id);
  if (file_ < 0) throw InputError(h5_file(), "", "cannot open for resuming");
  // /<group>/<k> for k >= kept steps: gone (their names are reused).
  auto names = [](hid_t group) {
    std::vector<std::string> out;
    H5Literate(group, H5_INDEX_NAME, H5_ITER_INC, nullptr,
               [](hid_t, const char* name, const auto*, void* data) -> herr_t {
                 static_cast<std::vector<std::string>*>(data)->push_back(name);
                 return 0;
               },
               &out);
    return out;
  };
  for (const std::string& group : names(file_)) {
    if (group == "mesh") continue;
    H5Handle g{H5Gopen2(file_, group.c_str(), H5P_DEFAULT), H5Gclose};
    if (g.id < 0) continue;
    for (const std::string& k : names(g.id)) {
      char* end = nullptr;
      const unsigned long index = std::strtoul(k.c_str(), &end, 10);
      if (end && *end == '\0' && index >= steps_.size()) H5Ldelete(g.id, k.c_str(), H5P_DEFAULT);
    }
  }
  if (H5Fflush(file_, H5F_SCOPE_GLOBAL) < 0) fail("cannot flush " + h5_file());
  if (parallel_) MPI_Barrier(comm_);  // every rank parsed the old .xdmf before it is replaced
  if (rank_ == 0) write_xdmf();
  if (parallel_) MPI_Barrier(comm_);
}

XdmfWriter::~XdmfWriter() {
  // An open step is dropped: the .xdmf never lists it.
  if (file_ >= 0) H5Fclose(file_);
}

template <class T>
std::size_t XdmfWriter::write_rows(const std::string& path, int components, const Rows<T>& rows,
                                   std::size_t expected) {
  // The blocks of all ranks must tile [0, n) exactly, n = expected if given.
  std::vector<unsigned long long> blocks = {rows.row_offset, rows.n_rows};
  if (parallel_) {
    int size = 1;
    MPI_Comm_size(comm_, &size);
    blocks.resize(2 * std::size_t(size));
    const unsigned long long mine[2] = {rows.row_offset, rows.n_rows};
    MPI_Allgather(mine, 2, MPI_UNSIGNED_LONG_LONG, blocks.data(), 2, MPI_UNSIGNED_LONG_LONG, comm_);
  }
  std::vector<std::array<unsigned long long, 2>> sorted;
  for (std::size_t i = 0; i < blocks.size(); i += 2)
    if (blocks[i + 1] > 0) sorted.push_back({blocks[i], blocks[i + 1]});
  std::sort(sorted.begin(), sorted.end());
  unsigned long long n = 0;
  for (const auto& b : sorted) {
    if (b[0] != n)
      throw std::invalid_argument(path + ": the ranks' row blocks leave a gap or overlap at row " +
                                  std::to_string(std::min(b[0], n)));
    n += b[1];
  }
  if (expected > 0 && n != expected)
    throw std::invalid_argument(path + ": " + std::to_string(n) + " rows, expected " + std::to_string(expected));

  QuietHdf5 quiet;
  const int rank = components == 1 ? 1 : 2;
  const hsize_t dims[2] = {hsize_t(n), hsize_t(components)};
  H5Handle space{H5Screate_simple(rank, dims, nullptr), H5Sclose};
  H5Handle lcpl{H5Pcreate(H5P_LINK_CREATE), H5Pclose};
  H5Pset_create_intermediate_group(lcpl.id, 1);
  const UntimedDatasetPlist dcpl;
  H5Handle set{H5Dcreate2(file_, path.c_str(), H5Types<T>::file(), space.id, lcpl.id, dcpl.id, H5P_DEFAULT),
             H5Dclose};
  if (set.id < 0) fail("cannot create " + path + " in " + h5_file());
  const hsize_t start[2] = {hsize_t(rows.row_offset), 0};
  const hsize_t count[2] = {hsize_t(rows.n_rows), hsize_t(components)};
  H5Handle memory{H5Screate_simple(rank, count, nullptr), H5Sclose};
  if (rows.n_rows == 0) {  // a rank with no rows still takes part in the collective write
    H5Sselect_none(space.id);
    H5Sselect_none(memory.id);
  } else {
    H5Sselect_hyperslab(space.id, H5S_SELECT_SET, start, nullptr, count, nullptr);
  }
  H5Handle dxpl{H5Pcreate(H5P_DATASET_XFER), H5Pclose};
#ifdef H5_HAVE_PARALLEL
  if (parallel_) H5Pset_dxpl_mpio(dxpl.id, H5FD_MPIO_COLLECTIVE);
#endif
  if (H5Dwrite(set.id, H5Types<T>::memory(), memory.id, space.id, dxpl.id, rows.data) < 0)
    fail("cannot write " + path + " in " + h5_file());
  return std::size_t(n);
}

void XdmfWriter::write_mesh(const Rows<double>& points, const Rows<std::int64_t>& tets, CellShape shape) {
  if (n_nodes_ > 0) throw std::logic_error("XdmfWriter: the mesh is written once");
  shape_ = shape;
  const int per_cell = shape == CellShape::kTriangle ? 3 : 4;
  n_nodes_ = write_rows("/mesh/geometry", 3, points, 0);
  if (n_nodes_ == 0) throw std::invalid_argument("XdmfWriter: a mesh without nodes");
  // Every rank checks its rows; all throw together, before the collective write.
  int bad = 0;
  for (std::size_t i = 0; i < std::size_t(per_cell) * tets.n_rows; ++i) bad |= tets.data[i] < 0 || std::size_t(tets.data[i]) >= n_nodes_;
  if (parallel_) MPI_Allreduce(MPI_IN_PLACE, &bad, 1, MPI_INT, MPI_LOR, comm_);
  if (bad) throw std::invalid_argument("XdmfWriter: a cell refers to a node outside 0.." +
                                       std::to_string(n_nodes_ - 1));
  n_cells_ = write_rows("/mesh/topology", per_cell, tets, 0);
}

void XdmfWriter::check_field(const std::string& name, int components) const {
  attribute_type(components);
  if (n_nodes_ == 0) throw std::logic_error("XdmfWriter: write_mesh() first");
  const bool valid = !name.empty() && name != "mesh" && name != "time" &&
                     std::all_of(name.begin(), name.end(), [](char c) {
                       return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.';
                     });
  if (!valid) throw std::invalid_argument("XdmfWriter: field name '" + name + "' (letters, digits, _ - .; not mesh, time)");
}

void XdmfWriter::write_static(const std::string& name, Center center, int components, const Rows<double>& rows) {
  check_field(name, components);
  for (const auto& a : static_)
    if (a.name == name) throw std::invalid_argument("XdmfWriter: static field '" + name + "' written twice");
  const std::string path = "/mesh/" + name;
  write_rows(path, components, rows, center == Center::kNode ? n_nodes_ : n_cells_);
  static_.push_back({name, path, center, components});
}

void XdmfWriter::begin_step(double time) {
  if (n_nodes_ == 0) throw std::logic_error("XdmfWriter: write_mesh() before the first step");
  if (step_open_) throw std::logic_error("XdmfWriter: end_step() before the next begin_step()");
  const std::string k = std::to_string(steps_.size());
  Rows<double> t{&time, rank_ == 0 ? 1u : 0u, 0};
  write_rows("/time/" + k, 1, t, 1);
  steps_.push_back({time, {}});
  step_open_ = true;
}

void XdmfWriter::write_field(const std::string& name, Center center, int components, const Rows<double>& rows) {
  if (!step_open_) throw std::logic_error("XdmfWriter: write_field() outside begin_step()/end_step()");
  check_field(name, components);
  auto& step = steps_.back();
  for (const auto& a : step.attributes)
    if (a.name == name) throw std::invalid_argument("XdmfWriter: field '" + name + "' written twice in a step");
  for (const auto& a : static_)
    if (a.name == name) throw std::invalid_argument("XdmfWriter: '" + name + "' is a static field");
  const std::string path = "/" + name + "/" + std::to_string(steps_.size() - 1);
  write_rows(path, components, rows, center == Center::kNode ? n_nodes_ : n_cells_);
  step.attributes.push_back({name, path, center, components});
}

void XdmfWriter::end_step() {
  if (!step_open_) throw std::logic_error("XdmfWriter: end_step() without begin_step()");
  // Data first, then the index that points to it.
  if (H5Fflush(file_, H5F_SCOPE_GLOBAL) < 0) fail("cannot flush " + h5_file());
  step_open_ = false;
  int ok = 1;
  std::string error;
  if (rank_ == 0) {
    try {
      write_xdmf();
    } catch (const std::exception& e) {
      ok = 0, error = e.what();
    }
  }
  if (parallel_) MPI_Bcast(&ok, 1, MPI_INT, 0, comm_);  // every rank returns after the .xdmf is in place
  if (!ok) throw std::runtime_error("writing " + xdmf_file() + ": " + (error.empty() ? "failed on rank 0" : error));
}

void XdmfWriter::write_xdmf() const {
  const std::string h5 = fs::path(h5_file()).filename().string();
  auto item = [&](const std::string& dims, const char* type, const std::string& path) {
    return "<DataItem Dimensions=\"" + dims + "\" NumberType=\"" + type +
           "\" Precision=\"8\" Format=\"HDF\">" + h5 + ":" + path + "</DataItem>";
  };
  auto attribute = [&](const Attribute& a) {
    const std::size_t n = a.center == Center::kNode ? n_nodes_ : n_cells_;
    return "      <Attribute Name=\"" + a.name + "\" AttributeType=\"" + attribute_type(a.components) +
           "\" Center=\"" + (a.center == Center::kNode ? "Node" : "Cell") + "\">\n        " +
           item(dimensions(n, a.components), "Float", a.path) + "\n      </Attribute>\n";
  };
  std::string x =
      "<?xml version=\"1.0\" ?>\n"
      "<!DOCTYPE Xdmf SYSTEM \"Xdmf.dtd\" []>\n"
      "<Xdmf Version=\"3.0\">\n"
      "  <Domain>\n"
      "    <Grid Name=\"TimeSeries\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
  for (std::size_t k = 0; k < steps_.size(); ++k) {
    x += "    <Grid Name=\"step_" + std::to_string(k) + "\" GridType=\"Uniform\">\n";
    x += "      <Time Value=\"" + number(steps_[k].time) + "\" />\n";
    const bool tri = shape_ == CellShape::kTriangle;
    x += std::string("      <Topology TopologyType=\"") + (tri ? "Triangle" : "Tetrahedron") +
         "\" NumberOfElements=\"" + std::to_string(n_cells_) + "\" NodesPerElement=\"" + (tri ? "3" : "4") +
         "\">\n        " + item(dimensions(n_cells_, tri ? 3 : 4), "Int", "/mesh/topology") + "\n      </Topology>\n";
    x += "      <Geometry GeometryType=\"XYZ\">\n        " + item(dimensions(n_nodes_, 3), "Float", "/mesh/geometry") +
         "\n      </Geometry>\n";
    for (const auto& a : static_) x += attribute(a);
    for (const auto& a : steps_[k].attributes) x += attribute(a);
    x += "    </Grid>\n";
  }
  x += "    </Grid>\n  </Domain>\n</Xdmf>\n";
  OutputSet out;
  const std::string tmp = out.add(xdmf_file());
  write_text_file(tmp, x);
  out.commit();
}

std::vector<double> read_h5_dataset(const std::string& file, const std::string& path, std::vector<std::size_t>* dims) {
  if (!fs::is_regular_file(file)) throw InputError(file, "", "file not found");
  QuietHdf5 quiet;
  if (H5Fis_hdf5(file.c_str()) <= 0) throw InputError(file, "", "not an HDF5 file");
  H5Handle f{H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose};
  if (f.id < 0) throw InputError(file, "", "unreadable HDF5 file");
  H5Handle set{H5Dopen2(f.id, path.c_str(), H5P_DEFAULT), H5Dclose};
  if (set.id < 0) throw InputError(file, "dataset " + path, "absent");
  H5Handle space{H5Dget_space(set.id), H5Sclose};
  const int rank = H5Sget_simple_extent_ndims(space.id);
  if (rank < 0) throw InputError(file, "dataset " + path, "unreadable shape");
  std::vector<hsize_t> shape(std::size_t(std::max(rank, 0)));
  H5Sget_simple_extent_dims(space.id, shape.data(), nullptr);
  std::size_t n = 1;
  for (hsize_t d : shape) n *= std::size_t(d);
  std::vector<double> values(n);
  if (n > 0 && H5Dread(set.id, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()) < 0)
    throw InputError(file, "dataset " + path, "not numeric, or unreadable");
  if (dims) dims->assign(shape.begin(), shape.end());
  return values;
}

std::vector<XdmfStep> read_xdmf_steps(const std::string& xdmf_file) {
  if (!fs::is_regular_file(xdmf_file)) throw InputError(xdmf_file, "", "file not found");
  tinyxml2::XMLDocument doc;
  const tinyxml2::XMLElement* series = temporal_series(doc, xdmf_file);
  std::vector<XdmfStep> steps;
  for (const auto* g = series->FirstChildElement("Grid"); g; g = g->NextSiblingElement("Grid")) {
    XdmfStep s;
    const auto* t = g->FirstChildElement("Time");
    if (!t || t->QueryDoubleAttribute("Value", &s.time) != tinyxml2::XML_SUCCESS)
      throw InputError(xdmf_file, "grid " + std::to_string(steps.size()), "no Time Value");
    for (const auto* a = g->FirstChildElement("Attribute"); a; a = a->NextSiblingElement("Attribute")) {
      const auto* d = a->FirstChildElement("DataItem");
      const char* name = a->Attribute("Name");
      if (!name || !d || !d->GetText())
        throw InputError(xdmf_file, "grid " + std::to_string(steps.size()), "attribute without Name or DataItem");
      std::string text = d->GetText();
      text.erase(0, text.find_first_not_of(" \t\n\r"));
      text.erase(text.find_last_not_of(" \t\n\r") + 1);
      s.attributes[name] = text;
    }
    steps.push_back(std::move(s));
  }
  return steps;
}

std::size_t xdmf_step_at(const std::vector<XdmfStep>& steps, double time, const std::string& xdmf_file,
                         const std::string& option) {
  if (steps.empty()) throw InputError(xdmf_file, "", "no time step");
  if (time < 0) return steps.size() - 1;
  for (std::size_t i = 0; i < steps.size(); ++i)
    if (std::abs(steps[i].time - time) <= 1e-9 * std::max(1.0, std::abs(time))) return i;
  throw InputError(xdmf_file, option + " " + std::to_string(time),
                   "no step at that time (steps from " + std::to_string(steps.front().time) + " to " +
                       std::to_string(steps.back().time) + " s)");
}

std::vector<double> read_xdmf_field(const std::string& xdmf_file, const XdmfStep& step, const std::string& name,
                                    std::vector<std::size_t>* dims) {
  const auto it = step.attributes.find(name);
  if (it == step.attributes.end() || it->second.find(':') == std::string::npos) {
    std::string have;
    for (const auto& kv : step.attributes) have += (have.empty() ? "" : ", ") + kv.first;
    throw InputError(xdmf_file, "step at t = " + std::to_string(step.time),
                     "no field '" + name + "' (the step has: " + have + ")");
  }
  const std::string h5 = (fs::path(xdmf_file).parent_path() / it->second.substr(0, it->second.rfind(':'))).string();
  return read_h5_dataset(h5, it->second.substr(it->second.rfind(':') + 1), dims);
}

}  // namespace tunica::io
