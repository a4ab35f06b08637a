#include "scene/fsi_scene.hpp"

#include <sstream>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <optional>
#include <set>

#include "core/atomic_output.hpp"
#include "core/config.hpp"
#include "core/error.hpp"
#include "core/progress.hpp"
#include "fem/rank_failure.hpp"
#include "fem/fluid_kernel.hpp"
#include "fem/interface_split.hpp"
#include "fem/quadrature.hpp"
#include "fem/solid_kernel.hpp"
#include "io/curve_plot.hpp"
#include "io/fiber_file.hpp"
#include "io/msh_reader.hpp"
#include "io/xdmf.hpp"
#include "material/material_config.hpp"
#include "solver/lumen_slice.hpp"
#include "solver/boundary_conditions.hpp"
#include "solver/checkpoint.hpp"
#include "solver/face_history.hpp"
#include "solver/fluid_boundary.hpp"
#include "solver/fluid_setup.hpp"
#include "solver/linear_solver.hpp"
#include "solver/mesh_motion.hpp"
#include "solver/run_log.hpp"
#include "solver/wall_fields.hpp"
#include "solver/solid_output.hpp"
#include "solver/solver_settings.hpp"
#include "solver/wall_shear.hpp"

namespace tunica::scene {

using namespace tunica::solver;  // the library a scene composes

using Eigen::Vector3d;

namespace {

// The per-step measures of fsi.csv that come from the volume mesh: the
// deformed lumen volume, the smallest J per region, the interface slip, the
// wall's largest displacement.
FsiStepMeasure measure_state(const fem::PartitionedMesh& pm, const UnifiedState& state, int fluid,
                             const std::vector<int>& interface_nodes) {
  const data::TetMesh& mesh = pm.mesh();
  FsiStepMeasure m;
  double local[5] = {0, std::numeric_limits<double>::max(), std::numeric_limits<double>::max(), 0, 0};
  {
    const fem::GhostedRead U(state.u());
    for (int t : pm.local_tets()) {
      Eigen::Matrix3d X, x;
      const auto& nodes = mesh.tets[size_t(t)];
      Vector3d X0, x0;
      for (int a = 0; a < 4; ++a) {
        const int n = nodes[size_t(a)];
        const PetscScalar* u = U.data() + 4 * pm.local_index(pm.velocity_node(n));
        const Vector3d Xa = mesh.nodes[size_t(n)], xa = Xa + Vector3d(u[0], u[1], u[2]);
        if (mesh.tet_region[size_t(t)] != fluid) local[4] = std::max(local[4], Vector3d(u[0], u[1], u[2]).norm());
        if (a == 0) {
          X0 = Xa, x0 = xa;
          continue;
        }
        X.col(a - 1) = Xa - X0;
        x.col(a - 1) = xa - x0;
      }
      const double J = x.determinant() / X.determinant();
      if (mesh.tet_region[size_t(t)] == fluid) {
        local[0] += std::abs(X.determinant()) / 6 * J;
        local[1] = std::min(local[1], J);
      } else {
        local[2] = std::min(local[2], J);
      }
    }
  }
  {
    const fem::GhostedRead V(state.udot_stage()), Y(state.y_stage());
    for (int n : interface_nodes) {
      const int i = pm.local_index(n);
      if (i < 0 || !pm.owns(n)) continue;
      for (int c = 0; c < 3; ++c) local[3] = std::max(local[3], std::abs(V.data()[4 * i + c] - Y.data()[4 * i + c]));
    }
  }
  MPI_Allreduce(&local[0], &m.lumen_volume, 1, MPI_DOUBLE, MPI_SUM, pm.comm());
  MPI_Allreduce(&local[1], &m.min_J_fluid, 1, MPI_DOUBLE, MPI_MIN, pm.comm());
  MPI_Allreduce(&local[2], &m.min_J_wall, 1, MPI_DOUBLE, MPI_MIN, pm.comm());
  MPI_Allreduce(&local[3], &m.interface_slip, 1, MPI_DOUBLE, MPI_MAX, pm.comm());
  MPI_Allreduce(&local[4], &m.max_displacement_wall, 1, MPI_DOUBLE, MPI_MAX, pm.comm());
  return m;
}

// The wall's von Mises stress: its largest element value, and the value
// exceeded in 1 % of the wall's volume (the "peak wall stress" of vascular
// biomechanics: a single element at a constrained node or line, where the
// exact stress is singular, does not set it).
void measure_wall_stress(const fem::Assembler& assembler, const fem::PartitionedMesh& pm, const UnifiedState& state,
                         int fluid, FsiStepMeasure& m) {
  std::vector<double> local;  // (von Mises, volume) per wall element of this rank
  assembler.visit_elements(state.u(), state.y(), state.ydot(),
                           [&](int tet, const fem::ElementState& s, const fem::VolumeKernel& kernel) {
                             if (pm.mesh().tet_region[size_t(tet)] == fluid) return;
                             const Eigen::Matrix3d e = (Eigen::Matrix3d() << s.X.col(1) - s.X.col(0),
                                                        s.X.col(2) - s.X.col(0), s.X.col(3) - s.X.col(0))
                                                           .finished();
                             local.push_back(kernel.output(s).von_mises);
                             local.push_back(std::abs(e.determinant()) / 6);
                           });
  int n_local = int(local.size()), ranks = 1;
  MPI_Comm_size(pm.comm(), &ranks);
  std::vector<int> counts(static_cast<size_t>(ranks), 0), offsets(static_cast<size_t>(ranks), 0);
  MPI_Allgather(&n_local, 1, MPI_INT, counts.data(), 1, MPI_INT, pm.comm());
  for (int r = 1; r < ranks; ++r) offsets[size_t(r)] = offsets[size_t(r - 1)] + counts[size_t(r - 1)];
  std::vector<double> all(size_t(offsets.back() + counts.back()));
  MPI_Allgatherv(local.data(), n_local, MPI_DOUBLE, all.data(), counts.data(), offsets.data(), MPI_DOUBLE,
                 pm.comm());
  std::vector<std::pair<double, double>> elements;
  double volume = 0;
  for (size_t i = 0; i + 1 < all.size(); i += 2) elements.emplace_back(all[i], all[i + 1]), volume += all[i + 1];
  if (elements.empty()) return;
  std::sort(elements.begin(), elements.end());
  m.max_von_mises_wall = elements.back().first;
  double above = 0;  // the volume of the elements above the current one
  for (auto it = elements.rbegin(); it != elements.rend(); ++it) {
    above += it->second;
    if (above >= 0.01 * volume) {
      m.p99_von_mises_wall = it->first;
      break;
    }
  }
}

// fsi.csv, rewritten atomically at each row (rank 0); after a restart the
// rows up to the checkpoint are kept.
class FsiHistory {
 public:
  FsiHistory(std::string file, double resume_time, const std::vector<SlicePlane>& slices) : file_(std::move(file)) {
    std::string header =
        "time,lumen_volume,volume_rate,net_inflow,min_J_fluid,min_J_wall,interface_slip,max_von_mises_wall,"
        "p99_von_mises_wall,max_displacement_wall";
    for (const auto& s : slices) header += ",slice_" + s.name + "_area";
    csv_ = resume_time >= 0 ? csv_rows_up_to(file_, resume_time) : header + "\n";
  }
  /// The row at m.time (the volume rate: the backward difference from the
  /// previous measure); `write` false: only remembered (the start of a restart).
  void record(const FsiStepMeasure& m, bool write, int rank) {
    const double rate = previous_ ? (m.lumen_volume - previous_->lumen_volume) / (m.time - previous_->time) : 0.0;
    previous_ = m;
    if (!write) return;
    char row[256];
    std::snprintf(row, sizeof row, "%.10g,%.15g,%.10g,%.10g,%.10g,%.10g,%.3g,%.10g,%.10g,%.10g", m.time,
                  m.lumen_volume, rate, m.net_inflow, m.min_J_fluid, m.min_J_wall, m.interface_slip,
                  m.max_von_mises_wall, m.p99_von_mises_wall, m.max_displacement_wall);
    csv_ += row;
    for (double a : m.slice_area) std::snprintf(row, sizeof row, ",%.12g", a), csv_ += row;
    csv_ += "\n";
    if (rank != 0) return;
    OutputSet out;
    write_text_file(out.add(file_), csv_);
    out.commit();
  }

