// A PNG read back for the tests that look at pixels (plots, renderings,
// the report's screenshot): vtkPNGReader, row 0 at the top.
#pragma once
#include <gtest/gtest.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPNGReader.h>

#include <algorithm>
#include <string>
#include <vector>

namespace tunica::testing {

struct Image {
  int w = 0, h = 0, c = 0;
  std::vector<unsigned char> rgb;  // row 0 at the top
  const unsigned char* at(int x, int y) const { return &rgb[(size_t(y) * size_t(w) + size_t(x)) * size_t(c)]; }
};

inline Image read_png(const std::string& file) {
  vtkNew<vtkPNGReader> r;
  EXPECT_TRUE(r->CanReadFile(file.c_str())) << file;
  r->SetFileName(file.c_str());
  r->Update();
  Image im;
  int dims[3];
  r->GetOutput()->GetDimensions(dims);
  im.w = dims[0], im.h = dims[1], im.c = r->GetOutput()->GetNumberOfScalarComponents();
  const auto* d = static_cast<const unsigned char*>(r->GetOutput()->GetScalarPointer());
  im.rgb.resize(size_t(im.w) * size_t(im.h) * size_t(im.c));
  if (!d) return im;
  for (int y = 0; y < im.h; ++y)
    std::copy_n(d + size_t(im.h - 1 - y) * size_t(im.w) * size_t(im.c), size_t(im.w) * size_t(im.c),
                &im.rgb[size_t(y) * size_t(im.w) * size_t(im.c)]);
  return im;
}

}  // namespace tunica::testing
