#include "scene/prestress_scene.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "core/atomic_output.hpp"
#include "core/config.hpp"
#include "core/error.hpp"
#include "core/progress.hpp"
#include "fem/interface_split.hpp"
#include "fem/quadrature.hpp"
#include "fem/face_kernels.hpp"
#include "fem/solid_kernel.hpp"
#include "io/msh_reader.hpp"
#include "io/prestress_file.hpp"
#include "io/vtk_io.hpp"
#include "io/xdmf.hpp"
#include "material/material_config.hpp"
#include "solver/boundary_conditions.hpp"
#include "solver/checkpoint.hpp"
#include "solver/run_log.hpp"
#include "solver/wall_fields.hpp"
#include "solver/solver_settings.hpp"
#include "solver/time_stepper.hpp"

namespace tunica::scene {

using namespace tunica::solver;  // the library a scene composes

namespace {

struct PrestressSettings {
  double pressure = 0, tolerance = 1e-6, dt = 0.1, relaxation = 1;
  int max_iterations = 30;
  double checkpoint_interval = 300;  ///< s of wall time between checkpoints (0: none)
};

PrestressSettings read_prestress_settings(const ConfigNode& n, bool from_flow) {
  if (!n.defined() && !from_flow)
    throw InputError(n.file(), "key prestress", "missing (prestress: {pressure: 80 mmHg}, the lumen's load)");
  // `flow` (the rigid-wall flow's settings) is the pipeline's, read by the fluid scene.
  n.allow_only({"pressure", "tolerance", "max_iterations", "dt", "relaxation", "checkpoint_interval", "flow"});
  PrestressSettings s;
  if (n.has("pressure") == from_flow)
    throw InputError(n.file(), "key " + n.key_path("pressure"),
                     from_flow ? "--flow gives the lumen's pressure: leave prestress.pressure out"
                               : "missing (the lumen's diastolic pressure, or --flow with a rigid-wall flow)");
  s.pressure = from_flow ? 1.0 : checked(n, "pressure", n.quantity("pressure", Dimension::kPressure), kPositive, " dyn/cm^2");
  s.tolerance = checked(n, "tolerance", n.quantity("tolerance", Dimension::kLength, s.tolerance), kPositive, " cm");
  s.dt = checked(n, "dt", n.quantity("dt", Dimension::kTime, s.dt), kPositive, " s");
  s.max_iterations = int(at_least(n, "max_iterations", n.integer("max_iterations", s.max_iterations), 1));
  s.relaxation = checked(n, "relaxation", n.number("relaxation", s.relaxation), {0, 1, true, false, "in (0, 1]"});
  s.checkpoint_interval = checked(
      n, "checkpoint_interval", n.quantity("checkpoint_interval", Dimension::kTime, s.checkpoint_interval), kNonNegative, " s");
  return s;
}

// The wall's constraints and supports of boundary_conditions, without its
// pressure loads (the lumen's takes their place).
std::vector<BoundaryCondition> without_pressure_loads(std::vector<BoundaryCondition> bcs) {
  bcs.erase(std::remove_if(bcs.begin(), bcs.end(),
                           [](const BoundaryCondition& b) { return b.type == BoundaryType::kPressure; }),
            bcs.end());
  return bcs;
}

// The load of a rigid-wall flow on the wall: the consistent traction the
// fluid scene writes at its end (wall_traction.vtp beside its results.xdmf,
// scene/fluid_scene.cpp: the nodal forces of its momentum residual at the
// no-slip rows, as a P1 traction), at the interface nodes of `wall` (the
// wall region of `mesh_file`; the flow ran on its fluid region), 3 per node
// of `wall`, 0 elsewhere; nodes matched by their ids in the file.
std::vector<double> flow_traction(const std::string& xdmf, const std::string& mesh_file, const data::TetMesh& wall) {
  const std::string file = (std::filesystem::path(xdmf).parent_path() / "wall_traction.vtp").string();
  if (!std::filesystem::exists(file))
    throw InputError(xdmf, "", "no wall_traction.vtp beside it: the flow's traction on the wall (tunica-solve "
                               "--scene fluid writes it at the end of its run)");
  const data::PolyData p = io::read_vtp(file);
  const auto t = p.point_data.find("traction"), id = p.point_data.find("mesh_node");
  if (t == p.point_data.end() || id == p.point_data.end() || t->second.components != 3 ||
      t->second.values.size() != 3 * id->second.values.size())
    throw InputError(file, "", "expected point arrays traction (3 components) and mesh_node");
  const data::TetMesh fluid = io::read_msh(mesh_file, {{"fluid"}, {}});
  std::vector<int> wall_index(size_t(wall.n_original_nodes), -1);
  for (size_t v = 0; v < wall.nodes.size(); ++v) wall_index[size_t(wall.original_node[v])] = int(v);
  std::vector<char> on_interface(wall.nodes.size(), 0);
  for (const auto& tri : wall.faces.at("interface"))
    for (int v : tri) on_interface[size_t(v)] = 1;
  std::vector<double> traction(3 * wall.nodes.size(), 0.0);
  std::vector<char> given(wall.nodes.size(), 0);
  for (size_t j = 0; j < id->second.values.size(); ++j) {
    const double f = id->second.values[j];
    if (!(f >= 0 && f < double(fluid.nodes.size())))
      throw InputError(file, "mesh_node " + std::to_string(j),
                       "not a node of the fluid region of " + mesh_file + ": the flow was computed on another mesh");
    const int w = wall_index[size_t(fluid.original_node[size_t(f)])];
    if (w < 0 || !on_interface[size_t(w)]) continue;  // a wall of the flow that is not the interface
    for (int c = 0; c < 3; ++c) traction[3 * size_t(w) + size_t(c)] = t->second.values[3 * j + size_t(c)];
    given[size_t(w)] = 1;
  }
  for (size_t v = 0; v < wall.nodes.size(); ++v)
    if (on_interface[v] && !given[v])
      throw InputError(file, "", "interface node " + std::to_string(wall.original_node[v] + 1) +
                                     " has no traction: the flow's walls (fluid.walls) must include the interface");
  return traction;
}

std::string history(const std::vector<PrestressIteration>& its) {
  std::string s;
  for (size_t m = 0; m < its.size(); ++m) {
    char buf[48];
    std::snprintf(buf, sizeof buf, "%s%.3e", m ? ", " : "", its[m].displacement);
    s += buf;
  }
  return s;
}

// What is left at the rate of the last two iterations (Algorithm 3
// converges linearly: |u| falls by about the same factor each time):
// "; about 9 more (25 s)", or "" while no rate is known.
std::string iterations_left(const std::vector<PrestressIteration>& its, double tolerance) {
  if (its.size() < 2) return "";
  const double u = its.back().displacement, rate = u / its[its.size() - 2].displacement;
  if (!(u > tolerance) || !(rate > 0 && rate < 1)) return "";
  const double more = std::ceil(std::log(tolerance / u) / std::log(rate));
  double seconds = 0;
  for (const auto& it : its) seconds += it.seconds;
  return "; about " + std::to_string(long(more)) + " more (" + format_seconds(more * seconds / double(its.size())) +
         ") at this rate";
}

// The prestress problem: every input read and checked; nothing is written
// before this is done.
struct PrestressProblem {
  material::Materials materials;
  PrestressSettings ps;
  data::TetMesh mesh;  ///< the wall alone (a layered wall's split, fem/interface_split.hpp)
  std::vector<int> velocity_node;  ///< per node of `mesh`: itself, or a pressure twin's original
  std::vector<material::FiberPair> fibers;
  std::vector<BoundaryCondition> bcs;  ///< the wall's faces, without pressure loads
  std::vector<double> flow_traction;  ///< the flow's wall traction, from --flow (empty: prestress.pressure)
  SolverSettings settings;
};

PrestressProblem read_prestress_problem(const PrestressInputs& in, const CaseConfig& config) {
  PrestressProblem p;
  p.materials = material::read_materials_with_wall(config.section("material"), "the prestress");
  p.ps = read_prestress_settings(config.section("prestress"), !in.flow_file.empty());
  p.mesh = io::read_msh(in.mesh_file, {{"wall"}, {}});
  if (!p.mesh.faces.count("interface"))
    throw InputError(in.mesh_file, "physical surface interface", "missing: the lumen's pressure loads it");
  p.fibers = read_wall_fibers(p.materials, in.fibers_file, p.mesh, config.file());
  wall_laws(p.materials.wall.get(), p.materials.wall_layers, p.mesh, config.file());  // the layers' laws match
  p.bcs = without_pressure_loads(read_boundary_conditions(config.section("boundary_conditions"), p.mesh));
  if (!in.flow_file.empty()) p.flow_traction = flow_traction(in.flow_file, in.mesh_file, p.mesh);
  // A layered wall's pressure is discontinuous across its layer interfaces;
  // the twins (appended) are off the lumen, so carry no flow traction.
  fem::InterfaceSplit split = fem::split_layer_pressure(fem::unsplit(p.mesh));
  p.mesh = std::move(split.mesh);
  p.velocity_node = std::move(split.velocity_node);
  if (!p.flow_traction.empty()) p.flow_traction.resize(3 * p.mesh.nodes.size(), 0.0);
  p.settings = read_solver_settings(config.section("solver"));
  add_default_petsc_options(p.settings.petsc_options, config.file(), "solver.petsc_options");
  if (in.out_file.empty()) throw InputError("--out", "", "an output file (prestress.h5) is needed");
  return p;
}

// sigma0 of every tetrahedron: each rank holds its own tetrahedra's (the
// others zero), so the sum over the ranks.
std::vector<Eigen::Matrix3d> summed(const std::vector<Eigen::Matrix3d>& sigma0, MPI_Comm comm) {
  std::vector<double> flat(sigma0.size() * 9);
  for (size_t i = 0; i < sigma0.size(); ++i) {
    Eigen::Map<Eigen::Matrix3d> entry(&flat[9 * i]);
    entry = sigma0[i];
  }
  MPI_Allreduce(MPI_IN_PLACE, flat.data(), int(flat.size()), MPI_DOUBLE, MPI_SUM, comm);
  std::vector<Eigen::Matrix3d> all(sigma0.size());
  for (size_t i = 0; i < all.size(); ++i) all[i] = Eigen::Map<const Eigen::Matrix3d>(&flat[9 * i]);
  return all;
}

// Algorithm 3's state between iterations, for a killed run: sigma0 so far
// in <stem>-checkpoint-<n>.h5 (as prestress.h5, after n iterations) and the
// iterations done with the run's inputs digest and that file's name in
// <stem>-checkpoint.json, every checkpoint_interval
// of wall time (rank 0's clock decides). Each iteration starts from rest
// with sigma0 alone, so a run resumed from one repeats the uninterrupted one.
class PrestressCheckpoint {
 public:
  PrestressCheckpoint(const PrestressInputs& in, const data::TetMesh& mesh, double interval, MPI_Comm comm)
      : mesh_(mesh), clock_(interval), inputs_(in.inputs_digest), comm_(comm) {
    stem_ = std::filesystem::path(in.out_file).replace_extension("").string();
    marks_ = stem_ + "-checkpoint.json";
  }

