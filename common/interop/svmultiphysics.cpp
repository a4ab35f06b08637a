#include "interop/svmultiphysics.hpp"

#include <tinyxml2.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <functional>
#include <set>
#include <sstream>

#include "core/atomic_output.hpp"
#include "core/error.hpp"
#include "core/units.hpp"
#include "fem/quadrature.hpp"
#include "io/fiber_file.hpp"
#include "io/msh_reader.hpp"
#include "io/vtk_io.hpp"
#include "material/fiber_dispersion.hpp"
#include "material/fiber_switch.hpp"
#include "material/material_config.hpp"
#include "mesh/export_simvascular.hpp"
#include "solver/boundary_conditions.hpp"
#include "solver/fluid_boundary.hpp"
#include "solver/fluid_setup.hpp"
#include "solver/solver_settings.hpp"

namespace tunica::interop {

using solver::OutletSpec;

namespace {

std::string number(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.10g", v);
  return buf;
}

// The pipeline's mesh.msh as the mesher's FsiMesh (regions 1 fluid, 2 wall).
mesh::FsiMesh fsi_mesh_of(const data::TetMesh& m) {
  mesh::FsiMesh f;
  f.nodes = m.nodes;
  f.tets = m.tets;
  for (int r : m.tet_region) f.region.push_back(m.region_tags[size_t(r)]);
  f.from_prism.assign(m.tets.size(), 0);
  for (const auto& [name, tris] : m.faces) {
    f.face_names.push_back(name);
    for (const auto& t : tris) f.faces.push_back(t), f.face_tag.push_back(int(f.face_names.size()));
  }
  return f;
}

// The wall's elements with FIB_DIR per element (the mean of a family's
// quadrature-point directions, normalized), numbered as the solid
// mesh-complete (its nodes in ascending mesh order).
data::UnstructuredGrid fiber_grid(const mesh::FsiMesh& m, const std::vector<material::FiberPair>& fibers,
                                  bool second) {
  data::UnstructuredGrid g;
  std::vector<int> local(m.nodes.size(), -1);
  for (size_t t = 0; t < m.tets.size(); ++t)
    if (m.region[t] == 2)
      for (int v : m.tets[t]) local[size_t(v)] = 0;
  for (size_t v = 0; v < m.nodes.size(); ++v)
    if (local[v] == 0) local[v] = int(g.points.size()), g.points.push_back(m.nodes[v]);
  data::DataArray dir;
  dir.components = 3;
  size_t e = 0;
  for (size_t t = 0; t < m.tets.size(); ++t) {
    if (m.region[t] != 2) continue;
    std::array<int, 4> n;
    for (int a = 0; a < 4; ++a) n[size_t(a)] = local[size_t(m.tets[t][size_t(a)])];
    g.tetrahedra.push_back(n);
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    for (size_t q = 0; q < size_t(fem::kWallQuadraturePoints); ++q) {
      const auto& p = fibers.at(e * size_t(fem::kWallQuadraturePoints) + q);
      mean += second ? p.b0 : p.a0;
    }
    mean.normalize();
    dir.values.insert(dir.values.end(), {mean.x(), mean.y(), mean.z()});
    ++e;
  }
  g.cell_data["FIB_DIR"] = dir;
  return g;
}

// A temporal values file of svMultiPhysics: "<points> <Fourier modes>",
// then "t value" rows over the run (the ramp included) and a tenth past it,
// at least 2 steps: svMultiPhysics fits a linear trend and Fourier modes
// over [t_first, t_last] and wraps the time by that span (fmod), so a table
// that ended at the run's last time gave the value of its start there (the
// wave tube's inlet pressure fell to 0 at its last step: its wall's
// displacement 7.9 % under Tunica's, 1.2 % the step before).
void write_series(const std::string& file, const std::function<double(double)>& f, double dt, int steps) {
  const int span = steps + std::max(2, steps / 10);
  const int rows = std::min(span, 4000) + 1;
  const double end = dt * span;
  std::ofstream out(file);
  out << rows << " " << std::min((rows - 1) / 2, 256) << "\n";
  for (int i = 0; i < rows; ++i) {
    const double t = end * i / (rows - 1);
    out << number(t) << " " << number(f(t)) << "\n";
  }
  close_checked(out, file);
}

tinyxml2::XMLElement* add(tinyxml2::XMLElement* parent, const char* name, const std::string& text = "") {
  tinyxml2::XMLElement* e = parent->InsertNewChildElement(name);
  if (!text.empty()) e->SetText((" " + text + " ").c_str());
  return e;
}
tinyxml2::XMLElement* add_named(tinyxml2::XMLElement* parent, const char* tag, const char* attribute,
                                const std::string& value) {
  tinyxml2::XMLElement* e = parent->InsertNewChildElement(tag);
  e->SetAttribute(attribute, value.c_str());
  return e;
}

struct Problem {
  explicit Problem(const CaseConfig& c) : config(c) {}
  const CaseConfig& config;
  bool fsi = false;
  std::string wall_model;  // neo-hookean | goh
  material::Materials materials;
  solver::FluidBoundary bc;
  std::vector<solver::BoundaryCondition> wall_bcs;
  solver::TimeSettings time;
  std::vector<std::string> not_carried;
};

void add_mesh(tinyxml2::XMLElement* root, const std::string& name, const std::string& folder,
              const data::TetMesh& m, int region, int domain, const std::vector<std::string>& fiber_files) {
  tinyxml2::XMLElement* mesh = add_named(root, "Add_mesh", "name", name);
  add(mesh, "Mesh_file_path", "mesh/" + folder + "/mesh-complete.mesh.vtu");
  for (const auto& [face, tris] : m.faces) {
    // The regions whose tetrahedra have the face's first triangle as a face.
    std::set<int> regions;
    const std::array<int, 3>& tri = tris.front();
    for (size_t t = 0; t < m.tets.size(); ++t) {
      int shared = 0;
      for (int v : m.tets[t]) shared += v == tri[0] || v == tri[1] || v == tri[2];
      if (shared == 3) regions.insert(m.region_tags[size_t(m.tet_region[t])]);
    }
    if (!regions.count(region)) continue;
    const std::string file = mesh::simvascular_face_name(face, region);
    tinyxml2::XMLElement* f = add_named(mesh, "Add_face", "name", file);
    add(f, "Face_file_path", "mesh/" + folder + "/mesh-surfaces/" + file + ".vtp");
  }
  add(mesh, "Domain", std::to_string(domain));
  for (const auto& file : fiber_files) add(mesh, "Fiber_direction_file_path", file);
}

void add_fluid_domain(tinyxml2::XMLElement* parent, const Problem& p, bool domain) {
  tinyxml2::XMLElement* d = domain ? add_named(parent, "Domain", "id", "0") : parent;
  if (domain) add(d, "Equation", "fluid");
  add(d, "Density", number(p.materials.fluid.density()));
  add(add_named(d, "Viscosity", "model", "Constant"), "Value", number(p.materials.fluid.viscosity()));
  double beta = 0.2;
  for (const auto& o : p.bc.outlets) beta = o.backflow;
  add(d, "Backflow_stabilization_coefficient", number(beta));
}

// The wall: E and nu from K and mu; GOH as HGO.
void add_wall_domain(tinyxml2::XMLElement* eq, Problem& p) {
  ConfigNode w = p.config.section("material").child("wall");
  // A layered wall: svMultiPhysics' one wall domain takes the stand-in layer's
  // law (material_config.hpp, Materials::wall).
  for (const auto& layer : p.materials.wall_layers)
    if (layer.law->uses_fibers() == p.materials.wall->uses_fibers() &&
        layer.law->isochoric().name() == p.materials.wall->isochoric().name()) {
      p.not_carried.push_back("a layered wall: exported as one domain with the law of its layer " + layer.name);
      w = w.child(layer.name);
      break;
    }
  const double mu = w.quantity("mu", Dimension::kPressure), K = w.quantity("bulk_modulus", Dimension::kPressure, 0.0);
  tinyxml2::XMLElement* d = add_named(eq, "Domain", "id", "1");
  add(d, "Equation", "struct");
  if (p.wall_model == "goh") {
    tinyxml2::XMLElement* m = add_named(d, "Constitutive_model", "type", "HGO");
    const double k1 = w.quantity("k1", Dimension::kPressure), k2 = w.number("k2", 0);
    const material::FiberDispersion dispersion = material::read_fiber_dispersion(w);
    const double kappa = 0.5 * (dispersion.kappa_ip + dispersion.kappa_op);
    if (!dispersion.symmetric())
      p.not_carried.push_back("the non-symmetric fibre dispersion: svMultiPhysics' HGO is rotationally symmetric; "
                              "exported with kappa = (kappa_ip + kappa_op) / 2");
    if (material::read_fiber_switch(w).active())
      p.not_carried.push_back("tension_only: svMultiPhysics' HGO fibres act in compression too");
    add(m, "a4", number(k1)), add(m, "b4", number(k2)), add(m, "a6", number(k1)), add(m, "b6", number(k2));
    add(m, "kappa", number(kappa));
    p.not_carried.push_back("GOH fibre term: svMultiPhysics' HGO uses the J^-2/3-scaled invariants I1~, I4~ in "
                            "E_f; Tunica the full ones (Nolan et al. 2014, material/goh.hpp): equal for J = 1");
  } else {
    add_named(d, "Constitutive_model", "type", "neoHookean");
  }
  add(d, "Dilational_penalty_model", "ST91");
  add(d, "Density", number(p.materials.wall->rho0()));
  if (!(K > 0)) p.not_carried.push_back("an incompressible wall: exported with nu = 0.5");
  const double E = K > 0 ? 9 * K * mu / (3 * K + mu) : 3 * mu, nu = K > 0 ? (3 * K - 2 * mu) / (2 * (3 * K + mu)) : 0.5;
  add(d, "Elasticity_modulus", number(E));
  add(d, "Poisson_ratio", number(nu));
}

void add_linear_solver(tinyxml2::XMLElement* eq, const char* type) {
  tinyxml2::XMLElement* ls = add_named(eq, "LS", "type", type);
  add(add_named(ls, "Linear_algebra", "type", "fsils"), "Preconditioner", "fsils");
  add(ls, "Tolerance", "1e-12");
  add(ls, "Max_iterations", "200");
  add(ls, "Krylov_space_dimension", "100");
}

// The fluid's boundary conditions; `files` gets the waveform files to write.
void add_fluid_bcs(tinyxml2::XMLElement* eq, Problem& p,
                   std::vector<std::pair<std::string, std::function<double(double)>>>& files) {
  for (const auto& cap : p.bc.flows) {
    tinyxml2::XMLElement* bc = add_named(eq, "Add_BC", "name", mesh::simvascular_face_name(cap.face, 1));
    add(bc, "Type", "Dir"), add(bc, "Time_dependence", "Unsteady");
    add(bc, "Temporal_values_file_path", cap.face + ".flow");
    add(bc, "Profile", "Parabolic"), add(bc, "Impose_flux", "true");
    files.emplace_back(cap.face + ".flow", [cap](double t) { return -cap.into_domain(t); });
  }
  std::vector<OutletSpec> faces = p.bc.outlets;
  if (p.bc.inlet_pressure) {
    faces.emplace_back(), faces.back().face = p.bc.inlet, faces.back().pressure = p.bc.inlet_value;
  }
  for (const auto& o : faces) {
    tinyxml2::XMLElement* bc = add_named(eq, "Add_BC", "name", mesh::simvascular_face_name(o.face, 1));
    add(bc, "Type", "Neu");
    if (o.type == OutletSpec::Type::kPressure) {
      add(bc, "Time_dependence", "Unsteady");
      add(bc, "Temporal_values_file_path", o.face + ".pressure");
      const solver::Waveform P = o.pressure;
      files.emplace_back(o.face + ".pressure", [P](double t) { return P(t); });
    } else if (o.type == OutletSpec::Type::kResistance) {
      add(bc, "Time_dependence", "Resistance"), add(bc, "Value", number(o.R));
      if (o.P_d != 0) p.not_carried.push_back(o.face + ": the resistance's distal pressure P_d = " + number(o.P_d));
      if (o.before_time > 0) p.not_carried.push_back(o.face + ": the resistance's earlier values (before.time)");
    } else {
      add(bc, "Time_dependence", "RCR");
      tinyxml2::XMLElement* r = add(bc, "RCR_values");
      add(r, "Capacitance", number(o.C)), add(r, "Distal_resistance", number(o.R_d));
      add(r, "Proximal_resistance", number(o.R_p)), add(r, "Distal_pressure", number(o.P_d));
      add(r, "Initial_pressure", number(o.initial_pressure));
    }
  }
}

// "(0, 0, 1)" for an axis within 1e-9 of a coordinate axis, else "".
std::string axis_mask(const Eigen::Vector3d& axis) {
  const Eigen::Vector3d a = axis.normalized().cwiseAbs();
  for (int k = 0; k < 3; ++k)
    if (a[k] > 1 - 1e-9) return k == 0 ? "(1, 0, 0)" : k == 1 ? "(0, 1, 0)" : "(0, 0, 1)";
  return "";
}

void add_wall_bcs(tinyxml2::XMLElement* eq, Problem& p) {
  for (const auto& b : p.wall_bcs) {
    const std::string name = mesh::simvascular_face_name(b.face, 2);
    if (b.type == solver::BoundaryType::kFixed || b.type == solver::BoundaryType::kFixedAxial) {
      tinyxml2::XMLElement* bc = add_named(eq, "Add_BC", "name", name);
      add(bc, "Type", "Dir"), add(bc, "Value", "0.0");
      if (b.type == solver::BoundaryType::kFixedAxial) {
        // svMultiPhysics reads Effective_direction as integers, a mask of
        // the coordinate directions held (a unit vector such as
        // (1.9e-16, 2.4e-16, -1) fails its parser, measured): a cap whose
        // axis is a coordinate axis keeps that one; any other is held fixed.
        const std::string mask = axis_mask(b.axis);
        if (!mask.empty())
          add(bc, "Effective_direction", mask);
        else
          p.not_carried.push_back(b.face + ": fixed_axial along an axis no coordinate axis: exported as fixed "
                                           "(svMultiPhysics' Effective_direction holds coordinate directions only)");
      }
      if (!b.line_nodes.empty()) p.not_carried.push_back(b.face + ": the radial line (radial_line)");
    } else if (b.type == solver::BoundaryType::kRobin) {
      tinyxml2::XMLElement* bc = add_named(eq, "Add_BC", "name", name);
      add(bc, "Type", "Robin"), add(bc, "Stiffness", number(b.stiffness)), add(bc, "Damping", number(b.damping));
    } else if (b.type != solver::BoundaryType::kTractionFree) {
      p.not_carried.push_back(b.face + ": a boundary condition of type radial_only or pressure");
    }
  }
}

// svMultiPhysics' generalized-alpha at rho_inf exactly 0: NaN residuals at
// its first Newton iteration (measured on the exported curved tube, its
// build of 2026-12; bench/peers/svmultiphysics.sh); 0.001, the same damping
// to the third digit, converges.
double svmp_rho_inf(double rho_inf) { return rho_inf > 0 ? rho_inf : 1e-3; }

void add_general(tinyxml2::XMLElement* root, const Problem& p) {
  tinyxml2::XMLElement* g = add(root, "GeneralSimulationParameters");
  add(g, "Continue_previous_simulation", "false");
  add(g, "Number_of_spatial_dimensions", "3");
  add(g, "Number_of_time_steps", std::to_string(p.time.steps));
  add(g, "Time_step_size", number(p.time.dt));
  add(g, "Spectral_radius_of_infinite_time_step", number(svmp_rho_inf(p.time.scheme.rho_inf)));
  add(g, "Searched_file_name_to_trigger_stop", "STOP_SIM");
  add(g, "Save_results_to_VTK_format", "true");
  add(g, "Name_prefix_of_saved_VTK_files", "result");
  add(g, "Increment_in_saving_VTK_files", std::to_string(p.time.output_every));
  add(g, "Start_saving_after_time_step", "1");
  add(g, "Increment_in_saving_restart_files", std::to_string(std::max(p.time.output_every, 100)));
  add(g, "Verbose", "1"), add(g, "Warning", "0"), add(g, "Debug", "0");
}

std::string readme(const Problem& p, const std::vector<std::string>& files) {
  std::ostringstream s;
  s << "# " << p.config.name() << " for svMultiPhysics\n\n"
    << "Written by `tunica-export --to svmultiphysics` from " << p.config.file() << " (level "
    << p.config.level() << "). Run with `svmultiphysics solver.xml` in this folder.\n\n"
    << "Scene: " << (p.fsi ? "FSI (" + p.wall_model + " wall)" : "fluid, rigid walls") << "; "
    << p.time.steps << " steps of " << number(p.time.dt) << " s.\n\nFiles:\n\n";
  for (const auto& f : files) s << "- `" << f << "`\n";
  s << "\n## Not carried over\n\n";
  if (p.not_carried.empty()) s << "Nothing: every setting of the case has its svMultiPhysics form.\n";
  for (const auto& n : p.not_carried) s << "- " << n << "\n";
  return s.str();
}

}  // namespace

SvMultiPhysicsCase export_svmultiphysics(const CaseConfig& config, const std::string& mesh_file,
                                         const std::string& fibers_file, const std::string& prestress_file,
                                         const std::string& dir) {
  Problem p{config};
  const ConfigNode scene = config.section("scene");
  p.wall_model = scene.defined() ? scene.text("wall", "rigid") : "rigid";
  if (!config.section("fluid").defined())
    throw InputError(config.file(), "key fluid", "svMultiPhysics' fluid and FSI runs need the fluid section");
  p.fsi = p.wall_model != "rigid";
  p.materials = p.fsi ? material::read_materials_with_wall(config.section("material"), "the FSI export")
                      : material::read_materials(config.section("material"));
  const data::TetMesh m = io::read_msh(mesh_file, {p.fsi ? std::vector<std::string>{"fluid", "wall"}
                                                         : std::vector<std::string>{"fluid"}, {}});
  p.bc = solver::read_fluid_boundary(config.section("fluid"), m);
  p.time = solver::read_time_settings(config.section("time"));
  if (p.time.quasi_static) p.not_carried.push_back("time.quasi_static: exported as a time-dependent run");
  if (!(p.time.scheme.rho_inf > 0))
    p.not_carried.push_back("time.rho_inf 0: written as 0.001 (svMultiPhysics' generalized-alpha gives NaN at exactly 0)");
  if (p.fsi) p.wall_bcs = solver::read_boundary_conditions(config.section("boundary_conditions"), m);
  if (!prestress_file.empty()) p.not_carried.push_back("the prestress sigma0 (" + prestress_file + ")");
  if (config.section("prestress").defined() && config.section("prestress").has("flow"))
    p.not_carried.push_back("the paper's initialization (prestress.flow): the run starts from rest");
  if (p.fsi) p.not_carried.push_back("the mesh motion: svMultiPhysics fixes the caps' mesh; Tunica lets them slide in their planes");
  const mesh::FsiMesh fsi = fsi_mesh_of(m);
  std::vector<material::FiberPair> fibers;
  if (p.wall_model == "goh") {
    if (fibers_file.empty()) throw InputError("--fibers", "", "a GOH wall needs its fibers.h5");
    fibers = io::read_fiber_file(fibers_file, io::read_msh(mesh_file, {{"wall"}, {}}));
  }

  OutputSet out;
  SvMultiPhysicsCase result;
  for (const auto& f : mesh::export_simvascular(fsi, dir + "/mesh", out)) result.files.push_back(f);
  std::vector<std::string> fiber_files;
  for (int k = 0; k < (fibers.empty() ? 0 : 2); ++k) {
    const std::string name = k ? "fibers_b0.vtu" : "fibers_a0.vtu";
    io::write_vtu(out.add(dir + "/mesh/solid/" + name), fiber_grid(fsi, fibers, k == 1));
    fiber_files.push_back("mesh/solid/" + name);
    result.files.push_back(dir + "/mesh/solid/" + name);
  }

  tinyxml2::XMLDocument doc;
  doc.InsertEndChild(doc.NewDeclaration());
  tinyxml2::XMLElement* root = doc.NewElement("svMultiPhysicsFile");
  root->SetAttribute("version", "0.1");
  doc.InsertEndChild(root);
  add_general(root, p);
  add_mesh(root, "lumen", "fluid", m, 1, 0, {});
  std::vector<std::pair<std::string, std::function<double(double)>>> series;
  tinyxml2::XMLElement* eq;
  if (p.fsi) {
    add_mesh(root, "wall", "solid", m, 2, 1, fiber_files);
    add(add_named(root, "Add_projection", "name", "wall_inner"), "Project_from_face", "wall");
    eq = add_named(root, "Add_equation", "type", "FSI");
    add(eq, "Coupled", "true"), add(eq, "Min_iterations", "1"), add(eq, "Max_iterations", "10");
    add(eq, "Tolerance", "1e-9");
    add_fluid_domain(eq, p, true);
    add_wall_domain(eq, p);
    add_linear_solver(eq, "GMRES");
  } else {
    eq = add_named(root, "Add_equation", "type", "fluid");
    add(eq, "Coupled", "true"), add(eq, "Min_iterations", "1"), add(eq, "Max_iterations", "10");
    add(eq, "Tolerance", "1e-9");
    add_fluid_domain(eq, p, false);
    add_linear_solver(eq, "NS");
  }
  tinyxml2::XMLElement* output = add_named(eq, "Output", "type", "Spatial");
  for (const char* f : {"Velocity", "Pressure", "WSS"}) add(output, f, "true");
  if (p.fsi) add(output, "Displacement", "true"), add(output, "VonMises_stress", "true");
  add_fluid_bcs(eq, p, series);
  if (p.fsi) {
    add_wall_bcs(eq, p);
    tinyxml2::XMLElement* mesh_eq = add_named(root, "Add_equation", "type", "mesh");
    add(mesh_eq, "Coupled", "true"), add(mesh_eq, "Min_iterations", "1"), add(mesh_eq, "Max_iterations", "10");
    add(mesh_eq, "Tolerance", "1e-9"), add(mesh_eq, "Poisson_ratio", "0.3");
    add_linear_solver(mesh_eq, "CG");
    add(add_named(mesh_eq, "Output", "type", "Spatial"), "Displacement", "true");
    for (const auto& cap : solver::measured_faces(p.bc)) {
      tinyxml2::XMLElement* bc = add_named(mesh_eq, "Add_BC", "name", mesh::simvascular_face_name(cap, 1));
      add(bc, "Type", "Dir"), add(bc, "Value", "0.0");
    }
  }
  for (const auto& [name, f] : series) {
    write_series(out.add(dir + "/" + name), f, p.time.dt, p.time.steps);
    result.files.push_back(dir + "/" + name);
  }
  const std::string xml = dir + "/solver.xml";
  if (doc.SaveFile(out.add(xml).c_str()) != tinyxml2::XML_SUCCESS)
    throw InputError(xml, "", "cannot be written");
  result.files.push_back(xml);
  result.not_carried = p.not_carried;
  std::vector<std::string> relative;
  for (const auto& f : result.files) relative.push_back(f.substr(dir.size() + 1));
  write_text_file(out.add(dir + "/README.md"), readme(p, relative));
  result.files.push_back(dir + "/README.md");
  out.commit();
  return result;
}

}  // namespace tunica::interop
