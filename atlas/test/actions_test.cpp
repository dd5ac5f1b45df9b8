// Tests for atlas's primitive actions (src/actions), their registration in
// cortex's registry, the ActionHost's rule for several marked actions, and the
// actions' contracts (their behaviour in the simulator is tested in
// tests/sim/actions_in_sim_test.cpp).
#include "petrel/atlas/primitive_actions.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "petrel/cortex/hierarchy.h"
#include "petrel/cortex/hierarchy_executor.h"
#include "petrel/cortex/pnml.h"

namespace petrel::atlas {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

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
                                      "MoveAwayFromBall"};
// Beyond the thesis' tables: a plain drive (tests) and the set piece's pass
// after a dribble (issue 16).
const char* const kOtherActions[] = {"Move2Pose", "Dribble2PassLane"};

ActionContext Context() {
  ActionContext c;
  c.pose = {-2.0, 1.0, 0.0};
  c.ball.confidence = 1.0;
  c.ball.position = {0.0, 0.0};
  c.ball_seen_by_self = true;
  c.start_pose = {-4.0, 2.0, 0.0};
  return c;
}

// The actions of one robot, made from the one registry, and stepped by hand
// through atlas's side of their interface.
class Actions {
 public:
  Actions() { RegisterPrimitiveActions(&host, &registry); }
  std::unique_ptr<Action> Make(
      const std::string& name,
      const std::vector<std::pair<std::string, cortex::ArgValue>>& args = {}) {
    std::unique_ptr<cortex::PrimitiveAction> a = registry.Create(name, args);
    Action* atlas_action = dynamic_cast<Action*>(a.get());
    EXPECT_NE(atlas_action, nullptr) << name;
    a.release();
    return std::unique_ptr<Action>(atlas_action);
  }
  ActionHost host;
  cortex::ActionRegistry registry;
};

wisdom::WorldInfo Mate(int robot, const wisdom::Pose2D& pose) {
  wisdom::WorldInfo t;
  t.robot = robot;
  t.pose = pose;
  return t;
}

TEST(PrimitiveActionsTest, EveryThesisActionIsRegisteredAndSteps) {
  Actions lib;
  EXPECT_EQ(lib.registry.size(), std::size(kThesisActions) + std::size(kOtherActions));
  EXPECT_EQ(PrimitiveActionNames().size(), lib.registry.size());
  std::vector<const char*> names(std::begin(kThesisActions), std::end(kThesisActions));
  names.insert(names.end(), std::begin(kOtherActions), std::end(kOtherActions));
  for (const char* name : names) {
    ASSERT_TRUE(lib.registry.Contains(name)) << name;
    auto action = lib.Make(name);
    EXPECT_EQ(action->host(), &lib.host);
    ActionContext c = Context();
    // The dribbling actions need the ball (without it they fail: "lost the ball").
    const std::string n = name;
    if (n == "Dribble2Goal" || n == "Dribble2Score" || n == "Aim2Score" ||
        n == "Dribble2PassLane") {
      ActionOutput out;
      EXPECT_EQ(action->Act(c, &out), ActionStatus::kFailed) << name;
      c.has_ball = true;
      c.ball.position = {c.pose.x + c.hold_distance, c.pose.y};
    }
    action->OnStart(c);
    for (int i = 0; i < 3; ++i) {
      ActionOutput out;
      const ActionStatus s = action->Act(c, &out);
      EXPECT_NE(s, ActionStatus::kFailed) << name << ": " << out.note << " (" << name << ")";
      if (out.motion == MotionKind::kNavigate) {
        EXPECT_TRUE(std::isfinite(out.goal.target.x) && std::isfinite(out.goal.target.theta))
            << name;
      }
    }
    action->OnStop(c);
  }
  for (const cortex::ActionManifest& m : lib.registry.manifests()) {
    EXPECT_FALSE(m.description.empty()) << m.name;
  }
}

TEST(PrimitiveActionsTest, RefusesDuplicatesUnknownNamesAndBadArguments) {
  Actions lib;
  EXPECT_THAT([&] { RegisterPrimitiveActions(&lib.host, &lib.registry); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("action [Stop] already registered")));
  EXPECT_THAT([&] { (void)lib.registry.Create("Move2Bal"); },
              ThrowsMessage<std::out_of_range>(HasSubstr("action [Move2Bal] is not registered")));
  EXPECT_THAT(
      [&] {
        (void)lib.registry.Create("Kick", {{"force", 1.0}});
      },
      ThrowsMessage<std::invalid_argument>(
          HasSubstr("no argument [force] (it takes strength (number, default 1), lob_angle "
                    "(number, default 0))")));
  EXPECT_THAT(
      [&] {
        (void)lib.registry.Create("Kick", {{"strength", std::string("hard")}});
      },
      ThrowsMessage<std::invalid_argument>(
          HasSubstr("argument [strength] is a number, got the string hard")));
  EXPECT_NO_THROW((void)lib.registry.Create("Move2DynamicPassReceivePosition",
                                            {{"pass", std::string("short")}}));
}

