// Set pieces on whole simulated robots: the foul-defence positions keep the
// rule distance from the ball, and a static pass with its synchronism flags.
#include <gtest/gtest.h>

#include <cmath>
#include <optional>

#include "sim_fixture.h"

namespace petrel::simworld {
namespace {

using atlas::ActionStatus;
using testing::Holds;
using testing::World;
using wisdom::Pose2D;
using wisdom::Vec2;

const wisdom::FieldGeometry kField;
const double kRule = wisdom::RuleDistances{}.set_piece_opponent_distance;

// The roles a robot plays at a set piece; the keeper has none of wisdom's.
enum class Role { kAttacker, kSupporter, kDefender, kGoalkeeper };

// What the team says to a robot of @p role at a set piece of @p piece.
void Pose(robot::Robot& r, Role role, wisdom::SetPieceType piece, wisdom::Side side,
          std::optional<int> partner = std::nullopt) {
  r.PinTeamSituation([=](atlas::TeamSituation* s) {
    s->goalkeeper = role == Role::kGoalkeeper;
    s->role = role == Role::kAttacker    ? wisdom::Role::kAttacker
              : role == Role::kSupporter ? wisdom::Role::kSupporter
              : role == Role::kDefender  ? wisdom::Role::kDefender
                                         : wisdom::Role::kNone;
    s->set_piece = piece;
    s->set_piece_side = side;
    s->partner = partner;
  });
}

// Runs @p action on every robot with @p roles during an opponent set piece and
// checks where they end up.
void DefendAndCheck(LockstepHarness& h, const std::vector<Role>& roles, wisdom::SetPieceType piece,
                    const std::string& action, double seconds) {
  for (int i = 0; i < h.num_robots(); ++i) {
    Pose(h.robot(i), roles[static_cast<std::size_t>(i)], piece, wisdom::Side::kTheirs);
  }
  h.Advance(0.2);  // the robots hear each other before the set piece (the rank is latched)
  for (int i = 0; i < h.num_robots(); ++i) h.robot(i).Command(action);
  h.Advance(seconds);
  const Vec2 ball = h.TrueBall(0);
  for (int i = 0; i < h.num_robots(); ++i) {
    const Pose2D p = h.TruePose(i);
    SCOPED_TRACE(::testing::Message() << "robot " << i << " at (" << p.x << ", " << p.y << ")");
    EXPECT_EQ(h.robot(i).last_tick().commander_status, ActionStatus::kSucceeded);
    EXPECT_GE(wisdom::Distance(p.position(), ball), kRule);
    if (roles[static_cast<std::size_t>(i)] != Role::kGoalkeeper) {
      EXPECT_FALSE(kField.InOwnGoalArea(p.position()));
    }
    for (int j = 0; j < i; ++j) {
      EXPECT_GT(wisdom::Distance(p.position(), h.TruePose(j).position()), 0.5);
    }
  }
}

TEST(SetPiecesInSimTest, FreeKickDefenceKeepsTheRuleDistance) {
  // An opponent free kick 2 m outside our penalty area (Figure 11 (b)); two
  // robots start within 3 m of the ball.
  LockstepHarness h(
      World(115, {{-4.0, 0.0, 0.0}, {-3.0, 2.5, 0.0}, {-7.0, -2.0, 0.0}}, {-4.75, 1.0}));
  DefendAndCheck(h, {Role::kAttacker, Role::kSupporter, Role::kDefender},
                 wisdom::SetPieceType::kFreeKick, "Move2FreeKickDefendPosition", 12.0);
  // Only the attacker stands inside the penalty area.
  EXPECT_TRUE(kField.InOwnPenaltyArea(h.TruePose(0).position()));
  EXPECT_FALSE(kField.InOwnPenaltyArea(h.TruePose(1).position(), 0.2));
  EXPECT_FALSE(kField.InOwnPenaltyArea(h.TruePose(2).position(), 0.2));
}

TEST(SetPiecesInSimTest, CornerDefenceKeepsTheRuleDistance) {
  LockstepHarness h(World(
      116, {{-6.0, 3.0, 0.0}, {-4.0, -1.0, 0.0}, {-7.5, 0.0, 0.0}, {-8.6, 0.0, 0.0}}, {-8.9, 5.9}));
  DefendAndCheck(h, {Role::kAttacker, Role::kSupporter, Role::kDefender, Role::kGoalkeeper},
                 wisdom::SetPieceType::kCorner, "Move2CornerKickDefendPosition", 12.0);
}

TEST(SetPiecesInSimTest, ThrowInDefenceSendsTheTwoClosest) {
  LockstepHarness h(
      World(117, {{-2.0, 4.0, 0.0}, {-1.0, 1.5, 0.0}, {-6.0, -3.0, 0.0}}, {-2.0, 5.95}));
  DefendAndCheck(h, {Role::kAttacker, Role::kSupporter, Role::kDefender},
                 wisdom::SetPieceType::kThrowIn, "Move2ThrowInDefendPosition", 12.0);
  // The third robot went to its start position.
  EXPECT_LT(wisdom::Distance(h.TruePose(2).position(), {-6.0, -3.0}), 0.15);
}

// BehaviorFoulTaker / BehaviorFoulReceiver (3.4.1): positions, the two
// synchronism points through WorldInfo flags, the pass and the catch.
TEST(SetPiecesInSimTest, StaticPassWithSynchronismFlags) {
  LockstepHarness h(World(118, {{0.0, -4.5, 0.0}, {-1.0, 0.0, 0.0}}, {2.0, -5.9}));
  robot::Robot& taker = h.robot(0);
  robot::Robot& receiver = h.robot(1);
  Pose(taker, Role::kAttacker, wisdom::SetPieceType::kThrowIn, wisdom::Side::kOurs, 1);
  Pose(receiver, Role::kSupporter, wisdom::SetPieceType::kThrowIn, wisdom::Side::kOurs, 0);
  taker.Command("Move2TakeFoulPosition");
  receiver.Command("Move2ReceiveFoulPosition");
  ASSERT_TRUE(h.AdvanceUntil(
      [&] { return receiver.last_tick().commander_status == ActionStatus::kSucceeded; }, 15.0));
  const Pose2D at = h.TruePose(1);
  EXPECT_NEAR(wisdom::Distance(at.position(), h.TrueBall(1)),
              wisdom::PredicateThresholds{}.receive_foul_distance, 0.15);
  receiver.Command("SendReady2Receive");
  h.Advance(0.1);
  ASSERT_TRUE(receiver.last_published().sync.test(wisdom::SyncFlag::kReady2Receive));
  receiver.Command("Stop");
  ASSERT_TRUE(h.AdvanceUntil(
      [&] { return taker.last_tick().commander_status == ActionStatus::kSucceeded; }, 15.0));
  // The taker waits for Ready2ReceiveFoul (the partner's flag in its WorldInfo).
  const wisdom::WorldInfo* partner = taker.body().context().team.Teammate(1);
  ASSERT_TRUE(partner != nullptr);
  EXPECT_TRUE(partner->sync.test(wisdom::SyncFlag::kReady2Receive));
  taker.Command("CatchBall");
  ASSERT_TRUE(h.AdvanceUntil([&] { return taker.body().has_ball(); }, 8.0));
  taker.Command("Kick2Foul");
  ASSERT_TRUE(h.AdvanceUntil([&] { return testing::Kicked(h, 0); }, 8.0));
  taker.Command("SendFoulTaken");
  h.Advance(0.1);
  EXPECT_TRUE(taker.last_published().sync.test(wisdom::SyncFlag::kFoulTaken));
  // OurFoulTaken: the receiver moves to the ball and catches it.
  receiver.Command("InterceptBall");
  ASSERT_TRUE(h.AdvanceUntil([&] { return Holds(h, 1) && receiver.body().has_ball(); }, 10.0))
      << "ball at " << h.TrueBall(1).x << ", " << h.TrueBall(1).y;
}

}  // namespace
}  // namespace petrel::simworld
