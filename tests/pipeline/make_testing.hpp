// Shared by the pipeline tests: make with the executables already built.
#pragma once
#include <filesystem>
#include <string>

namespace tunica::testing {

/// The make command line for Makefile.cases with outputs under `runs` (a
/// temp folder) and the executables already built (NO_BUILD).
inline std::string make(const std::string& runs, const std::string& args) {
  return "make --no-print-directory -C " TUNICA_SOURCE_DIR " -f Makefile.cases NO_BUILD=1 BUILD=" +
         std::filesystem::path(TUNICA_BIN_DIR).parent_path().string() + " RUNS=" + runs + " " + args;
}

}  // namespace tunica::testing
