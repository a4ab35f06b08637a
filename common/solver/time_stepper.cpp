#include "solver/time_stepper.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <optional>
#include <sstream>

#include "core/error.hpp"
#include "core/progress.hpp"

namespace tunica::solver {

RunSummary begin_run(const data::TetMesh& mesh, const fem::PartitionedMesh& pm, const std::string& out_dir) {
  RunSummary s;
  s.n_nodes = long(mesh.nodes.size());
  s.n_tets = long(mesh.tets.size());
  s.n_ranks = pm.n_ranks();
  if (pm.rank() == 0) std::filesystem::create_directories(out_dir);
  MPI_Barrier(pm.comm());
  return s;
}

void UnifiedProblem::begin_step(const GenAlpha& g, double t, double dt) {
  c_ = {g.alpha_m, g.delta(dt), state_.lagrangian() ? g.delta_u(dt) : 0.0, inertia_, dt};
  stage_time_ = t + g.alpha_f * dt;  // t_{n+af}
  state_.predict(g, dt, t + dt);
  if (after_update_) after_update_();
}

void UnifiedProblem::update(Vec x, double scale) {
  state_.correct(x, scale);
  if (after_update_) after_update_();
}

// |ydot_{n+1}|, plus, where nodes move, the rate that would move the mesh
// by its own size: a Jacobian-free difference of the residual then moves
// the nodes by sqrt(eps) of their coordinates, not by less than their
// round-off (the geometric terms would be noise).
double UnifiedProblem::iterate_norm() const {
  PetscReal n;
  TUNICA_PETSC(VecNorm(state_.ydot_next(), NORM_2, &n));
  if (!state_.lagrangian() || !(c_.delta_u > 0)) return n;
  if (coordinate_norm_ < 0) {
    const fem::PartitionedMesh& pm = assembler_.mesh();
    double local = 0;
    for (int node : pm.owned_nodes()) local += pm.mesh().nodes[size_t(node)].squaredNorm();
    double all = 0;
    MPI_Allreduce(&local, &all, 1, MPI_DOUBLE, MPI_SUM, pm.comm());
    coordinate_norm_ = std::sqrt(all);
  }
  return n + coordinate_norm_ / c_.delta_u;  // delta_u: d(u_{n+af}) / d(ydot_{n+1})
}

bool UnifiedProblem::assemble(Vec R, Mat K) {
  return assembler_.assemble(state_.u_stage(), state_.y_stage(), state_.ydot_stage(), c_, stage_time_, R, K);
}

std::string describe(const NewtonReport& r) {
  std::ostringstream s;
  s << r.iterations() << " Newton iterations, residual";
  char buf[64];
  for (const auto& h : r.history) {
    std::snprintf(buf, sizeof buf, " %.3e", h.residual);
    s << buf;
  }
  s << "; linear iterations";
  for (size_t k = 0; k + 1 < r.history.size(); ++k) s << ' ' << r.history[k].linear_iterations;
  if (!r.converged) s << " (" << r.failure << ")";
  return s.str();
}

namespace {

// A failure on one rank alone, for the tests of fem/rank_failure.hpp:
// TUNICA_INJECT_FAULT=<rank>:<step> throws at the start of that step there.
void inject_fault(int rank, int step) {
  static const char* spec = std::getenv("TUNICA_INJECT_FAULT");
  int r = -1, k = -1;
  if (spec && std::sscanf(spec, "%d:%d", &r, &k) == 2 && r == rank && k == step)
    throw NumericalError("step " + std::to_string(step), NAN,
                         "a fault injected on rank " + std::to_string(rank) + " (TUNICA_INJECT_FAULT)");
}

}  // namespace

std::string progress_line(int step, int steps, double t, double wall, int done, int to_do, double period,
                          double dt) {
  const double left = Progress::eta(wall, done, to_do);
  const bool cycles = period > 0 && dt > 0;
  char buf[128];
  std::snprintf(buf, sizeof buf, "step %d/%d t = %.6g s, ", step, steps, t);
  if (cycles) {  // the cycle t lies in (a step ending a cycle belongs to it)
    const int cycle = int(std::ceil(t / period - 1e-9)), of = int(std::ceil(steps * dt / period - 1e-9));
    std::snprintf(buf, sizeof buf, "step %d/%d t = %.6g s (cycle %d/%d), ", step, steps, t, std::max(cycle, 1), of);
  }
  std::string line = buf + format_seconds(wall) + " elapsed, " + (left >= 0 ? format_seconds(left) : std::string("?")) + " left";
  if (cycles && done > 0) line += ", " + format_seconds(wall / done * period / dt) + " a cycle";
  return line;
}

TimeStepper::TimeStepper(const fem::Assembler& assembler, UnifiedState& state, TimeSettings time,
                         NewtonSettings newton, int max_cutbacks, KSP ksp)
    : assembler_(assembler), state_(state), time_(time), newton_(newton), max_cutbacks_(max_cutbacks), ksp_(ksp) {
  R_ = assembler.create_vector();
  x_ = assembler.create_vector();
  K_ = assembler.create_matrix();
}

void TimeStepper::run(const std::function<void(const StepRecord&)>& on_step, const ResumePoint& from) {
  UnifiedProblem problem(assembler_, state_, !time_.quasi_static);
  problem.set_after_update(after_update_);
  NewtonSolver newton(newton_, ksp_, R_, K_, x_);
  const bool root = assembler_.mesh().rank() == 0;  // logs once, not per rank
  auto log = [root](const std::string& m) {
    if (root) log_info(m);
  };
  std::optional<Progress> progress;  // its last line; the step lines below say the rest
  if (root)
    progress.emplace(time_.quasi_static ? "load steps" : "time steps", std::max(time_.steps - from.step, 0), false);
  const double run_start = MPI_Wtime();
  double t = from.time;
  int level = from.level;  // current sub-step = dt / 2^level
  for (int n = from.step; n < time_.steps; ++n) {
    inject_fault(assembler_.mesh().rank(), n + 1);
    StepRecord record;
    record.step = n + 1;
    const double start = MPI_Wtime();
    const double t_end = (n + 1) * time_.dt;
    std::vector<NewtonReport> failures;
    while (t_end - t > 1e-12 * time_.dt) {
      const double dt = std::min(std::ldexp(time_.dt, -level), t_end - t);
      problem.begin_step(time_.scheme, t, dt);
      NewtonReport report = newton.solve(problem);
      if (report.converged) {
        state_.accept();
        t += dt;
        record.newton.push_back(report);
        ++record.substeps;
        if (level > 0 && report.iterations() <= newton_.max_iterations / 2) --level;  // grow back
        continue;
      }
      failures.push_back(report);
      if (level == max_cutbacks_) {
        std::ostringstream what, history;
        what << "Newton did not converge with the step cut " << level << " times to dt = " << dt;
        for (const auto& f : failures) history << "\n  " << describe(f);
        char step[96];
        std::snprintf(step, sizeof step, "step %d (t = %g to %g)", n + 1, t, t + dt);
        throw NumericalError(step, report.final_residual(), what.str() + ":" + history.str() + "\n",
                             time_.quasi_static
                                 ? "smaller load steps (time.steps), a slower ramp, or check the constraints "
                                   "(a free rigid-body motion makes the tangent singular)"
                                 : "a smaller time step (time.dt), a slower load ramp, or check the constraints");
      }
      ++level;
      ++record.cutbacks;
      log("step " + std::to_string(n + 1) + ": " + describe(report) + "; cutting the step to dt = " +
               std::to_string(std::ldexp(time_.dt, -level)));
    }
    record.time = t;
    record.level = level;
    record.seconds = MPI_Wtime() - start;
    const std::string line = progress_line(n + 1, time_.steps, t, MPI_Wtime() - run_start, n + 1 - from.step,
                                           time_.steps - from.step, time_.period, time_.dt);
    // The step's line (one per attempt): in place on a terminal.
    if (root)
      for (const auto& r : record.newton) log_status(line + ": " + describe(r));
    on_step(record);
    if (progress) progress->step();
  }
  if (progress) progress->done();
}

}  // namespace tunica::solver
