#include <gtest/gtest.h>

#include <stdexcept>

#include "core/error.hpp"
#include "core/progress.hpp"
#include "core/tool.hpp"

namespace {

int run(std::vector<std::string> args, const std::function<void()>& body) {
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  double size = 1;
  return tunica::run_tool("tunica-test", "test tool", int(argv.size()), argv.data(),
                          [&](CLI::App& app) { app.add_option("--size", size, "size (cm)"); },
                          body);
}

}  // namespace

TEST(Errors, Messages) {
  EXPECT_STREQ(tunica::InputError("a.ctgr", "contour 7", "too few points").what(),
               "a.ctgr: contour 7: too few points");
  EXPECT_STREQ(tunica::InputError("a.ctgr", "", "empty").what(), "a.ctgr: empty");
  EXPECT_STREQ(tunica::NumericalError("newton", 0.5, "diverged", "smaller steps").what(),
               "newton: diverged (residual 0.5) hint: smaller steps");
}

TEST(Tool, ExitCodes) {
  EXPECT_EQ(run({"t"}, [] {}), 0);
  EXPECT_EQ(run({"t", "--help"}, [] { FAIL(); }), 0);
  EXPECT_EQ(run({"t", "--version"}, [] { FAIL(); }), 0);
  EXPECT_EQ(run({"t", "--bogus"}, [] { FAIL(); }), 1);
  EXPECT_EQ(run({"t", "--size", "x"}, [] { FAIL(); }), 1);
  EXPECT_EQ(run({"t"}, [] { throw tunica::InputError("f", "", "bad"); }), 1);
  EXPECT_EQ(run({"t"}, [] { throw tunica::NumericalError("s", 1, "nan"); }), 2);
  EXPECT_EQ(run({"t"}, [] { throw std::logic_error("bug"); }), 3);
  EXPECT_EQ(run({"t"}, [] { throw std::string("Gmsh says no"); }), 3);
}

TEST(Progress, Eta) {
  EXPECT_DOUBLE_EQ(tunica::Progress::eta(2.0, 1, 5), 8.0);
  EXPECT_DOUBLE_EQ(tunica::Progress::eta(2.0, 5, 5), 0.0);
  EXPECT_LT(tunica::Progress::eta(2.0, 0, 5), 0);
  tunica::Progress p("testing", 3);
  for (int i = 0; i < 3; ++i) p.step();
  p.done();
  EXPECT_GE(p.elapsed(), 0);
}