  // --resume: sigma0 (this rank's tetrahedra, `own` visits them) and the
  // iterations done, if the marks are of these inputs; else the checkpoint goes.
  bool resume(const fem::Assembler& own, std::vector<Eigen::Matrix3d>& sigma0, PrestressSummary& summary) {
    std::ifstream in(marks_);
    const nlohmann::json marks = in ? nlohmann::json::parse(in, nullptr, false) : nlohmann::json();
    MPI_Barrier(comm_);  // every rank has read before rank 0 may remove
    const std::string h5 = marks.is_object() ? sibling(marks.value("checkpoint", "")) : "";
    if (!marks.is_object() || marks.value("inputs", "") != inputs_ || h5.empty() || !std::filesystem::exists(h5)) {
      remove();
      return false;
    }
    const std::vector<Eigen::Matrix3d> all = io::read_prestress_file(h5, mesh_);
    constexpr int nq = fem::kWallQuadraturePoints;
    UnifiedState rest(own);
    own.visit_elements(rest.u(), rest.y(), rest.ydot(), [&](int tet, const fem::ElementState&, const fem::VolumeKernel&) {
      for (int q = 0; q < nq; ++q) sigma0[size_t(tet) * nq + size_t(q)] = all[size_t(tet) * nq + size_t(q)];
    });
    for (const auto& it : marks.at("iterations"))
      summary.iterations.push_back({it.at(0).get<double>(), it.at(1).get<int>(), it.at(2).get<double>()});
    return true;
  }

