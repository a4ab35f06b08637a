// tunica-export --to svmultiphysics (issue 29 Deliver 1): the straight tube
// with a GOH wall through the pipeline to its fibres, exported; solver.xml
// parsed back (tinyxml2) and every value checked against the case as
// written here: time stepping, blood, the wall as HGO with E and nu from K
// and mu, the meshes' faces and files, the fibre files (FIB_DIR per element:
// the mean of fibers.h5's points, on the same elements as the solid mesh),
// the inflow's .flow file against the ramp computed here, the outlets
// (resistance; RCR on a rigid-wall copy), the rings; what cannot be carried
// over listed in README.md.
#include <gtest/gtest.h>
#include <tinyxml2.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "../pipeline/make_testing.hpp"
#include "../support/testing.hpp"
#include "io/fiber_file.hpp"
#include "io/msh_reader.hpp"
#include "io/vtk_io.hpp"

namespace tunica::testing {
namespace {

namespace fs = std::filesystem;
using tinyxml2::XMLElement;

constexpr double kMu = 21.4e4, kK = 207.1e4, kK1 = 1018.8e4, kK2 = 20, kKappa = 0.1;

std::string tube_case() {
  return straight_tube_case_with_wall("goh") +
         "material:\n"
         "  wall: {model: goh, mu: 21.4 kPa, k1: 1018.8 kPa, k2: 20, kappa: 0.1, theta: 47 deg, bulk_modulus: 207.1 kPa,"
         " density: 1.2}\n"
         "  fluid: {density: 1.06, viscosity: 0.04}\n"
         "fluid:\n"
         "  inlet: {face: inlet, flow: 3 mL/s, ramp: 0.01 s}\n"
         "  outlets:\n    outlet_tube: {type: resistance, R: 4000, P_d: 1000}\n"
         "boundary_conditions:\n  wall_inlet: {type: fixed}\n  wall_outlet_tube: {type: fixed_axial}\n"
         "time: {dt: 1e-3 s, steps: 20, output_every: 5, rho_inf: 0.2}\n";
}

std::string text(const XMLElement* e) {
  std::string s = e && e->GetText() ? e->GetText() : "";
  s.erase(0, s.find_first_not_of(' '));
  s.erase(s.find_last_not_of(' ') + 1);
  return s;
}
double value(const XMLElement* parent, const char* name) {
  const XMLElement* e = parent->FirstChildElement(name);
  EXPECT_NE(e, nullptr) << name;
  return e ? std::stod(text(e)) : NAN;
}
const XMLElement* named(const XMLElement* parent, const char* tag, const char* attribute, const std::string& v) {
  for (const XMLElement* e = parent->FirstChildElement(tag); e; e = e->NextSiblingElement(tag))
    if (e->Attribute(attribute) && e->Attribute(attribute) == v) return e;
  ADD_FAILURE() << "no <" << tag << " " << attribute << "=\"" << v << "\">";
  return nullptr;
}

class SvMultiPhysicsExport : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new TempDir("svmp-export");
    write_file(*dir_ / "tube/case.yaml", tube_case());
    const RunResult m = run(make(*dir_ / "runs", "CASE=" + (*dir_ / "tube") + " LEVEL=coarse fibers"));
    ASSERT_EQ(m.code, 0) << m.output;
  }
  static void TearDownTestSuite() { delete dir_; }
  static std::string run_dir() { return *dir_ / "runs/tube/coarse"; }
  static TempDir* dir_;
};
TempDir* SvMultiPhysicsExport::dir_ = nullptr;

