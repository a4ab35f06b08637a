#include "solver/solid_output.hpp"

#include <cstdint>
#include <vector>

namespace tunica::solver {

namespace {

using fem::PartitionedMesh;
using fem::PetscVec;

// A field in the mesh's natural order (n rows of c components), distributed
// in contiguous row blocks; each rank sets the rows it computed.
class NaturalField {
 public:
  NaturalField(MPI_Comm comm, PetscInt n, int components) : c_(components) {
    TUNICA_PETSC(VecCreate(comm, v_.out()));
    TUNICA_PETSC(VecSetSizes(v_, PETSC_DECIDE, n * components));
    TUNICA_PETSC(VecSetBlockSize(v_, components));
    TUNICA_PETSC(VecSetFromOptions(v_));
  }
  void set(PetscInt row, const double* values) {
    TUNICA_PETSC(VecSetValuesBlocked(v_, 1, &row, values, INSERT_VALUES));
  }
  void write(io::XdmfWriter& w, const std::string& name, io::Center center) {
    TUNICA_PETSC(VecAssemblyBegin(v_));
    TUNICA_PETSC(VecAssemblyEnd(v_));
    PetscInt begin, end;
    TUNICA_PETSC(VecGetOwnershipRange(v_, &begin, &end));
    const PetscScalar* data;
    TUNICA_PETSC(VecGetArrayRead(v_, &data));
    w.write_field(name, center, c_, {data, std::size_t((end - begin) / c_), std::size_t(begin / c_)});
    TUNICA_PETSC(VecRestoreArrayRead(v_, &data));
  }

 private:
  int c_;
  PetscVec v_;
};

}  // namespace

SolidResults::SolidResults(const std::string& stem, const fem::Assembler& assembler, bool fibers,
                           io::XdmfResume resume)
    : assembler_(assembler), fibers_(fibers), writer_(stem, assembler.mesh().comm(), resume) {
  if (resume.enabled) return;
  const PartitionedMesh& pm = assembler.mesh();
  const data::TetMesh& m = pm.mesh();
  const auto [n0, n1] = io::row_block(m.nodes.size(), pm.rank(), pm.n_ranks());
  const auto [t0, t1] = io::row_block(m.tets.size(), pm.rank(), pm.n_ranks());
  std::vector<double> xyz;
  for (std::size_t i = n0; i < n1; ++i) xyz.insert(xyz.end(), {m.nodes[i].x(), m.nodes[i].y(), m.nodes[i].z()});
  std::vector<std::int64_t> tets;
  for (std::size_t e = t0; e < t1; ++e)
    for (int v : m.tets[e]) tets.push_back(v);
  writer_.write_mesh({xyz.data(), n1 - n0, n0}, {tets.data(), t1 - t0, t0});
  // The region of each tetrahedron (its physical tag: fluid 1, wall 2), for
  // ParaView's Threshold and tunica-render --region.
  std::vector<double> region;
  for (std::size_t e = t0; e < t1; ++e) region.push_back(m.region_tags[std::size_t(m.tet_region[e])]);
  writer_.write_static("region", io::Center::kCell, 1, {region.data(), t1 - t0, t0});
}

void SolidResults::write(double time, const UnifiedState& state) {
  const PartitionedMesh& pm = assembler_.mesh();
  const MPI_Comm comm = pm.comm();
  writer_.begin_step(time);

  // Nodal fields: the owned nodes of this rank, at their mesh row.
  NaturalField u(comm, pm.n_nodes(), 3), v(comm, pm.n_nodes(), 3), p(comm, pm.n_nodes(), 1);
  {
    const fem::GhostedRead U(state.u()), Y(state.y());
    for (std::size_t i = 0; i < pm.owned_nodes().size(); ++i) {
      const int node = pm.owned_nodes()[i];
      // An interface twin (FSI) shows its original's motion and its own pressure.
      const int vn = pm.velocity_node(node);
      const std::size_t iv = vn == node ? i : std::size_t(pm.local_index(vn));
      const PetscInt row = node;
      u.set(row, U.data() + 4 * iv);
      v.set(row, Y.data() + 4 * iv);
      p.set(row, Y.data() + 4 * i + 3);
    }
  }
  u.write(writer_, "displacement", io::Center::kNode);
  v.write(writer_, "velocity", io::Center::kNode);
  p.write(writer_, "pressure", io::Center::kNode);

  // Element fields from the kernels' output.
  NaturalField sigma(comm, pm.n_tets(), 9), von_mises(comm, pm.n_tets(), 1), strain(comm, pm.n_tets(), 1),
      J(comm, pm.n_tets(), 1), Ia(comm, pm.n_tets(), 1), Ib(comm, pm.n_tets(), 1);
  assembler_.visit_elements(state.u(), state.y(), state.ydot(),
                            [&](int tet, const fem::ElementState& s, const fem::VolumeKernel& kernel) {
                              const fem::ElementOutput out = kernel.output(s);
                              Eigen::Matrix<double, 3, 3, Eigen::RowMajor> sr = out.cauchy_stress;
                              sigma.set(tet, sr.data());
                              von_mises.set(tet, &out.von_mises);
                              strain.set(tet, &out.max_principal_strain);
                              J.set(tet, &out.J);
                              Ia.set(tet, &out.fiber_invariant[0]);
                              Ib.set(tet, &out.fiber_invariant[1]);
                            });
  sigma.write(writer_, "cauchy_stress", io::Center::kCell);
  von_mises.write(writer_, "von_mises", io::Center::kCell);
  strain.write(writer_, "max_principal_strain", io::Center::kCell);
  J.write(writer_, "J", io::Center::kCell);
  if (fibers_) {
    Ia.write(writer_, "fiber_invariant_a0", io::Center::kCell);
    Ib.write(writer_, "fiber_invariant_b0", io::Center::kCell);
  }
  writer_.end_step();
}

}  // namespace tunica::solver
