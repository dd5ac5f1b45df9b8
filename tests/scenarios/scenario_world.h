#pragma once
/// @file
/// ScenarioWorld: a small deterministic world for the whole-hierarchy
/// scenarios. Robots are kinematic omni bases with ideal devices: motors that
/// turn exactly as commanded, encoders and a gyro that report that, a kicker,
/// a drum, and a camera that reports the ball and every other robot within
/// its view range as range and bearing, without noise. The robots' bodies are
/// atlas's (odometry, ball filter, possession, the actions) on these devices,
/// as on simworld's or a real robot's. The ball rolls with constant
/// deceleration, is trapped by an engaged drum, pushed by a robot body, kicked
/// by the kicker. No physics engine: the thesis' action models (2.6) abstract
/// the body the same way. MuJoCo-backed robots are the sim tests' business
/// (tests/sim).

#include <array>
#include <memory>
#include <string>
#include <vector>

#include "petrel/atlas/body.h"
#include "petrel/atlas/omni_kinematics.h"
#include "petrel/wisdom/clock.h"
#include "petrel/wisdom/field_geometry.h"
#include "petrel/wisdom/geometry.h"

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
  double wall_restitution = 0.5;  ///< a ball hitting the wall keeps this much speed
  atlas::BaseGeometry base;       ///< the robots' wheels (the same as their bodies')
};

class ScenarioWorld;

/// One robot's body in the world, and its devices.
struct Body {
  int robot = 0;
  wisdom::Pose2D pose;
  atlas::BodyTwist twist;  ///< body frame, from the commanded wheel speeds
  wisdom::Pose2D start;    ///< where BehaviorFoulDefend & co. send it (its configuration)
  bool handler_engaged = false;
  bool kicker_operational = true;
  bool running = true;  ///< switched on and not stopped by a human (WorldInfo::running)
  int kicks = 0;        ///< kick commands the kicker got
  std::array<double, 3> wheel_rad_s{};
  std::array<double, 3> wheel_angle{};  ///< integrated, for the encoders [rad]
  /// The devices atlas drives; valid as long as the world.
  atlas::RobotDevices devices;

 private:
  friend class ScenarioWorld;
  class Devices;
  std::shared_ptr<Devices> impl_;
};

class ScenarioWorld {
 public:
  /// @param clock stamps the devices' samples; must outlive the world.
  ScenarioWorld(WorldParams params, const wisdom::Clock* clock);
  ~ScenarioWorld();

  const WorldParams& params() const { return params_; }
  /// Adds robot @p robot at @p pose; @p start is its start position.
  Body& AddRobot(int robot, const wisdom::Pose2D& pose, const wisdom::Pose2D& start);
  /// @throws std::out_of_range for an unknown robot.
  Body& body(int robot);
  const Body& body(int robot) const;
  const std::vector<std::unique_ptr<Body>>& bodies() const { return bodies_; }

  /// Adds an opponent robot standing still at @p position: every robot's
  /// camera sees it as an obstacle (robot_radius) and the ball bounces off it.
  /// Opponents make no decisions; they block lanes and ways to the goal.
  void AddOpponent(const wisdom::Vec2& position);
  const std::vector<wisdom::Vec2>& opponents() const { return opponents_; }

  void PlaceBall(const wisdom::Vec2& position, const wisdom::Vec2& velocity = {});
  const wisdom::Vec2& ball() const { return ball_; }
  const wisdom::Vec2& ball_velocity() const { return ball_velocity_; }
  /// The robot whose drum holds the ball, or -1.
  int holder() const { return holder_; }

  /// Moves every body by its twist and the ball (held, rolling, trapped,
  /// pushed) by @p dt seconds, and samples the encoders and gyros. Call once
  /// per tick after every robot ticked.
  void Integrate(double dt);

 private:
  friend class Body::Devices;
  wisdom::Vec2 Mouth(const Body& body) const;
  void Kick(Body* body, double strength);
  void MoveBall(double dt);

  WorldParams params_;
  const wisdom::Clock* clock_;
  atlas::OmniKinematics kinematics_;
  std::vector<std::unique_ptr<Body>> bodies_;
  std::vector<wisdom::Vec2> opponents_;
  wisdom::Vec2 ball_;
  wisdom::Vec2 ball_velocity_;
  int holder_ = -1;
};

}  // namespace petrel::scenarios
