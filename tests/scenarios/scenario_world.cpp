#include "scenario_world.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "petrel/atlas/odometry.h"

namespace petrel::scenarios {

using wisdom::Pose2D;
using wisdom::Vec2;

namespace {

Vec2 Rotate(const Vec2& v, double theta) {
  const double c = std::cos(theta), s = std::sin(theta);
  return {c * v.x - s * v.y, s * v.x + c * v.y};
}

}  // namespace

// Ideal devices of one body: what atlas commands moves the body exactly, what
// they report is the truth.
class Body::Devices final : public atlas::WheelMotors,
                            public atlas::Kicker,
                            public atlas::BallHandler,
                            public atlas::WheelEncoders,
                            public atlas::Gyro,
                            public atlas::DetectionSource {
 public:
  Devices(ScenarioWorld* world, Body* body) : world_(world), body_(body) { Sample(); }

  void SetWheelVelocities(const std::array<double, 3>& w, wisdom::Time /*stamp*/) override {
    body_->wheel_rad_s = w;
    body_->twist = world_->kinematics_.TwistFromWheels({w[0], w[1], w[2]});
  }
  void Kick(double strength, double /*lob_angle_rad*/, wisdom::Time /*stamp*/) override {
    ++body_->kicks;
    if (body_->kicker_operational) world_->Kick(body_, std::clamp(strength, 0.0, 1.0));
  }
  void SetBallHandler(bool engaged, double drum_rad_s, wisdom::Time /*stamp*/) override {
    body_->handler_engaged = engaged && drum_rad_s > 0.0;
  }
  std::size_t ReadEncoders(std::vector<atlas::EncoderSample>* out) override {
    const std::size_t n = encoders_.size();
    out->insert(out->end(), encoders_.begin(), encoders_.end());
    encoders_.clear();
    return n;
  }
  std::size_t ReadGyro(std::vector<atlas::GyroSample>* out) override {
    const std::size_t n = gyro_.size();
    out->insert(out->end(), gyro_.begin(), gyro_.end());
    gyro_.clear();
    return n;
  }
  // The camera: the ball and every other robot in view, from the true pose.
  std::optional<wisdom::CameraDetections> Poll() override {
    wisdom::CameraDetections seen;
    seen.sequence = ++frames_;
    seen.stamp = world_->clock_->Now();
    const WorldParams& p = world_->params_;
    auto add = [&](wisdom::DetectionKind kind, const Vec2& at, double range_limit) {
      const Vec2 rel = Rotate(at - body_->pose.position(), -body_->pose.theta);
      const double range = rel.norm();
      if (range > range_limit) return;
      seen.detections.push_back({kind, range, std::atan2(rel.y, rel.x), 1.0});
    };
    add(wisdom::DetectionKind::kBall, world_->ball_, p.view_range);
    for (const auto& other : world_->bodies_) {
      if (other.get() != body_) add(wisdom::DetectionKind::kObstacle, other->pose.position(), 1e9);
    }
    for (const Vec2& o : world_->opponents_) add(wisdom::DetectionKind::kObstacle, o, 1e9);
    return seen;
  }

  // The encoders and the gyro latch what the wheels did up to now.
  void Sample() {
    const wisdom::Time now = world_->clock_->Now();
    atlas::EncoderSample e;
    e.stamp = now;
    for (std::size_t i = 0; i < 3; ++i) {
      e.ticks[i] = std::llround(body_->wheel_angle[i] * kTicksPerRad);
    }
    encoders_.push_back(e);
    gyro_.push_back({now, body_->twist.wz});
  }

 private:
  static inline const double kTicksPerRad = atlas::OdometryParams{}.ticks_per_wheel_rad;
  ScenarioWorld* world_;
  Body* body_;
  std::vector<atlas::EncoderSample> encoders_;
  std::vector<atlas::GyroSample> gyro_;
  std::uint64_t frames_ = 0;
};

ScenarioWorld::ScenarioWorld(WorldParams params, const wisdom::Clock* clock)
    : params_(std::move(params)), clock_(clock), kinematics_(params_.base) {}

ScenarioWorld::~ScenarioWorld() = default;

Body& ScenarioWorld::AddRobot(int robot, const Pose2D& pose, const Pose2D& start) {
  auto b = std::make_unique<Body>();
  b->robot = robot;
  b->pose = pose;
  b->start = start;
  b->impl_ = std::make_shared<Body::Devices>(this, b.get());
  Body::Devices* d = b->impl_.get();
  b->devices = atlas::RobotDevices{d, d, d, d, d, d};
  bodies_.push_back(std::move(b));
  return *bodies_.back();
}

Body& ScenarioWorld::body(int robot) {
  for (auto& b : bodies_) {
    if (b->robot == robot) return *b;
  }
  throw std::out_of_range("scenario world: no robot " + std::to_string(robot));
}

const Body& ScenarioWorld::body(int robot) const {
  return const_cast<ScenarioWorld*>(this)->body(robot);
}

void ScenarioWorld::AddOpponent(const Vec2& position) {
  opponents_.push_back(position);
}

void ScenarioWorld::PlaceBall(const Vec2& position, const Vec2& velocity) {
  ball_ = position;
  ball_velocity_ = velocity;
  holder_ = -1;
}

Vec2 ScenarioWorld::Mouth(const Body& b) const {
  return b.pose.position() + params_.hold_distance * wisdom::UnitVector(b.pose.theta);
}

void ScenarioWorld::Kick(Body* b, double strength) {
  const Vec2 rel = Rotate(ball_ - b->pose.position(), -b->pose.theta);
  const bool in_front =
      holder_ == b->robot ||
      (rel.x > 0.0 && rel.x < params_.hold_distance + 0.1 && std::abs(rel.y) < 0.12);
  if (!in_front) return;
  holder_ = -1;
  const Vec2 heading = wisdom::UnitVector(b->pose.theta);
  const Vec2 body_velocity = Rotate({b->twist.vx, b->twist.vy}, b->pose.theta);
  ball_ = Mouth(*b) + 0.02 * heading;
  ball_velocity_ = body_velocity + strength * params_.kick_max_speed * heading;
}

void ScenarioWorld::Integrate(double dt) {
  for (auto& b : bodies_) {
    for (std::size_t i = 0; i < 3; ++i) b->wheel_angle[i] += b->wheel_rad_s[i] * dt;
    const Vec2 v = Rotate({b->twist.vx, b->twist.vy}, b->pose.theta);
    b->pose.x += v.x * dt;
    b->pose.y += v.y * dt;
    b->pose.theta = wisdom::WrapAngle(b->pose.theta + b->twist.wz * dt);
    const double hx = params_.field.half_length() + params_.field.run_off - params_.robot_radius;
    const double hy = params_.field.half_width() + params_.field.run_off - params_.robot_radius;
    b->pose.x = std::clamp(b->pose.x, -hx, hx);
    b->pose.y = std::clamp(b->pose.y, -hy, hy);
    b->impl_->Sample();
  }
  MoveBall(dt);
}

void ScenarioWorld::MoveBall(double dt) {
  // A held ball stays in the mouth while the drum turns; a lifted drum lets it go.
  if (holder_ >= 0) {
    const Body& h = body(holder_);
    if (h.handler_engaged) {
      ball_ = Mouth(h);
      ball_velocity_ = Rotate({h.twist.vx, h.twist.vy}, h.pose.theta);
      return;
    }
    holder_ = -1;
  }
  // Rolling with constant deceleration.
  const double speed = ball_velocity_.norm();
  if (speed > 0.0) {
    const double slower = std::max(0.0, speed - params_.deceleration * dt);
    const Vec2 dir = (1.0 / speed) * ball_velocity_;
    ball_ = ball_ + (0.5 * (speed + slower) * dt) * dir;
    ball_velocity_ = slower * dir;
  }
  // Walls.
  const double wx = params_.field.half_length() + params_.field.run_off - params_.field.ball_radius;
  const double wy = params_.field.half_width() + params_.field.run_off - params_.field.ball_radius;
  if (std::abs(ball_.x) > wx) {
    ball_.x = std::copysign(wx, ball_.x);
    ball_velocity_.x *= -params_.wall_restitution;
  }
  if (std::abs(ball_.y) > wy) {
    ball_.y = std::copysign(wy, ball_.y);
    ball_velocity_.y *= -params_.wall_restitution;
  }
  // An engaged drum traps a ball in its mouth; a body pushes the ball out of itself.
  for (const auto& b : bodies_) {
    const Vec2 body_velocity = Rotate({b->twist.vx, b->twist.vy}, b->pose.theta);
    const Vec2 rel = Rotate(ball_ - b->pose.position(), -b->pose.theta);
    if (b->handler_engaged && std::abs(rel.x - params_.hold_distance) < params_.mouth_depth &&
        std::abs(rel.y) < params_.mouth_width &&
        (ball_velocity_ - body_velocity).norm() < params_.trap_speed) {
      holder_ = b->robot;
      ball_ = Mouth(*b);
      ball_velocity_ = body_velocity;
      return;
    }
    const Vec2 away = ball_ - b->pose.position();
    const double reach = params_.robot_radius + params_.field.ball_radius;
    const double d = away.norm();
    if (d < reach) {
      const Vec2 n = d > 1e-9 ? (1.0 / d) * away : wisdom::UnitVector(b->pose.theta);
      ball_ = b->pose.position() + reach * n;
      const double approach = wisdom::Dot(body_velocity - ball_velocity_, n);
      if (approach > 0.0) ball_velocity_ = ball_velocity_ + (1.3 * approach) * n;
    }
  }
  // A ball rolling into a standing opponent bounces off it.
  for (const Vec2& p : opponents_) {
    const Vec2 away = ball_ - p;
    const double reach = params_.robot_radius + params_.field.ball_radius;
    const double d = away.norm();
    if (d >= reach || d < 1e-9) continue;
    const Vec2 n = (1.0 / d) * away;
    ball_ = p + reach * n;
    const double into = wisdom::Dot(ball_velocity_, n);
    if (into < 0.0) ball_velocity_ = ball_velocity_ - ((1.0 + params_.wall_restitution) * into) * n;
  }
}

}  // namespace petrel::scenarios
