// Typed writers and readers: the generic DDS plumbing, instantiated once for
// every plain message type at the end of this file.
#include <algorithm>
#include <atomic>
#include <condition_variable>
#include <deque>
#include <iostream>
#include <map>
#include <set>

#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/DataWriterListener.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>

#include "conversions.h"
#include "participant_core.h"
#include "petrel/comms/wakeup.h"
#include "qos.h"

namespace petrel::comms {
namespace dds = eprosima::fastdds::dds;
using eprosima::fastrtps::types::ReturnCode_t;

namespace {

// Counts matched endpoints so callers can wait for discovery.
class MatchCounter {
 public:
  void Set(int count) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      count_ = count;
    }
    cv_.notify_all();
  }
  int Get() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return count_;
  }
  bool WaitFor(int count, std::chrono::milliseconds timeout) const {
    std::unique_lock<std::mutex> lock(mutex_);
    return cv_.wait_for(lock, timeout, [&] { return count_ >= count; });
  }

 private:
  mutable std::mutex mutex_;
  mutable std::condition_variable cv_;
  int count_ = 0;
};

// How often the count of a writer's further dropped samples is said.
constexpr std::chrono::seconds kRejectionReportPeriod(10);
// Writers whose drops are told apart; beyond, drops are only counted.
constexpr std::size_t kMaxRejectingWriters = 256;

// Says a dropped sample once per writer and field, then how many more that
// writer had at most every kRejectionReportPeriod (real time: a log's pace, not
// logic). Not thread-safe: the reader's mutex guards it.
class RejectionLog {
 public:
  void Note(const std::string& topic, const eprosima::fastrtps::rtps::GUID_t& guid,
            const internal::Flaw& flaw, std::uint64_t total, std::vector<std::string>* lines) {
    const auto now = std::chrono::steady_clock::now();
    auto it = writers_.find(guid);
    if (it == writers_.end()) {
      if (writers_.size() >= kMaxRejectingWriters) return;
      it = writers_.emplace(guid, Writer{}).first;
    }
    Writer& w = it->second;
    const std::string what = flaw.field + " is " + flaw.value + ", expected " + flaw.expected;
    if (w.said.insert(flaw.field).second) {
      lines->push_back(topic + ": dropped a sample from writer " + internal::GuidText(guid) + ": " +
                       what + " (said once per writer and field; more are counted)");
      w.last_line = now;
      return;
    }
    ++w.unsaid;
    if (now - w.last_line < kRejectionReportPeriod) return;
    lines->push_back(topic + ": dropped " + std::to_string(w.unsaid) +
                     " more samples from writer " + internal::GuidText(guid) +
                     " since it was last said (" + std::to_string(total) +
                     " on this reader in all); the latest: " + what);
    w.unsaid = 0;
    w.last_line = now;
  }

 private:
  struct Writer {
    std::set<std::string> said;  // fields already said
    std::uint64_t unsaid = 0;    // drops since the last line
    std::chrono::steady_clock::time_point last_line;
  };
  std::map<eprosima::fastrtps::rtps::GUID_t, Writer> writers_;
};

void Log(const ParticipantConfig& config, const std::string& line) {
  if (config.log) {
    config.log(line);
  } else {
    std::cerr << config.name << ": " << line << std::endl;
  }
}

}  // namespace

//-------------------------------- Writer --------------------------------

// How long a reliable writer waits for acknowledgments when it is deleted.
const eprosima::fastrtps::Duration_t kFlushTimeout(0, 200'000'000);

template <typename T>
struct Writer<T>::Impl : public dds::DataWriterListener {
  using Wire = typename internal::WireType<T>::Type;

  std::shared_ptr<internal::ParticipantCore> core;
  dds::Publisher* publisher = nullptr;
  dds::DataWriter* writer = nullptr;
  std::string topic_name;
  MatchCounter matched;
  std::mutex write_mutex;  // guards wire
  Wire wire;
  bool best_effort = false;  // set from the writer's final QoS
  std::atomic<std::uint64_t> refused{0};

  void on_publication_matched(dds::DataWriter*,
                              const dds::PublicationMatchedStatus& status) override {
    matched.Set(status.current_count);
  }

  ~Impl() override {
    if (writer == nullptr) return;
    // Give samples still in flight (a last STOPPED message, a final referee
    // command) a moment to be acknowledged, then empty the history before
    // deleting the writer: Fast DDS 2.9.1's heartbeat thread can spin forever
    // when a writer is deleted with changes in its history while a heartbeat
    // goes out (eProsima/Fast-DDS#4076, fixed after 2.9).
    if (writer->get_qos().reliability().kind == dds::RELIABLE_RELIABILITY_QOS) {
      writer->wait_for_acknowledgments(kFlushTimeout);
    }
    std::size_t removed = 0;
    writer->clear_history(&removed);
    std::lock_guard<std::mutex> lock(core->mutex());
    publisher->delete_datawriter(writer);
  }
};

