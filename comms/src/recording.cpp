// The bus as it travels: raw CDR readers of every Petrel writer on a domain
// (DomainTap), raw CDR writers (WirePublisher), and the IDL of every type.
#include "petrel/comms/recording.h"

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstring>
#include <deque>
#include <map>
#include <mutex>
#include <set>
#include <sstream>
#include <thread>
#include <vector>

#include <fastdds/rtps/builtin/data/WriterProxyData.h>
#include <fastdds/rtps/writer/WriterDiscoveryInfo.h>
#include <fastdds/dds/domain/DomainParticipantListener.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/DataWriterListener.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/topic/TopicDataType.hpp>

#include "conversions.h"
#include "participant_core.h"
#include "petrel/comms/errors.h"
#include "qos.h"

namespace petrel::comms {
namespace dds = eprosima::fastdds::dds;
namespace rtps = eprosima::fastrtps::rtps;
using eprosima::fastrtps::types::ReturnCode_t;

namespace {

//-------------------------------- the types --------------------------------

// The generated TopicDataType of @p id's type.
std::unique_ptr<dds::TopicDataType> GeneratedType(TopicId id) {
  return VisitTopicType(id, [](auto plain) -> std::unique_ptr<dds::TopicDataType> {
    using Plain = decltype(plain);
    return std::make_unique<typename internal::WireType<Plain>::PubSubType>();
  });
}

// The IDL file that defines @p id's type.
const char* IdlFileOf(TopicId id) {
  switch (id) {
    case TopicId::kWorldInfo: return "WorldInfo.idl";
    case TopicId::kCommitment: return "Commitment.idl";
    case TopicId::kRefereeCommand: return "Referee.idl";
    case TopicId::kWheelVelocityCommand:
    case TopicId::kKickerCommand:
    case TopicId::kBallHandlerCommand:
    case TopicId::kOdometry:
    case TopicId::kCameraFrame:
    case TopicId::kCameraDetections: return "Devices.idl";
    case TopicId::kSimClock:
    case TopicId::kGroundTruth:
    case TopicId::kBallPlacement:
    case TopicId::kSimTickDone: return "Sim.idl";
    case TopicId::kNetState: return "NetState.idl";
  }
  return "";
}

struct IdlFile {
  const char* name;
  const char* text;
};
const IdlFile kIdlFiles[] = {
#include "idl_text.inc"
};

// @p file's text with the files it includes first (each once), #include lines dropped.
void AppendIdl(const std::string& file, std::set<std::string>* done, std::string* out) {
  if (!done->insert(file).second) return;
  const IdlFile* found = nullptr;
  for (const IdlFile& f : kIdlFiles) {
    if (file == f.name) found = &f;
  }
  if (found == nullptr) throw CommsError("no IDL text for " + file);
  std::istringstream in(found->text);
  std::string body;
  for (std::string line; std::getline(in, line);) {
    const auto start = line.find_first_not_of(" \t");
    if (start != std::string::npos && line.compare(start, 8, "#include") == 0) {
      const auto open = line.find('"');
      const auto close = line.rfind('"');
      if (open != std::string::npos && close > open) {
        AppendIdl(line.substr(open + 1, close - open - 1), done, out);
      }
      continue;
    }
    body += line + "\n";
  }
  *out += "// " + file + "\n" + body;
}

// A topic type whose samples are the CDR bytes themselves. It stands for the
// generated type of the same name (and key kind, so keyed writers match);
// keys are computed by that type, from the bytes.
class RawCdrType final : public dds::TopicDataType {
 public:
  using Bytes = std::vector<std::uint8_t>;

  explicit RawCdrType(TopicId id) : generated_(GeneratedType(id)) {
    setName(generated_->getName());
    m_typeSize = generated_->m_typeSize;
    m_isGetKeyDefined = generated_->m_isGetKeyDefined;
  }

