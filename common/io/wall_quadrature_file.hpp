// HDF5 files of values at the wall's quadrature points: fibers.h5
// (io/fiber_file.hpp) and prestress.h5 (io/prestress_file.hpp) share this
// layout and its checks, so that a file written for one mesh is refused on
// another.
//
// Datasets (float64, row-major): [n_wall_tets, 5, components], tetrahedron
// k being the k-th wall tetrahedron of read_msh, points in the order of
// fem::TetQuadrature::xi.
// Attributes of the root group:
//   format (the kind of file), version 1,
//   quadrature_rule "tet5-degree3" (fem::kWallQuadrature), n_quadrature_points 5,
//   mesh_n_nodes      nodes of the whole mesh.msh (every region),
//   mesh_n_wall_tets  tetrahedra of the `wall` region,
//   wall_connectivity_fnv1a64  "0x%016x": FNV-1a (64 bit) of the wall
//     tetrahedra's node ids in the whole-mesh numbering, 0-based, as int64
//     little-endian, 4 per tetrahedron in read_msh order.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "io/msh_reader.hpp"

namespace tunica::io {

struct MeshSignature {
  std::int64_t n_nodes = 0;     ///< of the whole mesh
  std::int64_t n_wall_tets = 0;
  std::uint64_t wall_connectivity_hash = 0;
  bool operator==(const MeshSignature& o) const {
    return n_nodes == o.n_nodes && n_wall_tets == o.n_wall_tets && wall_connectivity_hash == o.wall_connectivity_hash;
  }
};

/// The signature of `mesh`'s `wall` region, read whole or wall only (the
/// same value either way). InputError if the mesh has no `wall` region.
MeshSignature wall_mesh_signature(const data::TetMesh& mesh);

/// One dataset: `components` values per point, tetrahedron-major
/// (values.size() = n_wall_tets * 5 * components).
struct WallDataset {
  std::string name;  ///< "/fiber_a0"
  int components = 3;
  std::vector<double> values;
};

/// Writes the datasets under the header above (through a temporary name:
/// the file appears complete or not at all).
void write_wall_quadrature_file(const std::string& file, const std::string& format, const MeshSignature& signature,
                                const std::vector<WallDataset>& datasets);

/// An opened file whose format, rule and signature matched `mesh` (read
/// with its `wall` region). InputError naming the file for: absent, not
/// HDF5, another format ("not a Tunica <noun> file"), another quadrature
/// rule, another mesh ("<noun> written for another mesh").
class WallQuadratureFile {
 public:
  WallQuadratureFile(const std::string& file, const std::string& format, const std::string& noun, const data::TetMesh& mesh);
  ~WallQuadratureFile();
  WallQuadratureFile(const WallQuadratureFile&) = delete;
  WallQuadratureFile& operator=(const WallQuadratureFile&) = delete;

  bool has(const std::string& name) const;
  /// The dataset `name`; InputError if absent or not [n_wall_tets, 5, components].
  std::vector<double> read(const std::string& name, int components) const;
  std::int64_t n_wall_tets() const { return n_wall_tets_; }
  const std::string& file() const { return file_; }

 private:
  std::string file_;
  std::int64_t n_wall_tets_ = 0;
  std::int64_t handle_ = -1;  // hid_t
};

}  // namespace tunica::io
