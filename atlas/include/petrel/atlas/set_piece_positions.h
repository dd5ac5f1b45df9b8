#pragma once
/// @file
/// Where robots stand at set pieces (thesis 3.3 BehaviorFoulDefend and 3.4.1,
/// Figures 11-13). The figures are not in the text we have; the positions are
/// derived from the prose and the rule distances and documented in
/// docs/atlas.md ("Set-piece positions"). Every function returns a pose facing
/// the ball (or, for the taker, the receiver), in the team's field frame.

#include "petrel/atlas/action_context.h"

namespace petrel::atlas {

/// Safety margin added to the rules' distance from the ball [m].
inline constexpr double kRuleMargin = 0.25;

/// Rank of this robot among the running field players (this one and its
/// running teammates, not the goalkeeper) by distance to the ball: 0 = closest.
/// Ties go to the lower robot number.
int RankByBallDistance(const ActionContext& c);

/// The robot's start posture, clear of the ball by the rules: at the other
/// team's set piece (and at any penalty) a start posture within the rule
/// distance of the known ball (2 m at a kick-off, else 3 m, plus kRuleMargin)
/// is pushed out radially to it, inside the field, out of our goal area and,
/// at a kick-off, in our half. Otherwise, or with the ball unknown, the
/// posture itself. (A formation posture can be near a penalty mark.)
wisdom::Pose2D StartPositionClearOfBall(const ActionContext& c);

/// Free kick or goal kick (Figure 11): the attacker between the ball and our
/// goal at the rule distance, or at the edge of our goal area if the ball is
/// closer; the others at the rule distance beside it (28 degrees around the
/// ball per slot, supporter towards the field's centre line, defender on the
/// other side, further robots one slot further out), sliding along the edge of
/// our penalty area instead of entering it; the keeper on its goal line.
wisdom::Pose2D FreeKickDefendPosition(const ActionContext& c);

/// Corner kick (Figure 12). Against us (ball at our end): the attacker on the
/// line from the ball to our penalty mark at the rule distance, the defender at
/// the goal area edge before the near post, the supporter before the far post,
/// further robots at the penalty area edge and before it; keeper at the near
/// post. For us (ball at their end): the supporter before their far post, the
/// defender back at the halfway line. All at least the rule distance away.
wisdom::Pose2D CornerKickDefendPosition(const ActionContext& c);

/// Throw-in (Figure 13): the closest robot between the ball and our goal at the
/// rule distance, the second closest at the rule distance straight into the
/// field (at least 40 degrees from the first), everybody else at its start
/// position, or on the rule circle when that is too near the ball
/// (StartPositionClearOfBall).
wisdom::Pose2D ThrowInDefendPosition(const ActionContext& c);

/// Receiver of a static pass (3.4.1): thresholds.receive_foul_distance from the
/// ball towards the centre of the field (wisdom::FoulPassDirection), facing the
/// ball; c.team.postures.receive_foul if the world model gave it. Same posture as
/// wisdom::ReceiveFoulPosition, which IsAtReceiveFoulPosition tests.
wisdom::Pose2D ReceiveFoulPosition(const ActionContext& c);

/// Taker of a static pass (3.4.1): thresholds.take_foul_distance behind the
/// ball on the side away from the receiver, facing the centre of the field
/// (where the receiver stands); c.team.postures.take_foul if given. Same posture as
/// wisdom::TakeFoulPosition.
wisdom::Pose2D TakeFoulPosition(const ActionContext& c);

}  // namespace petrel::atlas
