// Shared by the fluid-scene tests: the straight tube r = 0.3 cm, L = 3 cm
// meshed with the gmsh API (faces inlet, outlet, interface), mu = 0.04 P,
// rho = 1.06, Q = 0.3 cm^3/s (Re ~ 17); the steady case.yaml; outlets.csv rows.
#pragma once
#include <gmsh.h>
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "../support/testing.hpp"

namespace tunica::testing {

constexpr double kR = 0.3, kL = 3.0, kMu = 0.04, kRho = 1.06, kQ = 0.3;

// Physical groups of a straight tube along z in the current gmsh model
// (volume `fluid`; faces inlet z = 0, outlet z = L, interface the rest),
// then mesh and write.
inline void name_tube_and_write(const std::string& file, int volume, double L) {
  gmsh::vectorpair surfaces;
  gmsh::model::getEntities(surfaces, 2);
  std::map<std::string, std::vector<int>> faces;
  for (const auto& [dim, tag] : surfaces) {
    double x0, y0, z0, x1, y1, z1;
    gmsh::model::getBoundingBox(dim, tag, x0, y0, z0, x1, y1, z1);
    faces[z1 < 1e-6 ? "inlet" : z0 > L - 1e-6 ? "outlet" : "interface"].push_back(tag);
  }
  gmsh::model::addPhysicalGroup(3, {volume}, 1);
  gmsh::model::setPhysicalName(3, 1, "fluid");
  int tag = 10;
  for (const auto& [name, tags] : faces) {
    gmsh::model::addPhysicalGroup(2, tags, tag);
    gmsh::model::setPhysicalName(2, tag++, name);
  }
  gmsh::option::setNumber("General.NumThreads", 1);
  gmsh::model::mesh::generate(3);
  gmsh::option::setNumber("Mesh.MshFileVersion", 4.1);
  gmsh::write(file);
  gmsh::finalize();
}

// Volume `fluid`; faces inlet (z = 0), outlet (z = L), interface (r = R,
// semi-axis ry along y), tetrahedra of size h (Delaunay: deterministic).
inline void write_tube(const std::string& file, double h, double ry = kR, double L = kL) {
  gmsh::initialize();
  gmsh::option::setNumber("General.Terminal", 0);
  gmsh::model::add("lumen");
  namespace occ = gmsh::model::occ;
  const int v = occ::addCylinder(0, 0, 0, 0, 0, L, kR);
  if (ry != kR) occ::dilate({{3, v}}, 0, 0, 0, 1, ry / kR, 1);
  occ::synchronize();
  gmsh::option::setNumber("Mesh.MeshSizeMin", h);
  gmsh::option::setNumber("Mesh.MeshSizeMax", h);
  gmsh::option::setNumber("Mesh.Algorithm3D", 1);
  name_tube_and_write(file, v, L);
}

// The tube with layers along the wall, as tunica-mesh makes them: the disk
// z = 0 meshed with gmsh's 2D BoundaryLayer field (first layer
// `first_layer` thick, growth 1.4, to 0.05 cm; size h inside), extruded
// along z in layers dz thick (prisms split into tetrahedra).
inline void write_layered_tube(const std::string& file, double h, double first_layer, double L, double dz) {
  gmsh::initialize();
  gmsh::option::setNumber("General.Terminal", 0);
  gmsh::model::add("layered-lumen");
  namespace geo = gmsh::model::geo;
  const int centre = geo::addPoint(0, 0, 0, h);
  std::vector<int> rim, arcs;
  for (int k = 0; k < 4; ++k) rim.push_back(geo::addPoint(kR * std::cos(k * M_PI / 2), kR * std::sin(k * M_PI / 2), 0, h));
  for (int k = 0; k < 4; ++k) arcs.push_back(geo::addCircleArc(rim[size_t(k)], centre, rim[size_t(k + 1) % 4]));
  const int disk = geo::addPlaneSurface({geo::addCurveLoop(arcs)});
  gmsh::vectorpair out;
  geo::extrude({{2, disk}}, 0, 0, L, out, {int(std::lround(L / dz))}, {}, false);
  geo::synchronize();
  const int f = gmsh::model::mesh::field::add("BoundaryLayer");
  gmsh::model::mesh::field::setNumbers(f, "CurvesList", std::vector<double>(arcs.begin(), arcs.end()));
  gmsh::model::mesh::field::setNumber(f, "Size", first_layer);
  gmsh::model::mesh::field::setNumber(f, "Ratio", 1.4);
  gmsh::model::mesh::field::setNumber(f, "Thickness", 0.05);
  gmsh::model::mesh::field::setNumber(f, "Quads", 0);
  gmsh::model::mesh::field::setAsBoundaryLayer(f);
  int volume = -1;
  for (const auto& [dim, tag] : out)
    if (dim == 3) volume = tag;
  name_tube_and_write(file, volume, L);
}

inline std::string fluid_case(const std::string& extra = "") {
  std::ostringstream s;
  s << "material:\n  fluid: {density: " << kRho << ", viscosity: " << kMu << "}\n"
    << "fluid:\n  inlet: {face: inlet, flow: " << kQ << "}\n  walls: [interface]\n"
    << "  outlets:\n    outlet: {type: pressure, value: 0}\n"
    << "time: {dt: 1, steps: 1, quasi_static: true}\n"
    << "solver:\n  newton: {rtol: 1e-10, atol: 1e-12}\n"
    << extra;
  return s.str();
}

/// `text` with its first `from` replaced by `to` (from must occur).
inline std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

/// tunica-solve --scene fluid on `ranks` ranks (1: without mpirun).
inline RunResult solve_fluid(const std::string& case_file, const std::string& mesh, const std::string& out,
                             const std::string& extra = "", int ranks = 1) {
  return run((ranks > 1 ? mpirun(ranks) : std::string()) + bin("tunica-solve") + " --scene fluid --case " + case_file +
             " --mesh " + mesh + " --out " + out + " " + extra);
}

}  // namespace tunica::testing
