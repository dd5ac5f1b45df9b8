#pragma once
// A referee script: the commands of a game, one per line, at times from the
// start. For demos and tests without a real referee box.
//
//   # seconds  COMMAND     [target team]  [robot]
//   0.0        STOP
//   0.5        KICKOFF     cyan
//   2.0        START
//   9.5        FREEKICK    magenta
//   12         SUBSTITUTION cyan 3
//   20         CORNER      cyan  ball=8.5,5.5
//
// ball=X,Y (anywhere after the command): the referee has the simulator put
// the ball there, at rest, with this command (world frame, metres; a
// simulated match only: BallPlacement).

#include <optional>
#include <string>
#include <vector>

#include "petrel/wisdom/geometry.h"
#include "petrel/wisdom/referee_command.h"

namespace petrel::services {

struct ScriptedCommand {
  double at_s = 0.0;  ///< seconds from the start of the script
  wisdom::RefereeCommand command;
  int line = 0;                         ///< where it was written
  std::optional<wisdom::Vec2> ball_at;  ///< ball=X,Y: where the ball is put with it
};

/// Parses @p text (from @p file, for messages). Times must not decrease.
/// @throws std::invalid_argument "file:line: error: what (expected ...)".
std::vector<ScriptedCommand> ParseRefereeScript(const std::string& text, const std::string& file);
/// Reads and parses @p file. @throws std::invalid_argument as above, or if unreadable.
std::vector<ScriptedCommand> LoadRefereeScript(const std::string& file);

}  // namespace petrel::services
