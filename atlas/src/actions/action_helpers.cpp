#include "action_helpers.h"

namespace petrel::atlas::internal {

Vec2 BestAimPoint(const ActionContext& c, const Vec2& from) {
  const Vec2 goal = c.field.opponent_goal();
  const double half = 0.5 * c.field.goal_width - 0.25;  // keep clear of the posts
  Vec2 best = goal;
  double best_clear = -1e9;
  for (const double y : {0.0, -half, half, -0.5 * half, 0.5 * half}) {
    const Vec2 aim{goal.x, y};
    const double clear = LineClearance(c, from, aim);
    if (clear > best_clear + 0.05) {
      best_clear = clear;
      best = aim;
    }
  }
  return best;
}

Vec2 BehindBallApproach(const ActionContext& c, const Vec2& ball, const Vec2& u,
                        double final_distance, NavigationGoal* goal) {
  const Vec2 rel = c.pose.position() - ball;
  const double behind = -(rel.x * u.x + rel.y * u.y);  // distance behind the ball along -u
  const double lateral = std::abs(rel.x * u.y - rel.y * u.x);
  const bool lined_up = behind >= final_distance - 0.05 && lateral < 0.12;
  goal->ball_is_obstacle = !lined_up;
  goal->ball_clearance = std::min(0.6, final_distance + 0.05);
  if (lined_up) return ball - final_distance * u;
  // Staging point: on the line, well behind, but not beyond where the robot
  // may drive (a throw-in's ball lies on the touch line; the navigator allows
  // 0.75 m of run-off).
  double s = std::max(final_distance + 0.45, 0.9);
  const double margin = 0.75 - c.robot_radius - 0.05;
  while (s > final_distance + 0.15 && !c.field.InField(ball - s * u, margin)) s -= 0.05;
  return ball - s * u;
}

bool ShootingOpportunity(const ActionContext& c) {
  // wisdom's ShootingOpportunity (entry side of its hysteresis): in range of the
  // goal, the heading ray inside the posts by goal_post_margin_on, a clear lane.
  const wisdom::PredicateThresholds& t = c.team.thresholds;
  const Vec2 pos = c.pose.position();
  if (wisdom::Distance(pos, c.field.opponent_goal()) > t.shoot_range_on) return false;
  const double gx = c.field.half_length();
  if (std::cos(c.pose.theta) <= 1e-6) return false;  // facing away
  const double y = pos.y + (gx - pos.x) * std::tan(c.pose.theta);
  if (0.5 * c.field.goal_width - std::abs(y) < t.goal_post_margin_on) return false;
  return LineClearance(c, pos, {gx, y}) > t.lane_clearance;
}

double PassStrength(const ActionContext& c, double distance, double arrive_speed) {
  const double v0 = std::sqrt(arrive_speed * arrive_speed + 2.0 * c.ball_deceleration * distance);
  return std::clamp(v0 / c.kick_max_speed, 0.1, 1.0);
}

}  // namespace petrel::atlas::internal