  // Collective: after an iteration, when the interval has passed. sigma0
  // goes to a file named by the iteration count, then the marks naming it,
  // then the previous file: a kill at any point leaves marks that name a
  // whole sigma0 of their own iteration count.
  void maybe_write(const std::vector<Eigen::Matrix3d>& sigma0, const PrestressSummary& summary) {
    if (!clock_.passed(comm_)) return;
    const std::vector<Eigen::Matrix3d> all = summed(sigma0, comm_);
    if (rank() == 0) {
      const std::string h5 = stem_ + "-checkpoint-" + std::to_string(summary.iterations.size()) + ".h5";
      nlohmann::json marks = {{"inputs", inputs_},
                              {"checkpoint", std::filesystem::path(h5).filename().string()},
                              {"iterations", nlohmann::json::array()}};
      for (const PrestressIteration& it : summary.iterations)
        marks["iterations"].push_back({it.displacement, it.newton_iterations, it.seconds});
      io::write_prestress_file(h5, io::wall_mesh_signature(mesh_), all);  // whole or not at all
      OutputSet out;
      write_text_file(out.add(marks_), marks.dump(1) + "\n");
      out.commit();
      remove_files_but(h5);
    }
    MPI_Barrier(comm_);
    clock_.restart();
  }

  // The run is done: its checkpoint goes.
  void remove() const {
    if (rank() != 0) return;
    remove_files_but("");
    std::error_code ec;
    std::filesystem::remove(marks_, ec);
  }

