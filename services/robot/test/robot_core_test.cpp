// Tests for services/robot/src/robot_core.cpp: one robot's nets on its world model.
#include "petrel/robot/robot_core.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "petrel/robot/team_actions.h"
#include "petrel/wisdom/clock.h"

namespace petrel::robot {
namespace {

using wisdom::CommitmentKind;
using wisdom::RefereeCommand;
using wisdom::RefereeCommandKind;

const std::string kRobot = std::string(PETREL_SOURCE_DIR) + "/cortex/nets/team/robot.yaml";
const std::string kKeeper = std::string(PETREL_SOURCE_DIR) + "/cortex/nets/team/keeper.yaml";

RobotCoreConfig Config(int robot, const std::string& manifest) {
  RobotCoreConfig c;
  c.world.team = "cyan";
  c.world.robot = robot;
  c.world.goalkeeper = 1;
  c.manifest = manifest;
  c.external_actions = RobotCore::ExternalActionsOf(manifest);
  return c;
}

RefereeCommand Referee(RefereeCommandKind kind, const std::string& team, std::uint64_t seq) {
  RefereeCommand c;
  c.command = kind;
  c.target_team = team;
  c.sequence = seq;
  return c;
}

bool Has(const std::vector<std::string>& v, const std::string& s) {
  return std::find(v.begin(), v.end(), s) != v.end();
}

class RobotCoreTest : public ::testing::Test {
 protected:
  RobotCoreTest() : dut_(Config(2, kRobot), &clock_) {}
  RobotTick Step() {
    clock_.Advance(wisdom::Seconds(0.05));
    return dut_.Tick();
  }
  void Play() {
    dut_.mutable_own()->motors_on = true;
    dut_.mutable_own()->running = true;
  }
  void SeeBallAt(double x, double y) {
    dut_.mutable_own()->ball.visible = true;
    dut_.mutable_own()->ball.confidence = 1.0;
    dut_.mutable_own()->ball.position = {x, y};
  }
  wisdom::ManualClock clock_;
  RobotCore dut_;
};

TEST_F(RobotCoreTest, ExternalActionsAreTheNetsActionsButTheTeams) {
  const std::vector<std::string> external = RobotCore::ExternalActionsOf(kRobot);
  EXPECT_TRUE(Has(external, "Move2DribblePosition"));
  EXPECT_TRUE(Has(external, "Kick2Foul"));
  for (const std::string& team : TeamActionNames()) EXPECT_FALSE(Has(external, team)) << team;
}

TEST_F(RobotCoreTest, StopsUntilRunningThenDefendsAndPublishesItsRole) {
  RobotTick t = Step();
  EXPECT_EQ(t.role, "RoleStop");
  EXPECT_EQ(t.world_info.role, "RoleStop");
  Play();
  Step();  // RoleStop's STOPPED (no attempt: nothing sent) ...
  t = Step();
  EXPECT_EQ(t.role, "RoleDefender");
  EXPECT_EQ(t.behavior, "BehaviorStop");
  EXPECT_EQ(t.external, std::vector<std::string>{"Stop"});
  EXPECT_EQ(t.world_info.robot, 2);
  EXPECT_TRUE(t.messages.empty());
  EXPECT_TRUE(dut_.action_failures().empty());
}

TEST_F(RobotCoreTest, AloneAtOurFreeKickRequestsGivesUpAndTakesItAlone) {
  Play();
  SeeBallAt(1.0, 0.0);
  dut_.mutable_own()->pose = {0.0, 0.0, 0.0};
  dut_.OnRefereeCommand(Referee(RefereeCommandKind::kStop, "", 1));
  for (int i = 0; i < 3; ++i) Step();
  dut_.OnRefereeCommand(Referee(RefereeCommandKind::kFreeKick, "cyan", 2));
  std::vector<CommitmentKind> sent;
  std::vector<std::string> behaviours;
  for (int i = 0; i < 10; ++i) {
    const RobotTick t = Step();
    for (const auto& m : t.messages) sent.push_back(m.kind);
    if (!Has(behaviours, t.behavior)) behaviours.push_back(t.behavior);
  }
  // The only robot running: the request timer ends at once, the request is
  // withdrawn (STOPPED), and BehaviorFoulTakerAlone goes to the ball.
  EXPECT_EQ(sent,
            (std::vector<CommitmentKind>{CommitmentKind::kRequest, CommitmentKind::kStopped}));
  EXPECT_TRUE(Has(behaviours, "BehaviorFoulTakerAlone"));
  const RobotTick t = Step();
  EXPECT_EQ(t.role, "RoleAttacker");
  EXPECT_EQ(t.external, std::vector<std::string>{"Move2Ball"});
  EXPECT_FALSE(dut_.world().commitment().active());
  EXPECT_TRUE(dut_.action_failures().empty());
}

TEST(RobotCoreKeeperTest, TheKeeperCoversTheGoalWhenTheGameRuns) {
  wisdom::ManualClock clock;
  RobotCore keeper(Config(1, kKeeper), &clock);
  keeper.mutable_own()->motors_on = true;
  keeper.mutable_own()->running = true;
  keeper.mutable_own()->ball.confidence = 1.0;
  keeper.mutable_own()->ball.position = {-3.0, 1.0};
  keeper.OnRefereeCommand(Referee(RefereeCommandKind::kKickoff, "magenta", 1));
  clock.Advance(wisdom::Seconds(0.05));
  RobotTick t = keeper.Tick();
  EXPECT_EQ(t.role, "RoleKeeper");
  EXPECT_EQ(t.external, std::vector<std::string>{"Move2StartPosition"});
  EXPECT_TRUE(t.world_info.is_goalkeeper);
  keeper.OnRefereeCommand(Referee(RefereeCommandKind::kStart, "", 2));
  clock.Advance(wisdom::Seconds(0.05));
  t = keeper.Tick();
  EXPECT_EQ(t.behavior, "BehaviorKeepGoal");
  EXPECT_EQ(t.external, std::vector<std::string>{"CoverGoal"});
}

TEST(RobotCoreLoadTest, AnActionTheBodyDoesNotProvideFailsTheLoad) {
  wisdom::ManualClock clock;
  RobotCoreConfig c = Config(2, kRobot);
  c.external_actions.erase(
      std::find(c.external_actions.begin(), c.external_actions.end(), "Kick2Foul"));
  try {
    RobotCore dut(c, &clock);
    FAIL() << "loaded without Kick2Foul";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("Kick2Foul"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace petrel::robot
