// Tests for wisdom/src/predicate_table.cpp.
#include "petrel/wisdom/predicate_table.h"

#include <gtest/gtest.h>

#include <set>
#include <stdexcept>
#include <string>

#include "test_team.h"

namespace petrel::wisdom {
namespace {

using testing::Robot;
using testing::TestConfig;
using testing::TestTeam;

TEST(PredicateTableTest, NamesAreUniqueAndEveryEntryIsDocumented) {
  std::set<std::string> names;
  for (const PredicateInfo& p : AllPredicates()) {
    EXPECT_TRUE(names.insert(p.name).second) << "duplicate " << p.name;
    EXPECT_NE(p.evaluate, nullptr) << p.name;
    EXPECT_GT(std::string(p.doc).size(), 10u) << p.name;
    EXPECT_FALSE(std::string(p.section).empty()) << p.name;
  }
}

// Every predicate issue 5 and the thesis name is in the table.
TEST(PredicateTableTest, EveryPredicateOfTheThesisIsThere) {
  const char* kNames[] = {"ShouldIGo",
                          "ShouldIDefend",
                          "ShouldISupport",
                          "IsRunning",
                          "ClosestToBall",
                          "SecondClosestToBall",
                          "AmIDefender",
                          "GameIsStarted",
                          "GameIsStopped",
                          "DroppedBall",
                          "FoulSituation",
                          "FoulSituationEnded",
                          "OurFoulTaken",
                          "OppFoulTaken",
                          "FoulTimeExpiring",
                          "ShouldITakeFoul",
                          "ShouldIReceiveFoul",
                          "ShouldIFindFoulPosition",
                          "OnlyRobotRunning",
                          "StopFoulCommitment",
                          "PenaltyTaken",
                          "SeeBall",
                          "HasBall",
                          "CloseToBall",
                          "IsAtDribblePosition",
                          "KickerOn",
                          "ShootingOpportunity",
                          "BallInOppGoalArea",
                          "ShouldFindPassPosition",
                          "WeWantLongPass",
                          "IsAtReceiveFoulPosition",
                          "IsAtTakeFoulPosition",
                          "Ready2ReceiveFoul",
                          "DynamicPassRequest",
                          "DynamicPassConditionsOK",
                          "DoingShortPass",
                          "DoingLongPass",
                          "PartnerReady2Receive",
                          "PassDone",
                          "IsTurnedToPartner",
                          "DynamicPassEnded",
                          "StopDynamicPass",
                          "RequestReceived",
                          "AcceptReceived",
                          "ConfirmReceived",
                          "RejectReceived",
                          "CommittedReceived",
                          "RequestTimeExpired",
                          "ConfirmTimeExpired",
                          "CommittedTimeExpired",
                          "CommittedPartner",
                          "NotCommittedPartner",
                          "EndCommitmentMe",
                          "PartnerStoppedCommitment",
                          "OurKickOff",
                          "OppKickOff",
                          "OurFreeKick",
                          "OppFreeKick",
                          "OurGoalKick",
                          "OppGoalKick",
                          "OurThrowIn",
                          "OppThrowIn",
                          "OurCornerKick",
                          "OppCornerKick",
                          "OurPenalty",
                          "OppPenalty",
                          "LastWasDroppedBall",
                          "IsAtOppPenaltyArea"};
  for (const char* name : kNames) EXPECT_NE(FindPredicate(name), nullptr) << name;
  EXPECT_EQ(FindPredicate("GameStarted"), nullptr);  // the thesis' typo is not a name
  EXPECT_EQ(FindPredicate(""), nullptr);
}

// A robot alone on the field, the game stopped: exactly these hold (a lone
// field robot supports: it looks for the ball, roles.h).
TEST(PredicateTableTest, AFreshWorld) {
  TestTeam team(std::vector<WorldModelConfig>{TestConfig(2)});
  Robot& dut = team.robot(2);
  const std::set<std::string> kTrue = {"IsRunning",          "AmIDefender",
                                       "ShouldISupport",     "OnlyRobotRunning",
                                       "GameIsStopped",      "StopFoulCommitment",
                                       "KickerOn",           "StopDynamicPass",
                                       "ShortPassMoreLikely"};  // no table: the thesis' pass
  for (const PredicateInfo& p : AllPredicates()) {
    EXPECT_EQ(p.evaluate(dut.world, &dut.memory), kTrue.count(p.name) > 0) << p.name;
  }
}

TEST(PredicateTableTest, BoundClosuresFollowTheWorld) {
  TestTeam team(std::vector<WorldModelConfig>{TestConfig(2)});
  Robot& dut = team.robot(2);
  const auto see_ball = BindPredicate(*FindPredicate("SeeBall"), dut.world, &dut.memory);
  const auto started = BindPredicate(*FindPredicate("GameIsStarted"), dut.world, &dut.memory);
  EXPECT_FALSE(see_ball());
  EXPECT_FALSE(started());
  dut.See({1.0, 1.0});
  team.Referee(RefereeCommandKind::kStart);
  EXPECT_TRUE(see_ball());
  EXPECT_TRUE(started());
  EXPECT_THROW(BindPredicate(*FindPredicate("SeeBall"), dut.world, nullptr), std::invalid_argument);
}

}  // namespace
}  // namespace petrel::wisdom
