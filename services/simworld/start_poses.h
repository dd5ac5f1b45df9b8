#pragma once
/// @file
/// Where the robots start, from a file: the thesis' tests put the robots at
/// arbitrary positions (4.2.1), and a match may start from any formation.

#include <string>

#include "petrel/sim/world_spec.h"

namespace petrel::simworld {

/// Reads @p path, JSON lines as `simworld --print-start-poses` writes them
/// (`{"team": "cyan", "robot": 0, "pose": [x, y, theta]}`, the pose in the
/// team's own field frame [m, m, rad]; blank lines and lines starting with `#`
/// are skipped), and sets those robots' start poses in @p spec. Robots the
/// file does not name keep theirs.
/// @throws std::runtime_error naming the file and line for a line that is not
/// such an object, a team @p spec does not have, a robot number outside the
/// team, a pose off the field (the run-off area included) or a robot given
/// twice; @p spec is unchanged then.
void ApplyStartPoses(const std::string& path, sim::WorldSpec* spec);

}  // namespace petrel::simworld
