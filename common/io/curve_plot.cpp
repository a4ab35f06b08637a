#include "io/curve_plot.hpp"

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

using Color = std::array<double, 3>;  // 0..1
const Color kBlack{0, 0, 0}, kGrid{0.88, 0.88, 0.88};
const Color kPalette[] = {{0.12, 0.47, 0.71}, {1.0, 0.5, 0.05},  {0.17, 0.63, 0.17}, {0.84, 0.15, 0.16},
                          {0.58, 0.4, 0.74},  {0.55, 0.34, 0.29}, {0.89, 0.47, 0.76}, {0.5, 0.5, 0.5},
                          {0.74, 0.74, 0.13}, {0.09, 0.75, 0.81}};

enum class Align { kStart, kCenter, kEnd };

// An RGB image, row 0 at the top.
class Canvas {
 public:
  Canvas(int w, int h) : w_(w), h_(h), rgb_(size_t(w) * size_t(h) * 3, 255) {
    renderer_ = vtkTextRenderer::GetInstance();
    if (!renderer_) throw std::runtime_error("VTK's FreeType text renderer is not available");
  }
  int width() const { return w_; }
  int height() const { return h_; }

  void blend(int x, int y, const Color& c, double alpha) {
    if (x < 0 || y < 0 || x >= w_ || y >= h_ || alpha <= 0) return;
    alpha = std::min(alpha, 1.0);
    unsigned char* p = &rgb_[(size_t(y) * size_t(w_) + size_t(x)) * 3];
    for (int k = 0; k < 3; ++k) p[k] = (unsigned char)std::lround((1 - alpha) * p[k] + alpha * 255 * c[size_t(k)]);
  }

  // Anti-aliased segment of the given width: coverage from the distance of
  // each pixel centre to the segment.
  void line(double x0, double y0, double x1, double y1, const Color& c, double width) {
    const double r = 0.5 * width;
    const int xa = int(std::floor(std::min(x0, x1) - r - 1)), xb = int(std::ceil(std::max(x0, x1) + r + 1));
    const int ya = int(std::floor(std::min(y0, y1) - r - 1)), yb = int(std::ceil(std::max(y0, y1) + r + 1));
    const double dx = x1 - x0, dy = y1 - y0, len2 = dx * dx + dy * dy;
    for (int y = std::max(ya, 0); y <= std::min(yb, h_ - 1); ++y)
      for (int x = std::max(xa, 0); x <= std::min(xb, w_ - 1); ++x) {
        const double px = x + 0.5 - x0, py = y + 0.5 - y0;
        const double s = len2 > 0 ? std::clamp((px * dx + py * dy) / len2, 0.0, 1.0) : 0.0;
        const double d = std::hypot(px - s * dx, py - s * dy);
        blend(x, y, c, r + 0.5 - d);
      }
  }

  // Text anchored at (x, y) (pixels, y down); vertical text reads upwards.
  void text(const std::string& s, double x, double y, Align h, Align v, int size, bool vertical = false) {
    if (s.empty()) return;
    vtkNew<vtkTextProperty> tp;
    tp->SetFontSize(size);
    tp->SetColor(0, 0, 0);
    tp->SetJustificationToLeft();
    tp->SetVerticalJustificationToBottom();
    tp->SetOrientation(vertical ? 90 : 0);
    int bbox[4];
    vtkNew<vtkImageData> img;
    if (!renderer_->GetBoundingBox(tp, vtkStdString(s), bbox, 96) || !renderer_->RenderString(tp, vtkStdString(s), img, nullptr, 96))
      throw std::runtime_error("cannot render the text '" + s + "'");
    const int tw = bbox[1] - bbox[0] + 1, th = bbox[3] - bbox[2] + 1;
    int dims[3];
    img->GetDimensions(dims);
    const double fx = h == Align::kStart ? 0 : h == Align::kCenter ? 0.5 : 1;
    const double fy = v == Align::kStart ? 0 : v == Align::kCenter ? 0.5 : 1;
    const int left = int(std::lround(x - fx * tw)), top = int(std::lround(y - fy * th));
    const auto* data = static_cast<const unsigned char*>(img->GetScalarPointer());
    const int nc = img->GetNumberOfScalarComponents();
    for (int j = 0; j < std::min(th, dims[1]); ++j)  // j from the bottom
      for (int i = 0; i < std::min(tw, dims[0]); ++i) {
        const unsigned char* p = data + (size_t(j) * size_t(dims[0]) + size_t(i)) * size_t(nc);
        blend(left + i, top + th - 1 - j, kBlack, (nc == 4 ? p[3] : p[0]) / 255.0);
      }
  }

  void write(const std::string& file) const {
    vtkNew<vtkImageData> img;
    img->SetDimensions(w_, h_, 1);
    img->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
    auto* out = static_cast<unsigned char*>(img->GetScalarPointer());
    for (int y = 0; y < h_; ++y)  // VTK's rows go up
      std::copy_n(&rgb_[size_t(h_ - 1 - y) * size_t(w_) * 3], size_t(w_) * 3, out + size_t(y) * size_t(w_) * 3);
    OutputSet set;
    const std::string tmp = set.add(file);
    vtkNew<vtkPNGWriter> writer;
    writer->SetFileName(tmp.c_str());
    writer->SetInputData(img);
    writer->Write();
    if (writer->GetErrorCode() != 0) throw std::runtime_error("cannot write " + file);
    set.commit();
  }

 private:
  int w_, h_;
  std::vector<unsigned char> rgb_;
  vtkTextRenderer* renderer_ = nullptr;
};

