// Results of the solid as an XDMF time series (io/xdmf.hpp): nodal
// displacement, velocity, pressure; per element (averaged over the wall
// quadrature points) the Cauchy stress, von Mises stress, maximum principal
// Green-Lagrange strain, J and, for fibre models, the invariant
// I = kappa I1 + (1 - 3 kappa) I4 - 1 of each family (paper Sec. 3.2.2).
// Rows are in the order of mesh.msh as read_msh gives it (nodes and wall
// tetrahedra), whatever the partition: fields of runs on different numbers
// of ranks can be compared row by row.
#pragma once
#include <string>

#include "fem/assembly.hpp"
#include "io/xdmf.hpp"
#include "solver/unified_state.hpp"

namespace tunica::solver {

class SolidResults {
 public:
  /// Creates <stem>.h5 and writes the mesh (collective); with `resume`,
  /// continues the existing series instead (a restart).
  SolidResults(const std::string& stem, const fem::Assembler& assembler, bool fibers, io::XdmfResume resume = {});
  /// Writes the state at t_n (state.u(), y(), ydot()) as one step at `time`.
  void write(double time, const UnifiedState& state);
  const io::XdmfWriter& writer() const { return writer_; }

 private:
  const fem::Assembler& assembler_;
  bool fibers_;
  io::XdmfWriter writer_;
};

}  // namespace tunica::solver
