#include "petrel/wisdom/positions.h"

#include <algorithm>
#include <cmath>

#include "petrel/wisdom/predicates_set_pieces.h"
#include "petrel/wisdom/roles.h"
#include "petrel/wisdom/world_model.h"
#include "predicate_helpers.h"

namespace petrel::wisdom {

Vec2 FoulPassDirection(const Vec2& ball) {
  constexpr double kCentreRadius = 0.5;
  if (ball.norm() < kCentreRadius) return {0.0, 1.0};
  return Normalized(Vec2{0.0, 0.0} - ball, {0.0, 1.0});
}

std::optional<Pose2D> DribblePosition(const WorldModel& world) {
  const auto ball = world.BallOfTeam();
  if (!ball) return std::nullopt;
  const PredicateThresholds& t = world.thresholds();
  Vec2 u = Normalized(world.field().opponent_goal() - ball->position, {1.0, 0.0});
  // A ball an opponent is at is taken from the side we come from: going round
  // it to the goal side loses the race to the ball (docs/baseline.md).
  for (const Obstacle& o : internal::OpponentObstacles(world)) {
    if (Distance(o.position, ball->position) <= t.contested_ball_distance) {
      u = Normalized(ball->position - world.own().pose.position(), u);
      break;
    }
  }
  const Vec2 p = ball->position - t.dribble_distance * u;
  return Pose2D{p.x, p.y, Heading(u)};
}

std::optional<Pose2D> TakeFoulPosition(const WorldModel& world) {
  const auto ball = world.BallOfTeam();
  if (!ball) return std::nullopt;
  const Vec2 u = FoulPassDirection(ball->position);
  const Vec2 p = ball->position - world.thresholds().take_foul_distance * u;
  return Pose2D{p.x, p.y, Heading(u)};
}

std::optional<Pose2D> ReceiveFoulPosition(const WorldModel& world) {
  const auto ball = world.BallOfTeam();
  if (!ball) return std::nullopt;
  const Vec2 u = FoulPassDirection(ball->position);
  const Vec2 p = ball->position + world.thresholds().receive_foul_distance * u;
  return Pose2D{p.x, p.y, Heading(-1.0 * u)};
}

std::optional<Pose2D> FallbackReceiveFoulPosition(const WorldModel& world) {
  const auto ball = world.BallOfTeam();
  if (!ball) return std::nullopt;
  const Vec2 u = FoulPassDirection(ball->position);
  const double a = world.thresholds().fallback_receive_angle;
  const double d = world.thresholds().fallback_receive_distance;
  Vec2 best{};
  for (const double side : {1.0, -1.0}) {
    const Vec2 v = UnitVector(Heading(u) + side * a);
    const Vec2 p = ball->position + d * v;
    if (side > 0.0 || std::abs(p.y) < std::abs(best.y)) best = p;
  }
  return Pose2D{best.x, best.y, Heading(ball->position - best)};
}

std::optional<Pose2D> OwnReceiveFoulPosition(const WorldModel& world, PredicateMemory* memory) {
  return predicates::IAmFallbackReceiver(world, memory) ? FallbackReceiveFoulPosition(world)
                                                        : ReceiveFoulPosition(world);
}

Pose2D StartPosition(const WorldModel& world) {
  const auto& starts = world.config().start_positions;
  const auto it = starts.find(world.robot());
  return it != starts.end() ? it->second : DefaultStartPosition(world.config(), world.robot());
}

Pose2D DefenderPosition(const WorldModel& world, int goal_rank) {
  const auto& places = world.config().defender_positions;
  if (places.empty()) return {world.field().own_goal().x + 2.0, 0.0, 0.0};
  const int i = std::clamp(goal_rank, 0, static_cast<int>(places.size()) - 1);
  return places[static_cast<std::size_t>(i)];
}

Pose2D MidfieldPosition(const WorldModel& world) {
  return {-(world.config().robot_radius + 0.3), 0.0, 0.0};
}

Pose2D CornerSearchPosition(const WorldModel& world, Corner corner) {
  constexpr double kInset = 2.0;
  const double hl = world.field().half_length();
  const double hw = world.field().half_width();
  const bool opp = corner == Corner::kOppLeft || corner == Corner::kOppRight;
  const bool left = corner == Corner::kOppLeft || corner == Corner::kOwnLeft;
  const Vec2 c{opp ? hl : -hl, left ? hw : -hw};
  const Vec2 p{c.x + (opp ? -kInset : kInset), c.y + (left ? -kInset : kInset)};
  return {p.x, p.y, Heading(c - p)};
}

std::optional<Pose2D> DynamicPassReceivePosition(const WorldModel& world) {
  const TeammateRecord* partner = world.Partner();
  if (partner == nullptr) return std::nullopt;
  const Vec2 q = partner->info.pose.position();
  if (world.commitment().behavior() == RelationalBehavior::kShortPass) {
    const Vec2 p =
        q + world.thresholds().short_pass_receive_distance * UnitVector(partner->info.pose.theta);
    return Pose2D{p.x, p.y, Heading(q - p)};
  }
  const Vec2 me = world.own().pose.position();
  return Pose2D{me.x, me.y, Heading(q - me)};
}

Postures PosturesOf(const WorldModel& world, PredicateMemory* memory) {
  Postures p;
  p.dribble = DribblePosition(world);
  p.take_foul = TakeFoulPosition(world);
  p.receive_foul = OwnReceiveFoulPosition(world, memory);
  const int rank = FixedRoles(world, memory).goal_rank;
  p.defender = DefenderPosition(world, rank < 0 ? 0 : rank);
  p.dynamic_pass_receive = DynamicPassReceivePosition(world);
  return p;
}

}  // namespace petrel::wisdom
