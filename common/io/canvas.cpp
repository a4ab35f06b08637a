#include "io/canvas.hpp"

#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPNGWriter.h>
#include <vtkStdString.h>
#include <vtkTextProperty.h>
#include <vtkTextRenderer.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "core/atomic_output.hpp"

namespace tunica::io {

Canvas::Canvas(int w, int h) : w_(w), h_(h), rgb_(size_t(w) * size_t(h) * 3, 255) {
  renderer_ = vtkTextRenderer::GetInstance();
  if (!renderer_) throw std::runtime_error("VTK's FreeType text renderer is not available");
}
void Canvas::blend(int x, int y, const Color& c, double alpha) {
  if (x < 0 || y < 0 || x >= w_ || y >= h_ || alpha <= 0) return;
  alpha = std::min(alpha, 1.0);
  unsigned char* p = &rgb_[(size_t(y) * size_t(w_) + size_t(x)) * 3];
  for (int k = 0; k < 3; ++k) p[k] = (unsigned char)std::lround((1 - alpha) * p[k] + alpha * 255 * c[size_t(k)]);
}

// Coverage from the distance of each pixel centre to the segment.
void Canvas::line(double x0, double y0, double x1, double y1, const Color& c, double width) {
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

void Canvas::text(const std::string& s, double x, double y, Align h, Align v, int size, bool vertical) {
  if (s.empty()) return;
  vtkNew<vtkTextProperty> tp;
  tp->SetFontSize(size);
  tp->SetColor(0, 0, 0);
  tp->SetJustificationToLeft();
  tp->SetVerticalJustificationToBottom();
  tp->SetOrientation(vertical ? 90 : 0);
  int bbox[4];
  vtkNew<vtkImageData> img;
  if (!renderer_->GetBoundingBox(tp, vtkStdString(s), bbox, 96) ||
      !renderer_->RenderString(tp, vtkStdString(s), img, nullptr, 96))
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

std::array<int, 3> Canvas::pixel(int x, int y) const {
  const unsigned char* p = &rgb_[(size_t(y) * size_t(w_) + size_t(x)) * 3];
  return {p[0], p[1], p[2]};
}

void Canvas::write(const std::string& file) const {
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

}  // namespace tunica::io
