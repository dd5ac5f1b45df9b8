#pragma once
/// @file
/// PredicateThresholds: every number a predicate compares against, in one
/// constant struct, so a team tunes its robots in one place. A pair named
/// `*_on` / `*_off` is a hysteresis band: the predicate becomes true when the
/// value crosses `*_on` and false again only when it crosses `*_off`, so a value
/// that jitters around one threshold does not flip the predicate every tick.
/// docs/wisdom.md gives the reason for every default.

#include "petrel/wisdom/clock.h"
#include "petrel/wisdom/geometry.h"

namespace petrel::wisdom {

/// Thresholds of the predicates (distances [m], angles [rad], times as Duration).
struct PredicateThresholds {
  //---- ball knowledge --------------------------------------------------------
  /// A published ball estimate counts for the team (ranking, BallPositionKnown)
  /// when its confidence is at least this and its age at most ball_max_age.
  /// No hysteresis here: every robot must rank from the same published data.
  double ball_min_confidence = 0.3;
  Duration ball_max_age = Seconds(1.0);
  /// SeeBall becomes true at this confidence with a measurement at most
  /// see_ball_on_age old, and false below see_ball_off_confidence or when the
  /// last measurement is older than ball_max_age.
  double see_ball_on_confidence = 0.5;
  double see_ball_off_confidence = 0.3;
  Duration see_ball_on_age = Seconds(0.2);
  /// HasBall stays true this long after the ball handler stops reporting the
  /// ball: the sensor drops out for a frame or two while dribbling.
  Duration has_ball_release = Seconds(0.15);
  /// ShortPassConditionsOK: the ball held this long first. A robot that runs
  /// into the ball and pushes it on "holds" it for up to 0.4 s (the body's
  /// possession filter, then has_ball_release); a pass asked for on that
  /// touch is committed to a ball already rolling away (thesis Test02, seed
  /// 43 of docs/thesis-tests.md).
  Duration short_pass_hold = Seconds(0.5);
  /// While the short pass after a dropped ball is still due, a shot waits
  /// until the ball is held this long (the request goes out at
  /// short_pass_hold; a commitment takes about 0.1 s more): the thesis'
  /// Test02 attacker near their goal shot before it could ask
  /// (docs/thesis-tests.md).
  Duration short_pass_shot_hold = Seconds(1.0);

  //---- ranking (ClosestToBall, SecondClosestToBall, AmIDefender) --------------
  /// A robot overtakes another in the ball ranking only when it is this much
  /// closer to the ball; symmetric, so every robot sees the same order.
  double ball_rank_margin = 0.3;
  /// The ball ranking measures to where a rolling ball will be this much later
  /// (not to where it is), so the robot a pass rolls to goes for it and the
  /// passer does not chase its own pass; a held ball is not led (it goes
  /// where its holder goes); 0 ranks by the distance now (the thesis' literal
  /// rule).
  Duration ball_rank_lead = Seconds(1.0);
  /// [m/s^2] how fast a rolling ball slows down, for that prediction.
  double ball_deceleration = 0.37;
  /// The same for the distance to our own goal (AmIDefender).
  double goal_rank_margin = 0.3;
  /// The number of robots closest to our goal that are defender candidates.
  int num_defenders = 2;

  //---- reaching a posture (IsAt...) -------------------------------------------
  double position_tolerance_on = 0.15;
  double position_tolerance_off = 0.30;
  double heading_tolerance_on = Degrees(10.0);
  double heading_tolerance_off = Degrees(20.0);
  /// A robot is at a field area (IsAtOppPenaltyArea, ...) when inside it grown
  /// by area_margin_on, and leaves when outside it grown by area_margin_off.
  double area_margin_on = 0.25;
  double area_margin_off = 0.40;

