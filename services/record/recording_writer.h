#pragma once
// RecordingWriter: DDS samples into an MCAP file, the one place that maps the
// bus onto MCAP (docs/recording.md): a schema per type with its OMG IDL
// (`omgidl`), a channel per writer (topic "<partition>/<Topic>", metadata: the
// DDS topic, partition, type, the writer's GUID and QoS), messages as the CDR
// bytes (`cdr`), log time = receive time, publish time = the source timestamp.

#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "petrel/comms/recording.h"
#include "petrel/mcap/types.h"
#include "petrel/mcap/writer.h"

namespace petrel::record {

/// The MCAP topic of @p writer: its partition and the topic's last name, e.g.
/// "petrel/team/cyan/WorldInfo" ("petrel/WorldInfo" in the default partition).
std::string ChannelTopic(const comms::WriterInfo& writer);

/// Metadata keys of a recorded channel.
inline constexpr const char* kMetaDdsTopic = "dds_topic";
inline constexpr const char* kMetaPartition = "partition";
inline constexpr const char* kMetaTypeName = "dds_type";
inline constexpr const char* kMetaWriterGuid = "writer_guid";
inline constexpr const char* kMetaReliability = "reliability";
inline constexpr const char* kMetaDurability = "durability";

/// Whether a recorded channel is one of @p patterns (empty: every channel):
/// each a glob on its MCAP topic or its DDS topic, or a topic's short name.
bool ChannelSelected(const mcap::Channel& channel, const std::vector<std::string>& patterns);

/// Thread-safe: the tap's callbacks and a flushing timer may call at once.
class RecordingWriter {
 public:
  struct ChannelCount {
    std::string topic;  // the MCAP topic
    std::uint64_t messages = 0;
  };

  /// @throws std::runtime_error if @p path cannot be written.
  RecordingWriter(const std::string& path, const mcap::WriterOptions& options);

  /// A channel for @p writer (and its type's schema, once).
  void AddWriter(const comms::WriterInfo& writer);
  /// Appends @p sample to its writer's channel. @pre AddWriter(*sample.writer) was called.
  void Write(const comms::WireSample& sample);
  /// Ends the open chunk (what is written survives a SIGKILL).
  void Flush();
  /// Ends the file (summary and footer). Idempotent.
  void Close();

  std::uint64_t messages() const;
  std::uint64_t bytes_written() const;
  /// Messages per MCAP topic, summed over its writers.
  std::map<std::string, std::uint64_t> per_topic() const;

 private:
  mutable std::mutex mutex_;
  std::unique_ptr<mcap::Writer> writer_;
  std::map<std::string, std::uint16_t> schemas_;   // DDS type name -> schema id
  std::map<std::string, std::uint16_t> channels_;  // writer GUID -> channel id
  std::map<std::uint16_t, std::string> channel_topics_;
};

}  // namespace petrel::record
