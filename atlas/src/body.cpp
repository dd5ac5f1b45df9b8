#include "petrel/atlas/body.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace petrel::atlas {
namespace {

double Clamp(double v, double limit) {
  return std::clamp(v, -limit, limit);
}

}  // namespace

Body::Body(const BodyConfig& config, const RobotDevices& devices)
    : config_(config),
      devices_(devices),
      kinematics_(config.base),
      odometry_([&] {
        OdometryParams p = config.odometry;
        p.base = config.base;
        return p;
      }()),
      localization_(config.field, config.localization),
      ball_filter_(config.ball_filter),
      cooperative_(config.cooperative_ball),
      navigator_(config.field, kinematics_, config.navigator) {
  if (!devices.motors || !devices.kicker || !devices.ball_handler || !devices.encoders ||
      !devices.gyro || !devices.camera) {
    throw std::invalid_argument("Body: every device must be given");
  }
  const wisdom::Pose2D& at = config.placed_at ? *config.placed_at : config.start_pose;
  localization_.Reset(at);
  odometry_.SetPose(at);  // dead reckoning alongside, for comparison
  own_.team = config.team;
  own_.robot = config.robot;
}

void Body::Halt(wisdom::Time now) {
  twist_ = {};
  wheels_ = {0.0, 0.0, 0.0};
  navigator_.Reset();
  devices_.motors->SetWheelVelocities(wheels_, now);
}

void Body::ResetPose(const wisdom::Pose2D& pose, double sigma_xy, double sigma_theta) {
  localization_.Reset(pose, sigma_xy, sigma_theta);
  navigator_.Reset();
  twist_ = {};
  has_ball_ = false;  // moved by hand: whatever it held stayed behind
  possession_votes_ = 0;
}

void Body::Sense(wisdom::Time now, const std::vector<wisdom::WorldInfo>& teammates) {
  host_.BeginTick();
  // Odometry and the localization's prediction.
  encoder_scratch_.clear();
  gyro_scratch_.clear();
  increments_.clear();
  devices_.encoders->ReadEncoders(&encoder_scratch_);
  devices_.gyro->ReadGyro(&gyro_scratch_);
  odometry_.Update(gyro_scratch_, encoder_scratch_, &increments_);
  for (const OdometryIncrement& inc : increments_) localization_.Predict(inc);

  // Camera: line points correct the pose, the ball feeds its filter, robots become obstacles.
  last_line_points_ = 0;
  if (std::optional<wisdom::CameraDetections> seen = devices_.camera->Poll()) {
    last_line_points_ = localization_.Correct(seen->detections);
    const wisdom::Pose2D pose = localization_.pose();
    const double c = std::cos(pose.theta), s = std::sin(pose.theta);
    const wisdom::Detection* ball = nullptr;
    obstacles_.erase(std::remove_if(obstacles_.begin(), obstacles_.end(),
                                    [&](const SeenObstacle& o) { return o.stamp < seen->stamp; }),
                     obstacles_.end());
    for (const wisdom::Detection& d : seen->detections) {
      if (d.kind == wisdom::DetectionKind::kBall && (!ball || d.confidence > ball->confidence)) {
        ball = &d;
      }
      if (d.kind == wisdom::DetectionKind::kObstacle) {
        const double lx = d.range_m * std::cos(d.bearing_rad),
                     ly = d.range_m * std::sin(d.bearing_rad);
        wisdom::Obstacle o;
        o.position = {pose.x + c * lx - s * ly, pose.y + s * lx + c * ly};
        o.radius = config_.navigator.robot_radius;
        o.confidence = d.confidence;
        obstacles_.push_back({o, seen->stamp});
      }
    }
    if (ball) ball_filter_.Update(*ball, pose, localization_.covariance(), seen->stamp);
    ball_scratch_.clear();
    if (ball) ball_scratch_.push_back(*ball);
    UpdatePossession(ball_scratch_, seen->stamp);
  }
  ball_filter_.Predict(now);
  const double memory = config_.obstacle_memory;
  obstacles_.erase(std::remove_if(obstacles_.begin(), obstacles_.end(),
                                  [&](const SeenObstacle& o) {
                                    return wisdom::ToSeconds(now - o.stamp) > memory;
                                  }),
                   obstacles_.end());
  if (has_ball_ && wisdom::ToSeconds(now - last_possession_seen_) > 0.3) {
    has_ball_ = false;
    possession_votes_ = 0;
  }

  // The context of the action.
  ActionContext& x = *host_.mutable_context();
  x.now = now;
  x.robot = config_.robot;
  x.pose = localization_.pose();
  const BodyTwist& t = odometry_.twist();
  const double c = std::cos(x.pose.theta), s = std::sin(x.pose.theta);
  x.velocity = {c * t.vx - s * t.vy, s * t.vx + c * t.vy};
  const Eigen::Matrix3d& pc = localization_.covariance();
  x.pose_sigma = std::sqrt(std::max(0.0, 0.5 * (pc(0, 0) + pc(1, 1))));
  const wisdom::BallEstimate own = ball_filter_.Estimate(now);
  x.ball = cooperative_.Fuse(own, x.pose_sigma, CooperativeBall::ReportsOf(teammates), now);
  x.ball_seen_by_self = own.visible;
  x.has_ball = has_ball_;
  x.kicker_operational = config_.kicker_operational;
  x.obstacles.clear();
  for (const SeenObstacle& o : obstacles_) x.obstacles.push_back(o.obstacle);
  for (const wisdom::WorldInfo& w : teammates) {
    // A teammate not seen by the camera is still in the way.
    bool seen = false;
    for (const wisdom::Obstacle& o : x.obstacles) {
      seen |= wisdom::Distance(o.position, w.pose.position()) < 0.5;
    }
    if (!seen) {
      wisdom::Obstacle o;
      o.position = w.pose.position();
      o.radius = config_.navigator.robot_radius;
      o.confidence = 0.5;
      x.obstacles.push_back(o);
    }
  }
  x.field = config_.field;
  x.rules = config_.rules;
  x.start_pose = config_.start_pose;
  x.robot_radius = config_.navigator.robot_radius;
  x.hold_distance = config_.hold_distance;
  x.kick_max_speed = config_.kick_max_speed;
  x.ball_deceleration = config_.ball_deceleration;
  x.max_speed = config_.base.max_speed;
  x.max_rotation = config_.base.max_rotation;

  // The outgoing WorldInfo (own observations only: teammates fuse them).
  wisdom::WorldInfo& w = own_;
  w.stamp = now;
  w.pose = x.pose;
  w.pose_covariance = localization_.covariance_array();
  w.velocity = x.velocity;
  w.angular_velocity = t.wz;
  w.motors_on = true;
  w.running = running_;
  w.kicker_operational = config_.kicker_operational;
  w.battery_level = devices_.battery ? devices_.battery->BatteryLevel() : wisdom::kBatteryUnknown;
  w.has_ball = has_ball_;
  w.ball = own;
  w.obstacles.clear();
  for (const SeenObstacle& o : obstacles_) {
    if (w.obstacles.size() < wisdom::kMaxObstacles) w.obstacles.push_back(o.obstacle);
  }
}

