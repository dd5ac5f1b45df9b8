#pragma once
/// @file
/// The bus as it travels, for recorders and replay: every sample of every
/// Petrel topic on a domain as the CDR bytes its writer sent (DomainTap), and
/// writers that send such bytes again (WirePublisher). The types' OMG IDL text
/// goes with them (TopicSchema), so a recording explains itself.

#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>

#include "petrel/comms/participant.h"
#include "petrel/comms/topics.h"

namespace petrel::comms {

/// A topic's wire type: its DDS type name and the OMG IDL it was generated
/// from, self-contained (included files first, #include lines dropped).
struct TopicSchema {
  std::string type_name;  ///< e.g. "petrel::idl::WorldInfo"
  std::string idl;        ///< the IDL text
};
/// The schema of @p id's type.
const TopicSchema& SchemaOf(TopicId id);

/// The sample of plain type T (a message type of topics.h) in @p size bytes of
/// CDR with their encapsulation header, as a DomainTap or a recording has it.
/// @throws CommsError if the bytes are not a sample of T's wire type.
template <typename T>
T DecodeCdr(const std::uint8_t* data, std::size_t size);

/// One writer a DomainTap found.
struct WriterInfo {
  TopicId topic = TopicId::kWorldInfo;
  std::string topic_name;  ///< DDS topic name, e.g. "petrel/WorldInfo"
  std::string type_name;   ///< DDS type name
  std::string partition;   ///< the writer's partitions, ','-joined ("" = the default partition)
  std::string guid;        ///< the writer's GUID, "prefix|entity" in hex as Fast DDS prints it
  bool reliable = false;
  bool transient_local = false;
};

/// One sample as it travelled.
struct WireSample {
  const WriterInfo* writer = nullptr;
  std::int64_t source_time_ns = 0;     ///< the writer's source timestamp (system clock)
  std::int64_t receive_time_ns = 0;    ///< when it arrived here (system clock)
  std::uint64_t sequence = 0;          ///< the writer's sequence number
  const std::uint8_t* data = nullptr;  ///< CDR, with its 4-byte encapsulation header
  std::size_t size = 0;
};

/// Which writers a tap reads: return true to read @p writer.
using WriterFilter = std::function<bool(const WriterInfo& writer)>;

/// Reads every writer of a Petrel topic on a domain, in whatever partition it
/// writes (both teams, the referee, each robot's devices, the simulator), as
/// raw CDR. Readers match each writer's reliability and durability (a
/// reliable writer is read reliably, keeping all: nothing it sends is lost
/// while the tap keeps up). Writers of other topics are reported once.
class DomainTap {
 public:
  struct Callbacks {
    /// A writer is about to be read (before its first sample). Nullable.
    std::function<void(const WriterInfo&)> on_writer;
    /// A sample arrived; the views are valid during the call. Called from
    /// Fast DDS's threads, one at a time (the tap serializes them).
    std::function<void(const WireSample&)> on_sample;
    /// Something was skipped (a non-Petrel topic, a type that does not match
    /// its topic): once per topic, as a sentence. Nullable.
    std::function<void(const std::string&)> on_notice;
  };

  /// Joins the domain @p config names (its team and robot are unused).
  /// @throws CommsError as Participant::Create does.
  static std::unique_ptr<DomainTap> Create(const ParticipantConfig& config, WriterFilter filter,
                                           Callbacks callbacks);
  ~DomainTap();
  DomainTap(const DomainTap&) = delete;
  DomainTap& operator=(const DomainTap&) = delete;

  /// Writers read so far.
  int writers() const;
  /// Blocks until at least @p count writers are read or @p timeout passes.
  bool WaitForWriters(int count, std::chrono::milliseconds timeout) const;

  class Impl;

 private:
  explicit DomainTap(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

/// Writes raw CDR samples on a domain: replay. Each writer has its topic's
/// QoS (docs/qos.md) in the partition it is given.
class WirePublisher {
 public:
  /// @throws CommsError as Participant::Create does.
  static std::unique_ptr<WirePublisher> Create(const ParticipantConfig& config);
  ~WirePublisher();
  WirePublisher(const WirePublisher&) = delete;
  WirePublisher& operator=(const WirePublisher&) = delete;

  /// A writer of the Petrel topic @p topic_name in @p partition (','-joined
  /// names, as WriterInfo::partition); returns its handle.
  /// @throws CommsError if the topic is not a Petrel topic or @p type_name is not its type.
  int AddWriter(const std::string& topic_name, const std::string& type_name,
                const std::string& partition);
  /// Sends @p size bytes of CDR (with encapsulation) stamped @p source_time_ns.
  /// @throws CommsError if DDS refuses the sample (it does not fit the type).
  void Write(int writer, const std::uint8_t* data, std::size_t size, std::int64_t source_time_ns);
  /// Readers matched by @p writer.
  int matched_readers(int writer) const;

  class Impl;

 private:
  explicit WirePublisher(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace petrel::comms
