// The libFuzzer driver of one reader (TUNICA_FUZZ_TARGET, a name of
// tests/fuzz/fuzz_targets.hpp): bad input must end in an InputError; any
// other exception escapes and libFuzzer keeps the input as a crash.
#include <hdf5.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>

#include "../fuzz_targets.hpp"

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);  // HDF5's error stack on every refused file is noise here
  // scripts/fuzz.sh: the HDF5 targets' seeds, for the mesh the targets read them with.
  if (const char* corpus = std::getenv("TUNICA_FUZZ_H5_SEEDS")) {
    const std::filesystem::path c(corpus);
    std::filesystem::create_directories(c / "fibers_h5");
    std::filesystem::create_directories(c / "prestress_h5");
    tunica::fuzz::write_h5_seeds((c / "fibers_h5" / "seed-two-tets.h5").string(),
                                 (c / "prestress_h5" / "seed-two-tets.h5").string());
  }
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string dir = [] {
    const auto d = std::filesystem::temp_directory_path() / ("tunica-fuzz-" + std::to_string(::getpid()));
    std::filesystem::create_directories(d);
    return d.string();
  }();
  tunica::fuzz::run_target(TUNICA_FUZZ_TARGET, dir, data, size);
  return 0;
}