 private:
  std::string file_, csv_;
  std::optional<FsiStepMeasure> previous_;
};

// (v, p) per node of `mesh` (4 each; 0 off the fluid) from the last step of
// the rigid-wall flow `xdmf` (the fluid scene on the fluid region of
// `mesh_file`); empty for "".
std::vector<double> read_initial_flow(const std::string& xdmf, const std::string& mesh_file, const data::TetMesh& mesh) {
  if (xdmf.empty()) return {};
  const std::vector<io::XdmfStep> steps = io::read_xdmf_steps(xdmf);
  const io::XdmfStep& step = steps[io::xdmf_step_at(steps, -1, xdmf)];
  const std::vector<double> v = io::read_xdmf_field(xdmf, step, "velocity");
  const std::vector<double> p = io::read_xdmf_field(xdmf, step, "pressure");
  const data::TetMesh flow_mesh = io::read_msh(mesh_file, {{"fluid"}, {}});
  if (p.size() != flow_mesh.nodes.size() || v.size() != 3 * p.size())
    throw InputError(xdmf, "step at t = " + std::to_string(step.time),
                     std::to_string(p.size()) + " nodes, the fluid region of " + mesh_file + " has " +
                         std::to_string(flow_mesh.nodes.size()) + ": the flow was computed on another mesh");
  std::vector<int> index(size_t(mesh.n_original_nodes), -1);
  for (size_t k = 0; k < mesh.nodes.size(); ++k) index[size_t(mesh.original_node[k])] = int(k);
  std::vector<double> y(4 * mesh.nodes.size(), 0.0);
  for (size_t f = 0; f < flow_mesh.nodes.size(); ++f) {
    const int k = index[size_t(flow_mesh.original_node[f])];
    for (int c = 0; c < 3; ++c) y[4 * size_t(k) + size_t(c)] = v[3 * f + size_t(c)];
    y[4 * size_t(k) + 3] = p[f];
  }
  for (double x : y)
    if (!std::isfinite(x)) throw InputError(xdmf, "step at t = " + std::to_string(step.time), "a value is not finite");
  return y;
}

// The FSI problem of the case, every input read and checked.
struct FsiProblem {
  material::Materials materials;
  data::TetMesh mesh;
  std::vector<material::FiberPair> wall_fibers;  ///< per wall quadrature point, empty without
  std::vector<Eigen::Matrix3d> wall_prestress;   ///< sigma0 per wall quadrature point, empty without
  double initial_pressure = 0;                   ///< the lumen's at t = 0 (fluid at rest)
  std::vector<double> initial_flow;              ///< (v, p) per node of --initial-flow, empty without
  FluidBoundary bc;
  fem::FluidStabilization stabilization;
  std::vector<BoundaryCondition> bcs;            ///< the wall's faces
  TimeSettings time;
  SolverSettings settings;
  io::PlotUnits plot_units;  ///< outputs.units, for outlets.png
  std::vector<SlicePlane> slices;  ///< outputs.slices
};

FsiProblem read_fsi_problem(const SceneInputs& in, const CaseConfig& config) {
  FsiProblem p;
  p.materials = material::read_materials_with_wall(config.section("material"), "the FSI scene");
  p.mesh = io::read_msh(in.mesh_file, {{"fluid", "wall"}, {}});
  const data::TetMesh& mesh = p.mesh;
  if (!mesh.faces.count("interface"))
    throw InputError(in.mesh_file, "physical surface interface", "missing: the FSI scene couples across it");
  p.wall_fibers = read_wall_fibers(p.materials, in.fibers_file, mesh, config.file());
  wall_laws(p.materials.wall.get(), p.materials.wall_layers, mesh, config.file());  // the layers' laws match
  p.wall_prestress = read_wall_prestress(in.prestress_file, mesh);
  const ConfigNode fl = config.section("fluid");
  if (!fl.defined()) throw InputError(config.file(), "key fluid", "missing: the FSI scene needs `fluid: {inlet: ...}`");
  fl.allow_only({"inlet", "flows", "outlets", "stabilization", "initial_pressure"});
  // The lumen's pressure at t = 0 (the fluid at rest): with a prestressed
  // wall (--prestress) the diastolic pressure sigma0 balances.
  p.initial_pressure = fl.quantity("initial_pressure", Dimension::kPressure, 0.0);
  if (!std::isfinite(p.initial_pressure))
    throw InputError(config.file(), "key " + fl.key_path("initial_pressure"), "must be finite");
  if (!in.initial_flow.empty() && fl.has("initial_pressure"))
    throw InputError(config.file(), "key " + fl.key_path("initial_pressure"),
                     "the fluid starts from the flow of --initial-flow: leave fluid.initial_pressure out");
  p.initial_flow = read_initial_flow(in.initial_flow, in.mesh_file, mesh);
  p.bc = read_fluid_boundary(fl, mesh);
  p.stabilization = read_stabilization(fl);
  const ConfigNode bcs_node = config.section("boundary_conditions");
  if (bcs_node.defined() && bcs_node.has("interface"))
    throw InputError(config.file(), "key boundary_conditions.interface",
                     "the FSI scene loads the interface with the fluid: give the wall's other faces only");
  p.bcs = read_boundary_conditions(bcs_node, mesh);
  p.time = read_time_settings(config.section("time"));
  if (p.time.quasi_static)
    throw InputError(config.file(), "key time.quasi_static",
                     "the FSI scene is dynamic (the wall's and the mesh's velocities follow from time steps)");
  // The tangent leaves the mesh motion's coupling out (newton.hpp): Newton
  // over the full Jacobian where the linear solver is a Krylov one, Anderson
  // mixing where it is a direct solve.
  SolverSettings fsi_defaults;
  fsi_defaults.newton.jacobian_free = true;
  // A load step Newton only crawls through (a GOH wall's first step from
  // rest) is cut back after three short line-search steps, not twelve.
  fsi_defaults.newton.stall_after = 3;
  p.settings = read_solver_settings(config.section("solver"), fsi_defaults);
  p.plot_units = io::read_plot_units(config.section("outputs"));
  p.slices = read_slices(config.section("outputs"), mesh, mesh.region_index("fluid"));
  if (!p.settings.newton.jacobian_free && !config.section("solver").child("newton").has("anderson"))
    p.settings.newton.anderson = 5;
  add_default_petsc_options(p.settings.petsc_options, config.file(), "solver.petsc_options");
  if (in.out_dir.empty()) throw InputError("--out", "", "an output folder is needed");
  return p;
}

// Per node of the split mesh: 1 where it is the velocity node of a wall
// tetrahedron (Lagrangian), 0 elsewhere (ALE).
std::vector<char> lagrangian_nodes(const data::TetMesh& sm, const fem::InterfaceSplit& split, int wall) {
  std::vector<char> lagrangian(sm.nodes.size(), 0);
  for (size_t t = 0; t < sm.tets.size(); ++t)
    if (sm.tet_region[t] == wall)
      for (int v : sm.tets[t]) lagrangian[size_t(split.velocity_node[size_t(v)])] = 1;
  return lagrangian;
}

// 1 on the velocity components of the Lagrangian nodes: the state's mask.
fem::PetscVec velocity_mask(const fem::Assembler& assembler, const std::vector<char>& lagrangian) {
  const fem::PartitionedMesh& pm = assembler.mesh();
  fem::PetscVec mask = assembler.create_vector();
  PetscScalar* m;
  TUNICA_PETSC(VecGetArray(mask, &m));
  for (size_t i = 0; i < pm.owned_nodes().size(); ++i)
    if (lagrangian[size_t(pm.owned_nodes()[i])])
      for (int c = 0; c < 3; ++c) m[4 * i + c] = 1;
  TUNICA_PETSC(VecRestoreArray(mask, &m));
  return mask;
}

// The mesh motion's boundary: the interface given, the caps sliding in their planes.
MeshBoundary mesh_boundary(const data::TetMesh& sm, const std::set<int>& interface, const std::vector<std::string>& caps) {
  MeshBoundary boundary;
  boundary.prescribed.assign(interface.begin(), interface.end());
  for (const auto& cap : caps) {
    const Vector3d n = mean_normal(sm, sm.faces.at(cap));
    std::set<int> nodes;
    for (const auto& t : sm.faces.at(cap)) nodes.insert(t.begin(), t.end());
    for (int v : nodes)
      if (!interface.count(v)) boundary.sliding.emplace_back(v, n);
  }
  return boundary;
}

// The fluid at t = 0: at rest under fluid.initial_pressure, or the state of
// --initial-flow; the wall at rest. The fluid's nodes keep their mesh ids in
// the split mesh (the wall's side of the interface gets the twins).
void set_initial_fluid(UnifiedState& state, const fem::PartitionedMesh& pm, const data::TetMesh& sm,
                       const FsiProblem& problem) {
  if (problem.initial_pressure == 0 && problem.initial_flow.empty()) return;
  const int fluid = sm.region_index("fluid");
  std::vector<char> fluid_node(sm.nodes.size(), 0);  // the fluid's pressure nodes (twins included)
  for (size_t t = 0; t < sm.tets.size(); ++t)
    if (sm.tet_region[t] == fluid)
      for (int v : sm.tets[t]) fluid_node[size_t(v)] = 1;
  const std::vector<double>& flow = problem.initial_flow;
  state.restore([&](Vec, Vec, Vec y, Vec) {
    PetscScalar* a;
    TUNICA_PETSC(VecGetArray(y, &a));
    for (size_t i = 0; i < pm.owned_nodes().size(); ++i) {
      const int v = pm.owned_nodes()[i];
      if (!fluid_node[size_t(v)]) continue;
      if (flow.empty()) {
        a[4 * i + 3] = problem.initial_pressure;
      } else {
        for (int c = 0; c < 4; ++c) a[4 * i + size_t(c)] = flow[4 * size_t(v) + size_t(c)];
      }
    }
    TUNICA_PETSC(VecRestoreArray(y, &a));
  });
}

// solver-log.json's header: the scene, the mesh, the physics assembled.
nlohmann::json log_header(const SceneInputs& in, const CaseConfig& config, const FsiProblem& problem,
                          const FsiRunSummary& summary, bool fibres, bool prestressed) {
  nlohmann::json physics = {
      {"regions",
       {{"fluid", "Newtonian, VMS, ALE"},
        {"wall", material::describe_wall(*problem.materials.wall, problem.materials.wall_layers)}}},
      {"mesh_motion", true},
      {"fibres", fibres},
      {"prestress", prestressed},
      {"initial_flow", in.initial_flow.empty() ? nlohmann::json(nullptr) : nlohmann::json(in.initial_flow)},
      {"inertia", !problem.time.quasi_static},
      {"outlets", outlet_physics(outlet_faces(problem.bc))},
      {"flows", flow_physics(problem.bc)}};
  nlohmann::json header = {{"scene", "fsi"}, {"mesh", in.mesh_file}, {"nodes", summary.n_nodes},
              {"interface_twins", summary.n_twins}, {"tetrahedra", summary.n_tets}, {"ranks", summary.n_ranks},
              {"dt", problem.time.dt}, {"steady", problem.time.quasi_static},
              {"linear_solver", linear_solver_name(problem.settings.linear)},
              {"physics", physics}};
  header.update(case_json(config));
  return header;
}

// The last cycle (time.period, or the inflow's) of a run ending at `end`:
// TAWSS/OSI's window, the slices' and the outlets' summaries.
double last_cycle_start(const FsiProblem& p, double end) {
  return wss_window_start(end, p.time.period > 0 ? p.time.period : p.bc.inlet_value.period(), false);
}

// slices.json over the last cycle, from fsi.csv: its rows before a restart too.
void write_slices(const std::string& file, const FsiProblem& p, const FsiRunSummary& summary) {
  const io::CsvTable fsi = io::read_csv_table(summary.fsi_file);
  const std::vector<double> times = fsi.numbers("time");
  std::vector<std::vector<double>> areas(times.size());
  for (const auto& s : p.slices) {
    const std::vector<double> a = fsi.numbers("slice_" + s.name + "_area");
    for (size_t k = 0; k < times.size(); ++k) areas[k].push_back(a[k]);
  }
  write_slice_summary(file, p.slices, times, areas, last_cycle_start(p, times.empty() ? 0 : times.back()));
}

// The run's last-cycle summaries and its outlets' plot (rank 0).
void write_summaries(const std::string& out_dir, const FsiProblem& p, const FsiRunSummary& summary) {
  io::plot_outlets_csv(summary.outlets_file, out_dir + "/outlets.png", p.plot_units);
  if (!p.slices.empty()) write_slices(out_dir + "/slices.json", p, summary);
  write_face_cycle(summary.outlets_file, out_dir + "/outlets-cycle.json",
                   last_cycle_start(p, summary.measures.empty() ? 0 : summary.measures.back().time));
}

// Exit 2 when an element of the moved fluid mesh or of the wall has turned over.
void check_no_inversion(const StepRecord& r, const FsiStepMeasure& m) {
  if (m.min_J_fluid > 0 && m.min_J_wall > 0) return;
  char what[160];
  std::snprintf(what, sizeof what, "an element inverted: smallest J %.3g (fluid mesh), %.3g (wall)", m.min_J_fluid,
                m.min_J_wall);
  throw NumericalError("step " + std::to_string(r.step), std::min(m.min_J_fluid, m.min_J_wall), what,
                       "a smaller time step (time.dt), a slower ramp, or a finer mesh near the moving wall");
}

// The run's one-line summary of what it solves.
std::string describe(const FsiProblem& p, const fem::InterfaceSplit& split, const fem::PartitionedMesh& pm) {
  const FluidBoundary& bc = p.bc;
  return "fsi: " + std::to_string(p.mesh.nodes.size()) + " nodes (+" + std::to_string(split.n_twins) +
         " interface pressure twins), " + std::to_string(p.mesh.tets.size()) + " tetrahedra on " +
         std::to_string(pm.n_ranks()) + " rank(s); wall " + p.materials.wall->isochoric().name() + " + " +
         p.materials.wall->volumetric().name() + "; inlet '" + bc.inlet + "' " +
         (bc.inlet_pressure ? "pressure " : "flow ") + bc.inlet_value.describe() + ", " +
         std::to_string(bc.flows.size() - (bc.inlet_pressure ? 0 : 1)) + " other flow cap(s), " +
         std::to_string(bc.outlets.size()) + " outlet(s)";
}

// The mesh motion's cost, on the terminal and in solver-log.json.
void report_mesh_motion(RunLog& log, const MeshMotion& motion, long solves, long iterations, bool amg, int rank) {
  if (rank == 0)
    log_info("fsi: mesh motion " + std::to_string(solves) + " extensions, " + std::to_string(iterations) +
             " linear iterations, " + std::to_string(motion.seconds()) + " s");
  log.set("mesh_motion", {{"solver", amg ? "cg+gamg" : "mumps-lu"},
                          {"extensions", solves},
                          {"linear_iterations", iterations},
                          {"seconds", motion.seconds()}});
}

// The files a run writes in `out` (results.xdmf given by its writer).
void name_output_files(FsiRunSummary& s, const std::string& out, const std::string& results_xdmf) {
  s.results_file = results_xdmf;
  s.log_file = out + "/solver-log.json";
  s.outlets_file = out + "/outlets.csv";
  s.fsi_file = out + "/fsi.csv";
}

}  // namespace

FsiRunSummary run_fsi(const SceneInputs& in, MPI_Comm comm) {
  // 1. Read and check every input; nothing is written before this is done.
  const CaseConfig config = CaseConfig::load(in.case_file, in.level, in.variant);
  const FsiProblem problem = read_fsi_problem(in, config);
  const material::Materials& materials = problem.materials;
  const data::TetMesh& mesh = problem.mesh;
  const FluidBoundary& bc = problem.bc;
  const TimeSettings& time = problem.time;
  const SolverSettings& settings = problem.settings;

  // 2. The split mesh (pressure twins), its partition, constraints and kernels.
  int rank = 0;
  MPI_Comm_rank(comm, &rank);
  const fem::InterfaceSplit split = fem::split_layer_pressure(fem::split_interface_pressure(mesh, "wall"));
  const data::TetMesh& sm = split.mesh;
  const fem::PartitionedMesh pm(sm, comm, split.velocity_node);
  const int fluid = sm.region_index("fluid"), wall = sm.region_index("wall");
  std::set<int> interface;
  for (const auto& t : sm.faces.at("interface")) interface.insert(t.begin(), t.end());

  fem::NodalConstraints constraints(int(sm.nodes.size()));
  fem::constrain_at_velocity_nodes(build_constraints(problem.bcs, sm), split.velocity_node, constraints);
  // The flow caps' Dirichlet nodes: off the interface (a cap's rim moves with the wall).
  const std::vector<std::set<int>> cap_nodes = constrain_flow_caps(sm, bc, constraints, interface);

  // Per tetrahedron of the mesh; the wall's from fibers.h5 and prestress.h5.
  const std::vector<material::FiberPair> fibers = on_every_tet(sm, problem.wall_fibers);
  const std::vector<Eigen::Matrix3d> prestress = on_every_tet(sm, problem.wall_prestress);
  const OutletConditions outlets(outlet_faces(bc), materials.fluid.density(), time.quasi_static);
  const FaceLoads wall_loads = build_face_loads(problem.bcs);
  std::vector<fem::FaceLoad> loads = outlets.loads();
  loads.insert(loads.end(), wall_loads.loads.begin(), wall_loads.loads.end());
  const fem::FluidKernel fluid_kernel(materials.fluid, problem.stabilization);
  const fem::SolidKernel wall_kernel(wall_laws(materials.wall.get(), materials.wall_layers, mesh, config.file()),
                                     settings.stabilization);
  std::vector<const fem::VolumeKernel*> kernels(sm.region_names.size(), nullptr);
  kernels[size_t(fluid)] = &fluid_kernel;
  kernels[size_t(wall)] = &wall_kernel;
  fem::Assembler assembler(pm, kernels, loads, constraints, fibers.empty() ? nullptr : fibers.data(),
                           outlets.coupled());
  if (!prestress.empty()) assembler.set_prestress(prestress.data());
  // The block preconditioner keeps K as sparse as the mesh (an outlet's dense block would
  // dominate AMG's set-up); the Jacobian-free operator holds the outlets' coupling exactly.
  const bool block = settings.linear == LinearSolverKind::kBlock;
  if (block && settings.newton.jacobian_free) assembler.set_coupled_tangent(false);

  // 3. Kinematics: Lagrangian velocity nodes of the wall, ALE elsewhere.
  const std::vector<char> lagrangian = lagrangian_nodes(sm, split, wall);
  fem::PetscVec mask = velocity_mask(assembler, lagrangian);
  UnifiedState state(assembler, mask);
  for (LumpedState* l : outlets.lumped()) state.attach(l);
  const std::vector<int> prescribed = prescribe_flows(state, assembler, bc, cap_nodes);
  assembler.set_mesh_velocity(state.udot_stage());

  // Mesh motion: the interface given, the caps sliding in their planes.
  const std::vector<std::string> caps = measured_faces(bc);
  const MeshBoundary motion_boundary = mesh_boundary(sm, interface, caps);
  MeshMotion motion(pm, fluid, motion_boundary, block ? MeshSolver::kAmg : MeshSolver::kLu);
  fem::PetscVec uhat = motion.create_vector();
  long mesh_solves = 0, mesh_iterations = 0;
  auto move_mesh = [&] {
    TUNICA_PETSC(VecCopy(state.u_next(), uhat));
    fem::update_ghosts(uhat);
    mesh_iterations += motion.extend(uhat);
    ++mesh_solves;
    state.set_mesh_displacement(uhat);
    // A flow cap's profile lives on the reference cap, which slides outward
    // with the wall: rescale it so that its flux through the moved cap stays Q(t).
    for (size_t k = 0; k < bc.flows.size(); ++k)
      state.scale_prescribed(prescribed[k],
                             -1.0 / measure_face(pm, bc.flows[k].face, uhat, state.prescribed_base(prescribed[k])).flow);
  };

  // The wall's velocity rows are symmetric unless a prestress or a face load acts on it.
  const bool symmetric_wall = prestress.empty() && wall_loads.loads.empty();
  fem::PetscKsp ksp = make_linear_solver(pm, settings.linear, lagrangian, symmetric_wall);
  Checkpoint checkpoint = scene_checkpoint(in, pm, time);
  checkpoint.add_lumped(outlets.lumped());
  // WSS on the moving wall (the fluid's side of the interface), TAWSS and
  // OSI over the last cycle, as the fluid scene's.
  WallShearOutput wss(pm, {"interface"}, materials.fluid.viscosity(),
                      last_cycle_start(problem, time.steps * time.dt));
  checkpoint.add_values("wall_shear", [&] { return wss.state(); }, [&](const auto& v) { wss.restore(v); });
  if (!in.restart) set_initial_fluid(state, pm, sm, problem);
  const ResumePoint start = in.restart ? checkpoint.read(state) : ResumePoint{};
  if (rank == 0) log_info(describe(problem, split, pm));

  // 4. Run.
  FsiRunSummary summary;
  static_cast<RunSummary&>(summary) = begin_run(mesh, pm, in.out_dir);  // the unsplit mesh's sizes
  summary.n_twins = split.n_twins;
  SolidResults results(in.out_dir + "/results", assembler, !fibers.empty(), {in.restart, start.time});
  name_output_files(summary, in.out_dir, results.writer().xdmf_file());
  FaceHistory history(summary.outlets_file, caps, in.restart ? start.time : -1);
  FsiHistory fsi_history(summary.fsi_file, in.restart ? start.time : -1, problem.slices);
  const std::vector<int> interface_nodes(interface.begin(), interface.end());
  auto measure = [&](double t, bool write) {
    FsiStepMeasure m = measure_state(pm, state, fluid, interface_nodes);
    m.time = t;
    for (const auto& cap : caps) m.net_inflow -= measure_face(pm, cap, state.u(), state.y()).flow;
    measure_wall_stress(assembler, pm, state, fluid, m);
    m.slice_area = slice_areas(pm, problem.slices, fluid, state.u());
    summary.measures.push_back(m);
    fsi_history.record(m, write, rank);
  };
  wss.open(in.out_dir + "/wall_shear", {in.restart, start.time});
  if (!in.restart) {
    results.write(0.0, state);
    history.record(pm, 0.0, state.u(), state.y());
    wss.sample(0.0, state.y(), state.u());
    wss.write(0.0);
  }
  measure(start.time, !in.restart);

  const nlohmann::json header = log_header(in, config, problem, summary, !fibers.empty(), !prestress.empty());
  RunLog log(summary.log_file, header, comm);
  if (block) log.set("wall_factor", symmetric_wall ? "mumps-cholesky" : "mumps-lu");
  if (in.restart) log.resume(start.step);
  TimeStepper stepper(assembler, state, time, settings.newton, settings.max_cutbacks, ksp);
  stepper.set_after_update(move_mesh);
  try {
    stepper.run(
        [&](const StepRecord& r) {
          summary.steps.push_back(r);
          log.add(r);
          measure(r.time, true);
          check_no_inversion(r, summary.measures.back());
          wss.sample(r.time, state.y(), state.u());
          if (r.step % time.output_every == 0 || r.step == time.steps) {
            results.write(r.time, state);
            history.record(pm, r.time, state.u(), state.y());
            wss.write(r.time);
          }
          if (checkpoint.due(r.step)) checkpoint.write({r.step, r.time, r.level}, state);
        },
        start);
  } catch (const NumericalError& e) {
    {
      const fem::FailureWatchdog alone("numerical error", e.what(), kExitNumerical);  // the log is collective
      log.write("failed", e.what(), assembler);
    }
    if (rank == 0) io::plot_outlets_csv(summary.outlets_file, in.out_dir + "/outlets.png", problem.plot_units);
    throw;
  }
  report_mesh_motion(log, motion, mesh_solves, mesh_iterations, block, rank);
  log.write("completed", "", assembler);
  wss.finish(in.out_dir + "/wall_shear_cycle.vtp");
  if (rank == 0) write_summaries(in.out_dir, problem, summary);
  return summary;
}

}  // namespace tunica::scene
