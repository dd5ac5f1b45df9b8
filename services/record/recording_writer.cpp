#include "recording_writer.h"

#include <fnmatch.h>

namespace petrel::record {

std::string ChannelTopic(const comms::WriterInfo& writer) {
  const std::string& name = writer.topic_name;
  const std::string last = name.substr(name.rfind('/') + 1);
  return (writer.partition.empty() ? std::string("petrel") : writer.partition) + "/" + last;
}

bool ChannelSelected(const mcap::Channel& channel, const std::vector<std::string>& patterns) {
  if (patterns.empty()) return true;
  const auto dds = channel.metadata.find(kMetaDdsTopic);
  const bool has_dds = dds != channel.metadata.end();
  for (const std::string& p : patterns) {
    if (fnmatch(p.c_str(), channel.topic.c_str(), 0) == 0) return true;
    if (has_dds && fnmatch(p.c_str(), dds->second.c_str(), 0) == 0) return true;
    for (const comms::TopicInfo& info : comms::AllTopics()) {
      if (has_dds && p == info.short_name && dds->second == info.name) return true;
    }
  }
  return false;
}

RecordingWriter::RecordingWriter(const std::string& path, const mcap::WriterOptions& options)
    : writer_(mcap::Writer::Open(path, options)) {}

void RecordingWriter::AddWriter(const comms::WriterInfo& writer) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (channels_.count(writer.guid) != 0) return;
  auto schema = schemas_.find(writer.type_name);
  if (schema == schemas_.end()) {
    const comms::TopicSchema& s = comms::SchemaOf(writer.topic);
    schema =
        schemas_.emplace(writer.type_name, writer_->AddSchema(s.type_name, "omgidl", s.idl)).first;
  }
  const std::string topic = ChannelTopic(writer);
  const std::uint16_t id = writer_->AddChannel(
      schema->second, topic, "cdr",
      {{kMetaDdsTopic, writer.topic_name},
       {kMetaPartition, writer.partition},
       {kMetaTypeName, writer.type_name},
       {kMetaWriterGuid, writer.guid},
       {kMetaReliability, writer.reliable ? "reliable" : "best_effort"},
       {kMetaDurability, writer.transient_local ? "transient_local" : "volatile"}});
  channels_.emplace(writer.guid, id);
  channel_topics_.emplace(id, topic);
}

void RecordingWriter::Write(const comms::WireSample& sample) {
  std::lock_guard<std::mutex> lock(mutex_);
  const auto it = channels_.find(sample.writer->guid);
  if (it == channels_.end()) return;  // AddWriter failed: said when it did
  const std::uint16_t channel = it->second;
  const auto stamp = [](std::int64_t ns) { return static_cast<std::uint64_t>(ns < 0 ? 0 : ns); };
  writer_->Write(channel, static_cast<std::uint32_t>(sample.sequence),
                 stamp(sample.receive_time_ns), stamp(sample.source_time_ns), sample.data,
                 sample.size);
}

void RecordingWriter::Flush() {
  std::lock_guard<std::mutex> lock(mutex_);
  writer_->Flush();
}

void RecordingWriter::Close() {
  std::lock_guard<std::mutex> lock(mutex_);
  writer_->Close();
}

std::uint64_t RecordingWriter::messages() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return writer_->stats().messages;
}

std::uint64_t RecordingWriter::bytes_written() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return writer_->stats().bytes_written;
}

std::map<std::string, std::uint64_t> RecordingWriter::per_topic() const {
  std::lock_guard<std::mutex> lock(mutex_);
  std::map<std::string, std::uint64_t> out;
  for (const auto& [id, topic] : channel_topics_) out[topic] += 0;
  for (const auto& [id, count] : writer_->stats().per_channel) out[channel_topics_.at(id)] += count;
  return out;
}

}  // namespace petrel::record
