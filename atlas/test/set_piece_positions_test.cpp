// Tests for atlas/src/set_piece_positions.cpp: every position keeps the rule
// distance from the ball, stays in the field and out of forbidden areas.
#include "petrel/atlas/set_piece_positions.h"

#include <gtest/gtest.h>

#include <cmath>

namespace petrel::atlas {
namespace {

// The roles a robot can play at a set piece; the keeper has none of wisdom's.
enum class Role { kAttacker, kSupporter, kDefender, kGoalkeeper };

ActionContext WithBall(double x, double y, Role role) {
  ActionContext c;
  c.ball.confidence = 1.0;
  c.ball.position = {x, y};
  switch (role) {
    case Role::kAttacker: c.team.role = wisdom::Role::kAttacker; break;
    case Role::kSupporter: c.team.role = wisdom::Role::kSupporter; break;
    case Role::kDefender: c.team.role = wisdom::Role::kDefender; break;
    case Role::kGoalkeeper: c.team.goalkeeper = true; break;
  }
  c.pose = {0.0, 0.0, 0.0};
  return c;
}

void ExpectLegal(const ActionContext& c, const wisdom::Pose2D& p, double min_ball_distance) {
  const wisdom::FieldGeometry& f = c.field;
  SCOPED_TRACE(::testing::Message() << "ball (" << c.ball.position.x << ", " << c.ball.position.y
                                    << ") -> (" << p.x << ", " << p.y << ")");
  EXPECT_GE(wisdom::Distance(p.position(), c.ball.position), min_ball_distance - 1e-9);
  EXPECT_TRUE(f.InField(p.position(), -c.robot_radius + 1e-9));
  EXPECT_FALSE(f.InOpponentGoalArea(p.position(), c.robot_radius));
  // Faces the ball.
  const double bearing = std::atan2(c.ball.position.y - p.y, c.ball.position.x - p.x);
  EXPECT_NEAR(wisdom::WrapAngle(bearing - p.theta), 0.0, 1e-9);
}

TEST(FreeKickDefendTest, RuleDistanceAndAreaRulesForEveryRole) {
  const double d = wisdom::RuleDistances{}.set_piece_opponent_distance;
  for (double x = -4.5; x <= 8.0; x += 0.5) {
    for (double y = -5.5; y <= 5.5; y += 1.0) {
      for (const Role role : {Role::kAttacker, Role::kSupporter, Role::kDefender}) {
        const ActionContext c = WithBall(x, y, role);
        const wisdom::Pose2D p = FreeKickDefendPosition(c);
        ExpectLegal(c, p, d);
        if (role != Role::kAttacker) {
          EXPECT_FALSE(c.field.InOwnPenaltyArea(p.position(), c.robot_radius)) << x << " " << y;
        }
        EXPECT_FALSE(c.field.InOwnGoalArea(p.position(), c.robot_radius));
      }
    }
  }
}

TEST(FreeKickDefendTest, AttackerBlocksTheWayToOurGoal) {
  const ActionContext c = WithBall(0.0, 2.0, Role::kAttacker);
  const wisdom::Pose2D p = FreeKickDefendPosition(c);
  const wisdom::Vec2 to_goal = c.field.own_goal() - c.ball.position;
  const wisdom::Vec2 to_p = p.position() - c.ball.position;
  EXPECT_NEAR(std::atan2(to_p.y, to_p.x), std::atan2(to_goal.y, to_goal.x), 1e-9);
  EXPECT_NEAR(to_p.norm(), 3.0 + kRuleMargin, 1e-9);
  // Supporter and defender to either side of it (Figure 11 (a)).
  const wisdom::Pose2D s = FreeKickDefendPosition(WithBall(0.0, 2.0, Role::kSupporter));
  const wisdom::Pose2D d = FreeKickDefendPosition(WithBall(0.0, 2.0, Role::kDefender));
  EXPECT_GT(wisdom::Distance(s.position(), p.position()), 1.2);
  EXPECT_GT(wisdom::Distance(d.position(), p.position()), 1.2);
  EXPECT_LT(std::abs(s.y), std::abs(d.y));  // the supporter on the centre-line side
}

TEST(FreeKickDefendTest, CloseToThePenaltyAreaTheOthersFollowItsEdge) {
  // Figure 11 (b): ball 1.5 m outside our penalty area.
  const ActionContext c = WithBall(-5.25, 1.0, Role::kDefender);
  const wisdom::Pose2D p = FreeKickDefendPosition(c);
  ExpectLegal(c, p, 3.0);
  const double edge_x = -9.0 + 2.25 + c.robot_radius;
  const double edge_y = 3.25 + c.robot_radius;
  const bool on_edge = std::abs(p.x - edge_x) < 0.1 || std::abs(std::abs(p.y) - edge_y) < 0.1;
  EXPECT_TRUE(on_edge) << p.x << " " << p.y;
  // The attacker may enter the penalty area, never the goal area.
  const wisdom::Pose2D a = FreeKickDefendPosition(WithBall(-5.0, 0.0, Role::kAttacker));
  EXPECT_TRUE(c.field.InOwnPenaltyArea(a.position()));
  EXPECT_FALSE(c.field.InOwnGoalArea(a.position(), c.robot_radius));
}

// A free kick near our penalty area (thesis Test01, found by
// deploy/launch/thesis-test.sh): the way to our goal at the rule distance
// ends in our goal area; the attacker moves round the ball instead of closer.
TEST(FreeKickDefendTest, NearOurGoalAreaTheAttackerKeepsTheDistanceBesideIt) {
  const double d = wisdom::RuleDistances{}.set_piece_opponent_distance;
  for (double x = -6.75; x <= -4.5; x += 0.25) {
    for (double y = -4.0; y <= 4.0; y += 0.5) {
      const ActionContext c = WithBall(x, y, Role::kAttacker);
      const wisdom::Pose2D p = FreeKickDefendPosition(c);
      ExpectLegal(c, p, d);
      EXPECT_FALSE(c.field.InOwnGoalArea(p.position(), c.robot_radius));
    }
  }
  const ActionContext c = WithBall(-5.66, 1.84, Role::kAttacker);
  const wisdom::Pose2D p = FreeKickDefendPosition(c);
  EXPECT_NEAR(wisdom::Distance(p.position(), c.ball.position), d + kRuleMargin, 1e-9);
  EXPECT_LT(p.x, c.ball.position.x);  // still between the ball and our goal line
}

// Their penalty at our end: the kick-off formation puts a robot 1.8 m from our
// penalty mark (thesis Test01, deploy/launch/thesis-test.sh seed 11).
TEST(StartPositionTest, KeptTheRuleDistanceFromTheBallAtTheirSetPieces) {
  ActionContext c = WithBall(-6.0, 0.0, Role::kSupporter);
  c.start_pose = {-5.0, 1.5, 0.0};
  c.team.set_piece = wisdom::SetPieceType::kPenalty;
  c.team.set_piece_side = wisdom::Side::kTheirs;
  const wisdom::Pose2D p = StartPositionClearOfBall(c);
  EXPECT_NEAR(wisdom::Distance(p.position(), c.ball.position), 3.0 + kRuleMargin, 1e-9);
  EXPECT_TRUE(c.field.InField(p.position(), -c.robot_radius));
  EXPECT_FALSE(c.field.InOwnGoalArea(p.position(), c.robot_radius));
  c.team.set_piece_side = wisdom::Side::kOurs;  // our penalty: the others keep away too
  EXPECT_GE(wisdom::Distance(StartPositionClearOfBall(c).position(), c.ball.position), 3.0);

  // Their kick-off: outside the centre circle and in our half.
  c = WithBall(0.0, 0.0, Role::kDefender);
  c.start_pose = {-1.0, 0.5, 0.0};
  c.team.set_piece = wisdom::SetPieceType::kKickOff;
  c.team.set_piece_side = wisdom::Side::kTheirs;
  const wisdom::Pose2D k = StartPositionClearOfBall(c);
  EXPECT_GE(wisdom::Distance(k.position(), c.ball.position), 2.0);
  EXPECT_LT(k.x, 0.0);

  // Our free kick, or no ball known: the posture itself.
  c.team.set_piece = wisdom::SetPieceType::kFreeKick;
  c.team.set_piece_side = wisdom::Side::kOurs;
  EXPECT_EQ(StartPositionClearOfBall(c).position(), c.start_pose.position());
  c.team.set_piece_side = wisdom::Side::kTheirs;
  c.ball.confidence = 0.0;
  EXPECT_EQ(StartPositionClearOfBall(c).position(), c.start_pose.position());
}

TEST(CornerKickDefendTest, EveryRoleKeepsTheDistance) {
  for (const double sx : {-1.0, 1.0}) {
    for (const double sy : {-1.0, 1.0}) {
      for (const Role role :
           {Role::kAttacker, Role::kSupporter, Role::kDefender, Role::kGoalkeeper}) {
        const ActionContext c = WithBall(sx * 8.9, sy * 5.9, role);
        const wisdom::Pose2D p = CornerKickDefendPosition(c);
        ExpectLegal(c, p, 3.0);
      }
    }
  }
  // Against us the defender guards the near post.
  const wisdom::Pose2D d = CornerKickDefendPosition(WithBall(-8.9, 5.9, Role::kDefender));
  EXPECT_LT(d.x, -7.0);
  EXPECT_GT(d.y, 0.0);
}

TEST(ThrowInDefendTest, TheTwoClosestCoverTheOthersGoHome) {
  ActionContext c = WithBall(-2.0, 5.9, Role::kSupporter);
  c.robot = 1;
  c.pose = {-2.0, 3.0, 0.0};
  c.start_pose = {-5.0, -1.0, 0.0};
  wisdom::WorldInfo far;
  far.robot = 2;
  far.pose = {-6.0, -4.0, 0.0};
  far.running = true;
  wisdom::WorldInfo near;
  near.robot = 3;
  near.pose = {-1.0, 4.5, 0.0};
  near.running = true;
  c.team.teammates = {far, near};
  EXPECT_EQ(RankByBallDistance(c), 1);
  const wisdom::Pose2D second = ThrowInDefendPosition(c);
  ExpectLegal(c, second, 3.0);
  c.pose = {-1.5, 5.0, 0.0};
  EXPECT_EQ(RankByBallDistance(c), 0);
  const wisdom::Pose2D first = ThrowInDefendPosition(c);
  ExpectLegal(c, first, 3.0);
  EXPECT_GT(wisdom::Distance(first.position(), second.position()), 1.5);
  c.pose = {-8.0, -5.0, 0.0};
  EXPECT_EQ(RankByBallDistance(c), 2);
  c.team.set_piece = wisdom::SetPieceType::kThrowIn;
  c.team.set_piece_side = wisdom::Side::kTheirs;
  EXPECT_EQ(ThrowInDefendPosition(c), c.start_pose);
  // A start posture within the rule distance is left for the rule circle
  // (thesis Test01, seed 19: a posture 2.85 m from the ball).
  c = WithBall(-3.86, 5.5, Role::kSupporter);
  c.team.set_piece = wisdom::SetPieceType::kThrowIn;
  c.team.set_piece_side = wisdom::Side::kTheirs;
  c.robot = 3;
  c.pose = {-0.1, -4.9, 0.0};
  c.start_pose = {-2.5, 3.0, 0.0};
  c.team.teammates = {far, near};
  c.team.teammates[0].pose = {-3.0, 4.0, 0.0};
  c.team.teammates[1].pose = {-4.0, 4.5, 0.0};
  ASSERT_EQ(RankByBallDistance(c), 2);
  const wisdom::Pose2D home = ThrowInDefendPosition(c);
  EXPECT_GE(wisdom::Distance(home.position(), c.ball.position), 3.0);
  EXPECT_TRUE(c.field.InField(home.position(), -c.robot_radius));
}

// The static-pass postures are wisdom's (positions.h), so the IsAt...
// predicates that end the Move2... actions test the same targets.
TEST(StaticPassPositionsTest, ReceiverAndTakerAreWisdomsPostures) {
  ActionContext c = WithBall(4.0, -5.9, Role::kSupporter);
  const wisdom::Pose2D r = ReceiveFoulPosition(c);
  ExpectLegal(c, r, c.team.thresholds.receive_foul_distance);
  EXPECT_NEAR(wisdom::Distance(r.position(), c.ball.position),
              c.team.thresholds.receive_foul_distance, 1e-9);
  EXPECT_LT(r.position().norm(), c.ball.position.norm());  // towards the centre
  const wisdom::Pose2D k = TakeFoulPosition(c);
  EXPECT_NEAR(wisdom::Distance(k.position(), c.ball.position), c.team.thresholds.take_foul_distance,
              1e-9);
  // Ball between taker and receiver, taker facing the receiver's side.
  const double to_r = std::atan2(r.y - k.y, r.x - k.x);
  const double to_b = std::atan2(c.ball.position.y - k.y, c.ball.position.x - k.x);
  EXPECT_NEAR(wisdom::WrapAngle(to_r - to_b), 0.0, 1e-9);
  EXPECT_NEAR(wisdom::WrapAngle(k.theta - to_r), 0.0, 1e-9);
  // At the centre spot (kick-off) both stay on the halfway line.
  const ActionContext kickoff = WithBall(0.0, 0.0, Role::kSupporter);
  EXPECT_NEAR(ReceiveFoulPosition(kickoff).x, 0.0, 1e-9);
  EXPECT_NEAR(TakeFoulPosition(kickoff).x, 0.0, 1e-9);
  // A posture given by the world model wins.
  c.team.postures.receive_foul = wisdom::Pose2D{1.0, 2.0, 3.0};
  EXPECT_EQ(ReceiveFoulPosition(c), (wisdom::Pose2D{1.0, 2.0, 3.0}));
}

}  // namespace
}  // namespace petrel::atlas
