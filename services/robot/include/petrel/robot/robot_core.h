#pragma once
/// @file
/// RobotCore: one robot's decisions, without a body or a network. It ties a
/// wisdom::WorldModel, the registries (every wisdom predicate, the team
/// actions, the external motion/device actions) and a cortex::HierarchyExecutor
/// running the robot's nets (cortex/nets/team/robot.yaml or keeper.yaml) into
/// one tick:
///
///     core.OnWorldInfo(teammate_info);        // 1. inputs, as they arrive
///     core.OnRefereeCommand(command);
///     core.OnCommitmentMessage(message);
///     *core.mutable_own() = fused_own_state;  // 2. the body's own state (atlas)
///     RobotTick out = core.Tick();            // 3. predicates, nets, team actions
///     body.Run(out.external);                 // 4. motion/device actions (atlas)
///     bus.Publish(out.world_info);            // 5. WorldInfo and commitment messages
///     for (auto& m : out.messages) bus.Publish(m);
///
/// Time: every input and Tick() reads the clock once and the world model sees
/// that instant until the next call, so a predicate and the action it enables
/// in the same tick agree (no request expires between them).
///
/// Plugging atlas in (the robot service): give the names of
/// atlas::ActionLibrary::manifests() as RobotCoreConfig::external_actions (the
/// team's Send actions take precedence over atlas's of the same name), hand
/// RobotTick::external's motion action to atlas::RobotRuntime::SetAction()
/// when it changes, and write the runtime's fused WorldInfo fields (pose,
/// ball, has_ball, kicker, obstacles, motors) into mutable_own() before Tick().

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "petrel/cortex/hierarchy_executor.h"
#include "petrel/cortex/net_executor.h"
#include "petrel/wisdom/clock.h"
#include "petrel/wisdom/commitment_message.h"
#include "petrel/wisdom/geometry.h"
#include "petrel/wisdom/referee_command.h"
#include "petrel/wisdom/world_info.h"
#include "petrel/wisdom/world_model.h"

namespace petrel::robot {

struct RobotCoreConfig {
  wisdom::WorldModelConfig world;
  /// The robot's hierarchy manifest, e.g. cortex/nets/team/robot.yaml.
  std::string manifest;
  /// Primitive actions run outside the core (motion, devices): registered as
  /// ExternalAction. Every action the nets name must be a team action or one of these.
  std::vector<std::string> external_actions;
  cortex::ExecutorOptions executor;
};

/// One running primitive action.
struct MarkedAction {
  std::string net_path;  ///< the behaviour net running it, e.g.
                         ///< "TacticBase/RoleAttacker/BehaviorBaseAttack"
  std::string name;      ///< e.g. "Move2DribblePosition"
};

/// What the body's actions need from the decisions, so that an action and the
/// predicate that ends it agree: the postures of wisdom/positions.h the IsAt...
/// predicates test (unset when unknown, e.g. no ball), the partner and the
/// dynamic pass under way.
struct BodyDirectives {
  std::optional<wisdom::Pose2D> dribble;               ///< DribblePosition
  std::optional<wisdom::Pose2D> take_foul;             ///< TakeFoulPosition
  std::optional<wisdom::Pose2D> receive_foul;          ///< ReceiveFoulPosition
  std::optional<wisdom::Pose2D> defender;              ///< DefenderPosition of the fixed goal rank
  std::optional<wisdom::Pose2D> dynamic_pass_receive;  ///< DynamicPassReceivePosition
  int partner = -1;         ///< the robot of the commitment attempt; -1 for none
  bool short_pass = false;  ///< DoingShortPass
  bool long_pass = false;   ///< DoingLongPass
};

/// What one tick decided.
struct RobotTick {
  std::vector<MarkedAction> actions;  ///< every running primitive action, in tree order
  std::vector<std::string> external;  ///< the external ones among them (the body's work)
  std::string role;                   ///< the role net running, e.g. "RoleAttacker"
  std::string behavior;               ///< the role's main behaviour net, e.g. "BehaviorBaseAttack"
  wisdom::WorldInfo world_info;       ///< to publish (NextWorldInfo())
  std::vector<wisdom::CommitmentMessage> messages;  ///< to send, oldest first
  BodyDirectives directives;                        ///< for the external actions
};

class RobotCore {
 public:
  /// Loads the manifest with every registry filled.
  /// @param clock the time source; must outlive this. @pre clock != nullptr.
  /// @throws cortex::LoadError listing every problem of the nets (a predicate
  /// or action they name that is not registered, ...).
  RobotCore(RobotCoreConfig config, const wisdom::Clock* clock);
  ~RobotCore();
  RobotCore(const RobotCore&) = delete;
  RobotCore& operator=(const RobotCore&) = delete;

  //---- inputs ---------------------------------------------------------------------
  void OnWorldInfo(const wisdom::WorldInfo& info);
  void OnRefereeCommand(const wisdom::RefereeCommand& command);
  void OnCommitmentMessage(const wisdom::CommitmentMessage& message);
  /// The robot's own state (pose, ball, has_ball, motors...); role and behaviour
  /// are written by Tick().
  wisdom::WorldInfo* mutable_own();

  //---- the tick -------------------------------------------------------------------
  /// Raises `PartnerStoppedCommitment` if the partner's STOPPED arrived since
  /// the last tick, ticks the hierarchy, relays the team actions' events, and
  /// returns what to do and publish.
  RobotTick Tick();

  //---- introspection ------------------------------------------------------------------
  const wisdom::WorldModel& world() const;
  const cortex::HierarchyExecutor& executor() const;
  /// Observes every net of the robot. @pre @p observer outlives the handle.
  [[nodiscard]] cortex::Subscription Subscribe(cortex::NetObserver& observer);
  /// Team actions that could not do their work (they raised no event), each
  /// "net path:action: why"; empty in a correct run.
  const std::vector<std::string>& action_failures() const;

  /// The primitive actions the hierarchy of @p manifest names that are not
  /// team actions: what a body must provide. @throws cortex::LoadError.
  static std::vector<std::string> ExternalActionsOf(const std::string& manifest);

 private:
  class Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace petrel::robot
