// Tests for wisdom/src/predicates_set_pieces.cpp.
#include "petrel/wisdom/predicates_set_pieces.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "petrel/wisdom/positions.h"

#include "test_team.h"

namespace petrel::wisdom {
namespace {

using testing::BallAt;
using testing::kOurTeam;
using testing::kTheirTeam;
using testing::MateInfo;
using testing::Robot;
using testing::TestConfig;
using testing::TestTeam;

const std::vector<std::string> kTypePredicates = {
    "OurKickOff", "OppKickOff", "OurFreeKick",   "OppFreeKick",   "OurGoalKick", "OppGoalKick",
    "OurThrowIn", "OppThrowIn", "OurCornerKick", "OppCornerKick", "OurPenalty",  "OppPenalty"};

class SetPiecesTest : public ::testing::Test {
 protected:
  SetPiecesTest() : team_(std::vector<WorldModelConfig>{TestConfig(2)}), dut_(team_.robot(2)) {}

  void Mate(int robot, Pose2D pose, SyncFlags flags = {}) {
    WorldInfo w = MateInfo(robot, pose, ++sequence_);
    w.sync = flags;
    dut_.world.OnWorldInfo(w);
  }

  TestTeam team_;
  Robot& dut_;
  std::uint64_t sequence_ = 0;
};

TEST_F(SetPiecesTest, GameStateFollowsTheReferee) {
  EXPECT_TRUE(dut_.Eval("GameIsStopped"));
  EXPECT_FALSE(dut_.Eval("GameIsStarted"));
  team_.Referee(RefereeCommandKind::kKickoff, kOurTeam);
  EXPECT_FALSE(dut_.Eval("GameIsStopped"));  // a set piece: both false
  EXPECT_FALSE(dut_.Eval("GameIsStarted"));
  team_.Referee(RefereeCommandKind::kStart);
  EXPECT_TRUE(dut_.Eval("GameIsStarted"));
  EXPECT_FALSE(dut_.Eval("GameIsStopped"));
  team_.Referee(RefereeCommandKind::kHalfTime);
  EXPECT_TRUE(dut_.Eval("HalfTime"));
  EXPECT_TRUE(dut_.Eval("GameIsStopped"));
  team_.Referee(RefereeCommandKind::kPark);
  EXPECT_TRUE(dut_.Eval("GameIsParked"));
  EXPECT_FALSE(dut_.Eval("GameIsOver"));
  team_.Referee(RefereeCommandKind::kEndGame);
  EXPECT_TRUE(dut_.Eval("GameIsOver"));
}

// Each set piece command makes exactly its own predicate true.
TEST_F(SetPiecesTest, OnePredicatePerTypeAndSide) {
  const RefereeCommandKind kCommands[] = {
      RefereeCommandKind::kKickoff, RefereeCommandKind::kFreeKick, RefereeCommandKind::kGoalKick,
      RefereeCommandKind::kThrowIn, RefereeCommandKind::kCorner,   RefereeCommandKind::kPenalty};
  std::size_t index = 0;
  for (RefereeCommandKind command : kCommands) {
    for (const char* side : {kOurTeam, kTheirTeam}) {
      team_.Referee(RefereeCommandKind::kStop);
      team_.Referee(command, side);
      for (std::size_t i = 0; i < kTypePredicates.size(); ++i) {
        EXPECT_EQ(dut_.Eval(kTypePredicates[i]), i == index)
            << RefereeCommandName(command) << " " << side << ": " << kTypePredicates[i];
      }
      const bool ours = std::string(side) == kOurTeam;
      EXPECT_TRUE(dut_.Eval("FoulSituation"));
      EXPECT_EQ(dut_.Eval("OurFoul"), ours);
      EXPECT_EQ(dut_.Eval("OppFoul"), !ours);
      EXPECT_FALSE(dut_.Eval("DroppedBall"));
      ++index;
    }
  }
  team_.Referee(RefereeCommandKind::kStop);
  EXPECT_FALSE(dut_.Eval("FoulSituation"));
  for (const auto& p : kTypePredicates) EXPECT_FALSE(dut_.Eval(p)) << p;
}

TEST_F(SetPiecesTest, DroppedBallIsNoFoulAndIsRememberedThroughStart) {
  team_.Referee(RefereeCommandKind::kDropBall);
  EXPECT_TRUE(dut_.Eval("DroppedBall"));
  EXPECT_FALSE(dut_.Eval("FoulSituation"));
  EXPECT_TRUE(dut_.Eval("LastWasDroppedBall"));
  team_.Referee(RefereeCommandKind::kStart);
  EXPECT_FALSE(dut_.Eval("DroppedBall"));
  EXPECT_TRUE(dut_.Eval("LastWasDroppedBall"));
  team_.Referee(RefereeCommandKind::kStop);
  EXPECT_FALSE(dut_.Eval("LastWasDroppedBall"));
}

TEST_F(SetPiecesTest, FoulTimeExpiresSevenSecondsAfterStart) {
  team_.Referee(RefereeCommandKind::kThrowIn, kTheirTeam);
  team_.Advance(20.0);  // waiting for START does not count
  EXPECT_FALSE(dut_.Eval("FoulTimeExpiring"));
  team_.Referee(RefereeCommandKind::kStart);
  team_.Advance(6.9);
  EXPECT_FALSE(dut_.Eval("FoulTimeExpiring"));
  EXPECT_TRUE(dut_.Eval("OppThrowIn"));
  team_.Advance(0.1);
  EXPECT_TRUE(dut_.Eval("FoulTimeExpiring"));
  EXPECT_TRUE(dut_.Eval("FoulSituationEnded"));
  EXPECT_FALSE(dut_.Eval("FoulSituation"));
  EXPECT_FALSE(dut_.Eval("OppThrowIn"));
  EXPECT_TRUE(dut_.Eval("GameIsStarted"));
}

TEST_F(SetPiecesTest, OurFoulTakenByATeammatesFlagRaisedInThisEpisode) {
  SyncFlags taken;
  taken.set(SyncFlag::kFoulTaken);
  Mate(3, {}, taken);  // still raised from an earlier set piece
  team_.Referee(RefereeCommandKind::kStop);
  team_.Referee(RefereeCommandKind::kFreeKick, kOurTeam);
  team_.Advance(0.05);
  Mate(3, {}, taken);  // sent before 3 saw the new set piece
  EXPECT_FALSE(dut_.Eval("OurFoulTaken"));
  EXPECT_TRUE(dut_.Eval("OurFreeKick"));
  team_.Advance(0.05);
  Mate(3, {});  // 3 lowered it
  team_.Referee(RefereeCommandKind::kStart);
  team_.Advance(2.0);
  Mate(3, {}, taken);  // the foul is taken
  EXPECT_TRUE(dut_.Eval("OurFoulTaken"));
  EXPECT_TRUE(dut_.Eval("FoulSituationEnded"));
  EXPECT_FALSE(dut_.Eval("OurFreeKick"));
  team_.Advance(1.5);  // 3 went silent: the foul stays taken
  EXPECT_TRUE(dut_.Eval("OurFoulTaken"));
  EXPECT_FALSE(dut_.Eval("FoulSituation"));
}

TEST_F(SetPiecesTest, OurFoulTakenByOurOwnFlag) {
  team_.Referee(RefereeCommandKind::kCorner, kOurTeam);
  team_.Referee(RefereeCommandKind::kStart);
  EXPECT_FALSE(dut_.Eval("OurFoulTaken"));
  dut_.world.RaiseSyncFlag(SyncFlag::kFoulTaken);
  EXPECT_TRUE(dut_.Eval("OurFoulTaken"));
  team_.Referee(RefereeCommandKind::kStop);
  EXPECT_FALSE(dut_.Eval("OurFoulTaken"));
  // The opponent's set piece is never "ours taken".
  team_.Referee(RefereeCommandKind::kCorner, kTheirTeam);
  dut_.world.RaiseSyncFlag(SyncFlag::kFoulTaken);
  EXPECT_FALSE(dut_.Eval("OurFoulTaken"));
}

TEST_F(SetPiecesTest, PenaltyTakenEndsOurPenalty) {
  team_.Referee(RefereeCommandKind::kPenalty, kOurTeam);
  team_.Referee(RefereeCommandKind::kStart);
  EXPECT_FALSE(dut_.Eval("PenaltyTaken"));
  EXPECT_TRUE(dut_.Eval("OurPenalty"));
  Mate(3, {});
  team_.Advance(1.0);
  SyncFlags flags;
  flags.set(SyncFlag::kPenaltyTaken);
  Mate(3, {}, flags);
  EXPECT_TRUE(dut_.Eval("PenaltyTaken"));
  EXPECT_TRUE(dut_.Eval("OurFoulTaken"));
  EXPECT_FALSE(dut_.Eval("OurPenalty"));
  team_.Referee(RefereeCommandKind::kPenalty, kTheirTeam);
  EXPECT_FALSE(dut_.Eval("PenaltyTaken"));
}

TEST_F(SetPiecesTest, OppFoulTakenWhenTheBallMovedAfterStart) {
  dut_.See({3.0, 2.0});
  team_.Referee(RefereeCommandKind::kFreeKick, kTheirTeam);
  dut_.See({3.5, 2.0});  // moved before START (placed by the referee): no matter
  EXPECT_FALSE(dut_.Eval("OppFoulTaken"));
  team_.Referee(RefereeCommandKind::kStart);
  for (int i = 0; i < 10; ++i) {  // estimate noise below the distance
    team_.Advance(0.033);
    dut_.See({3.5 + (i % 2 ? 0.1 : -0.1), 2.0 + (i % 2 ? -0.1 : 0.1)});
    EXPECT_FALSE(dut_.Eval("OppFoulTaken")) << i;
  }
  dut_.See({4.0, 2.0});  // 0.5 m away: moving, not yet for long enough
  EXPECT_FALSE(dut_.Eval("OppFoulTaken"));
  team_.Advance(0.05);
  EXPECT_FALSE(dut_.Eval("OppFoulTaken"));
  team_.Advance(0.05);
  EXPECT_TRUE(dut_.Eval("OppFoulTaken"));
  dut_.See({3.5, 2.0});  // latched, even if the ball comes back
  EXPECT_TRUE(dut_.Eval("OppFoulTaken"));
  EXPECT_FALSE(dut_.Eval("OppFreeKick"));
  team_.Referee(RefereeCommandKind::kStop);
  EXPECT_FALSE(dut_.Eval("OppFoulTaken"));
}

TEST_F(SetPiecesTest, OppFoulTakenNeedsSomeoneToKnowTheBall) {
  team_.Referee(RefereeCommandKind::kGoalKick, kTheirTeam);
  team_.Referee(RefereeCommandKind::kStart);
  team_.Advance(1.0);
  EXPECT_FALSE(dut_.Eval("OppFoulTaken"));
  dut_.See({7.0, 1.0});  // first seen after START: the reference
  EXPECT_FALSE(dut_.Eval("OppFoulTaken"));
  team_.Advance(0.2);
  dut_.See({6.0, 1.0});
  EXPECT_FALSE(dut_.Eval("OppFoulTaken"));
  team_.Advance(0.2);
  EXPECT_TRUE(dut_.Eval("OppFoulTaken"));
}

TEST(SetPiecesTeamTest, TakerReceiverAndSearchers) {
  TestTeam team(5);
  const Vec2 ball{2.0, 3.0};
  team.robot(2).Place({1.0, 3.0, 0.0});   // closest: the taker
  team.robot(3).Place({4.0, 1.0, 0.0});   // second: the receiver
  team.robot(4).Place({-6.0, 0.0, 0.0});  // defenders
  team.robot(5).Place({-5.0, 2.0, 0.0});
  team.robot(1).Place({-8.5, 0.0, 0.0});
  for (int r = 1; r <= 5; ++r) team.robot(r).See(ball);
  team.ShareWorldInfo();
  team.Referee(RefereeCommandKind::kFreeKick, kOurTeam);
  EXPECT_TRUE(team.robot(2).Eval("ShouldITakeFoul"));
  EXPECT_FALSE(team.robot(2).Eval("ShouldIReceiveFoul"));
  EXPECT_TRUE(team.robot(3).Eval("ShouldIReceiveFoul"));
  EXPECT_FALSE(team.robot(3).Eval("ShouldITakeFoul"));
  for (int r : {1, 4, 5}) {
    EXPECT_FALSE(team.robot(r).Eval("ShouldITakeFoul")) << r;
    EXPECT_FALSE(team.robot(r).Eval("ShouldIReceiveFoul")) << r;
  }
  // The ball is known: nobody searches.
  for (int r = 1; r <= 5; ++r) EXPECT_FALSE(team.robot(r).Eval("ShouldIFindFoulPosition")) << r;

  // Their set piece: nobody takes or receives.
  team.Referee(RefereeCommandKind::kStop);
  team.Referee(RefereeCommandKind::kFreeKick, kTheirTeam);
  for (int r = 1; r <= 5; ++r) {
    EXPECT_FALSE(team.robot(r).Eval("ShouldITakeFoul")) << r;
    EXPECT_FALSE(team.robot(r).Eval("ShouldIReceiveFoul")) << r;
  }
}

TEST(SetPiecesTeamTest, SearchOnlyInSearchedSituationsAndNotByTheLastDefender) {
  TestTeam team(5);
  team.robot(2).Place({1.0, 3.0, 0.0});
  team.robot(3).Place({4.0, 1.0, 0.0});
  team.robot(4).Place({-6.0, 0.0, 0.0});  // closest to our goal: stays home
  team.robot(5).Place({-5.0, 2.0, 0.0});
  team.robot(1).Place({-8.5, 0.0, 0.0});
  team.ShareWorldInfo();  // nobody sees the ball

  struct Case {
    RefereeCommandKind command;
    const char* target;
    bool searched;
  };
  const Case kCases[] = {
      {RefereeCommandKind::kKickoff, kOurTeam, true},
      {RefereeCommandKind::kKickoff, kTheirTeam, false},
      {RefereeCommandKind::kCorner, kOurTeam, true},
      {RefereeCommandKind::kCorner, kTheirTeam, true},
      {RefereeCommandKind::kGoalKick, kOurTeam, true},
      {RefereeCommandKind::kGoalKick, kTheirTeam, false},
      // Beyond the thesis' table 5 (docs/nets.md, FindFoulPosition): a free
      // kick, a throw-in or our penalty nobody sees is searched too.
      {RefereeCommandKind::kFreeKick, kOurTeam, true},
      {RefereeCommandKind::kFreeKick, kTheirTeam, true},
      {RefereeCommandKind::kThrowIn, kOurTeam, true},
      {RefereeCommandKind::kThrowIn, kTheirTeam, true},
      {RefereeCommandKind::kPenalty, kOurTeam, true},
      {RefereeCommandKind::kPenalty, kTheirTeam, false},
      {RefereeCommandKind::kDropBall, "", true},
  };
  for (const Case& c : kCases) {
    team.Referee(RefereeCommandKind::kStop);
    team.Referee(c.command, c.target);
    const std::string what = std::string(RefereeCommandName(c.command)) + " " + c.target;
    EXPECT_EQ(team.robot(2).Eval("ShouldIFindFoulPosition"), c.searched) << what;
    EXPECT_EQ(team.robot(3).Eval("ShouldIFindFoulPosition"), c.searched) << what;
    EXPECT_EQ(team.robot(5).Eval("ShouldIFindFoulPosition"), c.searched) << what;
    EXPECT_FALSE(team.robot(4).Eval("ShouldIFindFoulPosition")) << what;
    EXPECT_FALSE(team.robot(1).Eval("ShouldIFindFoulPosition")) << what;  // the goalkeeper
  }
  // Once a teammate sees the ball the search is over.
  team.robot(5).See({8.0, 5.0});
  team.ShareWorldInfo();
  EXPECT_FALSE(team.robot(2).Eval("ShouldIFindFoulPosition"));
}

// An obstacle this robot sees well at @p p.
Obstacle ObstacleAt(Vec2 p) {
  Obstacle o;
  o.position = p;
  o.confidence = 1.0;
  return o;
}

// The static-pass protocol between @p taker and @p receiver, every
// message delivered at once: both end committed, their WorldInfo shared.
void CommitStaticPass(TestTeam* team, Robot* taker, Robot* receiver) {
  const auto now = [&] { return team->clock().Now(); };
  taker->world.mutable_commitment()->SendRequest(RelationalBehavior::kStaticPass, now());
  team->DeliverCommitments();
  receiver->world.mutable_commitment()->SendAccept(now());
  team->DeliverCommitments();
  taker->world.mutable_commitment()->SendConfirm(receiver->world.robot(), now());
  team->DeliverCommitments();
  receiver->world.mutable_commitment()->SendCommitted(now());
  team->DeliverCommitments();
  taker->world.mutable_commitment()->SendCommitted(now());
  team->DeliverCommitments();
  team->ShareWorldInfo();
}

TEST(SetPiecesTeamTest, Ready2ReceiveFoulAndStopFoulCommitment) {
  TestTeam team(3);
  Robot& taker = team.robot(2);
  Robot& receiver = team.robot(3);
  team.Referee(RefereeCommandKind::kThrowIn, kOurTeam);
  team.ShareWorldInfo();
  team.Advance(0.1);
  CommitStaticPass(&team, &taker, &receiver);
  ASSERT_TRUE(taker.world.commitment().committed());
  EXPECT_FALSE(taker.Eval("Ready2ReceiveFoul"));
  EXPECT_FALSE(taker.Eval("StopFoulCommitment"));

  team.Advance(0.5);
  receiver.world.RaiseSyncFlag(SyncFlag::kReady2Receive);
  team.ShareWorldInfo();
  EXPECT_TRUE(taker.Eval("Ready2ReceiveFoul"));
  EXPECT_FALSE(taker.Eval("StopFoulCommitment"));

  // The receiver falls silent: after 1 s it is not committed any more.
  team.Advance(0.9);
  team.ShareWorldInfo({3});
  EXPECT_FALSE(taker.Eval("StopFoulCommitment"));
  team.Advance(0.2);
  EXPECT_TRUE(taker.Eval("StopFoulCommitment"));
  EXPECT_FALSE(taker.Eval("Ready2ReceiveFoul"));

  // And STOP stops it for the receiver.
  EXPECT_FALSE(receiver.Eval("StopFoulCommitment"));
  team.Referee(RefereeCommandKind::kStop);
  EXPECT_TRUE(receiver.Eval("StopFoulCommitment"));
}

// The taker's choice when the set piece starts (BehaviorFoulTaker's
// ChooseFoulPlay): the direct pass while no opponent is near the line from the
// ball to the committed receiver; the receiver itself, seen as an obstacle,
// does not block it; no partner, no clear lane.
TEST(SetPiecesTeamTest, FoulPassLaneClearReadsTheOpponentsOnTheLineToThePartner) {
  TestTeam team(3);
  Robot& taker = team.robot(2);
  Robot& receiver = team.robot(3);
  const Vec2 ball{2.0, -3.0};
  taker.Place({2.4, -3.0, 3.14});
  receiver.Place({0.0, -1.0, 0.0});
  taker.See(ball);
  team.Referee(RefereeCommandKind::kFreeKick, kOurTeam);
  team.ShareWorldInfo();
  EXPECT_FALSE(taker.Eval("FoulPassLaneClear"));  // no partner yet
  team.Advance(0.1);
  CommitStaticPass(&team, &taker, &receiver);
  ASSERT_TRUE(taker.world.commitment().committed());

  taker.world.mutable_own()->obstacles = {ObstacleAt({0.0, -1.0})};  // the receiver
  EXPECT_TRUE(taker.Eval("FoulPassLaneClear"));
  // An opponent 0.5 m off the middle of the lane (radius 0.25 + 0.35 clearance) blocks it.
  taker.world.mutable_own()->obstacles.push_back(ObstacleAt({1.35, -1.65}));
  EXPECT_FALSE(taker.Eval("FoulPassLaneClear"));
  // 0.8 m off it does not.
  taker.world.mutable_own()->obstacles.back() = ObstacleAt({1.57, -1.43});
  EXPECT_TRUE(taker.Eval("FoulPassLaneClear"));
  // Nor one 0.6 m behind the receiver: the ball is caught in front of it.
  taker.world.mutable_own()->obstacles.back() = ObstacleAt({-0.42, -0.58});
  EXPECT_TRUE(taker.Eval("FoulPassLaneClear"));
}

TEST(SetPiecesTeamTest, StopFoulCommitmentWhenTheTimeRunsOutOrTheSituationChanges) {
  TestTeam team(3);
  Robot& taker = team.robot(2);
  team.Referee(RefereeCommandKind::kCorner, kOurTeam);
  team.Advance(0.1);
  taker.world.mutable_commitment()->SendRequest(RelationalBehavior::kStaticPass,
                                                team.clock().Now());
  EXPECT_FALSE(taker.Eval("StopFoulCommitment"));
  team.Advance(0.1);
  team.Referee(RefereeCommandKind::kGoalKick, kOurTeam);  // a new situation, no STOP between
  EXPECT_TRUE(taker.Eval("StopFoulCommitment"));

  team.Referee(RefereeCommandKind::kStop);
  team.Referee(RefereeCommandKind::kCorner, kOurTeam);
  team.Advance(0.1);
  taker.world.mutable_commitment()->SendRequest(RelationalBehavior::kStaticPass,
                                                team.clock().Now());
  team.Referee(RefereeCommandKind::kStart);
  team.Advance(6.9);
  EXPECT_FALSE(taker.Eval("StopFoulCommitment"));
  team.Advance(0.1);
  EXPECT_TRUE(taker.Eval("StopFoulCommitment"));
}

// Robots 1..n whose static pass has a fallback receiver (static_pass_receivers 2).
std::vector<WorldModelConfig> WithTwoReceivers(int n) {
  std::vector<WorldModelConfig> configs;
  for (int i = 1; i <= n; ++i) {
    configs.push_back(TestConfig(i));
    configs.back().static_pass_receivers = 2;
  }
  return configs;
}

// Issue 16, a static pass of three robots: with static_pass_receivers 2 the
// defender that does not guard the goal receives too, at its own position.
TEST(SetPiecesTeamTest, TheFallbackReceiverIsTheDefenderAwayFromOurGoal) {
  TestTeam team(WithTwoReceivers(5));
  const Vec2 ball{2.0, 3.0};
  team.robot(2).Place({1.0, 3.0, 0.0});   // the taker
  team.robot(3).Place({4.0, 1.0, 0.0});   // the receiver
  team.robot(4).Place({-6.0, 0.0, 0.0});  // the defender closest to our goal stays
  team.robot(5).Place({-5.0, 2.0, 0.0});  // the fallback
  team.robot(1).Place({-8.5, 0.0, 0.0});
  for (int r = 1; r <= 5; ++r) team.robot(r).See(ball);
  team.ShareWorldInfo();
  team.Referee(RefereeCommandKind::kFreeKick, kOurTeam);
  EXPECT_TRUE(team.robot(3).Eval("ShouldIReceiveFoul"));
  EXPECT_TRUE(team.robot(5).Eval("ShouldIReceiveFoul"));
  for (int r : {1, 2, 4}) EXPECT_FALSE(team.robot(r).Eval("ShouldIReceiveFoul")) << r;
  EXPECT_TRUE(predicates::IAmFallbackReceiver(team.robot(5).world, &team.robot(5).memory));
  EXPECT_FALSE(predicates::IAmFallbackReceiver(team.robot(3).world, &team.robot(3).memory));

  // Its position: farther from the ball than the receiver's, 60 degrees
  // aside, on the side nearer the field's long axis.
  const auto first = ReceiveFoulPosition(team.robot(5).world);
  const auto second = OwnReceiveFoulPosition(team.robot(5).world, &team.robot(5).memory);
  ASSERT_TRUE(first && second);
  const double d = team.robot(5).world.thresholds().fallback_receive_distance;
  EXPECT_GT(d, team.robot(5).world.thresholds().receive_foul_distance);
  EXPECT_NEAR(Distance(second->position(), ball), d, 1e-9);
  const double u = Heading(first->position() - ball);
  const Vec2 left = ball + d * UnitVector(u + 1.05);
  const Vec2 right = ball + d * UnitVector(u - 1.05);
  const Vec2 nearer_axis = std::abs(left.y) <= std::abs(right.y) ? left : right;
  EXPECT_NEAR(second->x, nearer_axis.x, 1e-3);
  EXPECT_NEAR(second->y, nearer_axis.y, 1e-3);
  EXPECT_NEAR(second->theta, Heading(ball - second->position()), 1e-9);  // facing the ball
  const auto own = OwnReceiveFoulPosition(team.robot(3).world, &team.robot(3).memory);
  ASSERT_TRUE(own);
  EXPECT_NEAR(Distance(own->position(), first->position()), 0.0, 1e-12);

  // With one receiver (the default) the defender only defends.
  TestTeam two(5);
  for (int r = 1; r <= 5; ++r) {
    two.robot(r).Place(team.robot(r).world.own().pose);
    two.robot(r).See(ball);
  }
  two.ShareWorldInfo();
  two.Referee(RefereeCommandKind::kFreeKick, kOurTeam);
  EXPECT_FALSE(two.robot(5).Eval("ShouldIReceiveFoul"));
}

// Once confirmed, a receiver's place is the taker's word (the CONFIRM's
// rank), not its role: a ball found meanwhile re-ranks the roles, and two
// receivers must not go to one place (thesis Test01, seed 4).
TEST(SetPiecesTeamTest, AConfirmedReceiverTakesThePlaceItsConfirmGave) {
  TestTeam team(WithTwoReceivers(4));
  const Vec2 ball{2.0, -3.0};
  team.robot(2).Place({2.4, -3.0, 3.14});
  team.robot(3).Place({0.0, -1.0, 0.0});
  team.robot(4).Place({0.5, -2.0, 0.0});  // both supporters by their roles
  for (int r = 1; r <= 4; ++r) team.robot(r).See(ball);
  team.Referee(RefereeCommandKind::kFreeKick, kOurTeam);
  team.ShareWorldInfo();
  team.Advance(0.1);
  const auto now = [&] { return team.clock().Now(); };
  team.robot(2).world.mutable_commitment()->SendRequest(RelationalBehavior::kStaticPass, now());
  team.DeliverCommitments();
  for (int r : {3, 4}) {
    team.robot(r).world.mutable_commitment()->SendAccept(now());
    team.DeliverCommitments();
  }
  team.robot(2).world.mutable_commitment()->SendConfirm(std::vector<int>{4, 3}, now());
  team.DeliverCommitments();
  EXPECT_TRUE(predicates::IAmFallbackReceiver(team.robot(3).world, &team.robot(3).memory));
  EXPECT_FALSE(predicates::IAmFallbackReceiver(team.robot(4).world, &team.robot(4).memory));
  const auto fallback = OwnReceiveFoulPosition(team.robot(3).world, &team.robot(3).memory);
  const auto first = OwnReceiveFoulPosition(team.robot(4).world, &team.robot(4).memory);
  ASSERT_TRUE(fallback && first);
  EXPECT_NEAR(Distance(first->position(), ReceiveFoulPosition(team.robot(4).world)->position()),
              0.0, 1e-12);
  EXPECT_NEAR(
      Distance(fallback->position(), FallbackReceiveFoulPosition(team.robot(3).world)->position()),
      0.0, 1e-12);
}

TEST(SetPiecesTeamTest, FallbackPassLaneClearNeedsASecondReadyReceiverWithAClearLane) {
  TestTeam team(4);
  Robot& taker = team.robot(2);
  Robot& first = team.robot(3);
  Robot& second = team.robot(4);
  const Vec2 ball{2.0, -3.0};
  taker.Place({2.4, -3.0, 3.14});
  first.Place({0.0, -1.0, 0.0});
  second.Place({0.0, -3.0, 0.0});
  taker.See(ball);
  team.Referee(RefereeCommandKind::kFreeKick, kOurTeam);
  team.ShareWorldInfo();
  team.Advance(0.1);
  const auto now = [&] { return team.clock().Now(); };
  taker.world.mutable_commitment()->SendRequest(RelationalBehavior::kStaticPass, now());
  team.DeliverCommitments();
  for (Robot* r : {&first, &second}) {
    r->world.mutable_commitment()->SendAccept(now());
    team.DeliverCommitments();
  }
  taker.world.mutable_commitment()->SendConfirm(std::vector<int>{3, 4}, now());
  team.DeliverCommitments();
  for (Robot* r : {&first, &second}) {
    r->world.mutable_commitment()->SendCommitted(now());
    team.DeliverCommitments();
  }
  taker.world.mutable_commitment()->SendCommitted(now());
  team.DeliverCommitments();
  team.ShareWorldInfo();
  ASSERT_TRUE(taker.world.commitment().committed());
  ASSERT_TRUE(second.world.commitment().committed());

  // An opponent on the lane to the first receiver; the second's is clear but
  // it is not ready yet.
  taker.world.mutable_own()->obstacles = {ObstacleAt({1.0, -2.0})};
  EXPECT_FALSE(taker.Eval("FoulPassLaneClear"));
  EXPECT_FALSE(taker.Eval("FallbackPassLaneClear"));
  team.Advance(0.2);
  second.world.RaiseSyncFlag(SyncFlag::kReady2Receive);
  team.ShareWorldInfo();
  EXPECT_TRUE(taker.Eval("FallbackPassLaneClear"));
  // An opponent on its lane too.
  taker.world.mutable_own()->obstacles.push_back(ObstacleAt({1.0, -3.0}));
  EXPECT_FALSE(taker.Eval("FallbackPassLaneClear"));
  taker.world.mutable_own()->obstacles.pop_back();

  // The pass turns to the second: FoulPassLaneClear now reads its lane, and
  // the first becomes the fallback (whose lane is blocked).
  taker.world.mutable_commitment()->ChooseTarget(4);
  EXPECT_TRUE(taker.Eval("FoulPassLaneClear"));
  EXPECT_FALSE(taker.Eval("FallbackPassLaneClear"));

  // The receivers have no fallback; the fallback going silent ends it for the taker.
  EXPECT_FALSE(second.Eval("FallbackPassLaneClear"));
  EXPECT_FALSE(taker.Eval("StopFoulCommitment"));
  team.Advance(1.2);
  team.ShareWorldInfo({3});
  EXPECT_TRUE(taker.Eval("StopFoulCommitment"));
}
}  // namespace
}  // namespace petrel::wisdom
