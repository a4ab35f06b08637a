// PNG plots of curves (architecture.md 1: "curves come as CSV plus a PNG plot"),
// drawn without a display: lines are rasterized here (anti-aliased, by the
// distance of each pixel to the segment), text comes from VTK's FreeType
// text renderer (no OpenGL context), the file from vtkPNGWriter. VTK's
// offscreen render windows need X or EGL, which a headless machine lacks.
// Tested by tests/io/test_curve_plot.cpp.
#pragma once
#include <string>
#include <vector>

#include "core/config.hpp"

namespace tunica::io {

/// The units plots show (results are CGS): case.yaml `outputs.units`
/// (keys pressure, flow, time; e.g. `{pressure: kPa, flow: mL/min}`).
struct PlotUnits {
  std::string pressure = "mmHg", flow = "mL/s", time = "s";
};
/// InputError naming the key for an unknown unit or one of another dimension.
PlotUnits read_plot_units(const ConfigNode& outputs);

/// How a result column is shown: its axis label with the unit, and the
/// divisor from CGS. Known by name: time; <face>_flow, volume_rate,
/// net_inflow (flow); <face>_pressure (pressure); <face>_area (cm^2);
/// lumen_volume (mL); *von_mises* (kPa); anything else as it is.
struct ColumnUnit {
  std::string label;
  double divisor = 1;
};
ColumnUnit column_unit(const std::string& column, const PlotUnits& units);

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

/// A CSV with a header line: its columns as text, any of them read as numbers.
struct CsvTable {
  std::string file;
  std::vector<std::string> names;
  std::vector<std::vector<std::string>> columns;  ///< per name, one cell per row
  size_t rows() const { return columns.empty() ? 0 : columns[0].size(); }
  /// The column `name`; InputError naming the file (and the line for a cell
  /// that is not a number).
  std::vector<double> numbers(const std::string& name) const;
  const std::vector<std::string>& text(const std::string& name) const;
};
/// InputError naming the file and line for a missing file or a row of the wrong width.
CsvTable read_csv_table(const std::string& file);

/// `ys` against `x` from a CSV, one curve per y column, or per distinct
/// value of `group` (then `ys` has one column); `log`: both axes as log10.
/// Values and labels in `units` (column_unit).
void plot_csv(const CsvTable& table, const std::string& x, const std::vector<std::string>& ys,
              const std::string& group, bool log, const std::string& title, const std::string& png_file,
              const PlotUnits& units = {});

/// The same columns of several runs (one CSV each, say the outlets.csv of
/// a case's variants): one panel per y column against `x`, one curve per
/// run, labelled by `labels` (one per table). InputError naming the file
/// that lacks a column.
void plot_runs(const std::vector<CsvTable>& tables, const std::vector<std::string>& labels, const std::string& x,
               const std::vector<std::string>& ys, const std::string& title, const std::string& png_file,
               const PlotUnits& units = {});

/// outlets.csv of the fluid and FSI scenes (time, then per face <f>_flow,
/// <f>_pressure, <f>_area) as panels of flow rate, mean pressure and (where
/// the file has it) area against time, one curve per face, in `units`.
/// InputError naming the file if it is not such a CSV.
std::vector<PlotPanel> outlet_panels(const CsvTable& table, const PlotUnits& units = {});
void plot_outlets_csv(const std::string& csv_file, const std::string& png_file, const PlotUnits& units = {});

}  // namespace tunica::io
