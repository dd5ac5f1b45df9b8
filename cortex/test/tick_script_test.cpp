// Tests for cortex/src/tick_script.cpp.

#include "petrel/cortex/tick_script.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "petrel/cortex/diagnostic.h"

namespace petrel::cortex {
namespace {

using testing::ElementsAre;
using testing::HasSubstr;
using testing::Pair;

TEST(TickScriptTest, ReadsTicks) {
  const TickScript dut = ParseTickScript(R"(# warm up
-
IsRunning=1 GameStarted=true   # the referee starts the game
!FoulTaken SeeBall=0 *3 ?action.Kick ?!action.Stop

)",
                                         "s.txt");
  ASSERT_EQ(dut.ticks.size(), 3u);
  EXPECT_EQ(dut.ticks[0].line, 2);
  EXPECT_TRUE(dut.ticks[0].predicates.empty());
  EXPECT_THAT(dut.ticks[1].predicates,
              ElementsAre(Pair("IsRunning", true), Pair("GameStarted", true)));
  EXPECT_EQ(dut.ticks[2].repeat, 3);
  EXPECT_THAT(dut.ticks[2].events, ElementsAre("FoulTaken"));
  EXPECT_THAT(dut.ticks[2].predicates, ElementsAre(Pair("SeeBall", false)));
  EXPECT_THAT(dut.ticks[2].expect_marked, ElementsAre("action.Kick"));
  EXPECT_THAT(dut.ticks[2].expect_unmarked, ElementsAre("action.Stop"));
}

TEST(TickScriptTest, ChecksPlacesWithAnInstanceSuffix) {
  // '#' starts a comment only at the start of a token.
  const TickScript dut = ParseTickScript("- ?action.Stop#2 ?!macro.TakeFoul#3 # not #4\n", "s.txt");
  ASSERT_EQ(dut.ticks.size(), 1u);
  EXPECT_THAT(dut.ticks[0].expect_marked, ElementsAre("action.Stop#2"));
  EXPECT_THAT(dut.ticks[0].expect_unmarked, ElementsAre("macro.TakeFoul#3"));
}

TEST(TickScriptTest, ReportsEveryBadToken) {
  try {
    ParseTickScript("SeeBall=maybe\nok=1 *0\n!\nwhat\n", "s.txt");
    FAIL() << "loaded";
  } catch (const LoadError& e) {
    EXPECT_EQ(e.diagnostics().size(), 4u);
    EXPECT_THAT(e.what(), HasSubstr("s.txt:1: error: bad predicate value 'SeeBall=maybe'"));
    EXPECT_THAT(e.what(), HasSubstr("s.txt:2: error: bad repeat count '*0'"));
    EXPECT_THAT(e.what(), HasSubstr("s.txt:3: error: bad event '!'"));
    EXPECT_THAT(e.what(), HasSubstr("s.txt:4: error: unknown token 'what'"));
  }
  EXPECT_THROW(ReadTickScript("/nonexistent.script"), LoadError);
}

}  // namespace
}  // namespace petrel::cortex
