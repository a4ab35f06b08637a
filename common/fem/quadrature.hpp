// Quadrature rules on the reference tetrahedron and triangle.
//
// Weights sum to the reference measure (1/6 for the tetrahedron, 1/2 for the
// triangle), as in PERIGEE's QuadPts_Gauss_Tet (formulation.md 2.1 quotes its
// centroid weight -0.8/6). On a P1 element
//   int_T f dx = sum_q w_q f(x(xi_q)) |det J| = 6 |V| sum_q w_q f(x(xi_q)).
// The shape values N_a(xi_q) are stored with each rule, so element loops
// only read them. Covered by tests/fem/test_quadrature.cpp.
#pragma once
#include <Eigen/Core>

#include <array>

#include "fem/tetrahedron.hpp"
#include "fem/triangle.hpp"

namespace tunica::fem {

inline constexpr int kMaxTetPoints = 11;

/// Tetrahedron rules (Keast 1986 / Stroud T3:*): name = points, degree =
/// highest polynomial degree integrated exactly.
enum class TetRule {
  kPoints1,   ///< centroid, degree 1
  kPoints4,   ///< degree 2, equal positive weights
  kPoints5,   ///< degree 3, centroid weight -4/5 (x 1/6): PERIGEE's nqp_vol = 5
  kPoints11,  ///< degree 4 (Keast), centroid weight negative
};

/// The rule of the wall volume integrals, and therefore the points at which
/// tunica-fiber writes the fibre directions and tunica-prestress sigma0
/// (paper Sec. 2.2 remark: the local basis is generated at the quadrature
/// points directly; formulation.md 7.1: sigma0 per quadrature point per solid
/// element). It is the solver's volume rule (formulation.md 2.1, 5 points,
/// degree 3) so that those per-point fields are used at the very points
/// they were computed: fibers.h5, prestress.h5 and the solid assembly must
/// agree on it, point for point, in the order of TetQuadrature::xi.
inline constexpr TetRule kWallQuadrature = TetRule::kPoints5;
inline constexpr int kWallQuadraturePoints = 5;

struct TetQuadrature {
  const char* name = "";
  int degree = 0;
  int n_points = 0;
  std::array<Vec3, kMaxTetPoints> xi{};      ///< reference points
  std::array<double, kMaxTetPoints> weight{};  ///< sum to 1/6
  std::array<TetShape, kMaxTetPoints> shape{}; ///< N_a(xi_q)
};

/// One shared, immutable instance per rule.
const TetQuadrature& tet_quadrature(TetRule rule);
/// The smallest rule exact for `degree` (0..4); std::out_of_range beyond
/// (a programming error, not bad input).
const TetQuadrature& tet_quadrature_for_degree(int degree);
inline const TetQuadrature& wall_quadrature() { return tet_quadrature(kWallQuadrature); }

/// Physical positions x(xi_q) of the rule's points on element `x`
/// (entries past n_points are left zero).
inline std::array<Vec3, kMaxTetPoints> tet_quadrature_points(const TetNodes& x,
                                                             const TetQuadrature& q) {
  std::array<Vec3, kMaxTetPoints> p{};
  for (int i = 0; i < q.n_points; ++i) p[size_t(i)] = x * q.shape[size_t(i)];
  return p;
}

inline constexpr int kMaxTriPoints = 3;

/// Triangle rules for boundary faces.
enum class TriRule {
  kPoints1,  ///< centroid, degree 1
  kPoints3,  ///< Strang-Fix interior points (1/6, 1/6, 2/3), degree 2
};

struct TriQuadrature {
  const char* name = "";
  int degree = 0;
  int n_points = 0;
  std::array<Eigen::Vector2d, kMaxTriPoints> xi{};  ///< reference points
  std::array<double, kMaxTriPoints> weight{};       ///< sum to 1/2
  std::array<TriShape, kMaxTriPoints> shape{};      ///< N_a(xi_q)
};

const TriQuadrature& tri_quadrature(TriRule rule);

/// Physical positions of the rule's points on triangle `x`.
inline std::array<Vec3, kMaxTriPoints> tri_quadrature_points(const TriNodes& x,
                                                             const TriQuadrature& q) {
  std::array<Vec3, kMaxTriPoints> p{};
  for (int i = 0; i < q.n_points; ++i) p[size_t(i)] = x * q.shape[size_t(i)];
  return p;
}

}  // namespace tunica::fem
