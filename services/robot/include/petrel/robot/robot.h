#pragma once
/// @file
/// Robot: one robot, composed once. It owns the world model (wisdom), the
/// robot's nets and their executor (cortex), the team's actions of the
/// commitment protocol, the body (atlas on a device set), its endpoint of the
/// team's network and its clock. Every way of running a robot builds this
/// class and differs only in what it is handed:
///
/// | mode | devices | team channel | clock |
/// |---|---|---|---|
/// | a real robot (`petrel-robot --config`) | serial boards, V4L2 camera | comms::TeamBus | steady
/// | | a simulated robot (`petrel-robot --sim`) | simworld's device topics | comms::TeamBus | sim |
/// | a scenario test | kinematic bodies | LocalTeamNetwork | manual |
/// | a lockstep run | simworld in process | LocalTeamNetwork | manual |
///
/// One control tick, Tick(now), in this order (docs/architecture.md):
///  1. inputs: the teammates' WorldInfo, the referee's commands and the
///     commitment messages that arrived go into the world model;
///  2. sensing: the body reads its sensors and fuses them; that is the world
///     model's own state;
///  3. the team's situation (role, set piece, partner, postures) goes from the
///     world model into the actions' context, in one hop;
///  4. decisions: the nets tick (predicates on the world model); every marked
///     primitive action steps: atlas's make their request of the body, the
///     team's act on the commitment state and the synchronism flags;
///  5. actuation: the body carries out the tick's command (action_host.h);
///  6. output: the robot's WorldInfo and commitment messages go to the team.

#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "petrel/atlas/body.h"
#include "petrel/cortex/action_args.h"
#include "petrel/cortex/hierarchy_executor.h"
#include "petrel/cortex/net_executor.h"
#include "petrel/wisdom/clock.h"
#include "petrel/wisdom/team_channel.h"
#include "petrel/wisdom/world_model.h"

namespace petrel::robot {

/// How to make one robot.
struct RobotSetup {
  /// Who it is and what it knows: team, number, team size, goalkeeper, field,
  /// rules, start postures, commitment timers, thresholds.
  wisdom::WorldModelConfig world;
  /// The body's constants. Its team, number, field, rules and start pose are
  /// taken from `world` (one source for each).
  atlas::BodyConfig body;
  /// Where the robot stands when it starts, if not at its start position
  /// (world.start_positions): self-localization starts here. The thesis'
  /// tests place robots anywhere; their kick-off posture stays the team's.
  std::optional<wisdom::Pose2D> placed_at;
  /// The robot's hierarchy manifest, e.g. cortex/nets/team/robot.yaml. Empty:
  /// no nets; the body runs the action Command() gives (tests of actions in
  /// the world, teleoperation).
  std::string manifest;
  cortex::ExecutorOptions executor;
  /// The robot's WorldInfo goes out at least this often, and at once when what
  /// teammates decide on changes: its synchronism flags, role, running or ball
  /// possession; and when its behaviour changes (what a recorder or a bench
  /// watches). 0 (the default): every tick. petrel-robot sends 20 Hz (MSL
  /// teams use 10-30 Hz with a 1 s timeout): two fifths of the WorldInfo
  /// traffic of 50 Hz ticks.
  wisdom::Duration world_info_period{0};
  /// A robot that starts (or restarts, mid-game) cannot know its teammates
  /// before their WorldInfo arrives; a role it took meanwhile, and fixed for a
  /// set piece, could double one a teammate holds (two takers of one free
  /// kick). So its nets first decide once it has heard every teammate of the
  /// team, or after this long, whichever comes first; until then it senses,
  /// publishes and halts. Empty (the default): the world model's
  /// teammate_timeout, past which an unheard teammate counts as absent anyway.
  /// Robots without nets, or alone in their team, decide at once.
  std::optional<wisdom::Duration> join_wait;
  /// The robot's NetStateMessage (its running nets' markings and the
  /// transitions fired since the previous one) goes out after a change, at
  /// most this often: for recordings and the live view; nobody on the team
  /// reads it. 0 turns it off. Robots without nets send none.
  wisdom::Duration net_state_period = wisdom::Seconds(0.2);
};

/// One running primitive action.
struct RunningAction {
  std::string net_path;  ///< the behaviour net running it ("command" when commanded)
  std::string name;      ///< e.g. "Move2DribblePosition"
};

/// What one control tick decided and did.
struct TickReport {
  wisdom::Time now{0};
  std::uint64_t tick = 0;              ///< control ticks so far, this one included
  std::string role;                    ///< the role net running, e.g. "RoleAttacker"
  std::string behavior;                ///< the role's main behaviour net
  std::vector<RunningAction> actions;  ///< every running primitive action, in tree order
  /// The body action that commanded the body ("net path:action"; empty: none)
  /// and what its step returned.
  std::string commander;
  atlas::ActionStatus commander_status = atlas::ActionStatus::kSucceeded;
  int referee_commands = 0;     ///< taken this tick
  int commitment_messages = 0;  ///< taken this tick
  int messages_sent = 0;        ///< commitment messages published this tick
  bool joining = false;         ///< listening for its team before deciding (RobotSetup::join_wait)
};

/// How long after its commitment ended a receiver may still get the ball for
/// RobotRecord::passes_received to count the pass (a kicked ball rolls ~2-4 s).
inline constexpr double kPassReceiveGrace = 5.0;

/// What the robot did since it was made, for its summary.
struct RobotRecord {
  std::uint64_t ticks = 0;
  std::map<std::string, double> role_s;      ///< seconds in each role
  std::map<std::string, double> behavior_s;  ///< ... in each main behaviour
  std::set<std::string> actions;             ///< every primitive action that ran
  std::map<std::string, int> body_actions;   ///< times each action took command of the body
  std::set<int> teammates_heard;
  int referee_commands = 0;
  int commitments = 0;  ///< attempts that reached Committed
  /// Commitments in which this robot was the receiver (the accepter, R2:
  /// every pass's receiver) and got the ball while committed or within
  /// kPassReceiveGrace after: passes completed (a static pass's receiver only
  /// goes for the ball once the taker announced the kick and the commitment ends).
  int passes_received = 0;
  double has_ball_s = 0.0;
  /// Every dynamic pass this robot asked for after choosing it
  /// (ShortPassMoreLikely in the tick of the request), in order.
  std::vector<wisdom::PassOutlook> pass_choices;
  std::uint64_t world_infos_sent = 0;
  std::uint64_t net_states_sent = 0;
};

class Robot {
 public:
  /// Builds the robot and loads its nets with the whole vocabulary
  /// (vocabulary.h), so that a net naming an unknown predicate or action, or
  /// an action place with arguments that do not fit, fails here.
  /// @param devices the body's devices; @param channel the team's network;
  /// @param clock the time the robot runs on. All must outlive the robot.
  /// @throws cortex::LoadError listing every problem of the nets;
  /// std::invalid_argument if a device, the channel or the clock is missing.
  Robot(RobotSetup setup, const atlas::RobotDevices& devices, wisdom::TeamChannel* channel,
        const wisdom::Clock* clock);
  ~Robot();
  Robot(const Robot&) = delete;
  Robot& operator=(const Robot&) = delete;

