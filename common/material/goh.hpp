// Gasser-Ogden-Holzapfel energy in the compressible form of Nolan et al. 2014
// (paper eq. HGO-C; formulation.md 4, PERIGEE's GOH14):
//   G_d(C) = mu/2 (I1~ - 3) + sum_{f = a0, b0} k1/(2 k2) [exp(k2 E_f^2) - 1],
//   E_f = kappa I1 + (1 - 3 kappa) I4_f - 1,  I4_f = f . C f,
// with the FULL invariants I1 = tr C and I4 in the fibre term, which is
// therefore not isochoric (the paper's Remark: J^-2/3-scaled I4 behaves
// pathologically when compressible). With H_f = kappa I + (1 - 3 kappa) f (x) f,
// dE_f/dC = H_f and
//   S  = S_NH + sum 2 k1 E_f exp(k2 E_f^2) H_f,
//   CC = CC_NH + sum 4 k1 (1 + 2 k2 E_f^2) exp(k2 E_f^2) H_f (x) H_f.
// Fibres act in tension and in compression (no switch on E_f < 0), as in the
// paper, which lists excluding compressed fibres as future work (Sec. 4), and
// as in PERIGEE. kappa = 0 gives HGO; kappa = 1/3 an isotropic exponential.
// Tests: tests/material/test_isochoric.cpp.
#pragma once
#include <memory>

#include "core/config.hpp"
#include "material/isochoric.hpp"

namespace tunica::material {

class GOH : public IsochoricModel {
 public:
  /// mu, k1 stress-like (dyn/cm^2), k2 > 0 dimensionless, kappa in [0, 1/3].
  GOH(double mu, double k1, double k2, double kappa);
  /// `fibers` is required (std::invalid_argument if null).
  double evaluate(const Mat3& C, const FiberPair* fibers, Mat3& S, Mat9* CC) const override;
  double shear_modulus() const override { return mu_; }
  bool uses_fibers() const override { return true; }
  std::string name() const override { return "goh"; }
  /// I_f = kappa I1 + (1 - 3 kappa) I4_f - 1 for f = a0, b0 (the paper's
  /// invariant of Sec. 3.2.2, Fig. 10): returns 2.
  int fiber_invariants(const Mat3& C, const FiberPair& fibers, double I[2]) const override;

  double mu() const { return mu_; }
  double k1() const { return k1_; }
  double k2() const { return k2_; }
  double kappa() const { return kappa_; }

 private:
  // One family's energy, with its S and CC added.
  double add_family(const IsochoricKinematics& k, const Vec3& f, Mat3& S, Mat9* CC) const;
  double mu_, k1_, k2_, kappa_;
};

/// From material.wall: mu > 0, k1 >= 0, k2 > 0, kappa in [0, 1/3] (the
/// wall-model table's factory; theta and gamma are the fibres').
std::unique_ptr<IsochoricModel> read_goh(const ConfigNode& wall);

}  // namespace tunica::material
