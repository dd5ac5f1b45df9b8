#pragma once
/// @file
/// One robot's device, sensor and action layer in one control tick: read the
/// sensors, fuse (odometry, self-localization, ball filter, cooperative ball,
/// obstacles, ball possession), step the active primitive action, turn its
/// output into device commands, and fill the robot's outgoing WorldInfo.
/// The same code runs against the simulated world (DDS drivers) and hardware
/// (serial boards, V4L2 camera).

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "petrel/atlas/action.h"
#include "petrel/atlas/action_library.h"
#include "petrel/atlas/ball_filter.h"
#include "petrel/atlas/ball_handler.h"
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

/// A robot's constants.
struct RobotConfig {
  std::string team = "cyan";
  int robot = 0;
  wisdom::FieldGeometry field;
  wisdom::RuleDistances rules;
  wisdom::Pose2D start_pose;  ///< also where self-localization starts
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

/// The devices a runtime drives; they must outlive it.
struct RobotDevices {
  WheelMotors* motors = nullptr;
  Kicker* kicker = nullptr;
  BallHandler* ball_handler = nullptr;
  WheelEncoders* encoders = nullptr;
  Gyro* gyro = nullptr;
  DetectionSource* camera = nullptr;  ///< synthetic detections or vision on frames
};

/// What the team and the referee say this tick (from the world model).
struct TeamInputs {
  std::vector<wisdom::WorldInfo> teammates;  ///< latest of each, at most 1 s old
  Role role = Role::kNone;
  SetPiece set_piece = SetPiece::kNone;
  bool set_piece_ours = false;
  std::optional<int> partner;
  PassKind pass = PassKind::kNone;
  wisdom::PredicateThresholds thresholds;  ///< the world model's
  PositionTargets targets;                 ///< from wisdom/positions.h, when known
};

/// Writes what @p team says into @p context: the role, the teammates (from
/// their WorldInfo), the set piece and whose it is, the partner, the pass under
/// way, the thresholds and the postures of the IsAt... predicates. The robot's
/// own state, the ball and the obstacles are the caller's (what it senses).
void ApplyTeamInputs(const TeamInputs& team, ActionContext* context);

/// Runs one robot. Not thread-safe; tick it from one loop.
class RobotRuntime {
 public:
  /// @throws std::invalid_argument if a device is missing.
  RobotRuntime(const RobotConfig& config, const RobotDevices& devices,
               const ActionLibrary& library);

  /// Runs @p name with @p args from the next tick on (stopping the current one).
  /// @throws as ActionLibrary::Create.
  void SetAction(const std::string& name, const ArgValues& args = {});
  /// Stops the current action; the robot stands still.
  void ClearAction();
  /// Restarts self-localization at @p pose (the robot was placed there, e.g.
  /// by the referee or a test) and forgets the last motion command and the ball
  /// possession.
  void ResetPose(const wisdom::Pose2D& pose, double sigma_xy = 0.05, double sigma_theta = 0.03);

  /// One control tick at @p now. Returns the action's status (kSucceeded with
  /// no action).
  ActionStatus Tick(wisdom::Time now, const TeamInputs& team = {});

  const wisdom::Pose2D& pose() const { return localization_.pose(); }
  const SelfLocalization& localization() const { return localization_; }
  const Odometry& odometry() const { return odometry_; }
  const BallFilter& ball_filter() const { return ball_filter_; }
  /// The context the last tick gave the action.
  const ActionContext& context() const { return context_; }
  const ActionOutput& last_output() const { return output_; }
  const BodyTwist& last_twist() const { return twist_; }
  bool has_ball() const { return has_ball_; }
  /// The outgoing WorldInfo (the robot service publishes it; role, behaviour and
  /// flags other than those Send actions raise are its business).
  wisdom::WorldInfo& world_info() { return world_info_; }
  const std::string& action_name() const { return action_name_; }
  /// What the action's last Step returned (kSucceeded with no action).
  ActionStatus last_status() const { return status_; }
  /// Number of line-point corrections of the last tick (0: none).
  int last_line_points() const { return last_line_points_; }

 private:
  void Sense(wisdom::Time now, const TeamInputs& team);
  void UpdatePossession(const std::vector<wisdom::Detection>& detections, wisdom::Time stamp);
  void Actuate(wisdom::Time now, double dt);

  RobotConfig config_;
  RobotDevices devices_;
  const ActionLibrary& library_;
  OmniKinematics kinematics_;
  Odometry odometry_;
  SelfLocalization localization_;
  BallFilter ball_filter_;
  CooperativeBall cooperative_;
  Navigator navigator_;

  std::unique_ptr<Action> action_;
  std::string action_name_;
  std::optional<std::pair<std::string, ArgValues>> pending_;
  ActionContext context_;
  ActionOutput output_;
  wisdom::WorldInfo world_info_;

  std::vector<EncoderSample> encoder_scratch_;
  std::vector<GyroSample> gyro_scratch_;
  std::vector<OdometryIncrement> increments_;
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
  std::optional<wisdom::Time> last_tick_;
  int last_line_points_ = 0;
  ActionStatus status_ = ActionStatus::kSucceeded;
};

}  // namespace petrel::atlas
