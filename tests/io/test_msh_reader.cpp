// read_msh (common/io/msh_reader.hpp): a round trip through write_msh of a
// hand-built two-tet FsiMesh, the region filter of the solid mode (compact
// nodes + map to the full numbering), refusals of bad input, and the same
// on a straight tube meshed by build_fsi_mesh.
#include "io/msh_reader.hpp"

#include <algorithm>
#include <chrono>
#include <set>

#include "core/error.hpp"
#include "geometry/idealized.hpp"
#include "geometry/tissue_wall.hpp"
#include "geometry/vessel_surface.hpp"
#include "io/vtk_io.hpp"
#include "io_test_util.hpp"
#include "mesh/fsi_mesher.hpp"

namespace tunica::io::test {
using namespace tunica::data;  // the types these files read and write
namespace {

using Eigen::Vector3d;
using Tri = std::array<int, 3>;

// Fluid tet 0123 and wall tet 1234 sharing the interface 123.
mesh::FsiMesh two_tets() {
  mesh::FsiMesh m;
  m.nodes = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 1, 1}};
  m.tets = {{0, 1, 2, 3}, {1, 2, 3, 4}};
  m.region = {1, 2};
  m.face_names = {"inlet", "interface", "exterior", "wall_inlet"};
  m.faces = {{0, 2, 1}, {1, 2, 3}, {1, 2, 4}, {2, 3, 4}, {1, 4, 3}};
  m.face_tag = {1, 2, 3, 3, 4};
  return m;
}

std::set<Tri> as_set(const std::vector<Tri>& v) { return {v.begin(), v.end()}; }

// The faces of `name` in `m`, renumbered through `node_of` (full -> local id).
std::set<Tri> faces_of(const mesh::FsiMesh& m, const std::string& name, const std::vector<int>& node_of) {
  const int tag = int(std::find(m.face_names.begin(), m.face_names.end(), name) - m.face_names.begin()) + 1;
  std::set<Tri> s;
  for (size_t f = 0; f < m.faces.size(); ++f)
    if (m.face_tag[f] == tag)
      s.insert({node_of[size_t(m.faces[f][0])], node_of[size_t(m.faces[f][1])], node_of[size_t(m.faces[f][2])]});
  return s;
}

std::vector<int> identity(size_t n) {
  std::vector<int> v(n);
  for (size_t i = 0; i < n; ++i) v[i] = int(i);
  return v;
}

// Checks `r`, read with every region kept, against the mesh written.
void expect_same_mesh(const mesh::FsiMesh& m, const TetMesh& r) {
  ASSERT_EQ(r.nodes.size(), m.nodes.size());
  EXPECT_FALSE(r.compacted());
  for (size_t i = 0; i < m.nodes.size(); ++i) {
    // gmsh prints 16 significant digits: exact up to the last bit.
    ASSERT_LE((r.nodes[i] - m.nodes[i]).norm(), 2e-15 * std::max(1.0, m.nodes[i].norm())) << "node " << i;
    EXPECT_EQ(r.node_tags[i], i + 1);
    EXPECT_EQ(r.original_node[i], int(i));
  }
  ASSERT_EQ(r.tets.size(), m.tets.size());
  EXPECT_EQ(r.region_names, (std::vector<std::string>{"fluid", "wall"}));
  EXPECT_EQ(r.region_tags, (std::vector<int>{1, 2}));
  // write_msh groups the tets by region; each keeps its node order.
  std::multiset<std::pair<int, std::array<int, 4>>> written, read;
  for (size_t e = 0; e < m.tets.size(); ++e) written.insert({m.region[e], m.tets[e]});
  for (size_t e = 0; e < r.tets.size(); ++e) read.insert({r.region_tags[size_t(r.tet_region[e])], r.tets[e]});
  EXPECT_EQ(written, read);
  ASSERT_EQ(r.faces.size(), m.face_names.size());
  for (const auto& name : m.face_names) {
    ASSERT_TRUE(r.faces.count(name)) << name;
    EXPECT_EQ(as_set(r.faces.at(name)), faces_of(m, name, identity(m.nodes.size()))) << name;
  }
}

class io_msh_reader : public ScratchTest {};

