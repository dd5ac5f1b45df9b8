// Tests for wisdom/src/predicates_positions.cpp and wisdom/src/positions.cpp.
#include "petrel/wisdom/predicates_positions.h"

#include <gtest/gtest.h>

#include "petrel/wisdom/positions.h"
#include "test_team.h"

namespace petrel::wisdom {
namespace {

using testing::MateInfo;
using testing::Robot;
using testing::TestConfig;
using testing::TestTeam;

constexpr double kTol = 1e-9;

class PositionsTest : public ::testing::Test {
 protected:
  PositionsTest() : team_(std::vector<WorldModelConfig>{TestConfig(2)}), dut_(team_.robot(2)) {}
  TestTeam team_;
  Robot& dut_;
};

// With an opponent at the ball the robot takes it from where it comes
// (against the baseline's strikers going round the ball lost the race).
TEST_F(PositionsTest, AContestedBallIsTakenFromThisRobotsSide) {
  dut_.Place({2.0, 4.0, 0.0});
  dut_.See({5.0, 4.0});
  Obstacle opponent;
  opponent.position = {5.8, 4.2};
  opponent.radius = 0.25;
  opponent.confidence = 1.0;
  dut_.world.mutable_own()->obstacles = {opponent};
  const Pose2D p = *DribblePosition(dut_.world);
  EXPECT_NEAR(p.x, 5.0 - 0.4, kTol);  // before the ball, on our side
  EXPECT_NEAR(p.y, 4.0, kTol);
  EXPECT_NEAR(p.theta, 0.0, kTol);                               // facing it
  dut_.world.mutable_own()->obstacles[0].position = {7.0, 4.2};  // 2 m away: not contested
  const Vec2 u = Normalized(Vec2{9.0, 0.0} - Vec2{5.0, 4.0}, {1.0, 0.0});
  EXPECT_NEAR(DribblePosition(dut_.world)->theta, Heading(u), kTol);
}

TEST_F(PositionsTest, DribblePositionIsBehindTheBallFacingTheGoal) {
  EXPECT_FALSE(DribblePosition(dut_.world).has_value());
  EXPECT_FALSE(dut_.Eval("IsAtDribblePosition"));
  dut_.See({5.0, 4.0});
  const Pose2D p = *DribblePosition(dut_.world);
  // On the line from the goal through the ball, 0.4 m beyond the ball.
  const Vec2 u = Normalized(Vec2{9.0, 0.0} - Vec2{5.0, 4.0}, {1.0, 0.0});
  EXPECT_NEAR(p.x, 5.0 - 0.4 * u.x, kTol);
  EXPECT_NEAR(p.y, 4.0 - 0.4 * u.y, kTol);
  EXPECT_NEAR(p.theta, Heading(u), kTol);

  dut_.Place(p);
  EXPECT_TRUE(dut_.Eval("IsAtDribblePosition"));
  dut_.Place({p.x, p.y, p.theta + Degrees(15.0)});  // within the heading band
  EXPECT_TRUE(dut_.Eval("IsAtDribblePosition"));
  dut_.Place({p.x, p.y, p.theta + Degrees(25.0)});
  EXPECT_FALSE(dut_.Eval("IsAtDribblePosition"));
  dut_.Place({p.x, p.y, p.theta + Degrees(15.0)});  // must come back to 10 degrees
  EXPECT_FALSE(dut_.Eval("IsAtDribblePosition"));
  dut_.Place({p.x + 1.0, p.y, p.theta});  // away
  EXPECT_FALSE(dut_.Eval("IsAtDribblePosition"));
  dut_.Place({p.x + 0.2, p.y, p.theta});  // 0.2 m off: not yet
  EXPECT_FALSE(dut_.Eval("IsAtDribblePosition"));
  dut_.Place({p.x + 0.1, p.y, p.theta});
  EXPECT_TRUE(dut_.Eval("IsAtDribblePosition"));
  dut_.Place({p.x + 0.25, p.y, p.theta});  // and may drift to 0.3 m
  EXPECT_TRUE(dut_.Eval("IsAtDribblePosition"));
  dut_.Place({p.x + 0.35, p.y, p.theta});
  EXPECT_FALSE(dut_.Eval("IsAtDribblePosition"));
}

TEST_F(PositionsTest, StaticPassPositionsFaceEachOther) {
  dut_.See({6.0, 6.0});  // a throw-in on the left touch line
  const Pose2D take = *TakeFoulPosition(dut_.world);
  const Pose2D receive = *ReceiveFoulPosition(dut_.world);
  EXPECT_NEAR(Distance(take.position(), {6.0, 6.0}), 0.4, kTol);
  EXPECT_NEAR(Distance(receive.position(), {6.0, 6.0}), 2.0, kTol);
  EXPECT_LT(receive.position().norm(), 6.0 * std::sqrt(2.0));  // towards the centre
  EXPECT_NEAR(AngleBetween(take.theta, Heading(receive.position() - take.position())), 0.0, kTol);
  EXPECT_NEAR(AngleBetween(receive.theta, Heading(Vec2{6.0, 6.0} - receive.position())), 0.0, kTol);
  EXPECT_TRUE(dut_.world.field().InField(receive.position()));

  dut_.Place(take);
  EXPECT_TRUE(dut_.Eval("IsAtTakeFoulPosition"));
  EXPECT_FALSE(dut_.Eval("IsAtReceiveFoulPosition"));
  dut_.Place(receive);
  EXPECT_TRUE(dut_.Eval("IsAtReceiveFoulPosition"));
  EXPECT_FALSE(dut_.Eval("IsAtTakeFoulPosition"));
  dut_.Place({receive.x, receive.y, receive.theta + Degrees(90.0)});  // looking away
  EXPECT_FALSE(dut_.Eval("IsAtReceiveFoulPosition"));
}

TEST_F(PositionsTest, KickoffPositionsStayOnTheHalfwayLine) {
  dut_.See({0.0, 0.0});
  const Pose2D take = *TakeFoulPosition(dut_.world);
  const Pose2D receive = *ReceiveFoulPosition(dut_.world);
  EXPECT_NEAR(take.x, 0.0, kTol);
  EXPECT_NEAR(receive.x, 0.0, kTol);
  EXPECT_NEAR(receive.y, 2.0, kTol);
  EXPECT_NEAR(take.y, -0.4, kTol);
}

TEST_F(PositionsTest, StartDefenderMidfield) {
  const Pose2D start = StartPosition(dut_.world);
  EXPECT_EQ(start, DefaultStartPosition(dut_.world.config(), 2));
  EXPECT_FALSE(dut_.Eval("IsAtStartPosition"));
  dut_.Place({start.x + 0.1, start.y, 2.0});  // heading does not matter
  EXPECT_TRUE(dut_.Eval("IsAtStartPosition"));

  WorldModelConfig config = TestConfig(3);
  config.start_positions[3] = {-2.0, 1.0, 0.0};
  TestTeam other(std::vector<WorldModelConfig>{config});
  EXPECT_EQ(StartPosition(other.robot(3).world), (Pose2D{-2.0, 1.0, 0.0}));

  EXPECT_EQ(DefenderPosition(dut_.world, 0), (Pose2D{-7.0, 1.0, 0.0}));
  EXPECT_EQ(DefenderPosition(dut_.world, 1), (Pose2D{-7.0, -1.0, 0.0}));
  EXPECT_EQ(DefenderPosition(dut_.world, 5), (Pose2D{-7.0, -1.0, 0.0}));
  dut_.Place({-7.0, 1.0, 0.0});  // alone: goal rank 0
  EXPECT_TRUE(dut_.Eval("IsAtDefenderPosition"));
  dut_.Place({-7.0, -1.0, 0.0});
  EXPECT_FALSE(dut_.Eval("IsAtDefenderPosition"));

  const Pose2D mid = MidfieldPosition(dut_.world);
  EXPECT_LT(mid.x, 0.0);
  dut_.Place(mid);
  EXPECT_TRUE(dut_.Eval("IsAtMidfield"));
  dut_.Place({2.0, 0.0, 0.0});
  EXPECT_FALSE(dut_.Eval("IsAtMidfield"));
}

TEST_F(PositionsTest, PenaltyAreasWithMargin) {
  dut_.Place({6.5, 0.0, 0.0});  // 0.25 m before the opponent penalty area (6.75)
  EXPECT_TRUE(dut_.Eval("IsAtOppPenaltyArea"));
  dut_.Place({6.4, 0.0, 0.0});  // within the wider leaving margin
  EXPECT_TRUE(dut_.Eval("IsAtOppPenaltyArea"));
  dut_.Place({6.3, 0.0, 0.0});
  EXPECT_FALSE(dut_.Eval("IsAtOppPenaltyArea"));
  dut_.Place({6.4, 0.0, 0.0});
  EXPECT_FALSE(dut_.Eval("IsAtOppPenaltyArea"));
  dut_.Place({8.0, 3.0, 0.0});
  EXPECT_TRUE(dut_.Eval("IsAtOppPenaltyArea"));
  EXPECT_FALSE(dut_.Eval("IsAtOwnPenaltyArea"));
  dut_.Place({-8.0, -3.0, 0.0});
  EXPECT_TRUE(dut_.Eval("IsAtOwnPenaltyArea"));
  EXPECT_FALSE(dut_.Eval("IsAtOppPenaltyArea"));
}

TEST_F(PositionsTest, CornerSearchPostures) {
  const char* kNames[] = {"IsAtOppLeftCorner", "IsAtOppRightCorner", "IsAtOwnLeftCorner",
                          "IsAtOwnRightCorner"};
  const Corner kCorners[] = {Corner::kOppLeft, Corner::kOppRight, Corner::kOwnLeft,
                             Corner::kOwnRight};
  for (int i = 0; i < 4; ++i) {
    const Pose2D p = CornerSearchPosition(dut_.world, kCorners[i]);
    EXPECT_TRUE(dut_.world.field().InField(p.position()));
    dut_.Place(p);
    for (int j = 0; j < 4; ++j) EXPECT_EQ(dut_.Eval(kNames[j]), i == j) << kNames[i];
  }
  const Pose2D opp_left = CornerSearchPosition(dut_.world, Corner::kOppLeft);
  EXPECT_GT(opp_left.x, 0.0);
  EXPECT_GT(opp_left.y, 0.0);
  EXPECT_NEAR(opp_left.theta, Degrees(45.0), kTol);
}

TEST(DynamicPassPositionTest, ShortPassInFrontOfTheAttackerLongPassInPlace) {
  TestTeam team(3);
  Robot& receiver = team.robot(3);
  Robot& attacker = team.robot(2);
  attacker.Place({0.0, 0.0, Degrees(90.0)});
  receiver.Place({3.0, 0.0, 0.0});
  EXPECT_FALSE(DynamicPassReceivePosition(receiver.world).has_value());  // no partner
  EXPECT_FALSE(receiver.Eval("IsAtDynamicPassReceivePosition"));

  attacker.world.mutable_commitment()->SendRequest(RelationalBehavior::kShortPass,
                                                   team.clock().Now());
  team.DeliverCommitments();
  receiver.world.mutable_commitment()->SendAccept(team.clock().Now());
  team.ShareWorldInfo();
  const Pose2D p = *DynamicPassReceivePosition(receiver.world);
  EXPECT_NEAR(p.x, 0.0, kTol);
  EXPECT_NEAR(p.y, 1.2, kTol);
  EXPECT_NEAR(AngleBetween(p.theta, Degrees(-90.0)), 0.0, kTol);
  EXPECT_FALSE(receiver.Eval("IsAtDynamicPassReceivePosition"));
  receiver.Place(p);
  EXPECT_TRUE(receiver.Eval("IsAtDynamicPassReceivePosition"));

  receiver.Place({3.0, 0.0, 0.0});
  receiver.world.mutable_commitment()->Abandon(team.clock().Now());
  receiver.world.mutable_commitment()->SendRequest(RelationalBehavior::kLongPass,
                                                   team.clock().Now());
  team.DeliverCommitments();
  attacker.world.mutable_commitment()->SendAccept(team.clock().Now());
  team.DeliverCommitments();
  receiver.world.mutable_commitment()->SendCommitted(team.clock().Now(), 2);
  const Pose2D q = *DynamicPassReceivePosition(receiver.world);
  EXPECT_NEAR(q.x, 3.0, kTol);
  EXPECT_NEAR(AngleBetween(q.theta, Degrees(180.0)), 0.0, kTol);
  EXPECT_FALSE(receiver.Eval("IsAtDynamicPassReceivePosition"));  // not facing the attacker
  receiver.Place({3.0, 0.0, Degrees(175.0)});
  EXPECT_TRUE(receiver.Eval("IsAtDynamicPassReceivePosition"));
}

TEST_F(PositionsTest, IsTurnedToOppGoalNeedsGoalAndBallAhead) {
  EXPECT_FALSE(dut_.Eval("IsTurnedToOppGoal"));  // nobody knows the ball
  dut_.Place({2.0, 1.0, Heading(Vec2{9.0, 0.0} - Vec2{2.0, 1.0})});
  dut_.See({2.5, 1.0});  // the ball is 8 degrees off the heading: both within 10
  EXPECT_TRUE(dut_.Eval("IsTurnedToOppGoal"));
  dut_.See({2.5, 1.3});  // ball 30 degrees off: not turned
  EXPECT_FALSE(dut_.Eval("IsTurnedToOppGoal"));
  dut_.world.mutable_own()->has_ball = true;  // held: only the goal counts
  EXPECT_TRUE(dut_.Eval("IsTurnedToOppGoal"));
  const double goal = Heading(Vec2{9.0, 0.0} - Vec2{2.0, 1.0});
  dut_.Place({2.0, 1.0, goal + Degrees(15.0)});  // within the 20 degree band: kept
  EXPECT_TRUE(dut_.Eval("IsTurnedToOppGoal"));
  dut_.Place({2.0, 1.0, goal + Degrees(25.0)});
  EXPECT_FALSE(dut_.Eval("IsTurnedToOppGoal"));
  dut_.Place({2.0, 1.0, goal + Degrees(15.0)});  // must come back within 10 degrees
  EXPECT_FALSE(dut_.Eval("IsTurnedToOppGoal"));
}

}  // namespace
}  // namespace petrel::wisdom
