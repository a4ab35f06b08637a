#include "fem/fluid_kernel.hpp"

#include <cmath>

#include "fem/quadrature.hpp"

namespace tunica::fem {

FluidKernel::FluidKernel(const material::NewtonianFluid& fluid, FluidStabilization stabilization)
    : fluid_(fluid), stab_(stabilization) {}

void FluidKernel::tau(const Vec3& c, const Mat3& G, double dt, double& tau_m, double& tau_c) const {
  const double rho = fluid_.density(), nu = fluid_.kinematic_viscosity();
  const double time = dt > 0 ? stab_.c_t / (dt * dt) : 0.0;
  tau_m = 1.0 / (rho * std::sqrt(time + c.dot(G * c) + stab_.c_i * nu * nu * G.cwiseProduct(G).sum()));
  tau_c = stab_.c_tauc / (tau_m * G.trace());
}

bool FluidKernel::evaluate(const ElementState& s, const StageCoefficients& cf, ElementVector& R,
                           ElementMatrix* K) const {
  R.setZero();
  if (K) K->setZero();
  const TetGeometry geo = tet_geometry(s.X + s.u);  // the current (moving) configuration
  if (!(geo.volume > 0)) return false;
  const TetGradients& g = geo.grad;
  const Mat3 G = tet_metric(geo.dxi_dx);
  const double rho = fluid_.density();
  const double am = cf.inertia ? cf.alpha_m : 0.0, dl = cf.delta;
  const double dt = cf.inertia ? cf.dt : 0.0;
  const Mat3 grad_v = s.v * g.transpose();  // (grad v)_ij = dv_i/dx_j, constant on P1
  const double div_v = grad_v.trace();
  const Vec3 grad_p = g * s.p;
  const Mat3 sigma_visc = fluid_.viscous_stress(grad_v);
  const TetQuadrature& quad = wall_quadrature();
  // Frozen tau (testing): the same points of the reference state.
  const ElementState& ts = stab_.freeze_tau ? *stab_.freeze_tau : s;

  for (int q = 0; q < quad.n_points; ++q) {
    const double w = 6.0 * geo.volume * quad.weight[size_t(q)];
    const TetShape& N = quad.shape[size_t(q)];
    const Vec3 c = (s.v - s.vhat) * N;  // dc/dv_b = N_b I: the tangent below holds for both
    const Vec3 vdot = cf.inertia ? Vec3(s.vdot * N) : Vec3::Zero();
    const double p = s.p.dot(N);
    double tm, tc;
    tau(Vec3((ts.v - ts.vhat) * N), G, dt, tm, tc);
    const Vec3 gv_c = grad_v * c;
    const Vec3 rM = rho * (vdot + gv_c) + grad_p;
    const Vec3 gv_rM = grad_v * rM;
    for (int a = 0; a < 4; ++a) {
      const Vec3 ga = g.col(a);
      const double c_ga = c.dot(ga), r_ga = rM.dot(ga);
      const Vec3 Rv = N[a] * rho * (vdot + gv_c) - ga * p + sigma_visc * ga + tm * rho * c_ga * rM -
                      tm * rho * N[a] * gv_rM - tm * tm * rho * r_ga * rM + tc * ga * div_v;
      R.segment<3>(4 * a) += w * Rv;
      R[4 * a + 3] += w * (N[a] * div_v + tm * ga.dot(rM));
    }
    if (!K) continue;
    for (int b = 0; b < 4; ++b) {
      const Vec3 gb = g.col(b);
      // d r_M / d(unknown of node b): velocity part D_b (3x3), pressure part e_b.
      const Mat3 D = am * rho * N[b] * Mat3::Identity() + dl * rho * (N[b] * grad_v + c.dot(gb) * Mat3::Identity());
      const Vec3 e = dl * gb;
      for (int a = 0; a < 4; ++a) {
        const Vec3 ga = g.col(a);
        const double c_ga = c.dot(ga), r_ga = rM.dot(ga);
        Mat3 Kvv = N[a] * D;  // Galerkin inertia + convection: N_a d(r_M - grad p)/dv_b
        Kvv += dl * fluid_.viscous_block(ga, gb);
        Kvv += tm * rho * (c_ga * D + dl * N[b] * rM * ga.transpose());
        Kvv -= tm * rho * N[a] * (dl * gb.dot(rM) * Mat3::Identity() + grad_v * D);
        Kvv -= tm * tm * rho * (rM * (ga.transpose() * D) + r_ga * D);
        Kvv += dl * tc * ga * gb.transpose();
        Vec3 Kvp = -dl * ga * N[b] + tm * rho * c_ga * e - tm * rho * N[a] * (grad_v * e) -
                   tm * tm * rho * (ga.dot(e) * rM + r_ga * e);
        const Eigen::RowVector3d Kpv = dl * N[a] * gb.transpose() + tm * ga.transpose() * D;
        const double Kpp = tm * ga.dot(e);
        K->block<3, 3>(4 * a, 4 * b) += w * Kvv;
        K->block<3, 1>(4 * a, 4 * b + 3) += w * Kvp;
        K->block<1, 3>(4 * a + 3, 4 * b) += w * Kpv;
        (*K)(4 * a + 3, 4 * b + 3) += w * Kpp;
      }
    }
  }
  return R.allFinite() && (!K || K->allFinite());
}

ElementOutput FluidKernel::output(const ElementState& s) const {
  ElementOutput o;
  const TetGeometry geo = tet_geometry(s.X + s.u);
  const Mat3 grad_v = s.v * geo.grad.transpose();
  o.cauchy_stress = fluid_.viscous_stress(grad_v) - s.p.mean() * Mat3::Identity();
  const Mat3 d = o.cauchy_stress - o.cauchy_stress.trace() / 3.0 * Mat3::Identity();
  o.von_mises = std::sqrt(1.5 * d.cwiseProduct(d).sum());
  o.J = 1;
  return o;
}

}  // namespace tunica::fem
