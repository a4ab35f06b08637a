// XDMF (v3) time series over HDF5, for ParaView (architecture.md 1: results.xdmf +
// results.h5). Layout of <stem>.h5:
//   /mesh/geometry          n_nodes x 3 doubles
//   /mesh/topology          n_cells x 4 int64 (tetrahedra, 0-based node ids), or
//                           n_cells x 3 (triangles: a surface series, e.g. the WSS)
//   /mesh/<field>           static fields (e.g. region), referenced by every step
//   /time/<step>            1 double: the time of step <step> (0, 1, 2, ...)
//   /<field>/<step>         n x c doubles (c = 1, 3, 6, 9), n = n_nodes or n_cells
// <stem>.xdmf is a temporal collection of one grid per complete step that
// references those datasets by "<stem>.h5:/path" (relative: the pair can be
// moved together). After each step the HDF5 file is flushed and only then
// the .xdmf rewritten (temporary + rename), so a run stopped between steps
// leaves the last complete step readable; a step cut off half-way is not
// referenced at all.
//
// Parallel: each rank passes its contiguous block of rows with the global
// offset of its first row (a PETSc ownership range), and every call is
// collective over the communicator; the blocks must tile [0, n) exactly.
// With MPI not initialized, MPI_COMM_NULL or one rank, it writes serially.
//
// Resume (a restarted run, solver/checkpoint.hpp): XdmfResume opens an
// existing pair instead, keeps the steps at times <= up_to_time (the
// checkpoint's), deletes the datasets of every later step (listed or cut
// off half-way) and goes on numbering after the kept ones; the mesh and the
// static fields are kept as they are.
// Covered by tests/io/test_xdmf.cpp.
#pragma once
#include <mpi.h>

#include <cstddef>
#include <cstdint>
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace tunica::io {

/// One rank's rows [row_offset, row_offset + n_rows) of a global
/// n x components array; `data` is row-major, n_rows x components.
template <class T>
struct Rows {
  const T* data = nullptr;
  std::size_t n_rows = 0;
  std::size_t row_offset = 0;
};

/// Rows [first, second) of n for rank `rank` of `size`: even contiguous
/// blocks that tile [0, n), for data every rank holds in full.
inline std::pair<std::size_t, std::size_t> row_block(std::size_t n, int rank, int size) {
  return {n * std::size_t(rank) / std::size_t(size), n * std::size_t(rank + 1) / std::size_t(size)};
}

enum class Center { kNode, kCell };
/// The cells of the series: volume (4 nodes) or surface (3 nodes).
enum class CellShape { kTetrahedron, kTriangle };

/// Continue an existing series (see above) instead of creating it.
struct XdmfResume {
  bool enabled = false;
  double up_to_time = 0;
};

class XdmfWriter {
 public:
  /// Creates (truncates) <stem>.h5; <stem>.xdmf appears at the first end_step().
  /// With `resume`: opens the existing pair (InputError naming the .xdmf if
  /// it is missing or not ours) and keeps its steps up to resume.up_to_time.
  explicit XdmfWriter(const std::string& stem, MPI_Comm comm = MPI_COMM_WORLD, XdmfResume resume = {});
  ~XdmfWriter();
  XdmfWriter(const XdmfWriter&) = delete;
  XdmfWriter& operator=(const XdmfWriter&) = delete;

  /// Once, before any step (not when resuming): point coordinates (x, y, z
  /// per row) and cells (4 global node ids per row for tetrahedra, 3 for
  /// triangles).
  void write_mesh(const Rows<double>& points, const Rows<std::int64_t>& cells,
                  CellShape shape = CellShape::kTetrahedron);
  /// A field that does not change (region id, element volume): written once
  /// under /mesh/<name>, shown at every step.
  void write_static(const std::string& name, Center center, int components, const Rows<double>& rows);

  /// Opens step n_steps() at `time`.
  void begin_step(double time);
  /// A nodal or cell field of the open step. components: 1 (Scalar),
  /// 3 (Vector), 6 (Tensor6, ParaView's order xx, yy, zz, xy, yz, xz),
  /// 9 (Tensor, row-major).
  void write_field(const std::string& name, Center center, int components, const Rows<double>& rows);
  /// Closes the step: flushes <stem>.h5, then rewrites <stem>.xdmf atomically.
  void end_step();

  int n_steps() const { return int(steps_.size()); }
  std::string h5_file() const { return stem_ + ".h5"; }
  std::string xdmf_file() const { return stem_ + ".xdmf"; }

 private:
  struct Attribute {
    std::string name, path;
    Center center;
    int components;
  };
  struct Step {
    double time;
    std::vector<Attribute> attributes;
  };
  // Collective write of one dataset; returns its global row count, which
  // must equal `expected` unless that is 0.
  template <class T>
  std::size_t write_rows(const std::string& path, int components, const Rows<T>& rows, std::size_t expected);
  void check_field(const std::string& name, int components) const;
  void write_xdmf() const;
  void resume(double up_to_time);

  std::string stem_;
  MPI_Comm comm_ = MPI_COMM_NULL;
  bool parallel_ = false;
  int rank_ = 0;
  std::int64_t file_ = -1;  // hid_t
  std::size_t n_nodes_ = 0, n_cells_ = 0;
  CellShape shape_ = CellShape::kTetrahedron;
  std::vector<Attribute> static_;
  std::vector<Step> steps_;
  bool step_open_ = false;
};

/// A whole dataset of an HDF5 file as doubles, row-major (integer datasets
/// are converted); `dims` receives its shape. InputError naming the file and
/// the dataset if either is missing. Serial: for tests, restart, tools.
std::vector<double> read_h5_dataset(const std::string& file, const std::string& path,
                                    std::vector<std::size_t>* dims = nullptr);

/// What an .xdmf written by XdmfWriter lists: per step its time and, per
/// attribute name, the dataset "<file>.h5:/path" (file relative to the .xdmf).
struct XdmfStep {
  double time = 0;
  std::map<std::string, std::string> attributes;
};
/// InputError naming the file if it is missing or not such an XDMF file.
std::vector<XdmfStep> read_xdmf_steps(const std::string& xdmf_file);

/// The index of the step at `time` (within 1e-9 relative; `time` < 0: the
/// last); InputError naming `option` and the steps' range if there is none.
std::size_t xdmf_step_at(const std::vector<XdmfStep>& steps, double time, const std::string& xdmf_file,
                         const std::string& option = "time");

/// Field `name` of `step` of `xdmf_file` (its dataset in the .h5 the step
/// names); InputError naming the step and the fields it has if absent.
std::vector<double> read_xdmf_field(const std::string& xdmf_file, const XdmfStep& step, const std::string& name,
                                    std::vector<std::size_t>* dims = nullptr);

}  // namespace tunica::io
