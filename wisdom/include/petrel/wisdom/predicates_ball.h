#pragma once
/// @file
/// Predicates on the ball and the robot's own devices (thesis 3.3).

#include "petrel/wisdom/predicate_memory.h"
#include "petrel/wisdom/world_model.h"

namespace petrel::wisdom::predicates {

/// This robot's own ball estimate is good: becomes true at
/// see_ball_on_confidence with a measurement at most see_ball_on_age old;
/// false below see_ball_off_confidence or older than ball_max_age.
bool SeeBall(const WorldModel& world, PredicateMemory* memory);
/// Someone in the team (this robot or an active teammate) knows the ball.
bool BallPositionKnown(const WorldModel& world, PredicateMemory* memory);
/// The ball handler holds the ball; released has_ball_release after the
/// sensor drops it.
bool HasBall(const WorldModel& world, PredicateMemory* memory);
/// HasBall, and the ball handler has reported the ball without a break for
/// at least @p hold (since this robot's HasBall first saw it; HasBall is
/// evaluated every tick the role's nets run).
bool HeldBallFor(const WorldModel& world, PredicateMemory* memory, Duration hold);
/// The team's ball is within close_to_ball_on (leaves beyond close_to_ball_off).
bool CloseToBall(const WorldModel& world, PredicateMemory* memory);
/// The kicker is operational.
bool KickerOn(const WorldModel& world, PredicateMemory* memory);
/// HasBall, within shoot_range of the opponent goal, heading ray crossing the
/// goal line inside the posts by goal_post_margin, and no opponent obstacle
/// on the way (thesis 3.3, BehaviorBaseAttack); while the short pass after a
/// dropped ball is due, only once the ball is held short_pass_shot_hold.
bool ShootingOpportunity(const WorldModel& world, PredicateMemory* memory);
/// Pressed: the ball held for clearance_hold, an opponent obstacle within
/// clearance_pressure, no pass committed or asked for and the team not
/// playing long passes (WeWantLongPass). ClearanceOpportunity: pressed, short
/// of their goal (x < clearance_max_x; BehaviorBaseAttack also requires
/// !IsNearOppGoal), facing their goal line within clearance_max_angle: the
/// attacker kicks the ball forward (beyond thesis 3.3).
bool ClearanceOpportunity(const WorldModel& world, PredicateMemory* memory);
/// Within shoot_range (the band of ShootingOpportunity's range test) of the
/// opponent goal's centre: "near the opponent goal", where an attacker with an
/// operational kicker leaves Dribble2Goal for Dribble2Score or Aim2Score
/// (thesis 3.3, BehaviorBaseAttack).
bool IsNearOppGoal(const WorldModel& world, PredicateMemory* memory);
/// The team's ball is in the opponent goal area, which no robot may enter
/// (thesis 3.2.2): inside the area shrunk by goal_area_margin to become
/// true, outside it grown by the margin to become false.
bool BallInOppGoalArea(const WorldModel& world, PredicateMemory* memory);
/// The team's ball is within ball_near_own_goal of our goal: the supporter
/// engages it (thesis 3.3, BehaviorBaseSupport).
bool BallCloseToOwnGoal(const WorldModel& world, PredicateMemory* memory);
/// The team's ball is rolling at our goal: faster than shot_speed_on, within
/// shot_range of our goal line, moving towards it on a path that crosses the
/// line between the posts widened by shot_post_margin_on; holds (hysteresis)
/// until slower than shot_speed_off or off the posts by shot_post_margin_off.
/// The goalkeeper intercepts such a ball (BehaviorKeepGoal).
bool BallShotAtOwnGoal(const WorldModel& world, PredicateMemory* memory);
/// An active teammate holds the ball (the attacker, whoever it is).
bool AttackerHasBall(const WorldModel& world, PredicateMemory* memory);
/// HasBall or AttackerHasBall.
bool BallInOurPossession(const WorldModel& world, PredicateMemory* memory);
/// The team wants long passes: set for this robot, or raised by a fresh teammate.
bool WeWantLongPass(const WorldModel& world, PredicateMemory* memory);
/// WeWantLongPass and a teammate holds the ball: the supporter looks for a
/// pass position (FindPassPosition) instead of following the ball.
bool ShouldFindPassPosition(const WorldModel& world, PredicateMemory* memory);

}  // namespace petrel::wisdom::predicates
