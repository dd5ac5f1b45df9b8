// Tests for services/robot/service/pass_choice_file.cpp: the GSPN's
// pass-choice table, the repository's and broken ones.
#include "service/pass_choice_file.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace petrel::services {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

const std::string kRepositoryTable =
    std::string(PETREL_SOURCE_DIR) + "/cortex/nets/analysis/case2/pass_choice.json";

std::string Write(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + "/pass_choice_" + name + ".json";
  std::ofstream(path) << text;
  return path;
}

// The committed table (pass_choice.py) reads, and it is not one answer for
// every situation: each pass is the better one somewhere.
TEST(PassChoiceFileTest, TheRepositorysTableReadsAndTellsSituationsApart) {
  const auto table = ReadPassChoiceTable(kRepositoryTable);
  EXPECT_GT(table->horizon_s, 0.0);
  int short_better = 0, long_better = 0;
  for (const auto& row : table->odds) {
    for (const wisdom::PassOdds& o : row) {
      EXPECT_GT(o.short_pass, 0.0);
      EXPECT_GT(o.long_pass, 0.0);
      short_better += o.short_pass >= o.long_pass ? 1 : 0;
      long_better += o.long_pass > o.short_pass ? 1 : 0;
    }
  }
  EXPECT_GT(short_better, 0);
  EXPECT_GT(long_better, 0);
}

std::string Table(const std::string& odds_row) {
  std::string rows;
  for (int i = 0; i < 6; ++i) rows += std::string(i ? ", " : "") + odds_row;
  return R"({"horizon_s": 10, "cells": ["X1Y1", "X2Y1", "X1Y2", "X2Y2", "X1Y3", "X2Y3"],
             "odds": [)" +
         rows + "]}";
}

TEST(PassChoiceFileTest, ABrokenTableIsRefusedNamingFileAndField) {
  const std::string row =
      "[[0.1, 0.2], [0.1, 0.2], [0.1, 0.2], [0.1, 0.2], [0.1, 0.2], [0.1, 0.2]]";
  EXPECT_DOUBLE_EQ(ReadPassChoiceTable(Write("good", Table(row)))->odds[5][5].long_pass, 0.2);
  const std::string bad_p = Write("bad_p", Table(std::string(row).replace(1, 10, "[0.1, 1.2]")));
  EXPECT_THAT([&] { (void)ReadPassChoiceTable(bad_p); },
              ThrowsMessage<std::runtime_error>(
                  HasSubstr(bad_p + ": odds[0][0]: [0.1,1.2] (expected probabilities in [0, 1])")));
  const std::string short_row = Write("short_row", Table("[[0.1, 0.2]]"));
  EXPECT_THAT([&] { (void)ReadPassChoiceTable(short_row); },
              ThrowsMessage<std::runtime_error>(HasSubstr(short_row + ": odds[0]: not 6 entries")));
  const std::string cells =
      Write("cells", std::string(Table(row)).replace(Table(row).find("X2Y1"), 4, "X9Y9"));
  EXPECT_THAT([&] { (void)ReadPassChoiceTable(cells); },
              ThrowsMessage<std::runtime_error>(HasSubstr(cells + ": cells[1]: \"X9Y9\"")));
  const std::string horizon = Write("horizon", "{\"horizon_s\": 0}");
  EXPECT_THAT([&] { (void)ReadPassChoiceTable(horizon); },
              ThrowsMessage<std::runtime_error>(
                  HasSubstr(horizon + ": horizon_s: 0 (expected a number of seconds > 0)")));
  const std::string garbage = Write("garbage", "{odds");
  EXPECT_THAT([&] { (void)ReadPassChoiceTable(garbage); },
              ThrowsMessage<std::runtime_error>(HasSubstr(garbage + ": not JSON")));
  EXPECT_THAT([] { (void)ReadPassChoiceTable("/nonexistent/odds.json"); },
              ThrowsMessage<std::runtime_error>(HasSubstr("/nonexistent/odds.json: cannot open")));
}

}  // namespace
}  // namespace petrel::services
