// The baseline opponent (cortex/nets/baseline, docs/baseline.md) on whole
// robots (robot::Robot on kinematic bodies, tests/scenarios/scenario_match.h):
// it takes its kick-off by running to the ball and shooting into the goal,
// halts on STOP, and keeps the rule distance at the other team's free kick.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <string>

#include "scenario_match.h"

namespace petrel::scenarios {
namespace {

using wisdom::RefereeCommandKind;
using For = ScenarioMatch::For;

constexpr int kKeeper = 1;
constexpr int kField[] = {2, 3, 4, 5};

// Five baseline robots (keeper 1) in their own half, as at a kick-off.
MatchConfig BaselineTeam() {
  MatchConfig c;
  c.field_manifest = BaselineFieldPlayerManifest();
  c.keeper_manifest = BaselineKeeperManifest();
  c.robots = {{kKeeper, {-8.6, 0.0, 0.0}, {-8.6, 0.0, 0.0}, true},
              {2, {-1.0, -2.0, 0.0}, {-1.0, -2.0, 0.0}},
              {3, {-1.0, 2.0, 0.0}, {-1.0, 2.0, 0.0}},
              {4, {-4.0, 1.5, 0.0}, {-4.0, 1.5, 0.0}},
              {5, {-4.0, -1.5, 0.0}, {-4.0, -1.5, 0.0}}};
  return c;
}

// The first time the ball was over the opponent goal line between the posts; -1 if never.
double GoalTime(ScenarioMatch& m) {
  const wisdom::FieldGeometry& f = m.world().params().field;
  for (const auto& [t, ball] : m.ball_track()) {
    if (ball.x > f.half_length() + f.ball_radius && std::abs(ball.y) < 0.5 * f.goal_width) {
      return wisdom::ToSeconds(t);
    }
  }
  return -1.0;
}

TEST(Baseline, TakesItsKickOffByRunningToTheBallAndScoresIntoAnEmptyGoal) {
  ScenarioMatch m(BaselineTeam());
  m.world().PlaceBall({0.0, 0.0});
  m.Referee(RefereeCommandKind::kStop);
  m.RunFor(1.0);
  m.Referee(RefereeCommandKind::kKickoff, For::kUs);
  m.RunFor(5.0);
  // Nobody touches the ball before START.
  EXPECT_LT(std::hypot(m.world().ball().x, m.world().ball().y), 0.05);
  m.Referee(RefereeCommandKind::kStart);
  const double start = m.seconds();
  const bool scored = m.RunFor(40.0, [&] { return GoalTime(m) >= 0.0; });
  ASSERT_TRUE(scored) << "ball at (" << m.world().ball().x << ", " << m.world().ball().y << ")\n"
                      << m.Trace(2) << m.Trace(3);
  // Every field player went for the ball, and the goal came from a kick.
  for (int r : kField) {
    EXPECT_TRUE(m.RanBehavior(r, "BehaviorBaselineStrike")) << m.Trace(r);
    EXPECT_TRUE(m.Ran(r, "CatchBall")) << m.Trace(r);
  }
  int kicks = 0;
  for (int r : kField) kicks += m.robot(r).body().kicks();
  EXPECT_GE(kicks, 1);
  EXPECT_GT(GoalTime(m), start);
  std::cout << "scored " << GoalTime(m) - start << " s after START, " << kicks << " kick(s)\n";
  // The keeper stayed home: never beyond its goal area.
  const wisdom::FieldGeometry& f = m.world().params().field;
  EXPECT_TRUE(m.RanBehavior(kKeeper, "BehaviorBaselineKeeper")) << m.Trace(kKeeper);
  EXPECT_LT(m.world().body(kKeeper).pose.x, -f.half_length() + f.goal_area_depth);
  EXPECT_TRUE(m.ActionFailures().empty()) << m.ActionFailures().front();
  EXPECT_TRUE(m.conflicts().empty()) << m.conflicts().front();
}

TEST(Baseline, HaltsOnStopAndKeepsTheRuleDistanceAtTheirFreeKickUntilItIsTaken) {
  ScenarioMatch m(BaselineTeam());
  const wisdom::Vec2 ball{-2.0, 1.0};
  const double rule = m.world().params().rules.set_piece_opponent_distance;
  m.world().AddOpponent({-1.5, 1.2});  // their taker, behind the ball
  m.world().PlaceBall({1.0, 0.0});
  m.Referee(RefereeCommandKind::kStart);
  m.RunFor(2.0);
  // STOP: every robot commands zero wheels in the tick it arrives.
  m.Referee(RefereeCommandKind::kStop);
  m.Step();
  for (int r : {kKeeper, 2, 3, 4, 5}) {
    for (double w : m.robot(r).body().last_wheels()) EXPECT_EQ(w, 0.0) << "robot " << r;
  }
  m.RunFor(1.0);
  m.world().PlaceBall(ball);
  m.Referee(RefereeCommandKind::kFreeKick, For::kThem);
  m.RunFor(5.0);
  m.Referee(RefereeCommandKind::kStart);
  m.RunFor(1.0);
  // Up to their kick (START included) every robot is at the rule distance.
  for (int r : {kKeeper, 2, 3, 4, 5}) {
    const wisdom::Pose2D& p = m.world().body(r).pose;
    EXPECT_GE(wisdom::Distance(p.position(), ball), rule)
        << "robot " << r << " at (" << p.x << ", " << p.y << ")\n"
        << m.Trace(r);
    if (r != kKeeper) {
      EXPECT_EQ(m.samples(r).back().behavior, "BehaviorFoulDefend") << m.Trace(r);
    }
  }
  // Their taker kicks; the baseline goes for the ball again.
  m.world().PlaceBall(ball, {1.5, -0.5});
  const bool chased = m.RunFor(4.0, [&] {
    return std::all_of(std::begin(kField), std::end(kField), [&](int r) {
      return m.samples(r).back().behavior == "BehaviorBaselineStrike";
    });
  });
  EXPECT_TRUE(chased) << m.Trace(2);
}

}  // namespace
}  // namespace petrel::scenarios
