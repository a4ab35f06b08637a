// Gasser-Ogden-Holzapfel energy in the compressible form of Nolan et al. 2014
// (paper eq. HGO-C; formulation.md 4, PERIGEE's GOH14):
//   G_d(C) = mu/2 (I1~ - 3) + sum_{f = a0, b0} s(x_f) k1/(2 k2) [exp(k2 E_f^2) - 1],
//   E_f = H_f : C - 1,
// with the FULL C in the fibre term, which is therefore not isochoric (the
// paper's Remark: J^-2/3-scaled I4 behaves pathologically when compressible).
//
// H_f is the family's structure tensor (fiber_dispersion.hpp): kappa I +
// (1 - 3 kappa) f (x) f for the paper's rotationally symmetric dispersion,
// E_f = kappa I1 + (1 - 3 kappa) I4_f - 1; with kappa_ip != kappa_op the
// non-symmetric dispersion of Holzapfel et al. 2015 (the paper's Sec. 4).
//
// s is the tension switch (fiber_switch.hpp): 1 for the paper, whose fibres
// act in compression too (as PERIGEE's); or off below I4_f = 1 or E_f = 0,
// sharp or smooth. With W(E) = k1/(2 k2) [exp(k2 E^2) - 1], x the switch's
// variable and X = dx/dC (f (x) f for I4, H_f for E):
//   S  += 2 [s W'(E) H + s' W X],
//   CC += 4 [s W'' H (x) H + s' W' (H (x) X + X (x) H) + s'' W X (x) X].
// kappa = 0 gives HGO; kappa = 1/3 an isotropic exponential.
// Tests: tests/material/test_isochoric.cpp, test_goh_fibres.cpp.
#pragma once
#include <memory>

#include "core/config.hpp"
#include "material/fiber_dispersion.hpp"
#include "material/fiber_switch.hpp"
#include "material/isochoric.hpp"

namespace tunica::material {

class GOH : public IsochoricModel {
 public:
  /// mu, k1 stress-like (dyn/cm^2), k2 > 0 dimensionless; the dispersion
  /// (FiberDispersion::check) and the switch (none: the paper's law).
  GOH(double mu, double k1, double k2, FiberDispersion dispersion, FiberSwitch tension = {});
  /// The paper's law: symmetric dispersion kappa in [0, 1/3], no switch.
  GOH(double mu, double k1, double k2, double kappa) : GOH(mu, k1, k2, FiberDispersion{kappa, kappa}) {}
  /// `fibers` is required (std::invalid_argument if null, or without n0
  /// under a non-symmetric dispersion).
  double evaluate(const Mat3& C, const FiberPair* fibers, Mat3& S, Mat9* CC) const override;
  double shear_modulus() const override { return mu_; }
  bool uses_fibers() const override { return true; }
  bool uses_fiber_normals() const override { return !dispersion_.symmetric(); }
  std::string name() const override { return "goh"; }
  /// E_f = H_f : C - 1 for f = a0, b0 (the paper's invariant of Sec. 3.2.2,
  /// Fig. 10): returns 2.
  int fiber_invariants(const Mat3& C, const FiberPair& fibers, double I[2]) const override;

  double mu() const { return mu_; }
  double k1() const { return k1_; }
  double k2() const { return k2_; }
  const FiberDispersion& dispersion() const { return dispersion_; }
  const FiberSwitch& tension_switch() const { return switch_; }

 private:
  double invariant(const Mat3& C, double I1, const Vec3& f, const Vec3& n0, Mat3* H) const;
  // One family's energy, with its S and CC added.
  double add_family(const IsochoricKinematics& k, const Vec3& f, const Vec3& n0, Mat3& S, Mat9* CC) const;
  double mu_, k1_, k2_;
  FiberDispersion dispersion_;
  FiberSwitch switch_;
};

/// From material.wall: mu > 0, k1 >= 0, k2 > 0; kappa in [0, 1/3], or
/// kappa_ip and kappa_op (FiberDispersion::check); tension_only (read_fiber_switch).
/// The wall-model table's factory; theta and gamma are the fibres'.
std::unique_ptr<IsochoricModel> read_goh(const ConfigNode& wall);

}  // namespace tunica::material
