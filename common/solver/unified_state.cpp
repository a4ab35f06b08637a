#include "solver/unified_state.hpp"

#include <stdexcept>
#include <tuple>

namespace tunica::solver {

using fem::update_ghosts;

UnifiedState::UnifiedState(const fem::Assembler& assembler, bool lagrangian) : lagrangian_(lagrangian) {
  for (int l = 0; l < 2; ++l) {
    u_[l] = assembler.create_vector();
    udot_[l] = assembler.create_vector();
    y_[l] = assembler.create_vector();
    ydot_[l] = assembler.create_vector();
  }
  u_af_ = assembler.create_vector();
  y_af_ = assembler.create_vector();
  ydot_am_ = assembler.create_vector();
  udot_am_ = assembler.create_vector();
}

UnifiedState::UnifiedState(const fem::Assembler& assembler, Vec lagrangian_mask) : UnifiedState(assembler, true) {
  TUNICA_PETSC(VecDuplicate(lagrangian_mask, lagrangian_mask_.out()));
  TUNICA_PETSC(VecCopy(lagrangian_mask, lagrangian_mask_));
  TUNICA_PETSC(VecStrideSet(lagrangian_mask_, 3, 0.0));
  PetscReal any = 0;
  TUNICA_PETSC(VecMax(lagrangian_mask_, nullptr, &any));
  lagrangian_ = any > 0;
}

void UnifiedState::mask_displacement() {
  if (!lagrangian_mask_) {
    if (!lagrangian_) {
      TUNICA_PETSC(VecZeroEntries(u_[1]));
      TUNICA_PETSC(VecZeroEntries(udot_[1]));
    }
    return;
  }
  // ALE entries: u_{n+1} = u_n and the same-y rate until the mesh motion
  // sets them: next <- mask next + (1 - mask) rate now.
  fem::PetscVec w, t;
  TUNICA_PETSC(VecDuplicate(u_[1], w.out()));
  TUNICA_PETSC(VecDuplicate(u_[1], t.out()));
  for (auto [next, now, rate] : {std::tuple{u_[1].get(), u_[0].get(), 1.0},
                                 std::tuple{udot_[1].get(), udot_[0].get(), g_.predictor_rate()}}) {
    TUNICA_PETSC(VecCopy(now, w));
    TUNICA_PETSC(VecScale(w, rate));
    TUNICA_PETSC(VecAXPY(w, -1.0, next));  // rate now - next
    TUNICA_PETSC(VecPointwiseMult(t, lagrangian_mask_, w));
    TUNICA_PETSC(VecAXPY(w, -1.0, t));     // (1 - mask)(rate now - next)
    TUNICA_PETSC(VecAXPY(next, 1.0, w));
  }
}

int UnifiedState::prescribe(Vec base, Vec mask, std::function<double(double)> flow) {
  Prescription p;
  TUNICA_PETSC(VecDuplicate(base, p.base.out()));
  TUNICA_PETSC(VecCopy(base, p.base));
  update_ghosts(p.base);  // read on faces (an FSI cap's flux)
  p.flow = std::move(flow);
  prescribed_.push_back(std::move(p));
  if (!mask_) {
    TUNICA_PETSC(VecDuplicate(mask, mask_.out()));
    TUNICA_PETSC(VecCopy(mask, mask_));
  } else {
    TUNICA_PETSC(VecPointwiseMax(mask_, mask_, mask));
  }
  return int(prescribed_.size()) - 1;
}

void UnifiedState::predict(const GenAlpha& g, double dt, double t_next) {
  g_ = g;
  dt_ = dt;
  for (LumpedState* l : lumped_) l->begin_step(g, dt);
  const double r = g.predictor_rate();  // ydot_{n+1} = (gamma - 1)/gamma ydot_n
  TUNICA_PETSC(VecCopy(y_[0], y_[1]));
  TUNICA_PETSC(VecCopy(u_[0], u_[1]));
  TUNICA_PETSC(VecCopy(ydot_[0], ydot_[1]));
  TUNICA_PETSC(VecScale(ydot_[1], r));
  TUNICA_PETSC(VecCopy(udot_[0], udot_[1]));
  TUNICA_PETSC(VecScale(udot_[1], r));
  // Kinematics: Delta udot = (v_{n+af} - udot_{n+am})/alpha_m, here v_{n+af} = v_n.
  fem::PetscVec d;
  TUNICA_PETSC(VecDuplicate(udot_[0], d.out()));
  TUNICA_PETSC(VecAXPBYPCZ(d, 1.0 - g.alpha_m, g.alpha_m, 0.0, udot_[0], udot_[1]));  // udot_{n+am}
  TUNICA_PETSC(VecAYPX(d, -1.0, y_[0]));                                              // v_n - udot_{n+am}
  TUNICA_PETSC(VecStrideSet(d, 3, 0.0));                                              // not a displacement
  TUNICA_PETSC(VecAXPY(udot_[1], 1.0 / g.alpha_m, d));
  TUNICA_PETSC(VecAXPY(u_[1], g.gamma * dt / g.alpha_m, d));
  mask_displacement();
  t_next_ = t_next;
  if (!prescribed_.empty()) apply_prescribed();
  update_stage();
}

void UnifiedState::apply_prescribed() {
  // y_{n+1} <- (1 - mask) y_{n+1} + sum_k s_k f_k base_k
  fem::PetscVec m;
  TUNICA_PETSC(VecDuplicate(y_[1], m.out()));
  TUNICA_PETSC(VecPointwiseMult(m, mask_, y_[1]));
  TUNICA_PETSC(VecAXPY(y_[1], -1.0, m));
  for (const Prescription& p : prescribed_) TUNICA_PETSC(VecAXPY(y_[1], p.scale * p.flow(t_next_), p.base));
  // consistent rate: r = ydot_n + (y_{n+1} - y_n - dt ydot_n)/(gamma dt) at the mask
  fem::PetscVec r;
  TUNICA_PETSC(VecDuplicate(y_[1], r.out()));
  TUNICA_PETSC(VecWAXPY(r, -1.0, y_[0], y_[1]));
  TUNICA_PETSC(VecAXPY(r, -dt_, ydot_[0]));
  TUNICA_PETSC(VecScale(r, 1.0 / (g_.gamma * dt_)));
  TUNICA_PETSC(VecAXPY(r, 1.0, ydot_[0]));
  TUNICA_PETSC(VecAXPY(r, -1.0, ydot_[1]));
  TUNICA_PETSC(VecPointwiseMult(r, mask_, r));
  TUNICA_PETSC(VecAXPY(ydot_[1], 1.0, r));
}

void UnifiedState::scale_prescribed(int k, double s) {
  prescribed_.at(size_t(k)).scale = s;
  apply_prescribed();
  update_stage();
}

void UnifiedState::correct(Vec x, double scale) {
  const double gdt = g_.gamma * dt_;
  const double kin = g_.alpha_f * gdt / g_.alpha_m;  // d(udot_{n+1})/d(vdot_{n+1})
  TUNICA_PETSC(VecAXPY(ydot_[1], scale, x));
  TUNICA_PETSC(VecAXPY(y_[1], scale * gdt, x));
  if (lagrangian_) {
    fem::PetscVec xm;  // the increment at the Lagrangian nodes
    TUNICA_PETSC(VecDuplicate(x, xm.out()));
    if (lagrangian_mask_)
      TUNICA_PETSC(VecPointwiseMult(xm, lagrangian_mask_, x));
    else
      TUNICA_PETSC(VecCopy(x, xm));
    TUNICA_PETSC(VecAXPY(udot_[1], scale * kin, xm));
    TUNICA_PETSC(VecAXPY(u_[1], scale * gdt * kin, xm));
  }
  TUNICA_PETSC(VecStrideSet(udot_[1], 3, 0.0));
  TUNICA_PETSC(VecStrideSet(u_[1], 3, 0.0));
  update_stage();
}

void UnifiedState::set_mesh_displacement(Vec uhat) {
  if (!lagrangian_mask_) throw std::logic_error("set_mesh_displacement: the state has no per-node kinematics");
  // u_{n+1} <- mask u_{n+1} + (1 - mask) uhat
  fem::PetscVec w, t;
  TUNICA_PETSC(VecDuplicate(u_[1], w.out()));
  TUNICA_PETSC(VecDuplicate(u_[1], t.out()));
  TUNICA_PETSC(VecWAXPY(w, -1.0, u_[1], uhat));
  TUNICA_PETSC(VecPointwiseMult(t, lagrangian_mask_, w));
  TUNICA_PETSC(VecAXPY(w, -1.0, t));
  TUNICA_PETSC(VecStrideSet(w, 3, 0.0));
  TUNICA_PETSC(VecAXPY(u_[1], 1.0, w));
  // udot_{n+1} <- mask udot_{n+1} + (1 - mask) [(u_{n+1} - u_n - dt udot_n)/(gamma dt) + udot_n]
  const double gdt = g_.gamma * dt_;
  TUNICA_PETSC(VecWAXPY(w, -1.0, u_[0], u_[1]));
  TUNICA_PETSC(VecAXPY(w, -dt_, udot_[0]));
  TUNICA_PETSC(VecScale(w, 1.0 / gdt));
  TUNICA_PETSC(VecAXPY(w, 1.0, udot_[0]));
  TUNICA_PETSC(VecAXPY(w, -1.0, udot_[1]));
  TUNICA_PETSC(VecPointwiseMult(t, lagrangian_mask_, w));
  TUNICA_PETSC(VecAXPY(w, -1.0, t));
  TUNICA_PETSC(VecStrideSet(w, 3, 0.0));
  TUNICA_PETSC(VecAXPY(udot_[1], 1.0, w));
  update_stage();
}

void UnifiedState::update_stage() {
  const double af = g_.alpha_f, am = g_.alpha_m;
  TUNICA_PETSC(VecAXPBYPCZ(udot_am_, 1.0 - am, am, 0.0, udot_[0], udot_[1]));
  update_ghosts(udot_am_);
  TUNICA_PETSC(VecAXPBYPCZ(u_af_, 1.0 - af, af, 0.0, u_[0], u_[1]));
  TUNICA_PETSC(VecAXPBYPCZ(y_af_, 1.0 - af, af, 0.0, y_[0], y_[1]));
  TUNICA_PETSC(VecAXPBYPCZ(ydot_am_, 1.0 - am, am, 0.0, ydot_[0], ydot_[1]));
  update_ghosts(u_af_);
  update_ghosts(y_af_);
  update_ghosts(ydot_am_);
}

void UnifiedState::restore(const std::function<void(Vec u, Vec udot, Vec y, Vec ydot)>& fill) {
  fill(u_[0], udot_[0], y_[0], ydot_[0]);
  for (Vec v : {u_[0].get(), udot_[0].get(), y_[0].get(), ydot_[0].get()}) update_ghosts(v);
}

void UnifiedState::accept() {
  TUNICA_PETSC(VecCopy(u_[1], u_[0]));
  TUNICA_PETSC(VecCopy(udot_[1], udot_[0]));
  TUNICA_PETSC(VecCopy(y_[1], y_[0]));
  TUNICA_PETSC(VecCopy(ydot_[1], ydot_[0]));
  update_ghosts(u_[0]);
  update_ghosts(y_[0]);
  update_ghosts(ydot_[0]);
  for (LumpedState* l : lumped_) l->accept();
}

}  // namespace tunica::solver