void Body::UpdatePossession(const std::vector<wisdom::Detection>& balls, wisdom::Time stamp) {
  bool in_mouth = false;
  for (const wisdom::Detection& d : balls) {
    in_mouth |= d.range_m >= config_.possession_min_range &&
                d.range_m <= config_.possession_max_range &&
                std::abs(d.bearing_rad) <= config_.possession_max_bearing;
  }
  if (in_mouth && handler_engaged_) {
    last_possession_seen_ = stamp;
    possession_votes_ = std::min(possession_votes_ + 1, 4);
    if (possession_votes_ >= 3) has_ball_ = true;
  } else if (!balls.empty()) {
    // The ball is seen elsewhere: it is gone.
    possession_votes_ = std::max(possession_votes_ - 1, 0);
    if (possession_votes_ == 0 || !handler_engaged_) has_ball_ = false;
  }
}

void Body::Actuate(wisdom::Time now, MotionKind idle) {
  const double dt =
      last_actuate_ ? std::clamp(wisdom::ToSeconds(now - *last_actuate_), 1e-3, 0.2) : 0.02;
  last_actuate_ = now;
  // Nobody commanded: stand still as the host says, the drum as it is.
  if (host_.command() != nullptr) {
    command_ = *host_.command();
  } else {
    command_ = ActionOutput{};
    command_.motion = idle == MotionKind::kHalt ? MotionKind::kHalt : MotionKind::kStop;
  }
  const ActionOutput& out = command_;
  const ActionContext& x = host_.context();
  BodyTwist want;
  switch (out.motion) {
    case MotionKind::kHalt: navigator_.Reset(); break;
    case MotionKind::kStop: navigator_.Reset(); break;
    case MotionKind::kTwist: want = kinematics_.Limit(out.twist); break;
    case MotionKind::kNavigate: {
      NavigationInput in;
      in.pose = x.pose;
      in.ball = x.ball.position;
      in.ball_known = x.ball_known();
      in.obstacles = x.obstacles;
      want = navigator_.Step(out.goal, in, dt);
      break;
    }
  }
  // The team (and the referee box's uplink) hears where the robot is going.
  own_.target_pose = out.motion == MotionKind::kNavigate ? out.goal.target : x.pose;
  // Slew limits: gentler while the drum holds the ball.
  const double lin = (has_ball_ ? config_.ball_linear_accel : config_.linear_accel) * dt;
  const double ang = (has_ball_ ? config_.ball_angular_accel : config_.angular_accel) * dt;
  double dvx = want.vx - twist_.vx, dvy = want.vy - twist_.vy;
  const double dv = std::hypot(dvx, dvy);
  if (dv > lin) {
    dvx *= lin / dv;
    dvy *= lin / dv;
  }
  twist_ = {twist_.vx + dvx, twist_.vy + dvy, twist_.wz + Clamp(want.wz - twist_.wz, ang)};
  twist_ = kinematics_.Limit(twist_);
  if (out.motion == MotionKind::kHalt) twist_ = {};
  const Eigen::Vector3d wheels = kinematics_.WheelSpeeds(twist_);
  wheels_ = {wheels[0], wheels[1], wheels[2]};
  devices_.motors->SetWheelVelocities(wheels_, now);
  if (out.handler) {
    devices_.ball_handler->SetBallHandler(out.handler->engaged, out.handler->drum_rad_s, now);
    handler_engaged_ = out.handler->engaged && out.handler->drum_rad_s > 0.0;
  }
  if (out.kick) {
    devices_.kicker->Kick(std::clamp(out.kick->strength, 0.0, 1.0),
                          std::max(0.0, out.kick->lob_angle_rad), now);
    has_ball_ = false;
    possession_votes_ = 0;
    ++kicks_;
  }
}

}  // namespace petrel::atlas
