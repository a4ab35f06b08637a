// solver-log.json of tunica-solve (docs/solver.md "Outputs"), for every
// scene: the header the scene gives (case, mesh, sizes, ...), per nominal
// step its Newton and linear iterations, residual histories and times, and
// at the end the status, the assembly work and the linear-solve time. After
// a restart the steps of the previous log up to the checkpoint are kept and
// the restart is listed under "restarts".
#pragma once
#include <mpi.h>

#include <nlohmann/json.hpp>

#include <string>

#include "core/config.hpp"
#include "fem/assembly.hpp"
#include "solver/time_stepper.hpp"

namespace tunica::solver {

/// One step: {step, time, substeps, cutbacks, seconds, newton_iterations,
/// linear_iterations (sums), newton: [{iterations, residual[], residual_v[],
/// residual_p[], linear_iterations[], step_length[], linear_seconds}]};
/// with a nested preconditioner also inner_linear_iterations (sum, per iteration).
nlohmann::json step_json(const StepRecord& r);

/// What the log says of the case: {case, variant (if any), material: the
/// section as read, after the variant, values as written in case.yaml}.
nlohmann::json case_json(const CaseConfig& config);

class RunLog {
 public:
  RunLog(std::string file, nlohmann::json header, MPI_Comm comm);
  /// Keeps the previous log's steps <= step (if that log exists).
  void resume(int step);
  void add(const StepRecord& r);
  /// A top-level entry of the log (written with the next write()).
  void set(const std::string& key, nlohmann::json value) { log_[key] = std::move(value); }
  /// Collective: sums the assembler's work over the ranks (times: the
  /// slowest rank's) and records the peak resident memory of the largest
  /// rank (`peak_memory_mb`, getrusage); rank 0 writes the file atomically.
  void write(const std::string& status, const std::string& error, const fem::Assembler& assembler);
  const std::string& file() const { return file_; }

 private:
  std::string file_;
  nlohmann::json log_;
  MPI_Comm comm_;
  double start_ = 0, linear_seconds_ = 0;
};

}  // namespace tunica::solver
