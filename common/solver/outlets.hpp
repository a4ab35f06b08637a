// Outlet boundary conditions of the fluid (paper Sec. 3.3, formulation.md 5):
// a prescribed pressure, or a lumped-parameter (0D) model coupled
// implicitly, plus backflow stabilization. Shared by the fluid and FSI scenes.
//
// case.yaml, one entry per outlet face under `fluid.outlets`:
//   outlet_a: {type: pressure, value: 0}                   # a waveform (waveform.hpp)
//   outlet_b: {type: resistance, R: 7720.86, P_d: 83472.39}
//   outlet_b: {type: resistance, R: 7720.86, P_d: 83472.39,
//              before: {time: 0.2 s, R: 35553.33, P_d: 0}}  # other values until t = 0.2 s
//              (the curved-tube benchmark's prestretch, paper Sec. 3.2)
//   outlet_c: {type: rcr, R_p: 330.69, C: 0.000452, R_d: 7708.28, P_d: 0,
//              initial_pressure: 0, backflow: 0.2}
// Units: R in dyn s/cm^5 ("mmHg s/mL" accepted), C in cm^5/dyn
// ("mL/mmHg"), pressures in dyn/cm^2 ("mmHg"). `backflow` is the
// coefficient beta of fem::BackflowStabilization (default 0.2, 0: off).
//
// Models, P the traction pressure h = -P n, Q = int v.n da the outflow:
//   resistance  P = R Q + P_d
//   rcr         P = P_c + R_p Q,  C dP_c/dt = Q - (P_c - P_d)/R_d
// Coupling: P is evaluated at every Newton iterate from the stage flux
// Q_{n+af} (the Assembler's flux-coupled faces, with the rank-one tangent
// delta dP/dQ b b^T), so the outlet is implicit, not lagged.
// Time scheme of the RCR: P_c is one more unknown of the same
// generalized-alpha step as the 3D fields (LumpedState):
//   P_c,n+1 = P_c,n + dt Pdot_n + gamma dt (Pdot_n+1 - Pdot_n),
//   C Pdot_{n+am} = Q_{n+af} - (P_c,{n+af} - P_d)/R_d,
// linear in Pdot_{n+1}, solved in closed form for the current Q_{n+af}:
//   P_{n+af} = P_c,{n+af} + R_p Q_{n+af},  dP/dQ = R_p + delta/(alpha_m C + delta/R_d),
// delta = alpha_f gamma dt: second order and L-stable at rho_inf = 0, like
// the fluid; the traction and the flux are taken at the same stage. The
// fluid starts at rest: P_c(0) = initial_pressure (default P_d), Pdot(0) from
// the ODE with Q = 0. Steady runs (time.quasi_static) use the steady limit
// P = (R_p + R_d) Q + P_d. Verified in tests/solver/test_outlets.cpp
// (resistance: mean outlet pressure vs R Q + P_d; RCR: vs RK4 of the ODE
// driven by the computed Q).
#pragma once
#include <memory>
#include <string>
#include <vector>

#include "core/config.hpp"
#include "fem/assembly.hpp"
#include "solver/unified_state.hpp"
#include "solver/waveform.hpp"

namespace tunica::solver {

struct OutletSpec {
  enum class Type { kPressure, kResistance, kRcr };
  std::string face;
  Type type = Type::kPressure;
  Waveform pressure;                   ///< kPressure: P(t)
  double R = 0, P_d = 0;               ///< kResistance (P_d also kRcr)
  double before_time = -1, R_before = 0, P_d_before = 0;  ///< kResistance: R_before, P_d_before while t < before_time
  double R_p = 0, C = 0, R_d = 0;      ///< kRcr
  double initial_pressure = 0;         ///< kRcr: P_c(0)
  std::string rcrt_file, rcrt_key;     ///< kRcr from SimVascular's rcrt.dat: the file, its case.yaml key
  int rcrt_index = 0;                  ///< its entry (1-based), 0: by the face names' order
  double backflow = 0.2;               ///< beta, 0: no backflow stabilization
};

/// The entries of `outlets` (the node `fluid.outlets`), keys checked,
/// InputError naming the file and key for a bad value (negative R or C, ...).
/// Face names are not checked here (the caller knows the mesh).
std::vector<OutletSpec> read_outlets(const ConfigNode& outlets);

/// resistance: P = R Q + P_d (R_before, P_d_before at stage times before `before_time`).
class ResistanceOutlet : public fem::FluxCoupling {
 public:
  ResistanceOutlet(double R, double P_d, double before_time = -1, double R_before = 0, double P_d_before = 0)
      : R_(R), P_d_(P_d), before_time_(before_time), R_before_(R_before), P_d_before_(P_d_before) {}
  void pressure(double Q, double time, double& P, double& dP_dQ) const override;

 private:
  double R_, P_d_, before_time_, R_before_, P_d_before_;
};

/// rcr: the three-element Windkessel, integrated as described above.
class RcrOutlet : public fem::FluxCoupling, public LumpedState {
 public:
  RcrOutlet(double R_p, double C, double R_d, double P_d, double initial_pressure, bool steady);
  void pressure(double Q, double time, double& P, double& dP_dQ) const override;
  void begin_step(const GenAlpha& g, double dt) override;
  /// Advances P_c with the flux of the last pressure() call (Newton's last
  /// assembly is at the converged iterate).
  void accept() override;
  /// P_c and its rate at t_n (for checkpoints), and their restoration.
  double capacitor_pressure() const { return P_c_; }
  double capacitor_rate() const { return P_c_rate_; }
  void restore(double P_c, double rate) { P_c_ = P_c, P_c_rate_ = rate; }
  std::vector<double> save() const override { return {P_c_, P_c_rate_}; }
  void load(const std::vector<double>& v) override { restore(v.at(0), v.at(1)); }

 private:
  // Pdot_{n+1} for the stage flux Q.
  double rate_next(double Q) const;
  double R_p_, C_, R_d_, P_d_;
  bool steady_;
  double P_c_, P_c_rate_;
  GenAlpha g_;
  double dt_ = 0;
  mutable double last_Q_ = 0;
};

/// Everything the outlets add to the Assembler and the state. Owns the
/// kernels and couplings; lent out by the accessors.
class OutletConditions {
 public:
  OutletConditions(const std::vector<OutletSpec>& specs, double density, bool steady);
  const std::vector<fem::FaceLoad>& loads() const { return loads_; }
  const std::vector<fem::CoupledFace>& coupled() const { return coupled_; }
  /// The RCR states, to attach to the UnifiedState.
  const std::vector<LumpedState*>& lumped() const { return lumped_; }

 private:
  std::vector<std::unique_ptr<fem::FaceKernel>> kernels_;
  std::vector<std::unique_ptr<fem::FluxCoupling>> couplings_;
  std::vector<fem::FaceLoad> loads_;
  std::vector<fem::CoupledFace> coupled_;
  std::vector<LumpedState*> lumped_;
};

}  // namespace tunica::solver