TEST_F(SvMultiPhysicsExport, EveryValueOfTheFsiCaseIsInSolverXml) {
  const std::string out = *dir_ / "svmp";
  const RunResult r = run(bin("tunica-export") + " --to svmultiphysics --case " + (*dir_ / "tube/case.yaml") +
                          " --mesh " + run_dir() + "/mesh.msh --fibers " + run_dir() + "/fibers.h5 --out " + out);
  ASSERT_EQ(r.code, 0) << r.output;
  tinyxml2::XMLDocument doc;
  ASSERT_EQ(doc.LoadFile((out + "/solver.xml").c_str()), tinyxml2::XML_SUCCESS);
  const XMLElement* root = doc.FirstChildElement("svMultiPhysicsFile");
  ASSERT_NE(root, nullptr);
  const XMLElement* general = root->FirstChildElement("GeneralSimulationParameters");
  EXPECT_EQ(value(general, "Number_of_time_steps"), 20);
  EXPECT_DOUBLE_EQ(value(general, "Time_step_size"), 1e-3);
  EXPECT_DOUBLE_EQ(value(general, "Spectral_radius_of_infinite_time_step"), 0.2);
  EXPECT_EQ(value(general, "Increment_in_saving_VTK_files"), 5);

  // Meshes: every face file exists; the lumen's wall is projected onto the wall's inner face.
  const std::map<std::string, std::vector<std::string>> faces = {
      {"lumen", {"inlet", "outlet_tube", "wall"}}, {"wall", {"wall_inner", "wall_outer", "wall_inlet", "wall_outlet_tube"}}};
  for (const auto& [mesh, names] : faces) {
    const XMLElement* m = named(root, "Add_mesh", "name", mesh);
    ASSERT_NE(m, nullptr);
    EXPECT_TRUE(fs::exists(out + "/" + text(m->FirstChildElement("Mesh_file_path"))));
    for (const auto& f : names) {
      const XMLElement* face = named(m, "Add_face", "name", f);
      ASSERT_NE(face, nullptr);
      EXPECT_TRUE(fs::exists(out + "/" + text(face->FirstChildElement("Face_file_path")))) << f;
    }
    int n = 0;
    for (const XMLElement* e = m->FirstChildElement("Add_face"); e; e = e->NextSiblingElement("Add_face")) ++n;
    EXPECT_EQ(n, int(names.size())) << mesh;
  }
  EXPECT_EQ(text(named(root, "Add_projection", "name", "wall_inner")->FirstChildElement("Project_from_face")), "wall");

  // The FSI equation: blood, the HGO wall.
  const XMLElement* fsi = named(root, "Add_equation", "type", "FSI");
  ASSERT_NE(fsi, nullptr);
  const XMLElement* fluid = named(fsi, "Domain", "id", "0");
  EXPECT_DOUBLE_EQ(value(fluid, "Density"), 1.06);
  EXPECT_DOUBLE_EQ(value(fluid->FirstChildElement("Viscosity"), "Value"), 0.04);
  const XMLElement* wall = named(fsi, "Domain", "id", "1");
  EXPECT_EQ(text(wall->FirstChildElement("Equation")), "struct");
  const XMLElement* hgo = wall->FirstChildElement("Constitutive_model");
  EXPECT_STREQ(hgo->Attribute("type"), "HGO");
  EXPECT_NEAR(value(hgo, "a4"), kK1, 1e-9 * kK1);
  EXPECT_NEAR(value(hgo, "a6"), kK1, 1e-9 * kK1);
  EXPECT_DOUBLE_EQ(value(hgo, "b4"), kK2);
  EXPECT_DOUBLE_EQ(value(hgo, "b6"), kK2);
  EXPECT_DOUBLE_EQ(value(hgo, "kappa"), kKappa);
  const double E = 9 * kK * kMu / (3 * kK + kMu), nu = (3 * kK - 2 * kMu) / (2 * (3 * kK + kMu));
  EXPECT_NEAR(value(wall, "Elasticity_modulus"), E, 1e-9 * E);
  EXPECT_NEAR(value(wall, "Poisson_ratio"), nu, 1e-9);
  EXPECT_DOUBLE_EQ(value(wall, "Density"), 1.2);

  // Boundary conditions: the inflow's file, the resistance, the rings.
  const XMLElement* inlet = named(fsi, "Add_BC", "name", "inlet");
  EXPECT_EQ(text(inlet->FirstChildElement("Type")), "Dir");
  EXPECT_EQ(text(inlet->FirstChildElement("Profile")), "Parabolic");
  EXPECT_EQ(text(inlet->FirstChildElement("Impose_flux")), "true");
  std::ifstream flow(out + "/" + text(inlet->FirstChildElement("Temporal_values_file_path")));
  int rows = 0, modes = 0;
  flow >> rows >> modes;
  EXPECT_EQ(rows, 23);  // the 20 steps and 2 past them: svMultiPhysics wraps time by the table's span
  EXPECT_GT(modes, 0);
  for (int i = 0; i < rows; ++i) {
    double t, q;
    flow >> t >> q;
    const double Q = 3 * (t < 0.01 ? 0.5 * (1 - std::cos(M_PI * t / 0.01)) : 1.0);  // the cosine ramp
    EXPECT_NEAR(t, 1e-3 * i, 1e-12);
    EXPECT_NEAR(q, -Q, 1e-9) << "t = " << t << ": SimVascular's inflow is negative";
  }
  const XMLElement* outlet = named(fsi, "Add_BC", "name", "outlet_tube");
  EXPECT_EQ(text(outlet->FirstChildElement("Time_dependence")), "Resistance");
  EXPECT_DOUBLE_EQ(value(outlet, "Value"), 4000);
  EXPECT_EQ(text(named(fsi, "Add_BC", "name", "wall_inlet")->FirstChildElement("Type")), "Dir");
  // fixed_axial on the straight tube's outlet (axis z): svMultiPhysics' integer mask of the z direction.
  EXPECT_EQ(text(named(fsi, "Add_BC", "name", "wall_outlet_tube")->FirstChildElement("Effective_direction")),
            "(0, 0, 1)");
  const XMLElement* mesh_eq = named(root, "Add_equation", "type", "mesh");
  for (const char* cap : {"inlet", "outlet_tube"}) EXPECT_NE(named(mesh_eq, "Add_BC", "name", cap), nullptr);

  // Fibres: per wall element, on the solid mesh's elements.
  const data::UnstructuredGrid solid = io::read_vtu(out + "/mesh/solid/mesh-complete.mesh.vtu");
  const auto fibers = io::read_fiber_file(run_dir() + "/fibers.h5", io::read_msh(run_dir() + "/mesh.msh", {{"wall"}, {}}));
  int files = 0;
  for (const XMLElement* f = named(root, "Add_mesh", "name", "wall")->FirstChildElement("Fiber_direction_file_path"); f;
       f = f->NextSiblingElement("Fiber_direction_file_path"), ++files) {
    const data::UnstructuredGrid g = io::read_vtu(out + "/" + text(f));
    ASSERT_EQ(g.tetrahedra.size(), solid.tetrahedra.size());
    const auto& dir = g.cell_data.at("FIB_DIR");
    ASSERT_EQ(dir.components, 3);
    double worst = 0;
    for (size_t e = 0; e < g.tetrahedra.size(); ++e) {
      for (int a = 0; a < 4; ++a)
        ASSERT_EQ((g.points[size_t(g.tetrahedra[e][size_t(a)])] - solid.points[size_t(solid.tetrahedra[e][size_t(a)])]).norm(), 0.0);
      Eigen::Vector3d mean = Eigen::Vector3d::Zero();
      for (size_t q = 0; q < 5; ++q) mean += files ? fibers[5 * e + q].b0 : fibers[5 * e + q].a0;
      worst = std::max(worst, (Eigen::Vector3d(&dir.values[3 * e]) - mean.normalized()).norm());
    }
    EXPECT_LT(worst, 1e-12) << text(f);
  }
  EXPECT_EQ(files, 2);

  std::ifstream readme(out + "/README.md");
  const std::string notes{std::istreambuf_iterator<char>(readme), std::istreambuf_iterator<char>()};
  EXPECT_NE(notes.find("distal pressure P_d = 1000"), std::string::npos) << notes;
  EXPECT_NE(notes.find("HGO uses the J^-2/3-scaled invariants"), std::string::npos) << notes;
  EXPECT_NE(notes.find("mesh motion"), std::string::npos) << notes;
}

