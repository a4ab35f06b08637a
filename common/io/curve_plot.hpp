// PNG plots of curves (DESIGN 1: "curves come as CSV plus a PNG plot"),
// drawn without a display: lines are rasterized here (anti-aliased, by the
// distance of each pixel to the segment), text comes from VTK's FreeType
// text renderer (no OpenGL context), the file from vtkPNGWriter. VTK's
// offscreen render windows need X or EGL, which a headless machine lacks.
// Tested by tests/io/test_curve_plot.cpp.
#pragma once
#include <string>
#include <vector>

namespace tunica::io {

struct Curve {
  std::string label;
  std::vector<double> x, y;
};

/// One set of axes: ranges from the data with round tick values.
struct PlotPanel {
  std::string title, x_label, y_label;
  std::vector<Curve> curves;
};

/// The panels stacked vertically, `width` x `panel_height` pixels each,
/// legend on the right; written atomically. Throws std::runtime_error if
/// the file cannot be written.
void write_png_plot(const std::string& file, const std::vector<PlotPanel>& panels, int width = 960,
                    int panel_height = 380);

/// outlets.csv of the fluid scene (time, then per face <f>_flow,
/// <f>_pressure, <f>_area) as two panels: flow rate and mean pressure
/// against time, one curve per face. InputError naming the file if it is
/// not such a CSV.
void plot_outlets_csv(const std::string& csv_file, const std::string& png_file);

}  // namespace tunica::io
