#include "petrel/mcap/writer.h"

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <utility>
#include <vector>

#include "format.h"

namespace petrel::mcap {

using format::Encoder;

namespace {
struct ChunkIndex {
  std::uint64_t start_time, end_time, offset, length;
  std::map<std::uint16_t, std::uint64_t> message_index_offsets;
  std::uint64_t message_index_length, compressed_size, uncompressed_size;
};
}  // namespace

struct Writer::Impl {
  std::string path;
  WriterOptions options;
  std::FILE* file = nullptr;
  bool closed = false;
  std::uint64_t offset = 0;
  std::uint32_t data_crc = 0;   // of every byte before DataEnd
  std::vector<Schema> schemas;  // id = index + 1
  std::vector<Channel> channels;
  std::vector<bool> schema_written, channel_written;
  // The open chunk.
  std::vector<std::uint8_t> records;
  std::uint64_t chunk_start = 0, chunk_end = 0;
  std::map<std::uint16_t, std::vector<std::pair<std::uint64_t, std::uint64_t>>> index;
  std::vector<ChunkIndex> chunk_indexes;
  Stats stats;
  std::uint64_t start_time = 0, end_time = 0;

  [[noreturn]] void Fail(const char* doing) const {
    throw std::runtime_error("mcap: " + std::string(doing) + " " + path + ": " +
                             std::strerror(errno));
  }

  void WriteOut(const std::vector<std::uint8_t>& bytes, bool data_section = true) {
    if (!bytes.empty() && std::fwrite(bytes.data(), 1, bytes.size(), file) != bytes.size()) {
      Fail("cannot write");
    }
    if (data_section) data_crc = format::Crc32(data_crc, bytes.data(), bytes.size());
    offset += bytes.size();
  }

  void EndChunk() {
    if (records.empty()) return;
    const std::vector<std::uint8_t> packed = format::Compress(options.compression, records);
    std::vector<std::uint8_t> out;
    Encoder e(out);
    e.Record(format::kChunk, [&](Encoder& r) {
      r.U64(chunk_start);
      r.U64(chunk_end);
      r.U64(records.size());
      r.U32(format::Crc32(0, records.data(), records.size()));
      r.String(CompressionName(options.compression));
      r.U64(packed.size());
      r.Bytes(packed.data(), packed.size());
    });
    ChunkIndex ci{chunk_start, chunk_end, offset, out.size(), {}, 0, packed.size(), records.size()};
    for (const auto& [channel, entries] : index) {
      ci.message_index_offsets[channel] = offset + out.size();
      e.Record(format::kMessageIndex, [&, &entries = entries, channel = channel](Encoder& r) {
        r.U16(channel);
        r.U32(static_cast<std::uint32_t>(entries.size() * 16));
        for (const auto& [time, at] : entries) {
          r.U64(time);
          r.U64(at);
        }
      });
    }
    ci.message_index_length = out.size() - ci.length;
    WriteOut(out);
    chunk_indexes.push_back(std::move(ci));
    ++stats.chunks;
    records.clear();
    index.clear();
  }

