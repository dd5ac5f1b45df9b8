#include "petrel/comms/team_bus.h"

namespace petrel::comms {

TeamBus::TeamBus(const ParticipantConfig& config)
    : participant_(Participant::Create(config)),
      world_info_out_(participant_->CreateWriter<wisdom::WorldInfo>()),
      commitment_out_(participant_->CreateWriter<wisdom::CommitmentMessage>()),
      net_state_out_(participant_->CreateWriter<wisdom::NetStateMessage>()),
      world_info_in_(participant_->CreateReader<wisdom::WorldInfo>()),
      commitment_in_(participant_->CreateReader<wisdom::CommitmentMessage>()),
      referee_in_(participant_->CreateReader<wisdom::RefereeCommand>()) {}

TeamBus::~TeamBus() = default;

namespace {
wisdom::Time StampOr(wisdom::Time stamp, const ParticipantConfig& config) {
  if (stamp.count() != 0) return stamp;
  const wisdom::Clock& clock =
      config.clock != nullptr ? *config.clock : wisdom::SteadyClock::Instance();
  return clock.Now();
}
}  // namespace

void TeamBus::Publish(wisdom::WorldInfo info) {
  const ParticipantConfig& config = participant_->config();
  info.team = config.team;
  info.robot = config.robot;
  info.sequence = ++world_info_sequence_;
  info.stamp = StampOr(info.stamp, config);
  world_info_out_->Write(info);
}

void TeamBus::Publish(wisdom::CommitmentMessage message) {
  const ParticipantConfig& config = participant_->config();
  message.team = config.team;
  message.sender = config.robot;
  message.sequence = ++commitment_sequence_;
  message.stamp = StampOr(message.stamp, config);
  commitment_out_->Write(message);
}

void TeamBus::Publish(const wisdom::NetStateMessage& state) {
  net_state_out_->Write(state);
}

std::size_t TeamBus::TakeWorldInfo(std::vector<wisdom::WorldInfo>* out) {
  world_info_scratch_.clear();
  world_info_in_->Take(&world_info_scratch_);
  std::size_t n = 0;
  for (auto& info : world_info_scratch_) {
    if (info.robot == participant_->config().robot) continue;  // our own echo
    out->push_back(std::move(info));
    ++n;
  }
  return n;
}

std::size_t TeamBus::TakeCommitments(std::vector<wisdom::CommitmentMessage>* out) {
  commitment_scratch_.clear();
  commitment_in_->Take(&commitment_scratch_);
  const int me = participant_->config().robot;
  std::size_t n = 0;
  for (auto& message : commitment_scratch_) {
    if (message.sender == me || !message.IsFor(me)) continue;
    out->push_back(std::move(message));
    ++n;
  }
  return n;
}

std::size_t TeamBus::TakeRefereeCommands(std::vector<wisdom::RefereeCommand>* out) {
  return referee_in_->Take(out);
}

bool TeamBus::HasUrgent() const {
  return commitment_in_->Pending() > 0 || referee_in_->Pending() > 0;
}

std::uint64_t TeamBus::rejected() const {
  return world_info_in_->rejected() + commitment_in_->rejected() + referee_in_->rejected();
}

void TeamBus::SetWakeup(Wakeup* wakeup) {
  commitment_in_->SetWakeup(wakeup);
  referee_in_->SetWakeup(wakeup);
}

}  // namespace petrel::comms
