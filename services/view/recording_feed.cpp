#include "recording_feed.h"

#include <algorithm>
#include <chrono>
#include <map>
#include <set>
#include <stdexcept>
#include <thread>

#include "petrel/comms/topics.h"
#include "petrel/mcap/reader.h"

namespace petrel::view {
namespace {

constexpr auto kPlayerPeriod = std::chrono::milliseconds(50);

}  // namespace

// One client's playback: its own time, speed and play/pause, on a thread.
class RecordingFeed::Player : public FeedSubscription {
 public:
  Player(RecordingFeed* feed, SendFn send) : feed_(feed), send_(std::move(send)) {
    t_ns_ = feed_->start_ns_;
    send_(ControlMessage("hello", {{"mode", "recording"},
                                   {"file", feed_->path_},
                                   {"start_ns", feed_->start_ns_},
                                   {"end_ns", feed_->end_ns_},
                                   {"samples", feed_->samples_.size()}}));
    thread_ = std::thread([this] { Run(); });
  }

  ~Player() override {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      quit_ = true;
    }
    cv_.notify_all();
    thread_.join();
  }

  void OnControl(const nlohmann::json& message) override {
    const std::string type = message.at("type").get<std::string>();
    std::lock_guard<std::mutex> lock(mutex_);
    if (type == "play") {
      if (t_ns_ >= feed_->end_ns_) SeekLocked(feed_->start_ns_);
      playing_ = true;
    } else if (type == "pause") {
      playing_ = false;
    } else if (type == "seek") {
      const auto t = message.find("t_ns");
      if (t == message.end() || !t->is_number_integer()) {
        throw std::invalid_argument("seek: \"t_ns\" must be an integer time in ns");
      }
      SeekLocked(std::clamp(t->get<std::int64_t>(), feed_->start_ns_, feed_->end_ns_));
    } else if (type == "speed") {
      const auto v = message.find("value");
      if (v == message.end() || !v->is_number() || !(v->get<double>() > 0.0) ||
          v->get<double>() > 1000.0) {
        throw std::invalid_argument("speed: \"value\" must be a number in (0, 1000]");
      }
      speed_ = v->get<double>();
    } else {
      throw std::invalid_argument("unknown message type '" + type +
                                  "' (expected play, pause, seek or speed)");
    }
    cv_.notify_all();
  }

 private:
  void SeekLocked(std::int64_t t_ns) {
    t_ns_ = t_ns;
    seek_pending_ = true;
  }

  // The index of the first sample after @p t_ns.
  std::size_t After(std::int64_t t_ns) const {
    const auto& s = feed_->samples_;
    return static_cast<std::size_t>(
        std::upper_bound(s.begin(), s.end(), t_ns,
                         [](std::int64_t t, const Sample& x) { return t < x.t_ns; }) -
        s.begin());
  }

  // Sends the present at samples_[0, end): every referee command, then the
  // newest sample of every key.
  void SendPresent(std::size_t end) {
    const auto& s = feed_->samples_;
    std::map<std::string, std::size_t> newest;
    for (std::size_t i = 0; i < end; ++i) {
      if (s[i].referee) {
        send_(s[i].text);
      } else {
        newest[s[i].key] = i;
      }
    }
    std::vector<std::size_t> order;
    for (const auto& [key, i] : newest) order.push_back(i);
    std::sort(order.begin(), order.end());
    for (const std::size_t i : order) send_(s[i].text);
  }

  void Run() {
    std::unique_lock<std::mutex> lock(mutex_);
    auto last = std::chrono::steady_clock::now();
    while (!quit_) {
      {
        std::lock_guard<std::mutex> feed_lock(feed_->mutex_);
        if (feed_->stopped_) return;
      }
      const auto now = std::chrono::steady_clock::now();
      if (seek_pending_) {
        seek_pending_ = false;
        send_(ControlMessage("reset"));
        next_ = After(t_ns_);
        SendPresent(next_);
      } else if (playing_) {
        t_ns_ += static_cast<std::int64_t>(
            std::chrono::duration<double, std::nano>(now - last).count() * speed_);
        if (t_ns_ >= feed_->end_ns_) {
          t_ns_ = feed_->end_ns_;
          playing_ = false;
        }
        const std::size_t until = After(t_ns_);
        for (; next_ < until; ++next_) send_(feed_->samples_[next_].text);
      }
      last = now;
      send_(ControlMessage("time", {{"t_ns", t_ns_}, {"playing", playing_}, {"speed", speed_}}));
      cv_.wait_for(lock, kPlayerPeriod, [this] { return quit_ || seek_pending_; });
    }
  }