  /// The one control tick (see the file comment), at @p now: the robot's clock
  /// now, read once so that every part of the tick sees the same instant.
  /// @pre @p now is not before the previous tick's.
  /// @throws what a device throws (std::runtime_error) or an action throws.
  const TickReport& Tick(wisdom::Time now);

  //---- commanded mode (no nets) ----------------------------------------------------
  /// Runs primitive action @p name (atlas's or the team's) from the next tick
  /// on, stopping the one before; last_tick().commander_status is kRunning
  /// until it has stepped. @throws std::logic_error if the robot runs
  /// nets; std::out_of_range or std::invalid_argument as
  /// cortex::ActionRegistry::Create for a bad name or arguments.
  void Command(const std::string& name,
               const std::vector<std::pair<std::string, cortex::ArgValue>>& args = {});
  /// Stops the commanded action; the robot stands still.
  void ClearCommand();
  /// In commanded mode, @p pin adjusts what the world model says of the team
  /// (role, set piece, partner, ...) after it is filled in every tick, for
  /// tests that pose a situation. Nullable: nullptr removes it.
  /// @throws std::logic_error if the robot runs nets.
  void PinTeamSituation(std::function<void(atlas::TeamSituation*)> pin);

  //---- what it is, knows and did ------------------------------------------------------
  const wisdom::Clock& clock() const;
  const wisdom::WorldModel& world() const;
  /// For tests and tools that act on the world model directly (e.g. the
  /// WeWantLongPass switch).
  wisdom::WorldModel* mutable_world();
  const atlas::Body& body() const;
  /// For resetting the pose when a test places the robot.
  atlas::Body* mutable_body();
  /// The nets' executor; nullptr in commanded mode.
  const cortex::HierarchyExecutor* executor() const;
  /// Observes every net of the robot. @pre @p observer outlives the handle.
  /// @throws std::logic_error in commanded mode.
  [[nodiscard]] cortex::Subscription Subscribe(cortex::NetObserver& observer);
  const TickReport& last_tick() const;
  /// The WorldInfo the last tick published.
  const wisdom::WorldInfo& last_published() const;
  /// The commitment messages the last tick published, oldest first.
  const std::vector<wisdom::CommitmentMessage>& last_messages() const;
  const RobotRecord& record() const;
  /// Team actions that could not do their work (they raised no event), "net
  /// path:action: why", in order; empty in a correct run.
  const std::vector<std::string>& action_failures() const;
  /// Body actions whose step failed, once per run, "net path:action: why"
  /// (e.g. a dribble that lost the ball before the HasBall predicate's
  /// hysteresis let the net switch): what happened, not an error of the nets.
  const std::vector<std::string>& body_failures() const;
  /// Pairs of body actions marked in the same tick (action_host.h); empty in a
  /// correct run.
  const std::vector<std::string>& conflicts() const;
  /// END_GAME or GAMEOVER came.
  bool game_over() const;

 private:
  class Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace petrel::robot
