#include "io/fiber_file.hpp"

#include <cmath>

#include "core/error.hpp"
#include "fem/quadrature.hpp"

namespace tunica::io {

using data::TetMesh;

namespace {

constexpr const char* kFormat = "tunica-fibers";
constexpr int kPoints = fem::kWallQuadraturePoints;

WallDataset vectors(const char* name, const std::vector<Eigen::Vector3d>& v) {
  WallDataset d{name, 3, {}};
  d.values.reserve(v.size() * 3);
  for (const auto& x : v) d.values.insert(d.values.end(), {x.x(), x.y(), x.z()});
  return d;
}

std::vector<Eigen::Vector3d> vectors(const std::vector<double>& data) {
  std::vector<Eigen::Vector3d> v(data.size() / 3);
  for (size_t i = 0; i < v.size(); ++i) v[i] = Eigen::Vector3d(data[3 * i], data[3 * i + 1], data[3 * i + 2]);
  return v;
}

}  // namespace

void write_fiber_file(const std::string& file, const FiberField& field) {
  if (field.fibers.size() != size_t(field.signature.n_wall_tets) * kPoints)
    throw std::invalid_argument("write_fiber_file: need " + std::to_string(kPoints) + " fibre pairs per wall tet");
  std::vector<Eigen::Vector3d> a(field.fibers.size()), b(field.fibers.size());
  for (size_t i = 0; i < a.size(); ++i) a[i] = field.fibers[i].a0, b[i] = field.fibers[i].b0;
  std::vector<WallDataset> sets{vectors("/fiber_a0", a), vectors("/fiber_b0", b)};
  const std::pair<const char*, const std::vector<Eigen::Vector3d>*> extras[] = {
      {"/e_r", &field.e_r}, {"/e_c", &field.e_c}, {"/e_a", &field.e_a}, {"/quadrature_points", &field.points}};
  for (const auto& [name, v] : extras)
    if (!v->empty()) sets.push_back(vectors(name, *v));
  write_wall_quadrature_file(file, kFormat, field.signature, sets);
}

std::vector<material::FiberPair> read_fiber_file(const std::string& file, const TetMesh& mesh) {
  const WallQuadratureFile f(file, kFormat, "fibre", mesh);
  const auto a = vectors(f.read("/fiber_a0", 3));
  const auto b = vectors(f.read("/fiber_b0", 3));
  // The wall normal, for a non-symmetric dispersion (FiberPair::n0 stays 0 without it).
  const auto n = f.has("/e_r") ? vectors(f.read("/e_r", 3)) : std::vector<Eigen::Vector3d>(a.size(), Eigen::Vector3d::Zero());
  std::vector<material::FiberPair> fibers(a.size());
  for (size_t i = 0; i < a.size(); ++i) {
    for (const auto& [name, v] : {std::make_pair("fiber_a0", &a[i]), std::make_pair("fiber_b0", &b[i])})
      if (!(std::abs(v->norm() - 1.0) <= 1e-6))
        throw InputError(file, std::string("dataset ") + name + " [tet " + std::to_string(i / kPoints) + ", point " +
                                   std::to_string(i % kPoints) + "]",
                         "not a unit vector (length " + std::to_string(v->norm()) + ")");
    fibers[i] = {a[i], b[i], n[i]};
  }
  return fibers;
}

}  // namespace tunica::io
