#include "solver/wall_fields.hpp"

#include <algorithm>

#include "core/error.hpp"
#include "io/fiber_file.hpp"
#include "io/prestress_file.hpp"

namespace tunica::solver {

std::vector<material::FiberPair> read_wall_fibers(const material::Materials& materials, const std::string& fibers_file,
                                                  const data::TetMesh& mesh, const std::string& case_file) {
  if (!materials.wall || !materials.wall->uses_fibers()) return {};
  if (fibers_file.empty())
    throw InputError(case_file, "key material.wall.model",
                     "goh needs fibre directions: pass --fibers fibers.h5 (written by tunica-fiber)");
  std::vector<material::FiberPair> fibers = io::read_fiber_file(fibers_file, mesh);
  if (materials.wall->uses_fiber_normals() && !fibers.empty() && fibers.front().n0.isZero())
    throw InputError(fibers_file, "dataset /e_r",
                     "missing: the wall's non-symmetric dispersion (kappa_ip != kappa_op) needs the wall normal "
                     "(re-run tunica-fiber)");
  return fibers;
}

std::vector<const material::MixedSolid*> wall_laws(const material::MixedSolid* wall,
                                                   const std::vector<material::WallLayerLaw>& layers,
                                                   const data::TetMesh& mesh, const std::string& case_file) {
  auto names = [](const std::vector<std::string>& n) {
    std::string s;
    for (const auto& x : n) s += (s.empty() ? "" : ", ") + x;
    return s;
  };
  std::vector<std::string> given;
  for (const auto& l : layers) given.push_back(l.name);
  if (layers.empty()) return std::vector<const material::MixedSolid*>(std::max<size_t>(1, mesh.layer_names.size()),
                                                                      wall);
  if (given != mesh.layer_names)
    throw InputError(case_file, "key material.wall",
                     "the laws of layers " + names(given) + " for a wall of " +
                         (mesh.layer_names.empty() ? std::string("one layer (no wall.layers in its mesh)")
                                                   : "layers " + names(mesh.layer_names)) +
                         ": give one law per layer of wall.layers, in its order");
  std::vector<const material::MixedSolid*> laws;
  for (const auto& l : layers) laws.push_back(l.law.get());
  return laws;
}

std::vector<Eigen::Matrix3d> read_wall_prestress(const std::string& prestress_file, const data::TetMesh& mesh) {
  if (prestress_file.empty()) return {};
  return io::read_prestress_file(prestress_file, mesh);
}

}  // namespace tunica::solver
