#include "solver/time_integration.hpp"

#include <cmath>
#include <sstream>

#include "core/error.hpp"

namespace tunica::solver {

GenAlpha gen_alpha(double rho_inf, const std::string& source, const std::string& record) {
  if (!(rho_inf >= 0.0 && rho_inf <= 1.0)) {  // also refuses NaN
    std::ostringstream what;
    what << "rho_inf = " << rho_inf << " is outside [0, 1] (the spectral radius at infinite frequency)";
    throw InputError(source, record, what.str());
  }
  GenAlpha g;
  g.rho_inf = rho_inf;
  g.alpha_m = 0.5 * (3.0 - rho_inf) / (1.0 + rho_inf);
  g.alpha_f = 1.0 / (1.0 + rho_inf);
  g.gamma = 0.5 + g.alpha_m - g.alpha_f;
  return g;
}

GenAlpha backward_euler() {
  GenAlpha g;
  g.rho_inf = std::nan("");
  g.alpha_m = g.alpha_f = g.gamma = 1.0;
  g.backward_euler = true;
  return g;
}

}  // namespace tunica::solver
