#pragma once
/// @file
/// Where petrel-view's samples come from: a feed hands every connected client
/// its stream of messages (the live bus, or a recording played back), and
/// takes the client's control messages (play, pause, seek, speed).

#include <cstdint>
#include <functional>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>

namespace petrel::view {

/// Sends one text message to a client. Called from any thread; never blocks;
/// harmless after the client is gone.
using SendFn = std::function<void(std::shared_ptr<const std::string> text)>;

/// One client's stream of a feed. Destroying it stops the stream.
class FeedSubscription {
 public:
  virtual ~FeedSubscription() = default;
  /// Handles a control message from the client (a JSON object with "type").
  /// @throws std::invalid_argument naming what is wrong with @p message.
  virtual void OnControl(const nlohmann::json& message) = 0;
};

/// A source of samples for clients.
class Feed {
 public:
  virtual ~Feed() = default;
  /// Starts a client's stream: first a "hello" message, then what the client
  /// needs to draw the present at once, then every new message.
  virtual std::unique_ptr<FeedSubscription> Subscribe(SendFn send) = 0;
  /// Stops sending to every client (before the clients' transport goes away).
  virtual void Stop() = 0;
};

/// A sample as the page receives it: {"topic": short name, "t_ns": time,
/// "sample": the message's JSON}.
std::shared_ptr<const std::string> SampleMessage(std::string_view topic, std::int64_t t_ns,
                                                 const nlohmann::json& sample);

/// A control message {"type": @p type, ...@p fields} as text.
std::shared_ptr<const std::string> ControlMessage(std::string_view type,
                                                  nlohmann::json fields = nlohmann::json::object());

/// The key a sample is throttled and remembered by: topic plus the sample's
/// team and robot when it has them ("world_info/cyan/2", "ground_truth").
std::string SampleKey(std::string_view topic, const nlohmann::json& sample);

}  // namespace petrel::view