  //---- the ball ----------------------------------------------------------------
  double close_to_ball_on = 0.50;  ///< CloseToBall (robot centre to ball centre)
  double close_to_ball_off = 0.70;
  /// OpponentHasBall: an opponent's centre within this of the ball's (leaves
  /// beyond the _off distance) while no robot of ours holds it; a robot that
  /// holds the ball has its centre hold_distance (0.355 m) from the ball's.
  double opponent_at_ball_on = 0.45;
  double opponent_at_ball_off = 0.60;
  /// ... and the ball slower than this: a pass rolling past an opponent is
  /// not the opponent's (thesis Test03, docs/thesis-tests.md).
  double opponent_ball_max_speed = 1.0;
  /// Robot centre to ball centre behind the ball at the dribble and take-foul
  /// positions (robot radius + ball radius + a few cm).
  double dribble_distance = 0.40;
  /// DribblePosition: an opponent this close to the ball contests it; the
  /// robot takes the ball from its own side instead of going round it.
  double contested_ball_distance = 1.2;
  double take_foul_distance = 0.40;
  /// The receiver's distance from the ball at a static pass (thesis: "the
  /// minimal allowed distance"; the rules set none for teammates).
  double receive_foul_distance = 2.0;
  /// The short-pass receiver stands this far in front of the attacker.
  double short_pass_receive_distance = 1.2;
  /// BallCloseToOwnGoal: the supporter engages the ball inside this distance.
  double ball_near_own_goal_on = 4.0;
  double ball_near_own_goal_off = 4.5;
  /// BallShotAtOwnGoal: the ball rolls at least this fast (on) / this fast
  /// (off), within shot_range of our goal line, on a straight path that
  /// crosses the line between the posts widened by shot_post_margin_on (on) /
  /// _off (off): a shot the keeper must intercept rather than cover.
  double shot_speed_on = 1.0;
  double shot_speed_off = 0.6;
  double shot_range = 9.0;
  double shot_post_margin_on = 0.3;
  double shot_post_margin_off = 0.6;
  /// BallInOppGoalArea: inside the area shrunk by this on entry, outside the
  /// area grown by this to leave; the robot may not enter the area.
  double goal_area_margin = 0.10;
  /// OppFoulTaken: the ball is in play when it moved this far from where it lay
  /// at START for at least ball_moved_time (filters estimate noise).
  double ball_moved_distance = 0.30;
  Duration ball_moved_time = Seconds(0.10);

  //---- shooting and passing ------------------------------------------------------
  double shoot_range_on = 5.0;  ///< ShootingOpportunity: distance to the goal centre
  double shoot_range_off = 5.5;
  /// The heading ray must cross the goal line this far inside the posts to
  /// start a shooting opportunity (on) and may come to the posts (off).
  double goal_post_margin_on = 0.25;
  double goal_post_margin_off = 0.05;
  /// ClearanceOpportunity: short of 3 m before their goal line (x below
  /// this), pressed (an opponent obstacle within clearance_pressure of the
  /// robot, the ball held clearance_hold), the robot facing their goal line
  /// within clearance_max_angle: the ball is kicked forward at once rather
  /// than dribbled past a swarm (the baseline opponent,
  /// docs/measurements-sim.md: max_x 0 / pressure 1.5 m won 3 of 10, 3 / 2 m
  /// won 4, 6 / 2 m won 7).
  double clearance_max_x = 6.0;
  double clearance_pressure = 2.0;
  double clearance_max_angle = 1.05;  // 60 degrees
  Duration clearance_hold = Seconds(0.8);
  /// A segment is clear when no opponent obstacle comes closer than its radius
  /// plus this: the ball's radius (0.11 m) and the kick's and the estimates'
  /// errors. 0.20 let passes through a 1 m gap between two opponents, which
  /// the ball grazed (thesis Test03, docs/thesis-tests.md).
  double lane_clearance = 0.35;
  /// An obstacle this close to a fresh teammate's position is that teammate.
  double teammate_obstacle_radius = 0.50;
  /// A static pass is caught this far in front of the receiver
  /// (FoulPassLaneClear): an opponent behind it does not block the pass.
  double foul_catch_distance = 0.50;
  /// The fallback receiver of a static pass of three robots stands this far
  /// from the ball, fallback_receive_angle [rad] to the side of the first
  /// receiver's direction (FallbackReceiveFoulPosition). Farther than the
  /// first receiver (receive_foul_distance): a ball passed to the first is
  /// always nearer it, so the fallback does not become the attacker and take
  /// the pass from it (scenario StaticPassOfThree.AClearLane...).
  double fallback_receive_distance = 3.0;
  double fallback_receive_angle = 1.05;  // 60 degrees
  /// LongPassConditionsOK stays true this long after its geometry (distance,
  /// lanes) last held: the lanes flicker with the estimates of opponents near
  /// them, and a requester whose conditions fail for a tick stops its attempt
  /// (thesis Test03: bursts of REQUEST, ACCEPT, STOPPED, docs/thesis-tests.md).
  Duration long_pass_release = Seconds(0.3);
  /// Long pass: the supporter is between these distances from the attacker.
  double long_pass_min_distance = 2.0;
  double long_pass_max_distance = 8.0;
  /// Long pass accept: an obstacle within this distance on the way to the goal
  /// blocks the attacker ("obstacles in the direction of the goal").
  double goal_blocked_range = 4.0;
  /// The time allotted to a dynamic pass from the moment both are committed.
  Duration dynamic_pass_time = Seconds(10.0);

  //---- set pieces ------------------------------------------------------------------
  /// FoulTimeExpiring becomes true this long before the set-piece timer runs out.
  Duration foul_time_margin = Seconds(0.0);
};

}  // namespace petrel::wisdom
