#pragma once
/// @file
/// The seam between a robot's decisions (RobotCore: wisdom and the nets) and
/// its body (atlas): what atlas's primitive actions read of the team, the
/// referee and the commitment, filled from the world model and a tick.

#include "petrel/atlas/robot_runtime.h"
#include "petrel/robot/robot_core.h"
#include "petrel/wisdom/referee_state.h"
#include "petrel/wisdom/world_model.h"

namespace petrel::robot {

/// atlas's set piece for wisdom's (kNone while no set piece is announced or running).
atlas::SetPiece SetPieceOf(wisdom::SetPieceType type);

/// atlas::TeamInputs for the tick @p tick decided on @p world: the fresh
/// teammates' WorldInfo, the role running, the set piece and whether it is
/// ours, the partner, the pass under way, the thresholds and the postures the
/// IsAt... predicates test (so Move2... drives exactly where the net expects).
atlas::TeamInputs TeamInputsOf(const wisdom::WorldModel& world, const RobotTick& tick);

}  // namespace petrel::robot
