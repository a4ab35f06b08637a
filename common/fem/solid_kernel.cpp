#include "fem/solid_kernel.hpp"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <stdexcept>
#include <string>

#include "fem/quadrature.hpp"

namespace tunica::fem {

using material::FiberPair;
using material::Mat9;

namespace {

// What is constant on a P1 element: the deformation and the spatial gradients.
struct Kinematics {
  double V0 = 0;     // reference volume
  double h = 0;      // reference circumdiameter (element length of tau)
  TetGradients G;    // grad_X N_A
  Mat3 F, C;
  double J = 1;
  TetGradients g;    // grad_x N_A = F^-T grad_X N_A
  Mat3 grad_v;       // (grad_x v)_ij = dv_i/dx_j
  double div_v = 0;
  Vec3 grad_p, grad_pdot;  // grad_x p, grad_x pdot
};

Kinematics kinematics(const ElementState& s) {
  Kinematics k;
  const TetGeometry geo = tet_geometry(s.X);
  k.V0 = geo.volume;
  k.h = tet_circumdiameter(s.X);
  k.G = geo.grad;
  k.F = Mat3::Identity() + s.u * k.G.transpose();
  k.C = k.F.transpose() * k.F;
  k.J = k.F.determinant();
  k.g = k.F.inverse().transpose() * k.G;
  k.grad_v = s.v * k.g.transpose();
  k.div_v = k.grad_v.trace();
  k.grad_p = k.g * s.p;
  k.grad_pdot = k.g * s.pdot;
  return k;
}

// Element integrals int S and int CC of the isochoric response. F is constant
// on the element, so only the fibres make the points differ.
void integrate_isochoric(const material::IsochoricModel& model, const Kinematics& k,
                         const FiberPair* fibers, Mat3& S_int, Mat9* CC_int) {
  Mat3 S;
  Mat9 CC;
  if (!model.uses_fibers()) {
    model.evaluate(k.C, nullptr, S, CC_int ? &CC : nullptr);
    S_int = k.V0 * S;
    if (CC_int) *CC_int = k.V0 * CC;
    return;
  }
  const TetQuadrature& quad = wall_quadrature();
  S_int.setZero();
  if (CC_int) CC_int->setZero();
  for (int q = 0; q < quad.n_points; ++q) {
    const double w = 6.0 * k.V0 * quad.weight[size_t(q)];
    model.evaluate(k.C, &fibers[q], S, CC_int ? &CC : nullptr);
    S_int += w * S;
    if (CC_int) *CC_int += w * CC;
  }
}

// A_{iJjL} = F_iI CC_IJKL F_jK (row 3i+J, column 3j+L): the material part of
// the first elasticity tensor (PERIGEE's get_PK_FFStiffness).
Mat9 push_forward_legs(const Mat3& F, const Mat9& CC) {
  Mat9 T = Mat9::Zero(), A = Mat9::Zero();
  for (int i = 0; i < 3; ++i)
    for (int J = 0; J < 3; ++J)
      for (int I = 0; I < 3; ++I) T.row(3 * i + J) += F(i, I) * CC.row(3 * I + J);
  for (int j = 0; j < 3; ++j)
    for (int L = 0; L < 3; ++L)
      for (int K = 0; K < 3; ++K) A.col(3 * j + L) += F(j, K) * T.col(3 * K + L);
  return A;
}

// The stress terms grad_X N_A . (F S) and their tangent
//   delta_u [G_A . A_ij . G_B + d_ij G_A . S G_B].
void add_stress_terms(const Kinematics& k, const Mat3& S_int, const Mat9* CC_int,
                      const StageCoefficients& c, ElementVector& R, ElementMatrix* K) {
  const Mat3 P_int = k.F * S_int;  // int of the first Piola-Kirchhoff stress of G_d
  for (int A = 0; A < 4; ++A) R.segment<3>(4 * A) += P_int * k.G.col(A);
  if (!K) return;
  const Mat9 Amat = push_forward_legs(k.F, *CC_int);
  for (int A = 0; A < 4; ++A) {
    // GA_J A_{iJjL}: row i, column 3j + L, contracted once per node A.
    Eigen::Matrix<double, 3, 9> GA_A;
    for (int i = 0; i < 3; ++i) GA_A.row(i) = k.G.col(A).transpose() * Amat.middleRows<3>(3 * i);
    for (int B = 0; B < 4; ++B) {
      const Vec3 GB = k.G.col(B);
      const double geometric = k.G.col(A).dot(S_int * GB);
      Mat3 block;
      for (int j = 0; j < 3; ++j) block.col(j) = GA_A.middleCols<3>(3 * j) * GB;
      block.diagonal().array() += geometric;
      K->block<3, 3>(4 * A, 4 * B) += c.delta_u * block;
    }
  }
}

// The tangent of the pressure, inertia, mass and stabilization terms. g_A,
// J and grad v are constant on the element; only N, p, pdot (through rho,
// beta) and vdot vary between the points, so the points' sums of a few
// scalars and vectors are taken first and each 4x4 node block is built once.
struct PointSums {
  double W = 0, p = 0;                                  // int 1, int p
  Mat3 sigma0 = Mat3::Zero();                           // int sigma0
  Eigen::Vector4d N = Eigen::Vector4d::Zero();          // int N_A
  Eigen::Vector4d rho_N = Eigen::Vector4d::Zero();      // int rho N_A
  Eigen::Vector4d rate_N = Eigen::Vector4d::Zero();     // int N_A (beta pdot + div v)
  Eigen::Matrix4d rho_NN = Eigen::Matrix4d::Zero();     // int rho N_A N_B
  Eigen::Matrix4d mass_NN = Eigen::Matrix4d::Zero();    // int N_A N_B (alpha_m beta + delta beta' pdot)
  Eigen::Matrix<double, 3, 4> rho_Na = Eigen::Matrix<double, 3, 4>::Zero();   // int rho N_A vdot
  Eigen::Matrix<double, 3, 4> drho_Na = Eigen::Matrix<double, 3, 4>::Zero();  // int rho' N_A vdot
  std::array<Eigen::Matrix<double, 3, 4>, 4> drho_NNa;  // [A]: int rho' N_A N_B vdot
  Vec3 phi = Vec3::Zero(), psi = Vec3::Zero();          // int phi, int psi

