// Comparing two XDMF time series of tunica-solve (restart, ranks).
#pragma once
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "io/xdmf.hpp"

namespace tunica::testing {

// Largest |a - b| over max |a| of every field of every step of two series.
inline double series_difference(const std::string& a, const std::string& b, const std::string& stem, size_t n_steps) {
  const auto sa = io::read_xdmf_steps(a + "/" + stem + ".xdmf"), sb = io::read_xdmf_steps(b + "/" + stem + ".xdmf");
  EXPECT_EQ(sa.size(), n_steps);
  EXPECT_EQ(sb.size(), n_steps);
  double worst = 0;
  for (size_t k = 0; k < std::min(sa.size(), sb.size()); ++k) {
    EXPECT_EQ(sa[k].time, sb[k].time);
    for (const auto& [name, path] : sa[k].attributes) {
      if (name == "mesh_node") continue;
      auto dataset = [](const std::string& item) { return item.substr(item.find(':') + 1); };
      const auto x = io::read_h5_dataset(a + "/" + stem + ".h5", dataset(path));
      const auto y = io::read_h5_dataset(b + "/" + stem + ".h5", dataset(sb[k].attributes.at(name)));
      EXPECT_EQ(x.size(), y.size()) << name;
      double scale = 0, diff = 0;
      for (size_t i = 0; i < std::min(x.size(), y.size()); ++i)
        scale = std::max(scale, std::abs(x[i])), diff = std::max(diff, std::abs(x[i] - y[i]));
      if (scale > 0) worst = std::max(worst, diff / scale);
    }
  }
  return worst;
}

}  // namespace tunica::testing
