#pragma once
/// @file
/// ScenarioWorld: a small deterministic world for the whole-hierarchy
/// scenarios. Robots are kinematic omni bases run by atlas's real primitive
/// actions (the same ActionLibrary, Navigator and OmniKinematics the robot
/// service uses); the ball rolls with constant deceleration, is trapped by an
/// engaged drum, pushed by a robot body, kicked by the kicker. Sensing is
/// perfect within a view range. No physics engine, no noise: the thesis'
/// action models (2.6) abstract the body the same way. MuJoCo-backed robots are
/// the sim tests' business (tests/sim).

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "petrel/atlas/action.h"
#include "petrel/atlas/action_library.h"
#include "petrel/atlas/navigator.h"
#include "petrel/atlas/omni_kinematics.h"
#include "petrel/atlas/robot_runtime.h"
#include "petrel/wisdom/clock.h"
#include "petrel/wisdom/field_geometry.h"
#include "petrel/wisdom/geometry.h"
#include "petrel/wisdom/world_info.h"

namespace petrel::scenarios {

/// The constants of the world.
struct WorldParams {
  wisdom::FieldGeometry field;
  wisdom::RuleDistances rules;
  double view_range = 9.0;        ///< [m] a robot sees the ball this close (omni camera)
  double robot_radius = 0.24;     ///< [m]
  double hold_distance = 0.355;   ///< [m] robot centre to a held ball's centre
  double mouth_depth = 0.07;      ///< [m] a ball this close to the hold point...
  double mouth_width = 0.08;      ///< [m] ...and this far sideways is trapped by an engaged drum
  double trap_speed = 2.0;        ///< [m/s] relative speed above which the drum cannot trap
  double kick_max_speed = 8.0;    ///< [m/s] full-strength kick
  double deceleration = 0.37;     ///< [m/s^2] rolling ball
  double linear_accel = 3.0;      ///< [m/s^2] base slew limit
  double angular_accel = 20.0;    ///< [rad/s^2]
  double wall_restitution = 0.5;  ///< a ball hitting the wall keeps this much speed
};

/// One robot's body and the action running on it.
struct Body {
  int robot = 0;
  wisdom::Pose2D pose;
  atlas::BodyTwist twist;  ///< body frame, applied until the next Act
  wisdom::Pose2D start;    ///< where BehaviorFoulDefend & co. send it (its WorldInfo config)
  bool handler_engaged = false;
  bool kicker_operational = true;
  bool running = true;  ///< switched on and not stopped by a human (WorldInfo::running)
  std::string action;   ///< the atlas action running ("" for none)
  std::unique_ptr<atlas::Action> instance;
  atlas::ActionStatus status = atlas::ActionStatus::kSucceeded;
  std::unique_ptr<atlas::Navigator> navigator;
  int kicks = 0;
  int failed_steps = 0;  ///< steps an action answered kFailed
};

class ScenarioWorld {
 public:
  explicit ScenarioWorld(WorldParams params = {});

  const WorldParams& params() const { return params_; }
  /// Adds robot @p robot at @p pose; @p start is its start position.
  Body& AddRobot(int robot, const wisdom::Pose2D& pose, const wisdom::Pose2D& start);
  /// @throws std::out_of_range for an unknown robot.
  Body& body(int robot);
  const Body& body(int robot) const;
  const std::vector<std::unique_ptr<Body>>& bodies() const { return bodies_; }

  /// Adds an opponent robot standing still at @p position: every robot senses
  /// it as an obstacle (robot_radius) and the ball bounces off it. Opponents
  /// make no decisions; they are there to block lanes and ways to the goal.
  void AddOpponent(const wisdom::Vec2& position);
  const std::vector<wisdom::Vec2>& opponents() const { return opponents_; }

  void PlaceBall(const wisdom::Vec2& position, const wisdom::Vec2& velocity = {});
  const wisdom::Vec2& ball() const { return ball_; }
  const wisdom::Vec2& ball_velocity() const { return ball_velocity_; }
  /// The robot whose drum holds the ball, or -1.
  int holder() const { return holder_; }

  /// What the robot's sensors and fusion would say, written into @p own:
  /// pose, velocity, has_ball, motors, kicker, the ball when in view, the
  /// other robots as obstacles.
  void Sense(int robot, wisdom::Time now, wisdom::WorldInfo* own) const;

  /// Runs @p action (an atlas action name; "" to stand still) on the robot for
  /// this tick: a new name stops the old instance and starts a new one; the
  /// step's output becomes the robot's twist, drum and kick. @p team is what
  /// the decisions tell the body (robot::TeamInputsOf).
  /// @throws std::out_of_range if atlas has no such action.
  void Act(int robot, wisdom::Time now, const std::string& action, const atlas::TeamInputs& team,
           double dt);

  /// Moves every body by its twist and the ball (held, rolling, trapped,
  /// pushed) by @p dt seconds. Call once per tick after every robot acted.
  void Integrate(double dt);

 private:
  atlas::ActionContext ContextOf(const Body& body, wisdom::Time now,
                                 const atlas::TeamInputs& team) const;
  wisdom::Vec2 Mouth(const Body& body) const;
  void Kick(Body* body, double strength);
  void MoveBall(double dt);

  WorldParams params_;
  atlas::ActionLibrary library_;
  atlas::OmniKinematics kinematics_;
  std::vector<std::unique_ptr<Body>> bodies_;
  std::vector<wisdom::Vec2> opponents_;
  wisdom::Vec2 ball_;
  wisdom::Vec2 ball_velocity_;
  int holder_ = -1;
};

}  // namespace petrel::scenarios
