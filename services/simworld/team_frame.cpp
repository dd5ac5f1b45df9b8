#include "team_frame.h"

namespace petrel::simworld {

wisdom::Pose2D ToTeamFrame(const wisdom::Pose2D& p, int team_index) {
  if (team_index == 0) return p;
  return {-p.x, -p.y, wisdom::WrapAngle(p.theta + 3.14159265358979323846)};
}

}  // namespace petrel::simworld
