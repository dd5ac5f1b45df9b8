// Tests for wisdom/src/predicates_roles.cpp and wisdom/src/roles.cpp.
#include "petrel/wisdom/predicates_roles.h"

#include <gtest/gtest.h>

#include <random>

#include "petrel/wisdom/roles.h"
#include "test_team.h"

namespace petrel::wisdom {
namespace {

using testing::BallAt;
using testing::MateInfo;
using testing::Robot;
using testing::TestConfig;
using testing::TestTeam;

// Robot 2 under test, teammates fed by hand.
class RolesTest : public ::testing::Test {
 protected:
  RolesTest() : team_(std::vector<WorldModelConfig>{TestConfig(2)}), dut_(team_.robot(2)) {}

  // Teammate @p robot at @p pose, seeing the ball at @p ball if given.
  void Mate(int robot, Pose2D pose, std::optional<Vec2> ball = std::nullopt,
            const char* role = "RoleSupporter") {
    WorldInfo w = MateInfo(robot, pose, ++sequence_);
    if (ball) w.ball = BallAt(*ball);
    w.role = role;
    dut_.world.OnWorldInfo(w);
  }

  TestTeam team_;
  Robot& dut_;
  std::uint64_t sequence_ = 0;
};

TEST_F(RolesTest, ClosestToBallNeedsOwnSightAndExcludesTheGoalkeeper) {
  const Vec2 ball{1.0, 0.0};
  dut_.Place({0.0, 0.0, 0.0});
  dut_.See(ball);
  Mate(1, {0.9, 0.1, 0.0}, ball);  // the goalkeeper, closer, does not count
  Mate(3, {3.0, 0.0, 0.0}, ball);
  EXPECT_TRUE(dut_.Eval("ClosestToBall"));
  EXPECT_FALSE(dut_.Eval("SecondClosestToBall"));
  EXPECT_TRUE(dut_.Eval("ShouldIGo"));

  dut_.Blind();  // knows the ball only from teammates: cannot be the attacker
  EXPECT_FALSE(dut_.Eval("ClosestToBall"));
  EXPECT_TRUE(dut_.Eval("SecondClosestToBall"));
  EXPECT_FALSE(dut_.Eval("ShouldIGo"));
}

TEST_F(RolesTest, ARollingBallRanksTheRobotItRollsTo) {
  // The ball is 0.4 m from us and rolls at 2 m/s towards robot 3, 2.4 m away:
  // in ball_rank_lead (1 s) it will be 1.8 m on, 0.6 m from 3 and 1.4 m from us.
  const Vec2 ball{0.4, 0.0};
  dut_.Place({0.0, 0.0, 0.0});
  dut_.See(ball);
  dut_.world.mutable_own()->ball.velocity = {2.0, 0.0};
  WorldInfo w = MateInfo(3, {2.8, 0.0, 3.14}, ++sequence_);
  w.ball = BallAt(ball);
  w.ball.velocity = {2.0, 0.0};
  dut_.world.OnWorldInfo(w);
  EXPECT_FALSE(dut_.Eval("ClosestToBall"));  // the passer does not chase its pass
  EXPECT_TRUE(dut_.Eval("SecondClosestToBall"));

  // The thesis' literal rule (lead 0) ranks by where the ball is now.
  TestTeam literal(std::vector<WorldModelConfig>{[] {
    WorldModelConfig c = TestConfig(2);
    c.thresholds.ball_rank_lead = Duration{0};
    return c;
  }()});
  Robot& r = literal.robot(2);
  r.Place({0.0, 0.0, 0.0});
  r.See(ball);
  r.world.mutable_own()->ball.velocity = {2.0, 0.0};
  r.world.OnWorldInfo(w);
  EXPECT_TRUE(r.Eval("ClosestToBall"));
}

TEST_F(RolesTest, AHeldBallIsRankedWhereItIsNotWhereItsHolderDrivesIt) {
  // We dribble the ball at 1.2 m/s towards robot 3, standing 1.6 m ahead: a
  // rolling ball would be 1.2 m on in 1 s, 0.4 m from 3; a held one stays ours.
  dut_.Place({0.0, 0.0, 0.0});
  const Vec2 ball{0.355, 0.0};
  dut_.See(ball);
  dut_.world.mutable_own()->ball.velocity = {1.2, 0.0};
  dut_.world.mutable_own()->has_ball = true;
  WorldInfo w = MateInfo(3, {1.95, 0.0, 3.14}, ++sequence_);
  w.ball = BallAt(ball);
  w.ball.velocity = {1.2, 0.0};
  dut_.world.OnWorldInfo(w);
  EXPECT_TRUE(dut_.Eval("ClosestToBall"));
  EXPECT_TRUE(dut_.Eval("ShouldIGo"));
  // The same from robot 3's side: it learns we hold the ball from our WorldInfo.
  TestTeam other(std::vector<WorldModelConfig>{TestConfig(3)});
  Robot& r = other.robot(3);
  r.Place({1.95, 0.0, 3.14});
  r.See(ball);
  r.world.mutable_own()->ball.velocity = {1.2, 0.0};
  WorldInfo holder = MateInfo(2, {0.0, 0.0, 0.0}, 1);
  holder.ball = BallAt(ball);
  holder.ball.velocity = {1.2, 0.0};
  holder.has_ball = true;
  r.world.OnWorldInfo(holder);
  EXPECT_FALSE(r.Eval("ClosestToBall"));
  EXPECT_TRUE(r.Eval("SecondClosestToBall"));
  // Released, the same ball rolls: 3 is where it goes.
  dut_.world.mutable_own()->has_ball = false;
  EXPECT_FALSE(dut_.Eval("ClosestToBall"));
}

TEST_F(RolesTest, EveryCandidateIsMeasuredToOurBallNotToItsOwnOlderOne) {
  // Robots 2 (us) and 3 stand either side of the ball's way, 3 a little
  // nearer. The ball, at rest, is kicked towards the point between them: our
  // estimate already rolls, 3's published one (a tick old) is still at rest.
  // Measured to its own old ball 3 would seem 0.7 m farther than we are and we
  // would overtake it (and 3, measuring us the same way, would keep its lead:
  // two attackers); measured to our ball it stays ahead.
  const Vec2 ball{0.0, 2.0};
  dut_.Place({-1.0, 0.0, 1.57});
  dut_.See(ball);
  Mate(3, {0.9, 0.0, 1.57}, ball);
  EXPECT_FALSE(dut_.Eval("ClosestToBall"));
  dut_.world.mutable_own()->ball.velocity = {0.0, -1.2};
  EXPECT_FALSE(dut_.Eval("ClosestToBall"));
  EXPECT_TRUE(dut_.Eval("SecondClosestToBall"));
  // Robot 3's side, from the mirror data: it stays the attacker. They agree.
  TestTeam other(std::vector<WorldModelConfig>{TestConfig(3)});
  Robot& r = other.robot(3);
  r.Place({0.9, 0.0, 1.57});
  r.See(ball);
  WorldInfo us = MateInfo(2, {-1.0, 0.0, 1.57}, 1);
  us.ball = BallAt(ball);
  r.world.OnWorldInfo(us);
  EXPECT_TRUE(r.Eval("ClosestToBall"));
  r.world.mutable_own()->ball.velocity = {0.0, -1.2};
  EXPECT_TRUE(r.Eval("ClosestToBall"));
}

TEST_F(RolesTest, NobodyIsClosestWhenNobodyKnowsTheBall) {
  dut_.Place({0.0, 0.0, 0.0});
  Mate(3, {3.0, 0.0, 0.0});
  EXPECT_FALSE(dut_.Eval("ClosestToBall"));
  EXPECT_FALSE(dut_.Eval("SecondClosestToBall"));
  EXPECT_FALSE(dut_.Eval("ShouldIGo"));
}

TEST_F(RolesTest, StaleAndStoppedTeammatesAreNotRanked) {
  const Vec2 ball{0.0, 0.0};
  dut_.Place({2.0, 0.0, 0.0});
  dut_.See(ball);
  Mate(3, {0.5, 0.0, 0.0}, ball);
  EXPECT_FALSE(dut_.Eval("ClosestToBall"));
  EXPECT_TRUE(dut_.Eval("SecondClosestToBall"));
  team_.Advance(1.01);  // 3's information is now older than 1 s
  dut_.See(ball);
  EXPECT_TRUE(dut_.Eval("ClosestToBall"));

  WorldInfo idle = MateInfo(5, {0.3, 0.0, 0.0}, ++sequence_);
  idle.ball = BallAt(ball);
  idle.running = false;
  dut_.world.OnWorldInfo(idle);
  EXPECT_TRUE(dut_.Eval("ClosestToBall"));
}

TEST_F(RolesTest, RankingDoesNotFlipWhileATeammateJittersAroundOurDistance) {
  const Vec2 ball{0.0, 0.0};
  dut_.Place({2.0, 0.0, 0.0});
  dut_.See(ball);
  Mate(3, {2.5, 0.0, 0.0}, ball);
  ASSERT_TRUE(dut_.Eval("ClosestToBall"));
  int flips = 0;
  bool last = true;
  for (int tick = 0; tick < 60; ++tick) {
    team_.Advance(0.033);
    dut_.See(ball);
    // 3 oscillates 0.15 m either side of our 2.0 m: inside the 0.3 m margin.
    Mate(3, {tick % 2 == 0 ? 1.85 : 2.15, 0.0, 0.0}, ball);
    const bool now = dut_.Eval("ClosestToBall");
    if (now != last) ++flips;
    last = now;
  }
  EXPECT_EQ(flips, 0);
  EXPECT_TRUE(last);
  Mate(3, {1.65, 0.0, 0.0}, ball);  // clearly closer now
  EXPECT_FALSE(dut_.Eval("ClosestToBall"));
  Mate(3, {2.2, 0.0, 0.0}, ball);  // and it keeps the lead within the margin
  EXPECT_FALSE(dut_.Eval("ClosestToBall"));
  EXPECT_TRUE(dut_.Eval("SecondClosestToBall"));
}

TEST_F(RolesTest, AmIDefenderIsTwoClosestToOurGoalWithMargin) {
  dut_.Place({-6.0, 0.0, 0.0});
  Mate(3, {-5.0, 0.0, 0.0});
  Mate(4, {-4.0, 0.0, 0.0});
  Mate(5, {0.0, 0.0, 0.0});
  Mate(1, {-8.5, 0.0, 0.0});  // the goalkeeper is not among them
  EXPECT_TRUE(dut_.Eval("AmIDefender"));
  dut_.Place({-3.9, 0.0, 0.0});  // now third, but within the margin of 4
  EXPECT_TRUE(dut_.Eval("AmIDefender"));
  dut_.Place({-3.6, 0.0, 0.0});
  EXPECT_FALSE(dut_.Eval("AmIDefender"));
  EXPECT_FALSE(predicates::AmIDefender(team_.robot(2).world, &dut_.memory));
}

TEST_F(RolesTest, ADefenderIsNeitherFirstNorSecondToTheBall) {
  const Vec2 ball{-5.5, 1.0};
  dut_.Place({-6.0, 0.0, 0.0});  // closest to our goal and to the ball
  dut_.See(ball);
  Mate(3, {-4.8, 0.0, 0.0}, ball);
  Mate(4, {-4.0, 1.0, 0.0}, ball);
  Mate(5, {4.0, 0.0, 0.0}, ball);
  EXPECT_TRUE(dut_.Eval("AmIDefender"));
  EXPECT_TRUE(dut_.Eval("ShouldIGo"));
  EXPECT_FALSE(dut_.Eval("ShouldIDefend"));
  EXPECT_FALSE(dut_.Eval("ShouldISupport"));

  dut_.Place({-4.5, 0.0, 0.0});  // second to the ball, second to our goal
  Mate(3, {-5.6, 0.5, 0.0}, ball);
  EXPECT_FALSE(dut_.Eval("ShouldIGo"));
  EXPECT_TRUE(dut_.Eval("SecondClosestToBall"));
  EXPECT_FALSE(dut_.Eval("ShouldIDefend"));
  EXPECT_TRUE(dut_.Eval("ShouldISupport"));

  dut_.Place({-7.0, -2.0, 0.0});  // third to the ball, closest to our goal
  EXPECT_TRUE(dut_.Eval("ShouldIDefend"));
  EXPECT_FALSE(dut_.Eval("ShouldISupport"));
}

TEST_F(RolesTest, GoalkeeperHasNoRole) {
  TestTeam team(std::vector<WorldModelConfig>{TestConfig(1)});
  Robot& keeper = team.robot(1);
  keeper.See({-8.0, 0.0});
  keeper.Place({-8.5, 0.0, 0.0});
  EXPECT_TRUE(keeper.Eval("IsGoalkeeper"));
  for (const char* p : {"ClosestToBall", "SecondClosestToBall", "AmIDefender", "ShouldIGo",
                        "ShouldIDefend", "ShouldISupport"}) {
    EXPECT_FALSE(keeper.Eval(p)) << p;
  }
  EXPECT_FALSE(dut_.Eval("IsGoalkeeper"));
}

TEST_F(RolesTest, IsRunningAndOnlyRobotRunning) {
  EXPECT_TRUE(dut_.Eval("IsRunning"));
  EXPECT_TRUE(dut_.Eval("OnlyRobotRunning"));
  Mate(1, {-8.5, 0.0, 0.0});  // the goalkeeper is no field robot
  EXPECT_TRUE(dut_.Eval("OnlyRobotRunning"));
  WorldInfo stopped = MateInfo(3, {0.0, 0.0, 0.0}, ++sequence_);
  stopped.running = false;  // its tactic stops it: no role
  stopped.role.clear();
  dut_.world.OnWorldInfo(stopped);
  EXPECT_TRUE(dut_.Eval("OnlyRobotRunning"));
  Mate(4, {0.0, 0.0, 0.0});
  EXPECT_FALSE(dut_.Eval("OnlyRobotRunning"));
  team_.Advance(1.5);
  EXPECT_TRUE(dut_.Eval("OnlyRobotRunning"));
  dut_.world.mutable_own()->motors_on = false;
  EXPECT_FALSE(dut_.Eval("IsRunning"));
  EXPECT_FALSE(dut_.Eval("OnlyRobotRunning"));
  dut_.world.mutable_own()->motors_on = true;
  dut_.world.mutable_own()->running = false;
  EXPECT_FALSE(dut_.Eval("IsRunning"));
}

// Over many random situations every field robot has exactly one role, at
// most one robot attacks, and the robots agree on it.
TEST(RolesTeamTest, EveryRobotHasExactlyOneRoleAndTheTeamAgrees) {
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> x(-9.0, 9.0);
  std::uniform_real_distribution<double> y(-6.0, 6.0);
  std::bernoulli_distribution sees(0.7);
  for (int trial = 0; trial < 200; ++trial) {
    TestTeam team(5);
    const Vec2 ball{x(rng), y(rng)};
    for (int r = 1; r <= 5; ++r) {
      team.robot(r).Place({x(rng), y(rng), 0.0});
      if (sees(rng)) team.robot(r).See(ball);
    }
    team.ShareWorldInfo();
    int attackers = 0;
    int defenders = 0;
    bool anyone_sees = false;
    for (int r = 2; r <= 5; ++r) {
      Robot& robot = team.robot(r);
      anyone_sees = anyone_sees || robot.world.OwnKnowsBall();
      const int roles =
          robot.Eval("ShouldIGo") + robot.Eval("ShouldIDefend") + robot.Eval("ShouldISupport");
      EXPECT_EQ(roles, 1) << "trial " << trial << " robot " << r;
      attackers += robot.Eval("ShouldIGo");
      defenders += robot.Eval("ShouldIDefend");
    }
    EXPECT_EQ(attackers, anyone_sees ? 1 : 0) << "trial " << trial;
    EXPECT_LE(defenders, 2) << "trial " << trial;
  }
}

TEST(RolesTeamTest, RolesAreFixedDuringASetPieceAndReleasedAtStop) {
  TestTeam team(3);
  Robot& dut = team.robot(2);
  Robot& mate = team.robot(3);
  const Vec2 ball{2.0, 0.0};
  dut.Place({1.0, 0.0, 0.0});
  mate.Place({4.0, 0.0, 0.0});
  dut.See(ball);
  mate.See(ball);
  team.ShareWorldInfo();
  ASSERT_TRUE(dut.Eval("ShouldIGo"));
  ASSERT_TRUE(mate.Eval("ShouldISupport"));

  team.Referee(RefereeCommandKind::kFreeKick, testing::kOurTeam);
  EXPECT_TRUE(dut.Eval("ShouldIGo"));
  EXPECT_TRUE(dut.Eval("ShouldITakeFoul"));
  EXPECT_TRUE(mate.Eval("ShouldIReceiveFoul"));
  // Moving around the ball, the receiver gets closer than the taker: the
  // roles stay as they were fixed at the start.
  for (int tick = 0; tick < 30; ++tick) {
    team.Advance(0.05);
    dut.Place({1.0 - 0.05 * tick, 0.0, 0.0});
    mate.Place({4.0 - 0.1 * tick, 0.0, 0.0});
    dut.See(ball);
    mate.See(ball);
    team.ShareWorldInfo();
    EXPECT_TRUE(dut.Eval("ShouldIGo")) << tick;
    EXPECT_FALSE(dut.Eval("ShouldISupport")) << tick;
    EXPECT_TRUE(mate.Eval("ShouldISupport")) << tick;
  }
  EXPECT_TRUE(mate.Eval("ClosestToBall"));  // live, it would be the attacker
  team.Referee(RefereeCommandKind::kStop);
  EXPECT_FALSE(dut.Eval("ShouldIGo"));
  EXPECT_TRUE(mate.Eval("ShouldIGo"));
}

TEST(RolesTeamTest, ARobotThatFindsTheBallIsEvaluatedAgainOnce) {
  TestTeam team(3);
  Robot& dut = team.robot(2);
  Robot& mate = team.robot(3);
  dut.Place({5.0, 4.0, 0.0});
  mate.Place({-6.0, 0.0, 0.0});
  team.ShareWorldInfo();
  team.Referee(RefereeCommandKind::kCorner, testing::kOurTeam);
  EXPECT_FALSE(dut.Eval("ShouldIGo"));  // fixed before the search, without the ball
  EXPECT_TRUE(dut.Eval("ShouldIFindFoulPosition"));
  team.Advance(1.0);
  dut.See({8.5, 5.5});  // found it
  team.ShareWorldInfo();
  EXPECT_TRUE(dut.Eval("ShouldIGo"));
  EXPECT_TRUE(dut.Eval("ShouldITakeFoul"));
  // and fixed again: losing sight of the ball changes nothing now
  dut.Blind();
  team.Advance(0.5);
  team.ShareWorldInfo();
  EXPECT_TRUE(dut.Eval("ShouldIGo"));
}

// A team of two field robots that nobody sees the ball of keeps one of them
// out of defence, so it looks for the ball; a lone field robot never defends.
TEST(RolesTeamTest, AFieldRobotLooksForTheBallInATeamTooSmallForTwoDefenders) {
  TestTeam team(3);  // the keeper and two field robots
  team.robot(2).Place({-6.0, 1.0, 0.0});
  team.robot(3).Place({-3.0, -1.0, 0.0});
  team.ShareWorldInfo();
  EXPECT_TRUE(team.robot(2).Eval("ShouldIDefend"));  // nearer our goal
  EXPECT_TRUE(team.robot(3).Eval("ShouldISupport"));
  EXPECT_FALSE(team.robot(3).Eval("ShouldIDefend"));

  TestTeam two(2);  // the keeper and one field robot
  two.robot(2).Place({-6.0, 1.0, 0.0});
  two.ShareWorldInfo();
  EXPECT_TRUE(two.robot(2).Eval("ShouldISupport"));
  EXPECT_FALSE(two.robot(2).Eval("ShouldIDefend"));

  // Five robots keep the thesis' two defenders.
  TestTeam five(5);
  for (int r = 2; r <= 5; ++r) five.robot(r).Place({-7.0 + 2.0 * r, 0.0, 0.0});
  five.ShareWorldInfo();
  EXPECT_TRUE(five.robot(2).Eval("ShouldIDefend"));
  EXPECT_TRUE(five.robot(3).Eval("ShouldIDefend"));
  EXPECT_TRUE(five.robot(4).Eval("ShouldISupport"));
}

// Roles fixed while nobody knew the ball are decided again when a searcher
// finds it: the robot that did not search (the defender nearest our goal)
// becomes the receiver, second closest to the ball the searcher found.
TEST(RolesTeamTest, RolesFixedWhileNobodyKnewTheBallAreDecidedAgainWhenATeammateFindsIt) {
  TestTeam team(3);
  Robot& defender = team.robot(2);
  Robot& searcher = team.robot(3);
  defender.Place({-6.0, 0.0, 0.0});
  searcher.Place({3.0, 3.0, 0.0});
  team.ShareWorldInfo();
  team.Referee(RefereeCommandKind::kCorner, testing::kOurTeam);
  ASSERT_TRUE(defender.Eval("ShouldIDefend"));
  ASSERT_FALSE(defender.Eval("ShouldIFindFoulPosition"));  // the defender nearest our goal stays
  ASSERT_TRUE(searcher.Eval("ShouldIFindFoulPosition"));
  team.Advance(2.0);
  searcher.Place({6.5, 4.5, 0.0});
  searcher.See({8.5, 5.5});
  team.ShareWorldInfo();
  EXPECT_TRUE(searcher.Eval("ShouldITakeFoul"));
  EXPECT_FALSE(defender.Eval("ShouldIDefend"));
  EXPECT_TRUE(defender.Eval("ShouldISupport"));
  EXPECT_TRUE(defender.Eval("ShouldIReceiveFoul"));
  // and fixed again: the searcher losing sight of it changes nothing now
  team.Advance(0.5);
  searcher.Blind();
  team.ShareWorldInfo();
  EXPECT_TRUE(defender.Eval("ShouldIReceiveFoul"));
  EXPECT_TRUE(searcher.Eval("ShouldITakeFoul"));
}

// Found by the thesis' Test01 (docs/thesis-tests.md): our penalty with the
// whole team in its own half and the ball on the mark unseen had no taker
// (nobody is ranked to an unknown ball) and nobody searched; the searchers go
// to the opponent penalty area, and whoever finds the ball takes it.
TEST(RolesTeamTest, OurPenaltyThatNobodySeesIsSearchedAndTakenByTheFinder) {
  TestTeam team(4);
  Robot& defender = team.robot(2);
  Robot& searcher = team.robot(3);
  Robot& other = team.robot(4);
  defender.Place({-7.0, 0.0, 0.0});
  searcher.Place({-4.0, 2.0, 0.0});
  other.Place({-5.0, -3.0, 0.0});
  team.ShareWorldInfo();
  team.Referee(RefereeCommandKind::kPenalty, testing::kOurTeam);
  EXPECT_FALSE(defender.Eval("ShouldIFindFoulPosition"));  // the defender nearest our goal stays
  EXPECT_TRUE(searcher.Eval("ShouldIFindFoulPosition"));
  EXPECT_TRUE(other.Eval("ShouldIFindFoulPosition"));
  for (int r = 2; r <= 4; ++r) EXPECT_FALSE(team.robot(r).Eval("ShouldITakeFoul")) << r;
  team.Advance(3.0);
  searcher.Place({2.0, 0.5, 0.0});
  searcher.See({6.0, 0.0});  // the penalty mark
  team.ShareWorldInfo();
  EXPECT_TRUE(searcher.Eval("ShouldITakeFoul"));
  EXPECT_FALSE(other.Eval("ShouldIFindFoulPosition"));  // found: the search ends

  // Their penalty is not searched: the start positions keep the rule
  // distances from the mark.
  TestTeam theirs(4);
  for (int r = 2; r <= 4; ++r) theirs.robot(r).Place({-3.0 + r, 1.0, 0.0});
  theirs.ShareWorldInfo();
  theirs.Referee(RefereeCommandKind::kPenalty, testing::kTheirTeam);
  for (int r = 2; r <= 4; ++r) EXPECT_FALSE(theirs.robot(r).Eval("ShouldIFindFoulPosition")) << r;
}

// Robot 2 of @p team sees @p ball from @p pose when our set piece @p kind
// fixes the roles: it takes it and publishes RoleAttacker. Robot 3 is away.
void FixTakerAttacking(TestTeam* team, RefereeCommandKind kind, Pose2D pose, Vec2 ball) {
  Robot& taker = team->robot(2);
  taker.Place(pose);
  team->robot(3).Place({-6.0, 0.0, 0.0});
  taker.See(ball);
  team->ShareWorldInfo();
  team->Referee(kind, testing::kOurTeam);
  ASSERT_TRUE(taker.Eval("ShouldITakeFoul"));
  taker.world.mutable_own()->role = RoleName(Role::kAttacker);
}

// @p seconds later robot 3 sees @p ball from @p pose, nearer than the taker,
// which has lost sight of it (kicking alone, say).
void ComesNearerThanTheTaker(TestTeam* team, double seconds, Pose2D pose, Vec2 ball) {
  team->Advance(seconds);
  team->robot(3).Place(pose);
  team->robot(3).See(ball);
  team->robot(2).Blind();
  team->ShareWorldInfo();
}

// A robot restarted during our free kick (its first evaluation is inside the
// set piece) must not become a second taker: the taker's role is fixed and
// does not yield.
TEST(RolesTeamTest, ARobotThatJoinsDuringASetPieceLeavesTheAttackerItsRole) {
  TestTeam team(3);
  const Vec2 ball{2.0, 0.0};
  FixTakerAttacking(&team, RefereeCommandKind::kFreeKick, {0.5, 0.0, 0.0}, ball);
  ComesNearerThanTheTaker(&team, 2.0, {2.5, 0.0, 3.14}, ball);
  Robot& newcomer = team.robot(3);
  EXPECT_TRUE(newcomer.Eval("ClosestToBall"));  // live, it would attack
  EXPECT_FALSE(newcomer.Eval("ShouldIGo"));
  EXPECT_FALSE(newcomer.Eval("ShouldITakeFoul"));
  EXPECT_TRUE(newcomer.Eval("ShouldISupport"));
  EXPECT_TRUE(newcomer.Eval("ShouldIReceiveFoul"));  // second, behind the taker
  EXPECT_TRUE(team.robot(2).Eval("ShouldITakeFoul"));

  // Without a teammate in the attacker's role the newcomer takes it.
  TestTeam alone(3);
  alone.Referee(RefereeCommandKind::kFreeKick, testing::kOurTeam);
  ComesNearerThanTheTaker(&alone, 2.0, {2.5, 0.0, 3.14}, ball);
  EXPECT_TRUE(alone.robot(3).Eval("ShouldITakeFoul"));
}

// A restarted robot may decide before discovery lets it hear the taker (the
// join wait is over): it yields when the taker's WorldInfo arrives.
TEST(RolesTeamTest, ARobotThatJoinedBeforeItHeardTheTakerYieldsWhenItDoes) {
  TestTeam team(3);
  const Vec2 ball{2.0, 0.0};
  FixTakerAttacking(&team, RefereeCommandKind::kFreeKick, {0.5, 0.0, 0.0}, ball);
  Robot& newcomer = team.robot(3);
  team.Advance(2.0);
  newcomer.Place({2.5, 0.0, 3.14});
  newcomer.See(ball);
  team.ShareWorldInfo({2});  // the taker is not heard yet
  ASSERT_TRUE(newcomer.Eval("ShouldITakeFoul"));
  team.Advance(0.1);
  team.ShareWorldInfo();
  EXPECT_FALSE(newcomer.Eval("ShouldITakeFoul"));
  EXPECT_TRUE(newcomer.Eval("ShouldIReceiveFoul"));
  EXPECT_TRUE(team.robot(2).Eval("ShouldITakeFoul"));
}

// The same for a robot that was fixed without the ball and finds it while a
// teammate that saw it attacks.
TEST(RolesTeamTest, ARobotThatFindsTheBallLeavesATeammateItsAttackerRole) {
  TestTeam team(3);
  const Vec2 ball{2.0, 0.0};
  FixTakerAttacking(&team, RefereeCommandKind::kCorner, {5.0, 0.0, 3.14}, ball);
  Robot& searcher = team.robot(3);
  ASSERT_FALSE(searcher.Eval("ShouldIGo"));
  ComesNearerThanTheTaker(&team, 1.0, {1.5, 0.0, 0.0}, ball);
  EXPECT_TRUE(searcher.Eval("ClosestToBall"));
  EXPECT_FALSE(searcher.Eval("ShouldIGo"));
  EXPECT_TRUE(team.robot(2).Eval("ShouldIGo"));
}

// A restarted robot has no pairwise order yet. Within the ranking's margin a
// fresh comparison would make it a second attacker beside one whose order
// says it is still ahead; it takes the order from the roles published.
TEST(RolesTeamTest, ARestartedRobotTakesTheBallOrderFromThePublishedRoles) {
  TestTeam team(3);
  Robot& attacker = team.robot(2);
  Robot& restarted = team.robot(3);
  const Vec2 ball{0.0, 0.0};
  attacker.Place({-1.0, 0.0, 0.0});
  restarted.Place({2.0, 0.0, 3.14});
  attacker.See(ball);
  restarted.See(ball);
  team.ShareWorldInfo();
  ASSERT_TRUE(attacker.Eval("ShouldIGo"));
  ASSERT_FALSE(restarted.Eval("ShouldIGo"));
  attacker.world.mutable_own()->role = RoleName(Role::kAttacker);
  restarted.world.mutable_own()->role = RoleName(Role::kSupporter);

  // Robot 3 restarts and comes 0.1 m nearer the ball than the attacker.
  restarted.memory = PredicateMemory{};
  restarted.world.mutable_own()->role.clear();
  restarted.Place({0.9, 0.0, 3.14});
  team.Advance(0.5);
  team.ShareWorldInfo();
  EXPECT_TRUE(attacker.Eval("ShouldIGo"));
  EXPECT_FALSE(restarted.Eval("ShouldIGo"));
  // Beyond the margin the order changes for both.
  restarted.Place({0.5, 0.0, 3.14});
  team.Advance(0.1);
  team.ShareWorldInfo();
  EXPECT_FALSE(attacker.Eval("ShouldIGo"));
  EXPECT_TRUE(restarted.Eval("ShouldIGo"));
}

// Two robots whose estimates disagree (one is mislocalized: it sees the ball
// 0.8 m from where the other does) each rank themselves ahead, beyond the
// margin: two attackers for good. Seen in the roles they publish, the higher
// number yields, for as long as the other attacks.
TEST(RolesTeamTest, TwoAttackersWhoseEstimatesDisagreeSettleOnOne) {
  TestTeam team(3);
  Robot& low = team.robot(2);
  Robot& high = team.robot(3);
  low.Place({-1.0, 0.0, 0.0});
  high.Place({1.1, 0.0, 3.14});
  low.See({0.0, 0.0});
  high.See({0.8, 0.0});
  team.ShareWorldInfo();
  ASSERT_TRUE(low.Eval("ShouldIGo"));
  ASSERT_TRUE(high.Eval("ShouldIGo"));
  for (Robot* r : {&low, &high}) r->world.mutable_own()->role = RoleName(Role::kAttacker);
  for (int tick = 0; tick < 5; ++tick) {  // a handover's overlap: nothing changes yet
    team.ShareWorldInfo();
    EXPECT_TRUE(low.Eval("ShouldIGo")) << tick;
    EXPECT_TRUE(high.Eval("ShouldIGo")) << tick;
    team.Advance(0.1);
  }
  team.Advance(0.1);
  team.ShareWorldInfo();
  EXPECT_TRUE(low.Eval("ShouldIGo"));
  EXPECT_FALSE(high.Eval("ShouldIGo"));
  high.world.mutable_own()->role = RoleName(Role::kSupporter);
  for (int tick = 0; tick < 10; ++tick) {  // and it stays so
    team.Advance(0.1);
    team.ShareWorldInfo();
    EXPECT_TRUE(low.Eval("ShouldIGo")) << tick;
    EXPECT_FALSE(high.Eval("ShouldIGo")) << tick;
  }
  // When the attacker gives the role up, the other ranks by its own estimate again.
  low.world.mutable_own()->role = RoleName(Role::kSupporter);
  team.Advance(0.1);
  team.ShareWorldInfo();
  EXPECT_TRUE(high.Eval("ShouldIGo"));
}

// Two robots fixed as attackers (their estimates differed when the free kick
// came) would both take it; the higher number yields once the conflict
// outlasts a handover, and receives.
TEST(RolesTeamTest, TwoFixedAttackersSettleOnTheLowerNumber) {
  TestTeam team(3);
  Robot& low = team.robot(2);
  Robot& high = team.robot(3);
  const Vec2 ball{0.0, 0.0};
  low.Place({-1.0, 0.0, 0.0});
  high.Place({1.1, 0.0, 3.14});
  low.See(ball);
  high.See(ball);
  team.ShareWorldInfo();
  low.memory.ball_ahead[3] = false;
  high.memory.ball_ahead[2] = false;
  ASSERT_TRUE(low.Eval("ShouldIGo"));
  ASSERT_TRUE(high.Eval("ShouldIGo"));
  team.Referee(RefereeCommandKind::kFreeKick, testing::kOurTeam);
  for (Robot* r : {&low, &high}) r->world.mutable_own()->role = RoleName(Role::kAttacker);
  team.ShareWorldInfo();
  for (int tick = 0; tick < 5; ++tick) {  // a handover's overlap: nothing changes yet
    EXPECT_TRUE(low.Eval("ShouldITakeFoul")) << tick;
    EXPECT_TRUE(high.Eval("ShouldITakeFoul")) << tick;
    team.Advance(0.1);
    team.ShareWorldInfo();
  }
  team.Advance(0.1);
  team.ShareWorldInfo();
  EXPECT_TRUE(low.Eval("ShouldITakeFoul"));
  EXPECT_FALSE(high.Eval("ShouldITakeFoul"));
  EXPECT_TRUE(high.Eval("ShouldIReceiveFoul"));
}

TEST(RolesTeamTest, RolesAreFixedWhileInACommitmentButNotForOthers) {
  TestTeam team(4);
  Robot& attacker = team.robot(2);
  Robot& supporter = team.robot(3);
  Robot& defender = team.robot(4);
  const Vec2 ball{0.0, 0.0};
  attacker.Place({-0.5, 0.0, 0.0});
  supporter.Place({3.0, 0.0, 0.0});
  defender.Place({-6.0, 0.0, 0.0});
  for (Robot* r : {&attacker, &supporter, &defender}) r->See(ball);
  team.Referee(RefereeCommandKind::kStart);
  team.ShareWorldInfo();
  ASSERT_TRUE(attacker.Eval("ShouldIGo"));
  ASSERT_TRUE(supporter.Eval("ShouldISupport"));
  ASSERT_TRUE(defender.Eval("ShouldIDefend"));

  attacker.world.mutable_commitment()->SendRequest(RelationalBehavior::kShortPass,
                                                   team.clock().Now());
  team.DeliverCommitments();
  supporter.world.mutable_commitment()->SendAccept(team.clock().Now());
  team.DeliverCommitments();
  // The ball rolls past the supporter's side; the defender comes forward.
  const Vec2 rolled{3.5, 0.0};
  for (Robot* r : {&attacker, &supporter, &defender}) r->See(rolled);
  defender.Place({2.9, 0.5, 0.0});
  team.Advance(0.1);
  team.ShareWorldInfo();
  EXPECT_TRUE(attacker.Eval("ShouldIGo"));
  EXPECT_TRUE(supporter.Eval("ShouldISupport"));
  EXPECT_TRUE(supporter.Eval("ClosestToBall"));
  EXPECT_FALSE(defender.Eval("ShouldIDefend"));  // not in the pass: live role

  supporter.world.mutable_commitment()->SendStopped(team.clock().Now());
  team.DeliverCommitments();
  attacker.world.mutable_commitment()->Abandon(team.clock().Now());
  EXPECT_TRUE(supporter.Eval("ShouldIGo"));
  EXPECT_FALSE(attacker.Eval("ShouldIGo"));
}

TEST(RolesNamesTest, RoleNamesAreTheNetNames) {
  EXPECT_STREQ(RoleName(Role::kAttacker), "RoleAttacker");
  EXPECT_STREQ(RoleName(Role::kDefender), "RoleDefender");
  EXPECT_STREQ(RoleName(Role::kSupporter), "RoleSupporter");
}

}  // namespace
}  // namespace petrel::wisdom
