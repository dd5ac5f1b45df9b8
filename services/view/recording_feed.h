#pragma once
/// @file
/// The recording feed: petrel-view on an MCAP file. Reads the recording's
/// WorldInfo, NetState, RefereeCommand and GroundTruth channels once (world
/// info and ground truth thinned to `rate_hz` per robot), then plays them to
/// each client on its own clock: play, pause, speed, seek. A seek sends
/// {"type": "reset"} and then the present at the new time: every referee
/// command up to it and the newest sample of every robot and topic.

#include <condition_variable>
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <string_view>
#include <vector>

#include "feed.h"

namespace petrel::view {

/// The JSON of a sample of the DDS topic @p dds_topic (e.g. "petrel/WorldInfo")
/// from its CDR bytes. @throws std::exception if the bytes do not decode.
using CdrToJson = std::function<nlohmann::json(std::string_view dds_topic, const std::uint8_t* cdr,
                                               std::size_t size)>;

class RecordingFeed : public Feed {
 public:
  /// Reads @p path. Channels encoded "json" are parsed as JSON; "cdr" ones
  /// through @p cdr_to_json (services::SampleJsonFromCdr; nullable: then a
  /// recording with CDR channels is refused).
  /// @throws std::runtime_error naming the file and what is wrong (not MCAP,
  /// corrupt, no channel of the four topics, a sample that does not decode).
  RecordingFeed(const std::string& path, CdrToJson cdr_to_json, double rate_hz);
  ~RecordingFeed() override;

  std::unique_ptr<FeedSubscription> Subscribe(SendFn send) override;
  void Stop() override;

  /// Samples kept after thinning.
  std::size_t size() const { return samples_.size(); }

 private:
  class Player;
  struct Sample {
    std::int64_t t_ns;
    std::string key;  ///< SampleKey
    bool referee;
    std::shared_ptr<const std::string> text;
  };

  std::string path_;
  std::int64_t start_ns_ = 0;
  std::int64_t end_ns_ = 0;
  std::vector<Sample> samples_;  ///< in log-time order
  std::mutex mutex_;
  bool stopped_ = false;
};

}  // namespace petrel::view
