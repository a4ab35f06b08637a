// The study harness (issue 9, bench/study.py): a short ladder writes the CSV,
// the PNG and its section of docs/accuracy-vs-cost.md (rows, the observed
// order, the cheapest rung per error target); a second run interrupted in
// the middle leaves those outputs as they were, whole. (SIGTERM: the harness
// treats it as Ctrl-C; a background job of a script ignores SIGINT.)
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include "../support/testing.hpp"

namespace tunica::testing {
namespace {

namespace fs = std::filesystem;


TEST(StudyHarness, WritesTheFrontAndSurvivesAnInterruption) {
  TempDir dir("study");
  const std::string out = dir / "out", work = dir / "work";
  const std::string study = "/usr/bin/python3 " TUNICA_SOURCE_DIR "/bench/study.py --study inflation-nh --bin " +
                            std::string(TUNICA_BIN_DIR) + " --output " + out + " --work " + work;
  RunResult r = run(study + " --rungs 2");
  ASSERT_EQ(r.code, 0) << r.output;
  const std::string doc = out + "/docs/accuracy-vs-cost.md", png = out + "/docs/accuracy-vs-cost/inflation-nh.png",
                    csv = out + "/bench/results/study-inflation-nh.csv";
  const std::string text = file_text(doc);
  EXPECT_NE(text.find("<!-- study:inflation-nh -->"), std::string::npos);
  EXPECT_NE(text.find("<!-- /study:inflation-nh -->"), std::string::npos);
  EXPECT_NE(text.find("| 0.05 |"), std::string::npos) << text;
  EXPECT_NE(text.find("5 % error:"), std::string::npos);
  EXPECT_EQ(file_text(png).substr(1, 3), "PNG");
  std::istringstream rows(file_text(csv));
  int lines = 0;
  for (std::string line; std::getline(rows, line);) ++lines;
  EXPECT_EQ(lines, 3);  // header + 2 rungs

  // Again, interrupted while the second rung runs: nothing changes.
  const std::string before_doc = file_text(doc), before_png = file_text(png), before_csv = file_text(csv);
  const std::string pid_file = dir / "pid";
  ASSERT_EQ(run("(" + study + " > " + (dir / "second.log") + " 2>&1 & echo $! > " + pid_file + ")").code, 0);
  const std::string pid = [&] {
    std::string p = file_text(pid_file);
    while (!p.empty() && (p.back() == '\n' || p.back() == ' ')) p.pop_back();
    return p;
  }();
  bool second_rung = false;
  for (int k = 0; k < 600 && !second_rung; ++k) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    second_rung = fs::exists(work + "/inflation-nh/rung-1");
  }
  ASSERT_TRUE(second_rung) << file_text(dir / "second.log");
  run("kill -TERM " + pid);
  for (int k = 0; k < 200 && run("kill -0 " + pid).code == 0; ++k)
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  EXPECT_NE(run("kill -0 " + pid).code, 0) << "the study did not stop";
  EXPECT_EQ(file_text(doc), before_doc);
  EXPECT_EQ(file_text(png), before_png);
  EXPECT_EQ(file_text(csv), before_csv);
  for (const auto& folder : {out + "/docs", out + "/docs/accuracy-vs-cost", out + "/bench/results"})
    for (const auto& e : fs::directory_iterator(folder))
      EXPECT_EQ(e.path().filename().string().rfind(".tmp-", 0), std::string::npos) << e.path();
}

}  // namespace
}  // namespace tunica::testing
