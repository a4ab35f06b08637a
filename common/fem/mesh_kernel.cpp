#include "fem/mesh_kernel.hpp"

namespace tunica::fem {

bool MeshLaplacianKernel::evaluate(const ElementState& s, const StageCoefficients&, ElementVector& R,
                                   ElementMatrix* K) const {
  R.setZero();
  if (K) K->setZero();
  const TetGeometry geo = tet_geometry(s.X);
  if (!(geo.volume > 0)) return false;
  const TetGradients& g = geo.grad;
  const Mat3 grad_u = s.u * g.transpose();  // d u^_i / dX_j
  for (int a = 0; a < 4; ++a) {
    R.segment<3>(4 * a) = geo.volume * grad_u * g.col(a);
    if (!K) continue;
    for (int b = 0; b < 4; ++b) K->block<3, 3>(4 * a, 4 * b) = geo.volume * g.col(a).dot(g.col(b)) * Mat3::Identity();
    (*K)(4 * a + 3, 4 * a + 3) = geo.volume / 4;
  }
  return true;
}

}  // namespace tunica::fem
