// The generalized-alpha state of the unified continuum (formulation.md 3.1-3.3):
// displacement u, velocity v and pressure p at every node with their rates,
// at t_n and t_{n+1}, and the stage values the residual is evaluated at.
// Vectors are the assembler's ghosted block-4 vectors: y = (v, p) per node,
// u in slots 0-2 (slot 3 unused, kept zero).
//
// The displacement is not a Newton unknown: the kinematic relation
// udot_{n+am} = v_{n+af} is enforced in the predictor and kept by every
// correction (Delta u_{n+1} = gamma dt (alpha_f gamma dt/alpha_m) Delta vdot_{n+1}),
// so that d(u_{n+af})/d(vdot_{n+1}) = delta_u. With `lagrangian` (the solid
// scene) every node moves so; without (the rigid-wall fluid scene) u stays
// zero. The FSI scene gives a per-node mask: its Lagrangian nodes (the
// wall's, the interface included) move with the material; the others (the
// fluid's, ALE) carry the mesh displacement u^ of the harmonic extension
// (solver/mesh_motion.hpp), set by set_mesh_displacement() each Newton
// iteration, with the generalized-alpha rate udot_{n+1} = (u_{n+1} - u_n -
// dt udot_n)/(gamma dt) + udot_n, so that the mesh velocity the ALE kernels
// convect against is vhat_{n+am} = udot_{n+am} (udot_stage()); at the
// Lagrangian nodes that is the material velocity.
//
// Prescribed (non-homogeneous Dirichlet) velocities, e.g. the inflow and the
// other flow-prescribed caps: the predictor writes v_{n+1} = sum_k s_k
// f_k(t_{n+1}) base_k at the masked entries (the union of the prescriptions'
// masks) and the rate consistent with the update rule, vdot_{n+1} = vdot_n +
// (v_{n+1} - v_n - dt vdot_n)/(gamma dt); those entries are constrained
// (nodal_constraints), so the Newton increments leave them.
//
// Lumped (0D) unknowns, e.g. the capacitor pressure of an RCR outlet, are
// advanced by the same scheme: attached LumpedStates are told each step's
// generalized-alpha parameters in predict() and accept the step with the 3D
// state.
#pragma once
#include <functional>
#include <vector>

#include "fem/assembly.hpp"
#include "solver/time_integration.hpp"

namespace tunica::solver {

/// 0D unknowns advanced with the unified state (see above).
class LumpedState {
 public:
  virtual ~LumpedState() = default;
  /// A step t_n -> t_n + dt starts (again, after a cut-back) from t_n.
  virtual void begin_step(const GenAlpha& g, double dt) = 0;
  /// The step converged: t_{n+1} becomes t_n.
  virtual void accept() = 0;
  /// The state at t_n, for checkpoints (solver/checkpoint.hpp), and its restoration.
  virtual std::vector<double> save() const = 0;
  virtual void load(const std::vector<double>& values) = 0;
};

class UnifiedState {
 public:
  explicit UnifiedState(const fem::Assembler& assembler, bool lagrangian = true);
  /// Per-node kinematics: `lagrangian_mask` (the assembler's layout) is 1 at
  /// the displacement components of Lagrangian nodes, 0 elsewhere. Copied.
  UnifiedState(const fem::Assembler& assembler, Vec lagrangian_mask);
  /// True if any node moves with the material (the tangent's delta_u terms).
  bool lagrangian() const { return lagrangian_; }

  /// The ALE nodes' displacement at t_{n+1}: u_{n+1} = uhat there (the
  /// Lagrangian entries of uhat are ignored), its rate, the stage values.
  void set_mesh_displacement(Vec uhat);
  /// udot_{n+am} (ghosts up to date): the mesh velocity vhat of the ALE kernels.
  Vec udot_stage() const { return udot_am_; }
  /// u_{n+1} of the current iterate (not ghost-updated): the wall's
  /// displacement the mesh motion extends.
  Vec u_next() const { return u_[1]; }
  /// (vdot, pdot)_{n+1} of the current iterate: what correct() increments.
  Vec ydot_next() const { return ydot_[1]; }

  /// Adds the prescription v_{n+1} = flow(t_{n+1}) base where mask = 1 (both
  /// assembler vectors; base zero elsewhere; masks of different
  /// prescriptions may share only entries where both bases are zero).
  /// Copied. Returns its index k.
  int prescribe(Vec base, Vec mask, std::function<double(double)> flow);
  /// From now on prescription k is s flow(t_{n+1}) base, this step's iterate
  /// included (an FSI flow cap keeps its profile's flux through the moving cap).
  void scale_prescribed(int k, double s);
  /// Prescription k's profile `base` (ghosts up to date).
  Vec prescribed_base(int k) const { return prescribed_.at(size_t(k)).base; }
  /// Advances `lumped` (lent) with this state.
  void attach(LumpedState* lumped) { lumped_.push_back(lumped); }

  /// Same-y predictor for the step t_n -> t_n + dt (formulation.md 3.2), then
  /// the kinematic correction of u, then the stage values.
  void predict(const GenAlpha& g, double dt, double t_next = 0);
  /// The Newton correction ydot_{n+1} += scale x (x: Cartesian increment of
  /// (vdot, pdot)_{n+1}) and what follows from it (formulation.md 3.3), then
  /// the stage values.
  void correct(Vec x, double scale);
  /// t_{n+1} becomes t_n.
  void accept();

  /// Stage values (ghosts up to date): u_{n+af}, y_{n+af}, ydot_{n+am}.
  Vec u_stage() const { return u_af_; }
  Vec y_stage() const { return y_af_; }
  Vec ydot_stage() const { return ydot_am_; }
  /// Values at t_n (after accept(): the last accepted step), ghosts up to date.
  Vec u() const { return u_[0]; }
  Vec y() const { return y_[0]; }
  Vec ydot() const { return ydot_[0]; }
  Vec udot() const { return udot_[0]; }
  /// A restart: `fill` sets the owned entries of u, udot, y, ydot at t_n
  /// (solver numbering); the ghosts are updated after.
  void restore(const std::function<void(Vec u, Vec udot, Vec y, Vec ydot)>& fill);

 private:
  void update_stage();

  void mask_displacement();  // u, udot at t_{n+1}: the Lagrangian entries only
  void apply_prescribed();   // y, ydot at t_{n+1} on mask_ from the prescriptions at t_next_

  bool lagrangian_ = true;
  fem::PetscVec lagrangian_mask_;  // null: every node (lagrangian_) or none
  struct Prescription {
    fem::PetscVec base;
    std::function<double(double)> flow;
    double scale = 1;
  };
  std::vector<Prescription> prescribed_;
  fem::PetscVec mask_;  // the union of the prescriptions' masks
  double t_next_ = 0;
  std::vector<LumpedState*> lumped_;
  GenAlpha g_;
  double dt_ = 0;
  fem::PetscVec u_[2], udot_[2], y_[2], ydot_[2];  // [0]: t_n, [1]: t_{n+1}
  fem::PetscVec u_af_, y_af_, ydot_am_, udot_am_;
};

}  // namespace tunica::solver
