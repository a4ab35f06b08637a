// Mesh motion of the fluid region (solver/mesh_motion, formulation.md 6): the
// harmonic extension reproduces every affine displacement exactly (P1
// interpolates it and it is harmonic), with the boundary given whole or
// sliding in the cap planes; a non-affine interface displacement gives a
// bounded extension (maximum principle) that matches the given values.
#include <gmsh.h>
#include <gtest/gtest.h>
#include <petscsys.h>

#include <cmath>
#include <set>

#include "../support/testing.hpp"
#include "fem/partitioned_mesh.hpp"
#include "../support/fsi_testing.hpp"
#include "io/msh_reader.hpp"
#include "solver/mesh_motion.hpp"

namespace tunica::testing {
namespace {

using Eigen::Vector3d;

constexpr double kR = 0.3, kL = 1.0;

// A fluid tube r = 0.3, 0 <= z <= 1 with faces inlet, outlet, interface.
data::TetMesh tube(const TempDir& dir, double h) {
  const std::string file = dir / "tube.msh";
  gmsh::initialize();
  gmsh::option::setNumber("General.Terminal", 0);
  gmsh::model::add("tube");
  const int v = gmsh::model::occ::addCylinder(0, 0, 0, 0, 0, kL, kR);
  gmsh::model::occ::synchronize();
  gmsh::vectorpair surfaces;
  gmsh::model::getEntities(surfaces, 2);
  std::map<std::string, std::vector<int>> faces;
  for (const auto& [dim, tag] : surfaces) {
    double x0, y0, z0, x1, y1, z1;
    gmsh::model::getBoundingBox(dim, tag, x0, y0, z0, x1, y1, z1);
    faces[z1 < 1e-6 ? "inlet" : z0 > kL - 1e-6 ? "outlet" : "interface"].push_back(tag);
  }
  gmsh::model::addPhysicalGroup(3, {v}, 1);
  gmsh::model::setPhysicalName(3, 1, "fluid");
  int tag = 10;
  for (const auto& [name, tags] : faces) {
    gmsh::model::addPhysicalGroup(2, tags, tag);
    gmsh::model::setPhysicalName(2, tag++, name);
  }
  gmsh::option::setNumber("Mesh.MeshSizeMax", h);
  gmsh::option::setNumber("Mesh.Algorithm3D", 1);
  gmsh::option::setNumber("General.NumThreads", 1);
  gmsh::model::mesh::generate(3);
  gmsh::option::setNumber("Mesh.MshFileVersion", 4.1);
  gmsh::write(file);
  gmsh::finalize();
  return io::read_msh(file, {{"fluid"}, {}});
}

std::set<int> face_nodes(const data::TetMesh& m, const std::string& face) {
  std::set<int> s;
  for (const auto& t : m.faces.at(face)) s.insert(t.begin(), t.end());
  return s;
}

// Writes f(x) into the owned slots of `u` at the nodes accepted by `where`
// (all nodes when null), 0 elsewhere; ghosts updated.
void fill(const fem::PartitionedMesh& pm, Vec u, const std::function<Vector3d(const Vector3d&)>& f,
          const std::function<bool(int)>& where) {
  PetscScalar* a;
  VecGetArray(u, &a);
  for (size_t i = 0; i < pm.owned_nodes().size(); ++i) {
    const int node = pm.owned_nodes()[i];
    const Vector3d value = !where || where(node) ? f(pm.mesh().nodes[size_t(node)]) : Vector3d::Zero();
    for (int c = 0; c < 3; ++c) a[4 * i + size_t(c)] = value[c];
    a[4 * i + 3] = 0;
  }
  VecRestoreArray(u, &a);
  fem::update_ghosts(u);
}

// Largest |u(node) - f(x_node)| over the owned nodes.
double max_error(const fem::PartitionedMesh& pm, Vec u, const std::function<Vector3d(const Vector3d&)>& f) {
  const PetscScalar* a;
  VecGetArrayRead(u, &a);
  double e = 0;
  for (size_t i = 0; i < pm.owned_nodes().size(); ++i) {
    const int node = pm.owned_nodes()[i];
    const Vector3d d = Vector3d(a[4 * i], a[4 * i + 1], a[4 * i + 2]) - f(pm.mesh().nodes[size_t(node)]);
    e = std::max(e, d.norm());
  }
  VecRestoreArrayRead(u, &a);
  return e;
}

TEST(MeshMotion, ReproducesAnAffineDisplacementGivenOnTheWholeBoundary) {
  use_petsc();
  const TempDir dir("mesh-motion-affine");
  const data::TetMesh mesh = tube(dir, 0.08);
  const fem::PartitionedMesh pm(mesh, PETSC_COMM_WORLD);
  std::set<int> boundary;
  for (const auto& [name, tris] : mesh.faces)
    for (const auto& t : tris) boundary.insert(t.begin(), t.end());
  ASSERT_LT(boundary.size(), mesh.nodes.size());  // there are interior nodes to move
  solver::MeshBoundary b;
  b.prescribed.assign(boundary.begin(), boundary.end());
  solver::MeshMotion motion(pm, mesh.region_index("fluid"), b);
  Eigen::Matrix3d A;
  A << 0.02, -0.01, 0.03, 0.015, -0.02, 0.01, -0.005, 0.01, 0.04;
  const Vector3d c(0.001, -0.002, 0.003);
  auto affine = [&](const Vector3d& x) { return Vector3d(A * x + c); };
  fem::PetscVec u = motion.create_vector();
  fill(pm, u, affine, [&](int node) { return boundary.count(node) > 0; });
  EXPECT_GT(max_error(pm, u, affine), 1e-3);  // interior nodes start at 0
  const int its = motion.extend(u);
  const double err = max_error(pm, u, affine);
  std::printf("affine extension: %zu nodes, %d linear iterations, max error %.2e cm\n", mesh.nodes.size(), its, err);
  EXPECT_LT(err, 1e-10);
  // A second call from the converged field changes nothing.
  motion.extend(u);
  EXPECT_LT(max_error(pm, u, affine), 1e-10);
}

TEST(MeshMotion, CapsSlideInTheirPlanes) {
  use_petsc();
  // Radial expansion eps (x, y, 0) given on the lateral wall only; the caps
  // slide in z = 0 and z = L (u_z = 0 given there). The extension is the
  // affine field itself, so the free in-plane cap components must find it.
  const TempDir dir("mesh-motion-sliding");
  const data::TetMesh mesh = tube(dir, 0.08);
  const fem::PartitionedMesh pm(mesh, PETSC_COMM_WORLD);
  const std::set<int> wall = face_nodes(mesh, "interface");
  solver::MeshBoundary b;
  b.prescribed.assign(wall.begin(), wall.end());
  for (const std::string cap : {"inlet", "outlet"})
    for (int node : face_nodes(mesh, cap))
      if (!wall.count(node)) b.sliding.push_back({node, Vector3d::UnitZ()});
  solver::MeshMotion motion(pm, mesh.region_index("fluid"), b);
  const double eps = 0.05;
  auto radial = [&](const Vector3d& x) { return Vector3d(eps * x[0], eps * x[1], 0); };
  fem::PetscVec u = motion.create_vector();
  fill(pm, u, radial, [&](int node) { return wall.count(node) > 0; });
  motion.extend(u);
  const double err = max_error(pm, u, radial);
  std::printf("sliding caps: max error %.2e cm (displacement up to %.3f cm)\n", err, eps * kR);
  EXPECT_LT(err, 1e-10);
}

TEST(MeshMotion, FixedCapsGiveABoundedExtension) {
  use_petsc();
  // A bulge of the wall u = a sin(pi z/L) e_r with fixed caps: not affine,
  // so no closed form; the discrete maximum principle of a harmonic
  // extension bounds every component by its boundary values (checked up to
  // the P1 discrete maximum principle's tolerance on this acute-ish mesh),
  // and the given nodes keep their values.
  const TempDir dir("mesh-motion-bulge");
  const data::TetMesh mesh = tube(dir, 0.08);
  const fem::PartitionedMesh pm(mesh, PETSC_COMM_WORLD);
  const std::set<int> wall = face_nodes(mesh, "interface");
  solver::MeshBoundary b;
  for (const auto& [name, tris] : mesh.faces)
    for (const auto& t : tris) b.prescribed.insert(b.prescribed.end(), t.begin(), t.end());
  solver::MeshMotion motion(pm, mesh.region_index("fluid"), b);
  const double a = 0.02;
  auto bulge = [&](const Vector3d& x) {
    const double r = std::hypot(x[0], x[1]);
    return r > 0 ? Vector3d(a * std::sin(M_PI * x[2] / kL) * Vector3d(x[0] / r, x[1] / r, 0)) : Vector3d::Zero();
  };
  fem::PetscVec u = motion.create_vector();
  fill(pm, u, bulge, [&](int node) { return wall.count(node) > 0; });
  motion.extend(u);
  const PetscScalar* d;
  VecGetArrayRead(u, &d);
  double max_norm = 0, wall_error = 0;
  for (size_t i = 0; i < pm.owned_nodes().size(); ++i) {
    const int node = pm.owned_nodes()[i];
    const Vector3d ui(d[4 * i], d[4 * i + 1], d[4 * i + 2]);
    max_norm = std::max(max_norm, ui.norm());
    if (wall.count(node)) wall_error = std::max(wall_error, (ui - bulge(mesh.nodes[size_t(node)])).norm());
  }
  VecRestoreArrayRead(u, &d);
  EXPECT_LT(wall_error, 1e-14);
  EXPECT_GT(max_norm, 0.5 * a);
  EXPECT_LE(max_norm, a * 1.05);
}

}  // namespace
}  // namespace tunica::testing
