// Per-face curves against time (architecture.md 1: curves as CSV plus a PNG): for each
// named face its flow int v . n da (n outward: negative where fluid enters),
// mean pressure and area, on the current geometry x = X + u. The fluid scene
// writes them for the inlet and outlets (outlets.csv), the solid scene for
// its loaded faces (faces.csv: the inflated area of a lumen face), the FSI
// scene for both. The whole file is rewritten atomically at each record, so
// an interrupted run leaves the rows up to its last output step.
#pragma once
#include <string>
#include <vector>

#include "fem/partitioned_mesh.hpp"
#include "fem/petsc.hpp"

namespace tunica::solver {

struct FaceMeasure {
  double flow = 0, mean_pressure = 0, area = 0;
};

/// The measures of `face` at the state (u, y) (ghosted vectors of the
/// assembler's layout; u null: the reference geometry). Collective.
FaceMeasure measure_face(const fem::PartitionedMesh& pm, const std::string& face, Vec u, Vec y);

/// The last cycle of a FaceHistory file `csv`: per face over the rows from
/// `window_start` on, the smallest, largest and time-mean flow (cm^3/s) and
/// mean pressure (dyn/cm^2, and mmHg), with the times of the pressure's
/// extremes, written as JSON to `file` (rank 0's job): e.g. the systolic
/// and diastolic pressure of an RCR outlet (paper Sec. 3.3).
void write_face_cycle(const std::string& csv, const std::string& file, double window_start);

class FaceHistory {
 public:
  /// Columns time, then <face>_flow, <face>_pressure, <face>_area per face.
  /// `resume_time` >= 0: a restart, keeping the rows of `file` up to it.
  FaceHistory(std::string file, std::vector<std::string> faces, double resume_time = -1);
  /// Appends the row at time t and rewrites the file (rank 0). Collective.
  void record(const fem::PartitionedMesh& pm, double t, Vec u, Vec y);
  const std::string& file() const { return file_; }

 private:
  std::string file_;
  std::vector<std::string> faces_;
  std::string csv_;
};

}  // namespace tunica::solver
