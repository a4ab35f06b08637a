// The case report opened as a person would (issue 29 D3): headless
// Chromium (Debian's chromium, scripts/install-deps.sh) loads index.html,
// a script added to a copy of the page counts the images that loaded; a
// screenshot of the page must not be blank.
#pragma once
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>
#include <string>

#include "../support/png_testing.hpp"
#include "../support/testing.hpp"

namespace tunica::testing {

/// The images a page names (<img src="...">).
inline std::set<std::string> page_images(const std::string& html) {
  std::set<std::string> images;
  const std::regex img("<img src=\"([^\"]+)\"");
  for (auto it = std::sregex_iterator(html.begin(), html.end(), img); it != std::sregex_iterator(); ++it)
    images.insert((*it)[1]);
  return images;
}

inline std::string chromium_command(const std::string& args) {
  // As root (CI) Chromium's sandbox cannot start; the page is our own file.
  // A profile of its own in the temp folder, not the user's ~/.config.
  static const std::string profile =
      (std::filesystem::temp_directory_path() / ("tunica-chromium-" + std::to_string(::getpid()))).string();
  return "chromium --headless --no-sandbox --disable-gpu --hide-scrollbars --user-data-dir=" + profile + " " + args +
         " 2>/dev/null";
}

/// {images on the page, images that did not load}, as Chromium sees them
/// after the page's load event, from a copy of `page` beside it.
inline std::array<int, 2> images_loaded_in_chromium(const std::string& page) {
  std::ifstream in(page);
  std::stringstream s;
  s << in.rdbuf();
  std::string html = s.str();
  const std::string probe =
      "<script>window.addEventListener('load', () => { const i = [...document.images];"
      " document.body.setAttribute('data-images', i.length);"
      " document.body.setAttribute('data-broken', i.filter(x => !(x.complete && x.naturalWidth > 0)).length); });"
      "</script></body>";
  html.replace(html.rfind("</body>"), 7, probe);
  const std::string copy = (std::filesystem::path(page).parent_path() / ".probe.html").string();
  std::ofstream(copy) << html;
  const RunResult r = run(chromium_command("--virtual-time-budget=10000 --dump-dom file://" +
                                           std::filesystem::absolute(copy).string()));
  std::filesystem::remove(copy);
  std::smatch m;
  if (!std::regex_search(r.output, m, std::regex("data-images=\"(\\d+)\" data-broken=\"(\\d+)\""))) {
    ADD_FAILURE() << "Chromium did not run the page's probe (is Debian's chromium installed? "
                     "scripts/install-deps.sh):\n"
                  << r.output.substr(0, 2000);
    return {-1, -1};
  }
  return {std::stoi(m[1]), std::stoi(m[2])};
}

struct Ink {
  double share = 0;  ///< of the pixels that are not the white background
  double colourful = 0;  ///< of those whose channels span more than 60 of 255 (the colour maps; text is grey)
};
/// Chromium's screenshot of `page`, `width` x `height` pixels, into `png`.
inline Ink screenshot_ink(const std::string& page, const std::string& png, int width, int height) {
  std::filesystem::remove(png);
  const RunResult r = run(chromium_command("--window-size=" + std::to_string(width) + "," + std::to_string(height) +
                                           " --screenshot=" + png + " file://" +
                                           std::filesystem::absolute(page).string()));
  if (!std::filesystem::exists(png)) {
    ADD_FAILURE() << "no screenshot:\n" << r.output.substr(0, 2000);
    return {};
  }
  const Image im = read_png(png);
  long ink = 0, colourful = 0;
  for (int y = 0; y < im.h; ++y)
    for (int x = 0; x < im.w; ++x) {
      const unsigned char* p = im.at(x, y);
      ink += p[0] < 235 || p[1] < 235 || p[2] < 235;
      colourful += std::max({p[0], p[1], p[2]}) - std::min({p[0], p[1], p[2]}) > 60;
    }
  const double n = double(std::max(1, im.w * im.h));
  return {double(ink) / n, double(colourful) / n};
}

/// The report in `dir` as a person would see it: every image it names is
/// there and loads in Chromium, a page with one image removed is caught,
/// and its screenshot (into `screenshot`) is not blank.
inline void expect_report_opens_in_chromium(const std::string& dir, const std::string& screenshot) {
  const std::string page = dir + "/index.html";
  std::ifstream in(page);
  ASSERT_TRUE(in) << page;
  std::stringstream s;
  s << in.rdbuf();
  const std::set<std::string> images = page_images(s.str());
  ASSERT_GE(images.size(), 8u) << "lumen, wall, mesh, its section and quality, centerlines, fibres, results";
  for (const auto& f : images) EXPECT_TRUE(std::filesystem::exists(dir + "/" + f)) << f;
  EXPECT_EQ(images_loaded_in_chromium(page), (std::array<int, 2>{int(images.size()), 0}));
  // The probe can fail: without one picture Chromium counts it broken.
  const std::string moved = dir + "/" + *images.begin();
  std::filesystem::rename(moved, moved + ".away");
  EXPECT_EQ(images_loaded_in_chromium(page), (std::array<int, 2>{int(images.size()), 1}));
  std::filesystem::rename(moved + ".away", moved);
  // Measured on curved-tube coarse (its top 2400 pixels): 4.6 % of the
  // pixels drawn, 2.2 % colourful; the same page without its pictures
  // (their alt texts) 4.5 % and 0.07 %; a blank page none.
  const Ink ink = screenshot_ink(page, screenshot, 1400, 2400);
  EXPECT_GT(ink.share, 0.01) << "a blank page: " << screenshot;
  EXPECT_GT(ink.colourful, 0.005) << "no picture shown: " << screenshot;
}

}  // namespace tunica::testing
