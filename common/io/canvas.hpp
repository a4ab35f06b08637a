// A headless RGB raster for the PNG figures (curve plots, surface
// renderings): anti-aliased lines, text from VTK's FreeType renderer (no
// OpenGL context is needed), written with vtkPNGWriter. VTK's offscreen
// render windows need X or EGL, which a headless machine lacks.
#pragma once
#include <array>
#include <string>
#include <vector>

class vtkTextRenderer;

namespace tunica::io {

using Color = std::array<double, 3>;  // 0..1
inline const Color kBlack{0, 0, 0}, kGrid{0.88, 0.88, 0.88};

enum class Align { kStart, kCenter, kEnd };

// An RGB image, row 0 at the top, white at first.
class Canvas {
 public:
  Canvas(int w, int h);
  int width() const { return w_; }
  int height() const { return h_; }
  /// Mixes c into pixel (x, y) with weight alpha (clipped to [0, 1]; outside: ignored).
  void blend(int x, int y, const Color& c, double alpha);
  /// Anti-aliased segment of the given width (pixels).
  void line(double x0, double y0, double x1, double y1, const Color& c, double width);
  /// Black text anchored at (x, y) (pixels, y down); vertical text reads upwards.
  void text(const std::string& s, double x, double y, Align h, Align v, int size, bool vertical = false);
  /// The pixel's colour, 0..255 per channel.
  std::array<int, 3> pixel(int x, int y) const;
  /// Written atomically; std::runtime_error if it cannot be.
  void write(const std::string& file) const;

 private:
  int w_, h_;
  std::vector<unsigned char> rgb_;
  vtkTextRenderer* renderer_ = nullptr;
};

/// Round tick values covering [lo, hi] (widened to them): steps of 1, 2 or 5 times a power of ten.
std::vector<double> ticks(double& lo, double& hi);
/// A tick's text, with enough digits that neighbouring ticks of `span` differ.
std::string tick_label(double v, double span);

}  // namespace tunica::io