// Adds a net whose places named in @p labels hold one token each (no transitions).
void AddMarkedNet(cortex::InMemoryNetLibrary* nets, const std::string& name,
                  const std::vector<std::string>& labels) {
  cortex::PetriNet net(name);
  int i = 0;
  for (const std::string& label : labels) {
    cortex::Place place;
    place.id = "P" + std::to_string(++i);
    place.name = label;
    place.initial_tokens = 1;
    net.AddPlace(place);
  }
  nets->Add(name, cortex::WritePnml(net, cortex::PnmlDialect::kIso));
}

// Two body actions marked in one behaviour net: the first in place order
// commands the body, both run, and the pair is reported once.
TEST(ActionHostTest, TheFirstMarkedActionCommandsAndAConflictIsReportedOnce) {
  Actions lib;
  cortex::InMemoryNetLibrary nets;
  AddMarkedNet(&nets, "TacticBase", {"action.RoleAttacker"});
  AddMarkedNet(&nets, "RoleAttacker", {"action.BehaviorTwo"});
  AddMarkedNet(&nets, "BehaviorTwo", {"action.Move2Pose(x=3, y=-1, theta=0.5)", "action.Stop"});
  const cortex::PredicateRegistry predicates;
  const cortex::Hierarchy h =
      cortex::HierarchyLoader(nets, &predicates, &lib.registry).Load("TacticBase");
  cortex::HierarchyExecutor engine(h, predicates, lib.registry);
  *lib.host.mutable_context() = Context();
  for (int tick = 1; tick <= 3; ++tick) {
    lib.host.BeginTick();
    engine.Tick(cortex::Duration(tick));
    ASSERT_NE(lib.host.command(), nullptr);
    EXPECT_EQ(lib.host.command()->motion, MotionKind::kNavigate);
    EXPECT_DOUBLE_EQ(lib.host.command()->goal.target.x, 3.0);
    EXPECT_EQ(lib.host.commander(), "TacticBase/RoleAttacker/BehaviorTwo:Move2Pose");
  }
  ASSERT_EQ(lib.host.conflicts().size(), 1u);
  EXPECT_THAT(lib.host.conflicts()[0],
              HasSubstr("TacticBase/RoleAttacker/BehaviorTwo:Stop and "
                        "TacticBase/RoleAttacker/BehaviorTwo:Move2Pose wanted the body"));
  EXPECT_EQ(engine.RunningActions().size(), 2u);  // both run
  // A tick in which no body action steps leaves no command.
  lib.host.BeginTick();
  EXPECT_EQ(lib.host.command(), nullptr);
}

TEST(ActionHostTest, AFailingActionIsReportedOncePerRun) {
  Actions lib;
  cortex::InMemoryNetLibrary nets;
  AddMarkedNet(&nets, "TacticBase", {"action.RoleAttacker"});
  AddMarkedNet(&nets, "RoleAttacker", {"action.BehaviorDribble"});
  AddMarkedNet(&nets, "BehaviorDribble", {"action.Dribble2Goal"});
  const cortex::PredicateRegistry predicates;
  const cortex::Hierarchy h =
      cortex::HierarchyLoader(nets, &predicates, &lib.registry).Load("TacticBase");
  cortex::HierarchyExecutor engine(h, predicates, lib.registry);
  *lib.host.mutable_context() = Context();  // no ball in the drum: Dribble2Goal fails
  for (int tick = 1; tick <= 5; ++tick) {
    lib.host.BeginTick();
    engine.Tick(cortex::Duration(tick));
  }
  ASSERT_EQ(lib.host.failures().size(), 1u);
  EXPECT_THAT(lib.host.failures()[0],
              HasSubstr("TacticBase/RoleAttacker/BehaviorDribble:Dribble2Goal: "));
}

TEST(KickActionTest, KicksOnlyWithTheBallInFront) {
  Actions lib;
  ActionContext c = Context();
  auto dut = lib.Make("Kick", {{"strength", 0.6}});
  dut->OnStart(c);
  ActionOutput out;
  EXPECT_EQ(dut->Act(c, &out), ActionStatus::kRunning);  // ball 2.2 m away
  EXPECT_FALSE(out.kick.has_value());
  c.has_ball = true;
  ActionOutput out2;
  EXPECT_EQ(dut->Act(c, &out2), ActionStatus::kSucceeded);
  ASSERT_TRUE(out2.kick.has_value());
  EXPECT_DOUBLE_EQ(out2.kick->strength, 0.6);
  ASSERT_TRUE(out2.handler.has_value());
  EXPECT_FALSE(out2.handler->engaged);
  ActionOutput out3;
  EXPECT_EQ(dut->Act(c, &out3), ActionStatus::kSucceeded);
  EXPECT_FALSE(out3.kick.has_value());  // once
  // No kicker: a push through the ball instead.
  c.kicker_operational = false;
  auto push = lib.Make("Kick");
  push->OnStart(c);
  ActionOutput p;
  push->Act(c, &p);
  EXPECT_EQ(p.motion, MotionKind::kTwist);
  EXPECT_GT(p.twist.vx, 1.0);
  EXPECT_FALSE(p.kick.has_value());
}

