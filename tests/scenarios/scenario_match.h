#pragma once
/// @file
/// ScenarioMatch: whole robots in one process, deterministically. Each robot is
/// a robot::Robot (the same composition petrel-robot runs) on a ScenarioWorld
/// body's devices; the robots talk through a robot::LocalTeamNetwork; a
/// referee sends commands. One Step() is one control tick of every robot at
/// the same instant of a ManualClock, in robot-number order (Robot::Tick:
/// inputs, sensing, the nets, actuation, output), then the world moves by dt.
/// Every tick of every robot is recorded (role, behaviour, actions,
/// commitment) for the tests to query.

#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "petrel/robot/local_team_network.h"
#include "petrel/robot/robot.h"
#include "petrel/wisdom/clock.h"
#include "petrel/wisdom/commitment.h"
#include "petrel/wisdom/referee_command.h"
#include "scenario_world.h"

namespace petrel::scenarios {

/// The field player's and the keeper's manifests in the source tree.
std::string FieldPlayerManifest();
std::string KeeperManifest();
/// The baseline opponent's (cortex/nets/baseline, docs/baseline.md).
std::string BaselineFieldPlayerManifest();
std::string BaselineKeeperManifest();

struct RobotSpec {
  int robot = 0;
  wisdom::Pose2D pose;   ///< where it stands at the start
  wisdom::Pose2D start;  ///< its start position (the WorldInfo configuration)
  bool keeper = false;   ///< runs keeper.yaml and is the team's goalkeeper
};

struct MatchConfig {
  std::string team = "cyan";
  std::vector<RobotSpec> robots;
  robot::LocalNetworkParams channel;
  WorldParams world;
  wisdom::CommitmentTimers timers;
  /// The team strategy switch WeWantLongPass (thesis 3.3), in every robot's
  /// configuration (WorldModelConfig::we_want_long_pass).
  bool we_want_long_pass = false;
  /// How an Attacker chooses its dynamic pass (WorldModelConfig::pass_choice;
  /// no table: kModel is the short pass).
  wisdom::PassChoicePolicy pass_choice = wisdom::PassChoicePolicy::kModel;
  /// Receivers of our static pass (WorldModelConfig::static_pass_receivers).
  int static_pass_receivers = 1;
  /// The nets every field player and the keeper run (default: the team's).
  std::string field_manifest = FieldPlayerManifest();
  std::string keeper_manifest = KeeperManifest();
  double dt = 0.025;  ///< [s] control tick (40 Hz)
  /// Each robot's WorldInfo at least this often (RobotSetup::world_info_period).
  wisdom::Duration world_info_period = robot::RobotSetup{}.world_info_period;
};

/// One robot's tick, as recorded.
struct Sample {
  wisdom::Time t{0};
  std::string role;
  std::string behavior;
  std::vector<std::string> actions;  ///< every running primitive action
  std::string body_action;           ///< the action that commanded the body
  wisdom::CommitmentRole commitment_role = wisdom::CommitmentRole::kNone;
  wisdom::CommitmentPhase phase = wisdom::CommitmentPhase::kIdle;
  int partner = -1;
  std::vector<int> partners;  ///< Commitment::partners(): R1 of a pass of three robots has two
  int requester = 0;
  std::uint32_t attempt = 0;
  bool has_ball = false;
};

/// A commitment message as it was published.
struct SentMessage {
  wisdom::Time t{0};
  wisdom::CommitmentMessage message;
};

class ScenarioMatch {
 public:
  explicit ScenarioMatch(MatchConfig config);
  ~ScenarioMatch();

  ScenarioWorld& world() { return world_; }
  robot::LocalTeamNetwork& channel() { return network_; }
  robot::Robot& robot(int number);
  wisdom::Time now() const { return clock_.Now(); }
  double seconds() const { return wisdom::ToSeconds(clock_.Now()); }

  /// The referee box: @p kind for our team (ours = true), theirs, or both
  /// (target ""), delivered reliably to every robot now.
  enum class For { kUs, kThem, kBoth };
  void Referee(wisdom::RefereeCommandKind kind, For target = For::kBoth);

  /// One tick of every robot, then the world.
  void Step();
  /// Steps for @p seconds, or until @p done returns true (checked after each
  /// tick). Returns whether @p done became true.
  bool RunFor(double seconds, const std::function<bool()>& done = {});

  //---- the record ------------------------------------------------------------------------
  const std::vector<Sample>& samples(int robot) const { return samples_.at(robot); }
  const std::vector<SentMessage>& sent() const { return sent_; }
  /// Where the ball was after each Step.
  const std::vector<std::pair<wisdom::Time, wisdom::Vec2>>& ball_track() const { return ball_; }
  /// The closest the ball came to robot @p robot's body centre in [from, to].
  double ClosestBallApproach(int robot, wisdom::Time from, wisdom::Time to) const;
  /// The robot ran primitive action @p action (in any net) at some tick.
  bool Ran(int robot, const std::string& action) const;
  /// The behaviour @p behavior was the robot's main behaviour at some tick.
  bool RanBehavior(int robot, const std::string& behavior) const;
  /// The first tick at which @p pred held for the robot's sample; -1 if none.
  double FirstTime(int robot, const std::function<bool(const Sample&)>& pred) const;
  /// How many commitment messages of @p kind @p sender published.
  int CountSent(int sender, wisdom::CommitmentKind kind) const;
  /// The longest stretch during which one robot was committed while its
  /// partner was not committed with it in the same attempt.
  wisdom::Duration LongestOneSidedCommitment() const;
  /// The failures of the actions (Robot::action_failures) of every robot.
  std::vector<std::string> ActionFailures() const;
  /// Pairs of body actions marked in one tick (Robot::conflicts), of every
  /// robot; should stay empty: behaviours mark one body action.
  std::vector<std::string> conflicts() const;
  /// A readable trace of the robot's role, behaviour and actions as they changed.
  std::string Trace(int robot) const;

 private:
  struct Robot;
  void TickRobot(Robot* r);

  MatchConfig config_;
  wisdom::ManualClock clock_;
  ScenarioWorld world_;
  robot::LocalTeamNetwork network_;
  std::vector<std::unique_ptr<Robot>> robots_;
  std::map<int, std::vector<Sample>> samples_;
  std::vector<SentMessage> sent_;
  std::vector<std::pair<wisdom::Time, wisdom::Vec2>> ball_;
  std::map<int, std::vector<wisdom::Vec2>> positions_;  // per robot, per Step
  std::uint64_t referee_sequence_ = 0;
};

}  // namespace petrel::scenarios
