// The step log of long stages (core/step_log.hpp): the records, the JSON, the
// memory amounts a user writes.
#include <gtest/gtest.h>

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

}  // namespace
}  // namespace tunica
