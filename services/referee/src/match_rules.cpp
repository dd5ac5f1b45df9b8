#include "petrel/referee/match_rules.h"

#include <algorithm>
#include <cmath>

namespace petrel::referee {

std::optional<int> ScoringTeam(const wisdom::FieldGeometry& field, const comms::BallTruth& ball) {
  const double x = ball.position[0], y = ball.position[1], z = ball.position[2];
  const double r = field.ball_radius;
  const bool between_posts = std::abs(y) < 0.5 * field.goal_width - r;
  const bool under_bar = z < field.goal_height - r;
  if (!between_posts || !under_bar) return std::nullopt;
  // Wholly over the line (the line belongs to the field) and not past the net.
  const double behind = std::abs(x) - field.half_length() - 0.5 * field.line_width - r;
  if (behind <= 0.0 || std::abs(x) > field.half_length() + field.goal_depth + r) {
    return std::nullopt;
  }
  return x > 0 ? 0 : 1;
}

std::optional<BallOut> BallLeftField(const wisdom::FieldGeometry& field,
                                     const comms::BallTruth& ball) {
  const double x = ball.position[0], y = ball.position[1];
  const double out_x = field.half_length() + 0.5 * field.line_width + field.ball_radius;
  const double out_y = field.half_width() + 0.5 * field.line_width + field.ball_radius;
  if (std::abs(x) <= out_x && std::abs(y) <= out_y) return std::nullopt;
  // Behind the goal line between the posts and not past the net: a goal, or on
  // its way into one.
  if (std::abs(y) < 0.5 * field.goal_width &&
      std::abs(x) <= field.half_length() + field.goal_depth + field.ball_radius) {
    return std::nullopt;
  }
  BallOut out;
  out.end = x >= 0.0 ? 1 : -1;
  // Over both lines at a corner: the line it is further beyond is the one it
  // crossed last... and the one that decides the restart.
  const double beyond_x = std::abs(x) - out_x, beyond_y = std::abs(y) - out_y;
  out.over_goal_line = beyond_x > 0.0 && (beyond_y <= 0.0 || beyond_x >= beyond_y);
  if (out.over_goal_line) {
    out.crossed = {out.end * field.half_length(),
                   std::clamp(y, -field.half_width(), field.half_width())};
  } else {
    out.crossed = {std::clamp(x, -field.half_length(), field.half_length()),
                   std::copysign(field.half_width(), y)};
  }
  return out;
}

wisdom::Vec2 RestartSpots::ThrowIn(const BallOut& out) const {
  const double max_x = field.half_length() - 1.0;
  return {std::clamp(out.crossed.x, -max_x, max_x),
          std::copysign(field.half_width() - inside, out.crossed.y)};
}

wisdom::Vec2 RestartSpots::Corner(const BallOut& out) const {
  const double side = out.crossed.y >= 0.0 ? 1.0 : -1.0;
  return {out.end * (field.half_length() - inside), side * (field.half_width() - inside)};
}

wisdom::Vec2 RestartSpots::GoalKick(const BallOut& out) const {
  const double side = out.crossed.y >= 0.0 ? 1.0 : -1.0;
  return {out.end * (field.half_length() - field.goal_area_depth),
          side * 0.5 * field.goal_area_width};
}

wisdom::Vec2 RestartSpots::DroppedBall(const wisdom::Vec2& where) const {
  const double margin = 1.0;
  wisdom::Vec2 p{std::clamp(where.x, -field.half_length() + margin, field.half_length() - margin),
                 std::clamp(where.y, -field.half_width() + margin, field.half_width() - margin)};
  const double front = field.half_length() - field.penalty_area_depth;
  if (std::abs(p.y) <= 0.5 * field.penalty_area_width && std::abs(p.x) > front) {
    p.x = std::copysign(front, p.x);
  }
  return p;
}

}  // namespace petrel::referee
