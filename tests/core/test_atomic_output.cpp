#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "core/atomic_output.hpp"

namespace fs = std::filesystem;

namespace {

fs::path fresh_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() /
                     ("tunica_atomic_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  return d;
}

void write(const std::string& path, const std::string& text) { std::ofstream(path) << text; }

size_t entries(const fs::path& d) {
  return std::distance(fs::directory_iterator(d), fs::directory_iterator());
}

}  // namespace

TEST(AtomicOutput, TemporaryKeepsExtensionAndFolderIsCreated) {
  const fs::path d = fresh_dir("ext");
  tunica::OutputSet out;
  const fs::path tmp = out.add((d / "sub" / "lumen.vtp").string());
  EXPECT_TRUE(fs::is_directory(d / "sub"));
  EXPECT_EQ(tmp.parent_path(), d / "sub");
  EXPECT_EQ(tmp.extension(), ".vtp");
  EXPECT_EQ(tmp.filename().string(), ".lumen.tmp." + std::to_string(::getpid()) + ".vtp");
  fs::remove_all(d);
}

TEST(AtomicOutput, TemporariesVanishWithoutCommit) {
  const fs::path d = fresh_dir("nocommit");
  {
    tunica::OutputSet out;
    write(out.add((d / "a.vtp").string()), "a");
    write(out.add((d / "b.txt").string()), "b");
    EXPECT_EQ(entries(d), 2u);
  }
  EXPECT_EQ(entries(d), 0u);
  fs::remove_all(d);
}

TEST(AtomicOutput, CommitPutsEveryFileInPlace) {
  const fs::path d = fresh_dir("commit");
  fs::create_directories(d);
  write((d / "a.vtp").string(), "old");
  {
    tunica::OutputSet out;
    write(out.add((d / "a.vtp").string()), "new a");
    write(out.add((d / "b.txt").string()), "b");
    EXPECT_EQ(out.final_paths().size(), 2u);
    out.commit();
  }
  EXPECT_EQ(entries(d), 2u);  // no temporary left
  std::ifstream in(d / "a.vtp");
  std::string s;
  std::getline(in, s);
  EXPECT_EQ(s, "new a");
  EXPECT_TRUE(fs::exists(d / "b.txt"));
  fs::remove_all(d);
}

TEST(AtomicOutput, NoFinalFileAfterAnException) {
  const fs::path d = fresh_dir("throw");
  try {
    tunica::OutputSet out;
    write(out.add((d / "mesh.vtu").string()), "half");
    throw std::runtime_error("solver failed");
  } catch (const std::runtime_error&) {
  }
  EXPECT_FALSE(fs::exists(d / "mesh.vtu"));
  EXPECT_EQ(entries(d), 0u);
  fs::remove_all(d);
}

TEST(AtomicOutput, CommitRefusesAnUnwrittenOutputAndCommitsNothing) {
  const fs::path d = fresh_dir("unwritten");
  {
    tunica::OutputSet out;
    write(out.add((d / "a.vtp").string()), "a");
    out.add((d / "b.vtp").string());  // never written
    EXPECT_THROW(out.commit(), std::runtime_error);
  }
  EXPECT_EQ(entries(d), 0u);
  fs::remove_all(d);
}
