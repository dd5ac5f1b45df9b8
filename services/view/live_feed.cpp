#include "live_feed.h"

#include <stdexcept>

#include "petrel/services/message_json.h"

namespace petrel::view {
namespace {

std::int64_t NowNs() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::system_clock::now().time_since_epoch())
      .count();
}

}  // namespace

class LiveFeed::Subscription : public FeedSubscription {
 public:
  Subscription(LiveFeed* feed, int id) : feed_(feed), id_(id) {}
  ~Subscription() override { feed_->Unsubscribe(id_); }
  void OnControl(const nlohmann::json& message) override {
    const std::string type = message.at("type").get<std::string>();
    if (type == "play" || type == "pause" || type == "seek" || type == "speed") {
      throw std::invalid_argument("'" + type + "' needs a recording (petrel-view --mcap); " +
                                  "this view is live");
    }
    throw std::invalid_argument("unknown message type '" + type +
                                "' (expected play, pause, seek or speed)");
  }

 private:
  LiveFeed* feed_;
  int id_;
};

LiveFeed::LiveFeed(const LiveFeedOptions& options) : options_(options) {
  if (!(options.rate_hz > 0.0)) {
    throw std::invalid_argument("--rate: must be above 0 (got " + std::to_string(options.rate_hz) +
                                ")");
  }
  participant_ =
      comms::Participant::Create(services::ToParticipantConfig(options.bus, "petrel-view"));
  // Team topics of every team: the partition "petrel/team/*" matches each
  // team's "petrel/team/<team>" (DDS partition names match as wildcards).
  comms::EndpointOptions every_team;
  every_team.team = "*";
  auto listen = [this](auto sample, const comms::EndpointOptions& endpoint, bool throttled) {
    using T = decltype(sample);
    std::shared_ptr<comms::Reader<T>> reader = participant_->CreateReader<T>(endpoint);
    const char* name = comms::GetTopicInfo(comms::TopicOf<T>::kId).short_name;
    reader->SetListener(
        [this, name, throttled](const T& s) { OnSample(name, nlohmann::json(s), throttled); });
    readers_.push_back(reader);
  };
  listen(wisdom::WorldInfo{}, every_team, true);
  listen(wisdom::NetStateMessage{}, every_team, false);  // each change, at most 5 Hz a robot
  listen(wisdom::RefereeCommand{}, comms::EndpointOptions{}, false);
  listen(comms::GroundTruth{}, comms::EndpointOptions{}, true);
  flusher_ = std::thread([this] { FlushLoop(); });
}

LiveFeed::~LiveFeed() {
  Stop();
}

void LiveFeed::Stop() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (stopped_) return;
    stopped_ = true;
    clients_.clear();
  }
  stop_cv_.notify_all();
  readers_.clear();  // no listener runs after this
  if (flusher_.joinable()) flusher_.join();
}

std::unique_ptr<FeedSubscription> LiveFeed::Subscribe(SendFn send) {
  std::lock_guard<std::mutex> lock(mutex_);
  const int id = next_client_++;
  send(ControlMessage("hello", {{"mode", "live"}, {"domain", options_.bus.domain}}));
  for (const auto& text : referee_history_) send(text);
  for (const auto& [key, latest] : latest_) {
    if (latest.text) send(latest.text);
  }
  if (!stopped_) clients_.emplace(id, std::move(send));
  return std::make_unique<Subscription>(this, id);
}

void LiveFeed::Unsubscribe(int id) {
  std::lock_guard<std::mutex> lock(mutex_);
  clients_.erase(id);
}

void LiveFeed::OnSample(const char* topic, nlohmann::json sample, bool throttled) {
  const std::string key = SampleKey(topic, sample);
  auto text = SampleMessage(topic, NowNs(), sample);
  std::lock_guard<std::mutex> lock(mutex_);
  if (stopped_) return;
  if (std::string_view(topic) == comms::GetTopicInfo(comms::TopicId::kRefereeCommand).short_name) {
    referee_history_.push_back(text);
    SendToAll(text);
    return;
  }
  Latest& latest = latest_[key];
  latest.text = text;
  latest.dirty = throttled;
  if (!throttled) SendToAll(text);
}

void LiveFeed::SendToAll(const std::shared_ptr<const std::string>& text) {
  for (auto& [id, send] : clients_) send(text);
}

void LiveFeed::FlushLoop() {
  const auto period = std::chrono::duration_cast<std::chrono::steady_clock::duration>(
      std::chrono::duration<double>(1.0 / options_.rate_hz));
  auto next = std::chrono::steady_clock::now() + period;
  std::unique_lock<std::mutex> lock(mutex_);
  while (!stop_cv_.wait_until(lock, next, [this] { return stopped_; })) {
    next += period;
    for (auto& [key, latest] : latest_) {
      if (!latest.dirty) continue;
      latest.dirty = false;
      SendToAll(latest.text);
    }
  }
}

}  // namespace petrel::view
