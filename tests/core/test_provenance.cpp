// provenance.json (core/provenance.hpp): SHA-256 against the FIPS 180-2
// vectors and sha256sum's digest written into the literal below, the entry
// run_tool writes (command, inputs, the case's sections and named files),
// two tools of one folder merged, the same run giving the same bytes, and
// nothing written for a failed run or a tool without an output folder.
#include "core/provenance.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include "core/config.hpp"
#include "core/error.hpp"
#include "core/progress.hpp"
#include "core/tool.hpp"

namespace fs = std::filesystem;

namespace {

fs::path scratch(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("tunica-provenance-" + name + "-" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

void write(const fs::path& p, const std::string& text) { std::ofstream(p) << text; }

std::string read(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// A tool with --case, --level, --in (a file), --out, --fast (a flag).
int run(const std::string& tool, std::vector<std::string> args, const std::function<void()>& body = [] {}) {
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  std::string case_file, level = "coarse", in, out;
  bool fast = false;
  return tunica::run_tool(tool, "test tool", int(argv.size()), argv.data(),
                          [&](CLI::App& app) {
                            app.add_option("--case", case_file, "case.yaml");
                            app.add_option("--level", level, "level");
                            app.add_option("--in", in, "an input");
                            app.add_option("--out", out, "output folder");
                            app.add_flag("--fast", fast, "a flag");
                          },
                          body);
}

TEST(Provenance, Sha256OfTheStandardVectors) {
  EXPECT_EQ(tunica::text_sha256("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  EXPECT_EQ(tunica::text_sha256(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  const fs::path d = scratch("sha");
  write(d / "f.txt", "tunica\n");
  EXPECT_EQ(tunica::file_sha256((d / "f.txt").string()), "5dfb8061c5b172431c343eab7d3c4a325952bf3987b1fc0b46c44ca6807563ad");  // sha256sum's
  EXPECT_THROW(tunica::file_sha256((d / "missing").string()), tunica::InputError);
  fs::remove_all(d);
}

TEST(Provenance, RecordsCommandInputsAndTheCase) {
  const fs::path d = scratch("entry");
  write(d / "flow.csv", "0,1\n1,1\n");
  write(d / "case.yaml", "name: p\nfluid: {inlet: {flow: {type: table, file: flow.csv}}}\nmesh: {size: {coarse: 0.1, fine: 0.05}}\n");
  write(d / "lumen.vtp", "surface");
  fs::create_directories(d / "out");
  ASSERT_EQ(run("tunica-a", {"t", "--case", (d / "case.yaml").string(), "--in", (d / "lumen.vtp").string(), "--out",
                             (d / "out").string(), "--fast"}),
            0);
  const nlohmann::json all = nlohmann::json::parse(read(d / "out" / "provenance.json"));
  const nlohmann::json& e = all.at("tunica-a");
  EXPECT_EQ(e.at("version").get<std::string>().rfind(tunica::version(), 0), 0u);
  EXPECT_EQ(e.at("command").back(), "--fast");
  EXPECT_EQ(e.at("inputs").at((d / "lumen.vtp").string()), tunica::text_sha256("surface"));
  EXPECT_EQ(e.at("inputs").at((d / "case.yaml").string()), tunica::file_sha256((d / "case.yaml").string()));
  EXPECT_FALSE(e.at("inputs").contains((d / "out").string()));
  const nlohmann::json& c = e.at("case");
  EXPECT_EQ(c.at("level"), "coarse");
  // The mesh section's stamp, tunica-config's text for make (its level map kept).
  const tunica::CaseConfig config = tunica::CaseConfig::load((d / "case.yaml").string(), "coarse");
  const std::string stamp = "# mesh of " + (d / "case.yaml").string() + "\n{size: {coarse: 0.1, fine: 0.05}}\n";
  EXPECT_EQ(tunica::section_stamp(config, "mesh"), stamp);
  EXPECT_EQ(c.at("sections").at("mesh"), tunica::text_sha256(stamp));
  EXPECT_EQ(c.at("files").at((d / "flow.csv").lexically_normal().string()), tunica::text_sha256("0,1\n1,1\n"));
  fs::remove_all(d);
}

TEST(Provenance, ToolsOfOneFolderMergeAndTheSameRunGivesTheSameBytes) {
  const fs::path d = scratch("merge");
  write(d / "a.txt", "a");
  const std::string out = d.string();
  ASSERT_EQ(run("tunica-a", {"t", "--in", (d / "a.txt").string(), "--out", out}), 0);
  ASSERT_EQ(run("tunica-b", {"t", "--out", out}), 0);
  const std::string first = read(d / "provenance.json");
  const nlohmann::json all = nlohmann::json::parse(first);
  EXPECT_TRUE(all.contains("tunica-a"));
  EXPECT_TRUE(all.contains("tunica-b"));
  ASSERT_EQ(run("tunica-a", {"t", "--in", (d / "a.txt").string(), "--out", out}), 0);
  EXPECT_EQ(read(d / "provenance.json"), first);
  // A changed input changes its digest: a stale result is seen.
  write(d / "a.txt", "b");
  ASSERT_EQ(run("tunica-a", {"t", "--in", (d / "a.txt").string(), "--out", out}), 0);
  EXPECT_NE(read(d / "provenance.json"), first);
  fs::remove_all(d);
}

TEST(Provenance, NothingForAFailedRunOrWithoutAnOutputFolder) {
  const fs::path d = scratch("none");
  EXPECT_EQ(run("tunica-a", {"t", "--out", d.string()}, [] { throw tunica::InputError("f", "", "bad"); }), 1);
  EXPECT_FALSE(fs::exists(d / "provenance.json"));
  EXPECT_EQ(run("tunica-a", {"t", "--out", (d / "file.txt").string()}), 0);  // not a folder
  EXPECT_EQ(run("tunica-a", {"t"}), 0);
  EXPECT_FALSE(fs::exists(d / "provenance.json"));
  fs::remove_all(d);
}

// tool-log.json (core/tool_log.hpp): the run's time, peak memory and its
// own warnings; an --out file's folder; none in a hidden folder (make's
// .sections/) or for a failed run.
TEST(ToolLog, RecordsTheRunsTimeMemoryAndWarnings) {
  const fs::path d = scratch("tool-log");
  tunica::log_warning("a warning of an earlier run in this process");
  ASSERT_EQ(run("tunica-a", {"t", "--out", d.string()},
                [] {
                  tunica::log_warning("3 elements across the wall were asked");
                  std::this_thread::sleep_for(std::chrono::milliseconds(120));
                }),
            0);
  const nlohmann::json e = nlohmann::json::parse(read(d / "tool-log.json")).at("tunica-a");
  EXPECT_GE(e.at("seconds").get<double>(), 0.12);
  EXPECT_LT(e.at("seconds").get<double>(), 60);
  EXPECT_GT(e.at("peak_memory_mb").get<double>(), 1) << "a process holds more than a megabyte";
  EXPECT_EQ(e.at("warnings"), nlohmann::json::array({"3 elements across the wall were asked"}));
  EXPECT_FALSE(e.contains("output"));
  fs::create_directories(d / "sub" / ".sections");
  ASSERT_EQ(run("tunica-b", {"t", "--out", (d / "sub" / "prestress.h5").string()}), 0);
  EXPECT_EQ(nlohmann::json::parse(read(d / "sub" / "tool-log.json")).at("tunica-b").at("output"), "prestress.h5");
  ASSERT_EQ(run("tunica-c", {"t", "--out", (d / "sub" / ".sections" / "mesh.yaml").string()}), 0);
  EXPECT_FALSE(fs::exists(d / "sub" / ".sections" / "tool-log.json")) << "make's bookkeeping";
  EXPECT_EQ(run("tunica-d", {"t", "--out", (d / "failed").string()}, [&] {
              fs::create_directories(d / "failed");
              throw tunica::NumericalError("step 1", 1e3, "diverged");
            }),
            2);
  EXPECT_FALSE(fs::exists(d / "failed" / "tool-log.json"));
  fs::remove_all(d);
}

// A tool that reads a folder holding its own output folder (tunica-report
// of a run, into the run's report/) does not hash its own outputs.
TEST(Provenance, AnOutputFolderInsideAnInputFolderIsNotAnInput) {
  const fs::path d = scratch("nested");
  write(d / "mesh.msh", "mesh");
  fs::create_directories(d / "report");
  write(d / "report" / "old.png", "picture");
  ASSERT_EQ(run("tunica-a", {"t", "--in", d.string(), "--out", (d / "report").string()}), 0);
  const std::string first = read(d / "report" / "provenance.json");
  const nlohmann::json inputs = nlohmann::json::parse(first).at("tunica-a").at("inputs");
  EXPECT_TRUE(inputs.contains((d / "mesh.msh").string())) << inputs.dump(1);
  for (const auto& [file, digest] : inputs.items()) EXPECT_EQ(file.find("/report/"), std::string::npos) << file;
  ASSERT_EQ(run("tunica-a", {"t", "--in", d.string(), "--out", (d / "report").string()}), 0);
  EXPECT_EQ(read(d / "report" / "provenance.json"), first) << "its own outputs changed its record";
  fs::remove_all(d);
}

}  // namespace
