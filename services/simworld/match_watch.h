#pragma once
/// @file
/// What simworld watches in a match: goals and balls out of the field. The MSL
/// referee (a human at the RefBox) sees them and restarts the game; simworld
/// only has the world, so it notes a goal, keeps the score and puts the ball
/// back on the centre spot at rest, and puts a ball that left the field back
/// just inside where it left, so play goes on. Plain data in, plain data out.

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "petrel/sim/simulation.h"
#include "petrel/wisdom/field_geometry.h"

namespace petrel::simworld {

/// @p world_pose (world frame = the first team's field frame) in the field
/// frame of team @p team_index (the second team attacks -x: rotated by pi).
wisdom::Pose2D ToTeamFrame(const wisdom::Pose2D& world_pose, int team_index);

/// The team that scored if @p ball (world frame = the first team's field
/// frame) is wholly behind a goal line between the posts and under the bar:
/// beyond +x the first team scored, beyond -x the second. nullopt otherwise.
/// @p teams: the teams' names in world order (the second may be absent).
std::optional<std::string> ScoredBy(const wisdom::FieldGeometry& field, const sim::BallTruth& ball,
                                    const std::vector<std::string>& teams);

/// Where to put back a ball that left the field without a goal (world frame):
/// 0.5 m inside the line it crossed, at the point it crossed (a throw-in or
/// corner spot without the referee); nullopt while the ball is in the field
/// (lines included) or in a goal.
std::optional<wisdom::Vec2> OutOfFieldRestart(const wisdom::FieldGeometry& field,
                                              const sim::BallTruth& ball);

/// The score of a match, in team order.
class Scoreboard {
 public:
  explicit Scoreboard(std::vector<std::string> teams);
  /// Records a goal of @p team at @p t_s sim seconds.
  void Goal(const std::string& team, double t_s);
  int goals(const std::string& team) const;
  const std::vector<std::string>& teams() const { return teams_; }
  /// Sim times of the goals, in order, with the scorer.
  const std::vector<std::pair<double, std::string>>& history() const { return history_; }

 private:
  std::vector<std::string> teams_;
  std::map<std::string, int> goals_;
  std::vector<std::pair<double, std::string>> history_;
};

}  // namespace petrel::simworld
