// Tests for atlas/src/action_library.cpp and the primitive actions' contracts
// (their behaviour in the simulator is tested in tests/sim/actions_test.cpp).
#include "petrel/atlas/action_library.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

namespace petrel::atlas {
namespace {

using ::testing::HasSubstr;

// Every primitive action named in the thesis' tables 6-19.
const char* const kThesisActions[] = {"Stop",
                                      "Move2Ball",
                                      "CatchBall",
                                      "Kick",
                                      "Kick2Foul",
                                      "Dribble2Goal",
                                      "Dribble2Score",
                                      "Aim2Score",
                                      "Move2DribblePosition",
                                      "InterceptBall",
                                      "SearchBallAllOver",
                                      "SearchBallDefend",
                                      "SearchBallRandomly",
                                      "Move2DefenderPosition",
                                      "CoverGoal",
                                      "CoverGoalFollowingBall",
                                      "FollowBallOnDistance",
                                      "FindPassPosition",
                                      "Move2FreeKickDefendPosition",
                                      "Move2StartPosition",
                                      "Move2ThrowInDefendPosition",
                                      "Move2CornerKickDefendPosition",
                                      "TurnAroundBallToOppGoal",
                                      "TurnAroundBallToPartner",
                                      "Move2Midfield",
                                      "Move2OppPenaltyArea",
                                      "Move2OwnPenaltyArea",
                                      "SearchOppLeftCorner",
                                      "SearchOppRightCorner",
                                      "SearchOwnLeftCorner",
                                      "SearchOwnRightCorner",
                                      "Move2ReceiveFoulPosition",
                                      "Move2TakeFoulPosition",
                                      "Move2DynamicPassReceivePosition",
                                      "MoveAwayFromBall",
                                      "SendReady2Receive",
                                      "SendFoulTaken",
                                      "SendPassDone",
                                      "SendDynamicPassEnded",
                                      "SendPenaltyTaken"};

ActionContext Context() {
  ActionContext c;
  c.pose = {-2.0, 1.0, 0.0};
  c.ball.confidence = 1.0;
  c.ball.position = {0.0, 0.0};
  c.ball_seen_by_self = true;
  c.start_pose = {-4.0, 2.0, 0.0};
  return c;
}

TEST(ActionLibraryTest, EveryThesisActionIsRegisteredAndSteps) {
  ActionLibrary dut;
  RegisterPrimitiveActions(&dut);
  EXPECT_EQ(dut.manifests().size(), std::size(kThesisActions) + 1);  // + Move2Pose
  for (const char* name : kThesisActions) {
    ASSERT_TRUE(dut.Contains(name)) << name;
    auto action = dut.Create(name);
    ActionContext c = Context();
    // The dribbling actions need the ball (without it they fail: "lost the ball").
    const std::string n = name;
    if (n == "Dribble2Goal" || n == "Dribble2Score" || n == "Aim2Score") {
      ActionOutput out;
      EXPECT_EQ(action->Step(c, &out), ActionStatus::kFailed) << name;
      c.has_ball = true;
      c.ball.position = {c.pose.x + c.hold_distance, c.pose.y};
    }
    action->Start(c);
    wisdom::WorldInfo info;
    for (int i = 0; i < 3; ++i) {
      ActionOutput out;
      out.world_info = &info;
      const ActionStatus s = action->Step(c, &out);
      EXPECT_NE(s, ActionStatus::kFailed) << name << ": " << out.note << " (" << name << ")";
      if (out.motion == MotionKind::kNavigate) {
        EXPECT_TRUE(std::isfinite(out.goal.target.x) && std::isfinite(out.goal.target.theta))
            << name;
      }
    }
    ActionOutput last;
    action->Stop(c, &last);
  }
  for (const ActionManifest& m : dut.manifests()) EXPECT_FALSE(m.doc.empty()) << m.name;
}

TEST(ActionLibraryTest, RefusesDuplicatesUnknownNamesAndBadArguments) {
  ActionLibrary dut;
  RegisterPrimitiveActions(&dut);
  EXPECT_THAT([&] { RegisterPrimitiveActions(&dut); },
              ::testing::ThrowsMessage<std::invalid_argument>(
                  HasSubstr("action [Stop] already registered")));
  EXPECT_THAT([&] { dut.Create("Move2Bal"); },
              ::testing::ThrowsMessage<std::out_of_range>(
                  HasSubstr("action [Move2Bal] is not registered")));
  EXPECT_THAT(
      [&] {
        dut.Create("Kick", {{"force", 1.0}});
      },
      ::testing::ThrowsMessage<std::invalid_argument>(
          HasSubstr("has no argument [force] (declared: strength, lob_angle)")));
  EXPECT_THAT(
      [&] {
        dut.Create("Kick", {{"strength", std::string("hard")}});
      },
      ::testing::ThrowsMessage<std::invalid_argument>(HasSubstr("is a string, expected double")));
  EXPECT_NO_THROW(dut.Check("Move2DynamicPassReceivePosition", {{"pass", std::string("short")}}));
}

TEST(SendActionsTest, RaiseTheirFlagOnceAndSucceed) {
  ActionLibrary lib;
  RegisterPrimitiveActions(&lib);
  const std::pair<const char*, wisdom::SyncFlag> sends[] = {
      {"SendReady2Receive", wisdom::SyncFlag::kReady2Receive},
      {"SendFoulTaken", wisdom::SyncFlag::kFoulTaken},
      {"SendPassDone", wisdom::SyncFlag::kPassDone},
      {"SendDynamicPassEnded", wisdom::SyncFlag::kDynamicPassEnded},
      {"SendPenaltyTaken", wisdom::SyncFlag::kPenaltyTaken}};
  for (const auto& [name, flag] : sends) {
    auto dut = lib.Create(name);
    wisdom::WorldInfo info;
    ActionOutput out;
    out.world_info = &info;
    EXPECT_EQ(dut->Step(Context(), &out), ActionStatus::kSucceeded) << name;
    EXPECT_TRUE(info.sync.test(flag)) << name;
    EXPECT_EQ(info.sync.bits(), 1u << static_cast<unsigned>(flag)) << name;
    ActionOutput nowhere;
    EXPECT_EQ(dut->Step(Context(), &nowhere), ActionStatus::kFailed) << name;
  }
}

TEST(KickActionTest, KicksOnlyWithTheBallInFront) {
  ActionLibrary lib;
  RegisterPrimitiveActions(&lib);
  ActionContext c = Context();
  auto dut = lib.Create("Kick", {{"strength", 0.6}});
  dut->Start(c);
  ActionOutput out;
  EXPECT_EQ(dut->Step(c, &out), ActionStatus::kRunning);  // ball 2.2 m away
  EXPECT_FALSE(out.kick.has_value());
  c.has_ball = true;
  ActionOutput out2;
  EXPECT_EQ(dut->Step(c, &out2), ActionStatus::kSucceeded);
  ASSERT_TRUE(out2.kick.has_value());
  EXPECT_DOUBLE_EQ(out2.kick->strength, 0.6);
  ASSERT_TRUE(out2.handler.has_value());
  EXPECT_FALSE(out2.handler->engaged);
  ActionOutput out3;
  EXPECT_EQ(dut->Step(c, &out3), ActionStatus::kSucceeded);
  EXPECT_FALSE(out3.kick.has_value());  // once
  // No kicker: a push through the ball instead.
  c.kicker_operational = false;
  auto push = lib.Create("Kick");
  push->Start(c);
  ActionOutput p;
  push->Step(c, &p);
  EXPECT_EQ(p.motion, MotionKind::kTwist);
  EXPECT_GT(p.twist.vx, 1.0);
  EXPECT_FALSE(p.kick.has_value());
}

// A long pass (BehaviorDynamicPassTaker's Kick) is kicked so that the ball
// reaches the partner slowly enough to be caught, not at full strength.
TEST(KickActionTest, InALongPassKicksWithThePassStrengthToThePartner) {
  ActionLibrary lib;
  RegisterPrimitiveActions(&lib);
  ActionContext c = Context();
  c.has_ball = true;
  c.pose = {0.0, 0.0, 0.0};
  c.partner = 3;
  Teammate t;
  t.robot = 3;
  t.pose = {5.0, 0.0, 3.14};
  c.teammates = {t};
  c.pass = PassKind::kLong;
  auto dut = lib.Create("Kick");
  dut->Start(c);
  ActionOutput out;
  ASSERT_EQ(dut->Step(c, &out), ActionStatus::kSucceeded);
  ASSERT_TRUE(out.kick);
  const double d = t.pose.x - c.hold_distance - 0.3;
  EXPECT_NEAR(out.kick->strength * c.kick_max_speed, std::sqrt(0.64 + 2 * c.ball_deceleration * d),
              1e-9);
  EXPECT_LT(out.kick->strength, 0.5);
  // Outside a long pass (a shot; a short pass never kicks) the strength stands.
  for (const PassKind pass : {PassKind::kNone, PassKind::kShort}) {
    c.pass = pass;
    auto shot = lib.Create("Kick");
    shot->Start(c);
    ActionOutput o;
    ASSERT_EQ(shot->Step(c, &o), ActionStatus::kSucceeded);
    ASSERT_TRUE(o.kick);
    EXPECT_DOUBLE_EQ(o.kick->strength, 1.0);
  }
}

TEST(Kick2FoulTest, PassStrengthGrowsWithDistance) {
  ActionLibrary lib;
  RegisterPrimitiveActions(&lib);
  double strengths[2];
  for (int k = 0; k < 2; ++k) {
    ActionContext c = Context();
    c.has_ball = true;
    c.pose = {0.0, 0.0, 0.0};
    c.partner = 3;
    Teammate t;
    t.robot = 3;
    t.pose = {k == 0 ? 3.0 : 6.0, 0.0, 0.0};
    c.teammates = {t};
    auto dut = lib.Create("Kick2Foul");
    ActionOutput out;
    ASSERT_EQ(dut->Step(c, &out), ActionStatus::kSucceeded);
    ASSERT_TRUE(out.kick);
    strengths[k] = out.kick->strength;
    // v0^2 = v_arrive^2 + 2 a d, d = partner distance - mouth - 0.3
    const double d = t.pose.x - c.hold_distance - 0.3;
    EXPECT_NEAR(strengths[k] * c.kick_max_speed, std::sqrt(0.64 + 2 * c.ball_deceleration * d),
                1e-9);
  }
  EXPECT_GT(strengths[1], strengths[0]);
}

}  // namespace
}  // namespace petrel::atlas
