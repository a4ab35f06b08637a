// prestress.h5 (common/io/prestress_file.hpp): the six Voigt components
// round trip in the order of formulation.md 7.1 (checked in the raw dataset),
// and a file for another mesh, of another kind or with a non-finite value
// is refused naming the file.
#include "io/prestress_file.hpp"

#include <cmath>
#include <limits>

#include "core/error.hpp"
#include "fem/quadrature.hpp"
#include "io/fiber_file.hpp"
#include "io/xdmf.hpp"
#include "io_test_util.hpp"
#include "wall_file_testing.hpp"
#include "mesh/fsi_mesher.hpp"

namespace tunica::io::test {
using namespace tunica::data;  // the types these files read and write
namespace {

std::vector<Eigen::Matrix3d> tensors(size_t n) {
  std::vector<Eigen::Matrix3d> s(n);
  for (size_t i = 0; i < n; ++i) {
    const double k = double(i + 1);
    s[i] << 1 * k, 6 * k, 5 * k,  //
        6 * k, 2 * k, 4 * k,      //
        5 * k, 4 * k, 3 * k;      // xx 1, yy 2, zz 3, yz 4, xz 5, xy 6 (times k)
  }
  return s;
}

class io_prestress_file : public ScratchTest {};

TEST_F(io_prestress_file, RoundTripInVoigtOrder) {
  mesh::write_msh(at("mesh.msh"), small_mesh());
  const TetMesh wall = read_msh(at("mesh.msh"), {{"wall"}, {}});
  const auto sigma0 = tensors(wall.tets.size() * fem::kWallQuadraturePoints);
  write_prestress_file(at("prestress.h5"), wall_mesh_signature(wall), sigma0);
  const auto back = read_prestress_file(at("prestress.h5"), read_msh(at("mesh.msh")));
  ASSERT_EQ(back.size(), sigma0.size());
  for (size_t i = 0; i < back.size(); ++i) EXPECT_EQ((back[i] - sigma0[i]).norm(), 0.0) << i;
  const std::vector<double> raw = read_h5_dataset(at("prestress.h5"), "/sigma0");
  ASSERT_EQ(raw.size(), 6 * sigma0.size());
  for (int k = 0; k < 6; ++k) EXPECT_EQ(raw[size_t(k)], double(k + 1)) << "component " << k;
}

TEST_F(io_prestress_file, RefusalsNameTheFile) {
  mesh::write_msh(at("mesh.msh"), small_mesh());
  const TetMesh wall = read_msh(at("mesh.msh"), {{"wall"}, {}});
  const size_t n = wall.tets.size() * fem::kWallQuadraturePoints;
  write_prestress_file(at("prestress.h5"), wall_mesh_signature(wall), tensors(n));
  // A third wall tet (the fluid tet relabelled) is another mesh.
  mesh::FsiMesh bigger = small_mesh();
  bigger.region[0] = 2;
  mesh::write_msh(at("bigger.msh"), bigger);
  std::string e = input_error([&] { read_prestress_file(at("prestress.h5"), read_msh(at("bigger.msh"))); });
  EXPECT_NE(e.find("prestress file written for another mesh"), std::string::npos) << e;
  EXPECT_NE(e.find(at("prestress.h5")), std::string::npos) << e;

  FiberField f;
  f.signature = wall_mesh_signature(wall);
  f.fibers.assign(n, {Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY()});
  write_fiber_file(at("fibers.h5"), f);
  e = input_error([&] { read_prestress_file(at("fibers.h5"), wall); });
  EXPECT_NE(e.find("not a Tunica prestress file"), std::string::npos) << e;

  auto bad = tensors(n);
  bad[7](2, 1) = bad[7](1, 2) = std::numeric_limits<double>::quiet_NaN();
  write_prestress_file(at("nan.h5"), wall_mesh_signature(wall), bad);
  e = input_error([&] { read_prestress_file(at("nan.h5"), wall); });
  EXPECT_NE(e.find("sigma0 [tet 1, point 2]"), std::string::npos) << e;
  EXPECT_NE(input_error([&] { read_prestress_file(at("absent.h5"), wall); }).find("not found"), std::string::npos);
}

}  // namespace
}  // namespace tunica::io::test
