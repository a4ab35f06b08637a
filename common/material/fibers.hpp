// The two collagen fibre families of the GOH model at one material point
// (paper Sec. 2.3), given in the reference configuration.
#pragma once
#include "material/tensor.hpp"

namespace tunica::material {

/// Mean directions of the two fibre families (unit vectors, reference
/// configuration): I4 = a0 . C a0 and I6 = b0 . C b0. Stored per wall
/// quadrature point by tunica-fiber (`fiber_a0`, `fiber_b0`).
struct FiberPair {
  Vec3 a0 = Vec3::UnitX();
  Vec3 b0 = Vec3::UnitX();
  /// The wall normal e_r the families' out-of-plane dispersion is measured
  /// against (zero where unknown: fibres from a file without /e_r).
  Vec3 n0 = Vec3::Zero();
};

/// The two families disposed symmetrically about the axial direction, from the
/// orthonormal local basis (e_c circumferential, e_a axial, e_r radial):
///   a0 = cos(gamma) (cos(theta) e_a + sin(theta) e_c) + sin(gamma) e_r,
///   b0 = cos(gamma) (cos(theta) e_a - sin(theta) e_c) + sin(gamma) e_r.
/// theta is the angle from the axial direction in the wall's tangent plane
/// (theta -> 0: axial fibres, the paper's reading in Sec. 3.2.2), gamma the
/// out-of-plane elevation towards e_r (0: fibres in the tangent plane).
/// The paper prints these formulas with sin(gamma) and cos(gamma) swapped,
/// i.e. gamma measured from e_r, yet tabulates gamma = 0 for in-plane fibres
/// (Table 1); we follow the table: gamma here is 90 deg minus the printed one.
/// n0 is e_r.
FiberPair goh_fiber_pair(const Vec3& e_c, const Vec3& e_a, const Vec3& e_r, double theta,
                         double gamma = 0.0);

}  // namespace tunica::material
