// Bad input to the case pipeline's first door (issue: foundation): each is
// refused with exit code 1, a message naming the file and the record, and no
// output file.
#include <gtest/gtest.h>

#include <filesystem>
#include <regex>

#include "../support/testing.hpp"

using namespace tunica::testing;
namespace fs = std::filesystem;

namespace {

// A real-data style case: SimVascular files in the case folder, no generator.
class BadCaseInput : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::make_unique<TempDir>("badcase");
    const auto r = run(bin("tunica-case") + " --kind straight-tube --out " + (*dir_ / "gen"));
    ASSERT_EQ(r.code, 0) << r.output;
    fs::create_directories(*dir_ / "case");
    fs::copy(*dir_ / "gen/Paths", *dir_ / "case/Paths");
    fs::copy(*dir_ / "gen/Segmentations", *dir_ / "case/Segmentations");
    write_file(*dir_ / "case/case.yaml", "name: real\ngeometry:\n  branches: [tube]\n");
  }
  std::string ctgr() const { return *dir_ / "case/Segmentations/tube.ctgr"; }
  std::string text(const std::string& f) const {
    std::ifstream in(f);
    return std::string((std::istreambuf_iterator<char>(in)), {});
  }
  // Both entry points refuse: the input stage and the loft.
  void expect_refused(const std::vector<std::string>& fragments) {
    for (const std::string cmd :
         {bin("tunica-case") + " --from-case " + (*dir_ / "case/case.yaml") + " --out " + (*dir_ / "out"),
          bin("tunica-spline") + " --case " + (*dir_ / "case/case.yaml") + " --out " + (*dir_ / "out")}) {
      const auto r = run(cmd);
      EXPECT_EQ(r.code, 1) << cmd << "\n" << r.output;
      for (const auto& f : fragments) EXPECT_NE(r.output.find(f), std::string::npos) << "missing '" << f << "' in: " << r.output;
      EXPECT_TRUE(!fs::exists(*dir_ / "out") || fs::is_empty(*dir_ / "out")) << "output written: " << cmd;
    }
  }
  std::unique_ptr<TempDir> dir_;
};

}  // namespace

TEST_F(BadCaseInput, MalformedXmlNamesFileAndLine) {
  std::string t = text(ctgr());
  t.replace(t.find("</contour_points>"), 17, "</contour_pts>");
  write_file(ctgr(), t);
  expect_refused({"tube.ctgr", "line"});
}

TEST_F(BadCaseInput, CtgrWhosePathNameMatchesNoPath) {
  std::string t = text(ctgr());
  t = std::regex_replace(t, std::regex("path_name=\"tube\""), "path_name=\"nowhere\"");
  t = std::regex_replace(t, std::regex("path_id=\"[0-9]+\""), "path_id=\"999\"");
  write_file(ctgr(), t);
  expect_refused({"tube.ctgr", "nowhere"});
}

TEST_F(BadCaseInput, ContourWithFewerThanThreePoints) {
  std::string t = text(ctgr());
  // Keep only the first two points of the first contour.
  const auto begin = t.find("<contour_points>");
  const auto end = t.find("</contour_points>", begin);
  std::string block = t.substr(begin, end - begin);
  size_t cut = 0;
  for (int k = 0; k < 3; ++k) cut = block.find("<point ", cut + 1);
  t.replace(begin, end - begin, block.substr(0, cut));
  write_file(ctgr(), t);
  expect_refused({"tube.ctgr", "contour 0", "3"});
}

TEST_F(BadCaseInput, UnknownKeyWithClosestSuggestion) {
  write_file(*dir_ / "case/case.yaml", "name: real\ngeometry:\n  branches: [tube]\nlumen:\n  smothing: {method: none}\n");
  const auto r = run(bin("tunica-spline") + " --case " + (*dir_ / "case/case.yaml") + " --out " + (*dir_ / "out"));
  EXPECT_EQ(r.code, 1) << r.output;
  for (const std::string f : {"case.yaml", "smothing", "smoothing"}) EXPECT_NE(r.output.find(f), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(*dir_ / "out/lumen.vtp"));
}

TEST_F(BadCaseInput, ValueWithAWrongUnit) {
  write_file(*dir_ / "case/case.yaml", "name: real\ngeometry:\n  branches: [tube]\nlumen:\n  surface_size: \"80 mmHg\"\n");
  const auto r = run(bin("tunica-spline") + " --case " + (*dir_ / "case/case.yaml") + " --out " + (*dir_ / "out"));
  EXPECT_EQ(r.code, 1) << r.output;
  for (const std::string f : {"case.yaml", "lumen.surface_size", "mmHg"}) EXPECT_NE(r.output.find(f), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(*dir_ / "out/lumen.vtp"));
}

TEST_F(BadCaseInput, CaseFolderThatDoesNotExist) {
  const auto r = run(bin("tunica-spline") + " --case " + (*dir_ / "missing/case.yaml") + " --out " + (*dir_ / "out"));
  EXPECT_EQ(r.code, 1) << r.output;
  EXPECT_NE(r.output.find("missing/case.yaml"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(*dir_ / "out"));
}
