#pragma once
/// @file
/// The postures the Move2... primitive actions drive to and the IsAt...
/// predicates test. Computed here, once, so that an action and the predicate
/// that ends it always agree on the target.

#include <optional>

#include "petrel/wisdom/field_geometry.h"
#include "petrel/wisdom/geometry.h"

namespace petrel::wisdom {

class WorldModel;
struct PredicateMemory;

/// The four corners of the field, "left" as seen from our goal (+y).
enum class Corner : int { kOppLeft = 0, kOppRight = 1, kOwnLeft = 2, kOwnRight = 3 };

/// Unit direction from the ball to where a static-pass receiver stands:
/// towards the centre of the field (thesis 3.4.1); along +y when the ball lies
/// within 0.5 m of the centre spot (kickoff), so both robots stay on the
/// halfway line.
Vec2 FoulPassDirection(const Vec2& ball);

/// Move2DribblePosition: dribble_distance behind the team's ball, facing the
/// opponent goal (thesis 3.3); with an opponent within contested_ball_distance
/// of the ball, dribble_distance before it on this robot's side, facing it (the
/// ball is taken from where the robot comes). nullopt if nobody knows the ball.
std::optional<Pose2D> DribblePosition(const WorldModel& world);
/// Move2TakeFoulPosition: take_foul_distance from the ball, on the side away
/// from the receiver, facing the receiver (thesis 3.4.1 BehaviorFoulTaker).
std::optional<Pose2D> TakeFoulPosition(const WorldModel& world);
/// Move2ReceiveFoulPosition: receive_foul_distance from the ball towards the
/// centre of the field, facing the ball (thesis 3.4.1 BehaviorFoulReceiver).
std::optional<Pose2D> ReceiveFoulPosition(const WorldModel& world);
/// The fallback receiver's Move2ReceiveFoulPosition (a static pass of three
/// robots): fallback_receive_distance from the ball, turned fallback_receive_angle
/// from ReceiveFoulPosition's direction to the side nearer the field's long
/// axis, facing the ball.
std::optional<Pose2D> FallbackReceiveFoulPosition(const WorldModel& world);
/// The receive position of this robot: the fallback's when
/// predicates::IAmFallbackReceiver, else ReceiveFoulPosition.
std::optional<Pose2D> OwnReceiveFoulPosition(const WorldModel& world, PredicateMemory* memory);
/// Move2StartPosition: this robot's configured start posture.
Pose2D StartPosition(const WorldModel& world);
/// Move2DefenderPosition: the configured defender posture for @p goal_rank
/// (the last one for higher ranks), facing the opponent goal.
Pose2D DefenderPosition(const WorldModel& world, int goal_rank);
/// Move2Midfield: just inside our half at the centre spot, facing the opponent goal.
Pose2D MidfieldPosition(const WorldModel& world);
/// Search*Corner: 2 m inside the corner along both lines, facing the corner.
Pose2D CornerSearchPosition(const WorldModel& world, Corner corner);
/// Move2DynamicPassReceivePosition: short pass, short_pass_receive_distance
/// in front of the partner (the attacker) facing it; long pass, where this
/// robot stands, facing the partner. nullopt without a fresh partner.
std::optional<Pose2D> DynamicPassReceivePosition(const WorldModel& world);

/// The postures of the situation, computed once per tick for the primitive
/// actions (atlas's TeamSituation): each is what the matching IsAt...
/// predicate tests, unset when it cannot be computed (e.g. nobody knows the ball).
struct Postures {
  std::optional<Pose2D> dribble;               ///< DribblePosition
  std::optional<Pose2D> take_foul;             ///< TakeFoulPosition
  std::optional<Pose2D> receive_foul;          ///< OwnReceiveFoulPosition
  std::optional<Pose2D> defender;              ///< DefenderPosition of the fixed goal rank
  std::optional<Pose2D> dynamic_pass_receive;  ///< DynamicPassReceivePosition
};

/// Every posture of Postures for @p world now; the defender's for the goal rank
/// of the fixed role decision (FixedRoles), the first one for the goalkeeper.
/// @param[in,out] memory the predicates' memory (the fixed roles).
Postures PosturesOf(const WorldModel& world, PredicateMemory* memory);

}  // namespace petrel::wisdom
