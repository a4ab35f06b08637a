// The fuzz targets (fuzz_targets.hpp) in the ordinary build: every input a
// fuzzing run found wrong, kept in tests/fuzz/regressions/<target>/, is now
// read or refused with an InputError; the shipped cases' own files are read;
// empty and cut-short input is refused, never crashes.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "../support/testing.hpp"
#include "fuzz_targets.hpp"

namespace tunica::testing {
namespace {

namespace fs = std::filesystem;

std::string bytes_of(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

bool read(const std::string& target, const std::string& dir, const std::string& bytes) {
  return fuzz::run_target(target, dir, reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
}

TEST(FuzzRegressions, EveryKeptInputIsReadOrRefusedWithAnInputError) {
  TempDir dir("fuzz-regressions");
  const fs::path kept = fs::path(TUNICA_SOURCE_DIR) / "tests/fuzz/regressions";
  int inputs = 0;
  for (const auto& [target, run] : fuzz::targets()) {
    if (!fs::is_directory(kept / target)) continue;
    for (const auto& e : fs::directory_iterator(kept / target)) {
      if (!e.is_regular_file() || e.path().filename() == "README.md") continue;
      ++inputs;
      EXPECT_NO_THROW(read(target, dir.str(), bytes_of(e.path()))) << target << ": " << e.path();
    }
  }
  std::printf("  %d kept inputs replayed\n", inputs);
}

// The shipped cases' files are read (a target that refused its own seeds
// would fuzz nothing but the refusal); cut at half, a third, one byte,
// they are refused or read, never anything else.
TEST(FuzzRegressions, TheShippedFilesAreReadAndTheirCutsRefused) {
  TempDir dir("fuzz-seeds");
  const fs::path cases = fs::path(TUNICA_SOURCE_DIR) / "cases";
  std::vector<std::pair<std::string, fs::path>> seeds = {
      {"simvascular_pth", cases / "simvascular-demo/Paths/aorta.pth"},
      {"simvascular_ctgr", cases / "simvascular-demo/Segmentations/aorta.ctgr"},
      {"waveform_table", cases / "curved-tube/pulse-flow.csv"}};
  for (const auto& e : fs::directory_iterator(cases))  // (a case that extends another needs its base beside it)
    if (fs::exists(e.path() / "case.yaml") && bytes_of(e.path() / "case.yaml").find("\nextends:") == std::string::npos)
      seeds.push_back({"case_yaml", e.path() / "case.yaml"});
  for (const auto& [target, file] : seeds) {
    ASSERT_TRUE(fs::exists(file)) << file;
    const std::string bytes = bytes_of(file);
    EXPECT_TRUE(read(target, dir.str(), bytes)) << target << " refused " << file;
    for (size_t cut : {bytes.size() / 2, bytes.size() / 3, size_t(1)})
      EXPECT_NO_THROW(read(target, dir.str(), bytes.substr(0, cut))) << target << ": " << file << " cut at " << cut;
  }
  // The HDF5 targets' own seeds (written for the mesh they read them with) are read.
  fuzz::write_h5_seeds(dir / "seed-fibers.h5", dir / "seed-prestress.h5");
  EXPECT_TRUE(read("fibers_h5", dir.str(), bytes_of(dir / "seed-fibers.h5")));
  EXPECT_TRUE(read("prestress_h5", dir.str(), bytes_of(dir / "seed-prestress.h5")));
  const std::string fibres = bytes_of(dir / "seed-fibers.h5");
  for (size_t cut : {fibres.size() / 2, size_t(100)})
    EXPECT_NO_THROW(read("fibers_h5", dir.str(), fibres.substr(0, cut))) << "cut at " << cut;
  // An empty data file is refused; an empty case.yaml is a case of no
  // sections (each stage then names the section it lacks).
  for (const auto& [target, run] : fuzz::targets())
    if (target != "case_yaml") EXPECT_FALSE(read(target, dir.str(), "")) << target << " read an empty file";
}

}  // namespace
}  // namespace tunica::testing
