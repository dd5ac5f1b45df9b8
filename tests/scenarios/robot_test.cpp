// Tests for services/robot/src/robot.cpp: one whole robot (its nets, its
// world model, atlas's body) on a kinematic body of the scenario world, with
// the in-memory team network and a manual clock.
#include "petrel/robot/robot.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>
#include <vector>

#include "petrel/cortex/diagnostic.h"
#include "petrel/robot/local_team_network.h"
#include "petrel/wisdom/clock.h"
#include "scenario_match.h"
#include "scenario_world.h"

namespace petrel::robot {
namespace {

using ::testing::HasSubstr;
using wisdom::CommitmentKind;
using wisdom::RefereeCommand;
using wisdom::RefereeCommandKind;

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

std::string Name(const std::string& commander) {
  return commander.substr(commander.rfind(':') + 1);
}

// One robot of team cyan (keeper 1) standing at @p pose, the ball at @p ball.
class OneRobot {
 public:
  // @p tune changes the setup last. These robots decide from their first
  // tick (join_wait 0) unless @p tune says otherwise.
  OneRobot(int number, const std::string& manifest, const wisdom::Pose2D& pose,
           const wisdom::Vec2& ball, const std::function<void(RobotSetup*)>& tune = nullptr)
      : world_(scenarios::WorldParams{}, &clock_), network_(LocalNetworkParams{}, &clock_) {
    scenarios::Body& body = world_.AddRobot(number, pose, pose);
    world_.PlaceBall(ball);
    RobotSetup setup;
    setup.world.team = "cyan";
    setup.world.robot = number;
    setup.world.goalkeeper = 1;
    setup.world.start_positions[number] = pose;
    setup.manifest = manifest;
    setup.join_wait = wisdom::Duration{0};
    if (tune) tune(&setup);
    dut_ = std::make_unique<Robot>(setup, body.devices, network_.Endpoint(number), &clock_);
  }
  const TickReport& Step() {
    clock_.Advance(wisdom::Seconds(0.02));
    const TickReport& t = dut_->Tick(clock_.Now());
    world_.Integrate(0.02);
    return t;
  }
  Robot& dut() { return *dut_; }
  LocalTeamNetwork& network() { return network_; }
  scenarios::ScenarioWorld& world() { return world_; }