  RecordingFeed* feed_;
  SendFn send_;
  std::mutex mutex_;
  std::condition_variable cv_;
  bool quit_ = false;
  bool playing_ = true;
  bool seek_pending_ = true;
  double speed_ = 1.0;
  std::int64_t t_ns_ = 0;
  std::size_t next_ = 0;  ///< the next sample to send while playing
  std::thread thread_;
};

RecordingFeed::RecordingFeed(const std::string& path, CdrToJson cdr_to_json, double rate_hz)
    : path_(path) {
  if (!(rate_hz > 0.0)) throw std::invalid_argument("--rate: must be above 0");
  std::unique_ptr<mcap::Reader> reader;
  try {
    reader = mcap::Reader::Open(path);
  } catch (const std::exception& e) {
    throw std::runtime_error("--mcap " + path + ": " + e.what());
  }
  struct Wanted {
    const comms::TopicInfo* topic;
    bool throttled;
    bool json;
  };
  std::map<std::uint16_t, Wanted> wanted;
  std::set<std::uint16_t> ids;
  for (const auto& [id, channel] : reader->channels()) {
    // petrel-record names a channel "<partition>/<Topic>" and keeps the DDS
    // topic in its metadata; other files may name the DDS topic itself.
    const auto dds_topic = channel.metadata.find("dds_topic");
    const std::string& name =
        dds_topic != channel.metadata.end() ? dds_topic->second : channel.topic;
    const comms::TopicInfo* topic = nullptr;
    for (const auto& t : comms::AllTopics()) {
      if (name == t.name || name == t.short_name) topic = &t;
    }
    if (topic == nullptr) continue;
    const comms::TopicId tid = topic->id;
    if (tid != comms::TopicId::kWorldInfo && tid != comms::TopicId::kNetState &&
        tid != comms::TopicId::kRefereeCommand && tid != comms::TopicId::kGroundTruth) {
      continue;
    }
    const bool json = channel.message_encoding == "json";
    if (!json && channel.message_encoding != "cdr") {
      throw std::runtime_error("--mcap " + path + ": channel " + channel.topic + " is encoded '" +
                               channel.message_encoding + "' (expected cdr or json)");
    }
    if (!json && !cdr_to_json) {
      throw std::runtime_error("--mcap " + path + ": channel " + channel.topic +
                               " is CDR, and this build of petrel-view cannot decode CDR");
    }
    const bool throttled = tid == comms::TopicId::kWorldInfo || tid == comms::TopicId::kGroundTruth;
    wanted.emplace(id, Wanted{topic, throttled, json});
    ids.insert(id);
  }
  if (ids.empty()) {
    throw std::runtime_error("--mcap " + path +
                             ": no channel of world_info, net_state, referee or ground_truth");
  }
  const auto period_ns = static_cast<std::int64_t>(1e9 / rate_hz);
  std::map<std::string, std::int64_t> last_kept;
  reader->ForEach(
      [&](const mcap::Message& m) {
        const Wanted& w = wanted.at(m.channel_id);
        nlohmann::json sample;
        try {
          sample = w.json ? nlohmann::json::parse(m.data.begin(), m.data.end())
                          : cdr_to_json(w.topic->name, m.data.data(), m.data.size());
        } catch (const std::exception& e) {
          throw std::runtime_error("--mcap " + path + ": a " + w.topic->short_name +
                                   " message at log time " + std::to_string(m.log_time) +
                                   " ns does not decode: " + e.what());
        }
        const auto t = static_cast<std::int64_t>(m.log_time);
        std::string key = SampleKey(w.topic->short_name, sample);
        if (w.throttled) {
          const auto it = last_kept.find(key);
          if (it != last_kept.end() && t - it->second < period_ns) return true;
          last_kept[key] = t;
        }
        samples_.push_back({t, std::move(key), w.topic->id == comms::TopicId::kRefereeCommand,
                            SampleMessage(w.topic->short_name, t, sample)});
        return true;
      },
      0, UINT64_MAX, &ids);
  const mcap::Reader::Info info = reader->info();
  start_ns_ = static_cast<std::int64_t>(info.start_time);
  end_ns_ = static_cast<std::int64_t>(info.end_time);
  if (!samples_.empty()) {
    start_ns_ = std::min(start_ns_, samples_.front().t_ns);
    end_ns_ = std::max(end_ns_, samples_.back().t_ns);
  }
}

RecordingFeed::~RecordingFeed() {
  Stop();
}

void RecordingFeed::Stop() {
  std::lock_guard<std::mutex> lock(mutex_);
  stopped_ = true;
}

std::unique_ptr<FeedSubscription> RecordingFeed::Subscribe(SendFn send) {
  return std::make_unique<Player>(this, std::move(send));
}

}  // namespace petrel::view
