// io/curve_plot: the PNG read back with VTK's reader has the requested size,
// the line y = x passes through the pixel the axes put (0.5, 0.5) at in the
// curve's colour, the text (title, labels) is drawn, and bad CSV input is
// refused naming the file and line.
#include "io/curve_plot.hpp"

#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPNGReader.h>

#include "../support/testing.hpp"
#include "core/error.hpp"

namespace tunica::io::test {
namespace {

using tunica::testing::TempDir;
using tunica::testing::write_file;

struct Image {
  int w = 0, h = 0, c = 0;
  std::vector<unsigned char> rgb;  // row 0 at the top
  const unsigned char* at(int x, int y) const { return &rgb[(size_t(y) * size_t(w) + size_t(x)) * size_t(c)]; }
};
Image read_png(const std::string& file) {
  vtkNew<vtkPNGReader> r;
  EXPECT_TRUE(r->CanReadFile(file.c_str()));
  r->SetFileName(file.c_str());
  r->Update();
  Image im;
  int dims[3];
  r->GetOutput()->GetDimensions(dims);
  im.w = dims[0], im.h = dims[1], im.c = r->GetOutput()->GetNumberOfScalarComponents();
  const auto* d = static_cast<const unsigned char*>(r->GetOutput()->GetScalarPointer());
  im.rgb.resize(size_t(im.w) * size_t(im.h) * size_t(im.c));
  for (int y = 0; y < im.h; ++y)
    std::copy_n(d + size_t(im.h - 1 - y) * size_t(im.w) * size_t(im.c), size_t(im.w) * size_t(im.c),
                &im.rgb[size_t(y) * size_t(im.w) * size_t(im.c)]);
  return im;
}

TEST(curve_plot, line_lands_where_the_axes_put_it) {
  const TempDir dir("plot");
  Curve line{"y = x", {0, 0.25, 0.5, 0.75, 1}, {0, 0.25, 0.5, 0.75, 1}};
  write_png_plot(dir / "p.png", {{"A title", "x", "y", {line}}}, 960, 380);
  const Image im = read_png(dir / "p.png");
  ASSERT_EQ(im.w, 960);
  ASSERT_EQ(im.h, 380);
  ASSERT_GE(im.c, 3);
  // Plot box: x from 96 to 760 px, y from 40 to 322 px; [0, 1] fills it.
  const double X = 96 + 0.5 * (760 - 96), Y = 322 - 0.5 * (322 - 40);
  const unsigned char* p = im.at(int(X), int(Y));
  EXPECT_NEAR(p[0], 31, 40);  // the first palette colour (0.12, 0.47, 0.71)
  EXPECT_NEAR(p[1], 120, 40);
  EXPECT_NEAR(p[2], 181, 40);
  const unsigned char* off = im.at(int(X), int(Y) - 60);  // above the line: background or grid
  EXPECT_GT(off[0], 200);
  int dark = 0;  // the title's glyphs, centred at the top
  for (int y = 8; y < 34; ++y)
    for (int x = 300; x < 560; ++x) dark += im.at(x, y)[0] < 100;
  EXPECT_GT(dark, 40) << "no title text";
}

TEST(curve_plot, outlets_csv) {
  const TempDir dir("plot-csv");
  write_file(dir / "outlets.csv", "time,inlet_flow,inlet_pressure,inlet_area,outlet_flow,outlet_pressure,outlet_area\n"
                                  "0,0,0,0.28,0,0,0.28\n0.1,-0.3,40,0.28,0.29,0,0.28\n0.2,-0.3,41,0.28,0.3,0,0.28\n");
  plot_outlets_csv(dir / "outlets.csv", dir / "outlets.png");
  const Image im = read_png(dir / "outlets.png");
  EXPECT_EQ(im.h, 2 * 380);
  write_file(dir / "bad.csv", "time,inlet_flow\n0,abc\n");
  try {
    plot_outlets_csv(dir / "bad.csv", dir / "bad.png");
    FAIL() << "accepted a bad CSV";
  } catch (const InputError& e) {
    EXPECT_EQ(e.record(), "line 2");
  }
  EXPECT_FALSE(std::filesystem::exists(dir / "bad.png"));
  EXPECT_THROW(plot_outlets_csv(dir / "none.csv", dir / "n.png"), InputError);
}

}  // namespace
}  // namespace tunica::io::test
