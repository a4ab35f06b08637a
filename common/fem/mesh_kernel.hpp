// The mesh-motion element (formulation.md 6): each component of the fluid mesh
// displacement u^ is harmonic on the reference mesh,
//   R_A,i = int_X grad N_A . grad u^_i dX,   K_AB = (int_X grad N_A . grad N_B dX) I,
// a constant operator (no dependence on u^). It lives in the same block-4
// layout as the unified continuum so that u^ is written straight into the
// state's displacement vector; the pressure slot is decoupled (R = 0,
// K = V/4 on the diagonal: its increment is zero).
#pragma once
#include "fem/element_kernel.hpp"

namespace tunica::fem {

class MeshLaplacianKernel : public VolumeKernel {
 public:
  bool evaluate(const ElementState& s, const StageCoefficients& c, ElementVector& R,
                ElementMatrix* K) const override;
  ElementOutput output(const ElementState& s) const override { return {}; }
  bool lagrangian() const override { return false; }
};

}  // namespace tunica::fem
