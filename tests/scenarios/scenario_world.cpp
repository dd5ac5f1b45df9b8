#include "scenario_world.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace petrel::scenarios {

using wisdom::Pose2D;
using wisdom::Vec2;

namespace {

Vec2 Rotate(const Vec2& v, double theta) {
  const double c = std::cos(theta), s = std::sin(theta);
  return {c * v.x - s * v.y, s * v.x + c * v.y};
}

double Clamp(double v, double limit) {
  return std::clamp(v, -limit, limit);
}

}  // namespace

ScenarioWorld::ScenarioWorld(WorldParams params) : params_(std::move(params)) {
  atlas::RegisterPrimitiveActions(&library_);
}

Body& ScenarioWorld::AddRobot(int robot, const Pose2D& pose, const Pose2D& start) {
  auto b = std::make_unique<Body>();
  b->robot = robot;
  b->pose = pose;
  b->start = start;
  atlas::NavigatorParams np;
  np.robot_radius = params_.robot_radius;
  b->navigator = std::make_unique<atlas::Navigator>(params_.field, kinematics_, np);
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

void ScenarioWorld::Sense(int robot, wisdom::Time /*now*/, wisdom::WorldInfo* own) const {
  const Body& b = body(robot);
  own->pose = b.pose;
  own->pose_covariance = {};
  own->pose_covariance[0] = own->pose_covariance[4] = 1e-4;
  own->pose_covariance[8] = 1e-4;
  own->velocity = Rotate({b.twist.vx, b.twist.vy}, b.pose.theta);
  own->angular_velocity = b.twist.wz;
  own->motors_on = true;
  own->running = b.running;
  own->kicker_operational = b.kicker_operational;
  own->has_ball = holder_ == robot;
  const bool in_view = wisdom::Distance(ball_, b.pose.position()) <= params_.view_range;
  own->ball = {};
  if (in_view) {
    own->ball.visible = true;
    own->ball.position = ball_;
    own->ball.velocity = ball_velocity_;
    own->ball.confidence = 1.0;
  }
  own->obstacles.clear();
  for (const auto& other : bodies_) {
    if (other->robot == robot) continue;
    wisdom::Obstacle o;
    o.position = other->pose.position();
    o.velocity = Rotate({other->twist.vx, other->twist.vy}, other->pose.theta);
    o.radius = params_.robot_radius;
    o.confidence = 1.0;
    own->obstacles.push_back(o);
  }
  for (const Vec2& p : opponents_) {
    wisdom::Obstacle o;
    o.position = p;
    o.radius = params_.robot_radius;
    o.confidence = 1.0;
    own->obstacles.push_back(o);
  }
}

atlas::ActionContext ScenarioWorld::ContextOf(const Body& b, wisdom::Time now,
                                              const atlas::TeamInputs& team) const {
  atlas::ActionContext x;
  x.now = now;
  x.robot = b.robot;
  atlas::ApplyTeamInputs(team, &x);
  x.pose = b.pose;
  x.velocity = Rotate({b.twist.vx, b.twist.vy}, b.pose.theta);
  x.pose_sigma = 0.01;
  x.has_ball = holder_ == b.robot;
  x.kicker_operational = b.kicker_operational;
  // The cooperative ball: our own view, else the freshest teammate's report.
  const bool in_view = wisdom::Distance(ball_, b.pose.position()) <= params_.view_range;
  x.ball_seen_by_self = in_view;
  if (in_view) {
    x.ball.visible = true;
    x.ball.position = ball_;
    x.ball.velocity = ball_velocity_;
    x.ball.confidence = 1.0;
  } else {
    for (const wisdom::WorldInfo& w : team.teammates) {
      if (w.ball.confidence > x.ball.confidence) {
        x.ball = w.ball;
        x.ball.visible = false;
      }
    }
  }
  for (const auto& other : bodies_) {
    if (other->robot == b.robot) continue;
    wisdom::Obstacle o;
    o.position = other->pose.position();
    o.radius = params_.robot_radius;
    o.confidence = 1.0;
    x.obstacles.push_back(o);
  }
  for (const Vec2& p : opponents_) {
    wisdom::Obstacle o;
    o.position = p;
    o.radius = params_.robot_radius;
    o.confidence = 1.0;
    x.obstacles.push_back(o);
  }
  x.field = params_.field;
  x.rules = params_.rules;
  x.start_pose = b.start;
  x.robot_radius = params_.robot_radius;
  x.hold_distance = params_.hold_distance;
  x.kick_max_speed = params_.kick_max_speed;
  x.ball_deceleration = params_.deceleration;
  return x;
}

void ScenarioWorld::Act(int robot, wisdom::Time now, const std::string& action,
                        const atlas::TeamInputs& team, double dt) {
  Body& b = body(robot);
  const atlas::ActionContext context = ContextOf(b, now, team);
  atlas::ActionOutput out;
  if (action != b.action) {
    if (b.instance) b.instance->Stop(context, &out);
    b.instance = action.empty() ? nullptr : library_.Create(action);
    b.action = action;
    if (b.instance) b.instance->Start(context);
    out = atlas::ActionOutput{};
  }
  wisdom::WorldInfo scratch;  // Send actions are the team's (RobotCore), not atlas's
  out.world_info = &scratch;
  b.status = b.instance ? b.instance->Step(context, &out) : atlas::ActionStatus::kSucceeded;
  if (b.status == atlas::ActionStatus::kFailed) ++b.failed_steps;

  atlas::BodyTwist want;
  switch (out.motion) {
    case atlas::MotionKind::kStop: b.navigator->Reset(); break;
    case atlas::MotionKind::kTwist: want = kinematics_.Limit(out.twist); break;
    case atlas::MotionKind::kNavigate: {
      atlas::NavigationInput in;
      in.pose = b.pose;
      in.ball = context.ball.position;
      in.ball_known = context.ball_known();
      in.obstacles = context.obstacles;
      want = b.navigator->Step(out.goal, in, dt);
      break;
    }
  }
  const double lin = params_.linear_accel * dt;
  double dvx = want.vx - b.twist.vx, dvy = want.vy - b.twist.vy;
  const double dv = std::hypot(dvx, dvy);
  if (dv > lin) {
    dvx *= lin / dv;
    dvy *= lin / dv;
  }
  b.twist =
      kinematics_.Limit({b.twist.vx + dvx, b.twist.vy + dvy,
                         b.twist.wz + Clamp(want.wz - b.twist.wz, params_.angular_accel * dt)});
  if (out.handler) b.handler_engaged = out.handler->engaged && out.handler->drum_rad_s > 0.0;
  if (out.kick && b.kicker_operational) Kick(&b, std::clamp(out.kick->strength, 0.0, 1.0));
}

void ScenarioWorld::Kick(Body* b, double strength) {
  ++b->kicks;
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
    const Vec2 v = Rotate({b->twist.vx, b->twist.vy}, b->pose.theta);
    b->pose.x += v.x * dt;
    b->pose.y += v.y * dt;
    b->pose.theta = wisdom::WrapAngle(b->pose.theta + b->twist.wz * dt);
    const double hx = params_.field.half_length() + params_.field.run_off - params_.robot_radius;
    const double hy = params_.field.half_width() + params_.field.run_off - params_.robot_radius;
    b->pose.x = std::clamp(b->pose.x, -hx, hx);
    b->pose.y = std::clamp(b->pose.y, -hy, hy);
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
