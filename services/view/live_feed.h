#pragma once
/// @file
/// The live feed: petrel-view on the bus. Hears WorldInfo (and NetState) of
/// every team, the referee's commands and the simulator's ground truth, and
/// sends each client the newest sample of every robot and topic at most
/// `rate_hz` times a second (the referee's commands and NetState all).

#include <chrono>
#include <condition_variable>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "feed.h"
#include "petrel/comms/participant.h"
#include "petrel/services/bus_options.h"

namespace petrel::view {

struct LiveFeedOptions {
  services::BusOptions bus;
  double rate_hz = 20.0;  ///< most samples a second per robot and topic (world info, truth)
};

class LiveFeed : public Feed {
 public:
  /// Joins the domain of @p options.bus. @throws comms::CommsError if DDS
  /// refuses, std::invalid_argument for bad options (naming them).
  explicit LiveFeed(const LiveFeedOptions& options);
  ~LiveFeed() override;

  std::unique_ptr<FeedSubscription> Subscribe(SendFn send) override;
  void Stop() override;

 private:
  class Subscription;
  struct Latest {
    std::shared_ptr<const std::string> text;
    bool dirty = false;
  };

  // Called on DDS threads with a received sample's JSON.
  void OnSample(const char* topic, nlohmann::json sample, bool throttled);
  void Unsubscribe(int id);
  void SendToAll(const std::shared_ptr<const std::string>& text);
  void FlushLoop();

  const LiveFeedOptions options_;
  std::mutex mutex_;
  std::condition_variable stop_cv_;
  bool stopped_ = false;
  int next_client_ = 0;
  std::map<int, SendFn> clients_;
  std::map<std::string, Latest> latest_;  ///< by SampleKey
  std::vector<std::shared_ptr<const std::string>> referee_history_;
  std::unique_ptr<comms::Participant> participant_;
  std::vector<std::shared_ptr<void>> readers_;
  std::thread flusher_;
};

}  // namespace petrel::view
