#include "petrel/atlas/robot_runtime.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace petrel::atlas {
namespace {

double Clamp(double v, double limit) {
  return std::clamp(v, -limit, limit);
}

}  // namespace

RobotRuntime::RobotRuntime(const RobotConfig& config, const RobotDevices& devices,
                           const ActionLibrary& library)
    : config_(config),
      devices_(devices),
      library_(library),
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
    throw std::invalid_argument("RobotRuntime: every device must be given");
  }
  localization_.Reset(config.start_pose);
  odometry_.SetPose(config.start_pose);  // dead reckoning alongside, for comparison
  world_info_.team = config.team;
  world_info_.robot = config.robot;
}

void RobotRuntime::SetAction(const std::string& name, const ArgValues& args) {
  library_.Check(name, args);
  pending_ = std::make_pair(name, args);
  status_ = ActionStatus::kRunning;  // until the new action has stepped
}

void RobotRuntime::ClearAction() {
  pending_.reset();
  if (action_) {
    ActionOutput last;
    action_->Stop(context_, &last);
  }
  action_.reset();
  action_name_.clear();
}

void RobotRuntime::ResetPose(const wisdom::Pose2D& pose, double sigma_xy, double sigma_theta) {
  localization_.Reset(pose, sigma_xy, sigma_theta);
  navigator_.Reset();
  twist_ = {};
  has_ball_ = false;  // moved by hand: whatever it held stayed behind
  possession_votes_ = 0;
}

void RobotRuntime::Sense(wisdom::Time now, const TeamInputs& team) {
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
    std::vector<wisdom::Detection> balls;
    if (ball) balls.push_back(*ball);
    UpdatePossession(balls, seen->stamp);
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
  ActionContext& x = context_;
  x.now = now;
  x.robot = config_.robot;
  ApplyTeamInputs(team, &x);
  x.pose = localization_.pose();
  const BodyTwist& t = odometry_.twist();
  const double c = std::cos(x.pose.theta), s = std::sin(x.pose.theta);
  x.velocity = {c * t.vx - s * t.vy, s * t.vx + c * t.vy};
  const Eigen::Matrix3d& pc = localization_.covariance();
  x.pose_sigma = std::sqrt(std::max(0.0, 0.5 * (pc(0, 0) + pc(1, 1))));
  const wisdom::BallEstimate own = ball_filter_.Estimate(now);
  x.ball = cooperative_.Fuse(own, x.pose_sigma, CooperativeBall::ReportsOf(team.teammates), now);
  x.ball_seen_by_self = own.visible;
  x.has_ball = has_ball_;
  x.kicker_operational = config_.kicker_operational;
  x.obstacles.clear();
  for (const SeenObstacle& o : obstacles_) x.obstacles.push_back(o.obstacle);
  for (const wisdom::WorldInfo& w : team.teammates) {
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
  wisdom::WorldInfo& w = world_info_;
  w.stamp = now;
  w.pose = x.pose;
  w.pose_covariance = localization_.covariance_array();
  w.velocity = x.velocity;
  w.angular_velocity = t.wz;
  w.motors_on = true;
  w.running = true;
  w.kicker_operational = config_.kicker_operational;
  w.has_ball = has_ball_;
  w.ball = own;
  w.obstacles.clear();
  for (const SeenObstacle& o : obstacles_) {
    if (w.obstacles.size() < wisdom::kMaxObstacles) w.obstacles.push_back(o.obstacle);
  }
}

void RobotRuntime::UpdatePossession(const std::vector<wisdom::Detection>& balls,
                                    wisdom::Time stamp) {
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

void RobotRuntime::Actuate(wisdom::Time now, double dt) {
  BodyTwist want;
  switch (output_.motion) {
    case MotionKind::kStop: navigator_.Reset(); break;
    case MotionKind::kTwist: want = kinematics_.Limit(output_.twist); break;
    case MotionKind::kNavigate: {
      NavigationInput in;
      in.pose = context_.pose;
      in.ball = context_.ball.position;
      in.ball_known = context_.ball_known();
      in.obstacles = context_.obstacles;
      want = navigator_.Step(output_.goal, in, dt);
      break;
    }
  }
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
  const Eigen::Vector3d wheels = kinematics_.WheelSpeeds(twist_);
  devices_.motors->SetWheelVelocities({wheels[0], wheels[1], wheels[2]}, now);
  if (output_.handler) {
    devices_.ball_handler->SetBallHandler(output_.handler->engaged, output_.handler->drum_rad_s,
                                          now);
    handler_engaged_ = output_.handler->engaged && output_.handler->drum_rad_s > 0.0;
  }
  if (output_.kick) {
    devices_.kicker->Kick(std::clamp(output_.kick->strength, 0.0, 1.0),
                          std::max(0.0, output_.kick->lob_angle_rad), now);
    has_ball_ = false;
    possession_votes_ = 0;
  }
}

void ApplyTeamInputs(const TeamInputs& team, ActionContext* x) {
  x->role = team.role;
  x->teammates.clear();
  for (const wisdom::WorldInfo& w : team.teammates) {
    Teammate m;
    m.robot = w.robot;
    m.pose = w.pose;
    m.role = RoleFromName(w.role);
    m.has_ball = w.has_ball;
    m.running = w.running;
    x->teammates.push_back(m);
  }
  x->set_piece = team.set_piece;
  x->set_piece_ours = team.set_piece_ours;
  x->partner = team.partner;
  x->pass = team.pass;
  x->thresholds = team.thresholds;
  x->targets = team.targets;
}

ActionStatus RobotRuntime::Tick(wisdom::Time now, const TeamInputs& team) {
  const double dt = last_tick_ ? std::clamp(wisdom::ToSeconds(now - *last_tick_), 1e-3, 0.2) : 0.02;
  last_tick_ = now;
  Sense(now, team);
  if (pending_) {
    if (action_) {
      ActionOutput last;
      action_->Stop(context_, &last);
    }
    action_ = library_.Create(pending_->first, pending_->second);
    action_name_ = pending_->first;
    pending_.reset();
    action_->Start(context_);
  }
  output_ = ActionOutput{};
  output_.world_info = &world_info_;
  ActionStatus status = ActionStatus::kSucceeded;
  if (action_) status = action_->Step(context_, &output_);
  output_.world_info = nullptr;
  Actuate(now, dt);
  status_ = status;
  return status;
}

}  // namespace petrel::atlas
