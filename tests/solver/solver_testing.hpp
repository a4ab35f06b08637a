// Shared by the solver tests: a quarter of a thick tube wall meshed with the
// gmsh API, analytic fibres, case files, reading results, and the
// (semi-)analytic inflation of an incompressible tube in plane strain.
#pragma once
#include <gmsh.h>
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <cmath>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "../support/testing.hpp"
#include "fem/quadrature.hpp"
#include "io/fiber_file.hpp"
#include "io/msh_reader.hpp"
#include "io/xdmf.hpp"
#include "material/fibers.hpp"

namespace tunica::testing {

// ---- The quarter tube --------------------------------------------------------

struct TubeWall {
  double Ri = 0.3, Ro = 0.45, L = 0.1;
};

// The quarter tube's surface `tag` by its bounding box (R_m: a layer
// boundary, or 0 for none).
inline std::string quarter_tube_face(const TubeWall& t, double Rm, int tag) {
  const double eps = 1e-6;
  double x0, y0, z0, x1, y1, z1;
  gmsh::model::getBoundingBox(2, tag, x0, y0, z0, x1, y1, z1);
  if (z1 < eps) return "wall_inlet";
  if (z0 > t.L - eps) return "wall_outlet";
  if (x1 < eps) return "sym_x";
  if (y1 < eps) return "sym_y";
  if (x1 < t.Ri + eps) return "interface";
  if (Rm > 0 && x1 < Rm + eps) return "layer_media_adventitia";
  return "exterior";
}

// The model's surfaces as physical groups by name (tags from 10), its
// tetrahedra of size h (Delaunay on one thread: the same mesh every run),
// written as gmsh 4.1.
inline void name_faces_mesh_and_write(const std::string& file, const TubeWall& t, double Rm, double h) {
  std::map<std::string, std::vector<int>> faces;
  gmsh::vectorpair surfaces;
  gmsh::model::getEntities(surfaces, 2);
  for (const auto& [dim, tag] : surfaces) faces[quarter_tube_face(t, Rm, tag)].push_back(tag);
  int tag = 10;
  for (const auto& [name, tags] : faces) {
    gmsh::model::addPhysicalGroup(2, tags, tag);
    gmsh::model::setPhysicalName(2, tag++, name);
  }
  gmsh::option::setNumber("Mesh.MeshSizeMin", h);
  gmsh::option::setNumber("Mesh.MeshSizeMax", h);
  gmsh::option::setNumber("Mesh.Algorithm3D", 1);  // Delaunay: deterministic (HXT is not, even on one thread)
  gmsh::option::setNumber("General.NumThreads", 1);  // the same mesh on every run
  gmsh::model::mesh::generate(3);
  gmsh::option::setNumber("Mesh.MshFileVersion", 4.1);
  gmsh::write(file);
  gmsh::finalize();
}

// The quarter of the ring r0 <= r <= r1 (OpenCASCADE, not synchronized).
inline gmsh::vectorpair quarter_ring(const TubeWall& t, double r0, double r1) {
  namespace occ = gmsh::model::occ;
  std::vector<gmsh::vectorpair> map;
  gmsh::vectorpair ring, quarter;
  occ::cut({{3, occ::addCylinder(0, 0, 0, 0, 0, t.L, r1)}}, {{3, occ::addCylinder(0, 0, 0, 0, 0, t.L, r0)}}, ring, map);
  occ::intersect(ring, {{3, occ::addBox(0, 0, 0, 1.1 * t.Ro, 1.1 * t.Ro, t.L)}}, quarter, map);
  return quarter;
}

/// The wall R_i <= r <= R_o, x >= 0, y >= 0, 0 <= z <= L, tetrahedra of size
/// h, written as gmsh 4.1 with the mesher's names: volume `wall`, surfaces
/// `interface` (r = R_i), `exterior` (r = R_o), `wall_inlet` (z = 0),
/// `wall_outlet` (z = L), and the symmetry planes `sym_x` (x = 0), `sym_y` (y = 0).
inline void write_quarter_tube(const std::string& file, const TubeWall& t, double h) {
  gmsh::initialize();
  gmsh::option::setNumber("General.Terminal", 0);
  gmsh::model::add("quarter-tube");
  const gmsh::vectorpair quarter = quarter_ring(t, t.Ri, t.Ro);
  gmsh::model::occ::synchronize();
  gmsh::model::addPhysicalGroup(3, {quarter[0].second}, 2);
  gmsh::model::setPhysicalName(3, 2, "wall");
  name_faces_mesh_and_write(file, t, 0, h);
}

/// The same quarter tube in two tissue layers split at R_m (mesh/tissue_layers.hpp's
/// names): volumes `wall_media` (R_i..R_m) and `wall_adventitia` (R_m..R_o)
/// meshed conforming (OpenCASCADE fragments), the surface between them
/// `layer_media_adventitia`, the other faces as above.
inline void write_layered_quarter_tube(const std::string& file, const TubeWall& t, double Rm, double h) {
  gmsh::initialize();
  gmsh::option::setNumber("General.Terminal", 0);
  gmsh::model::add("layered-quarter-tube");
  gmsh::vectorpair out;
  std::vector<gmsh::vectorpair> map;
  gmsh::model::occ::fragment(quarter_ring(t, t.Ri, Rm), quarter_ring(t, Rm, t.Ro), out, map);
  gmsh::model::occ::synchronize();
  gmsh::vectorpair volumes;
  gmsh::model::getEntities(volumes, 3);
  for (const auto& [dim, tag] : volumes) {
    double x0, y0, z0, x1, y1, z1;
    gmsh::model::getBoundingBox(dim, tag, x0, y0, z0, x1, y1, z1);
    const bool inner = x1 < Rm + 1e-6;
    gmsh::model::addPhysicalGroup(3, {tag}, inner ? 2 : 3);
    gmsh::model::setPhysicalName(3, inner ? 2 : 3, inner ? "wall_media" : "wall_adventitia");
  }
  name_faces_mesh_and_write(file, t, Rm, h);
}

/// Analytic fibres of a straight tube along z: at each wall quadrature point
/// e_r radial, e_c = e_z x e_r, e_a = e_z, then goh_fiber_pair at +-theta.
inline void write_tube_fibers(const std::string& fibers_file, const std::string& mesh_file, double theta) {
  const data::TetMesh mesh = io::read_msh(mesh_file, {{"wall"}, {}});
  io::FiberField f;
  f.signature = io::fiber_mesh_signature(mesh);
  const fem::TetQuadrature& quad = fem::wall_quadrature();
  for (const auto& t : mesh.tets) {
    fem::TetNodes X;
    for (int a = 0; a < 4; ++a) X.col(a) = mesh.nodes[size_t(t[size_t(a)])];
    for (int q = 0; q < quad.n_points; ++q) {
      const Eigen::Vector3d x = X * quad.shape[size_t(q)];
      const Eigen::Vector3d e_r = Eigen::Vector3d(x.x(), x.y(), 0).normalized();
      const Eigen::Vector3d e_a = Eigen::Vector3d::UnitZ(), e_c = e_a.cross(e_r);
      f.fibers.push_back(material::goh_fiber_pair(e_c, e_a, e_r, theta));
      f.e_r.push_back(e_r), f.e_c.push_back(e_c), f.e_a.push_back(e_a), f.points.push_back(x);
    }
  }
  io::write_fiber_file(fibers_file, f);
}

// ---- Running tunica-solve -----------------------------------------------------

/// case.yaml for the inflation of the quarter tube: plane strain (ends
/// axially fixed), symmetry planes, a follower pressure ramped linearly over
/// the steps, quasi-static.
/// The quarter tube's constraints: plane strain and the symmetry planes.
inline std::string quarter_tube_constraints() {
  return "boundary_conditions:\n"
         "  wall_inlet: {type: fixed_axial}\n"
         "  wall_outlet: {type: fixed_axial}\n"
         "  sym_x: {type: fixed_axial}\n"
         "  sym_y: {type: fixed_axial}\n";
}

inline std::string inflation_case(const std::string& wall_material, double pressure, int steps,
                                  const std::string& extra = "") {
  return "material:\n  wall: " + wall_material + "\n" + quarter_tube_constraints() +
         "  interface: {type: pressure, value: " +
         std::to_string(pressure) + ", ramp: 1.0}\n" +
         "time: {dt: " + std::to_string(1.0 / steps) + ", steps: " + std::to_string(steps) +
         ", quasi_static: true}\n" + extra;
}

inline RunResult solve(const std::string& case_file, const std::string& mesh, const std::string& out,
                       const std::string& extra_args = "") {
  return run(bin("tunica-solve") + " --case " + case_file + " --mesh " + mesh + " --out " + out + " " + extra_args);
}

/// Per output step k: the mean deformed radius of the nodes of `face`.
struct Inflation {
  std::vector<double> time, mean_radius, min_radius, max_radius;
};
inline Inflation inner_radius(const std::string& out, const std::string& mesh_file, const std::string& face) {
  const data::TetMesh mesh = io::read_msh(mesh_file, {{"wall"}, {}});
  std::vector<int> nodes;
  for (const auto& t : mesh.faces.at(face)) nodes.insert(nodes.end(), t.begin(), t.end());
  std::sort(nodes.begin(), nodes.end());
  nodes.erase(std::unique(nodes.begin(), nodes.end()), nodes.end());
  Inflation r;
  const auto steps = io::read_xdmf_steps(out + "/results.xdmf");
  for (size_t k = 0; k < steps.size(); ++k) {
    const auto u = io::read_h5_dataset(out + "/results.h5", "/displacement/" + std::to_string(k));
    double sum = 0, lo = 1e300, hi = -1e300;
    for (int v : nodes) {
      const Eigen::Vector3d x = mesh.nodes[size_t(v)] + Eigen::Vector3d(u[3 * size_t(v)], u[3 * size_t(v) + 1], 0);
      const double rad = std::hypot(x.x(), x.y());
      sum += rad, lo = std::min(lo, rad), hi = std::max(hi, rad);
    }
    r.time.push_back(steps[k].time);
    r.mean_radius.push_back(sum / double(nodes.size()));
    r.min_radius.push_back(lo);
    r.max_radius.push_back(hi);
  }
  return r;
}

// ---- Incompressible plane-strain inflation (independent of the solver) ------
//
// Kinematics: r^2 = R^2 + c, c = r_i^2 - R_i^2; lambda_theta = r/R,
// lambda_r = R/r = 1/lambda_theta, lambda_z = 1. Equilibrium
// d sigma_rr/dr = (sigma_tt - sigma_rr)/r with sigma_rr(r_i) = -P,
// sigma_rr(r_o) = 0 gives P = int_{r_i}^{r_o} (sigma_tt - sigma_rr)/r dr.

/// sigma_tt - sigma_rr at hoop stretch l for incompressible NH: mu (l^2 - l^-2).
inline std::function<double(double)> neo_hookean_difference(double mu) {
  return [mu](double l) { return mu * (l * l - 1 / (l * l)); };
}

/// The same for incompressible GOH with two in-plane families at +-theta
/// from the axis: neo-Hookean plus, per family,
/// 2 k1 E exp(k2 E^2) [kappa (l^2 - l^-2) + (1 - 3 kappa) sin^2(theta) l^2],
/// E = kappa I1 + (1 - 3 kappa) I4 - 1, I1 = l^2 + l^-2 + 1,
/// I4 = cos^2(theta) + sin^2(theta) l^2.
inline std::function<double(double)> goh_difference(double mu, double k1, double k2, double kappa, double theta) {
  return [=](double l) {
    const double s2 = std::sin(theta) * std::sin(theta);
    const double I1 = l * l + 1 / (l * l) + 1, I4 = (1 - s2) + s2 * l * l;
    const double E = kappa * I1 + (1 - 3 * kappa) * I4 - 1;
    return mu * (l * l - 1 / (l * l)) +
           2 * 2 * k1 * E * std::exp(k2 * E * E) * (kappa * (l * l - 1 / (l * l)) + (1 - 3 * kappa) * s2 * l * l);
  };
}

/// P(c) by composite 5-point Gauss-Legendre over [r_i, r_o] (200 panels).
inline double inflation_pressure(const std::function<double(double)>& difference, double Ri, double Ro, double c) {
  static const double x[5] = {-0.9061798459386640, -0.5384693101056831, 0.0, 0.5384693101056831, 0.9061798459386640};
  static const double w[5] = {0.2369268850561891, 0.4786286704993665, 0.5688888888888889, 0.4786286704993665,
                              0.2369268850561891};
  const double ri = std::sqrt(Ri * Ri + c), ro = std::sqrt(Ro * Ro + c);
  const int panels = 200;
  double P = 0;
  for (int k = 0; k < panels; ++k) {
    const double a = ri + (ro - ri) * k / panels, b = ri + (ro - ri) * (k + 1) / panels;
    for (int q = 0; q < 5; ++q) {
      const double r = 0.5 * (a + b) + 0.5 * (b - a) * x[q];
      const double l = r / std::sqrt(r * r - c);
      P += 0.5 * (b - a) * w[q] * difference(l) / r;
    }
  }
  return P;
}

/// The deformed inner radius r_i at pressure P (bisection on c, P(c) increasing).
inline double inflated_radius(const std::function<double(double)>& difference, double Ri, double Ro, double P) {
  double lo = 0, hi = Ri * Ri;
  while (inflation_pressure(difference, Ri, Ro, hi) < P) hi *= 2;
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    (inflation_pressure(difference, Ri, Ro, mid) < P ? lo : hi) = mid;
  }
  return std::sqrt(Ri * Ri + 0.5 * (lo + hi));
}

}  // namespace tunica::testing
