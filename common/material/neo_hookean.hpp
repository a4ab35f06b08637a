// Neo-Hookean deviatoric energy (paper eq. NH; formulation.md 4):
//   G_d(C) = mu/2 (I1~ - 3),  I1~ = tr C~ = J^-2/3 I1,
//   S  = mu J^-2/3 (I - I1/3 C^-1),
//   CC = 2/3 mu J^-2/3 I1 P~ - 2/3 (C^-1 (x) S + S (x) C^-1).
// Tests: tests/material/test_isochoric.cpp.
#pragma once
#include <memory>

#include "core/config.hpp"
#include "material/isochoric.hpp"

namespace tunica::material {

/// The neo-Hookean energy mu/2 (I1~ - 3) of `k` with its S and CC added: the
/// ground matrix of GOH too. Its fictitious stress is S_bar = mu I, CC_bar = 0.
double add_neo_hookean(double mu, const IsochoricKinematics& k, Mat3& S, Mat9* CC);

class NeoHookean : public IsochoricModel {
 public:
  explicit NeoHookean(double mu) : mu_(mu) {}
  double evaluate(const Mat3& C, const FiberPair* fibers, Mat3& S, Mat9* CC) const override;
  double shear_modulus() const override { return mu_; }
  std::string name() const override { return "neo-hookean"; }
  double mu() const { return mu_; }

 private:
  double mu_;
};

/// From material.wall: mu > 0 (the wall-model table's factory).
std::unique_ptr<IsochoricModel> read_neo_hookean(const ConfigNode& wall);

}  // namespace tunica::material
