#pragma once
/// @file
/// What a primitive action knows of the world when it steps: a plain struct,
/// refilled every control tick. The body's part (pose, ball, possession,
/// obstacles, the robot's constants) comes from atlas's own fusion
/// (Body::Sense); the team's part, TeamSituation, is in wisdom's vocabulary
/// and comes from the world model in one hop (TeamSituationOf(),
/// team_situation.h), so an action and the predicates that end it read the
/// same role, set piece, partner and postures.

#include <optional>
#include <vector>

#include "petrel/wisdom/clock.h"
#include "petrel/wisdom/commitment_message.h"
#include "petrel/wisdom/field_geometry.h"
#include "petrel/wisdom/geometry.h"
#include "petrel/wisdom/positions.h"
#include "petrel/wisdom/predicate_thresholds.h"
#include "petrel/wisdom/referee_state.h"
#include "petrel/wisdom/roles.h"
#include "petrel/wisdom/world_info.h"

namespace petrel::atlas {

/// What the team and the referee say, as the world model knows it this tick.
struct TeamSituation {
  /// The role net running (its last decision); kNone for the keeper and while no role runs.
  wisdom::Role role = wisdom::Role::kNone;
  bool goalkeeper = false;                   ///< this robot is the team's goalkeeper
  std::vector<wisdom::WorldInfo> teammates;  ///< the fresh teammates' latest WorldInfo
  wisdom::SetPieceType set_piece = wisdom::SetPieceType::kNone;  ///< announced or running
  wisdom::Side set_piece_side = wisdom::Side::kNone;             ///< whose set piece
  std::optional<int> partner;  ///< the robot of the commitment attempt under way
  /// kShortPass or kLongPass while a dynamic pass is announced (DoingShortPass /
  /// DoingLongPass); nullopt otherwise.
  std::optional<wisdom::RelationalBehavior> pass;
  /// The predicates' thresholds: the distances of the postures and of
  /// CloseToBall and ShootingOpportunity.
  wisdom::PredicateThresholds thresholds;
  /// The postures the IsAt... predicates test; when one is unset the action
  /// computes the same posture itself from `thresholds`.
  wisdom::Postures postures;

  bool set_piece_ours() const { return set_piece_side == wisdom::Side::kOurs; }
  /// The fresh WorldInfo of teammate @p robot, or nullptr. Nullable result.
  const wisdom::WorldInfo* Teammate(int robot) const;
  /// The partner's pose, if there is a partner and it is fresh.
  std::optional<wisdom::Pose2D> PartnerPose() const;
};

/// Everything an action may read. Field frame of the robot's team: own goal at
/// -x, opponent goal at +x.
struct ActionContext {
  wisdom::Time now{0};
  int robot = 0;  ///< this robot's number

  //---- the body's: what the robot senses of itself and around it ----
  wisdom::Pose2D pose;                      ///< own pose estimate
  wisdom::Vec2 velocity;                    ///< own velocity, field frame [m/s]
  double pose_sigma = 0.05;                 ///< own position stddev [m]
  wisdom::BallEstimate ball;                ///< the cooperative ball estimate
  bool ball_seen_by_self = false;           ///< own camera sees the ball now (SeeBall)
  bool has_ball = false;                    ///< the ball handler holds the ball (HasBall)
  bool kicker_operational = true;           ///< KickerOn
  std::vector<wisdom::Obstacle> obstacles;  ///< every robot seen or known, field frame
  wisdom::FieldGeometry field;
  wisdom::RuleDistances rules;
  wisdom::Pose2D start_pose;  ///< this robot's start position (its configuration)

  //---- the team's (TeamSituationOf) ----
  TeamSituation team;

  /// Rank by distance to the ball, latched by a set-piece action when it
  /// starts so that two robots at equal distance do not swap places forever;
  /// -1: RankByBallDistance computes it now.
  int set_piece_rank = -1;

  //---- physical facts of the robot, used to plan ball contact and passes ----
  double robot_radius = 0.24;       ///< [m]
  double hold_distance = 0.355;     ///< robot centre to a held ball's centre [m]
  double kick_max_speed = 8.0;      ///< ball speed of a full-strength kick [m/s]
  double ball_deceleration = 0.37;  ///< rolling ball slows by this [m/s^2]
  double max_speed = 3.5;           ///< [m/s]
  double max_rotation = 20.0;       ///< [rad/s]

  /// True if the ball estimate is usable (confidence > 0).
  bool ball_known() const { return ball.confidence > 0.0; }
};

}  // namespace petrel::atlas
