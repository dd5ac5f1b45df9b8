// Tests for services/referee/src/match_rules.cpp: goals, balls out, restart spots.
#include "petrel/referee/match_rules.h"

#include <gtest/gtest.h>

namespace petrel::referee {
namespace {

comms::BallTruth BallAt(double x, double y, double z = 0.11) {
  comms::BallTruth b;
  b.position = {x, y, z};
  return b;
}

TEST(MatchRulesTest, AGoalIsTheWholeBallOverTheLineBetweenThePostsUnderTheBar) {
  const wisdom::FieldGeometry f;
  const double line = f.half_length() + 0.5 * f.line_width + f.ball_radius;
  EXPECT_EQ(ScoringTeam(f, BallAt(line + 0.01, 0.0)), 0);  // at +x: the first team attacks it
  EXPECT_EQ(ScoringTeam(f, BallAt(-line - 0.01, 0.5)), 1);
  EXPECT_FALSE(ScoringTeam(f, BallAt(line - 0.01, 0.0)));      // on the line
  EXPECT_FALSE(ScoringTeam(f, BallAt(line + 0.1, 1.2)));       // wide of the post
  EXPECT_FALSE(ScoringTeam(f, BallAt(line + 0.1, 0.0, 1.2)));  // over the bar
  EXPECT_FALSE(ScoringTeam(f, BallAt(line + 0.6, 0.0)));       // past the net
}

TEST(MatchRulesTest, ABallOutSaysWhichLineItCrossedAndWhere) {
  const wisdom::FieldGeometry f;
  EXPECT_FALSE(BallLeftField(f, BallAt(3.0, 5.9)));  // on the touch line: in
  const auto side = BallLeftField(f, BallAt(3.0, 6.5));
  ASSERT_TRUE(side);
  EXPECT_FALSE(side->over_goal_line);
  EXPECT_EQ(side->end, 1);
  EXPECT_DOUBLE_EQ(side->crossed.x, 3.0);
  EXPECT_DOUBLE_EQ(side->crossed.y, f.half_width());
  const auto wide = BallLeftField(f, BallAt(-9.6, -4.0));  // over the -x goal line, wide
  ASSERT_TRUE(wide);
  EXPECT_TRUE(wide->over_goal_line);
  EXPECT_EQ(wide->end, -1);
  EXPECT_EQ(DefenderOf(wide->end), 0);
  EXPECT_DOUBLE_EQ(wide->crossed.x, -f.half_length());
  EXPECT_DOUBLE_EQ(wide->crossed.y, -4.0);
  // Beyond both lines at a corner: the line it is further beyond decides.
  const auto corner = BallLeftField(f, BallAt(9.9, 6.3));
  ASSERT_TRUE(corner);
  EXPECT_TRUE(corner->over_goal_line);
  EXPECT_FALSE(BallLeftField(f, BallAt(9.3, 0.2)));  // in the goal: a goal, not an out
  EXPECT_TRUE(BallLeftField(f, BallAt(9.9, 0.2)));   // behind the net
}

TEST(MatchRulesTest, RestartSpotsFollowTheRules) {
  const wisdom::FieldGeometry f;
  const RestartSpots spots{f, 0.5};
  BallOut touch{false, 1, {8.9, -6.0}};
  EXPECT_DOUBLE_EQ(spots.ThrowIn(touch).x, f.half_length() - 1.0);  // not at the corner
  EXPECT_DOUBLE_EQ(spots.ThrowIn(touch).y, -f.half_width() + 0.5);
  BallOut goal_line{true, -1, {-9.0, 3.0}};
  EXPECT_DOUBLE_EQ(spots.Corner(goal_line).x, -f.half_length() + 0.5);
  EXPECT_DOUBLE_EQ(spots.Corner(goal_line).y, f.half_width() - 0.5);
  EXPECT_DOUBLE_EQ(spots.GoalKick(goal_line).x, -f.half_length() + f.goal_area_depth);
  EXPECT_DOUBLE_EQ(spots.GoalKick(goal_line).y, 0.5 * f.goal_area_width);
  // A dropped ball stays 1 m inside the lines and out of the penalty areas.
  EXPECT_DOUBLE_EQ(spots.DroppedBall({3.0, 7.0}).y, f.half_width() - 1.0);
  EXPECT_DOUBLE_EQ(spots.DroppedBall({8.5, 0.5}).x, f.half_length() - f.penalty_area_depth);
  EXPECT_DOUBLE_EQ(spots.DroppedBall({1.0, 2.0}).x, 1.0);
}

}  // namespace
}  // namespace petrel::referee