  bool serialize(void* data, rtps::SerializedPayload_t* payload) override {
    const Bytes& bytes = *static_cast<const Bytes*>(data);
    if (bytes.size() < 4) return false;  // no encapsulation header
    if (payload->max_size < bytes.size())
      payload->reserve(static_cast<std::uint32_t>(bytes.size()));
    if (payload->max_size < bytes.size()) return false;
    std::memcpy(payload->data, bytes.data(), bytes.size());
    payload->length = static_cast<std::uint32_t>(bytes.size());
    // The header's second byte: 0 big-endian CDR, 1 little-endian.
    payload->encapsulation = (bytes[1] & 1) != 0 ? CDR_LE : CDR_BE;
    return true;
  }

  bool deserialize(rtps::SerializedPayload_t* payload, void* data) override {
    Bytes& bytes = *static_cast<Bytes*>(data);
    bytes.assign(payload->data, payload->data + payload->length);
    return true;
  }

  std::function<std::uint32_t()> getSerializedSizeProvider(void* data) override {
    const std::size_t size = static_cast<const Bytes*>(data)->size();
    return [size] { return static_cast<std::uint32_t>(size); };
  }

  void* createData() override { return new Bytes(); }
  void deleteData(void* data) override { delete static_cast<Bytes*>(data); }

  bool getKey(void* data, rtps::InstanceHandle_t* handle, bool force_md5) override {
    if (!m_isGetKeyDefined) return false;
    const Bytes& bytes = *static_cast<const Bytes*>(data);
    rtps::SerializedPayload_t payload(static_cast<std::uint32_t>(bytes.size()));
    std::memcpy(payload.data, bytes.data(), bytes.size());
    payload.length = static_cast<std::uint32_t>(bytes.size());
    void* sample = generated_->createData();
    const bool ok =
        generated_->deserialize(&payload, sample) && generated_->getKey(sample, handle, force_md5);
    generated_->deleteData(sample);
    return ok;
  }

 private:
  std::unique_ptr<dds::TopicDataType> generated_;
};

const TopicInfo* PetrelTopic(const std::string& dds_name) {
  for (const TopicInfo& t : AllTopics()) {
    if (dds_name == t.name) return &t;
  }
  return nullptr;
}

std::vector<std::string> SplitPartition(const std::string& joined) {
  std::vector<std::string> out;
  std::stringstream in(joined);
  for (std::string name; std::getline(in, name, ',');) {
    if (!name.empty()) out.push_back(name);
  }
  return out;
}

std::int64_t Nanos(const rtps::Time_t& t) {
  return t.to_ns();
}

std::int64_t SystemNowNs() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::system_clock::now().time_since_epoch())
      .count();
}

// The participant's topic of @p info with a RawCdrType. @pre core.mutex() held.
dds::Topic* RawTopic(internal::ParticipantCore& core, const TopicInfo& info) {
  return core.TopicFor(info.id, dds::TypeSupport(new RawCdrType(info.id)));
}

}  // namespace

const TopicSchema& SchemaOf(TopicId id) {
  static const std::map<TopicId, TopicSchema> kSchemas = [] {
    std::map<TopicId, TopicSchema> schemas;
    for (const TopicInfo& t : AllTopics()) {
      TopicSchema s;
      s.type_name = GeneratedType(t.id)->getName();
      std::set<std::string> done;
      AppendIdl(IdlFileOf(t.id), &done, &s.idl);
      schemas.emplace(t.id, std::move(s));
    }
    return schemas;
  }();
  return kSchemas.at(id);
}

