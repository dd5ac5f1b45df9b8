#pragma once
/// @file
/// TeamChannel: the team's network in memory, for the scenarios (DDS is the
/// multi-process tests' business). Every WorldInfo and commitment message a
/// robot publishes reaches each teammate after a latency, unless the seeded
/// loss drops that delivery; a filter can cut chosen links. Like the DDS
/// topics, commitment messages go to the whole team and wisdom keeps those
/// addressed to it.

#include <cstdint>
#include <functional>
#include <vector>

#include "petrel/wisdom/clock.h"
#include "petrel/wisdom/commitment_message.h"
#include "petrel/wisdom/world_info.h"

namespace petrel::scenarios {

struct ChannelParams {
  double world_info_loss = 0.0;  ///< probability a WorldInfo delivery is lost, [0, 1]
  double commitment_loss = 0.0;  ///< the same for a commitment message
  wisdom::Duration latency = wisdom::Seconds(0.01);
  std::uint64_t seed = 1;
};

/// One delivery to one robot.
struct Envelope {
  wisdom::Time due{0};
  int sender = 0;
  int receiver = 0;
  bool is_world_info = true;
  wisdom::WorldInfo world_info;
  wisdom::CommitmentMessage commitment;
};

class TeamChannel {
 public:
  TeamChannel(ChannelParams params, std::vector<int> robots);

  /// Returns true to drop the delivery (on top of the random loss).
  using Filter = std::function<bool(const Envelope&)>;
  void set_filter(Filter filter) { filter_ = std::move(filter); }

  void Publish(const wisdom::WorldInfo& info, wisdom::Time now);
  void Publish(const wisdom::CommitmentMessage& message, wisdom::Time now);
  /// The deliveries to @p robot due at @p now, in publishing order.
  std::vector<Envelope> Take(int robot, wisdom::Time now);

  struct Counts {
    int sent = 0;       ///< deliveries attempted (one per receiver)
    int dropped = 0;    ///< lost by the random loss or the filter
    int delivered = 0;  ///< taken by a receiver
  };
  const Counts& world_info_counts() const { return world_info_; }
  const Counts& commitment_counts() const { return commitment_; }

 private:
  /// Uniform in [0, 1) from the seeded generator (splitmix64: the same numbers
  /// on every platform, unlike std:: distributions).
  double Uniform();
  void Send(Envelope e, double loss, Counts* counts);

  ChannelParams params_;
  std::vector<int> robots_;
  std::uint64_t state_;
  Filter filter_;
  std::vector<Envelope> queue_;
  Counts world_info_, commitment_;
};

}  // namespace petrel::scenarios
