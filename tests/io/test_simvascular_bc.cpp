// SimVascular's rcrt.dat (common/io/simvascular_bc.hpp): a file as its GUI
// writes one (two RCR outlets, constant distal pressure at two points) read
// value for value; malformed files refused naming the file and line.
#include <gtest/gtest.h>

#include "../support/testing.hpp"
#include "core/error.hpp"
#include "io/simvascular_bc.hpp"

namespace tunica::testing {
namespace {

TEST(Rcrt, ReadsEachOutletInFileOrder) {
  const TempDir dir("rcrt");
  write_file(dir / "rcrt.dat", "2\n2\n121.0\n0.000152\n1530.5\n0.0 0.0\n1.0 0.0\n2\n330.69\n4.52e-4\n7708.28\n"
                               "0.0 1333.2\n1.0 1333.2\n");
  const auto e = io::read_rcrt(dir / "rcrt.dat");
  ASSERT_EQ(e.size(), 2u);
  EXPECT_EQ(e[0].R_p, 121.0);
  EXPECT_EQ(e[0].C, 0.000152);
  EXPECT_EQ(e[0].R_d, 1530.5);
  EXPECT_EQ(e[0].P_d, 0.0);
  EXPECT_EQ(e[0].line, 2);
  EXPECT_EQ(e[1].R_p, 330.69);
  EXPECT_EQ(e[1].C, 4.52e-4);
  EXPECT_EQ(e[1].R_d, 7708.28);
  EXPECT_EQ(e[1].P_d, 1333.2);
  EXPECT_EQ(e[1].line, 8);
}

TEST(Rcrt, MalformedFilesNameTheFileAndLine) {
  const TempDir dir("rcrt-bad");
  auto record = [&](const std::string& text) {
    write_file(dir / "r.dat", text);
    try {
      io::read_rcrt(dir / "r.dat");
    } catch (const InputError& e) {
      EXPECT_EQ(e.file(), dir / "r.dat");
      return e.record();
    }
    return std::string("no error");
  };
  EXPECT_EQ(record("2\n2\n100\nabc\n1000\n0 0\n1 0\n"), "line 4");           // C not a number
  EXPECT_EQ(record("2\n2\n100\n0\n1000\n0 0\n1 0\n"), "line 3");             // C = 0
  EXPECT_EQ(record("2\n2\n100\n1e-4\n-5\n0 0\n1 0\n"), "line 3");            // R_d < 0
  EXPECT_EQ(record("2\n2\n100\n1e-4\n1000\n0 0\n1 50\n"), "line 7");         // P_d changes in time
  EXPECT_EQ(record("2\n2\n100\n1e-4\n1000\n0 0\n"), "line 6");               // the file ends early
  EXPECT_EQ(record("2\n2\n100\n1e-4\n1000\n0 0\n1 0\ntrailing\n"), "line 8");  // text after the last outlet
  EXPECT_EQ(record("2\n"), "line 1");                                        // no outlet
  EXPECT_EQ(record(""), "line 1");
}

}  // namespace
}  // namespace tunica::testing