template <typename T>
Writer<T>::Writer(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
template <typename T>
Writer<T>::~Writer() = default;

template <typename T>
std::uint64_t Writer<T>::refused() const {
  return impl_->refused.load(std::memory_order_relaxed);
}

template <typename T>
bool Writer<T>::Write(const T& sample) {
  std::lock_guard<std::mutex> lock(impl_->write_mutex);
  internal::ToIdl(sample, &impl_->wire);
  if (impl_->writer->write(&impl_->wire) != true) {
    if (impl_->best_effort) {
      impl_->refused.fetch_add(1, std::memory_order_relaxed);
      return false;
    }
    throw CommsError("Fast DDS refused a sample on " + impl_->topic_name);
  }
  return true;
}

template <typename T>
int Writer<T>::matched_readers() const {
  return impl_->matched.Get();
}

template <typename T>
bool Writer<T>::WaitForReaders(int count, std::chrono::milliseconds timeout) const {
  return impl_->matched.WaitFor(count, timeout);
}

template <typename T>
const std::string& Writer<T>::topic_name() const {
  return impl_->topic_name;
}

//-------------------------------- Reader --------------------------------

template <typename T>
struct Reader<T>::Impl : public dds::DataReaderListener {
  using Wire = typename internal::WireType<T>::Type;

  std::shared_ptr<internal::ParticipantCore> core;
  dds::Subscriber* subscriber = nullptr;
  dds::DataReader* reader = nullptr;
  std::string topic_name;
  /// The topic's writers share this participant's clock (the team's topics:
  /// a simulated team all on the world's): its stamps are checked against it.
  /// The referee's commands are stamped by the bridge's own clock, the
  /// devices' and the simulator's by the world: not checked.
  bool stamps_on_our_clock = false;
  wisdom::Duration delay{0};
  std::unique_ptr<LossDecider> loss;
  MatchCounter matched;

  // Guards everything below; held by the DDS thread while it converts and
  // queues, and by the application while it takes.
  mutable std::mutex mutex;
  std::condition_variable cv;
  std::deque<std::pair<wisdom::Time, T>> queue;  // (due time, sample), due times ascending
  std::function<void(const T&)> listener;
  Wakeup* wakeup = nullptr;
  ReaderStats stats;
  Wire wire;
  T scratch;  // the listener's sample
  T sample;   // the queue's next sample, checked before it is queued
  RejectionLog rejections;

  void on_data_available(dds::DataReader* r) override {
    dds::SampleInfo info;
    std::vector<std::string> lines;
    std::unique_lock<std::mutex> lock(mutex);
    const internal::ReceiveLimits limits = Limits();
    for (;;) {
      internal::LastWireFlaw().reset();
      if (r->take_next_sample(&wire, &info) != ReturnCode_t::RETCODE_OK) break;
      if (!info.valid_data) continue;
      ++stats.received;
      if (loss && loss->Drop()) {
        ++stats.dropped;
        continue;
      }
      // Converted into a reused object: no allocation once its strings and
      // vectors have grown to the sizes the topic uses.
      T& out = listener ? scratch : sample;
      std::optional<internal::Flaw> flaw = std::move(internal::LastWireFlaw());
      if (!flaw) flaw = internal::FromIdl(wire, limits, &out);
      if (flaw) {
        ++stats.rejected;
        rejections.Note(topic_name, info.sample_identity.writer_guid(), *flaw, stats.rejected,
                        &lines);
        continue;
      }
      if (listener) {
        ++stats.delivered;
        listener(scratch);
        continue;
      }
      if (queue.size() >= kQueueCapacity) {
        queue.pop_front();
        ++stats.overflowed;
      }
      queue.emplace_back(core->clock().Now() + delay, std::move(sample));
    }
    Wakeup* ring = wakeup;
    lock.unlock();
    for (const std::string& line : lines) Log(core->config(), line);
    // Wakes WaitForData and WaitForReceived alike.
    cv.notify_all();
    if (ring != nullptr) ring->Notify();
  }

  void on_subscription_matched(dds::DataReader*,
                               const dds::SubscriptionMatchedStatus& status) override {
    matched.Set(status.current_count);
  }

  void on_requested_deadline_missed(dds::DataReader*,
                                    const dds::RequestedDeadlineMissedStatus&) override {
    std::lock_guard<std::mutex> lock(mutex);
    ++stats.deadline_missed;
  }

  internal::ReceiveLimits Limits() const {
    const ParticipantConfig& config = core->config();
    internal::ReceiveLimits limits;
    limits.team = config.team;
    limits.team_size = config.team_size;
    // A clock at zero has not started (a simulated robot before the world's
    // first tick): there is nothing yet to be ahead of.
    const wisdom::Time now = core->clock().Now();
    if (stamps_on_our_clock && config.max_stamp_lead.count() > 0 && now.count() != 0) {
      limits.latest_stamp = now + config.max_stamp_lead;
    }
    return limits;
  }

  // @pre mutex is held.
  bool FrontDue() const { return !queue.empty() && queue.front().first <= core->clock().Now(); }

  ~Impl() override {
    if (reader != nullptr) {
      std::lock_guard<std::mutex> lock(core->mutex());
      subscriber->delete_datareader(reader);
    }
  }
};

template <typename T>
Reader<T>::Reader(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
template <typename T>
Reader<T>::~Reader() = default;

template <typename T>
std::size_t Reader<T>::Take(std::vector<T>* out) {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  std::size_t n = 0;
  while (impl_->FrontDue()) {
    out->push_back(std::move(impl_->queue.front().second));
    impl_->queue.pop_front();
    ++n;
  }
  impl_->stats.delivered += n;
  return n;
}

template <typename T>
std::optional<T> Reader<T>::TakeLatest() {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  std::optional<T> latest;
  while (impl_->FrontDue()) {
    latest = std::move(impl_->queue.front().second);
    impl_->queue.pop_front();
    ++impl_->stats.delivered;
  }
  return latest;
}

template <typename T>
bool Reader<T>::WaitForData(std::chrono::milliseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  std::unique_lock<std::mutex> lock(impl_->mutex);
  while (!impl_->FrontDue()) {
    const auto now = std::chrono::steady_clock::now();
    if (now >= deadline) return false;
    // A queued sample whose injected delay has not passed yet becomes due on the
    // participant's clock, which may be a simulated one: look again shortly.
    const auto slice = impl_->queue.empty() ? deadline - now
                                            : std::min<std::chrono::steady_clock::duration>(
                                                  deadline - now, std::chrono::milliseconds(1));
    impl_->cv.wait_for(lock, slice);
  }
  return true;
}

template <typename T>
std::size_t Reader<T>::Pending() const {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  std::size_t n = 0;
  const wisdom::Time now = impl_->core->clock().Now();
  for (const auto& [due, sample] : impl_->queue) {
    if (due > now) break;
    ++n;
  }
  return n;
}

template <typename T>
void Reader<T>::SetWakeup(Wakeup* wakeup) {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  impl_->wakeup = wakeup;
}

template <typename T>
bool Reader<T>::WaitForReceived(std::uint64_t count, std::chrono::milliseconds timeout) {
  std::unique_lock<std::mutex> lock(impl_->mutex);
  return impl_->cv.wait_for(lock, timeout, [&] { return impl_->stats.received >= count; });
}

template <typename T>
void Reader<T>::SetListener(std::function<void(const T&)> listener) {
  if (listener && impl_->delay.count() > 0) {
    throw std::logic_error("reader of " + impl_->topic_name +
                           " has an injected delay: take samples with Take(), not a listener");
  }
  std::lock_guard<std::mutex> lock(impl_->mutex);
  impl_->listener = std::move(listener);
  // Hand what was queued before to the new listener, in order.
  if (impl_->listener) {
    for (auto& entry : impl_->queue) {
      ++impl_->stats.delivered;
      impl_->listener(entry.second);
    }
    impl_->queue.clear();
  }
}

template <typename T>
int Reader<T>::matched_writers() const {
  return impl_->matched.Get();
}

template <typename T>
bool Reader<T>::WaitForWriters(int count, std::chrono::milliseconds timeout) const {
  return impl_->matched.WaitFor(count, timeout);
}

template <typename T>
ReaderStats Reader<T>::stats() const {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  return impl_->stats;
}

template <typename T>
std::uint64_t Reader<T>::rejected() const {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  return impl_->stats.rejected;
}

template <typename T>
const std::string& Reader<T>::topic_name() const {
  return impl_->topic_name;
}

//-------------------------------- Participant --------------------------------

namespace {

template <typename T>
dds::TypeSupport MakeType() {
  return dds::TypeSupport(new typename internal::WireType<T>::Checked());
}

}  // namespace

template <typename T>
std::unique_ptr<Writer<T>> Participant::CreateWriter(const EndpointOptions& options) {
  internal::ParticipantCore& core = *impl_->core;
  const TopicInfo& info = GetTopicInfo(TopicOf<T>::kId);
  auto impl = std::make_unique<typename Writer<T>::Impl>();
  impl->core = impl_->core;
  impl->topic_name = info.name;
  std::lock_guard<std::mutex> lock(core.mutex());
  dds::Topic* topic = core.TopicFor(info.id, MakeType<T>());
  const std::string partition = core.Partition(info.scope, options);
  impl->publisher = core.PublisherFor(partition);
  dds::DataWriterQos qos = internal::DefaultWriterQos(info.id);
  // An XML profile named after the topic replaces the built-in QoS entirely.
  impl->publisher->get_datawriter_qos_from_profile(internal::WriterProfileName(info.id), qos);
  impl->writer = impl->publisher->create_datawriter(topic, qos, impl.get(),
                                                    dds::StatusMask::publication_matched());
  if (impl->writer == nullptr) {
    throw CommsError(
        std::string("Fast DDS refused a writer on ") + info.name + " (" +
        core.RefusalReason("publish", partition, internal::WriterProfileName(info.id)) + ")");
  }
  impl->best_effort = qos.reliability().kind == dds::BEST_EFFORT_RELIABILITY_QOS;
  return std::make_unique<Writer<T>>(std::move(impl));
}

template <typename T>
std::unique_ptr<Reader<T>> Participant::CreateReader(const EndpointOptions& options) {
  internal::ParticipantCore& core = *impl_->core;
  const TopicInfo& info = GetTopicInfo(TopicOf<T>::kId);
  auto impl = std::make_unique<typename Reader<T>::Impl>();
  impl->core = impl_->core;
  impl->topic_name = info.name;
  impl->stamps_on_our_clock = info.scope == TopicScope::kTeam;
  const TopicFault fault = core.config().faults.For(info.short_name, info.name);
  impl->delay = fault.delay;
  if (fault.drop_fraction > 0.0) {
    impl->loss =
        std::make_unique<LossDecider>(fault.drop_fraction, core.config().faults.seed, info.name,
                                      static_cast<std::uint64_t>(core.config().robot));
  }
  std::lock_guard<std::mutex> lock(core.mutex());
  dds::Topic* topic = core.TopicFor(info.id, MakeType<T>());
  const std::string partition = core.Partition(info.scope, options);
  impl->subscriber = core.SubscriberFor(partition);
  dds::DataReaderQos qos = internal::DefaultReaderQos(info.id);
  impl->subscriber->get_datareader_qos_from_profile(internal::ReaderProfileName(info.id), qos);
  const dds::StatusMask mask = dds::StatusMask::data_available()
                               << dds::StatusMask::subscription_matched()
                               << dds::StatusMask::requested_deadline_missed();
  impl->reader = impl->subscriber->create_datareader(topic, qos, impl.get(), mask);
  if (impl->reader == nullptr) {
    throw CommsError(
        std::string("Fast DDS refused a reader on ") + info.name + " (" +
        core.RefusalReason("subscribe", partition, internal::ReaderProfileName(info.id)) + ")");
  }
  return std::make_unique<Reader<T>>(std::move(impl));
}

#define PETREL_COMMS_INSTANTIATE(Type)                                                            \
  template class Writer<Type>;                                                                    \
  template class Reader<Type>;                                                                    \
  template std::unique_ptr<Writer<Type>> Participant::CreateWriter<Type>(const EndpointOptions&); \
  template std::unique_ptr<Reader<Type>> Participant::CreateReader<Type>(const EndpointOptions&)

PETREL_COMMS_INSTANTIATE(wisdom::WorldInfo);
PETREL_COMMS_INSTANTIATE(wisdom::CommitmentMessage);
PETREL_COMMS_INSTANTIATE(wisdom::RefereeCommand);
PETREL_COMMS_INSTANTIATE(wisdom::WheelVelocityCommand);
PETREL_COMMS_INSTANTIATE(wisdom::KickerCommand);
PETREL_COMMS_INSTANTIATE(wisdom::BallHandlerCommand);
PETREL_COMMS_INSTANTIATE(wisdom::OdometryReading);
PETREL_COMMS_INSTANTIATE(wisdom::CameraFrame);
PETREL_COMMS_INSTANTIATE(wisdom::CameraDetections);
PETREL_COMMS_INSTANTIATE(wisdom::NetStateMessage);
PETREL_COMMS_INSTANTIATE(SimClockTick);
PETREL_COMMS_INSTANTIATE(GroundTruth);
PETREL_COMMS_INSTANTIATE(BallPlacement);
PETREL_COMMS_INSTANTIATE(SimTickDone);
#undef PETREL_COMMS_INSTANTIATE

}  // namespace petrel::comms
