// Tests for wisdom/src/predicates_ball.cpp.
#include "petrel/wisdom/predicates_ball.h"

#include <gtest/gtest.h>

#include <cmath>

#include "test_team.h"

namespace petrel::wisdom {
namespace {

using testing::BallAt;
using testing::MateInfo;
using testing::Robot;
using testing::TestConfig;
using testing::TestTeam;

class BallTest : public ::testing::Test {
 protected:
  BallTest() : team_(std::vector<WorldModelConfig>{TestConfig(2)}), dut_(team_.robot(2)) {}

  WorldInfo& own() { return *dut_.world.mutable_own(); }
  void Mate(WorldInfo w) {
    w.sequence = ++sequence_;
    dut_.world.OnWorldInfo(w);
  }

  TestTeam team_;
  Robot& dut_;
  std::uint64_t sequence_ = 0;
};

TEST_F(BallTest, SeeBallWithConfidenceAndAgeHysteresis) {
  EXPECT_FALSE(dut_.Eval("SeeBall"));
  own().ball = BallAt({1.0, 0.0}, 0.45);  // not confident enough to start
  EXPECT_FALSE(dut_.Eval("SeeBall"));
  own().ball.confidence = 0.55;
  own().ball.age = Seconds(0.5);  // confident but the measurement is old
  EXPECT_FALSE(dut_.Eval("SeeBall"));
  own().ball.age = Seconds(0.1);
  EXPECT_TRUE(dut_.Eval("SeeBall"));
  int flips = 0;
  bool last = true;
  for (int i = 0; i < 40; ++i) {  // confidence jitters across 0.5, age grows
    own().ball.confidence = i % 2 ? 0.35 : 0.6;
    own().ball.age = Seconds(0.02 * i);
    const bool now = dut_.Eval("SeeBall");
    flips += now != last;
    last = now;
  }
  EXPECT_EQ(flips, 0);
  own().ball.confidence = 0.25;
  EXPECT_FALSE(dut_.Eval("SeeBall"));
  own().ball = BallAt({1.0, 0.0});
  EXPECT_TRUE(dut_.Eval("SeeBall"));
  own().ball.age = Seconds(1.1);  // no measurement for more than 1 s
  EXPECT_FALSE(dut_.Eval("SeeBall"));
}

TEST_F(BallTest, BallPositionKnownFromATeammate) {
  EXPECT_FALSE(dut_.Eval("BallPositionKnown"));
  WorldInfo w = MateInfo(3, {});
  w.ball = BallAt({2.0, 2.0});
  Mate(w);
  EXPECT_TRUE(dut_.Eval("BallPositionKnown"));
  EXPECT_FALSE(dut_.Eval("SeeBall"));
  team_.Advance(1.1);
  EXPECT_FALSE(dut_.Eval("BallPositionKnown"));
}

TEST_F(BallTest, HasBallIsReleasedLate) {
  EXPECT_FALSE(dut_.Eval("HasBall"));
  own().has_ball = true;
  EXPECT_TRUE(dut_.Eval("HasBall"));
  own().has_ball = false;  // one frame dropped while dribbling
  team_.Advance(0.033);
  EXPECT_TRUE(dut_.Eval("HasBall"));
  own().has_ball = true;
  team_.Advance(0.033);
  EXPECT_TRUE(dut_.Eval("HasBall"));
  own().has_ball = false;
  team_.Advance(0.1);
  EXPECT_TRUE(dut_.Eval("HasBall"));
  team_.Advance(0.1);
  EXPECT_FALSE(dut_.Eval("HasBall"));
}

TEST_F(BallTest, CloseToBallWithHysteresis) {
  dut_.Place({0.0, 0.0, 0.0});
  EXPECT_FALSE(dut_.Eval("CloseToBall"));  // no ball known
  dut_.See({0.6, 0.0});
  EXPECT_FALSE(dut_.Eval("CloseToBall"));
  dut_.See({0.45, 0.0});
  EXPECT_TRUE(dut_.Eval("CloseToBall"));
  dut_.See({0.65, 0.0});
  EXPECT_TRUE(dut_.Eval("CloseToBall"));
  dut_.See({0.75, 0.0});
  EXPECT_FALSE(dut_.Eval("CloseToBall"));
}

TEST_F(BallTest, KickerOn) {
  EXPECT_TRUE(dut_.Eval("KickerOn"));
  own().kicker_operational = false;
  EXPECT_FALSE(dut_.Eval("KickerOn"));
}

// After a dropped ball the short pass comes first: a shot waits until the
// ball is held short_pass_shot_hold (thesis Test02: the attacker near their
// goal shot before it could ask for the pass).
TEST_F(BallTest, AfterADroppedBallTheShotWaitsForTheShortPass) {
  team_.Referee(RefereeCommandKind::kDropBall);
  team_.Referee(RefereeCommandKind::kStart);
  own().has_ball = true;
  dut_.Place({5.0, 0.5, 0.0});
  EXPECT_FALSE(dut_.Eval("ShootingOpportunity"));
  team_.Advance(0.6);
  EXPECT_FALSE(dut_.Eval("ShootingOpportunity"));  // the pass may be asked for now
  team_.Advance(0.5);
  EXPECT_TRUE(dut_.Eval("ShootingOpportunity"));  // nobody took it: shoot
}

// With the ball short of 3 m before their goal line and an opponent at it,
// the attacker kicks it forward at once: only facing their goal line, and
// only under pressure.
TEST_F(BallTest, ClearanceOpportunity) {
  own().has_ball = true;
  dut_.Place({-6.0, 1.0, Degrees(20.0)});
  EXPECT_FALSE(dut_.Eval("ClearanceOpportunity"));  // nobody near: dribble on
  Obstacle striker;
  striker.position = {-5.0, 2.0};
  striker.radius = 0.25;
  striker.confidence = 1.0;
  own().obstacles = {striker};
  EXPECT_FALSE(dut_.Eval("ClearanceOpportunity"));  // just caught: a pass may come first
  team_.Advance(0.5);
  EXPECT_FALSE(dut_.Eval("ClearanceOpportunity"));
  team_.Advance(0.4);  // held 0.9 s
  EXPECT_TRUE(dut_.Eval("ClearanceOpportunity"));
  dut_.world.set_we_want_long_pass(true);  // a team that plays long passes passes instead
  EXPECT_FALSE(dut_.Eval("ClearanceOpportunity"));
  dut_.world.set_we_want_long_pass(false);
  EXPECT_TRUE(dut_.Eval("ClearanceOpportunity"));
  dut_.Place({-6.0, 1.0, Degrees(120.0)});  // facing our own goal line's side
  EXPECT_FALSE(dut_.Eval("ClearanceOpportunity"));
  dut_.Place({5.5, 1.0, 0.0});  // deep in their half: still kicked on
  own().obstacles[0].position = {6.5, 1.5};
  EXPECT_TRUE(dut_.Eval("ClearanceOpportunity"));
  dut_.Place({6.2, 3.0, 0.0});  // 3 m from their goal line: dribble and shoot as before
  own().obstacles[0].position = {7.0, 3.5};
  EXPECT_FALSE(dut_.Eval("ClearanceOpportunity"));
  dut_.Place({-6.0, 1.0, 0.0});
  own().obstacles[0].position = {-3.0, 1.0};  // 3 m away: not pressed
  EXPECT_FALSE(dut_.Eval("ClearanceOpportunity"));
  own().obstacles[0].position = {-5.0, 1.0};
  own().has_ball = false;
  team_.Advance(1.0);
  EXPECT_FALSE(dut_.Eval("ClearanceOpportunity"));
}

TEST_F(BallTest, ShootingOpportunity) {
  own().has_ball = true;
  dut_.Place({5.0, 0.5, 0.0});  // 4 m out, aiming at y = 0.5: inside the posts
  EXPECT_TRUE(dut_.Eval("ShootingOpportunity"));

  own().has_ball = false;
  team_.Advance(1.0);
  EXPECT_FALSE(dut_.Eval("ShootingOpportunity"));
  own().has_ball = true;

  dut_.Place({5.0, 0.5, Degrees(30.0)});  // aims far beside the goal
  EXPECT_FALSE(dut_.Eval("ShootingOpportunity"));
  dut_.Place({5.0, 0.5, Degrees(180.0)});  // facing our own goal
  EXPECT_FALSE(dut_.Eval("ShootingOpportunity"));
  dut_.Place({1.0, 0.0, 0.0});  // too far
  EXPECT_FALSE(dut_.Eval("ShootingOpportunity"));

  dut_.Place({5.0, 0.0, 0.0});
  Obstacle keeper;
  keeper.position = {8.6, 0.0};
  keeper.radius = 0.25;
  keeper.confidence = 1.0;
  own().obstacles = {keeper};
  EXPECT_FALSE(dut_.Eval("ShootingOpportunity"));  // the lane is blocked
  own().obstacles[0].position = {8.6, 0.8};
  dut_.Place({5.0, 0.0, Degrees(-4.0)});  // aim at y = -0.28, past the keeper
  EXPECT_TRUE(dut_.Eval("ShootingOpportunity"));
}

TEST_F(BallTest, ShootingOpportunityHysteresisOnRangeAndAim) {
  own().has_ball = true;
  dut_.Place({4.1, 0.0, 0.0});  // 4.9 m: in range
  EXPECT_TRUE(dut_.Eval("ShootingOpportunity"));
  dut_.Place({3.7, 0.0, 0.0});  // 5.3 m: beyond the start range, within the band
  EXPECT_TRUE(dut_.Eval("ShootingOpportunity"));
  dut_.Place({3.4, 0.0, 0.0});  // 5.6 m: out
  EXPECT_FALSE(dut_.Eval("ShootingOpportunity"));
  dut_.Place({3.7, 0.0, 0.0});
  EXPECT_FALSE(dut_.Eval("ShootingOpportunity"));

  // Aim: y at the goal line 0.85 m is 0.15 inside the post: not enough to
  // start (0.25), but enough to keep (0.05).
  const double theta = std::atan2(0.85, 4.0);
  dut_.Place({5.0, 0.0, Degrees(30.0)});  // off target first
  EXPECT_FALSE(dut_.Eval("ShootingOpportunity"));
  dut_.Place({5.0, 0.0, theta});
  EXPECT_FALSE(dut_.Eval("ShootingOpportunity"));
  dut_.Place({5.0, 0.0, 0.0});
  EXPECT_TRUE(dut_.Eval("ShootingOpportunity"));
  dut_.Place({5.0, 0.0, theta});
  EXPECT_TRUE(dut_.Eval("ShootingOpportunity"));
}

TEST_F(BallTest, BallInOppGoalAreaWithHysteresis) {
  dut_.See({8.0, 0.0});  // in front of the goal area (which starts at 8.25)
  EXPECT_FALSE(dut_.Eval("BallInOppGoalArea"));
  dut_.See({8.3, 0.0});  // inside by 5 cm: not yet
  EXPECT_FALSE(dut_.Eval("BallInOppGoalArea"));
  dut_.See({8.5, 0.0});
  EXPECT_TRUE(dut_.Eval("BallInOppGoalArea"));
  dut_.See({8.2, 0.0});  // 5 cm outside: still
  EXPECT_TRUE(dut_.Eval("BallInOppGoalArea"));
  dut_.See({8.1, 0.0});
  EXPECT_FALSE(dut_.Eval("BallInOppGoalArea"));
  dut_.See({-8.5, 0.0});  // our goal area is not theirs
  EXPECT_FALSE(dut_.Eval("BallInOppGoalArea"));
}

TEST_F(BallTest, BallCloseToOwnGoalWithHysteresis) {
  dut_.See({-4.0, 0.0});  // 5 m
  EXPECT_FALSE(dut_.Eval("BallCloseToOwnGoal"));
  dut_.See({-5.5, 0.0});  // 3.5 m
  EXPECT_TRUE(dut_.Eval("BallCloseToOwnGoal"));
  dut_.See({-4.7, 0.0});  // 4.3 m: still
  EXPECT_TRUE(dut_.Eval("BallCloseToOwnGoal"));
  dut_.See({-4.4, 0.0});
  EXPECT_FALSE(dut_.Eval("BallCloseToOwnGoal"));
}

// Our goal line is at x = -9, the posts at y = +-1.
TEST_F(BallTest, BallShotAtOwnGoalWhenItRollsAtTheMouth) {
  const auto shot = [&](Vec2 at, Vec2 velocity) {
    own().ball = BallAt(at);
    own().ball.velocity = velocity;
    return dut_.Eval("BallShotAtOwnGoal");
  };
  EXPECT_FALSE(shot({-4.0, 0.0}, {0.0, 0.0}));   // lying still
  EXPECT_TRUE(shot({-4.0, 0.0}, {-2.0, 0.0}));   // straight at the goal
  EXPECT_FALSE(shot({-4.0, 0.0}, {2.0, 0.0}));   // away from it
  EXPECT_FALSE(shot({-4.0, 0.0}, {-2.0, 1.0}));  // meets the line at y = 2.5
  EXPECT_TRUE(shot({-4.0, 0.0}, {-2.0, 0.5}));   // at y = 1.25: within the 0.3 m margin
  EXPECT_TRUE(shot({-4.0, 0.0}, {-2.0, 0.6}));   // at y = 1.5: held within 0.6 m
  EXPECT_FALSE(shot({-4.0, 0.0}, {-2.0, 0.7}));  // at y = 1.75: off
  EXPECT_FALSE(shot({-4.0, 0.0}, {-2.0, 0.6}));  // and not again at 1.5 before 1.3
  EXPECT_TRUE(shot({-4.0, 0.0}, {-1.1, 0.0}));   // faster than 1 m/s starts it
  EXPECT_TRUE(shot({-4.0, 0.0}, {-0.7, 0.0}));   // held above 0.6 m/s
  EXPECT_FALSE(shot({-4.0, 0.0}, {-0.5, 0.0}));  // slower: over
  EXPECT_FALSE(shot({-4.0, 0.0}, {-0.8, 0.0}));  // and 0.8 does not start it again
  EXPECT_FALSE(shot({2.5, 0.0}, {-3.0, 0.0}));   // more than 9 m from our goal line
  own().ball.confidence = 0.0;                   // nobody knows the ball
  EXPECT_FALSE(dut_.Eval("BallShotAtOwnGoal"));
}

TEST_F(BallTest, PossessionAndLongPassWish) {
  EXPECT_FALSE(dut_.Eval("AttackerHasBall"));
  EXPECT_FALSE(dut_.Eval("BallInOurPossession"));
  WorldInfo attacker = MateInfo(3, {1.0, 0.0, 0.0});
  attacker.has_ball = true;
  attacker.role = "RoleAttacker";
  Mate(attacker);
  EXPECT_TRUE(dut_.Eval("AttackerHasBall"));
  EXPECT_TRUE(dut_.Eval("BallInOurPossession"));
  EXPECT_FALSE(dut_.Eval("WeWantLongPass"));
  EXPECT_FALSE(dut_.Eval("ShouldFindPassPosition"));

  dut_.world.set_we_want_long_pass(true);
  EXPECT_TRUE(dut_.Eval("WeWantLongPass"));
  EXPECT_TRUE(dut_.Eval("ShouldFindPassPosition"));
  own().has_ball = true;  // the one with the ball does not look for a pass position
  EXPECT_FALSE(dut_.Eval("ShouldFindPassPosition"));
  own().has_ball = false;
  team_.Advance(0.5);

  dut_.world.set_we_want_long_pass(false);
  EXPECT_FALSE(dut_.Eval("WeWantLongPass"));
  WorldInfo coach = MateInfo(4, {}, 1);
  coach.sync.set(SyncFlag::kWeWantLongPass);
  coach.running = false;  // a stopped robot may still carry the team's wish
  coach.role.clear();
  Mate(coach);
  EXPECT_TRUE(dut_.Eval("WeWantLongPass"));
  team_.Advance(1.1);
  EXPECT_FALSE(dut_.Eval("WeWantLongPass"));
  EXPECT_FALSE(dut_.Eval("AttackerHasBall"));  // stale
}

TEST_F(BallTest, IsNearOppGoalWithinTheShootingRangeBand) {
  dut_.Place({4.1, 0.0, Degrees(180.0)});  // 4.9 m, facing away: near is about position only
  EXPECT_TRUE(dut_.Eval("IsNearOppGoal"));
  dut_.Place({3.7, 0.0, 0.0});  // 5.3 m: within the band, stays near
  EXPECT_TRUE(dut_.Eval("IsNearOppGoal"));
  dut_.Place({3.4, 0.0, 0.0});  // 5.6 m: out
  EXPECT_FALSE(dut_.Eval("IsNearOppGoal"));
  dut_.Place({3.7, 0.0, 0.0});  // must come back within 5 m
  EXPECT_FALSE(dut_.Eval("IsNearOppGoal"));
  dut_.Place({6.0, 3.9, 0.0});  // 4.9 m diagonally
  EXPECT_TRUE(dut_.Eval("IsNearOppGoal"));
}

TEST(BallConfigTest, WeWantLongPassFromConfig) {
  WorldModelConfig config = TestConfig(2);
  config.we_want_long_pass = true;
  TestTeam team(std::vector<WorldModelConfig>{config});
  EXPECT_TRUE(team.robot(2).Eval("WeWantLongPass"));
  EXPECT_TRUE(team.robot(2).world.NextWorldInfo().sync.test(SyncFlag::kWeWantLongPass));
}

}  // namespace
}  // namespace petrel::wisdom
