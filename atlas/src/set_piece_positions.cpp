#include "petrel/atlas/set_piece_positions.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "petrel/wisdom/positions.h"

namespace petrel::atlas {
namespace {

using wisdom::Pose2D;
using wisdom::Role;
using wisdom::Vec2;
constexpr double kPi = 3.14159265358979323846;
constexpr double kSlotAngle = 28.0 * kPi / 180.0;

Vec2 Unit(const Vec2& v) {
  const double n = v.norm();
  return n > 1e-9 ? (1.0 / n) * v : Vec2{-1.0, 0.0};
}
Vec2 Rotate(const Vec2& v, double a) {
  return {std::cos(a) * v.x - std::sin(a) * v.y, std::sin(a) * v.x + std::cos(a) * v.y};
}
Pose2D Facing(const Vec2& p, const Vec2& target) {
  return {p.x, p.y, std::atan2(target.y - p.y, target.x - p.x)};
}
double RuleDistance(const ActionContext& c) {
  return c.rules.set_piece_opponent_distance + kRuleMargin;
}
// Keeps p inside the field lines (the body fully inside).
Vec2 ClampToField(const ActionContext& c, Vec2 p) {
  const double r = c.robot_radius;
  p.x = std::clamp(p.x, -c.field.half_length() + r, c.field.half_length() - r);
  p.y = std::clamp(p.y, -c.field.half_width() + r, c.field.half_width() - r);
  return p;
}
// Pushes p radially away from the ball to at least distance d.
Vec2 AwayFromBall(const Vec2& ball, const Vec2& p, double d) {
  const Vec2 rel = p - ball;
  return rel.norm() >= d ? p : ball + d * Unit(rel);
}
bool InOwnGoalAreaBody(const ActionContext& c, const Vec2& p) {
  return c.field.InOwnGoalArea(p, c.robot_radius);
}
bool InOwnPenaltyAreaBody(const ActionContext& c, const Vec2& p) {
  return c.field.InOwnPenaltyArea(p, c.robot_radius);
}

// The point of the (body-inflated) edge of our penalty area closest to p that
// keeps distance d from the ball.
Vec2 AlongPenaltyEdge(const ActionContext& c, const Vec2& ball, const Vec2& p, double d) {
  const double r = c.robot_radius + 0.05;
  const double x_edge = -c.field.half_length() + c.field.penalty_area_depth + r;
  const double y_edge = 0.5 * c.field.penalty_area_width + r;
  std::vector<Vec2> edge;
  for (double y = -y_edge; y <= y_edge; y += 0.05) edge.push_back({x_edge, y});
  for (double x = -c.field.half_length() + r; x <= x_edge; x += 0.05) {
    edge.push_back({x, y_edge});
    edge.push_back({x, -y_edge});
  }
  Vec2 best = p;
  double best_d = 1e9;
  for (const Vec2& e : edge) {
    if (wisdom::Distance(e, ball) < d) continue;
    const double dist = wisdom::Distance(e, p);
    if (dist < best_d) {
      best_d = dist;
      best = e;
    }
  }
  return best;
}

// The point at distance d from the ball in direction u, or, when that is in
// our goal area (or off the field), the nearest one round the circle of radius
// d that is not: the rule distance is kept and the goal area left free. Only
// if the whole half circle towards u is blocked is the distance given up, as
// little as needed (a ball near our goal line).
Vec2 OnRuleCircle(const ActionContext& c, const Vec2& ball, const Vec2& u, double d) {
  const auto free = [&](const Vec2& p) {
    return !InOwnGoalAreaBody(c, p) && c.field.InField(p, -c.robot_radius);
  };
  for (int step = 0; step <= 18; ++step) {
    for (const double sign : {1.0, -1.0}) {
      const Vec2 p = ball + d * Rotate(u, sign * step * 5.0 * kPi / 180.0);
      if (free(p)) return p;
      if (step == 0) break;
    }
  }
  double s = d;
  while (s > 0.0 && InOwnGoalAreaBody(c, ball + s * u)) s -= 0.05;
  return ClampToField(c, ball + s * u);
}

// Rank of this robot among the running non-keepers with the same role.
int RankInRole(const ActionContext& c) {
  int rank = 0;
  for (const wisdom::WorldInfo& t : c.team.teammates) {
    if (t.running && !t.is_goalkeeper && wisdom::RoleOfNet(t.role) == c.team.role &&
        t.robot < c.robot) {
      ++rank;
    }
  }
  return rank;
}

Pose2D KeeperPosition(const ActionContext& c, const Vec2& ball) {
  const Vec2 goal = c.field.own_goal();
  const Vec2 p{goal.x + 0.35,
               std::clamp(goal.y + 0.35 * (ball.y - goal.y) / std::max(0.5, ball.x - goal.x),
                          -0.5 * c.field.goal_width + 0.2, 0.5 * c.field.goal_width - 0.2)};
  return Facing(p, ball);
}

}  // namespace

int RankByBallDistance(const ActionContext& c) {
  if (c.set_piece_rank >= 0) return c.set_piece_rank;
  const Vec2 ball = c.ball.position;
  const double mine = wisdom::Distance(c.pose.position(), ball);
  int rank = 0;
  for (const wisdom::WorldInfo& t : c.team.teammates) {
    if (!t.running || t.is_goalkeeper) continue;
    const double theirs = wisdom::Distance(t.pose.position(), ball);
    if (theirs < mine || (theirs == mine && t.robot < c.robot)) ++rank;
  }
  return rank;
}

Pose2D StartPositionClearOfBall(const ActionContext& c) {
  const wisdom::SetPieceType type = c.team.set_piece;
  const bool kept = type != wisdom::SetPieceType::kNone &&
                    (!c.team.set_piece_ours() || type == wisdom::SetPieceType::kPenalty);
  if (!kept || !c.ball_known()) return c.start_pose;
  const bool kickoff = type == wisdom::SetPieceType::kKickOff;
  const double d =
      (kickoff ? c.rules.kickoff_opponent_distance : c.rules.set_piece_opponent_distance) +
      kRuleMargin;
  const Vec2 ball = c.ball.position;
  if (wisdom::Distance(c.start_pose.position(), ball) >= d) return c.start_pose;
  Vec2 away = c.start_pose.position() - ball;
  if (away.norm() < 1e-6) away = c.field.own_goal() - ball;
  Vec2 p = OnRuleCircle(c, ball, Unit(away), d);
  if (kickoff) p.x = std::min(p.x, -c.robot_radius);
  return Pose2D{p.x, p.y, c.start_pose.theta};
}

Pose2D FreeKickDefendPosition(const ActionContext& c) {
  const Vec2 ball = c.ball.position;
  if (c.team.goalkeeper) return KeeperPosition(c, ball);
  const double d = RuleDistance(c);
  const Vec2 u = Unit(c.field.own_goal() - ball);
  if (c.team.role == Role::kAttacker || c.team.role == Role::kNone) {
    // Towards our goal at the rule distance, but never into our goal area.
    return Facing(OnRuleCircle(c, ball, u, d), ball);
  }
  // Slot: supporter on the side of the centre line, defender opposite.
  const Vec2 left = ball + d * Rotate(u, kSlotAngle), right = ball + d * Rotate(u, -kSlotAngle);
  const double centre_side = std::abs(left.y) < std::abs(right.y) ? 1.0 : -1.0;
  const int step = 1 + RankInRole(c);
  const double side = c.team.role == Role::kSupporter ? centre_side : -centre_side;
  Vec2 p = ball + d * Rotate(u, side * step * kSlotAngle);
  if (InOwnPenaltyAreaBody(c, p)) p = AlongPenaltyEdge(c, ball, p, d);
  p = ClampToField(c, p);
  return Facing(p, ball);
}

Pose2D CornerKickDefendPosition(const ActionContext& c) {
  const Vec2 ball = c.ball.position;
  const double d = RuleDistance(c);
  const double s = ball.y >= 0.0 ? 1.0 : -1.0;  // the corner's side
  const double hl = c.field.half_length();
  const double r = c.robot_radius;
  Vec2 p;
  if (ball.x < 0.0) {  // a corner at our end: defend
    if (c.team.goalkeeper) return Facing({-hl + 0.35, s * 0.5}, ball);
    switch (c.team.role) {
      case Role::kAttacker:
      case Role::kNone: {
        p = OnRuleCircle(c, ball, Unit(c.field.own_penalty_mark() - ball), d);
        break;
      }
      case Role::kDefender: p = {-hl + c.field.goal_area_depth + r + 0.1, s * 0.9}; break;
      case Role::kSupporter:
        p = RankInRole(c) == 0 ? Vec2{-hl + 1.5, -s * 1.5}
                               : Vec2{-hl + c.field.penalty_area_depth + r + 0.3, s * 2.0};
        break;
    }
  } else {  // our corner: the taker and receiver are busy; cover and wait
    if (c.team.goalkeeper) return KeeperPosition(c, ball);
    switch (c.team.role) {
      case Role::kDefender: p = {-1.0, 0.0}; break;
      case Role::kSupporter:
        p = RankInRole(c) == 0 ? Vec2{hl - 3.5, -s * 1.0} : Vec2{hl - 5.0, s * 2.0};
        break;
      case Role::kAttacker:
      case Role::kNone: p = {hl - 4.5, -s * 2.5}; break;
    }
  }
  p = ClampToField(c, AwayFromBall(ball, p, d));
  return Facing(p, ball);
}

Pose2D ThrowInDefendPosition(const ActionContext& c) {
  const Vec2 ball = c.ball.position;
  if (c.team.goalkeeper) return KeeperPosition(c, ball);
  const double d = RuleDistance(c);
  const int rank = RankByBallDistance(c);
  const Vec2 to_goal = Unit(c.field.own_goal() - ball);
  if (rank == 0) return Facing(OnRuleCircle(c, ball, to_goal, d), ball);
  if (rank == 1) {
    Vec2 inward = Unit(Vec2{ball.x, 0.0} - ball);
    // At least 40 degrees from the first robot's direction, turned away from our goal.
    const double between =
        std::acos(std::clamp(inward.x * to_goal.x + inward.y * to_goal.y, -1.0, 1.0));
    const double min_angle = 40.0 * kPi / 180.0;
    if (between < min_angle) {
      const double cross = to_goal.x * inward.y - to_goal.y * inward.x;
      inward = Rotate(to_goal, (cross >= 0 ? 1.0 : -1.0) * min_angle);
    }
    Vec2 p = ball + d * inward;
    if (InOwnPenaltyAreaBody(c, p)) p = AlongPenaltyEdge(c, ball, p, d);
    return Facing(ClampToField(c, p), ball);
  }
  // Home, but never within the rule distance (thesis Test01, seed 19: a start
  // posture 2.85 m from their throw-in).
  return StartPositionClearOfBall(c);
}

Pose2D ReceiveFoulPosition(const ActionContext& c) {
  if (c.team.postures.receive_foul) return *c.team.postures.receive_foul;
  const Vec2 ball = c.ball.position;
  const Vec2 u = wisdom::FoulPassDirection(ball);
  Vec2 p = ball + c.team.thresholds.receive_foul_distance * u;
  if (c.field.InOpponentGoalArea(p, c.robot_radius)) p = p - Vec2{1.0, 0.0};
  return Facing(ClampToField(c, p), ball);
}

Pose2D TakeFoulPosition(const ActionContext& c) {
  if (c.team.postures.take_foul) return *c.team.postures.take_foul;
  const Vec2 ball = c.ball.position;
  const Vec2 u = wisdom::FoulPassDirection(ball);
  const Vec2 p = ball - c.team.thresholds.take_foul_distance * u;
  return {p.x, p.y, wisdom::Heading(u)};
}

}  // namespace petrel::atlas
