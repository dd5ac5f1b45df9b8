#include "match_watch.h"

#include <algorithm>
#include <cmath>

namespace petrel::simworld {

wisdom::Pose2D ToTeamFrame(const wisdom::Pose2D& p, int team_index) {
  if (team_index == 0) return p;
  return {-p.x, -p.y, wisdom::WrapAngle(p.theta + 3.14159265358979323846)};
}

std::optional<std::string> ScoredBy(const wisdom::FieldGeometry& field, const sim::BallTruth& ball,
                                    const std::vector<std::string>& teams) {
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
  const std::size_t scorer = x > 0 ? 0 : 1;
  if (scorer >= teams.size()) return std::nullopt;
  return teams[scorer];
}

std::optional<wisdom::Vec2> OutOfFieldRestart(const wisdom::FieldGeometry& field,
                                              const sim::BallTruth& ball) {
  const double x = ball.position[0], y = ball.position[1];
  // The ball is out when it is wholly over the outer edge of a line.
  const double out_x = field.half_length() + 0.5 * field.line_width + field.ball_radius;
  const double out_y = field.half_width() + 0.5 * field.line_width + field.ball_radius;
  if (std::abs(x) <= out_x && std::abs(y) <= out_y) return std::nullopt;
  // Behind the goal line between the posts and not past the net: a goal, or on
  // its way into one (ScoredBy's business).
  if (std::abs(y) < 0.5 * field.goal_width &&
      std::abs(x) <= field.half_length() + field.goal_depth + field.ball_radius) {
    return std::nullopt;
  }
  const double inside = 0.5;
  return wisdom::Vec2{std::clamp(x, -field.half_length() + inside, field.half_length() - inside),
                      std::clamp(y, -field.half_width() + inside, field.half_width() - inside)};
}

Scoreboard::Scoreboard(std::vector<std::string> teams) : teams_(std::move(teams)) {
  for (const std::string& t : teams_) goals_[t] = 0;
}

void Scoreboard::Goal(const std::string& team, double t_s) {
  ++goals_[team];
  history_.emplace_back(t_s, team);
}

int Scoreboard::goals(const std::string& team) const {
  const auto it = goals_.find(team);
  return it == goals_.end() ? 0 : it->second;
}

}  // namespace petrel::simworld
