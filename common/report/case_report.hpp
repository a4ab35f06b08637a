// The case report (issue 29 D3): one page, runs/<case>/<level>/report/
// index.html, with what each stage of a run made: the lumen, the wall, the
// mesh with its quality, the centerlines with their radii, the fibres on
// the wall, the prestress iterations, the results at chosen times and the
// outlet curves; the stages' times, peak memory and warnings
// (tool-log.json). The pictures are PNGs drawn headless beside it
// (io/surface_render.hpp); a stage that did not run is said so, not
// drawn. docs/report.md.
#pragma once
#include <string>
#include <vector>

#include "io/curve_plot.hpp"

namespace tunica::report {

struct ReportRequest {
  std::string run;          ///< runs/<case>/<level>: the geometry, mesh, centerlines
  std::string variant_run;  ///< its variants/<v>/ (or `run`): fibres, prestress, solves
  std::string title;        ///< the page's heading, e.g. "curved-tube, coarse"
  std::string out;          ///< the report's folder
  /// The results' times shown (the step nearest each); empty: the last step.
  std::vector<double> times;
  io::PlotUnits units;
  int width = 800;  ///< pixels of each picture
};

/// Writes out/index.html and its pictures, all or none (an OutputSet);
/// InputError naming the file for an output of the run that cannot be read.
/// Returns the files written.
std::vector<std::string> write_case_report(const ReportRequest& request);

}  // namespace tunica::report
