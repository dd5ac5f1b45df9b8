#pragma once
/// @file
/// The world's frame and the teams' field frames. The world frame is the first
/// team's field frame; the second team attacks -x, so its frame is the world's
/// rotated by pi. (What the rules make of the ball's position is the
/// referee's: services/referee, match_rules.h.)

#include "petrel/wisdom/geometry.h"

namespace petrel::simworld {

/// @p world_pose (world frame = the first team's field frame) in the field
/// frame of team @p team_index (the second team attacks -x: rotated by pi).
/// The rotation is its own inverse: it maps a team's frame back to the world's too.
wisdom::Pose2D ToTeamFrame(const wisdom::Pose2D& world_pose, int team_index);

}  // namespace petrel::simworld
