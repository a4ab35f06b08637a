// Shared by the pipeline tests: make with the executables already built.
#pragma once
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace tunica::testing {

/// The make command line for Makefile.cases with outputs under `runs` (a
/// temp folder) and the executables already built (NO_BUILD).
inline std::string make(const std::string& runs, const std::string& args) {
  return "make --no-print-directory -C " TUNICA_SOURCE_DIR " -f Makefile.cases NO_BUILD=1 BUILD=" +
         std::filesystem::path(TUNICA_BIN_DIR).parent_path().string() + " RUNS=" + runs + " " + args;
}

/// cases/straight-tube/case.yaml with its scene.wall set to `wall`.
inline std::string straight_tube_case_with_wall(const std::string& wall) {
  std::ifstream in(std::string(TUNICA_SOURCE_DIR) + "/cases/straight-tube/case.yaml");
  std::stringstream s;
  s << in.rdbuf();
  std::string text = s.str();
  const size_t at = text.find("wall: neo-hookean");
  EXPECT_NE(at, std::string::npos) << "cases/straight-tube/case.yaml changed";
  if (at != std::string::npos) text.replace(at, 17, "wall: " + wall);
  return text;
}

}  // namespace tunica::testing
