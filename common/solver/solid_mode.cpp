#include "solver/solid_mode.hpp"

#include <filesystem>

#include "core/atomic_output.hpp"
#include "core/config.hpp"
#include "core/error.hpp"
#include "core/progress.hpp"
#include "fem/quadrature.hpp"
#include "fem/solid_kernel.hpp"
#include "solver/face_history.hpp"
#include "io/fiber_file.hpp"
#include "io/prestress_file.hpp"
#include "io/msh_reader.hpp"
#include "material/material_config.hpp"
#include "solver/boundary_conditions.hpp"
#include "solver/checkpoint.hpp"
#include "solver/run_log.hpp"
#include "solver/solid_output.hpp"
#include "solver/solver_settings.hpp"

namespace tunica::solver {

namespace fs = std::filesystem;

std::vector<material::FiberPair> read_wall_fibers(const material::Materials& materials, const std::string& fibers_file,
                                                  const data::TetMesh& mesh, const std::string& case_file) {
  if (!materials.wall || !materials.wall->uses_fibers()) return {};
  if (fibers_file.empty())
    throw InputError(case_file, "key material.wall.model",
                     "goh needs fibre directions: pass --fibers fibers.h5 (written by tunica-fiber)");
  return io::read_fiber_file(fibers_file, mesh);
}

std::vector<Eigen::Matrix3d> read_wall_prestress(const std::string& prestress_file, const data::TetMesh& mesh) {
  if (prestress_file.empty()) return {};
  return io::read_prestress_file(prestress_file, mesh);
}

SolidRunSummary run_solid(const SolidRunInputs& in, MPI_Comm comm) {
  // 1. Read and check every input; nothing is written before this is done.
  const CaseConfig config = CaseConfig::load(in.case_file, in.level, in.variant);
  const material::Materials materials = material::read_materials(config.section("material"));
  if (!materials.wall)
    throw InputError(config.file(), "key material.wall", "missing: the solid scene needs the wall's material");
  const data::TetMesh mesh = io::read_msh(in.mesh_file, {{"wall"}, {}});
  const std::vector<material::FiberPair> fibers = read_wall_fibers(materials, in.fibers_file, mesh, config.file());
  const std::vector<Eigen::Matrix3d> prestress = read_wall_prestress(in.prestress_file, mesh);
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
  fem::Assembler assembler(pm, kernels, loads.loads, constraints, fibers.empty() ? nullptr : fibers.data());
  if (!prestress.empty()) assembler.set_prestress(prestress.data());
  UnifiedState state(assembler);
  fem::PetscKsp ksp = make_linear_solver(pm, settings.linear);
  Checkpoint checkpoint(in.out_dir + "/checkpoint.h5", pm, time.checkpoint_every, time.steps);
  const ResumePoint start = in.restart ? checkpoint.read(state) : ResumePoint{};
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

  // 3. Run, writing each output step as it completes (after a restart:
  // continuing the outputs of the run up to the checkpoint).
  SolidRunSummary summary = begin_run(mesh, pm, in.out_dir);
  SolidResults results(in.out_dir + "/results", assembler, !fibers.empty(), {in.restart, start.time});
  summary.results_file = results.writer().xdmf_file();
  summary.log_file = in.out_dir + "/solver-log.json";
  // Every named face's area (and flow, mean pressure) on the deformed wall.
  std::vector<std::string> face_names;
  for (const auto& [name, triangles] : mesh.faces) face_names.push_back(name);
  FaceHistory faces(in.out_dir + "/faces.csv", face_names, in.restart ? start.time : -1);
  auto write_outputs = [&](double t) {
    results.write(t, state);
    faces.record(pm, t, state.u(), state.y());
  };
  if (!in.restart) write_outputs(0.0);

  nlohmann::json header = {{"scene", "solid"},
              {"mesh", in.mesh_file},
              {"nodes", summary.n_nodes},
              {"tetrahedra", summary.n_tets},
              {"ranks", summary.n_ranks},
              {"tetrahedra_per_rank", tets_per_rank},
              {"quasi_static", time.quasi_static},
              {"dt", time.dt},
              {"physics",
               {{"regions", {{"wall", materials.wall->isochoric().name() + " + " + materials.wall->volumetric().name()}}},
                {"mesh_motion", false},
                {"fibres", !fibers.empty()},
                {"prestress", !prestress.empty()},
                {"inertia", !time.quasi_static}}}};
  header.update(case_json(config));
  RunLog log(summary.log_file, header, comm);
  if (in.restart) log.resume(start.step);
  TimeStepper stepper(assembler, state, time, settings.newton, settings.max_cutbacks, ksp);
  try {
    stepper.run(
        [&](const StepRecord& r) {
          summary.steps.push_back(r);
          log.add(r);
          if (r.step % time.output_every == 0 || r.step == time.steps) write_outputs(r.time);
          if (checkpoint.due(r.step)) checkpoint.write({r.step, r.time, r.level}, state);
        },
        start);
  } catch (const NumericalError& e) {
    log.write("failed", e.what(), assembler);
    throw;
  }
  log.write("completed", "", assembler);
  return summary;
}

}  // namespace tunica::solver