template <typename T>
T DecodeCdr(const std::uint8_t* data, std::size_t size) {
  using Wire = internal::WireType<T>;
  typename Wire::Checked type;
  if (size < 4) {  // not even the encapsulation header (and memcpy wants a buffer)
    throw CommsError(std::to_string(size) + " bytes are not a CDR sample of " + type.getName() +
                     " (expected a 4-byte encapsulation header and the sample)");
  }
  rtps::SerializedPayload_t payload(static_cast<std::uint32_t>(size));
  std::memcpy(payload.data, data, size);
  payload.length = static_cast<std::uint32_t>(size);
  typename Wire::Type wire;
  type.deserialize(&payload, &wire);  // never throws: a flaw is in LastWireFlaw()
  T out;
  std::optional<internal::Flaw> flaw = std::move(internal::LastWireFlaw());
  // No receiver: the team size and stamps are not checked.
  if (!flaw) flaw = internal::FromIdl(wire, internal::ReceiveLimits{}, &out);
  if (flaw) {
    throw CommsError(std::to_string(size) + " bytes are not a good sample of " + type.getName() +
                     ": " + flaw->field + " is " + flaw->value + ", expected " + flaw->expected);
  }
  return out;
}

#define PETREL_COMMS_DECODE(Type) \
  template Type DecodeCdr<Type>(const std::uint8_t* data, std::size_t size)
PETREL_COMMS_DECODE(wisdom::WorldInfo);
PETREL_COMMS_DECODE(wisdom::CommitmentMessage);
PETREL_COMMS_DECODE(wisdom::RefereeCommand);
PETREL_COMMS_DECODE(wisdom::WheelVelocityCommand);
PETREL_COMMS_DECODE(wisdom::KickerCommand);
PETREL_COMMS_DECODE(wisdom::BallHandlerCommand);
PETREL_COMMS_DECODE(wisdom::OdometryReading);
PETREL_COMMS_DECODE(wisdom::CameraFrame);
PETREL_COMMS_DECODE(wisdom::CameraDetections);
PETREL_COMMS_DECODE(wisdom::NetStateMessage);
PETREL_COMMS_DECODE(SimClockTick);
PETREL_COMMS_DECODE(GroundTruth);
PETREL_COMMS_DECODE(BallPlacement);
PETREL_COMMS_DECODE(SimTickDone);
#undef PETREL_COMMS_DECODE

//-------------------------------- DomainTap --------------------------------

class DomainTap::Impl final : public dds::DomainParticipantListener {
 public:
  Impl(WriterFilter filter, Callbacks callbacks)
      : filter_(std::move(filter)), callbacks_(std::move(callbacks)) {}

  ~Impl() override { Stop(); }

  void Start(const ParticipantConfig& config) {
    core_ = std::make_unique<internal::ParticipantCore>(config, this);
    worker_ = std::thread([this] { Work(); });
  }

