#include "material/newtonian_fluid.hpp"

namespace tunica::material {

Mat9 NewtonianFluid::tangent() const {
  Mat9 CC = Mat9::Zero();
  add_sym_identity(2 * mu_, CC);
  return CC;
}

}  // namespace tunica::material
