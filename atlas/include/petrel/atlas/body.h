#pragma once
/// @file
/// Body: one robot's devices, sensing and actuation. Sense() reads the
/// sensors and fuses them (odometry, self-localization, ball filter,
/// cooperative ball, obstacles, ball possession) into the robot's own state
/// and the body's part of the ActionContext; the primitive actions the nets
/// run then make their requests through the ActionHost; Actuate() turns the
/// one command of the tick into device commands (slew limits, kinematics,
/// kicker, drum). The same code runs on the simulated world (DDS drivers), on
/// hardware (serial boards, V4L2 camera) and on the scenarios' kinematic
/// bodies: only the RobotDevices differ.

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "petrel/atlas/action.h"
#include "petrel/atlas/action_host.h"
#include "petrel/atlas/ball_filter.h"
#include "petrel/atlas/ball_handler.h"
#include "petrel/atlas/battery_gauge.h"
#include "petrel/atlas/cooperative_ball.h"
#include "petrel/atlas/detection_source.h"
#include "petrel/atlas/gyro.h"
#include "petrel/atlas/kicker.h"
#include "petrel/atlas/navigator.h"
#include "petrel/atlas/odometry.h"
#include "petrel/atlas/omni_kinematics.h"
#include "petrel/atlas/self_localization.h"
#include "petrel/atlas/wheel_encoders.h"
#include "petrel/atlas/wheel_motors.h"

namespace petrel::atlas {

/// A robot body's constants.
struct BodyConfig {
  std::string team = "cyan";
  int robot = 0;
  wisdom::FieldGeometry field;
  wisdom::RuleDistances rules;
  wisdom::Pose2D start_pose;  ///< the start posture (kick-off; Move2StartPosition)
  /// Where the robot stands when the body starts, if not at start_pose:
  /// self-localization (and dead reckoning) start here.
  std::optional<wisdom::Pose2D> placed_at;
  BaseGeometry base;
  OdometryParams odometry;
  LocalizationParams localization;
  BallFilterParams ball_filter;
  CooperativeBallParams cooperative_ball;
  NavigatorParams navigator;
  double hold_distance = 0.355;     ///< robot centre to a held ball's centre [m]
  double kick_max_speed = 8.0;      ///< [m/s]
  double ball_deceleration = 0.37;  ///< [m/s^2]
  bool kicker_operational = true;
  double linear_accel = 3.5;       ///< twist slew limit without the ball [m/s^2]
  double angular_accel = 30.0;     ///< [rad/s^2]
  double ball_linear_accel = 2.5;  ///< ... with the ball in the drum
  double ball_angular_accel = 6.0;
  /// A ball seen within these bounds (robot frame) with the drum down is held.
  double possession_min_range = 0.25;
  double possession_max_range = 0.43;
  double possession_max_bearing = 0.3;
  double obstacle_memory = 0.5;  ///< seen obstacles are kept this long [s]
};

/// The devices a body drives; they must outlive it.
struct RobotDevices {
  WheelMotors* motors = nullptr;
  Kicker* kicker = nullptr;
  BallHandler* ball_handler = nullptr;
  WheelEncoders* encoders = nullptr;
  Gyro* gyro = nullptr;
  DetectionSource* camera = nullptr;  ///< synthetic detections or vision on frames
  BatteryGauge* battery = nullptr;    ///< nullable: the battery is unknown
};

/// One robot's body. Not thread-safe; drive it from one loop:
///
///     body.Sense(now, teammates);   // sensors -> fused state, the context's body part
///     ... the robot writes host().mutable_context()->team, the nets step the actions ...
///     body.Actuate(now);            // the tick's command -> device commands
class Body {
 public:
  /// @throws std::invalid_argument if a device is missing.
  Body(const BodyConfig& config, const RobotDevices& devices);
  Body(const Body&) = delete;
  Body& operator=(const Body&) = delete;

  const BodyConfig& config() const { return config_; }
  /// Where the primitive actions are bound (RegisterPrimitiveActions) and read.
  ActionHost& host() { return host_; }
  const ActionHost& host() const { return host_; }
  const ActionContext& context() const { return host_.context(); }