  void Stop() {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      stopping_ = true;
    }
    cv_.notify_all();
    if (worker_.joinable()) worker_.join();
    // Readers first (their listeners point into this), then the participant.
    if (core_ != nullptr) {
      core_->dds()->set_listener(nullptr);
      for (auto& [key, reader] : readers_) reader->subscriber->delete_datareader(reader->reader);
      readers_.clear();
      core_.reset();
    }
  }

  // Discovery: on Fast DDS's thread, where entities must not be made; the
  // worker makes the readers.
  void on_publisher_discovery(dds::DomainParticipant* /*participant*/,
                              rtps::WriterDiscoveryInfo&& info) override {
    if (info.status != rtps::WriterDiscoveryInfo::DISCOVERED_WRITER) return;
    const rtps::WriterProxyData& data = info.info;
    Pending p;
    p.writer.topic_name = data.topicName().to_string();
    p.writer.type_name = data.typeName().to_string();
    for (const auto& name : data.m_qos.m_partition.names()) {
      if (!p.writer.partition.empty()) p.writer.partition += ",";
      p.writer.partition += name;
    }
    p.writer.guid = internal::GuidText(data.guid());
    p.writer.reliable = data.m_qos.m_reliability.kind == dds::RELIABLE_RELIABILITY_QOS;
    p.writer.transient_local = data.m_qos.m_durability.kind != dds::VOLATILE_DURABILITY_QOS;
    p.guid = data.guid();
    {
      std::lock_guard<std::mutex> lock(mutex_);
      pending_.push_back(std::move(p));
    }
    cv_.notify_all();
  }

  int writers() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return static_cast<int>(writers_.size());
  }

  bool WaitForWriters(int count, std::chrono::milliseconds timeout) const {
    std::unique_lock<std::mutex> lock(mutex_);
    return cv_.wait_for(lock, timeout, [&] { return static_cast<int>(writers_.size()) >= count; });
  }

 private:
  struct Pending {
    WriterInfo writer;
    rtps::GUID_t guid;
  };

  // One raw reader per topic, partition and QoS; the writers it reads are told
  // apart by their GUID.
  struct RawReader final : public dds::DataReaderListener {
    Impl* tap = nullptr;
    dds::Subscriber* subscriber = nullptr;
    dds::DataReader* reader = nullptr;
    RawCdrType::Bytes bytes;

    void on_data_available(dds::DataReader* r) override {
      dds::SampleInfo info;
      while (r->take_next_sample(&bytes, &info) == ReturnCode_t::RETCODE_OK) {
        if (!info.valid_data) continue;
        tap->Deliver(info, bytes);
      }
    }
  };

  void Deliver(const dds::SampleInfo& info, const RawCdrType::Bytes& bytes) {
    std::lock_guard<std::mutex> lock(deliver_mutex_);
    const rtps::GUID_t guid = info.sample_identity.writer_guid();
    const WriterInfo* writer = nullptr;
    {
      std::lock_guard<std::mutex> state(mutex_);
      const auto it = writers_.find(guid);
      if (it != writers_.end()) writer = it->second.get();
    }
    if (writer == nullptr) return;  // a writer of the same topic and partition we do not read
    WireSample s;
    s.writer = writer;
    s.source_time_ns = Nanos(info.source_timestamp);
    const std::int64_t received = Nanos(info.reception_timestamp);
    s.receive_time_ns = received > 0 ? received : SystemNowNs();
    s.sequence = info.sample_identity.sequence_number().to64long();
    s.data = bytes.data();
    s.size = bytes.size();
    callbacks_.on_sample(s);
  }

  void Notice(const std::string& key, const std::string& text) {
    if (!noticed_.insert(key).second) return;
    if (callbacks_.on_notice) callbacks_.on_notice(text);
  }

  void Work() {
    for (;;) {
      Pending p;
      {
        std::unique_lock<std::mutex> lock(mutex_);
        cv_.wait(lock, [&] { return stopping_ || !pending_.empty(); });
        if (stopping_) return;
        p = std::move(pending_.front());
        pending_.pop_front();
      }
      try {
        Read(p);
      } catch (const std::exception& e) {
        {
          std::lock_guard<std::mutex> lock(mutex_);
          writers_.erase(p.guid);
        }
        Notice("error:" + p.writer.topic_name + "|" + p.writer.partition,
               std::string("cannot read ") + p.writer.topic_name + " in '" + p.writer.partition +
                   "': " + e.what());
      }
    }
  }

  void Read(const Pending& p) {
    WriterInfo w = p.writer;
    const TopicInfo* topic = PetrelTopic(w.topic_name);
    if (topic == nullptr) {
      Notice("topic:" + w.topic_name, "skipping topic '" + w.topic_name + "' (type " + w.type_name +
                                          "): not a Petrel topic");
      return;
    }
    w.topic = topic->id;
    if (w.type_name != SchemaOf(topic->id).type_name) {
      Notice("type:" + w.topic_name + w.type_name,
             "skipping a writer of '" + w.topic_name + "' with type " + w.type_name +
                 ": expected " + SchemaOf(topic->id).type_name);
      return;
    }
    if (filter_ && !filter_(w)) return;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (writers_.count(p.guid) != 0) return;
    }
    if (callbacks_.on_writer) callbacks_.on_writer(w);
    {
      std::lock_guard<std::mutex> lock(mutex_);
      writers_.emplace(p.guid, std::make_unique<WriterInfo>(w));
    }
    const std::string key = w.topic_name + "|" + w.partition + "|" + (w.reliable ? "r" : "b") +
                            (w.transient_local ? "t" : "v");
    if (readers_.count(key) != 0) {
      cv_.notify_all();
      return;
    }
    auto reader = std::make_unique<RawReader>();
    reader->tap = this;
    std::lock_guard<std::mutex> lock(core_->mutex());
    dds::Topic* dds_topic = RawTopic(*core_, *topic);
    dds::SubscriberQos sq = dds::SUBSCRIBER_QOS_DEFAULT;
    for (const std::string& name : SplitPartition(w.partition))
      sq.partition().push_back(name.c_str());
    reader->subscriber = core_->dds()->create_subscriber(sq);
    if (reader->subscriber == nullptr) throw CommsError("Fast DDS refused a subscriber");
    dds::DataReaderQos q = internal::DefaultReaderQos(topic->id);
    q.reliability().kind =
        w.reliable ? dds::RELIABLE_RELIABILITY_QOS : dds::BEST_EFFORT_RELIABILITY_QOS;
    q.durability().kind =
        w.transient_local ? dds::TRANSIENT_LOCAL_DURABILITY_QOS : dds::VOLATILE_DURABILITY_QOS;
    // Keep everything until the listener has taken it: a reliable writer then
    // waits for the recorder rather than losing a sample to it.
    q.history().kind = dds::KEEP_ALL_HISTORY_QOS;
    q.resource_limits().max_samples = 100000;
    q.resource_limits().max_instances = 64;  // a keyed topic: one instance per robot
    q.resource_limits().max_samples_per_instance = 1000;
    q.deadline().period = eprosima::fastrtps::c_TimeInfinite;
    q.lifespan().duration = eprosima::fastrtps::c_TimeInfinite;
    reader->reader = reader->subscriber->create_datareader(dds_topic, q, reader.get(),
                                                           dds::StatusMask::data_available());
    if (reader->reader == nullptr) {
      throw CommsError("Fast DDS refused a raw reader on " + w.topic_name + " (" +
                       core_->RefusalReason("subscribe", w.partition, "") + ")");
    }
    readers_.emplace(key, std::move(reader));
    cv_.notify_all();
  }

  WriterFilter filter_;
  Callbacks callbacks_;
  std::unique_ptr<internal::ParticipantCore> core_;
  std::thread worker_;
  mutable std::mutex mutex_;  // pending_, writers_, stopping_
  mutable std::condition_variable cv_;
  std::deque<Pending> pending_;
  bool stopping_ = false;
  std::map<rtps::GUID_t, std::unique_ptr<WriterInfo>> writers_;
  std::mutex deliver_mutex_;  // one sample at a time to the callbacks
  std::map<std::string, std::unique_ptr<RawReader>> readers_;  // the worker's
  std::set<std::string> noticed_;                              // the worker's
};

