// Shared by the fluid-scene tests: lumen meshes written with the gmsh API
// (a straight tube, a bent tube), reading outlets.csv.
#pragma once
#include <gmsh.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "../pipeline/make_testing.hpp"
#include "../support/testing.hpp"

namespace tunica::testing::lumen {

namespace internal {
// Physical groups (volume `fluid`, surface names from name_of(tag)) and a
// deterministic mesh of size h; writes gmsh 4.1 and closes the session.
template <class NameOf>
void tag_and_mesh(const std::string& file, int volume, double h, NameOf name_of) {
  gmsh::vectorpair surfaces;
  gmsh::model::getEntities(surfaces, 2);
  std::map<std::string, std::vector<int>> faces;
  for (const auto& [dim, tag] : surfaces) faces[name_of(tag)].push_back(tag);
  gmsh::model::addPhysicalGroup(3, {volume}, 1);
  gmsh::model::setPhysicalName(3, 1, "fluid");
  int tag = 10;
  for (const auto& [name, tags] : faces) {
    gmsh::model::addPhysicalGroup(2, tags, tag);
    gmsh::model::setPhysicalName(2, tag++, name);
  }
  gmsh::option::setNumber("Mesh.MeshSizeMin", h);
  gmsh::option::setNumber("Mesh.MeshSizeMax", h);
  gmsh::option::setNumber("Mesh.Algorithm3D", 1);     // Delaunay: deterministic
  gmsh::option::setNumber("General.NumThreads", 1);
  gmsh::model::mesh::generate(3);
  gmsh::option::setNumber("Mesh.MshFileVersion", 4.1);
  gmsh::write(file);
  gmsh::finalize();
}
}  // namespace internal

/// The tube 0 <= z <= L of radius r (semi-axis ry along y: an elliptic
/// section if ry != r), size h: volume `fluid`; faces inlet (z = 0),
/// outlet (z = L), interface (the wall).
inline void write_tube(const std::string& file, double h, double r, double L, double ry = 0) {
  gmsh::initialize();
  gmsh::option::setNumber("General.Terminal", 0);
  gmsh::model::add("lumen");
  namespace occ = gmsh::model::occ;
  const int v = occ::addCylinder(0, 0, 0, 0, 0, L, r);
  if (ry > 0 && ry != r) occ::dilate({{3, v}}, 0, 0, 0, 1, ry / r, 1);
  occ::synchronize();
  internal::tag_and_mesh(file, v, h, [L](int tag) {
    double x0, y0, z0, x1, y1, z1;
    gmsh::model::getBoundingBox(2, tag, x0, y0, z0, x1, y1, z1);
    return z1 < 1e-6 ? "inlet" : z0 > L - 1e-6 ? "outlet" : "interface";
  });
}

/// A bent tube: the torus segment of tube radius r around the z axis at
/// bend radius Rb over `angle` (rad), size h. Faces: inlet (the cap in the
/// plane y = 0), outlet (the cap at `angle`), interface.
inline void write_bent_tube(const std::string& file, double h, double r, double Rb, double angle) {
  gmsh::initialize();
  gmsh::option::setNumber("General.Terminal", 0);
  gmsh::model::add("bent");
  namespace occ = gmsh::model::occ;
  const int v = occ::addTorus(0, 0, 0, Rb, r, -1, angle);
  occ::synchronize();
  // The caps are the planar faces, their centres at angle 0 (inlet) and `angle` (outlet).
  internal::tag_and_mesh(file, v, h, [](int tag) {
    std::string type;
    gmsh::model::getType(2, tag, type);
    if (type != "Plane") return "interface";
    double x, y, z;
    gmsh::model::occ::getCenterOfMass(2, tag, x, y, z);
    return std::abs(y) < 1e-9 ? "inlet" : "outlet";
  });
}

/// A tee: the tube 0 <= z <= L of radius r and, from its middle, a branch of
/// radius rb along +x up to x = Lb, size h. Faces: inlet (z = 0), outlet
/// (z = L), branch (x = Lb), interface.
inline void write_tee(const std::string& file, double h, double r, double L, double rb, double Lb) {
  gmsh::initialize();
  gmsh::option::setNumber("General.Terminal", 0);
  gmsh::model::add("tee");
  namespace occ = gmsh::model::occ;
  const int main = occ::addCylinder(0, 0, 0, 0, 0, L, r), side = occ::addCylinder(0, 0, L / 2, Lb, 0, 0, rb);
  gmsh::vectorpair fused;
  std::vector<gmsh::vectorpair> map;
  occ::fuse({{3, main}}, {{3, side}}, fused, map);
  occ::synchronize();
  internal::tag_and_mesh(file, fused.at(0).second, h, [L, Lb](int tag) {
    double x0, y0, z0, x1, y1, z1;
    gmsh::model::getBoundingBox(2, tag, x0, y0, z0, x1, y1, z1);
    return z1 < 1e-6 ? "inlet" : z0 > L - 1e-6 ? "outlet" : x0 > Lb - 1e-6 ? "branch" : "interface";
  });
}

/// The straight-tube case of cases/ (r = 0.3 cm, L = 3 cm) meshed by the
/// pipeline at `level` (boundary layer included): runs/straight-tube/<level>/mesh.msh
/// under `runs`; its faces are inlet, outlet_tube, interface.
inline std::string straight_tube_case_mesh(const std::string& runs, const std::string& level) {
  const std::string cmd = make(runs, "CASE=straight-tube LEVEL=" + level + " mesh");
  const RunResult r = run(cmd);
  EXPECT_EQ(r.code, 0) << r.output;
  return runs + "/straight-tube/" + level + "/mesh.msh";
}

}  // namespace tunica::testing::lumen
