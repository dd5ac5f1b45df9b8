#include "petrel/atlas/navigator.h"

#include <algorithm>
#include <cmath>

namespace petrel::atlas {
namespace {

constexpr double kPi = 3.14159265358979323846;

// How deep p is inside the box [x0, x1] x [y0, y1]; 0 outside.
double BoxDepth(const wisdom::Vec2& p, double x0, double x1, double y0, double y1) {
  if (p.x < x0 || p.x > x1 || p.y < y0 || p.y > y1) return 0.0;
  return std::min({p.x - x0, x1 - p.x, p.y - y0, y1 - p.y});
}

wisdom::Vec2 Unit(const wisdom::Vec2& v) {
  const double n = v.norm();
  return n > 1e-12 ? (1.0 / n) * v : wisdom::Vec2{};
}

}  // namespace

Navigator::Navigator(const wisdom::FieldGeometry& field, const OmniKinematics& kinematics,
                     const NavigatorParams& params)
    : field_(field), kinematics_(kinematics), params_(params) {}

namespace {

// max(@p v, @p reach - |p - c|): how deep p is inside the disc of radius
// reach around c, if deeper than v (>= 0). Only a disc that p is inside can
// raise v, so most discs cost no square root.
double Deeper(double v, const wisdom::Vec2& p, const wisdom::Vec2& c, double reach) {
  if (reach <= v) return v;
  const double d2 = (p - c).squared_norm();
  if (d2 >= reach * reach) return v;
  return std::max(v, reach - std::sqrt(d2));
}

}  // namespace

double Navigator::Violation(const wisdom::Vec2& p, const NavigationGoal& goal,
                            const NavigationInput& input, bool with_obstacles) const {
  const double r = params_.robot_radius;
  const double hl = field_.half_length(), hw = field_.half_width();
  double v = 0.0;
  // The opponent goal area, and the goal behind it, are never entered.
  const double gaw = 0.5 * field_.goal_area_width + r;
  v = std::max(v, BoxDepth(p, hl - field_.goal_area_depth - r, hl + 2.0, -gaw, gaw));
  // Our own goal mouth is closed too (the goal itself).
  v = std::max(v, BoxDepth(p, -hl - 2.0, -hl + 0.05, -0.5 * field_.goal_width - r,
                           0.5 * field_.goal_width + r));
  const double paw = 0.5 * field_.penalty_area_width + r;
  if (goal.avoid_opponent_penalty_area) {
    v = std::max(v, BoxDepth(p, hl - field_.penalty_area_depth - r, hl + 2.0, -paw, paw));
  }
  if (goal.avoid_own_penalty_area) {
    v = std::max(v, BoxDepth(p, -hl - 2.0, -hl + field_.penalty_area_depth + r, -paw, paw));
  }
  for (const KeepOut& k : goal.keep_out) v = Deeper(v, p, k.centre, k.radius + r);
  // Stay within the lines plus a margin.
  const double mx = hl + params_.field_margin - r, my = hw + params_.field_margin - r;
  v = std::max({v, std::abs(p.x) - mx, std::abs(p.y) - my});
  if (with_obstacles) {
    for (const wisdom::Obstacle& o : input.obstacles) {
      v = Deeper(v, p, o.position, o.radius + r + params_.safety_margin);
    }
    if (goal.ball_is_obstacle && input.ball_known) {
      v = Deeper(v, p, input.ball, goal.ball_clearance);
    }
  }
  return std::max(0.0, v);
}

bool Navigator::Forbidden(const wisdom::Vec2& p, const NavigationGoal& goal,
                          const NavigationInput& input) const {
  return Violation(p, goal, input, false) > 0.0;
}

wisdom::Vec2 Navigator::AllowedTarget(const NavigationGoal& goal,
                                      const NavigationInput& input) const {
  wisdom::Vec2 t = goal.target.position();
  for (int it = 0; it < 8; ++it) {
    const double depth = Violation(t, goal, input, false);
    if (depth <= 0.0) break;
    // Step out along the violation's numerical gradient.
    const double h = 0.01;
    const wisdom::Vec2 g{Violation({t.x + h, t.y}, goal, input, false) -
                             Violation({t.x - h, t.y}, goal, input, false),
                         Violation({t.x, t.y + h}, goal, input, false) -
                             Violation({t.x, t.y - h}, goal, input, false)};
    const wisdom::Vec2 dir = Unit(g);
    if (dir.norm() == 0.0) {
      t = t - wisdom::Vec2{0.05 * (t.x > 0 ? 1 : -1), 0.0};
      continue;
    }
    t = t - (depth + 0.02) * dir;
  }
  return t;
}

bool Navigator::PathClear(const wisdom::Vec2& from, const wisdom::Vec2& dir, double length,
                          const NavigationGoal& goal, const NavigationInput& input) const {
  double prev = Violation(from, goal, input, true);
  const double step = 0.05;
  for (double s = step; s <= length + 1e-9; s += step) {
    const double v = Violation(from + s * dir, goal, input, true);
    // From inside a region, only moves that get out (never deeper) are clear.
    if (v > 0.0 && v >= prev - 1e-9) return false;
    prev = v;
  }
  return true;
}

double Navigator::FreeDistance(const wisdom::Vec2& from, const wisdom::Vec2& dir, double length,
                               const NavigationGoal& goal, const NavigationInput& input) const {
  double prev = Violation(from, goal, input, true);
  const double step = 0.05;
  for (double s = step; s <= length + 1e-9; s += step) {
    const double v = Violation(from + s * dir, goal, input, true);
    if (v > 0.0 && v >= prev - 1e-9) return s - step;
    prev = v;
  }
  return length;
}

BodyTwist Navigator::Step(const NavigationGoal& goal, const NavigationInput& input, double dt) {
  const wisdom::Vec2 pos = input.pose.position();
  const wisdom::Vec2 target = AllowedTarget(goal, input);
  const wisdom::Vec2 to = target - pos;
  const double dist = to.norm();
  const double heading_error = wisdom::WrapAngle(goal.target.theta - input.pose.theta);
  reached_ = dist <= goal.position_tolerance && std::abs(heading_error) <= goal.heading_tolerance;

  wisdom::Vec2 desired;
  if (dist > 0.5 * goal.position_tolerance) {
    const double speed = std::min(
        {goal.max_speed, params_.position_gain * dist, std::sqrt(2.0 * params_.braking * dist)});
    const wisdom::Vec2 direct = Unit(to);
    wisdom::Vec2 dir = direct;
    double scale = 1.0;
    if (!PathClear(pos, direct, std::min(params_.lookahead, dist), goal, input)) {
      double best = -1e9;
      bool found = false;
      wisdom::Vec2 least_bad = direct;
      double least = 1e9;
      for (int k = 0; k < params_.headings; ++k) {
        const double a = 2.0 * kPi * k / params_.headings;
        const wisdom::Vec2 h{std::cos(a), std::sin(a)};
        const double score = h.x * direct.x + h.y * direct.y +
                             0.3 * (h.x * last_direction_.x + h.y * last_direction_.y);
        if (PathClear(pos, h, std::min(params_.lookahead, std::max(0.4, 0.6 * dist)), goal,
                      input)) {
          if (score > best) {
            best = score;
            dir = h;
            found = true;
          }
        } else {
          const double v = Violation(pos + 0.3 * h, goal, input, true) - 0.01 * score;
          if (v < least) {
            least = v;
            least_bad = h;
          }
        }
      }
      if (!found) {
        dir = least_bad;
        scale = 0.3;
      }
    }
    // Never faster than what stops before the next region or obstacle, along the
    // new direction and along the current motion (turning takes time).
    const double brake = 0.8 * goal.max_accel;
    const double look = 2.0 * params_.lookahead;
    const double span = std::min(look, dist);
    const double free_new = FreeDistance(pos, dir, span, goal, input);
    // A blocked way: stop before it (a creep of 0.15 m/s remains while there is
    // room, so it never stalls short of the obstacle's edge).
    auto stop_speed = [&](double free) {
      return free < 0.08 ? 0.0 : std::max(0.15, std::sqrt(2.0 * brake * (free - 0.08)));
    };
    double capped = scale * speed;
    // Near a ball to drive around, slowly: touching it pushes it away.
    if (goal.ball_is_obstacle && input.ball_known) {
      const double gap = wisdom::Distance(pos, input.ball) - goal.ball_clearance;
      capped = std::min(capped, 0.5 + 1.5 * std::max(0.0, gap));
    }
    if (free_new < span - 1e-9) capped = std::min(capped, stop_speed(free_new));
    const double current = last_velocity_.norm();
    if (current > 0.3) {
      const wisdom::Vec2 heading = Unit(last_velocity_);
      const double free_now = FreeDistance(pos, heading, look, goal, input);
      if (free_now < look && (heading.x * dir.x + heading.y * dir.y) < 0.95) {
        capped = std::min(capped, stop_speed(free_now));
      }
    }
    desired = capped * dir;
    last_direction_ = dir;
  }
  // Acceleration limit on the field-frame velocity.
  wisdom::Vec2 dv = desired - last_velocity_;
  const double max_dv = goal.max_accel * dt;
  if (dv.norm() > max_dv) dv = (max_dv / dv.norm()) * dv;
  last_velocity_ = last_velocity_ + dv;

  const double wz =
      std::clamp(params_.heading_gain * heading_error, -goal.max_rotation, goal.max_rotation);
  const double c = std::cos(input.pose.theta), s = std::sin(input.pose.theta);
  const BodyTwist body{c * last_velocity_.x + s * last_velocity_.y,
                       -s * last_velocity_.x + c * last_velocity_.y, wz};
  return kinematics_.Limit(body);
}

}  // namespace petrel::atlas
