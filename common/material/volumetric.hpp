// The volumetric part G_v(P) of the Gibbs free energy G(C, P) = G_d(C) + G_v(P)
// (paper eq. G_v; formulation.md 1; PERIGEE's MaterialModel_vol_*).
// The pressure P (positive in compression) is the primitive variable, so the
// fully incompressible limit is regular (rho constant, beta = 0).
//
// Conventions: G here is per unit REFERENCE VOLUME, rho0 times the paper's
// per-mass G_v, like G_d. Then
//   J(P)    = dG/dP               (volume ratio at pressure P),
//   rho(P)  = rho0 / J(P)          (the paper's rho = rho0 (dG_v/dP)^-1),
//   beta(P) = (1/rho) drho/dP = -G''/G'   (isothermal compressibility, >= 0),
//   beta'(P) = dbeta/dP.
// Tests: tests/material/test_volumetric.cpp.
#pragma once
#include <string>

namespace tunica::material {

struct VolumetricState {
  double G = 0;         // rho0 G_v(P), dyn/cm^2
  double J = 1;         // dG/dP
  double rho = 0;       // g/cm^3
  double drho_dP = 0;   // rho beta
  double beta = 0;      // cm^2/dyn
  double dbeta_dP = 0;  // cm^4/dyn^2
};

class VolumetricModel {
 public:
  explicit VolumetricModel(double rho0) : rho0_(rho0) {}
  virtual ~VolumetricModel() = default;
  virtual VolumetricState evaluate(double P) const = 0;
  /// K; infinite for the incompressible limit.
  virtual double bulk_modulus() const = 0;
  virtual bool incompressible() const { return false; }
  virtual std::string name() const = 0;
  double rho0() const { return rho0_; }

 private:
  double rho0_;
};

/// The paper's law (Simo-Taylor 1991, PERIGEE's ST91), the Legendre transform
/// G(P) = W(J) + P J of W(J) = K/4 (J^2 - 1 - 2 ln J), -W'(J) = P. With
/// s = sqrt(P^2 + K^2):
///   J = (s - P)/K = K/(s + P),   G = (P s - P^2)/(2K) - K/2 ln((s - P)/K)
///                                  = (P J - K ln J)/2,
///   rho = rho0 (s + P)/K,  beta = 1/s,  beta' = -P/s^3.
class SimoTaylorVolumetric : public VolumetricModel {
 public:
  SimoTaylorVolumetric(double rho0, double K) : VolumetricModel(rho0), K_(K) {}
  VolumetricState evaluate(double P) const override;
  double bulk_modulus() const override { return K_; }
  std::string name() const override { return "simo-taylor"; }

 private:
  double K_;
};

/// The fully incompressible limit K -> infinity: G = P (the paper's G_v = P
/// per unit mass, rho0-scaled), J = 1, rho = rho0, beta = beta' = 0.
class IncompressibleVolumetric : public VolumetricModel {
 public:
  explicit IncompressibleVolumetric(double rho0) : VolumetricModel(rho0) {}
  VolumetricState evaluate(double P) const override;
  double bulk_modulus() const override;
  bool incompressible() const override { return true; }
  std::string name() const override { return "incompressible"; }
};

}  // namespace tunica::material