template <class F>
std::string input_error(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no InputError)";
}

}  // namespace

TEST_F(io_msh_reader, RoundTripOfTwoTets) {
  const auto m = two_tets();
  mesh::write_msh(at("mesh.msh"), m);
  const auto r = read_msh(at("mesh.msh"));
  EXPECT_EQ(r.file, at("mesh.msh"));
  expect_same_mesh(m, r);
  EXPECT_EQ(r.region_index("wall"), 1);
  EXPECT_EQ(r.region_index("lumen"), -1);
}

TEST_F(io_msh_reader, WallOnlyIsCompactedWithAMapToTheFullNumbering) {
  const auto m = two_tets();
  mesh::write_msh(at("mesh.msh"), m);
  const auto r = read_msh(at("mesh.msh"), {{"wall"}, {}});
  EXPECT_TRUE(r.compacted());
  EXPECT_EQ(r.n_original_nodes, 5u);
  EXPECT_EQ(r.original_node, (std::vector<int>{1, 2, 3, 4}));
  for (size_t i = 0; i < r.nodes.size(); ++i) EXPECT_EQ(r.nodes[i], m.nodes[size_t(r.original_node[i])]);  // small integers: exact
  ASSERT_EQ(r.tets.size(), 1u);
  EXPECT_EQ(r.tets[0], (std::array<int, 4>{0, 1, 2, 3}));
  EXPECT_EQ(r.region_names, std::vector<std::string>{"wall"});
  // The fluid-only inlet drops out; the others lie on the wall tet.
  std::vector<int> local(5, -1);
  for (size_t i = 0; i < r.original_node.size(); ++i) local[size_t(r.original_node[i])] = int(i);
  EXPECT_EQ(r.faces.count("inlet"), 0u);
  for (const std::string name : {"interface", "exterior", "wall_inlet"}) {
    ASSERT_TRUE(r.faces.count(name)) << name;
    EXPECT_EQ(as_set(r.faces.at(name)), faces_of(m, name, local)) << name;
  }
}

TEST_F(io_msh_reader, FluidOnlyWithChosenFaces) {
  mesh::write_msh(at("mesh.msh"), two_tets());
  const auto r = read_msh(at("mesh.msh"), {{"fluid"}, {"inlet", "interface"}});
  EXPECT_EQ(r.nodes.size(), 4u);
  EXPECT_EQ(r.tets.size(), 1u);
  EXPECT_EQ(r.faces.size(), 2u);
  EXPECT_EQ(r.faces.at("inlet").size(), 1u);
}

TEST_F(io_msh_reader, RefusesBadInputNamingTheFile) {
  mesh::write_msh(at("mesh.msh"), two_tets());
  auto has = [](const std::string& message, const std::string& part) {
    return message.find(part) != std::string::npos;
  };
  std::string e = input_error([&] { read_msh(at("missing.msh")); });
  EXPECT_TRUE(has(e, "missing.msh") && has(e, "not found")) << e;
  spit(at("notes.msh"), "these are not the nodes you are looking for\n");
  e = input_error([&] { read_msh(at("notes.msh")); });
  EXPECT_TRUE(has(e, "notes.msh") && has(e, "not a gmsh mesh")) << e;
  spit(at("cut.msh"), "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n$Nodes\n1 3 1");
  e = input_error([&] { read_msh(at("cut.msh")); });
  EXPECT_TRUE(has(e, "cut.msh")) << e;
  e = input_error([&] { read_msh(at("mesh.msh"), {{"lumen"}, {}}); });
  EXPECT_TRUE(has(e, "mesh.msh") && has(e, "'lumen'") && has(e, "fluid, wall")) << e;
  e = input_error([&] { read_msh(at("mesh.msh"), {{}, {"outlet_tube"}}); });
  EXPECT_TRUE(has(e, "'outlet_tube'") && has(e, "inlet, interface, exterior, wall_inlet")) << e;
  e = input_error([&] { read_msh(at("mesh.msh"), {{"wall"}, {"inlet"}}); });
  EXPECT_TRUE(has(e, "'inlet'") && has(e, "not faces of a tetrahedron of wall")) << e;
}

