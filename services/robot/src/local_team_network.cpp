#include "petrel/robot/local_team_network.h"

#include <algorithm>

namespace petrel::robot {

class LocalTeamNetwork::Channel final : public wisdom::TeamChannel {
 public:
  Channel(LocalTeamNetwork* network, int robot) : network_(network), robot_(robot) {}

  void Publish(wisdom::WorldInfo info) override {
    Delivery d;
    d.due = network_->clock_->Now() + network_->params_.latency;
    d.sender = robot_;
    d.is_world_info = true;
    d.world_info = std::move(info);
    network_->Send(std::move(d), network_->params_.world_info_loss, &network_->world_info_);
  }
  void Publish(wisdom::CommitmentMessage message) override {
    Delivery d;
    d.due = network_->clock_->Now() + network_->params_.latency;
    d.sender = robot_;
    d.is_world_info = false;
    d.commitment = std::move(message);
    network_->Send(std::move(d), network_->params_.commitment_loss, &network_->commitment_);
  }
  void Publish(const wisdom::NetStateMessage& state) override {
    network_->net_states_[robot_] = state;
    ++network_->net_state_count_;
  }
  std::size_t TakeWorldInfo(std::vector<wisdom::WorldInfo>* out) override {
    std::vector<Delivery>& due = network_->scratch_;
    network_->TakeFor(robot_, true, &due);
    for (Delivery& d : due) out->push_back(std::move(d.world_info));
    return due.size();
  }
  std::size_t TakeCommitments(std::vector<wisdom::CommitmentMessage>* out) override {
    std::vector<Delivery>& due = network_->scratch_;
    network_->TakeFor(robot_, false, &due);
    for (Delivery& d : due) out->push_back(std::move(d.commitment));
    return due.size();
  }
  std::size_t TakeRefereeCommands(std::vector<wisdom::RefereeCommand>* out) override {
    const std::size_t n = referee_.size();
    out->insert(out->end(), referee_.begin(), referee_.end());
    referee_.clear();
    return n;
  }
  void Referee(const wisdom::RefereeCommand& command) { referee_.push_back(command); }

 private:
  LocalTeamNetwork* network_;
  int robot_;
  std::vector<wisdom::RefereeCommand> referee_;
};

LocalTeamNetwork::LocalTeamNetwork(LocalNetworkParams params, const wisdom::Clock* clock)
    : params_(params), clock_(clock), state_(params.seed) {}

LocalTeamNetwork::~LocalTeamNetwork() = default;

wisdom::TeamChannel* LocalTeamNetwork::Endpoint(int robot) {
  std::unique_ptr<Channel>& c = channels_[robot];
  if (!c) c = std::make_unique<Channel>(this, robot);
  return c.get();
}

void LocalTeamNetwork::Referee(const wisdom::RefereeCommand& command) {
  for (auto& [robot, channel] : channels_) channel->Referee(command);
}

double LocalTeamNetwork::Uniform() {
  std::uint64_t z = (state_ += 0x9E3779B97F4A7C15ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  z ^= z >> 31;
  return static_cast<double>(z >> 11) * 0x1.0p-53;
}

void LocalTeamNetwork::Send(Delivery d, double loss, Counts* counts) {
  for (const auto& [robot, channel] : channels_) {
    if (robot == d.sender) continue;
    d.receiver = robot;
    ++counts->sent;
    const bool lost = Uniform() < loss;  // drawn for every delivery: the sequence stays aligned
    if (lost || (filter_ && filter_(d))) {
      ++counts->dropped;
      continue;
    }
    queue_.push_back(d);
  }
}

void LocalTeamNetwork::TakeFor(int robot, bool world_info, std::vector<Delivery>* out) {
  out->clear();
  const wisdom::Time now = clock_->Now();
  auto keep = std::stable_partition(queue_.begin(), queue_.end(), [&](const Delivery& d) {
    return !(d.receiver == robot && d.is_world_info == world_info && d.due <= now);
  });
  out->assign(std::make_move_iterator(keep), std::make_move_iterator(queue_.end()));
  queue_.erase(keep, queue_.end());
  (world_info ? world_info_ : commitment_).delivered += static_cast<int>(out->size());
}

}  // namespace petrel::robot