DomainTap::DomainTap(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
DomainTap::~DomainTap() = default;

std::unique_ptr<DomainTap> DomainTap::Create(const ParticipantConfig& config, WriterFilter filter,
                                             Callbacks callbacks) {
  if (!callbacks.on_sample) throw CommsError("DomainTap: no on_sample callback");
  auto impl = std::make_unique<Impl>(std::move(filter), std::move(callbacks));
  impl->Start(config);
  return std::unique_ptr<DomainTap>(new DomainTap(std::move(impl)));
}

int DomainTap::writers() const {
  return impl_->writers();
}

bool DomainTap::WaitForWriters(int count, std::chrono::milliseconds timeout) const {
  return impl_->WaitForWriters(count, timeout);
}

//-------------------------------- WirePublisher --------------------------------

class WirePublisher::Impl {
 public:
  struct Endpoint final : public dds::DataWriterListener {
    dds::Publisher* publisher = nullptr;
    dds::DataWriter* writer = nullptr;
    std::atomic<int> matched{0};
    RawCdrType::Bytes bytes;
    void on_publication_matched(dds::DataWriter* /*w*/,
                                const dds::PublicationMatchedStatus& status) override {
      matched = status.current_count;
    }
  };

  ~Impl() {
    if (core != nullptr) {
      for (auto& e : endpoints) e->publisher->delete_datawriter(e->writer);
    }
  }

  std::unique_ptr<internal::ParticipantCore> core;
  std::vector<std::unique_ptr<Endpoint>> endpoints;
};

WirePublisher::WirePublisher(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
WirePublisher::~WirePublisher() = default;

std::unique_ptr<WirePublisher> WirePublisher::Create(const ParticipantConfig& config) {
  auto impl = std::make_unique<Impl>();
  impl->core = std::make_unique<internal::ParticipantCore>(config);
  return std::unique_ptr<WirePublisher>(new WirePublisher(std::move(impl)));
}

int WirePublisher::AddWriter(const std::string& topic_name, const std::string& type_name,
                             const std::string& partition) {
  const TopicInfo* topic = PetrelTopic(topic_name);
  if (topic == nullptr) throw CommsError("'" + topic_name + "' is not a Petrel topic");
  if (type_name != SchemaOf(topic->id).type_name) {
    throw CommsError("topic '" + topic_name + "' has type " + SchemaOf(topic->id).type_name +
                     ", not " + type_name);
  }
  internal::ParticipantCore& core = *impl_->core;
  auto e = std::make_unique<Impl::Endpoint>();
  std::lock_guard<std::mutex> lock(core.mutex());
  dds::Topic* dds_topic = RawTopic(core, *topic);
  dds::PublisherQos pq = dds::PUBLISHER_QOS_DEFAULT;
  for (const std::string& name : SplitPartition(partition)) pq.partition().push_back(name.c_str());
  e->publisher = core.dds()->create_publisher(pq);
  if (e->publisher == nullptr)
    throw CommsError("Fast DDS refused a publisher in '" + partition + "'");
  dds::DataWriterQos q = internal::DefaultWriterQos(topic->id);
  e->publisher->get_datawriter_qos_from_profile(internal::WriterProfileName(topic->id), q);
  e->writer = e->publisher->create_datawriter(dds_topic, q, e.get(),
                                              dds::StatusMask::publication_matched());
  if (e->writer == nullptr) {
    throw CommsError(
        "Fast DDS refused a raw writer on " + topic_name + " (" +
        core.RefusalReason("publish", partition, internal::WriterProfileName(topic->id)) + ")");
  }
  impl_->endpoints.push_back(std::move(e));
  return static_cast<int>(impl_->endpoints.size()) - 1;
}

void WirePublisher::Write(int writer, const std::uint8_t* data, std::size_t size,
                          std::int64_t source_time_ns) {
  Impl::Endpoint& e = *impl_->endpoints.at(static_cast<std::size_t>(writer));
  e.bytes.assign(data, data + size);
  eprosima::fastrtps::Time_t stamp(static_cast<std::int32_t>(source_time_ns / 1'000'000'000),
                                   static_cast<std::uint32_t>(source_time_ns % 1'000'000'000));
  if (e.writer->write_w_timestamp(&e.bytes, dds::HANDLE_NIL, stamp) != ReturnCode_t::RETCODE_OK) {
    throw CommsError("Fast DDS refused a " + std::to_string(size) + "-byte sample on " +
                     e.writer->get_topic()->get_name());
  }
}

int WirePublisher::matched_readers(int writer) const {
  return impl_->endpoints.at(static_cast<std::size_t>(writer))->matched;
}

}  // namespace petrel::comms
