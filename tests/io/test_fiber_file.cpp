// fibers.h5 (common/io/fiber_file.hpp): round trip, the mesh signature is the
// same for the whole mesh and the wall only and changes with the wall's
// connectivity, and every refusal names the file.
#include "io/fiber_file.hpp"

#include <hdf5.h>

#include "core/error.hpp"
#include "fem/quadrature.hpp"
#include "io/xdmf.hpp"
#include "io_test_util.hpp"
#include "wall_file_testing.hpp"
#include "mesh/fsi_mesher.hpp"

namespace tunica::io::test {
using namespace tunica::data;  // the types these files read and write
namespace {

FiberField field_for(const TetMesh& wall) {
  FiberField f;
  f.signature = fiber_mesh_signature(wall);
  for (size_t e = 0; e < wall.tets.size() * fem::kWallQuadraturePoints; ++e)
    f.fibers.push_back({Eigen::Vector3d(std::cos(0.1 * e), std::sin(0.1 * e), 0), Eigen::Vector3d::UnitZ()});
  return f;
}

class io_fiber_file : public ScratchTest {};

TEST_F(io_fiber_file, RoundTripAndSignature) {
  mesh::write_msh(at("mesh.msh"), small_mesh());
  const TetMesh all = read_msh(at("mesh.msh")), wall = read_msh(at("mesh.msh"), {{"wall"}, {}});
  const MeshSignature s = fiber_mesh_signature(wall);
  EXPECT_EQ(s, fiber_mesh_signature(all));
  EXPECT_EQ(s.n_nodes, 6);
  EXPECT_EQ(s.n_wall_tets, 2);
  FiberField f = field_for(wall);
  f.points.assign(f.fibers.size(), Eigen::Vector3d(1, 2, 3));
  write_fiber_file(at("fibers.h5"), f);
  const auto back = read_fiber_file(at("fibers.h5"), wall);
  ASSERT_EQ(back.size(), f.fibers.size());
  for (size_t i = 0; i < back.size(); ++i) {
    EXPECT_EQ(back[i].a0, f.fibers[i].a0);
    EXPECT_EQ(back[i].b0, f.fibers[i].b0);
    EXPECT_TRUE(back[i].n0.isZero());  // no /e_r in this file
  }
  // With the local basis, each pair carries its wall normal e_r.
  f.e_r.assign(f.fibers.size(), Eigen::Vector3d(0, 0.6, 0.8));
  f.e_c = f.e_a = f.e_r;
  write_fiber_file(at("fibers.h5"), f);
  for (const auto& p : read_fiber_file(at("fibers.h5"), wall)) EXPECT_EQ(p.n0, Eigen::Vector3d(0, 0.6, 0.8));
  std::vector<size_t> dims;
  read_h5_dataset(at("fibers.h5"), "/fiber_a0", &dims);
  EXPECT_EQ(dims, (std::vector<size_t>{2, 5, 3}));
  read_h5_dataset(at("fibers.h5"), "/quadrature_points", &dims);
  EXPECT_EQ(dims, (std::vector<size_t>{2, 5, 3}));
}

TEST_F(io_fiber_file, RefusesFibresOfAnotherMesh) {
  mesh::write_msh(at("mesh.msh"), small_mesh());
  const TetMesh wall = read_msh(at("mesh.msh"), {{"wall"}, {}});
  write_fiber_file(at("fibers.h5"), field_for(wall));
  // Same counts, other connectivity: the hash tells them apart.
  mesh::FsiMesh other = small_mesh();
  other.tets[2] = {2, 1, 5, 4};  // the same tetrahedron, nodes in another (even) order
  mesh::write_msh(at("other.msh"), other);
  const TetMesh other_wall = read_msh(at("other.msh"), {{"wall"}, {}});
  EXPECT_NE(fiber_mesh_signature(other_wall).wall_connectivity_hash, fiber_mesh_signature(wall).wall_connectivity_hash);
  const std::string e = input_error([&] { read_fiber_file(at("fibers.h5"), other_wall); });
  EXPECT_NE(e.find("fibre file written for another mesh"), std::string::npos) << e;
  EXPECT_NE(e.find(at("fibers.h5")), std::string::npos) << e;
}

TEST_F(io_fiber_file, RefusesBadFiles) {
  mesh::write_msh(at("mesh.msh"), small_mesh());
  const TetMesh wall = read_msh(at("mesh.msh"), {{"wall"}, {}});
  EXPECT_NE(input_error([&] { read_fiber_file(at("absent.h5"), wall); }).find("not found"), std::string::npos);
  spit(at("text.h5"), "not hdf5");
  EXPECT_NE(input_error([&] { read_fiber_file(at("text.h5"), wall); }).find("not an HDF5 file"), std::string::npos);
  // An HDF5 file that is not a fibre file.
  {
    const hid_t f = H5Fcreate(at("plain.h5").c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
    H5Fclose(f);
  }
  EXPECT_NE(input_error([&] { read_fiber_file(at("plain.h5"), wall); }).find("not a Tunica fibre file"),
            std::string::npos);
  // Not unit vectors.
  FiberField f = field_for(wall);
  f.fibers[7].b0 = Eigen::Vector3d(0, 0, 2);
  write_fiber_file(at("long.h5"), f);
  const std::string e = input_error([&] { read_fiber_file(at("long.h5"), wall); });
  EXPECT_NE(e.find("fiber_b0 [tet 1, point 2]"), std::string::npos) << e;
  EXPECT_NE(e.find("not a unit vector"), std::string::npos) << e;
}

}  // namespace
}  // namespace tunica::io::test
