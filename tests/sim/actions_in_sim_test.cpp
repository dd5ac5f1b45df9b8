// Tests of the primitive actions on whole simulated robots: atlas runtimes
// against the MuJoCo world over DDS on loopback, in lockstep (deterministic).
#include <gtest/gtest.h>

#include <cmath>

#include "petrel/atlas/primitive_actions.h"
#include "sim_fixture.h"

namespace petrel::simworld {
namespace {

using atlas::ActionStatus;
using testing::Holds;
using testing::World;
using wisdom::Pose2D;
using wisdom::Vec2;
constexpr double kPi = 3.14159265358979323846;

TEST(ActionsInSimTest, ReachesAPose) {
  LockstepHarness h(World(110, {{-6.0, -3.0, 0.0}}, {5.0, 5.0}));
  robot::Robot& r = h.robot(0);
  r.Command("Move2Pose", {{"x", 3.0}, {"y", 2.0}, {"theta", 1.5}});
  ASSERT_TRUE(h.AdvanceUntil(
      [&] { return r.last_tick().commander_status == ActionStatus::kSucceeded; }, 15.0));
  h.Advance(0.5);  // and stays
  const Pose2D t = h.TruePose(0);
  EXPECT_NEAR(t.x, 3.0, 0.1);
  EXPECT_NEAR(t.y, 2.0, 0.1);
  EXPECT_NEAR(wisdom::WrapAngle(t.theta - 1.5), 0.0, 0.1);
  // The estimate it navigated by agrees with the truth.
  EXPECT_LT(wisdom::Distance(r.body().pose().position(), t.position()), 0.05);
}

TEST(ActionsInSimTest, CatchesAStationaryBall) {
  LockstepHarness h(World(111, {{-3.0, 0.0, 0.5}}, {-1.0, 1.2}));
  robot::Robot& r = h.robot(0);
  r.Command("CatchBall");
  ASSERT_TRUE(h.AdvanceUntil([&] { return Holds(h, 0) && r.body().has_ball(); }, 10.0))
      << "robot at " << h.TruePose(0).x << ", " << h.TruePose(0).y;
  EXPECT_EQ(r.last_tick().commander_status, ActionStatus::kSucceeded);
  h.Advance(1.0);
  EXPECT_TRUE(Holds(h, 0));
}

TEST(ActionsInSimTest, CatchesASlowlyRollingBall) {
  LockstepHarness h(World(112, {{0.0, 0.0, kPi / 2}}, {-2.5, 2.0}));
  robot::Robot& r = h.robot(0);
  h.Advance(0.5);
  h.PlaceBall({-2.5, 2.0}, {0.6, 0.0});  // rolling across, 2 m ahead of the robot
  r.Command("InterceptBall");
  ASSERT_TRUE(h.AdvanceUntil([&] { return Holds(h, 0) && r.body().has_ball(); }, 10.0));
  h.Advance(1.0);
  EXPECT_TRUE(Holds(h, 0));
}

// BehaviorBaseAttack without its net: Move2DribblePosition, CatchBall,
// Dribble2Goal, then Kick in the opponent penalty area.
TEST(ActionsInSimTest, DribblesFromMidfieldAndScoresInAnEmptyGoal) {
  LockstepHarness h(World(113, {{-1.0, -0.8, 0.0}}, {0.0, 0.0}));
  robot::Robot& r = h.robot(0);
  std::string current;
  auto run = [&](const std::string& name) {
    if (current != name) r.Command(name);
    current = name;
  };
  bool kicked = false;
  const bool scored = h.AdvanceUntil(
      [&] {
        const sim::BallTruth b = sim::GetBallTruth(h.world().model(), h.world().state());
        if (b.position[0] > 9.0 + 0.11 && std::abs(b.position[1]) < 1.0) return true;
        if (kicked) return false;
        const atlas::ActionContext& c = r.body().context();
        if (!c.has_ball) {
          run(current == "Move2DribblePosition" &&
                      r.last_tick().commander_status == ActionStatus::kSucceeded
                  ? "CatchBall"
                  : (current == "CatchBall" ? "CatchBall" : "Move2DribblePosition"));
        } else if (!c.field.InOpponentPenaltyArea(c.pose.position())) {
          run("Dribble2Goal");
        } else {
          run("Kick");
          kicked = true;
        }
        return false;
      },
      40.0);
  EXPECT_TRUE(scored) << "last action " << current << ", ball at "
                      << sim::GetBallTruth(h.world().model(), h.world().state()).position[0];
  EXPECT_TRUE(kicked);
  // It never entered the opponent goal area.
  EXPECT_LT(h.TruePose(0).x, 9.0 - 0.75);
}

// A static pass: the taker turns to its partner and passes with Kick2Foul; the
// receiver intercepts and catches.
TEST(ActionsInSimTest, PassesToATeammateWhoCatchesIt) {
  LockstepHarness h(World(114, {{-2.5, 0.0, 0.0}, {1.5, 2.5, -2.2}}, {-2.0, 0.0}));
  robot::Robot& taker = h.robot(0);
  robot::Robot& receiver = h.robot(1);
  taker.PinTeamSituation([](atlas::TeamSituation* s) { s->partner = 1; });
  receiver.PinTeamSituation([](atlas::TeamSituation* s) { s->partner = 0; });
  taker.Command("CatchBall");
  receiver.Command("Stop");
  ASSERT_TRUE(h.AdvanceUntil([&] { return taker.body().has_ball(); }, 8.0));
  taker.Command("TurnAroundBallToPartner");
  ASSERT_TRUE(h.AdvanceUntil(
      [&] { return taker.last_tick().commander_status == ActionStatus::kSucceeded; }, 8.0));
  ASSERT_TRUE(Holds(h, 0));
  taker.Command("Kick2Foul");
  receiver.Command("InterceptBall");
  ASSERT_TRUE(h.AdvanceUntil([&] { return testing::Kicked(h, 0); }, 3.0));
  taker.Command("MoveAwayFromBall");
  ASSERT_TRUE(h.AdvanceUntil([&] { return Holds(h, 1) && receiver.body().has_ball(); }, 10.0))
      << "ball at " << h.TrueBall(0).x << ", " << h.TrueBall(0).y;
}

// Every registered action runs for a while on a robot in the world: none fails
// (the dribbling ones get the ball first), the robot stays in the field and
// never enters the opponent goal area.
TEST(ActionsInSimTest, EveryActionRunsInTheWorld) {
  LockstepHarness h(World(120, {{-2.0, -1.0, 0.0}, {1.5, 2.0, -1.0}}, {0.0, 0.0}));
  robot::Robot& r = h.robot(0);
  r.PinTeamSituation([](atlas::TeamSituation* s) {
    s->role = wisdom::Role::kAttacker;
    s->partner = 1;
  });
  const wisdom::FieldGeometry field;
  for (const std::string& name : atlas::PrimitiveActionNames()) {
    SCOPED_TRACE(name);
    h.PlaceRobot(0, {-2.0, -1.0, 0.0});
    h.PlaceBall({0.0, 0.0});
    const bool needs_ball = name == "Dribble2Goal" || name == "Dribble2Score" ||
                            name == "Aim2Score" || name == "Kick" || name == "Kick2Foul" ||
                            name == "Dribble2PassLane";
    if (needs_ball) {
      r.Command("CatchBall");
      ASSERT_TRUE(h.AdvanceUntil([&] { return r.body().has_ball(); }, 10.0));
    }
    r.Command(name);
    bool failed = false, left_field = false, in_goal_area = false;
    for (int i = 0; i < 150; ++i) {  // 3 s
      h.Advance(0.02);
      failed |= r.last_tick().commander_status == ActionStatus::kFailed;
      const Vec2 p = h.TruePose(0).position();
      left_field |= !field.InField(p, 0.75);
      in_goal_area |= field.InOpponentGoalArea(p, 0.2);
    }
    EXPECT_FALSE(failed) << r.body().last_command().note;
    EXPECT_FALSE(left_field);
    EXPECT_FALSE(in_goal_area);
  }
}

// A robot that cannot see the ball (more than 5 m away) knows where it is from
// its teammate's WorldInfo (the cooperative ball estimate).
TEST(ActionsInSimTest, CooperativeBallReachesARobotThatCannotSeeIt) {
  LockstepHarness h(World(121, {{-6.0, 0.0, 0.0}, {3.0, 0.0, 0.0}}, {4.5, 1.0}));
  h.robot(0).Command("Stop");
  h.robot(1).Command("Stop");
  h.Advance(1.0);
  const atlas::ActionContext& blind = h.robot(0).body().context();
  EXPECT_FALSE(blind.ball_seen_by_self);
  EXPECT_GT(blind.ball.confidence, 0.3);
  EXPECT_LT(wisdom::Distance(blind.ball.position, h.TrueBall(0)), 0.2);
  EXPECT_TRUE(h.robot(1).body().context().ball_seen_by_self);
}

}  // namespace
}  // namespace petrel::simworld