 private:
  int rank() const {
    int r = 0;
    MPI_Comm_rank(comm_, &r);
    return r;
  }
  // A file named in the marks, in the folder of the output.
  std::string sibling(const std::string& name) const {
    if (name.empty() || name.find('/') != std::string::npos) return "";
    return (std::filesystem::path(stem_).parent_path() / name).string();
  }
  // Every <stem>-checkpoint-<n>.h5 but `keep`.
  void remove_files_but(const std::string& keep) const {
    const std::filesystem::path stem(stem_);
    const std::filesystem::path folder = stem.parent_path().empty() ? "." : stem.parent_path();
    const std::string prefix = stem.filename().string() + "-checkpoint-";
    std::error_code ec;
    for (const auto& e : std::filesystem::directory_iterator(folder, ec)) {
      const std::string name = e.path().filename().string();
      if (name.rfind(prefix, 0) == 0 && e.path().extension() == ".h5" &&
          !(std::filesystem::exists(keep) && std::filesystem::equivalent(e.path(), keep, ec)))
        std::filesystem::remove(e.path(), ec);
    }
  }
  const data::TetMesh& mesh_;
  CheckpointClock clock_;  // since the last write
  std::string inputs_, stem_, marks_;
  MPI_Comm comm_;
};

// Algorithm 3: from rest at the reference geometry, one load step; sigma0
// += relaxation x the stress it leaves; until |u|_inf <= tolerance. Goes on
// from the iterations `summary` holds (a resumed run).
PrestressSummary algorithm3(const PrestressSettings& ps, const fem::Assembler& assembler,
                            const fem::SolidKernel& kernel, const SolverSettings& settings, fem::PetscKsp& ksp,
                            std::vector<Eigen::Matrix3d>& sigma0, int rank, PrestressSummary summary,
                            PrestressCheckpoint& checkpoint) {
  constexpr int nq = fem::kWallQuadraturePoints;
  TimeSettings step;
  step.dt = ps.dt;
  step.steps = 1;
  step.scheme = backward_euler();  // Algorithm 3 (formulation.md 7.1: the prestress driver's default)
  for (int m = int(summary.iterations.size()); m < ps.max_iterations && !summary.converged; ++m) {
    const auto t0 = std::chrono::steady_clock::now();
    UnifiedState state(assembler);  // from rest at the reference geometry
    TimeStepper stepper(assembler, state, step, settings.newton, settings.max_cutbacks, ksp);
    PrestressIteration it;
    try {
      stepper.run([&](const StepRecord& r) {
        for (const NewtonReport& n : r.newton) it.newton_iterations += n.iterations();
      });
    } catch (const NumericalError& e) {
      throw NumericalError("prestress iteration " + std::to_string(m + 1), e.residual(), e.what(),
                           "|u|_inf of the iterations before: " + history(summary.iterations));
    }
    assembler.visit_elements(state.u(), state.y(), state.ydot(),
                             [&](int tet, const fem::ElementState& s, const fem::VolumeKernel&) {
                               Eigen::Matrix3d sigma[nq];
                               kernel.quadrature_stress(s, sigma);
                               for (int q = 0; q < nq; ++q) sigma0[size_t(tet) * nq + size_t(q)] += ps.relaxation * sigma[q];
                             });
    VecNorm(state.u(), NORM_INFINITY, &it.displacement);
    it.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    summary.iterations.push_back(it);
    summary.converged = it.displacement <= ps.tolerance;
    if (rank == 0) {
      char buf[160];
      std::snprintf(buf, sizeof buf, "prestress iteration %d: |u|_inf %.3e cm, %d Newton iterations, %.1f s", m + 1,
                    it.displacement, it.newton_iterations, it.seconds);
      log_info(buf + iterations_left(summary.iterations, ps.tolerance));
    }
    if (!summary.converged) checkpoint.maybe_write(sigma0, summary);
  }
  if (!summary.converged) {
    char tol[32];
    std::snprintf(tol, sizeof tol, "%.3g", ps.tolerance);
    throw NumericalError("prestress iteration " + std::to_string(ps.max_iterations), summary.iterations.back().displacement,
                         std::string("the wall still moves by more than the tolerance ") + tol +
                             " cm after prestress.max_iterations; |u|_inf: " + history(summary.iterations),
                         "raise prestress.max_iterations (the iteration slows where the prestress's geometric "
                         "stiffness rivals the wall's), or check that the wall's constraints leave no rigid motion");
  }
  return summary;
}

// prestress.h5 (wall tetrahedra in mesh order: the mesh was read wall only)
// and its log, sigma0 summed over the ranks (each holds its own tetrahedra's).
void write_prestress(const PrestressInputs& in, const CaseConfig& config, const PrestressProblem& p, int n_ranks,
                     std::vector<Eigen::Matrix3d>& sigma0, PrestressSummary& summary, MPI_Comm comm) {
  sigma0 = summed(sigma0, comm);
  summary.log_file = std::filesystem::path(in.out_file).replace_extension("").string() + "-log.json";
  int rank = 0;
  MPI_Comm_rank(comm, &rank);
  if (rank == 0) {
    const PrestressSettings& ps = p.ps;
    nlohmann::json log = {{"tool", "tunica-prestress"},
                          {"mesh", in.mesh_file},
                          {"wall_tetrahedra", p.mesh.tets.size()},
                          {"ranks", n_ranks},
                          {"pressure", in.flow_file.empty() ? nlohmann::json(ps.pressure) : nlohmann::json(nullptr)},
                          {"flow", in.flow_file},
                          {"tolerance", ps.tolerance},
                          {"dt", ps.dt},
                          {"relaxation", ps.relaxation},
                          {"converged", summary.converged},
                          {"iterations", nlohmann::json::array()}};
    for (const PrestressIteration& it : summary.iterations)
      log["iterations"].push_back(
          {{"displacement_inf", it.displacement}, {"newton_iterations", it.newton_iterations}, {"seconds", it.seconds}});
    log.update(case_json(config));
    OutputSet out;
    write_text_file(out.add(summary.log_file), log.dump(2) + "\n");
    io::write_prestress_file(in.out_file, io::wall_mesh_signature(p.mesh), sigma0);
    out.commit();
  }
  MPI_Barrier(comm);
}

}  // namespace

PrestressSummary run_prestress(const PrestressInputs& in, MPI_Comm comm) {
  // 1. Read and check every input.
  const CaseConfig config = CaseConfig::load(in.case_file, in.level, in.variant);
  const PrestressProblem problem = read_prestress_problem(in, config);
  const data::TetMesh& mesh = problem.mesh;
  const PrestressSettings& ps = problem.ps;

  // 2. The wall alone, as the solid scene, with sigma0 in its stress.
  int rank = 0;
  MPI_Comm_rank(comm, &rank);
  const fem::PartitionedMesh pm(mesh, comm, problem.velocity_node);
  fem::NodalConstraints constraints(int(mesh.nodes.size()));
  fem::constrain_at_velocity_nodes(build_constraints(problem.bcs, mesh), problem.velocity_node, constraints);
  const FaceLoads loads = build_face_loads(problem.bcs);
  const fem::FollowerPressure lumen_pressure(in.flow_file.empty() ? ps.pressure : 0.0, fem::ramp(0, false));
  const fem::NodalTraction flow_load(problem.flow_traction);
  std::vector<fem::FaceLoad> face_loads = loads.loads;
  face_loads.push_back({"interface", in.flow_file.empty() ? static_cast<const fem::FaceKernel*>(&lumen_pressure)
                                                           : static_cast<const fem::FaceKernel*>(&flow_load)});
  const fem::SolidKernel kernel(wall_laws(problem.materials.wall.get(), problem.materials.wall_layers, mesh, in.case_file),
                                problem.settings.stabilization);
  std::vector<const fem::VolumeKernel*> kernels(mesh.region_names.size(), nullptr);
  kernels[size_t(mesh.region_index("wall"))] = &kernel;
  fem::Assembler assembler(pm, kernels, face_loads, constraints, problem.fibers.empty() ? nullptr : problem.fibers.data());
  // sigma0 of this rank's tetrahedra (the others stay zero here; summed over
  // the ranks for the file).
  std::vector<Eigen::Matrix3d> sigma0(mesh.tets.size() * fem::kWallQuadraturePoints, Eigen::Matrix3d::Zero());
  assembler.set_prestress(sigma0.data());
  fem::PetscKsp ksp = make_linear_solver(pm, problem.settings.linear);
  if (rank == 0) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.6g dyn/cm^2", ps.pressure);
    log_info("prestress: " + std::to_string(mesh.nodes.size()) + " nodes, " + std::to_string(mesh.tets.size()) +
             " wall tetrahedra, lumen pressure " + (in.flow_file.empty() ? std::string(buf) : "of the flow " + in.flow_file));
  }

  // 3. Algorithm 3 (from its checkpoint with --resume), 4. the file.
  PrestressCheckpoint checkpoint(in, mesh, ps.checkpoint_interval, comm);
  PrestressSummary resumed;
  if (in.resume && checkpoint.resume(assembler, sigma0, resumed) && rank == 0)
    log_info("resuming an interrupted prestress after its iteration " + std::to_string(resumed.iterations.size()));
  PrestressSummary summary =
      algorithm3(ps, assembler, kernel, problem.settings, ksp, sigma0, rank, std::move(resumed), checkpoint);
  write_prestress(in, config, problem, pm.n_ranks(), sigma0, summary, comm);
  checkpoint.remove();
  return summary;
}

}  // namespace tunica::scene
