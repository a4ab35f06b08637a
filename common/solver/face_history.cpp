#include "solver/face_history.hpp"

#include <Eigen/Core>
#include <cstdio>
#include <fstream>
#include <optional>

#include <cmath>
#include <nlohmann/json.hpp>

#include "core/atomic_output.hpp"
#include "core/units.hpp"
#include "io/curve_plot.hpp"
#include "solver/checkpoint.hpp"

namespace tunica::solver {

FaceMeasure measure_face(const fem::PartitionedMesh& pm, const std::string& face, Vec u, Vec y) {
  const fem::GhostedRead Y(y);
  std::optional<fem::GhostedRead> U;
  if (u) U.emplace(u);
  double local[3] = {0, 0, 0}, all[3];
  for (const auto& f : pm.local_faces(face)) {
    Eigen::Vector3d x[3], v[3];
    double p[3];
    for (int a = 0; a < 3; ++a) {
      const int node = f.nodes[size_t(a)];
      const int l = fem::kDofsPerNode * pm.local_index(node);
      x[a] = pm.mesh().nodes[size_t(node)];
      if (U) x[a] += Eigen::Vector3d(U->data()[l], U->data()[l + 1], U->data()[l + 2]);
      v[a] = Eigen::Vector3d(Y.data()[l], Y.data()[l + 1], Y.data()[l + 2]);
      p[a] = Y.data()[l + 3];
    }
    const Eigen::Vector3d an = 0.5 * (x[1] - x[0]).cross(x[2] - x[0]);  // area times outward normal
    local[0] += (v[0] + v[1] + v[2]).dot(an) / 3;
    local[1] += (p[0] + p[1] + p[2]) / 3 * an.norm();
    local[2] += an.norm();
  }
  MPI_Allreduce(local, all, 3, MPI_DOUBLE, MPI_SUM, pm.comm());
  return {all[0], all[2] > 0 ? all[1] / all[2] : 0.0, all[2]};
}

FaceHistory::FaceHistory(std::string file, std::vector<std::string> faces, double resume_time)
    : file_(std::move(file)), faces_(std::move(faces)) {
  if (resume_time >= 0) {
    csv_ = csv_rows_up_to(file_, resume_time);
    return;
  }
  csv_ = "time";
  for (const auto& f : faces_) csv_ += "," + f + "_flow," + f + "_pressure," + f + "_area";
  csv_ += "\n";
}

void FaceHistory::record(const fem::PartitionedMesh& pm, double t, Vec u, Vec y) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "%.10g", t);
  csv_ += buf;
  for (const auto& f : faces_) {
    const FaceMeasure m = measure_face(pm, f, u, y);
    std::snprintf(buf, sizeof buf, ",%.15g,%.15g,%.15g", m.flow, m.mean_pressure, m.area);
    csv_ += buf;
  }
  csv_ += "\n";
  if (pm.rank() == 0) {
    OutputSet out;
    write_text_file(out.add(file_), csv_);
    out.commit();
  }
}

namespace {

// Smallest, largest (with their times) and trapezoidal time mean of v over
// the rows k >= first.
nlohmann::json extremes(const std::vector<double>& t, const std::vector<double>& v, size_t first) {
  size_t lo = first, hi = first;
  double integral = 0;
  for (size_t k = first; k < t.size(); ++k) {
    if (v[k] < v[lo]) lo = k;
    if (v[k] > v[hi]) hi = k;
    if (k > first) integral += 0.5 * (v[k] + v[k - 1]) * (t[k] - t[k - 1]);
  }
  const double span = t.back() - t[first];
  return {{"min", v[lo]}, {"min_time", t[lo]}, {"max", v[hi]}, {"max_time", t[hi]},
          {"mean", span > 0 ? integral / span : v[first]}};
}

}  // namespace

void write_face_cycle(const std::string& csv, const std::string& file, double window_start) {
  const io::CsvTable table = io::read_csv_table(csv);
  const std::vector<double> t = table.numbers("time");
  if (t.empty()) return;
  size_t first = 0;
  while (first + 1 < t.size() && t[first] < window_start - 1e-12) ++first;
  const double mmhg = parse_quantity("1 mmHg", Dimension::kPressure, csv, "");
  nlohmann::json j = {{"window", {t[first], t.back()}}, {"faces", nlohmann::json::object()}};
  for (const std::string& name : table.names) {
    const std::string suffix = "_flow";
    if (name.size() <= suffix.size() || name.compare(name.size() - suffix.size(), suffix.size(), suffix) != 0) continue;
    const std::string face = name.substr(0, name.size() - suffix.size());
    nlohmann::json p = extremes(t, table.numbers(face + "_pressure"), first);
    p["min_mmHg"] = p["min"].get<double>() / mmhg, p["max_mmHg"] = p["max"].get<double>() / mmhg;
    p["mean_mmHg"] = p["mean"].get<double>() / mmhg;
    j["faces"][face] = {{"flow", extremes(t, table.numbers(name), first)}, {"pressure", p}};
  }
  OutputSet out;
  write_text_file(out.add(file), j.dump(2) + "\n");
  out.commit();
}

}  // namespace tunica::solver
