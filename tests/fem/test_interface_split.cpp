// The interface split (fem/interface_split): on a fluid tube inside a wall
// tube, every interface node gets one twin at the same place, the two
// regions then share no node, the interface triangles stay faces of fluid
// tetrahedra and become faces of wall tetrahedra through the twins, the
// wall's own faces (exterior, annular caps) move to the twins, and a
// one-region mesh is unchanged.
#include <gmsh.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "../support/testing.hpp"
#include "fem/interface_split.hpp"
#include "io/msh_reader.hpp"

namespace tunica::testing {
namespace {

using Tri = std::array<int, 3>;

// Fluid r < 0.3 and wall 0.3 < r < 0.36, 0 <= z <= 0.5, conforming at r = 0.3.
std::string write_fsi_tube(const TempDir& dir) {
  const std::string file = dir / "fsi.msh";
  gmsh::initialize();
  gmsh::option::setNumber("General.Terminal", 0);
  gmsh::model::add("fsi");
  namespace occ = gmsh::model::occ;
  const int inner = occ::addCylinder(0, 0, 0, 0, 0, 0.5, 0.3);
  const int outer = occ::addCylinder(0, 0, 0, 0, 0, 0.5, 0.36);
  gmsh::vectorpair out;
  std::vector<gmsh::vectorpair> map;
  occ::fragment({{3, outer}}, {{3, inner}}, out, map);
  occ::synchronize();
  gmsh::vectorpair volumes;
  gmsh::model::getEntities(volumes, 3);
  int fluid = -1, wall = -1;
  for (const auto& [d, t] : volumes) {
    double x0, y0, z0, x1, y1, z1;
    gmsh::model::getBoundingBox(d, t, x0, y0, z0, x1, y1, z1);
    (x1 < 0.33 ? fluid : wall) = t;
  }
  gmsh::model::addPhysicalGroup(3, {fluid}, 1);
  gmsh::model::setPhysicalName(3, 1, "fluid");
  gmsh::model::addPhysicalGroup(3, {wall}, 2);
  gmsh::model::setPhysicalName(3, 2, "wall");
  std::map<std::string, std::vector<int>> faces;
  gmsh::vectorpair surfaces;
  gmsh::model::getEntities(surfaces, 2);
  for (const auto& [d, t] : surfaces) {
    double x0, y0, z0, x1, y1, z1;
    gmsh::model::getBoundingBox(d, t, x0, y0, z0, x1, y1, z1);
    const bool cap = z1 - z0 < 1e-6, low = z1 < 1e-6;
    std::string name;
    if (cap && x1 < 0.33) name = low ? "inlet" : "outlet";
    else if (cap) name = low ? "wall_inlet" : "wall_outlet";
    else name = x1 < 0.33 ? "interface" : "exterior";
    faces[name].push_back(t);
  }
  int tag = 10;
  for (const auto& [name, tags] : faces) {
    gmsh::model::addPhysicalGroup(2, tags, tag);
    gmsh::model::setPhysicalName(2, tag++, name);
  }
  gmsh::option::setNumber("Mesh.MeshSizeMax", 0.06);
  gmsh::option::setNumber("Mesh.Algorithm3D", 1);
  gmsh::option::setNumber("General.NumThreads", 1);
  gmsh::model::mesh::generate(3);
  gmsh::option::setNumber("Mesh.MshFileVersion", 4.1);
  gmsh::write(file);
  gmsh::finalize();
  return file;
}

Tri sorted(Tri t) {
  std::sort(t.begin(), t.end());
  return t;
}
std::set<Tri> region_faces(const data::TetMesh& m, int region) {
  std::set<Tri> s;
  for (size_t t = 0; t < m.tets.size(); ++t) {
    if (m.tet_region[t] != region) continue;
    const auto& n = m.tets[t];
    for (const Tri f : {Tri{n[1], n[2], n[3]}, Tri{n[0], n[2], n[3]}, Tri{n[0], n[1], n[3]}, Tri{n[0], n[1], n[2]}})
      s.insert(sorted(f));
  }
  return s;
}
std::set<int> nodes_of(const data::TetMesh& m, int region) {
  std::set<int> s;
  for (size_t t = 0; t < m.tets.size(); ++t)
    if (m.tet_region[t] == region) s.insert(m.tets[t].begin(), m.tets[t].end());
  return s;
}

TEST(InterfaceSplit, TwinsEveryInterfaceNodeAndKeepsTheFacesOnTheirSide) {
  const TempDir dir("interface-split");
  const data::TetMesh mesh = io::read_msh(write_fsi_tube(dir));
  const int fluid = mesh.region_index("fluid"), wall = mesh.region_index("wall");
  std::set<int> interface_nodes;
  for (const auto& t : mesh.faces.at("interface")) interface_nodes.insert(t.begin(), t.end());

  const fem::InterfaceSplit split = fem::split_interface_pressure(mesh);
  const data::TetMesh& m = split.mesh;
  EXPECT_EQ(split.n_twins, int(interface_nodes.size()));
  EXPECT_EQ(m.nodes.size(), mesh.nodes.size() + interface_nodes.size());
  ASSERT_EQ(split.velocity_node.size(), m.nodes.size());
  for (int v = 0; v < int(m.nodes.size()); ++v) {
    const int o = split.velocity_node[size_t(v)];
    if (v < int(mesh.nodes.size())) {
      EXPECT_EQ(o, v);
    } else {
      EXPECT_TRUE(interface_nodes.count(o)) << "twin " << v << " of a non-interface node " << o;
      EXPECT_EQ((m.nodes[size_t(v)] - m.nodes[size_t(o)]).norm(), 0.0);
    }
  }
  // The regions share no node now; the wall uses every twin.
  const std::set<int> fn = nodes_of(m, fluid), wn = nodes_of(m, wall);
  for (int v : wn) EXPECT_FALSE(fn.count(v)) << "node " << v << " on both sides";
  for (int v = int(mesh.nodes.size()); v < int(m.nodes.size()); ++v) EXPECT_TRUE(wn.count(v));
  // Interface triangles: fluid faces as they are, wall faces through the twins.
  const std::set<Tri> ff = region_faces(m, fluid), wf = region_faces(m, wall);
  std::map<int, int> twin_of;
  for (int v = int(mesh.nodes.size()); v < int(m.nodes.size()); ++v) twin_of[split.velocity_node[size_t(v)]] = v;
  for (const Tri& t : m.faces.at("interface")) {
    EXPECT_TRUE(ff.count(sorted(t)));
    EXPECT_TRUE(wf.count(sorted({twin_of.at(t[0]), twin_of.at(t[1]), twin_of.at(t[2])})));
  }
  // The wall's own faces (rims included) are faces of wall tetrahedra; the
  // fluid caps stay on the fluid.
  for (const std::string name : {"exterior", "wall_inlet", "wall_outlet"})
    for (const Tri& t : m.faces.at(name)) EXPECT_TRUE(wf.count(sorted(t))) << name;
  for (const std::string name : {"inlet", "outlet"})
    for (const Tri& t : m.faces.at(name)) EXPECT_TRUE(ff.count(sorted(t))) << name;
  // The elements themselves did not change shape.
  for (size_t t = 0; t < m.tets.size(); ++t)
    for (int a = 0; a < 4; ++a)
      EXPECT_EQ((m.nodes[size_t(m.tets[t][a])] - mesh.nodes[size_t(mesh.tets[t][a])]).norm(), 0.0);
}

TEST(InterfaceSplit, OneRegionIsUnchanged) {
  const TempDir dir("interface-split-one");
  const data::TetMesh mesh = io::read_msh(write_fsi_tube(dir), {{"fluid"}, {}});
  const fem::InterfaceSplit split = fem::split_interface_pressure(mesh);
  EXPECT_EQ(split.n_twins, 0);
  EXPECT_EQ(split.mesh.nodes.size(), mesh.nodes.size());
  EXPECT_EQ(split.mesh.tets, mesh.tets);
}

}  // namespace
}  // namespace tunica::testing
