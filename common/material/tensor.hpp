// Fixed-size tensor algebra shared by the constitutive models.
//
// Fourth-order tensors on 3D are stored as 9x9 matrices, row 3*I+J and column
// 3*K+L for the component (IJKL), so that a double contraction A : CC is a
// matrix-vector product of vec(A) with CC. Everything is fixed size and
// inline: these helpers run at every quadrature point.
#pragma once
#include <Eigen/Core>
#include <Eigen/LU>  // inverse(), determinant()

namespace tunica::material {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
using Vec9 = Eigen::Matrix<double, 9, 1>;
using Mat9 = Eigen::Matrix<double, 9, 9>;

/// Row (or column) of the component (I, J) in a Mat9.
constexpr int idx(int I, int J) { return 3 * I + J; }

/// vec(A)_{3I+J} = A_IJ (independent of Eigen's storage order).
inline Vec9 vec9(const Mat3& A) {
  Vec9 v;
  for (int I = 0; I < 3; ++I)
    for (int J = 0; J < 3; ++J) v[idx(I, J)] = A(I, J);
  return v;
}

/// (A (x) B)_IJKL = A_IJ B_KL, added with weight w: CC += w A (x) B.
inline void add_outer(double w, const Mat3& A, const Mat3& B, Mat9& CC) {
  CC.noalias() += w * vec9(A) * vec9(B).transpose();
}

/// (A (.) A)_IJKL = (A_IK A_JL + A_IL A_JK) / 2 for symmetric A, added with
/// weight w. With A = C^-1 this is -dC^-1/dC.
inline void add_sym_product(double w, const Mat3& A, Mat9& CC) {
  const double h = 0.5 * w;
  for (int I = 0; I < 3; ++I)
    for (int J = 0; J < 3; ++J)
      for (int K = 0; K < 3; ++K)
        for (int L = 0; L < 3; ++L)
          CC(idx(I, J), idx(K, L)) += h * (A(I, K) * A(J, L) + A(I, L) * A(J, K));
}

/// The symmetric fourth-order identity (d_IK d_JL + d_IL d_JK) / 2 times w.
inline void add_sym_identity(double w, Mat9& CC) { add_sym_product(w, Mat3::Identity(), CC); }

/// (grad w : 2 eps(v)) / 2 for w = N_A e_i, v = N_B e_j, per unit volume:
/// gA . gB d_ij + gA_j gB_i. The shear block of the fluid and elastic kernels.
inline Mat3 sym_gradient_block(const Vec3& grad_NA, const Vec3& grad_NB) {
  return grad_NA.dot(grad_NB) * Mat3::Identity() + grad_NB * grad_NA.transpose();
}

}  // namespace tunica::material
