#pragma once
/// @file
/// RefereeCommand: what the MSL referee box sends (RoboCup-MSL/RefBox, the 2015
/// protocol with JSON), as the team bus carries it.

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "petrel/wisdom/clock.h"

namespace petrel::wisdom {

/// Every command of the MSL referee box, in the box's own names.
enum class RefereeCommandKind : std::uint8_t {
  kStop,
  kStart,
  kWelcome,
  kReset,
  kTestModeOn,
  kTestModeOff,
  kYellowCard,
  kRedCard,
  kDoubleYellow,
  kFirstHalf,
  kSecondHalf,
  kFirstHalfOvertime,
  kSecondHalfOvertime,
  kHalfTime,
  kEndPart,
  kEndGame,
  kGameOver,
  kPark,
  kGoal,
  kSubGoal,
  kKickoff,
  kFreeKick,
  kGoalKick,
  kThrowIn,
  kCorner,
  kPenalty,
  kDropBall,
  kRepair,
  kRepairEnd,
  kSubstitution,
  kIsAlive,
};
/// Number of commands above.
inline constexpr int kNumRefereeCommands = 31;

/// The box's name of @p kind, e.g. "DROP_BALL".
const char* RefereeCommandName(RefereeCommandKind kind);
/// The command named @p name (the box's spelling, e.g. "FREEKICK"); nullopt if unknown.
std::optional<RefereeCommandKind> ParseRefereeCommand(std::string_view name);
/// True for the commands whose robotID names a robot (IS_ALIVE, SUBSTITUTION,
/// the cards, REPAIR); the box's robotID of the others means nothing.
bool RefereeCommandNamesRobot(RefereeCommandKind kind);

/// Whom a command is for, as seen by one team.
enum class RefereeTarget : std::uint8_t { kBoth, kOurs, kTheirs };

/// One referee command.
struct RefereeCommand {
  RefereeCommandKind command = RefereeCommandKind::kStop;
  std::string target_team;     ///< team the command is for; empty for both teams
  int robot = -1;              ///< robot the command names (IS_ALIVE, SUBSTITUTION, cards), or -1
  std::uint64_t sequence = 0;  ///< incremented by the box for every command
  Time stamp{0};               ///< box's clock when sent

  /// Whom the command is for, seen from team @p our_team.
  RefereeTarget TargetFor(std::string_view our_team) const {
    if (target_team.empty()) return RefereeTarget::kBoth;
    return target_team == our_team ? RefereeTarget::kOurs : RefereeTarget::kTheirs;
  }
  friend bool operator==(const RefereeCommand& a, const RefereeCommand& b) {
    return a.command == b.command && a.target_team == b.target_team && a.robot == b.robot &&
           a.sequence == b.sequence && a.stamp == b.stamp;
  }
  friend bool operator!=(const RefereeCommand& a, const RefereeCommand& b) { return !(a == b); }
};

}  // namespace petrel::wisdom
