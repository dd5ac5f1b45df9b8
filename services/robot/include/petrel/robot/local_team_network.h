#pragma once
/// @file
/// LocalTeamNetwork: one team's network inside one process, for the
/// whole-team scenarios and lockstep runs (DDS is the multi-process tests'
/// business). Every robot gets an endpoint, a wisdom::TeamChannel like the
/// comms::TeamBus it stands for: each WorldInfo and commitment message a robot
/// publishes reaches each teammate after a latency, unless the seeded loss
/// drops that delivery; a filter can cut chosen links; the referee's commands
/// reach everybody at once and reliably (the box's TCP link and the reliable
/// referee topic).

#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <vector>

#include "petrel/wisdom/clock.h"
#include "petrel/wisdom/team_channel.h"

namespace petrel::robot {

struct LocalNetworkParams {
  double world_info_loss = 0.0;  ///< probability a WorldInfo delivery is lost, [0, 1]
  double commitment_loss = 0.0;  ///< the same for a commitment message
  wisdom::Duration latency = wisdom::Seconds(0.01);
  std::uint64_t seed = 1;
};

/// One delivery to one robot, as the filter sees it.
struct Delivery {
  wisdom::Time due{0};
  int sender = 0;
  int receiver = 0;
  bool is_world_info = true;
  wisdom::WorldInfo world_info;
  wisdom::CommitmentMessage commitment;
};

class LocalTeamNetwork {
 public:
  /// @param clock the time deliveries are due by; must outlive this.
  LocalTeamNetwork(LocalNetworkParams params, const wisdom::Clock* clock);
  ~LocalTeamNetwork();
  LocalTeamNetwork(const LocalTeamNetwork&) = delete;
  LocalTeamNetwork& operator=(const LocalTeamNetwork&) = delete;

  /// The channel of robot @p robot, made on the first call; valid as long as
  /// the network. Robots that joined hear each other.
  wisdom::TeamChannel* Endpoint(int robot);

  /// The referee: @p command reaches every endpoint now, reliably.
  void Referee(const wisdom::RefereeCommand& command);

  /// Returns true to drop the delivery (on top of the random loss).
  using Filter = std::function<bool(const Delivery&)>;
  void set_filter(Filter filter) { filter_ = std::move(filter); }

  struct Counts {
    int sent = 0;       ///< deliveries attempted (one per receiver)
    int dropped = 0;    ///< lost by the random loss or the filter
    int delivered = 0;  ///< taken by a receiver
  };
  const Counts& world_info_counts() const { return world_info_; }
  const Counts& commitment_counts() const { return commitment_; }
  /// The newest NetStateMessage of each robot (nobody on the team reads
  /// them: what a recorder would have), and how many were published.
  const std::map<int, wisdom::NetStateMessage>& net_states() const { return net_states_; }
  std::uint64_t net_state_count() const { return net_state_count_; }

 private:
  class Channel;
  /// Uniform in [0, 1) from the seeded generator (splitmix64: the same numbers
  /// on every platform, unlike std:: distributions).
  double Uniform();
  void Send(Delivery d, double loss, Counts* counts);
  void TakeFor(int robot, bool world_info, std::vector<Delivery>* out);

  LocalNetworkParams params_;
  const wisdom::Clock* clock_;
  std::uint64_t state_;
  Filter filter_;
  std::map<int, std::unique_ptr<Channel>> channels_;
  std::vector<Delivery> queue_;
  std::vector<Delivery> scratch_;
  Counts world_info_, commitment_;
  std::map<int, wisdom::NetStateMessage> net_states_;
  std::uint64_t net_state_count_ = 0;
};

}  // namespace petrel::robot
