// Generalized-alpha for first-order systems (Jansen, Whiting & Hulbert 2000),
// as formulation.md 3.1 states it (PERIGEE's TimeMethod_GenAlpha):
//   alpha_m = (3 - rho_inf) / (2 (1 + rho_inf))
//   alpha_f = 1 / (1 + rho_inf)
//   gamma   = 1/2 + alpha_m - alpha_f        (second order in time)
// rho_inf in [0, 1] is the spectral radius of the amplification matrix as
// omega dt -> infinity: 0 damps the highest frequencies in one step (the
// paper's choice), 1 damps none. Backward Euler (alpha_m = alpha_f = gamma
// = 1, first order, the prestress driver's default) is a separate scheme,
// not a value of rho_inf.
//
// Each unknown y advances by
//   y_{n+1}        = y_n + dt ydot_n + gamma dt (ydot_{n+1} - ydot_n)
//   y_{n+alpha_f}  = y_n + alpha_f (y_{n+1} - y_n)
//   ydot_{n+alpha_m} = ydot_n + alpha_m (ydot_{n+1} - ydot_n).
// Covered by tests/solver/test_time_integration.cpp.
#pragma once
#include <string>

namespace tunica::solver {

/// Default-constructed: rho_inf = 0, the paper's choice.
struct GenAlpha {
  double rho_inf = 0;  ///< NaN for backward Euler (no rho_inf defines it)
  double alpha_m = 1.5, alpha_f = 1, gamma = 1;
  bool backward_euler = false;

  /// delta = alpha_f gamma dt: d(y_{n+alpha_f}) / d(ydot_{n+1}) (PERIGEE's dd_dv).
  double delta(double dt) const { return alpha_f * gamma * dt; }
  /// delta_u = delta^2 / alpha_m: d(u_{n+alpha_f}) / d(vdot_{n+1}) through the
  /// eliminated displacement (formulation.md 3.3, PERIGEE's ddvm).
  double delta_u(double dt) const { return delta(dt) * delta(dt) / alpha_m; }
  /// ydot_{n+1}^{(0)} = predictor_rate() ydot_n, the same-y predictor (3.2).
  double predictor_rate() const { return (gamma - 1.0) / gamma; }
};

/// The JWH parameters of `rho_inf`. Outside [0, 1] (or NaN): InputError
/// naming `source` (the file) and `record` (the key) the value came from.
GenAlpha gen_alpha(double rho_inf, const std::string& source = "time stepping",
                   const std::string& record = "rho_inf");

/// alpha_m = alpha_f = gamma = 1.
GenAlpha backward_euler();

}  // namespace tunica::solver