// A long pass (BehaviorDynamicPassTaker's Kick) is kicked so that the ball
// reaches the partner slowly enough to be caught, not at full strength.
TEST(KickActionTest, InALongPassKicksWithThePassStrengthToThePartner) {
  Actions lib;
  ActionContext c = Context();
  c.has_ball = true;
  c.pose = {0.0, 0.0, 0.0};
  c.team.partner = 3;
  const wisdom::WorldInfo t = Mate(3, {5.0, 0.0, 3.14});
  c.team.teammates = {t};
  c.team.pass = wisdom::RelationalBehavior::kLongPass;
  auto dut = lib.Make("Kick");
  dut->OnStart(c);
  ActionOutput out;
  ASSERT_EQ(dut->Act(c, &out), ActionStatus::kSucceeded);
  ASSERT_TRUE(out.kick);
  const double d = t.pose.x - c.hold_distance - 0.3;
  EXPECT_NEAR(out.kick->strength * c.kick_max_speed, std::sqrt(0.64 + 2 * c.ball_deceleration * d),
              1e-9);
  EXPECT_LT(out.kick->strength, 0.5);
  // Outside a long pass (a shot; a short pass never kicks) the strength stands.
  for (const std::optional<wisdom::RelationalBehavior> pass :
       {std::optional<wisdom::RelationalBehavior>(),
        std::optional<wisdom::RelationalBehavior>(wisdom::RelationalBehavior::kShortPass)}) {
    c.team.pass = pass;
    auto shot = lib.Make("Kick");
    shot->OnStart(c);
    ActionOutput o;
    ASSERT_EQ(shot->Act(c, &o), ActionStatus::kSucceeded);
    ASSERT_TRUE(o.kick);
    EXPECT_DOUBLE_EQ(o.kick->strength, 1.0);
  }
}

TEST(Kick2FoulTest, PassStrengthGrowsWithDistance) {
  Actions lib;
  double strengths[2];
  for (int k = 0; k < 2; ++k) {
    ActionContext c = Context();
    c.has_ball = true;
    c.pose = {0.0, 0.0, 0.0};
    c.team.partner = 3;
    const wisdom::WorldInfo t = Mate(3, {k == 0 ? 3.0 : 6.0, 0.0, 0.0});
    c.team.teammates = {t};
    auto dut = lib.Make("Kick2Foul");
    ActionOutput out;
    ASSERT_EQ(dut->Act(c, &out), ActionStatus::kSucceeded);
    ASSERT_TRUE(out.kick);
    strengths[k] = out.kick->strength;
    // v0^2 = v_arrive^2 + 2 a d, d = partner distance - mouth - 0.3
    const double d = t.pose.x - c.hold_distance - 0.3;
    EXPECT_NEAR(strengths[k] * c.kick_max_speed, std::sqrt(0.64 + 2 * c.ball_deceleration * d),
                1e-9);
  }
  EXPECT_GT(strengths[1], strengths[0]);
}

// The pass after a dribble: an opponent on the line to the receiver, on its
// left, sends the taker to the right of that line, across it, facing the
// receiver, and no further than `distance`; the receiver (a teammate, also an
// obstacle) does not count as the blocker.
TEST(Dribble2PassLaneTest, CarriesTheBallAcrossTheLaneAwayFromTheBlockerFacingThePartner) {
  Actions lib;
  for (const double blocker_y : {0.3, -0.3}) {
    ActionContext c = Context();
    c.has_ball = true;
    c.pose = {0.0, 0.0, 0.0};
    c.ball.position = {c.hold_distance, 0.0};
    c.team.partner = 3;
    c.team.teammates = {Mate(3, {4.0, 0.0, 3.14})};
    c.obstacles = {{{4.0, 0.0}, {}, 0.25}, {{2.0, blocker_y}, {}, 0.25}};
    auto dut = lib.Make("Dribble2PassLane", {{"distance", 1.0}});
    dut->OnStart(c);
    ActionOutput out;
    ASSERT_EQ(dut->Act(c, &out), ActionStatus::kRunning);
    ASSERT_EQ(out.motion, MotionKind::kNavigate);
    ASSERT_TRUE(out.handler);
    EXPECT_TRUE(out.handler->engaged);
    EXPECT_NEAR(out.goal.target.x, 0.0, 1e-9);
    EXPECT_NEAR(out.goal.target.y, blocker_y > 0 ? -1.0 : 1.0, 1e-9) << blocker_y;
    EXPECT_NEAR(out.goal.target.theta, 0.0, 1e-9);  // facing the partner
    // Once `distance` away from where it started it succeeds and keeps the ball.
    c.pose = {0.0, blocker_y > 0 ? -1.0 : 1.0, 0.0};
    ActionOutput there;
    EXPECT_EQ(dut->Act(c, &there), ActionStatus::kSucceeded);
    ASSERT_TRUE(there.handler);
    EXPECT_TRUE(there.handler->engaged);
    // Without the ball it fails.
    c.has_ball = false;
    ActionOutput lost;
    EXPECT_EQ(dut->Act(c, &lost), ActionStatus::kFailed);
  }
}

}  // namespace
}  // namespace petrel::atlas
