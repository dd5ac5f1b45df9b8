#pragma once
/// @file
/// A primitive action of atlas: what a marked `action.` place of a behaviour
/// net runs on the robot's body. It is a cortex::PrimitiveAction (the engine
/// starts it when its place gets a token, steps it every tick while marked and
/// stops it when the token leaves) bound to the robot's ActionHost: it reads
/// the ActionContext there and says what it wants of the body in an
/// ActionOutput (a navigation goal or a twist, kicker and ball-handler
/// requests). Actions never drive devices; the Body turns the one command of
/// the tick into device commands (action_host.h says which action commands
/// when several are marked).

#include <optional>
#include <string>

#include "petrel/atlas/action_context.h"
#include "petrel/atlas/navigator.h"
#include "petrel/atlas/omni_kinematics.h"
#include "petrel/cortex/action_args.h"
#include "petrel/cortex/primitive_action.h"

namespace petrel::atlas {

class ActionHost;

// An action declares its arguments with cortex's vocabulary (action_args.h).
using cortex::ActionArgs;
using cortex::ArgList;
using cortex::InputArg;
using cortex::RequiredArg;

//------------------------------------------ outputs ----------------------------------------------

/// How an action wants the base to move.
enum class MotionKind {
  kStop,      ///< stand still, decelerating within the slew limits
  kHalt,      ///< zero wheel speed now, no deceleration ramp (the referee's STOP)
  kNavigate,  ///< go to ActionOutput::goal with the navigator
  kTwist,     ///< apply ActionOutput::twist (body frame) directly
};

/// A kick to fire this tick.
struct KickRequest {
  double strength = 1.0;  ///< [0, 1]
  double lob_angle_rad = 0.0;
};

/// The rolling drum.
struct HandlerRequest {
  bool engaged = false;
  double drum_rad_s = 0.0;
};

/// What an action wants this tick.
struct ActionOutput {
  MotionKind motion = MotionKind::kStop;
  NavigationGoal goal;
  BodyTwist twist;
  std::optional<KickRequest> kick;
  std::optional<HandlerRequest> handler;  ///< nullopt: leave the drum as it is
  std::string note;                       ///< what the action is doing, for logs
};

/// Result of one step.
enum class ActionStatus {
  kRunning,    ///< working on it
  kSucceeded,  ///< the desired effect is reached (the action may still be stepped)
  kFailed,     ///< cannot do its work now (e.g. a dribble without the ball); note says why
};
const char* ActionStatusName(ActionStatus s);

//------------------------------------------ the action -------------------------------------------

/// Base of every primitive action of the body. Subclasses declare `static
/// ArgList ProvidedArgs()` and `static const char* Doc()`, take `const
/// ActionArgs&` in their constructor (every declared argument is there, given
/// by the place or defaulted) and implement Act(); RegisterAction<T>()
/// (primitive_actions.h) binds them to a host.
class Action : public cortex::PrimitiveAction {
 public:
  //---- cortex's interface: what the engine calls ----
  /// Resets the status and calls OnStart() with the host's context.
  void Start(cortex::ActionContext& engine) final;
  /// Asks the host where this tick's request goes (ActionHost::RequestFor),
  /// calls Act() with a fresh output and keeps its status; a step that fails
  /// is reported to the host once per run.
  void Step(cortex::ActionContext& engine) final;
  /// Calls OnStop().
  void Stop(cortex::ActionContext& engine) final;

  //---- what each action implements ----
  /// Called once when the action place gets its token.
  virtual void OnStart(const ActionContext& /*context*/) {}
  /// Called every control tick while the place is marked.
  /// @pre OnStart was called. @param[in,out] out starts as a stop with the drum untouched.
  virtual ActionStatus Act(const ActionContext& context, ActionOutput* out) = 0;
  /// Called once when the token leaves.
  virtual void OnStop(const ActionContext& /*context*/) {}

  /// What the last step returned (kRunning before the first).
  ActionStatus status() const { return status_; }
  /// The last step's note.
  const std::string& note() const { return note_; }
  /// The host this action acts through; null until bound.
  ActionHost* host() const { return host_; }
  /// Binds the action to @p host (RegisterAction does it). @pre host != nullptr.
  void Bind(ActionHost* host) { host_ = host; }

 private:
  ActionHost* host_ = nullptr;
  ActionStatus status_ = ActionStatus::kRunning;
  bool failure_reported_ = false;
  std::string note_;
  std::string where_;  // "net path:action", for the host's messages
};

}  // namespace petrel::atlas
