#include "solver/run_log.hpp"

#include <sys/resource.h>

#include <filesystem>
#include <fstream>

#include "core/atomic_output.hpp"
#include "fem/quadrature.hpp"

namespace tunica::solver {

namespace {

nlohmann::json yaml_json(const YAML::Node& n) {
  if (n.IsMap()) {
    nlohmann::json j = nlohmann::json::object();
    for (const auto& kv : n) j[kv.first.Scalar()] = yaml_json(kv.second);
    return j;
  }
  if (n.IsSequence()) {
    nlohmann::json j = nlohmann::json::array();
    for (const auto& e : n) j.push_back(yaml_json(e));
    return j;
  }
  return n.IsScalar() ? nlohmann::json(n.Scalar()) : nlohmann::json();
}

}  // namespace

nlohmann::json case_json(const CaseConfig& config) {
  nlohmann::json j = {{"case", config.file()}, {"material", yaml_json(config.section("material").yaml())}};
  if (!config.variant().empty()) j["variant"] = config.variant();
  return j;
}

nlohmann::json step_json(const StepRecord& r) {
  nlohmann::json s = {{"step", r.step},         {"time", r.time},         {"substeps", r.substeps},
                      {"cutbacks", r.cutbacks}, {"seconds", r.seconds}};
  int newton = 0, linear = 0, inner = 0;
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
      inner += n.history[k].inner_linear_iterations;
    }
    if (inner > 0)
      for (size_t k = 0; k + 1 < n.history.size(); ++k)
        it["inner_linear_iterations"].push_back(n.history[k].inner_linear_iterations);
    newton += n.iterations();
    linear += n.linear_iterations();
    s["newton"].push_back(it);
  }
  s["newton_iterations"] = newton;
  s["linear_iterations"] = linear;
  if (inner > 0) s["inner_linear_iterations"] = inner;
  return s;
}

RunLog::RunLog(std::string file, nlohmann::json header, MPI_Comm comm)
    : file_(std::move(file)), log_(std::move(header)), comm_(comm), start_(MPI_Wtime()) {
  log_["steps"] = nlohmann::json::array();
}

void RunLog::resume(int step) {
  nlohmann::json previous;
  std::ifstream in(file_);
  if (in) {
    try {
      in >> previous;
    } catch (const nlohmann::json::exception&) {
      previous = nlohmann::json();  // a log cut off half-way: start the list afresh
    }
  }
  if (previous.contains("steps"))
    for (const auto& s : previous["steps"])
      if (s.value("step", 0) <= step) log_["steps"].push_back(s);
  if (previous.contains("restarts")) log_["restarts"] = previous["restarts"];
  log_["restarts"].push_back({{"from_step", step}});
}

void RunLog::add(const StepRecord& r) {
  log_["steps"].push_back(step_json(r));
  for (const auto& n : r.newton) linear_seconds_ += n.linear_seconds;
}

void RunLog::write(const std::string& status, const std::string& error, const fem::Assembler& assembler) {
  int rank = 0;
  MPI_Comm_rank(comm_, &rank);
  log_["status"] = status;
  log_["wall_seconds"] = MPI_Wtime() - start_;
  const auto& st = assembler.stats();
  long counts[4] = {st.tangent_assemblies, st.residual_assemblies, st.tangent_elements, st.residual_elements};
  long counts_sum[4];
  double secs[2] = {st.tangent_seconds, st.residual_seconds}, secs_max[2];
  MPI_Allreduce(counts, counts_sum, 4, MPI_LONG, MPI_SUM, comm_);
  MPI_Allreduce(secs, secs_max, 2, MPI_DOUBLE, MPI_MAX, comm_);
  log_["assembly"] = {{"tangent_assemblies", st.tangent_assemblies},
                      {"residual_assemblies", st.residual_assemblies},
                      {"tangent_element_evaluations", counts_sum[2]},
                      {"residual_element_evaluations", counts_sum[3]},
                      {"quadrature_points_per_element", fem::kWallQuadraturePoints},
                      {"tangent_seconds", secs_max[0]},
                      {"residual_seconds", secs_max[1]}};
  log_["linear_solve_seconds"] = linear_seconds_;
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  double peak = double(usage.ru_maxrss) / 1024, peak_max = 0;  // ru_maxrss: KiB on Linux
  MPI_Allreduce(&peak, &peak_max, 1, MPI_DOUBLE, MPI_MAX, comm_);
  log_["peak_memory_mb"] = peak_max;
  if (!error.empty()) log_["error"] = error;
  if (rank != 0) return;
  OutputSet out;
  write_text_file(out.add(file_), log_.dump(1) + "\n");
  out.commit();
}

}  // namespace tunica::solver
