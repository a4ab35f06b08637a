// Helpers shared by the io tests: a scratch folder and whole-file text I/O.
#pragma once
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

namespace tunica::io::test {

namespace fs = std::filesystem;

/// SimVascular's demo project, carried by the repository (cases/simvascular-demo/README.md).
inline const std::string kDemo = TUNICA_SOURCE_DIR "/cases/simvascular-demo";

inline std::string slurp(const std::string& file) {
  std::ifstream in(file);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

inline void spit(const std::string& file, const std::string& text) { std::ofstream(file) << text; }

// A fresh folder per test, removed afterwards.
class ScratchTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() /
           ("tunica-io-" + std::to_string(::getpid()) + "-" + info->test_suite_name() + "-" +
            info->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string at(const std::string& name) const { return (dir_ / name).string(); }

  fs::path dir_;
};

}  // namespace tunica::io::test
