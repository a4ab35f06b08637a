// Tetrahedron and prism primitives of the mesher: the smallest dihedral
// angle (the quality measure of docs/mesh-quality.md) and the splits of
// prisms and quads by the lowest-node diagonal, which makes neighbours cut a
// shared quad alike.
#pragma once
#include <Eigen/Core>

#include <algorithm>
#include <array>

namespace tunica::mesh {

/// Smallest of the six dihedral angles of a tet, degrees.
double min_dihedral_deg(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c,
                        const Eigen::Vector3d& d);
/// min_dihedral_deg of tet (a, b, c, d) if its volume is positive, else -1:
/// the quality a local mesh change may not lower.
double oriented_min_dihedral_deg(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c,
                                 const Eigen::Vector3d& d);

/// Splits prism (a,b,c bottom; d,e,f top, d over a) into 3 tets whose quad
/// faces are cut by the diagonal through their lowest node id.
std::array<std::array<long, 4>, 3> split_prism(const std::array<long, 6>& p);

/// A tet's node tags in increasing order: the key that puts a mesher's tets
/// in an order of their own, not the one the mesher left them in.
inline std::array<long, 4> sorted_nodes(std::array<long, 4> t) {
  std::sort(t.begin(), t.end());
  return t;
}

/// Quad (p, q, r, s), in cyclic order, cut by the diagonal through its
/// lowest node: the cut split_prism makes of a prism's quad faces.
std::array<std::array<long, 3>, 2> split_quad(const std::array<long, 4>& q);

}  // namespace tunica::mesh
