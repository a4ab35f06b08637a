#include "solver/solid_mode.hpp"

#include <nlohmann/json.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/atomic_output.hpp"
#include "core/config.hpp"
#include "core/error.hpp"
#include "core/progress.hpp"
#include "fem/quadrature.hpp"
#include "fem/solid_kernel.hpp"
#include "io/fiber_file.hpp"
#include "io/msh_reader.hpp"
#include "material/material_config.hpp"
#include "solver/boundary_conditions.hpp"
#include "solver/solid_output.hpp"
#include "solver/solver_settings.hpp"

namespace tunica::solver {

namespace fs = std::filesystem;

namespace {

bool is_number(const std::string& s) {
  char* end = nullptr;
  std::strtod(s.c_str(), &end);
  return !s.empty() && end && *end == '\0';
}

// The default linear solver: a direct solve (MUMPS LU), which works on the
// small meshes of the tests and benchmarks; any -ksp_/-pc_ option replaces it.
fem::PetscKsp make_linear_solver(MPI_Comm comm) {
  fem::PetscKsp ksp;
  TUNICA_PETSC(KSPCreate(comm, ksp.out()));
  TUNICA_PETSC(KSPSetType(ksp, KSPPREONLY));
  PC pc;
  TUNICA_PETSC(KSPGetPC(ksp, &pc));
  TUNICA_PETSC(PCSetType(pc, PCLU));
  TUNICA_PETSC(PCFactorSetMatSolverType(pc, MATSOLVERMUMPS));
  TUNICA_PETSC(KSPSetFromOptions(ksp));
  return ksp;
}

nlohmann::json step_json(const StepRecord& r) {
  nlohmann::json s = {{"step", r.step}, {"time", r.time}, {"substeps", r.substeps}, {"cutbacks", r.cutbacks}};
  for (const auto& n : r.newton) {
    nlohmann::json it = {{"iterations", n.iterations()}, {"linear_seconds", n.linear_seconds}};
    for (const auto& h : n.history) {
      it["residual"].push_back(h.residual);
      it["residual_v"].push_back(h.residual_v);
      it["residual_p"].push_back(h.residual_p);
    }
    for (size_t k = 0; k + 1 < n.history.size(); ++k) {
      it["linear_iterations"].push_back(n.history[k].linear_iterations);
      it["step_length"].push_back(n.history[k].step_length);
    }
    s["newton"].push_back(it);
  }
  return s;
}

}  // namespace

void add_default_petsc_options(const std::string& options, const std::string& file, const std::string& key) {
  std::istringstream in(options);
  std::vector<std::string> tokens;
  for (std::string t; in >> t;) tokens.push_back(t);
  for (size_t i = 0; i < tokens.size(); ++i) {
    const std::string& name = tokens[i];
    if (name.size() < 2 || name[0] != '-' || is_number(name))
      throw InputError(file, "key " + key, "expected PETSc options '-name [value] ...', got '" + name + "'");
    std::string value;
    if (i + 1 < tokens.size() && (tokens[i + 1][0] != '-' || is_number(tokens[i + 1]))) value = tokens[++i];
    PetscBool set;
    TUNICA_PETSC(PetscOptionsHasName(nullptr, nullptr, name.c_str(), &set));
    if (!set) TUNICA_PETSC(PetscOptionsSetValue(nullptr, name.c_str(), value.empty() ? nullptr : value.c_str()));
  }
}

SolidRunSummary run_solid(const SolidRunInputs& in, MPI_Comm comm) {
  // 1. Read and check every input; nothing is written before this is done.
  const CaseConfig config = CaseConfig::load(in.case_file, in.level);
  const material::Materials materials = material::read_materials(config.section("material"));
  if (!materials.wall)
    throw InputError(config.file(), "key material.wall", "missing: the solid scene needs the wall's material");
  const io::MshMesh mesh = io::read_msh(in.mesh_file, {{"wall"}, {}});
  std::vector<material::FiberPair> fibers;
  if (materials.wall->uses_fibers()) {
    if (in.fibers_file.empty())
      throw InputError(config.file(), "key material.wall.model",
                       "goh needs fibre directions: pass --fibers fibers.h5 (written by tunica-fiber)");
    fibers = io::read_fiber_file(in.fibers_file, mesh);
  }
  const std::vector<BoundaryCondition> bcs = read_boundary_conditions(config.section("boundary_conditions"), mesh);
  const TimeSettings time = read_time_settings(config.section("time"));
  const SolverSettings settings = read_solver_settings(config.section("solver"));
  add_default_petsc_options(settings.petsc_options, config.file(), "solver.petsc_options");
  if (in.out_dir.empty()) throw InputError("--out", "", "an output folder is needed");

  // 2. The discrete problem: partition, constraints, loads, kernels.
  int rank = 0;
  MPI_Comm_rank(comm, &rank);
  const fem::PartitionedMesh pm(mesh, comm);
  const fem::NodalConstraints constraints = build_constraints(bcs, mesh);
  const FaceLoads loads = build_face_loads(bcs);
  const fem::SolidKernel kernel(*materials.wall, settings.stabilization);
  std::vector<const fem::VolumeKernel*> kernels(mesh.region_names.size(), nullptr);
  kernels[size_t(mesh.region_index("wall"))] = &kernel;
  const fem::Assembler assembler(pm, kernels, loads.loads, constraints, fibers.empty() ? nullptr : fibers.data());
  UnifiedState state(assembler);
  fem::PetscKsp ksp = make_linear_solver(comm);
  std::vector<int> tets_per_rank(size_t(pm.n_ranks()));
  const int mine = int(pm.local_tets().size());
  MPI_Gather(&mine, 1, MPI_INT, tets_per_rank.data(), 1, MPI_INT, 0, comm);
  std::string split;
  for (int n : tets_per_rank) split += (split.empty() ? "" : "+") + std::to_string(n);
  if (rank == 0)
    log_info("solid: " + std::to_string(mesh.nodes.size()) + " nodes, " + std::to_string(mesh.tets.size()) +
             " tetrahedra on " + std::to_string(pm.n_ranks()) + " rank(s) (" + split + "), " +
             std::to_string(constraints.n_constrained()) +
             " constrained directions, " + materials.wall->isochoric().name() + " + " +
             materials.wall->volumetric().name() + (time.quasi_static ? ", quasi-static" : ", dynamic"));

  // 3. Run, writing each output step as it completes.
  SolidRunSummary summary;
  summary.n_nodes = long(mesh.nodes.size());
  summary.n_tets = long(mesh.tets.size());
  summary.n_ranks = pm.n_ranks();
  if (rank == 0) fs::create_directories(in.out_dir);
  MPI_Barrier(comm);
  SolidResults results(in.out_dir + "/results", assembler, !fibers.empty());
  summary.results_file = results.writer().xdmf_file();
  summary.log_file = in.out_dir + "/solver-log.json";
  results.write(0.0, state);

  nlohmann::json log = {{"scene", "solid"},
                        {"case", config.file()},
                        {"mesh", in.mesh_file},
                        {"nodes", summary.n_nodes},
                        {"tetrahedra", summary.n_tets},
                        {"ranks", summary.n_ranks},
                        {"tetrahedra_per_rank", tets_per_rank},
                        {"quasi_static", time.quasi_static},
                        {"dt", time.dt},
                        {"steps", nlohmann::json::array()}};
  const double start = MPI_Wtime();
  auto write_log = [&](const std::string& status, const std::string& error) {
    log["status"] = status;
    log["wall_seconds"] = MPI_Wtime() - start;
    // Work per rank summed, times as the slowest rank saw them.
    const auto& st = assembler.stats();
    long counts[4] = {st.tangent_assemblies, st.residual_assemblies, st.tangent_elements, st.residual_elements};
    long counts_sum[4];
    double secs[2] = {st.tangent_seconds, st.residual_seconds}, secs_max[2];
    MPI_Allreduce(counts, counts_sum, 4, MPI_LONG, MPI_SUM, comm);
    MPI_Allreduce(secs, secs_max, 2, MPI_DOUBLE, MPI_MAX, comm);
    double linear = 0;
    for (const auto& r : summary.steps)
      for (const auto& n : r.newton) linear += n.linear_seconds;
    log["assembly"] = {{"tangent_assemblies", st.tangent_assemblies},
                       {"residual_assemblies", st.residual_assemblies},
                       {"tangent_element_evaluations", counts_sum[2]},
                       {"residual_element_evaluations", counts_sum[3]},
                       {"quadrature_points_per_element", fem::kWallQuadraturePoints},
                       {"tangent_seconds", secs_max[0]},
                       {"residual_seconds", secs_max[1]}};
    log["linear_solve_seconds"] = linear;
    if (!error.empty()) log["error"] = error;
    if (rank != 0) return;
    OutputSet out;
    std::ofstream(out.add(summary.log_file)) << log.dump(1) << '\n';
    out.commit();
  };
  TimeStepper stepper(assembler, state, time, settings.newton, settings.max_cutbacks, ksp);
  try {
    stepper.run([&](const StepRecord& r) {
      summary.steps.push_back(r);
      log["steps"].push_back(step_json(r));
      if (r.step % time.output_every == 0 || r.step == time.steps) results.write(r.time, state);
    });
  } catch (const NumericalError& e) {
    write_log("failed", e.what());
    throw;
  }
  write_log("completed", "");
  return summary;
}

}  // namespace tunica::solver
