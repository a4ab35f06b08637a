#include "io/prestress_file.hpp"

#include <cmath>
#include <stdexcept>

#include "core/error.hpp"
#include "fem/quadrature.hpp"

namespace tunica::io {

using data::TetMesh;

namespace {

constexpr const char* kFormat = "tunica-prestress";
constexpr int kPoints = fem::kWallQuadraturePoints;
// Voigt order of formulation.md 7.1: xx, yy, zz, yz, xz, xy.
constexpr int kRow[6] = {0, 1, 2, 1, 0, 0}, kCol[6] = {0, 1, 2, 2, 2, 1};

}  // namespace

void write_prestress_file(const std::string& file, const MeshSignature& signature,
                          const std::vector<Eigen::Matrix3d>& sigma0) {
  if (sigma0.size() != size_t(signature.n_wall_tets) * kPoints)
    throw std::invalid_argument("write_prestress_file: need " + std::to_string(kPoints) + " tensors per wall tet");
  WallDataset d{"/sigma0", 6, {}};
  d.values.reserve(sigma0.size() * 6);
  for (const Eigen::Matrix3d& s : sigma0)
    for (int k = 0; k < 6; ++k) d.values.push_back(0.5 * (s(kRow[k], kCol[k]) + s(kCol[k], kRow[k])));
  write_wall_quadrature_file(file, kFormat, signature, {d});
}

std::vector<Eigen::Matrix3d> read_prestress_file(const std::string& file, const TetMesh& mesh) {
  const WallQuadratureFile f(file, kFormat, "prestress", mesh);
  const std::vector<double> v = f.read("/sigma0", 6);
  std::vector<Eigen::Matrix3d> sigma0(v.size() / 6);
  for (size_t i = 0; i < sigma0.size(); ++i) {
    for (int k = 0; k < 6; ++k) {
      const double x = v[6 * i + size_t(k)];
      if (!std::isfinite(x))
        throw InputError(file, "dataset sigma0 [tet " + std::to_string(i / kPoints) + ", point " +
                                   std::to_string(i % kPoints) + "]",
                         "not a finite value");
      sigma0[i](kRow[k], kCol[k]) = sigma0[i](kCol[k], kRow[k]) = x;
    }
  }
  return sigma0;
}

}  // namespace tunica::io
