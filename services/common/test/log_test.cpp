// Tests for the one logging setup: the progress line and the level option.

#include "petrel/services/log.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <spdlog/spdlog.h>

#include <chrono>

namespace petrel::services {
namespace {

using ::testing::HasSubstr;

TEST(LogTest, DurationsReadLikeAClock) {
  EXPECT_EQ(FormatDuration(12.46), "12.5s");
  EXPECT_EQ(FormatDuration(185), "3m05s");
  EXPECT_EQ(FormatDuration(3720), "1h02m");
  EXPECT_EQ(FormatDuration(-1), "?");
}

TEST(LogTest, ProgressWithATotalSaysPercentAndTimeLeft) {
  const Progress p("run", 8);
  // 2 of 8 in 30 s: 6 more at 15 s each.
  EXPECT_EQ(p.Line(2, 30.0, ""), "run: 25% (2 of 8), 30.0s, ETA 1m30s");
  EXPECT_EQ(p.Line(8, 120.0, "all passed"), "run: 100% (8 of 8), 2m00s, all passed");
}

TEST(LogTest, ProgressWithoutATotalSaysCountAndRate) {
  const Progress p("state space");
  EXPECT_EQ(p.Line(5000, 2.0, "1200 to do"), "state space: 5000 done, 2.0s, 2500/s, 1200 to do");
}

TEST(LogTest, ProgressLogsOnEveryTenthAndOtherwiseWaitsForTheInterval) {
  Progress p("work", 100, std::chrono::hours(1), std::chrono::milliseconds(0));
  EXPECT_FALSE(p.Update(5));
  EXPECT_TRUE(p.Update(10));
  EXPECT_FALSE(p.Update(19));
  EXPECT_TRUE(p.Update(35));
  EXPECT_FALSE(p.Update(39));
}

TEST(LogTest, ShortWorkSaysNothing) {
  Progress p("work", 100, std::chrono::milliseconds(0), std::chrono::hours(1));
  EXPECT_FALSE(p.Update(50));
  EXPECT_FALSE(p.Update(100));
}

TEST(LogTest, LogLevelOptionSetsTheLevelAndRefusesOtherNames) {
  InitLogging("log_test");
  CLI::App app;
  AddLogOptions(&app);
  const char* debug[] = {"log_test", "--log-level", "debug"};
  app.parse(3, debug);
  EXPECT_EQ(spdlog::get_level(), spdlog::level::debug);
  InitLogging("log_test renamed");  // keeps the level
  EXPECT_EQ(spdlog::default_logger()->name(), "log_test renamed");
  EXPECT_EQ(spdlog::get_level(), spdlog::level::debug);
  const char* bad[] = {"log_test", "--log-level", "loud"};
  EXPECT_THROW(app.parse(3, bad), CLI::ValidationError);
  const char* off[] = {"log_test", "--log-level", "off"};
  app.parse(3, off);
  EXPECT_EQ(spdlog::get_level(), spdlog::level::off);
  spdlog::set_level(spdlog::level::info);
}

}  // namespace
}  // namespace petrel::services