// Round tick values covering [lo, hi]: steps of 1, 2 or 5 times a power of ten.
std::vector<double> ticks(double& lo, double& hi) {
  if (!(hi > lo)) {
    const double pad = lo == 0 ? 1 : 0.1 * std::abs(lo);
    lo -= pad, hi += pad;
  }
  const double raw = (hi - lo) / 5, mag = std::pow(10, std::floor(std::log10(raw)));
  const double f = raw / mag, step = (f < 1.5 ? 1 : f < 3.5 ? 2 : f < 7.5 ? 5 : 10) * mag;
  lo = std::floor(lo / step + 1e-9) * step;
  hi = std::ceil(hi / step - 1e-9) * step;
  std::vector<double> t;
  for (double k = std::round(lo / step); k <= std::round(hi / step) + 0.5; ++k) t.push_back(k * step);
  return t;
}

std::string tick_label(double v, double span) {
  if (std::abs(v) < 1e-12 * span) v = 0;
  // Enough digits that neighbouring ticks differ (a small change of a large
  // value, such as an outlet area over a pulse).
  int digits = 6;
  if (v != 0 && span > 0) digits = std::clamp(int(std::ceil(std::log10(std::abs(v) / span * 10))) + 1, 6, 15);
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.*g", digits, v);
  return buf;
}

void draw_panel(Canvas& c, const PlotPanel& p, int top, int height) {
  const int left = 96, right = c.width() - 200, plot_top = top + 40, bottom = top + height - 58;
  double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
  for (const auto& cv : p.curves)
    for (size_t i = 0; i < cv.x.size() && i < cv.y.size(); ++i)
      if (std::isfinite(cv.x[i]) && std::isfinite(cv.y[i]))
        x0 = std::min(x0, cv.x[i]), x1 = std::max(x1, cv.x[i]), y0 = std::min(y0, cv.y[i]), y1 = std::max(y1, cv.y[i]);
  if (x0 > x1) x0 = 0, x1 = 1, y0 = 0, y1 = 1;  // no data: empty axes
  const std::vector<double> xt = ticks(x0, x1), yt = ticks(y0, y1);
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

void plot_csv(const CsvTable& table, const std::string& x, const std::vector<std::string>& ys,
              const std::string& group, bool log, const std::string& title, const std::string& png_file) {
  auto axis = [&](const std::string& name) { return log ? "log10 " + name : name; };
  auto value = [&](double v) { return log ? std::log10(v) : v; };
  PlotPanel panel{title, axis(x), axis(ys.size() == 1 ? ys[0] : "value"), {}};
  const std::vector<double> xs = table.numbers(x);
  for (const std::string& y : ys) {
    const std::vector<double> v = table.numbers(y);
    std::vector<std::string> groups(xs.size(), y);
    if (!group.empty()) groups = table.text(group);
    std::vector<std::string> order;
    for (const auto& g : groups)
      if (std::find(order.begin(), order.end(), g) == order.end()) order.push_back(g);
    for (const auto& g : order) {
      Curve c{group.empty() ? y : g, {}, {}};
      for (size_t i = 0; i < xs.size(); ++i)
        if (groups[i] == g && (!log || (xs[i] > 0 && v[i] > 0))) c.x.push_back(value(xs[i])), c.y.push_back(value(v[i]));
      if (!c.x.empty()) panel.curves.push_back(c);
    }
  }
  if (panel.curves.empty()) throw InputError(table.file, "", "nothing to plot (no positive values on log axes?)");
  write_png_plot(png_file, {panel});
}

void plot_runs(const std::vector<CsvTable>& tables, const std::vector<std::string>& labels, const std::string& x,
               const std::vector<std::string>& ys, const std::string& title, const std::string& png_file) {
  if (tables.size() != labels.size()) throw std::logic_error("plot_runs: one label per table");
  std::vector<PlotPanel> panels;
  for (const std::string& y : ys) {
    PlotPanel panel{panels.empty() ? title : "", x, y, {}};
    for (size_t r = 0; r < tables.size(); ++r) panel.curves.push_back({labels[r], tables[r].numbers(x), tables[r].numbers(y)});
    panels.push_back(panel);
  }
  write_png_plot(png_file, panels);
}

void plot_outlets_csv(const std::string& csv_file, const std::string& png_file) {
  const CsvTable table = read_csv_table(csv_file);
  const auto& names = table.names;
  if (names[0] != "time") throw InputError(csv_file, "line 1", "the first column must be 'time'");
  std::vector<std::vector<double>> columns;
  for (const auto& n : names) columns.push_back(table.numbers(n));
  PlotPanel flow{"Flow rate through each face, int v.n dA (n outward: < 0 where it flows in)", "time (s)",
                 "flow rate (cm^3/s)", {}};
  PlotPanel pressure{"Mean pressure on each face", "time (s)", "mean pressure (dyn/cm^2)", {}};
  const std::string kFlow = "_flow", kPressure = "_pressure";
  for (size_t k = 1; k < names.size(); ++k) {
    const std::string& n = names[k];
    if (n.size() > kFlow.size() && n.compare(n.size() - kFlow.size(), kFlow.size(), kFlow) == 0)
      flow.curves.push_back({n.substr(0, n.size() - kFlow.size()), columns[0], columns[k]});
    else if (n.size() > kPressure.size() && n.compare(n.size() - kPressure.size(), kPressure.size(), kPressure) == 0)
      pressure.curves.push_back({n.substr(0, n.size() - kPressure.size()), columns[0], columns[k]});
  }
  if (flow.curves.empty()) throw InputError(csv_file, "line 1", "no <face>_flow column");
  write_png_plot(png_file, {flow, pressure});
}

}  // namespace tunica::io