  PointSums() {
    for (auto& m : drho_NNa) m.setZero();
  }

  void add(double w, const TetShape& Nq, double pq, double pdot, const material::VolumetricState& vol,
           const Vec3& a, const Vec3& phi_q, const Vec3& psi_q, double mass_rate, const Mat3& sigma0_q,
           const StageCoefficients& c) {
    W += w;
    p += w * pq;
    sigma0 += w * sigma0_q;
    N += w * Nq;
    rho_N += w * vol.rho * Nq;
    rate_N += w * mass_rate * Nq;
    rho_NN += w * vol.rho * Nq * Nq.transpose();
    mass_NN += w * (c.alpha_m * vol.beta + c.delta * vol.dbeta_dP * pdot) * Nq * Nq.transpose();
    rho_Na += w * vol.rho * a * Nq.transpose();
    drho_Na += w * vol.drho_dP * a * Nq.transpose();
    for (int A = 0; A < 4; ++A) drho_NNa[size_t(A)] += w * vol.drho_dP * Nq[A] * a * Nq.transpose();
    phi += w * phi_q;
    psi += w * psi_q;
  }
};

void add_point_terms(const PointSums& t, const Kinematics& k, const StageCoefficients& c, bool dynamic,
                     double tau_J, int J_power, bool prestress, ElementMatrix& K) {
  const double J = k.J;
  for (int A = 0; A < 4; ++A)
    for (int B = 0; B < 4; ++B) {
      const Vec3 gA = k.g.col(A), gB = k.g.col(B);
      const double gAgB = gA.dot(gB);
      auto Kvv = K.block<3, 3>(4 * A, 4 * B);
      auto Kvp = K.block<3, 1>(4 * A, 4 * B + 3);
      auto Kpv = K.block<1, 3>(4 * A + 3, 4 * B);
      double& Kpp = K(4 * A + 3, 4 * B + 3);

      // Momentum: -J p g_A, J sigma0 g_A (d(J g_A)/du_B = J (g_A g_B^T - g_B g_A^T))
      // and the inertia N_A rho J vdot.
      Kvv += c.delta_u * J * t.p * (gB * gA.transpose() - gA * gB.transpose());
      if (prestress) Kvv += c.delta_u * J * t.sigma0 * (gA * gB.transpose() - gB * gA.transpose());
      Kvp += c.delta * (-J * t.N[B]) * gA;
      if (dynamic) {
        Kvv += c.alpha_m * J * t.rho_NN(A, B) * Mat3::Identity();
        Kvv += c.delta_u * J * t.rho_Na.col(A) * gB.transpose();  // dJ/du
        Kvp += c.delta * J * t.drho_NNa[size_t(A)].col(B);         // drho/dp
      }

      // Mass: N_A J (beta pdot + div_x v).
      Kpv += c.delta * J * t.N[A] * gB.transpose();
      Kpv += c.delta_u * J * (t.rate_N[A] * gB.transpose() - t.N[A] * gB.transpose() * k.grad_v);
      Kpp += J * t.mass_NN(A, B);

      // Stabilization g_A . phi.
      Kpv += c.delta_u * (J_power * gA.dot(t.phi) * gB.transpose() - gB.dot(t.phi) * gA.transpose() -
                          gAgB * t.psi.transpose());
      if (dynamic) {
        Kpv += c.alpha_m * tau_J * t.rho_N[B] * gA.transpose();
        Kpp += c.delta * tau_J * (gA.dot(t.drho_Na.col(B)) + gAgB * t.W);
      } else {
        Kpp += c.alpha_m * tau_J * gAgB * t.W;
      }
    }
}

bool finite(const ElementVector& R, const ElementMatrix* K) {
  return R.allFinite() && (!K || K->allFinite());
}

}  // namespace

SolidKernel::SolidKernel(const material::MixedSolid& solid, SolidStabilization stabilization)
    : solids_{&solid}, stab_(stabilization) {}

SolidKernel::SolidKernel(std::vector<const material::MixedSolid*> layers, SolidStabilization stabilization)
    : solids_(std::move(layers)), stab_(stabilization) {
  if (solids_.empty()) throw std::invalid_argument("SolidKernel: no wall law");
}

const material::MixedSolid& SolidKernel::solid(const ElementState& s) const {
  if (solids_.size() == 1) return *solids_.front();
  if (s.layer < 0 || size_t(s.layer) >= solids_.size())
    throw std::out_of_range("SolidKernel: an element of tissue layer " + std::to_string(s.layer) + " of " +
                            std::to_string(solids_.size()));
  return *solids_[size_t(s.layer)];
}

bool SolidKernel::uses_fibers() const {
  for (const auto* m : solids_)
    if (m->uses_fibers()) return true;
  return false;
}

bool SolidKernel::evaluate(const ElementState& s, const StageCoefficients& c, ElementVector& R,
                           ElementMatrix* K) const {
  R.setZero();
  if (K) K->setZero();
  const Kinematics k = kinematics(s);
  if (!(k.J > 0)) return false;
  const material::MixedSolid& law = solid(s);

  Mat3 S_int;
  Mat9 CC_int;
  integrate_isochoric(law.isochoric(), k, s.fibers, S_int, K ? &CC_int : nullptr);
  add_stress_terms(k, S_int, &CC_int, c, R, K);

  const double J = k.J;
  const bool dynamic = c.inertia;
  // tau of the pressure stabilization (see the header): dynamic tau_M J
  // (tau_M itself ~ J), or quasi-static tau_u J.
  const double tau_J = dynamic ? stab_.c_m * k.h / law.wave_speed() * J / law.rho0() * J
                               : stab_.c_u * k.h * k.h / law.isochoric().shear_modulus() * J;
  const int J_power = dynamic ? 2 : 1;  // phi ~ J^J_power through tau and R_M

  const TetQuadrature& quad = wall_quadrature();
  PointSums t;
  for (int q = 0; q < quad.n_points; ++q) {
    const TetShape& N = quad.shape[size_t(q)];
    const double w = 6.0 * k.V0 * quad.weight[size_t(q)];
    const double p = N.dot(s.p), pdot = N.dot(s.pdot);
    const material::VolumetricState vol = law.volumetric().evaluate(p);
    const Vec3 a = dynamic ? Vec3(s.vdot * N) : Vec3::Zero();  // vdot at the point

    // Fine-scale flux phi, stab_A = g_A . phi, and its spatial-gradient part psi.
    const Vec3 psi = tau_J * (dynamic ? k.grad_p : k.grad_pdot);
    const Vec3 phi = dynamic ? Vec3(tau_J * vol.rho * a + psi) : psi;
    const double mass_rate = vol.beta * pdot + k.div_v;  // beta pdot + div_x v

    // The prestress: P += J sigma0 F^-T, so grad_X N_A . P = J sigma0 g_A.
    const Mat3 sigma0 = s.prestress ? s.prestress[q] : Mat3::Zero();
    for (int A = 0; A < 4; ++A) {
      const Vec3 gA = k.g.col(A);
      R.segment<3>(4 * A) += w * (N[A] * vol.rho * J * a - J * p * gA + J * sigma0 * gA);
      R[4 * A + 3] += w * (N[A] * J * mass_rate + gA.dot(phi));
    }
    if (K) t.add(w, N, p, pdot, vol, a, phi, psi, mass_rate, sigma0, c);
  }
  if (K) add_point_terms(t, k, c, dynamic, tau_J, J_power, s.prestress != nullptr, *K);
  return finite(R, K);
}

void SolidKernel::quadrature_stress(const ElementState& s, Mat3* sigma) const {
  const Kinematics k = kinematics(s);
  const material::IsochoricModel& model = solid(s).isochoric();
  const TetQuadrature& quad = wall_quadrature();
  Mat3 S;
  if (!model.uses_fibers()) model.evaluate(k.C, nullptr, S, nullptr);
  for (int q = 0; q < quad.n_points; ++q) {
    if (model.uses_fibers()) model.evaluate(k.C, &s.fibers[q], S, nullptr);
    sigma[q] = k.F * S * k.F.transpose() / k.J - quad.shape[size_t(q)].dot(s.p) * Mat3::Identity();
  }
}

ElementOutput SolidKernel::output(const ElementState& s) const {
  const Kinematics k = kinematics(s);
  const material::MixedSolid& law = solid(s);
  ElementOutput out;
  out.J = k.J;
  Mat3 S_int;
  integrate_isochoric(law.isochoric(), k, s.fibers, S_int, nullptr);
  const TetQuadrature& quad = wall_quadrature();
  double p_int = 0;
  Mat3 sigma0_int = Mat3::Zero();
  for (int q = 0; q < quad.n_points; ++q) {
    const double w = 6.0 * k.V0 * quad.weight[size_t(q)];
    p_int += w * quad.shape[size_t(q)].dot(s.p);
    if (s.prestress) sigma0_int += w * s.prestress[q];
    if (s.fibers) {
      double I[2];
      const int n = law.isochoric().fiber_invariants(k.C, s.fibers[q], I);
      for (int f = 0; f < n; ++f) out.fiber_invariant[f] += w * I[f] / k.V0;
    }
  }
  out.cauchy_stress =
      (k.F * S_int * k.F.transpose() / k.J - p_int * Mat3::Identity() + sigma0_int) / k.V0;
  const Mat3 dev = out.cauchy_stress - out.cauchy_stress.trace() / 3.0 * Mat3::Identity();
  out.von_mises = std::sqrt(1.5 * dev.squaredNorm());
  const Mat3 E = 0.5 * (k.C - Mat3::Identity());
  out.max_principal_strain = Eigen::SelfAdjointEigenSolver<Mat3>(E, Eigen::EigenvaluesOnly).eigenvalues().maxCoeff();
  return out;
}

}  // namespace tunica::fem