 private:
  wisdom::ManualClock clock_;
  scenarios::ScenarioWorld world_;
  LocalTeamNetwork network_;
  std::unique_ptr<Robot> dut_;
};

// A lone field robot supports (it looks for the ball; wisdom roles.h).
TEST(RobotTest, StopsUntilRunningThenSupportsAndPublishesItsRole) {
  OneRobot r(2, scenarios::FieldPlayerManifest(), {-8.0, 1.0, 0.0}, {8.5, 0.0});  // unseen
  r.dut().mutable_body()->set_running(false);                                     // switched off
  const TickReport& t = r.Step();
  EXPECT_EQ(t.role, "");  // the tactic runs its stop actions, no role
  EXPECT_EQ(r.dut().last_published().role, "");
  EXPECT_FALSE(r.dut().last_published().running);
  EXPECT_EQ(Name(t.commander), "Stop");  // the tactic's action.Stop(halt=true)
  EXPECT_EQ(r.dut().body().last_wheels(), (std::array<double, 3>{0.0, 0.0, 0.0}));
  r.dut().mutable_body()->set_running(true);
  for (int i = 0; i < 3; ++i) r.Step();
  EXPECT_EQ(r.dut().last_tick().role, "RoleSupporter");
  EXPECT_EQ(r.dut().last_published().robot, 2);
  EXPECT_EQ(r.dut().last_published().team, "cyan");
  EXPECT_TRUE(r.dut().last_messages().empty());
  EXPECT_TRUE(r.dut().action_failures().empty());
  EXPECT_TRUE(r.dut().conflicts().empty());
  EXPECT_EQ(r.dut().record().ticks, 4u);
}

// The nets' state goes out on change, at most every net_state_period: the
// running nets outermost first, their marked places by name, the firings since
// the previous message.
TEST(RobotTest, PublishesItsRunningNetsMarkingsAndFiringsAtMostEveryPeriod) {
  OneRobot r(2, scenarios::FieldPlayerManifest(), {-8.0, 1.0, 0.0}, {8.5, 0.0});
  r.dut().mutable_body()->set_running(false);
  r.Step();                                      // TacticBase stops the robot
  ASSERT_EQ(r.network().net_state_count(), 1u);  // the first change goes out at once
  const wisdom::NetStateMessage first = r.network().net_states().at(2);
  EXPECT_EQ(first.team, "cyan");
  EXPECT_EQ(first.robot, 2);
  EXPECT_EQ(first.sequence_number, 1u);
  EXPECT_EQ(first.tick, 1u);
  ASSERT_EQ(first.nets.size(), 1u);  // no role runs: the tactic's own actions stop it
  EXPECT_EQ(first.nets[0].path, "TacticBase");
  EXPECT_EQ(first.nets[0].net, "TacticBase");
  std::vector<std::string> marked;
  for (const wisdom::MarkedPlace& p : first.nets[0].marked) {
    if (p.place.rfind("predicate.", 0) != 0) marked.push_back(p.place);
  }
  EXPECT_THAT(marked,
              ::testing::UnorderedElementsAre("action.Stop(halt=true)", "action.SendStopped"));
  for (const wisdom::RunningNetState& n : first.nets) {
    EXPECT_FALSE(n.marked.empty()) << n.path;  // a running net holds a token somewhere
    for (const wisdom::MarkedPlace& p : n.marked) EXPECT_GT(p.tokens, 0u);
  }
  r.dut().mutable_body()->set_running(true);
  for (int i = 0; i < 5; ++i) r.Step();  // 0.1 s: within the 0.2 s period
  EXPECT_EQ(r.network().net_state_count(), 1u);
  for (int i = 0; i < 10; ++i) r.Step();  // the role changed: out after the period
  ASSERT_EQ(r.network().net_state_count(), 2u);
  const wisdom::NetStateMessage& second = r.network().net_states().at(2);
  EXPECT_EQ(second.sequence_number, 2u);
  bool supporter = false;
  bool fired = false;
  for (const wisdom::RunningNetState& n : second.nets) {
    supporter = supporter || n.net == "RoleSupporter";
    fired = fired || !n.fired.empty();
  }
  EXPECT_TRUE(supporter);
  EXPECT_TRUE(fired);  // the switch from the stop actions fired transitions
  EXPECT_EQ(r.dut().record().net_states_sent, 2u);
}

TEST(RobotTest, SendsNoNetStateWhenItsPeriodIsZero) {
  OneRobot r(2, scenarios::FieldPlayerManifest(), {-8.0, 1.0, 0.0}, {8.5, 0.0},
             [](RobotSetup* s) { s->net_state_period = wisdom::Duration{0}; });
  for (int i = 0; i < 5; ++i) r.Step();
  EXPECT_EQ(r.network().net_state_count(), 0u);
}

TEST(RobotTest, AloneAtOurFreeKickRequestsGivesUpAndTakesItAlone) {
  OneRobot r(2, scenarios::FieldPlayerManifest(), {0.0, 0.0, 0.0}, {1.0, 0.0});
  r.network().Referee(Referee(RefereeCommandKind::kStop, "", 1));
  for (int i = 0; i < 5; ++i) r.Step();
  r.network().Referee(Referee(RefereeCommandKind::kFreeKick, "cyan", 2));
  std::vector<CommitmentKind> sent;
  std::vector<std::string> behaviours;
  for (int i = 0; i < 25; ++i) {
    const TickReport& t = r.Step();
    for (const auto& m : r.dut().last_messages()) sent.push_back(m.kind);
    if (!Has(behaviours, t.behavior)) behaviours.push_back(t.behavior);
  }
  // The only robot running: the request timer ends at once, the request is
  // withdrawn (STOPPED), and BehaviorFoulTakerAlone goes to the ball.
  EXPECT_EQ(sent,
            (std::vector<CommitmentKind>{CommitmentKind::kRequest, CommitmentKind::kStopped}));
  EXPECT_TRUE(Has(behaviours, "BehaviorFoulTakerAlone"));
  EXPECT_EQ(r.dut().last_tick().role, "RoleAttacker");
  EXPECT_FALSE(r.dut().world().commitment().active());
  EXPECT_TRUE(r.dut().action_failures().empty());
}

// A robot that starts mid-game (a restart during our free kick) listens for
// its team before its nets decide: a role taken in ignorance of the teammate
// already taking the kick, and fixed for the set piece, made two takers
// (found by commitment_bench --crash). It waits the teammate timeout...
TEST(RobotTest, ARobotThatStartsListensForItsTeamBeforeItDecides) {
  OneRobot r(2, scenarios::FieldPlayerManifest(), {0.0, 0.0, 0.0}, {1.0, 0.0},
             [](RobotSetup* s) { s->join_wait.reset(); });  // the default: teammate_timeout
  r.network().Referee(Referee(RefereeCommandKind::kFreeKick, "cyan", 1));
  int joining = 0;
  for (int i = 0; i < 60; ++i) {
    const TickReport& t = r.Step();
    if (!t.joining) break;
    ++joining;
    EXPECT_EQ(t.role, "");
    EXPECT_TRUE(r.dut().last_messages().empty());
    EXPECT_EQ(r.dut().body().last_wheels(), (std::array<double, 3>{0.0, 0.0, 0.0}));
    EXPECT_EQ(r.dut().last_published().role, "");  // the team hears it meanwhile
  }
  EXPECT_EQ(joining, 50);  // 1 s of 20 ms ticks
  for (int i = 0; i < 3; ++i) r.Step();
  EXPECT_FALSE(r.dut().last_tick().joining);
  EXPECT_EQ(r.dut().last_tick().role, "RoleAttacker");  // nobody else: it takes the kick
}

// ... or less, once every teammate of its team has been heard.
TEST(RobotTest, ARobotThatHearsEveryTeammateDecidesAtOnce) {
  OneRobot r(2, scenarios::FieldPlayerManifest(), {0.0, 0.0, 0.0}, {1.0, 0.0}, [](RobotSetup* s) {
    s->join_wait.reset();
    s->world.team_size = 2;
    s->world.goalkeeper = -1;
  });
  wisdom::WorldInfo mate;
  mate.team = "cyan";
  mate.robot = 3;
  mate.running = true;
  mate.pose = {-3.0, 2.0, 0.0};
  int joining = 0;
  for (int i = 0; i < 20 && (i == 0 || r.dut().last_tick().joining); ++i) {
    ++mate.sequence;
    r.network().Endpoint(3)->Publish(mate);
    joining += r.Step().joining ? 1 : 0;
  }
  EXPECT_FALSE(r.dut().last_tick().joining);
  EXPECT_LE(joining, 2);  // the network's 10 ms latency
  EXPECT_FALSE(r.dut().last_tick().role.empty());
}

// The referee's STOP is obeyed in the tick it is taken: zero wheel speed.
TEST(RobotTest, StopHaltsTheWheelsInTheTickItArrives) {
  OneRobot r(2, scenarios::FieldPlayerManifest(), {-4.0, 0.0, 0.0}, {3.0, 1.0});
  r.network().Referee(Referee(RefereeCommandKind::kStart, "", 1));
  double fastest = 0.0;
  for (int i = 0; i < 100; ++i) {
    r.Step();
    for (double w : r.dut().body().last_wheels()) fastest = std::max(fastest, std::abs(w));
  }
  ASSERT_EQ(r.dut().last_tick().role, "RoleAttacker");
  ASSERT_GT(fastest, 5.0) << "it should be driving to the ball";
  r.network().Referee(Referee(RefereeCommandKind::kStop, "", 2));
  const TickReport& t = r.Step();
  EXPECT_EQ(t.referee_commands, 1);
  EXPECT_EQ(t.role, "RoleAttacker");  // the role stays; it rests in BehaviorHalt
  EXPECT_EQ(t.behavior, "BehaviorHalt");
  EXPECT_EQ(r.dut().body().last_wheels(), (std::array<double, 3>{0.0, 0.0, 0.0}));
  EXPECT_EQ(r.dut().body().last_command().motion, atlas::MotionKind::kHalt);
}

TEST(RobotTest, TheKeeperCoversTheGoalWhenTheGameRuns) {
  OneRobot r(1, scenarios::KeeperManifest(), {-8.6, 0.0, 0.0}, {-3.0, 1.0});
  r.network().Referee(Referee(RefereeCommandKind::kKickoff, "magenta", 1));
  r.Step();
  const TickReport& t = r.Step();
  EXPECT_EQ(t.role, "RoleKeeper");
  EXPECT_TRUE(r.dut().last_published().is_goalkeeper);
  r.network().Referee(Referee(RefereeCommandKind::kStart, "", 2));
  r.Step();
  EXPECT_EQ(r.dut().last_tick().behavior, "BehaviorKeepGoal");
  EXPECT_EQ(Name(r.dut().last_tick().commander), "CoverGoal");
}

// A net is checked against the whole vocabulary when the robot is built.
TEST(RobotTest, NetsWithAnUnknownActionOrABadArgumentAreRefused) {
  const std::filesystem::path dir = std::filesystem::path(::testing::TempDir()) /
                                    ("petrel_robot_nets_" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  auto write = [&](const std::string& name, const std::string& text) {
    std::ofstream(dir / name) << text;
  };
  auto net = [](const std::string& name, const std::string& label) {
    return "<?xml version=\"1.0\"?><pnml><net id=\"" + name +
           "\" type=\"P/T net\"><place id=\"P1\"><name><value>" + label +
           "</value></name><initialMarking><value>Default,1</value></initialMarking></place>"
           "</net></pnml>\n";
  };
  write("robot.yaml", "root: TacticTest\nnets: .\n");
  write("TacticTest.pnml", net("TacticTest", "action.RoleTest"));
  write("RoleTest.pnml", net("RoleTest", "action.BehaviorTest"));
  write("BehaviorTest.pnml", net("BehaviorTest", "action.Kick3Foul"));
  EXPECT_THAT([&] { OneRobot r(2, (dir / "robot.yaml").string(), {}, {}); },
              ::testing::ThrowsMessage<cortex::LoadError>(
                  HasSubstr("BehaviorTest.pnml:1: error: action [Kick3Foul] not found")));
  write("BehaviorTest.pnml", net("BehaviorTest", "action.Kick(power=2)"));
  EXPECT_THAT([&] { OneRobot r(2, (dir / "robot.yaml").string(), {}, {}); },
              ::testing::ThrowsMessage<cortex::LoadError>(
                  HasSubstr("place P1 'action.Kick(power=2)': action [Kick]: no argument "
                            "[power] (it takes strength (number, default 1)")));
  std::filesystem::remove_all(dir);
}

// Without nets the body runs the action it is commanded, in the situation a
// test poses; with nets that is refused.
TEST(RobotTest, ACommandedRobotRunsItsActionInAPosedSituation) {
  OneRobot r(2, "", {-2.0, 0.0, 0.0}, {2.0, 0.0});
  r.dut().PinTeamSituation([](atlas::TeamSituation* s) {
    s->set_piece = wisdom::SetPieceType::kFreeKick;
    s->set_piece_side = wisdom::Side::kTheirs;
  });
  r.dut().Command("Move2Pose", {{"x", -1.0}, {"y", 1.0}, {"theta", 0.0}});
  EXPECT_EQ(r.dut().last_tick().commander_status, atlas::ActionStatus::kRunning);
  for (int i = 0;
       i < 250 && r.dut().last_tick().commander_status != atlas::ActionStatus::kSucceeded; ++i) {
    r.Step();
  }
  EXPECT_EQ(r.dut().last_tick().commander_status, atlas::ActionStatus::kSucceeded);
  EXPECT_EQ(r.dut().last_tick().commander, "command:Move2Pose");
  EXPECT_EQ(r.dut().body().context().team.set_piece, wisdom::SetPieceType::kFreeKick);
  EXPECT_LT(wisdom::Distance(r.world().body(2).pose.position(), {-1.0, 1.0}), 0.1);
  EXPECT_THAT(
      [&] {
        r.dut().Command("Kick", {{"force", 1.0}});
      },
      ::testing::ThrowsMessage<std::invalid_argument>(HasSubstr("no argument [force]")));

  OneRobot nets(3, scenarios::FieldPlayerManifest(), {}, {});
  EXPECT_THROW(nets.dut().Command("Stop"), std::logic_error);
  EXPECT_THROW(nets.dut().PinTeamSituation(nullptr), std::logic_error);
}

}  // namespace
}  // namespace petrel::robot
