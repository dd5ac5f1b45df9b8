#include "petrel/wisdom/predicates_ball.h"

#include <cmath>

#include "petrel/wisdom/hysteresis.h"
#include "petrel/wisdom/predicates_pass.h"
#include "petrel/wisdom/predicates_set_pieces.h"
#include "predicate_helpers.h"

namespace petrel::wisdom::predicates {

bool SeeBall(const WorldModel& world, PredicateMemory* memory) {
  const PredicateThresholds& t = world.thresholds();
  const BallEstimate& b = world.own().ball;
  bool& s = memory->see_ball;
  s = s ? b.confidence >= t.see_ball_off_confidence && b.age <= t.ball_max_age
        : b.confidence >= t.see_ball_on_confidence && b.age <= t.see_ball_on_age;
  return s;
}

bool BallPositionKnown(const WorldModel& world, PredicateMemory* /*memory*/) {
  return world.BallOfTeam().has_value();
}

bool HasBall(const WorldModel& world, PredicateMemory* memory) {
  const bool raw = world.own().has_ball;
  if (raw && !memory->has_ball_raw) memory->has_ball_since = world.now();
  memory->has_ball_raw = raw;
  return HoldTrue(raw, world.now(), world.thresholds().has_ball_release,
                  &memory->has_ball_last_true, &memory->has_ball);
}

bool HeldBallFor(const WorldModel& world, PredicateMemory* memory, Duration hold) {
  return HasBall(world, memory) && memory->has_ball_raw &&
         world.now() - memory->has_ball_since >= hold;
}

bool CloseToBall(const WorldModel& world, PredicateMemory* memory) {
  const auto ball = world.BallOfTeam();
  if (!ball) {
    memory->close_to_ball = false;
    return false;
  }
  const PredicateThresholds& t = world.thresholds();
  return BelowWithHysteresis(Distance(world.own().pose.position(), ball->position),
                             t.close_to_ball_on, t.close_to_ball_off, &memory->close_to_ball);
}

bool KickerOn(const WorldModel& world, PredicateMemory* /*memory*/) {
  return world.own().kicker_operational;
}

namespace {

// An attacker that holds the ball with an opponent at it (within
// clearance_pressure of its edge) kicks it forward, unless a pass comes first: a team that plays
// long passes passes out of the pressure (the thesis' answer to a blocked attacker, table 17;
// Test03 lost 11 of 20 long passes to clearances), and none may be pending or committed. The ball
// held clearance_hold gives a short pass's request time.
bool PressedAndNoPassFirst(const WorldModel& world, PredicateMemory* memory) {
  const PredicateThresholds& t = world.thresholds();
  if (!HeldBallFor(world, memory, t.clearance_hold) || world.commitment().active() ||
      DynamicPassRequest(world, memory) || WeWantLongPass(world, memory)) {
    return false;
  }
  const Vec2 me = world.own().pose.position();
  for (const Obstacle& o : internal::OpponentObstacles(world)) {
    if (Distance(o.position, me) - o.radius <= t.clearance_pressure) return true;
  }
  return false;
}

}  // namespace

bool ShootingOpportunity(const WorldModel& world, PredicateMemory* memory) {
  const PredicateThresholds& t = world.thresholds();
  const FieldGeometry& f = world.field();
  const Pose2D& me = world.own().pose;
  const bool has_ball = HasBall(world, memory);
  const bool in_range =
      BelowWithHysteresis(Distance(me.position(), f.opponent_goal()), t.shoot_range_on,
                          t.shoot_range_off, &memory->shoot_in_range);
  // Where the heading ray crosses the opponent goal line; how far inside the
  // posts that is (negative outside, or when facing away).
  const double c = std::cos(me.theta);
  double inside = -1.0;
  Vec2 aim = f.opponent_goal();
  if (c > 1e-6) {
    const double y = me.y + (f.half_length() - me.x) * std::tan(me.theta);
    inside = 0.5 * f.goal_width - std::fabs(y);
    aim = {f.half_length(), y};
  }
  const bool aimed = AboveWithHysteresis(inside, t.goal_post_margin_on, t.goal_post_margin_off,
                                         &memory->shoot_aimed);
  // After a dropped ball the short pass comes first (thesis 3.4.2, table 16).
  const bool pass_due =
      GameIsStarted(world, memory) && LastWasDroppedBall(world, memory) && !world.short_pass_done();
  if (pass_due && !HeldBallFor(world, memory, t.short_pass_shot_hold)) return false;
  // Pressed, a shot through a lane that is not clear lost more than it won
  // against the baseline (docs/measurements-sim.md): the lane stays required.
  return has_ball && in_range && aimed && internal::SegmentClear(world, me.position(), aim);
}

bool ClearanceOpportunity(const WorldModel& world, PredicateMemory* memory) {
  const PredicateThresholds& t = world.thresholds();
  const Pose2D& me = world.own().pose;
  return me.x < t.clearance_max_x && std::fabs(WrapAngle(me.theta)) <= t.clearance_max_angle &&
         PressedAndNoPassFirst(world, memory);
}

bool IsNearOppGoal(const WorldModel& world, PredicateMemory* memory) {
  const PredicateThresholds& t = world.thresholds();
  return BelowWithHysteresis(Distance(world.own().pose.position(), world.field().opponent_goal()),
                             t.shoot_range_on, t.shoot_range_off, &memory->near_opp_goal);
}

bool BallInOppGoalArea(const WorldModel& world, PredicateMemory* memory) {
  const auto ball = world.BallOfTeam();
  bool& s = memory->ball_in_opp_goal_area;
  if (!ball) {
    s = false;
    return false;
  }
  const double m = world.thresholds().goal_area_margin;
  s = world.field().InOpponentGoalArea(ball->position, s ? m : -m);
  return s;
}

bool BallCloseToOwnGoal(const WorldModel& world, PredicateMemory* memory) {
  const auto ball = world.BallOfTeam();
  if (!ball) {
    memory->ball_close_to_own_goal = false;
    return false;
  }
  const PredicateThresholds& t = world.thresholds();
  return BelowWithHysteresis(Distance(ball->position, world.field().own_goal()),
                             t.ball_near_own_goal_on, t.ball_near_own_goal_off,
                             &memory->ball_close_to_own_goal);
}

bool BallShotAtOwnGoal(const WorldModel& world, PredicateMemory* memory) {
  const auto ball = world.BallOfTeam();
  bool& shot = memory->ball_shot_at_own_goal;
  if (!ball) {
    shot = false;
    return false;
  }
  const PredicateThresholds& t = world.thresholds();
  const double line = -world.field().half_length();
  const Vec2& p = ball->position;
  const Vec2& v = ball->velocity;
  const double speed = v.norm();
  const double min_speed = shot ? t.shot_speed_off : t.shot_speed_on;
  const double margin = shot ? t.shot_post_margin_off : t.shot_post_margin_on;
  if (v.x >= 0.0 || speed < min_speed || p.x - line > t.shot_range) {
    shot = false;
    return false;
  }
  // Where the straight path meets our goal line.
  const double y_at_line = p.y + v.y * (line - p.x) / v.x;
  shot = std::abs(y_at_line) <= 0.5 * world.field().goal_width + margin;
  return shot;
}

bool AttackerHasBall(const WorldModel& world, PredicateMemory* /*memory*/) {
  return internal::TeammateWithBall(world) != nullptr;
}

bool BallInOurPossession(const WorldModel& world, PredicateMemory* memory) {
  const bool mine = HasBall(world, memory);
  return mine || AttackerHasBall(world, memory);
}

bool WeWantLongPass(const WorldModel& world, PredicateMemory* /*memory*/) {
  if (world.we_want_long_pass()) return true;
  for (const auto& [robot, record] : world.teammates()) {
    if (world.IsFresh(record) && record.info.sync.test(SyncFlag::kWeWantLongPass)) return true;
  }
  return false;
}

bool ShouldFindPassPosition(const WorldModel& world, PredicateMemory* memory) {
  const bool mine = HasBall(world, memory);
  return WeWantLongPass(world, memory) && AttackerHasBall(world, memory) && !mine;
}

}  // namespace petrel::wisdom::predicates