  /// Reads every sensor sample up to @p now and fuses them; fills the body's
  /// part of the context and own(); starts a new request round of the host.
  /// @p teammates: the fresh teammates' WorldInfo (their ball reports feed the
  /// cooperative ball; a teammate the camera misses is still an obstacle).
  void Sense(wisdom::Time now, const std::vector<wisdom::WorldInfo>& teammates);
  /// Carries out the command the actions made since Sense() within the slew
  /// limits (MotionKind::kHalt: at once). When no action commanded the base,
  /// it does @p idle: kStop (stand still, decelerating) or kHalt (zero wheel
  /// speed at once: the robot's host passes it while the referee has the game
  /// stopped, so a tick spent in a behaviour without motion, such as sending
  /// STOPPED, still obeys the STOP). @p idle must be kStop or kHalt.
  /// @throws std::runtime_error if a device cannot be reached.
  void Actuate(wisdom::Time now, MotionKind idle = MotionKind::kStop);
  /// Whether the robot is in play: switched on and not taken out by a human
  /// (its start switch); published as WorldInfo::running. True at the start.
  void set_running(bool running) { running_ = running; }
  bool running() const { return running_; }
  /// Commands zero wheel speed at once, outside the tick (the robot's process
  /// ends, or an operator stops it). @throws std::runtime_error as Actuate.
  void Halt(wisdom::Time now);
  /// Restarts self-localization at @p pose (the robot was placed there, e.g.
  /// by the referee or a test) and forgets the last motion command and the ball
  /// possession.
  void ResetPose(const wisdom::Pose2D& pose, double sigma_xy = 0.05, double sigma_theta = 0.03);

  //---- what it senses -------------------------------------------------------------------
  /// The robot's own state as the team hears it: pose and covariance,
  /// velocity, ball (own observation), has_ball, kicker, motors, obstacles,
  /// battery_level (the gauge's, unknown without one), target_pose (the
  /// last Actuate's navigation goal, else the pose).
  /// Identity, role, behaviour and flags are the world model's.
  const wisdom::WorldInfo& own() const { return own_; }
  const wisdom::Pose2D& pose() const { return localization_.pose(); }
  const SelfLocalization& localization() const { return localization_; }
  const Odometry& odometry() const { return odometry_; }
  const BallFilter& ball_filter() const { return ball_filter_; }
  bool has_ball() const { return has_ball_; }
  /// Number of line-point corrections of the last Sense (0: none).
  int last_line_points() const { return last_line_points_; }

  //---- what it did --------------------------------------------------------------------------
  /// The command the last Actuate carried out (a stop when nobody commanded).
  const ActionOutput& last_command() const { return command_; }
  const BodyTwist& last_twist() const { return twist_; }
  /// Wheel set points the last Actuate sent [rad/s].
  const std::array<double, 3>& last_wheels() const { return wheels_; }
  /// Kick commands sent so far.
  int kicks() const { return kicks_; }

 private:
  void UpdatePossession(const std::vector<wisdom::Detection>& detections, wisdom::Time stamp);

  BodyConfig config_;
  RobotDevices devices_;
  OmniKinematics kinematics_;
  Odometry odometry_;
  SelfLocalization localization_;
  BallFilter ball_filter_;
  CooperativeBall cooperative_;
  Navigator navigator_;
  ActionHost host_;
  ActionOutput command_;
  wisdom::WorldInfo own_;

  std::vector<EncoderSample> encoder_scratch_;
  std::vector<GyroSample> gyro_scratch_;
  std::vector<OdometryIncrement> increments_;
  std::vector<wisdom::Detection> ball_scratch_;
  struct SeenObstacle {
    wisdom::Obstacle obstacle;
    wisdom::Time stamp;
  };
  std::vector<SeenObstacle> obstacles_;
  bool has_ball_ = false;
  int possession_votes_ = 0;
  wisdom::Time last_possession_seen_{0};
  bool handler_engaged_ = false;
  BodyTwist twist_;
  std::array<double, 3> wheels_{};
  int kicks_ = 0;
  bool running_ = true;
  std::optional<wisdom::Time> last_actuate_;
  int last_line_points_ = 0;
};

}  // namespace petrel::atlas