TEST_F(SvMultiPhysicsExport, ARigidWallCaseBecomesAFluidRunWithItsRcr) {
  std::string rigid = tube_case();
  rigid.replace(rigid.find("wall: goh"), 9, "wall: rigid");
  const std::string resistance = "{type: resistance, R: 4000, P_d: 1000}";
  rigid.replace(rigid.find(resistance), resistance.size(),
                "{type: rcr, R_p: 121, C: 1.5e-5, R_d: 1212, P_d: 10, initial_pressure: 500}");
  rigid.replace(rigid.find("rho_inf: 0.2"), 12, "rho_inf: 0");  // svMultiPhysics' NaN at exactly 0
  write_file(*dir_ / "rigid.yaml", rigid);
  const std::string out = *dir_ / "svmp-rigid";
  const RunResult r = run(bin("tunica-export") + " --to svmultiphysics --case " + (*dir_ / "rigid.yaml") + " --mesh " +
                          run_dir() + "/mesh.msh --out " + out);
  ASSERT_EQ(r.code, 0) << r.output;
  tinyxml2::XMLDocument doc;
  ASSERT_EQ(doc.LoadFile((out + "/solver.xml").c_str()), tinyxml2::XML_SUCCESS);
  const XMLElement* root = doc.FirstChildElement("svMultiPhysicsFile");
  EXPECT_EQ(root->FirstChildElement("Add_equation")->Attribute("type"), std::string("fluid"));
  EXPECT_FALSE(fs::exists(out + "/mesh/solid"));
  const XMLElement* rcr = named(root->FirstChildElement("Add_equation"), "Add_BC", "name", "outlet_tube")
                              ->FirstChildElement("RCR_values");
  ASSERT_NE(rcr, nullptr);
  EXPECT_DOUBLE_EQ(value(rcr, "Proximal_resistance"), 121);
  EXPECT_DOUBLE_EQ(value(rcr, "Capacitance"), 1.5e-5);
  EXPECT_DOUBLE_EQ(value(rcr, "Distal_resistance"), 1212);
  EXPECT_DOUBLE_EQ(value(rcr, "Distal_pressure"), 10);
  EXPECT_DOUBLE_EQ(value(rcr, "Initial_pressure"), 500);
  // rho_inf 0 goes out as 0.001, and the README says so.
  EXPECT_DOUBLE_EQ(value(root->FirstChildElement("GeneralSimulationParameters"), "Spectral_radius_of_infinite_time_step"),
                   1e-3);
  std::ifstream readme(out + "/README.md");
  const std::string notes{std::istreambuf_iterator<char>(readme), std::istreambuf_iterator<char>()};
  EXPECT_NE(notes.find("time.rho_inf 0: written as 0.001"), std::string::npos) << notes;
}

TEST_F(SvMultiPhysicsExport, AGohWallWithoutFibresExitsOneAndWritesNothing) {
  const std::string out = *dir_ / "svmp-bad";
  const RunResult r = run(bin("tunica-export") + " --to svmultiphysics --case " + (*dir_ / "tube/case.yaml") +
                          " --mesh " + run_dir() + "/mesh.msh --out " + out);
  EXPECT_EQ(r.code, 1) << r.output;
  EXPECT_NE(r.output.find("fibers.h5"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(out));
}

}  // namespace
}  // namespace tunica::testing
