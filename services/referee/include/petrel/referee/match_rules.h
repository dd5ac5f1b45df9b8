#pragma once
/// @file
/// What the MSL rules of 2010 say about where the ball is, as far as a
/// simulator can decide it: a goal, a ball out of the field and over which
/// line, and where each restart puts the ball. Plain functions of the field
/// and the ball's true position.
///
/// World frame: the first team's field frame (it attacks +x; the second team
/// attacks -x). The lines belong to the field: the ball is out when it is
/// wholly over a line's outer edge.

#include <optional>

#include "petrel/comms/sim_messages.h"
#include "petrel/wisdom/field_geometry.h"

namespace petrel::referee {

/// The index (0 or 1) of the team that scored if @p ball is wholly behind a
/// goal line between the posts, under the bar and not past the net: behind +x
/// the first team scored, behind -x the second. nullopt otherwise.
std::optional<int> ScoringTeam(const wisdom::FieldGeometry& field, const comms::BallTruth& ball);

/// A ball that left the field without a goal.
struct BallOut {
  bool over_goal_line = false;  ///< over a goal line (else a touch line)
  /// Over which end: +1 the goal line at +x (the second team's), -1 at -x;
  /// for a touch line, the end of the field the ball left nearer to.
  int end = 1;
  /// Where it left: the point of the line it crossed (world frame).
  wisdom::Vec2 crossed;
};

/// The out @p ball is in, or nullopt while it is in the field or in (or on its
/// way into) a goal, which is ScoringTeam's business.
std::optional<BallOut> BallLeftField(const wisdom::FieldGeometry& field,
                                     const comms::BallTruth& ball);

/// Index of the team that defends the goal line at @p end (+1: the second team).
inline int DefenderOf(int end) {
  return end > 0 ? 1 : 0;
}

/// Where the ball is put for each restart (world frame). @p inside: how far
/// inside the lines a ball on a line is put, so a robot can reach it from
/// every side without leaving the run-off.
struct RestartSpots {
  wisdom::FieldGeometry field;
  double inside = 0.5;

  /// The centre spot.
  wisdom::Vec2 KickOff() const { return {0.0, 0.0}; }
  /// A throw-in: where the ball crossed the touch line, @p inside in, and no
  /// nearer a goal line than 1 m.
  wisdom::Vec2 ThrowIn(const BallOut& out) const;
  /// A corner: at the corner of @p out's end on the side it left, @p inside
  /// from both lines.
  wisdom::Vec2 Corner(const BallOut& out) const;
  /// A goal kick: the front corner of the goal area on the side the ball left.
  wisdom::Vec2 GoalKick(const BallOut& out) const;
  /// A dropped ball where the ball is at @p where: moved inside the field by
  /// 1 m from every line, and out of a penalty area to its front line.
  wisdom::Vec2 DroppedBall(const wisdom::Vec2& where) const;
};

}  // namespace petrel::referee