  // The summary, the summary offsets and the footer, in one buffer from `offset`.
  std::vector<std::uint8_t> Tail() const {
    std::vector<std::uint8_t> out;
    Encoder e(out);
    struct Group {
      format::Op op;
      std::uint64_t start, length;
    };
    std::vector<Group> groups;
    auto group = [&](format::Op op, auto&& body) {
      const std::size_t at = out.size();
      body();
      if (out.size() > at) groups.push_back({op, offset + at, out.size() - at});
    };
    group(format::kSchema, [&] {
      for (const Schema& s : schemas) format::EncodeSchema(e, s);
    });
    group(format::kChannel, [&] {
      for (const Channel& c : channels) format::EncodeChannel(e, c);
    });
    group(format::kStatistics, [&] {
      e.Record(format::kStatistics, [&](Encoder& r) {
        r.U64(stats.messages);
        r.U16(static_cast<std::uint16_t>(schemas.size()));
        r.U32(static_cast<std::uint32_t>(channels.size()));
        r.U32(0);  // attachments
        r.U32(0);  // metadata
        r.U32(static_cast<std::uint32_t>(chunk_indexes.size()));
        r.U64(start_time);
        r.U64(end_time);
        r.U32(static_cast<std::uint32_t>(stats.per_channel.size() * 10));
        for (const auto& [channel, count] : stats.per_channel) {
          r.U16(channel);
          r.U64(count);
        }
      });
    });
    group(format::kChunkIndex, [&] {
      for (const ChunkIndex& ci : chunk_indexes) {
        e.Record(format::kChunkIndex, [&](Encoder& r) {
          r.U64(ci.start_time);
          r.U64(ci.end_time);
          r.U64(ci.offset);
          r.U64(ci.length);
          r.U32(static_cast<std::uint32_t>(ci.message_index_offsets.size() * 10));
          for (const auto& [channel, at] : ci.message_index_offsets) {
            r.U16(channel);
            r.U64(at);
          }
          r.U64(ci.message_index_length);
          r.String(CompressionName(options.compression));
          r.U64(ci.compressed_size);
          r.U64(ci.uncompressed_size);
        });
      }
    });
    const std::uint64_t summary_offset_start = offset + out.size();
    for (const Group& g : groups) {
      e.Record(format::kSummaryOffset, [&](Encoder& r) {
        r.U8(g.op);
        r.U64(g.start);
        r.U64(g.length);
      });
    }
    const std::size_t footer = out.size();
    e.Record(format::kFooter, [&](Encoder& r) {
      r.U64(offset);
      r.U64(summary_offset_start);
      r.U32(0);
    });
    // The CRC covers the summary up to and including summary_offset_start.
    const std::size_t crc_end = footer + format::kRecordPrefix + 16;
    e.PatchU32(crc_end, format::Crc32(0, out.data(), crc_end));
    e.Bytes(format::kMagic, format::kMagicSize);
    return out;
  }
};

Writer::Writer(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}

Writer::~Writer() {
  try {
    Close();
  } catch (...) {
    // A destructor cannot report; Close() does.
  }
}

std::unique_ptr<Writer> Writer::Open(const std::string& path, const WriterOptions& options) {
  auto impl = std::make_unique<Impl>();
  impl->path = path;
  impl->options = options;
  impl->file = std::fopen(path.c_str(), "wb");
  if (impl->file == nullptr) impl->Fail("cannot create");
  std::vector<std::uint8_t> head;
  Encoder e(head);
  e.Bytes(format::kMagic, format::kMagicSize);
  e.Record(format::kHeader, [&](Encoder& r) {
    r.String(options.profile);
    r.String(options.library);
  });
  impl->WriteOut(head);
  return std::unique_ptr<Writer>(new Writer(std::move(impl)));
}

std::uint16_t Writer::AddSchema(std::string name, std::string encoding, std::string data) {
  Impl& w = *impl_;
  if (w.schemas.size() >= 0xFFFF) throw std::length_error("mcap: too many schemas");
  const auto id = static_cast<std::uint16_t>(w.schemas.size() + 1);
  w.schemas.push_back({id, std::move(name), std::move(encoding), std::move(data)});
  w.schema_written.push_back(false);
  return id;
}

std::uint16_t Writer::AddChannel(std::uint16_t schema_id, std::string topic,
                                 std::string message_encoding,
                                 std::map<std::string, std::string> metadata) {
  Impl& w = *impl_;
  if (schema_id > w.schemas.size()) {
    throw std::invalid_argument("mcap: AddChannel(" + topic + "): unknown schema id " +
                                std::to_string(schema_id));
  }
  if (w.channels.size() >= 0xFFFF) throw std::length_error("mcap: too many channels");
  const auto id = static_cast<std::uint16_t>(w.channels.size() + 1);
  w.channels.push_back(
      {id, schema_id, std::move(topic), std::move(message_encoding), std::move(metadata)});
  w.channel_written.push_back(false);
  return id;
}

void Writer::Write(std::uint16_t channel_id, std::uint32_t sequence, std::uint64_t log_time,
                   std::uint64_t publish_time, const std::uint8_t* data, std::size_t size) {
  Impl& w = *impl_;
  if (w.closed) throw std::runtime_error("mcap: Write after Close on " + w.path);
  if (channel_id == 0 || channel_id > w.channels.size()) {
    throw std::invalid_argument("mcap: Write: unknown channel id " + std::to_string(channel_id));
  }
  Encoder e(w.records);
  const Channel& channel = w.channels[channel_id - 1];
  if (!w.channel_written[channel_id - 1]) {
    // Into this chunk, so a reader of any complete chunk knows the channel.
    if (channel.schema_id != 0 && !w.schema_written[channel.schema_id - 1]) {
      format::EncodeSchema(e, w.schemas[channel.schema_id - 1]);
      w.schema_written[channel.schema_id - 1] = true;
    }
    format::EncodeChannel(e, channel);
    w.channel_written[channel_id - 1] = true;
  }
  if (w.index.empty()) {
    w.chunk_start = w.chunk_end = log_time;
  } else {
    w.chunk_start = std::min(w.chunk_start, log_time);
    w.chunk_end = std::max(w.chunk_end, log_time);
  }
  w.index[channel_id].emplace_back(log_time, w.records.size());
  e.Record(format::kMessage, [&](Encoder& r) {
    r.U16(channel_id);
    r.U32(sequence);
    r.U64(log_time);
    r.U64(publish_time);
    r.Bytes(data, size);
  });
  if (w.stats.messages == 0) {
    w.start_time = w.end_time = log_time;
  } else {
    w.start_time = std::min(w.start_time, log_time);
    w.end_time = std::max(w.end_time, log_time);
  }
  ++w.stats.messages;
  ++w.stats.per_channel[channel_id];
  const std::int64_t max_span = w.options.chunk_max_duration_ns;
  if (w.records.size() >= w.options.chunk_bytes ||
      (max_span > 0 && w.chunk_end - w.chunk_start >= static_cast<std::uint64_t>(max_span))) {
    w.EndChunk();
  }
}

void Writer::Flush() {
  Impl& w = *impl_;
  if (w.closed) return;
  w.EndChunk();
  if (std::fflush(w.file) != 0) w.Fail("cannot flush");
}

void Writer::Close() {
  Impl& w = *impl_;
  if (w.closed) return;
  w.closed = true;
  struct Closer {
    std::FILE*& f;
    ~Closer() {
      if (f != nullptr) std::fclose(f);
    }
  } closer{w.file};
  w.EndChunk();
  std::vector<std::uint8_t> end;
  Encoder e(end);
  const std::uint32_t crc = w.data_crc;
  e.Record(format::kDataEnd, [&](Encoder& r) { r.U32(crc); });
  w.WriteOut(end);
  w.WriteOut(w.Tail(), false);
  std::FILE* f = w.file;
  w.file = nullptr;
  if (std::fclose(f) != 0) w.Fail("cannot close");
}

Writer::Stats Writer::stats() const {
  Stats s = impl_->stats;
  s.bytes_written = impl_->offset;
  return s;
}

}  // namespace petrel::mcap