TEST_F(io_msh_reader, RefusesMeshesWithoutLinearTetrahedra) {
  auto has = [](const std::string& message, const std::string& part) {
    return message.find(part) != std::string::npos;
  };
  // A surface mesh: one triangle, no volume.
  spit(at("surface.msh"),
       "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n$PhysicalNames\n1\n2 1 \"inlet\"\n$EndPhysicalNames\n"
       "$Entities\n0 0 1 0\n1 0 0 0 1 1 0 1 1 0\n$EndEntities\n"
       "$Nodes\n1 3 1 3\n2 1 0 3\n1\n2\n3\n0 0 0\n1 0 0\n0 1 0\n$EndNodes\n"
       "$Elements\n1 1 1 1\n2 1 2 1\n1 1 2 3\n$EndElements\n");
  std::string e = input_error([&] { read_msh(at("surface.msh")); });
  EXPECT_TRUE(has(e, "surface.msh") && has(e, "no tetrahedra")) << e;
  // A prism in the physical volume `fluid`.
  spit(at("prism.msh"),
       "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n$PhysicalNames\n1\n3 1 \"fluid\"\n$EndPhysicalNames\n"
       "$Entities\n0 0 0 1\n1 0 0 0 1 1 1 1 1 0\n$EndEntities\n"
       "$Nodes\n1 6 1 6\n3 1 0 6\n1\n2\n3\n4\n5\n6\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n1 0 1\n0 1 1\n$EndNodes\n"
       "$Elements\n1 1 1 1\n3 1 6 1\n1 1 2 3 4 5 6\n$EndElements\n");
  e = input_error([&] { read_msh(at("prism.msh")); });
  EXPECT_TRUE(has(e, "prism.msh") && has(e, "'fluid'") && has(e, "linear tetrahedra")) << e;
}

// The mesher on the idealized straight tube, in-process (surface, wall, mesh).
TEST_F(io_msh_reader, StraightTubeFromBuildFsiMesh) {
  const auto start = std::chrono::steady_clock::now();
  const auto lumen_branches = geometry::make_idealized("straight-tube", {});
  const geometry::SurfaceSettings settings;
  const auto lumen = geometry::build_vessel_surface(lumen_branches, settings, at("lumen.brep"));
  geometry::write_vessel_surface(lumen, at("lumen.vtp"), at("lumen.faces.json"));
  const geometry::ThicknessRatio delta;  // 0.1
  const auto exterior = geometry::build_vessel_surface(geometry::exterior_branches(lumen_branches, delta), settings,
                                                       at("exterior.brep"));
  geometry::write_vessel_surface(exterior, at("exterior.vtp"), at("exterior.faces.json"));
  mesh::MeshOptions options;
  options.size = 0.1;
  const auto m = mesh::build_fsi_mesh(read_vtp(at("lumen.vtp")), mesh::read_faces(at("lumen.faces.json")),
                                      at("lumen.vtp"), read_vtp(at("exterior.vtp")),
                                      mesh::read_faces(at("exterior.faces.json")), at("exterior.vtp"), options);
  mesh::write_msh(at("mesh.msh"), m);
  const auto r = read_msh(at("mesh.msh"));
  expect_same_mesh(m, r);
  // Solid mode: the wall alone, its nodes matched to the full mesh.
  const auto w = read_msh(at("mesh.msh"), {{"wall"}, {}});
  EXPECT_EQ(w.tets.size(), size_t(std::count(m.region.begin(), m.region.end(), 2)));
  for (size_t i = 0; i < w.nodes.size(); ++i) ASSERT_EQ(w.nodes[i], r.nodes[size_t(w.original_node[i])]);
  for (const std::string name : {"interface", "exterior", "wall_inlet"}) {
    ASSERT_TRUE(w.faces.count(name)) << name;
    EXPECT_EQ(w.faces.at(name).size(), r.faces.at(name).size()) << name;
  }
  EXPECT_EQ(w.faces.count("inlet"), 0u);
  std::cout << r.nodes.size() << " nodes, " << r.tets.size() << " tets (" << w.tets.size() << " wall), "
            << r.faces.size() << " surfaces, in "
            << std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() << " s\n";
}

}  // namespace tunica::io::test
