// The step log of long stages (core/step_log.hpp): the records, the JSON, the
// memory amounts a user writes, the expected times and the time left.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <thread>
#include <vector>

#include "core/step_log.hpp"

namespace tunica {
namespace {

TEST(StepLog, ParsesMemoryAmounts) {
  EXPECT_EQ(parse_bytes("8 GB"), 8LL << 30);
  EXPECT_EQ(parse_bytes("1.5GB"), (3LL << 30) / 2);
  EXPECT_EQ(parse_bytes("500 MB"), 500LL << 20);
  EXPECT_EQ(parse_bytes("2 GiB"), 2LL << 30);
  for (const char* bad : {"", "GB", "-1 GB", "8 TB", "8", "8 GB extra"}) EXPECT_THROW(parse_bytes(bad), std::invalid_argument) << bad;
}

TEST(StepLog, RecordsNestedAndSuccessiveStepsWithTheirPeakMemory) {
  const auto file = std::filesystem::temp_directory_path() / ("tunica-step-log-" + std::to_string(::getpid()) + ".json");
  {
    StepLog log("test", 0, 30);
    EXPECT_EQ(StepLog::current(), &log);
    auto outer = log.step("outer");
    auto inner = StepLog::mark("first");
    std::vector<char> block(64 << 20, 1);  // 64 MB touched inside "first" only
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    inner.close();
    block.clear(), block.shrink_to_fit();
    auto second = StepLog::mark("second");
    second.close();
    outer.close();
    ASSERT_EQ(log.records().size(), 3u);
    EXPECT_EQ(log.records()[0].name, "outer");
    EXPECT_EQ(log.records()[1].name, "first");
    EXPECT_EQ(log.records()[2].name, "second");
    EXPECT_GE(log.records()[1].seconds, 0.04);
    // The 64 MB are in the first step's peak and in the enclosing step's.
    EXPECT_GE(log.records()[1].peak_bytes, log.records()[2].peak_bytes + (48 << 20));
    EXPECT_GE(log.records()[0].peak_bytes, log.records()[1].peak_bytes);
    log.write_json(file.string());
  }
  EXPECT_EQ(StepLog::current(), nullptr);
  const auto no_log = StepLog::mark("nowhere");  // library code run without a log: nothing happens
  const auto j = nlohmann::json::parse(std::ifstream(file));
  ASSERT_EQ(j["steps"].size(), 3u);
  EXPECT_EQ(j["steps"][1]["step"], "first");
  EXPECT_GT(j["peak_memory_mb"].get<double>(), 64);
  EXPECT_TRUE(j["max_memory_mb"].is_null());
  std::filesystem::remove(file);
}

TEST(StepLog, ThenEndsOneStepAndStartsTheNext) {
  StepLog log("test", 0, 30);
  auto s = StepLog::mark("a");
  s.then("b");
  s.then("c");
  s.close();
  ASSERT_EQ(log.records().size(), 3u);
  EXPECT_EQ(log.records()[2].name, "c");
}

TEST(StepLog, ExpectedStepsGiveTheTimeLeftAtThisMachinesSpeed) {
  StepLog log("test", 0, 30);
  EXPECT_LT(log.time_left().in_all, 0);  // nothing expected: unknown
  EXPECT_EQ(log.speed(), 1.0);
  auto s = StepLog::mark("a");
  std::this_thread::sleep_for(std::chrono::milliseconds(20));
  s.close();
  // "a" is done and had no expectation: it takes its own; "b" and "c" are to come.
  log.expect({{"a", 0.5}, {"b", 8}, {"c", 2}});
  ASSERT_EQ(log.records().size(), 1u);
  EXPECT_EQ(log.records()[0].expected, 0.5);
  // The machine ran "a" in seconds / 0.5 of the reference (within [1/4, 4]).
  const double speed = std::clamp(log.records()[0].seconds / 0.5, 0.25, 4.0);
  EXPECT_DOUBLE_EQ(log.speed(), speed);
  EXPECT_DOUBLE_EQ(log.time_left().in_all, speed * 10);
  EXPECT_LT(log.time_left().in_step, 0);  // no step running
  s.then("c");  // "b" passed over: skipped
  ASSERT_EQ(log.records().size(), 2u);
  EXPECT_EQ(log.records()[1].expected, 2);
  const auto left = log.time_left();
  EXPECT_LE(left.in_step, speed * 2);
  EXPECT_GT(left.in_step, speed * 2 - 1);  // a second into "c" at most
  EXPECT_DOUBLE_EQ(left.in_all, left.in_step);
  s.close();
  // A second pass over the steps: a new call gives them again.
  log.expect({{"a", 0.5}, {"b", 8}, {"c", 2}});
  EXPECT_DOUBLE_EQ(log.time_left().in_all, log.speed() * 10.5);
  s.then("a");
  EXPECT_EQ(log.records().back().expected, 0.5);
  s.close();
}

TEST(StepLog, SpeedNeedsHalfASecondOfExpectedStepsAndStaysWithinFourTimes) {
  StepLog log("test", 0, 30);
  log.expect({{"quick", 0.1}, {"slow", 100}});
  auto s = StepLog::mark("quick");
  std::this_thread::sleep_for(std::chrono::milliseconds(30));
  s.then("slow");
  EXPECT_EQ(log.speed(), 1.0);  // 0.1 s expected is too little to judge by
  s.close();
  // "slow" ran in far less than its 100 s: the speed is capped at 1/4.
  EXPECT_EQ(log.speed(), 0.25);
}

}  // namespace
}  // namespace tunica
