#pragma once
/// @file
/// TeamChannel: what one robot needs of its team's network. The robot
/// publishes its WorldInfo and commitment messages and takes what its
/// teammates and the referee sent. comms::TeamBus implements it over DDS;
/// robot::LocalTeamNetwork in one process (the scenarios, lockstep runs).

#include <cstddef>
#include <vector>

#include "petrel/wisdom/commitment_message.h"
#include "petrel/wisdom/net_state_message.h"
#include "petrel/wisdom/referee_command.h"
#include "petrel/wisdom/world_info.h"

namespace petrel::wisdom {

class TeamChannel {
 public:
  virtual ~TeamChannel() = default;

  /// Sends @p info to the teammates. The channel may stamp it (identity,
  /// sequence, time) where the sender left those unset.
  virtual void Publish(WorldInfo info) = 0;
  /// Sends @p message to the teammates (every teammate hears it; the receivers
  /// keep what is addressed to them, as wisdom::Commitment does).
  virtual void Publish(CommitmentMessage message) = 0;
  /// Sends what the robot's nets are doing, for recordings and views (no
  /// teammate reads it; Take* never returns it).
  virtual void Publish(const NetStateMessage& state) = 0;

  /// Moves the teammates' WorldInfo received since the last call to the end
  /// of @p out (never the robot's own); returns how many.
  virtual std::size_t TakeWorldInfo(std::vector<WorldInfo>* out) = 0;
  /// Moves the teammates' commitment messages received since the last call.
  virtual std::size_t TakeCommitments(std::vector<CommitmentMessage>* out) = 0;
  /// Moves the referee's commands received since the last call.
  virtual std::size_t TakeRefereeCommands(std::vector<RefereeCommand>* out) = 0;
};

}  // namespace petrel::wisdom
