// Tests for services/simworld/match_watch.cpp: goals and balls out of the field.
#include "match_watch.h"

#include <gtest/gtest.h>

namespace petrel::simworld {
namespace {

sim::BallTruth BallAt(double x, double y, double z = 0.11) {
  sim::BallTruth b;
  b.position = {x, y, z};
  return b;
}

const std::vector<std::string> kTeams = {"cyan", "magenta"};

TEST(MatchWatchTest, AGoalIsTheWholeBallOverTheLineBetweenThePostsUnderTheBar) {
  const wisdom::FieldGeometry f;
  const double line = f.half_length() + 0.5 * f.line_width + f.ball_radius;
  EXPECT_EQ(ScoredBy(f, BallAt(line + 0.01, 0.0), kTeams), "cyan");  // at +x: cyan attacks it
  EXPECT_EQ(ScoredBy(f, BallAt(-line - 0.01, 0.5), kTeams), "magenta");
  EXPECT_FALSE(ScoredBy(f, BallAt(line - 0.01, 0.0), kTeams));      // on the line
  EXPECT_FALSE(ScoredBy(f, BallAt(line + 0.1, 1.2), kTeams));       // wide of the post
  EXPECT_FALSE(ScoredBy(f, BallAt(line + 0.1, 0.0, 1.2), kTeams));  // over the bar
  // One team on the field: a ball in the goal it defends (-x) scores for nobody.
  EXPECT_EQ(ScoredBy(f, BallAt(line + 0.1, 0.0), {"cyan"}), "cyan");
  EXPECT_FALSE(ScoredBy(f, BallAt(-line - 0.1, 0.0), {"cyan"}));
}

TEST(MatchWatchTest, ABallOutOfTheFieldComesBackJustInsideWhereItLeft) {
  const wisdom::FieldGeometry f;
  EXPECT_FALSE(OutOfFieldRestart(f, BallAt(3.0, 5.9)));  // on the touch line: in
  const auto side = OutOfFieldRestart(f, BallAt(3.0, 6.5));
  ASSERT_TRUE(side);
  EXPECT_DOUBLE_EQ(side->x, 3.0);
  EXPECT_DOUBLE_EQ(side->y, f.half_width() - 0.5);
  const auto corner = OutOfFieldRestart(f, BallAt(-9.6, -4.0));  // over our goal line, wide
  ASSERT_TRUE(corner);
  EXPECT_DOUBLE_EQ(corner->x, -f.half_length() + 0.5);
  EXPECT_DOUBLE_EQ(corner->y, -4.0);
  EXPECT_FALSE(OutOfFieldRestart(f, BallAt(9.3, 0.2)));  // in the goal: a goal, not an out
  EXPECT_TRUE(OutOfFieldRestart(f, BallAt(9.9, 0.2)));   // behind the net
}

}  // namespace
}  // namespace petrel::simworld
