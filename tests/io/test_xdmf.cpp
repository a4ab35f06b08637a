// XdmfWriter (common/io/xdmf.hpp): a 3-step series read back through an
// independent parse of the .xdmf (tinyxml2) and the HDF5 C API; a copy taken
// after step 2, while the writer is still open, opens with 2 complete steps;
// misuse is refused; and (if mpirun exists) two ranks writing their row
// blocks collectively produce the same file one rank would.
#include "io/xdmf.hpp"

#include <hdf5.h>
#include <mpi.h>
#include <tinyxml2.h>

#include <cstdlib>
#include <filesystem>

#include "../support/testing.hpp"
#include "core/error.hpp"
#include "io_test_util.hpp"

namespace tunica::io::test {
namespace {

constexpr std::size_t kNodes = 7, kCells = 3;

// Deterministic contents: value of (step, field, row, component).
double value(int step, int field, std::size_t row, int component) {
  return 1000.0 * step + 100.0 * field + 10.0 * double(row) + component + 0.25;
}

std::vector<double> global_rows(int step, int field, std::size_t n, int components) {
  std::vector<double> v;
  for (std::size_t r = 0; r < n; ++r)
    for (int c = 0; c < components; ++c) v.push_back(value(step, field, r, c));
  return v;
}

std::vector<double> points() {
  std::vector<double> p;
  for (std::size_t i = 0; i < kNodes; ++i) p.insert(p.end(), {double(i), 0.5 * double(i * i), -double(i) / 3.0});
  return p;
}
const std::vector<std::int64_t> kTets = {0, 1, 2, 3, 1, 2, 3, 4, 3, 4, 5, 6};

struct Field {
  const char* name;
  Center center;
  int components;
};
const std::vector<Field> kFields = {{"velocity", Center::kNode, 3},
                                    {"pressure", Center::kNode, 1},
                                    {"cauchy_stress", Center::kCell, 9},
                                    {"prestress", Center::kCell, 6}};

// Rows [begin, end) of a global row-major array.
template <class T>
Rows<T> block(const std::vector<T>& v, int components, std::size_t begin, std::size_t end) {
  return {v.data() + begin * std::size_t(components), end - begin, begin};
}

// Writes step `step` with this rank's share [node_begin, node_end), [cell_begin, cell_end).
void write_step(XdmfWriter& w, int step, std::size_t node_begin, std::size_t node_end, std::size_t cell_begin,
                std::size_t cell_end) {
  w.begin_step(0.1 * step);
  for (std::size_t f = 0; f < kFields.size(); ++f) {
    const auto& field = kFields[f];
    const bool node = field.center == Center::kNode;
    const auto v = global_rows(step, int(f), node ? kNodes : kCells, field.components);
    w.write_field(field.name, field.center, field.components,
                  block(v, field.components, node ? node_begin : cell_begin, node ? node_end : cell_end));
  }
  w.end_step();
}

void write_mesh(XdmfWriter& w, std::size_t node_begin, std::size_t node_end, std::size_t cell_begin,
                std::size_t cell_end) {
  const auto p = points();
  w.write_mesh(block(p, 3, node_begin, node_end), block(kTets, 4, cell_begin, cell_end));
  std::vector<double> region = {1, 1, 2};
  w.write_static("region", Center::kCell, 1, block(region, 1, cell_begin, cell_end));
}

// ---- Independent readers: tinyxml2 and the HDF5 C API ----------------------

std::vector<double> h5_read(const std::string& file, const std::string& path, std::vector<hsize_t>& dims) {
  const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  EXPECT_GE(f, 0) << file;
  const hid_t d = H5Dopen2(f, path.c_str(), H5P_DEFAULT);
  EXPECT_GE(d, 0) << path;
  const hid_t s = H5Dget_space(d);
  dims.assign(std::size_t(H5Sget_simple_extent_ndims(s)), 0);
  H5Sget_simple_extent_dims(s, dims.data(), nullptr);
  std::vector<double> v(std::size_t(H5Sget_simple_extent_npoints(s)));
  EXPECT_GE(H5Dread(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()), 0);
  H5Sclose(s);
  H5Dclose(d);
  H5Fclose(f);
  return v;
}

// Splits "file.h5:/path" into the .h5 next to the .xdmf and the dataset path.
std::pair<std::string, std::string> reference(const fs::path& xdmf, const std::string& text) {
  std::string t = text;
  t.erase(0, t.find_first_not_of(" \n\t"));
  t.erase(t.find_last_not_of(" \n\t") + 1);
  const auto colon = t.find(':');
  return {(xdmf.parent_path() / t.substr(0, colon)).string(), t.substr(colon + 1)};
}

// Every grid of the .xdmf: its time and datasets agree with what was written.
void check_series(const fs::path& xdmf, int n_steps) {
  tinyxml2::XMLDocument doc;
  ASSERT_EQ(doc.LoadFile(xdmf.c_str()), tinyxml2::XML_SUCCESS) << xdmf;
  const auto* series = doc.FirstChildElement("Xdmf")->FirstChildElement("Domain")->FirstChildElement("Grid");
  ASSERT_NE(series, nullptr);
  EXPECT_STREQ(series->Attribute("CollectionType"), "Temporal");
  int step = 0;
  for (const auto* g = series->FirstChildElement("Grid"); g; g = g->NextSiblingElement("Grid"), ++step) {
    EXPECT_DOUBLE_EQ(g->FirstChildElement("Time")->DoubleAttribute("Value"), 0.1 * step);
    std::vector<hsize_t> dims;
    const auto* topology = g->FirstChildElement("Topology");
    EXPECT_STREQ(topology->Attribute("TopologyType"), "Tetrahedron");
    EXPECT_EQ(topology->UnsignedAttribute("NumberOfElements"), kCells);
    auto [h5, path] = reference(xdmf, topology->FirstChildElement("DataItem")->GetText());
    const auto tets = h5_read(h5, path, dims);
    ASSERT_EQ(tets.size(), kTets.size());
    for (std::size_t i = 0; i < tets.size(); ++i) EXPECT_EQ(tets[i], double(kTets[i]));
    std::tie(h5, path) = reference(xdmf, g->FirstChildElement("Geometry")->FirstChildElement("DataItem")->GetText());
    EXPECT_EQ(h5_read(h5, path, dims), points());
    EXPECT_EQ(dims, (std::vector<hsize_t>{kNodes, 3}));
    std::size_t seen = 0;
    for (const auto* a = g->FirstChildElement("Attribute"); a; a = a->NextSiblingElement("Attribute")) {
      const std::string name = a->Attribute("Name");
      std::tie(h5, path) = reference(xdmf, a->FirstChildElement("DataItem")->GetText());
      const auto v = h5_read(h5, path, dims);
      if (name == "region") {
        EXPECT_EQ(v, (std::vector<double>{1, 1, 2}));
        EXPECT_STREQ(a->Attribute("Center"), "Cell");
        continue;
      }
      const auto f = std::find_if(kFields.begin(), kFields.end(), [&](const Field& x) { return name == x.name; });
      ASSERT_NE(f, kFields.end()) << name;
      ++seen;
      const bool node = f->center == Center::kNode;
      EXPECT_EQ(path, "/" + name + "/" + std::to_string(step));
      EXPECT_STREQ(a->Attribute("Center"), node ? "Node" : "Cell");
      const char* type = f->components == 1 ? "Scalar" : f->components == 3 ? "Vector"
                         : f->components == 6 ? "Tensor6" : "Tensor";
      EXPECT_STREQ(a->Attribute("AttributeType"), type);
      EXPECT_EQ(v, global_rows(step, int(f - kFields.begin()), node ? kNodes : kCells, f->components)) << name;
      EXPECT_EQ(dims[0], node ? kNodes : kCells);
    }
    EXPECT_EQ(seen, kFields.size());
  }
  EXPECT_EQ(step, n_steps);
}

class io_xdmf : public ScratchTest {};

}  // namespace

TEST_F(io_xdmf, ThreeStepsAndACopyTakenAfterStepTwo) {
  const fs::path copy = dir_ / "copy";
  fs::create_directories(copy);
  {
    XdmfWriter w(at("results"));
    write_mesh(w, 0, kNodes, 0, kCells);
    EXPECT_FALSE(fs::exists(at("results.xdmf")));  // nothing to show before a complete step
    for (int step = 0; step < 3; ++step) {
      write_step(w, step, 0, kNodes, 0, kCells);
      if (step == 1) {  // a run stopped here: what is on disk must open
        fs::copy_file(at("results.xdmf"), copy / "results.xdmf");
        fs::copy_file(at("results.h5"), copy / "results.h5");
      }
    }
    EXPECT_EQ(w.n_steps(), 3);
  }
  check_series(copy / "results.xdmf", 2);
  check_series(at("results.xdmf"), 3);
  // No temporary left next to the .xdmf.
  for (const auto& e : fs::directory_iterator(dir_)) EXPECT_EQ(e.path().filename().string().find(".tmp"), std::string::npos);
}

TEST_F(io_xdmf, ReadersForTestsAndRestart) {
  {
    XdmfWriter w(at("run/results"));  // creates the folder
    write_mesh(w, 0, kNodes, 0, kCells);
    write_step(w, 0, 0, kNodes, 0, kCells);
    write_step(w, 1, 0, kNodes, 0, kCells);
  }
  std::vector<std::size_t> dims;
  EXPECT_EQ(read_h5_dataset(at("run/results.h5"), "/velocity/1", &dims), global_rows(1, 0, kNodes, 3));
  EXPECT_EQ(dims, (std::vector<std::size_t>{kNodes, 3}));
  EXPECT_EQ(read_h5_dataset(at("run/results.h5"), "/time/1"), std::vector<double>{0.1});
  const auto topology = read_h5_dataset(at("run/results.h5"), "/mesh/topology", &dims);
  EXPECT_EQ(dims, (std::vector<std::size_t>{kCells, 4}));
  EXPECT_EQ(topology[5], 2.0);
  const auto steps = read_xdmf_steps(at("run/results.xdmf"));
  ASSERT_EQ(steps.size(), 2u);
  EXPECT_DOUBLE_EQ(steps[1].time, 0.1);
  EXPECT_EQ(steps[1].attributes.at("pressure"), "results.h5:/pressure/1");
  EXPECT_EQ(steps[0].attributes.at("region"), "results.h5:/mesh/region");
  EXPECT_THROW(read_h5_dataset(at("run/results.h5"), "/velocity/7"), InputError);
  EXPECT_THROW(read_h5_dataset(at("run/none.h5"), "/velocity/0"), InputError);
  spit(at("run/text.h5"), "not hdf5");
  EXPECT_THROW(read_h5_dataset(at("run/text.h5"), "/x"), InputError);
  EXPECT_THROW(read_xdmf_steps(at("run/none.xdmf")), InputError);
  spit(at("run/bad.xdmf"), "<Xdmf><Domain/></Xdmf>");
  EXPECT_THROW(read_xdmf_steps(at("run/bad.xdmf")), InputError);
}

TEST_F(io_xdmf, AStepCutOffHalfWayIsNotListed) {
  {
    XdmfWriter w(at("results"));
    write_mesh(w, 0, kNodes, 0, kCells);
    write_step(w, 0, 0, kNodes, 0, kCells);
    w.begin_step(0.1);
    const auto v = global_rows(1, 0, kNodes, 3);
    w.write_field("velocity", Center::kNode, 3, block(v, 3, 0, kNodes));
  }  // destroyed with the step open (an exception in the solver)
  EXPECT_EQ(read_xdmf_steps(at("results.xdmf")).size(), 1u);
}

TEST_F(io_xdmf, RefusesMisuse) {
  XdmfWriter w(at("results"));
  const auto v = global_rows(0, 0, kNodes, 3);
  EXPECT_THROW(w.begin_step(0), std::logic_error);  // no mesh yet
  write_mesh(w, 0, kNodes, 0, kCells);
  EXPECT_THROW(w.write_field("velocity", Center::kNode, 3, block(v, 3, 0, kNodes)), std::logic_error);
  w.begin_step(0);
  EXPECT_THROW(w.write_field("velocity", Center::kCell, 3, block(v, 3, 0, kNodes)), std::invalid_argument);
  EXPECT_THROW(w.write_field("velocity", Center::kNode, 3, block(v, 3, 1, kNodes)), std::invalid_argument);
  EXPECT_THROW(w.write_field("velocity", Center::kNode, 4, block(v, 3, 0, 5)), std::invalid_argument);
  EXPECT_THROW(w.write_field("a/b", Center::kNode, 3, block(v, 3, 0, kNodes)), std::invalid_argument);
  EXPECT_THROW(w.write_field("region", Center::kCell, 1, block(v, 1, 0, kCells)), std::invalid_argument);
  w.write_field("velocity", Center::kNode, 3, block(v, 3, 0, kNodes));
  EXPECT_THROW(w.write_field("velocity", Center::kNode, 3, block(v, 3, 0, kNodes)), std::invalid_argument);
  w.end_step();
  XdmfWriter bad(at("bad"));
  const auto p = points();
  const std::vector<std::int64_t> tets = {0, 1, 2, 7};
  EXPECT_THROW(bad.write_mesh(block(p, 3, 0, kNodes), block(tets, 4, 0, 1)), std::invalid_argument);
}

// A restart: the series is reopened at step 1's time; steps 2 and a
// half-written 3 go (their datasets too), new steps 2, 3 follow, and the
// whole reads as if written in one go.
TEST_F(io_xdmf, ResumeKeepsTheStepsUpToATime) {
  {
    XdmfWriter w(at("results"));
    write_mesh(w, 0, kNodes, 0, kCells);
    for (int step = 0; step < 3; ++step) write_step(w, step, 0, kNodes, 0, kCells);
    w.begin_step(0.3);
    const auto v = global_rows(9, 0, kNodes, 3);  // stale values under /velocity/3
    w.write_field("velocity", Center::kNode, 3, block(v, 3, 0, kNodes));
  }
  {
    XdmfWriter w(at("results"), MPI_COMM_NULL, {true, 0.1});
    EXPECT_EQ(w.n_steps(), 2);
    EXPECT_EQ(read_xdmf_steps(at("results.xdmf")).size(), 2u);
    std::vector<hsize_t> dims;
    const hid_t f = H5Fopen(at("results.h5").c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    EXPECT_LE(H5Lexists(f, "/velocity/2", H5P_DEFAULT), 0);
    EXPECT_LE(H5Lexists(f, "/velocity/3", H5P_DEFAULT), 0);
    EXPECT_GT(H5Lexists(f, "/velocity/1", H5P_DEFAULT), 0);
    H5Fclose(f);
    for (int step = 2; step < 4; ++step) write_step(w, step, 0, kNodes, 0, kCells);
  }
  check_series(at("results.xdmf"), 4);
  EXPECT_THROW(XdmfWriter(at("none"), MPI_COMM_NULL, {true, 0.0}), InputError);
}

TEST_F(io_xdmf, TriangleSurfaceSeries) {
  const auto p = points();
  const std::vector<std::int64_t> tris = {0, 1, 2, 2, 3, 4};
  {
    XdmfWriter w(at("surface"));
    w.write_mesh(block(p, 3, 0, kNodes), block(tris, 3, 0, 2), CellShape::kTriangle);
    w.begin_step(0.5);
    const std::vector<double> wss = {1, 2, 3, 4, 5, 6};
    w.write_field("wss_face", Center::kCell, 3, block(wss, 3, 0, 2));
    w.end_step();
  }
  tinyxml2::XMLDocument doc;
  ASSERT_EQ(doc.LoadFile(at("surface.xdmf").c_str()), tinyxml2::XML_SUCCESS);
  const auto* g = doc.FirstChildElement("Xdmf")->FirstChildElement("Domain")->FirstChildElement("Grid")->FirstChildElement("Grid");
  const auto* topology = g->FirstChildElement("Topology");
  EXPECT_STREQ(topology->Attribute("TopologyType"), "Triangle");
  EXPECT_EQ(topology->UnsignedAttribute("NodesPerElement"), 3u);
  EXPECT_EQ(topology->UnsignedAttribute("NumberOfElements"), 2u);
  std::vector<std::size_t> dims;
  EXPECT_EQ(read_h5_dataset(at("surface.h5"), "/mesh/topology", &dims), (std::vector<double>{0, 1, 2, 2, 3, 4}));
  EXPECT_EQ(dims, (std::vector<std::size_t>{2, 3}));
  {
    XdmfWriter w(at("surface"), MPI_COMM_NULL, {true, 1.0});  // resumes a surface series as one
    w.begin_step(1.5);
    const std::vector<double> wss = {0, 0, 0, 1, 1, 1};
    w.write_field("wss_face", Center::kCell, 3, block(wss, 3, 0, 2));
    w.end_step();
  }
  tinyxml2::XMLDocument again;
  ASSERT_EQ(again.LoadFile(at("surface.xdmf").c_str()), tinyxml2::XML_SUCCESS);
  const auto steps = read_xdmf_steps(at("surface.xdmf"));
  ASSERT_EQ(steps.size(), 2u);
  EXPECT_EQ(steps[1].attributes.at("wss_face"), "surface.h5:/wss_face/1");
  const auto* g2 = again.FirstChildElement("Xdmf")->FirstChildElement("Domain")->FirstChildElement("Grid")->FirstChildElement("Grid")->NextSiblingElement("Grid");
  EXPECT_STREQ(g2->FirstChildElement("Topology")->Attribute("TopologyType"), "Triangle");
}

// ---- Two ranks: this binary runs itself under mpirun -----------------------

// Each rank writes its share; rank 0 holds no cell rows (a rank with nothing
// still takes part in the collective writes).
TEST(io_xdmf_mpi, Child) {
  const char* stem = std::getenv("TUNICA_XDMF_MPI_STEM");
  if (!stem) GTEST_SKIP() << "run by io_xdmf_mpi.TwoRanksWriteTheOneRankFile under mpirun";
  MPI_Init(nullptr, nullptr);
  int rank = 0, size = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  ASSERT_EQ(size, 2);
  const std::size_t split = 3;
  const auto nodes = rank == 0 ? std::make_pair(std::size_t(0), split) : std::make_pair(split, kNodes);
  const auto cells = rank == 0 ? std::make_pair(std::size_t(0), std::size_t(0)) : std::make_pair(std::size_t(0), kCells);
  {
    XdmfWriter w(stem, MPI_COMM_WORLD);
    write_mesh(w, nodes.first, nodes.second, cells.first, cells.second);
    for (int step = 0; step < 3; ++step) write_step(w, step, nodes.first, nodes.second, cells.first, cells.second);
  }
  MPI_Finalize();
}

TEST_F(io_xdmf, TwoRanksWriteTheOneRankFile) {
  if (std::system("mpirun --version >/dev/null 2>&1") != 0) GTEST_SKIP() << "no mpirun: two-rank test skipped";
  const std::string self = fs::read_symlink("/proc/self/exe").string();
  const std::string command =
      "OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1 "
      "TUNICA_XDMF_MPI_STEM=" + at("parallel") +
      " mpirun --oversubscribe -np 2 -x TUNICA_XDMF_MPI_STEM " + self + " --gtest_filter=io_xdmf_mpi.Child";
  const auto r = tunica::testing::run(command);
  ASSERT_EQ(r.code, 0) << command << "\n" << r.output;
  check_series(at("parallel.xdmf"), 3);
}

}  // namespace tunica::io::test
