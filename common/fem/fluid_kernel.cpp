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

namespace {

// The tangent of the comment in fluid_kernel.hpp, regrouped so that the
// quadrature loop adds scalars and 3-vectors and each 3x3 block is built
// once. With G = grad v, g_a = grad N_a (both constant on a P1 element) and
// alpha_b = alpha_m rho N_b + delta rho c . g_b, node b's velocity enters
// r_M through D_b = alpha_b I + delta rho N_b G, so
//   G D_b = alpha_b G + delta rho N_b G^2,  g_a^T D_b = alpha_b g_a^T + delta rho N_b (G^T g_a)^T,
// and with s_ab = N_a + tau_M rho c.g_a - tau_M^2 rho r_M.g_a every term of
// K_vv(a, b) is a sum over the points of one of
//   I, G, G^2, r_M g_a^T, r_M (G^T g_a)^T, g_a g_b^T
// times a scalar, plus the viscous block (constant: its integral is V times
// the block). Likewise K_vp, K_pv and K_pp.
struct TangentSums {
  Eigen::Matrix4d cI = Eigen::Matrix4d::Zero(), cG = Eigen::Matrix4d::Zero(), cG2 = Eigen::Matrix4d::Zero();
  Eigen::Matrix<double, 3, 4> m = Eigen::Matrix<double, 3, 4>::Zero();  // of r_M g_a^T, per b
  Eigen::Matrix<double, 3, 4> n = Eigen::Matrix<double, 3, 4>::Zero();  // of r_M (G^T g_a)^T, per b
  Eigen::Vector4d N = Eigen::Vector4d::Zero();        // int N_a
  Eigen::Vector4d vp = Eigen::Vector4d::Zero();       // K_vp's g_b coefficient, per a
  Eigen::Vector4d tm_N = Eigen::Vector4d::Zero();     // int tau_M rho N_a
  Eigen::Vector4d tm_alpha = Eigen::Vector4d::Zero();  // int tau_M alpha_b
  Vec3 tm2_rM = Vec3::Zero();                          // int tau_M^2 rho r_M
  double tc = 0, tm = 0;                               // int tau_C, int tau_M
};

}  // namespace

bool FluidKernel::evaluate(const ElementState& s, const StageCoefficients& cf, ElementVector& R,
                           ElementMatrix* K) const {
  R.setZero();
  const TetGeometry geo = tet_geometry(s.X + s.u);  // the current (moving) configuration
  if (!(geo.volume > 0)) {
    if (K) K->setZero();
    return false;
  }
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
  TangentSums t;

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
    const Eigen::RowVector4d c_g = c.transpose() * g, r_g = rM.transpose() * g;  // c . g_a, r_M . g_a
    for (int a = 0; a < 4; ++a) {
      const Vec3 ga = g.col(a);
      const Vec3 Rv = N[a] * rho * (vdot + gv_c) - ga * p + sigma_visc * ga + tm * rho * c_g[a] * rM -
                      tm * rho * N[a] * gv_rM - tm * tm * rho * r_g[a] * rM + tc * ga * div_v;
      R.segment<3>(4 * a) += w * Rv;
      R[4 * a + 3] += w * (N[a] * div_v + tm * r_g[a]);
    }
    if (!K) continue;
    const Eigen::Vector4d alpha = am * rho * N + dl * rho * c_g.transpose();
    const Eigen::Vector4d s_a = N + tm * rho * c_g.transpose() - tm * tm * rho * r_g.transpose();
    t.cI += w * (s_a * alpha.transpose() - dl * tm * rho * N * r_g);
    t.cG += w * (dl * rho * s_a * N.transpose() - tm * rho * N * alpha.transpose());
    t.cG2 -= w * tm * rho * rho * dl * N * N.transpose();
    t.vp += w * dl * (tm * rho * c_g.transpose() - tm * tm * rho * r_g.transpose());
    t.m += w * rM * (tm * rho * dl * N - tm * tm * rho * alpha).transpose();
    t.n -= w * tm * tm * rho * rho * dl * rM * N.transpose();
    t.N += w * N;
    t.tm_N += w * tm * rho * N;
    t.tm_alpha += w * tm * alpha;
    t.tm2_rM += w * tm * tm * rho * rM;
    t.tc += w * tc;
    t.tm += w * tm;
  }
  if (K) {
    const Mat3 G2 = grad_v * grad_v;
    const Eigen::Matrix<double, 3, 4> Gt_g = grad_v.transpose() * g;  // G^T g_a
    for (int b = 0; b < 4; ++b) {
      const Vec3 gb = g.col(b);
      for (int a = 0; a < 4; ++a) {
        const Vec3 ga = g.col(a);
        const Mat3 Kvv = t.cI(a, b) * Mat3::Identity() + t.cG(a, b) * grad_v + t.cG2(a, b) * G2 +
                         t.m.col(b) * ga.transpose() + t.n.col(b) * Gt_g.col(a).transpose() +
                         dl * (t.tc * ga * gb.transpose() + geo.volume * fluid_.viscous_block(ga, gb));
        const Vec3 Kvp = -dl * t.N[b] * ga + t.vp[a] * gb - dl * t.tm_N[a] * (grad_v * gb) -
                         dl * ga.dot(gb) * t.tm2_rM;
        const Eigen::RowVector3d Kpv = dl * t.N[a] * gb.transpose() + t.tm_alpha[b] * ga.transpose() +
                                       dl * t.tm_N[b] * Gt_g.col(a).transpose();
        K->block<3, 3>(4 * a, 4 * b) = Kvv;
        K->block<3, 1>(4 * a, 4 * b + 3) = Kvp;
        K->block<1, 3>(4 * a + 3, 4 * b) = Kpv;
        (*K)(4 * a + 3, 4 * b + 3) = dl * t.tm * ga.dot(gb);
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
