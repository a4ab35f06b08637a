#include "io/curve_plot.hpp"

#include "io/canvas.hpp"
#include "core/units.hpp"

#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPNGWriter.h>
#include <vtkSmartPointer.h>
#include <vtkStdString.h>
#include <vtkTextProperty.h>
#include <vtkTextRenderer.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "core/atomic_output.hpp"
#include "core/error.hpp"

namespace tunica::io {

namespace {

const Color kPalette[] = {{0.12, 0.47, 0.71}, {1.0, 0.5, 0.05},  {0.17, 0.63, 0.17}, {0.84, 0.15, 0.16},
                          {0.58, 0.4, 0.74},  {0.55, 0.34, 0.29}, {0.89, 0.47, 0.76}, {0.5, 0.5, 0.5},
                          {0.74, 0.74, 0.13}, {0.09, 0.75, 0.81}};

void draw_panel(Canvas& c, const PlotPanel& p, int top, int height) {
  double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
  for (const auto& cv : p.curves)
    for (size_t i = 0; i < cv.x.size() && i < cv.y.size(); ++i)
      if (std::isfinite(cv.x[i]) && std::isfinite(cv.y[i]))
        x0 = std::min(x0, cv.x[i]), x1 = std::max(x1, cv.x[i]), y0 = std::min(y0, cv.y[i]), y1 = std::max(y1, cv.y[i]);
  if (x0 > x1) x0 = 0, x1 = 1, y0 = 0, y1 = 1;  // no data: empty axes
  const std::vector<double> xt = ticks(x0, x1), yt = ticks(y0, y1);
  // The y axis's tick labels (under 9 pixels a character) clear of its label.
  size_t widest = 0;
  for (double t : yt) widest = std::max(widest, tick_label(t, y1 - y0).size());
  const int left = std::max(96, 52 + 9 * int(widest)), right = c.width() - 200, plot_top = top + 40,
            bottom = top + height - 58;
  auto X = [&](double x) { return left + (x - x0) / (x1 - x0) * (right - left); };
  auto Y = [&](double y) { return bottom - (y - y0) / (y1 - y0) * (bottom - plot_top); };
  for (double t : xt) {
    c.line(X(t), plot_top, X(t), bottom, kGrid, 1);
    c.text(tick_label(t, x1 - x0), X(t), bottom + 6, Align::kCenter, Align::kStart, 12);
  }
  for (double t : yt) {
    c.line(left, Y(t), right, Y(t), kGrid, 1);
    c.text(tick_label(t, y1 - y0), left - 8, Y(t), Align::kEnd, Align::kCenter, 12);
  }
  c.line(left, plot_top, right, plot_top, kBlack, 1);
  c.line(left, bottom, right, bottom, kBlack, 1);
  c.line(left, plot_top, left, bottom, kBlack, 1);
  c.line(right, plot_top, right, bottom, kBlack, 1);
  c.text(p.title, 0.5 * (left + right), top + 10, Align::kCenter, Align::kStart, 15);
  c.text(p.x_label, 0.5 * (left + right), bottom + 28, Align::kCenter, Align::kStart, 13);
  c.text(p.y_label, 18, 0.5 * (plot_top + bottom), Align::kStart, Align::kCenter, 13, true);
  for (size_t k = 0; k < p.curves.size(); ++k) {
    const Curve& cv = p.curves[k];
    const Color& col = kPalette[k % (sizeof kPalette / sizeof kPalette[0])];
    const size_t n = std::min(cv.x.size(), cv.y.size());
    for (size_t i = 0; i + 1 < n; ++i) c.line(X(cv.x[i]), Y(cv.y[i]), X(cv.x[i + 1]), Y(cv.y[i + 1]), col, 2.2);
    if (n == 1) c.line(X(cv.x[0]) - 3, Y(cv.y[0]), X(cv.x[0]) + 3, Y(cv.y[0]), col, 6);  // a lone point
    const double ly = plot_top + 12 + 22 * double(k);
    c.line(right + 14, ly, right + 44, ly, col, 2.5);
    c.text(cv.label, right + 52, ly, Align::kStart, Align::kCenter, 12);
  }
}

}  // namespace

void write_png_plot(const std::string& file, const std::vector<PlotPanel>& panels, int width, int panel_height) {
  Canvas canvas(width, panel_height * int(std::max<size_t>(panels.size(), 1)));
  for (size_t i = 0; i < panels.size(); ++i) draw_panel(canvas, panels[i], int(i) * panel_height, panel_height);
  canvas.write(file);
}

CsvTable read_csv_table(const std::string& file) {
  std::ifstream in(file);
  if (!in) throw InputError(file, "", "missing");
  CsvTable t;
  t.file = file;
  std::string header;
  std::getline(in, header);
  {
    std::stringstream h(header);
    for (std::string n; std::getline(h, n, ',');) t.names.push_back(n);
  }
  if (t.names.empty()) throw InputError(file, "line 1", "no header");
  t.columns.resize(t.names.size());
  int line_no = 1;
  for (std::string line; std::getline(in, line);) {
    ++line_no;
    if (line.empty()) continue;
    std::stringstream l(line);
    size_t k = 0;
    for (std::string v; std::getline(l, v, ',') && k < t.names.size(); ++k) t.columns[k].push_back(v);
    if (k != t.names.size())
      throw InputError(file, "line " + std::to_string(line_no), "expected " + std::to_string(t.names.size()) + " values");
  }
  return t;
}

const std::vector<std::string>& CsvTable::text(const std::string& name) const {
  const auto it = std::find(names.begin(), names.end(), name);
  if (it == names.end()) throw InputError(file, "line 1", "no column '" + name + "'");
  return columns[size_t(it - names.begin())];
}

std::vector<double> CsvTable::numbers(const std::string& name) const {
  std::vector<double> x;
  int row = 1;
  for (const std::string& v : text(name)) {
    ++row;
    char* end = nullptr;
    x.push_back(std::strtod(v.c_str(), &end));
    if (end == v.c_str()) throw InputError(file, "line " + std::to_string(row), "column " + name + ": not a number: '" + v + "'");
  }
  return x;
}

PlotUnits read_plot_units(const ConfigNode& outputs) {
  PlotUnits u;
  if (!outputs.defined()) return u;
  outputs.allow_only({"units", "slices"});  // slices: solver/lumen_slice.hpp
  const ConfigNode units = outputs.child("units");
  units.allow_only({"pressure", "flow", "time"});
  auto check = [&](const char* key, Dimension dim, std::string& unit) {
    unit = units.text(key, unit);
    parse_quantity("1 " + unit, dim, units.file(), units.key_path(key));  // refuses a unit of another kind
  };
  check("pressure", Dimension::kPressure, u.pressure);
  check("flow", Dimension::kFlowRate, u.flow);
  check("time", Dimension::kTime, u.time);
  return u;
}

namespace {

bool ends_with(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

ColumnUnit in_unit(const std::string& column, const std::string& unit, Dimension dim) {
  return {column + " (" + unit + ")", parse_quantity("1 " + unit, dim, "", "")};
}

// A column's values in its display unit.
std::vector<double> shown(const CsvTable& table, const std::string& column, const PlotUnits& units) {
  std::vector<double> v = table.numbers(column);
  const double d = column_unit(column, units).divisor;
  for (double& x : v) x /= d;
  return v;
}

}  // namespace

ColumnUnit column_unit(const std::string& column, const PlotUnits& units) {
  if (column == "time") return in_unit(column, units.time, Dimension::kTime);
  if (ends_with(column, "_flow") || column == "volume_rate" || column == "net_inflow")
    return in_unit(column, units.flow, Dimension::kFlowRate);
  if (ends_with(column, "_pressure")) return in_unit(column, units.pressure, Dimension::kPressure);
  if (column.find("von_mises") != std::string::npos) return in_unit(column, "kPa", Dimension::kPressure);
  if (ends_with(column, "_area")) return {column + " (cm^2)", 1};
  if (column == "lumen_volume") return {column + " (mL)", 1};
  return {column, 1};
}

void plot_csv(const CsvTable& table, const std::string& x, const std::vector<std::string>& ys,
              const std::string& group, bool log, const std::string& title, const std::string& png_file,
              const PlotUnits& units) {
  auto axis = [&](const std::string& name) {
    const std::string label = column_unit(name, units).label;
    return log ? "log10 " + label : label;
  };
  auto value = [&](double v) { return log ? std::log10(v) : v; };
  PlotPanel panel{title, axis(x), ys.size() == 1 ? axis(ys[0]) : std::string(log ? "log10 value" : "value"), {}};
  const std::vector<double> xs = shown(table, x, units);
  for (const std::string& y : ys) {
    const std::vector<double> v = shown(table, y, units);
    std::vector<std::string> groups(xs.size(), y);
    if (!group.empty()) groups = table.text(group);
    std::vector<std::string> order;
    for (const auto& g : groups)
      if (std::find(order.begin(), order.end(), g) == order.end()) order.push_back(g);
    for (const auto& g : order) {
      Curve c{group.empty() ? column_unit(y, units).label : g, {}, {}};
      for (size_t i = 0; i < xs.size(); ++i)
        if (groups[i] == g && (!log || (xs[i] > 0 && v[i] > 0))) c.x.push_back(value(xs[i])), c.y.push_back(value(v[i]));
      if (!c.x.empty()) panel.curves.push_back(c);
    }
  }
  if (panel.curves.empty()) throw InputError(table.file, "", "nothing to plot (no positive values on log axes?)");
  write_png_plot(png_file, {panel});
}

void plot_runs(const std::vector<CsvTable>& tables, const std::vector<std::string>& labels, const std::string& x,
               const std::vector<std::string>& ys, const std::string& title, const std::string& png_file,
               const PlotUnits& units) {
  if (tables.size() != labels.size()) throw std::logic_error("plot_runs: one label per table");
  std::vector<PlotPanel> panels;
  for (const std::string& y : ys) {
    PlotPanel panel{panels.empty() ? title : "", column_unit(x, units).label, column_unit(y, units).label, {}};
    for (size_t r = 0; r < tables.size(); ++r)
      panel.curves.push_back({labels[r], shown(tables[r], x, units), shown(tables[r], y, units)});
    panels.push_back(panel);
  }
  write_png_plot(png_file, panels);
}

std::vector<PlotPanel> outlet_panels(const CsvTable& table, const PlotUnits& units) {
  const auto& names = table.names;
  if (names.empty() || names[0] != "time") throw InputError(table.file, "line 1", "the first column must be 'time'");
  const std::string time = column_unit("time", units).label;
  PlotPanel flow{"Flow rate through each face, int v.n dA (n outward: < 0 where it flows in)", time,
                 "flow rate (" + units.flow + ")", {}};
  PlotPanel pressure{"Mean pressure on each face", time, "mean pressure (" + units.pressure + ")", {}};
  PlotPanel area{"Area of each face", time, "area (cm^2)", {}};
  const std::vector<double> t = shown(table, "time", units);
  for (size_t k = 1; k < names.size(); ++k) {
    const std::string& n = names[k];
    const std::pair<PlotPanel*, std::string> kinds[] = {{&flow, "_flow"}, {&pressure, "_pressure"}, {&area, "_area"}};
    for (const auto& [panel, tail] : kinds)
      if (n.size() > tail.size() && ends_with(n, tail))
        panel->curves.push_back({n.substr(0, n.size() - tail.size()), t, shown(table, n, units)});
  }
  if (flow.curves.empty()) throw InputError(table.file, "line 1", "no <face>_flow column");
  std::vector<PlotPanel> panels = {flow, pressure};
  if (!area.curves.empty()) panels.push_back(area);
  return panels;
}

void plot_outlets_csv(const std::string& csv_file, const std::string& png_file, const PlotUnits& units) {
  write_png_plot(png_file, outlet_panels(read_csv_table(csv_file), units));
}

}  // namespace tunica::io
