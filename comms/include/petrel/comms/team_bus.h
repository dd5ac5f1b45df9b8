#pragma once
/// @file
/// TeamBus: what a robot's decision services need from the bus, in one object:
/// the DDS wisdom::TeamChannel. It publishes the robot's WorldInfo and
/// commitment messages, stamped with the robot's identity, sequence numbers and
/// clock, and hands over teammates' messages and the referee's commands (never
/// the robot's own echo).

#include <memory>
#include <vector>

#include "petrel/comms/participant.h"
#include "petrel/comms/wakeup.h"
#include "petrel/wisdom/team_channel.h"

namespace petrel::comms {

class TeamBus final : public wisdom::TeamChannel {
 public:
  /// Creates a participant from @p config and the team's endpoints on it.
  /// @throws CommsError as Participant::Create does.
  explicit TeamBus(const ParticipantConfig& config);
  ~TeamBus() override;
  TeamBus(const TeamBus&) = delete;
  TeamBus& operator=(const TeamBus&) = delete;

  /// Publishes @p info after setting team, robot, the next sequence number and,
  /// if it is zero, the stamp (the participant's clock).
  void Publish(wisdom::WorldInfo info) override;
  /// Publishes @p message after setting team, sender, sequence and stamp as above.
  void Publish(wisdom::CommitmentMessage message) override;
  /// Publishes @p state as it is (the robot sets its identity and stamp).
  void Publish(const wisdom::NetStateMessage& state) override;

  /// Moves teammates' WorldInfo received since the last call to @p out.
  std::size_t TakeWorldInfo(std::vector<wisdom::WorldInfo>* out) override;
  /// Moves commitment messages from teammates addressed to this robot (or to
  /// all) received since the last call to @p out.
  std::size_t TakeCommitments(std::vector<wisdom::CommitmentMessage>* out) override;
  /// Moves referee commands received since the last call to @p out.
  std::size_t TakeRefereeCommands(std::vector<wisdom::RefereeCommand>* out) override;

  /// Raises @p wakeup whenever a commitment message or a referee command
  /// arrives (not WorldInfo: teammates' states are taken at the next periodic
  /// tick). Nullable. @pre @p wakeup outlives its use here.
  void SetWakeup(Wakeup* wakeup);
  /// A commitment message or a referee command is due and not taken yet.
  bool HasUrgent() const;

  /// Samples the bus's readers dropped on arrival (Reader::rejected(), summed).
  std::uint64_t rejected() const;

  Participant& participant() { return *participant_; }
  Reader<wisdom::WorldInfo>& world_info_reader() { return *world_info_in_; }
  Reader<wisdom::CommitmentMessage>& commitment_reader() { return *commitment_in_; }
  Reader<wisdom::RefereeCommand>& referee_reader() { return *referee_in_; }
  Writer<wisdom::WorldInfo>& world_info_writer() { return *world_info_out_; }
  Writer<wisdom::CommitmentMessage>& commitment_writer() { return *commitment_out_; }

 private:
  std::unique_ptr<Participant> participant_;
  std::unique_ptr<Writer<wisdom::WorldInfo>> world_info_out_;
  std::unique_ptr<Writer<wisdom::CommitmentMessage>> commitment_out_;
  std::unique_ptr<Writer<wisdom::NetStateMessage>> net_state_out_;
  std::unique_ptr<Reader<wisdom::WorldInfo>> world_info_in_;
  std::unique_ptr<Reader<wisdom::CommitmentMessage>> commitment_in_;
  std::unique_ptr<Reader<wisdom::RefereeCommand>> referee_in_;
  std::uint64_t world_info_sequence_ = 0;
  std::uint64_t commitment_sequence_ = 0;
  std::vector<wisdom::WorldInfo> world_info_scratch_;
  std::vector<wisdom::CommitmentMessage> commitment_scratch_;
};

}  // namespace petrel::comms
