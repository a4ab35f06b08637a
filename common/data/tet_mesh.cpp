#include "data/tet_mesh.hpp"

namespace tunica::data {

int TetMesh::region_index(const std::string& name) const {
  const auto it = std::find(region_names.begin(), region_names.end(), name);
  return it == region_names.end() ? -1 : int(it - region_names.begin());
}

}  // namespace tunica::data
