#include "team_channel.h"

#include <algorithm>

namespace petrel::scenarios {

TeamChannel::TeamChannel(ChannelParams params, std::vector<int> robots)
    : params_(params), robots_(std::move(robots)), state_(params.seed) {}

double TeamChannel::Uniform() {
  std::uint64_t z = (state_ += 0x9E3779B97F4A7C15ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  z ^= z >> 31;
  return static_cast<double>(z >> 11) * 0x1.0p-53;
}

void TeamChannel::Send(Envelope e, double loss, Counts* counts) {
  for (int r : robots_) {
    if (r == e.sender) continue;
    e.receiver = r;
    ++counts->sent;
    const bool lost = Uniform() < loss;  // drawn for every delivery: the sequence stays aligned
    if (lost || (filter_ && filter_(e))) {
      ++counts->dropped;
      continue;
    }
    queue_.push_back(e);
  }
}

void TeamChannel::Publish(const wisdom::WorldInfo& info, wisdom::Time now) {
  Envelope e;
  e.due = now + params_.latency;
  e.sender = info.robot;
  e.is_world_info = true;
  e.world_info = info;
  Send(std::move(e), params_.world_info_loss, &world_info_);
}

void TeamChannel::Publish(const wisdom::CommitmentMessage& message, wisdom::Time now) {
  Envelope e;
  e.due = now + params_.latency;
  e.sender = message.sender;
  e.is_world_info = false;
  e.commitment = message;
  Send(std::move(e), params_.commitment_loss, &commitment_);
}

std::vector<Envelope> TeamChannel::Take(int robot, wisdom::Time now) {
  std::vector<Envelope> out;
  auto keep = std::stable_partition(queue_.begin(), queue_.end(), [&](const Envelope& e) {
    return !(e.receiver == robot && e.due <= now);
  });
  out.assign(std::make_move_iterator(keep), std::make_move_iterator(queue_.end()));
  queue_.erase(keep, queue_.end());
  for (const Envelope& e : out) ++(e.is_world_info ? world_info_ : commitment_).delivered;
  return out;
}

}  // namespace petrel::scenarios
